/* polar.c — the polarizer's filter and the Stokes images (polar.h). */
#include "polar.h"

#include <math.h>
#include <stdio.h>

PolarFilter polar_filter(const CompositorOptions *o)
{
    if (!o->has_polarizer)
        return (PolarFilter){ 1.0, 0.0, 0.0 };
    double a = 2.0 * o->polarizer_deg * (3.14159265358979323846 / 180.0), e = o->extinction;
    return (PolarFilter){ 0.5 * (1.0 + e), 0.5 * (1.0 - e) * cos(a), 0.5 * (1.0 - e) * sin(a) };
}

void polar_xyz(const PolarFilter *f, const Result *r, size_t p, double out[3])
{
    const double *v = r->xyz + 3 * p, *q = r->stokes ? r->stokes + 6 * p : NULL;
    for (int i = 0; i < 3; i++)
        out[i] = f->s0 * v[i] + (q ? f->s1 * q[i] + f->s2 * q[3 + i] : 0.0);
}

void polar_bands(const CompositorOptions *o, const Result *r, int nbands)
{
    PolarFilter f = polar_filter(o);
    for (size_t i = 0; i < (size_t)r->w * (size_t)r->h * (size_t)nbands; i++) {
        const float *q = r->rain_stokes + 2 * i;
        r->rain[i] = (float)(f.s0 * r->rain[i] + f.s1 * q[0] + f.s2 * q[1]);
    }
}

void polar_stokes_pixel(const CompositorOptions *o, const Colour *col, const Result *r, size_t p, double gain,
                        float *v)
{
    const double *xyz[3] = { r->xyz + 3 * p, r->stokes + 6 * p, r->stokes + 6 * p + 3 };
    for (int s = 0; s < 3; s++)
        for (int c = 0; c < 3; c++) {
            double x = o->xyz_out ? xyz[s][c]
                                  : col->m[c][0] * xyz[s][0] + col->m[c][1] * xyz[s][1] + col->m[c][2] * xyz[s][2];
            v[1 + 3 * s + c] = (float)(gain * x);
        }
    double y0 = xyz[0][1], y1 = xyz[1][1], y2 = xyz[2][1];
    v[0] = y0 > 0 ? (float)fmin(1.0, sqrt(y1 * y1 + y2 * y2) / y0) : 0.0f;
}

void polar_describe(const CompositorOptions *o, char *buf, size_t len)
{
    if (o->has_polarizer)
        snprintf(buf, len, "ideal linear polarizer, axis %.9g deg counter-clockwise from the image's "
                 "horizontal, extinction %.9g", o->polarizer_deg, o->extinction);
    else
        snprintf(buf, len, "none");
}

void polar_channel_names(const CompositorOptions *o, char *buf, size_t len)
{
    const char *l3[3] = { o->xyz_out ? "X" : "R", o->xyz_out ? "Y" : "G", o->xyz_out ? "Z" : "B" };
    snprintf(buf, len, "%s,%s,%s,DoP,S0.%s,S0.%s,S0.%s,S1.%s,S1.%s,S1.%s,S2.%s,S2.%s,S2.%s", l3[0], l3[1], l3[2],
             l3[0], l3[1], l3[2], l3[0], l3[1], l3[2], l3[0], l3[1], l3[2]);
}
