/* tint.c — the scene's tint of the rain's light (tint.h): measured per probe pixel, undone
 * in the rain passes' channels, applied to the rain's light in RGB. */
#include "tint.h"

#include <math.h>
#include <stdlib.h>

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

int tint_measure(const Image *probe, const Image *base, const unsigned char *unknown, Tint *t)
{
    size_t n = (size_t)probe->width * probe->height;
    t->w = probe->width;
    t->h = probe->height;
    t->measured = 0;
    t->present = 0;
    t->median[0] = t->median[1] = 1;
    t->tau = malloc(sizeof(float) * 2 * (n ? n : 1));
    float *sorted = malloc(sizeof(float) * (n ? n : 1));
    if (!t->tau || !sorted) {
        free(sorted);
        tint_free(t);
        return -1;
    }
    double top = 0;
    for (size_t i = 0; i < n; i++)
        top = fmax(top, probe->pixels[i * probe->channels]);
    for (size_t i = 0; i < n; i++) {
        const float *p = probe->pixels + i * (size_t)probe->channels, *b = base->pixels + i * (size_t)base->channels;
        /* the red light above the passes' rounding, as the probe's azimuth asks of green */
        double r = p[0] - b[0], floor = 4e-3 * fabs(p[0]) + 1e-6 * top;
        int ok = probe->channels >= 3 && base->channels >= 3 && !(unknown && unknown[i]) && r > floor;
        t->tau[2 * i] = ok ? (float)((p[1] - b[1]) / r) : NAN;
        t->tau[2 * i + 1] = ok ? (float)((p[2] - b[2]) / r) : NAN;
        t->measured += ok;
    }
    for (int c = 0; c < 2 && t->measured; c++) {
        int m = 0;
        for (size_t i = 0; i < n; i++)
            if (isfinite(t->tau[2 * i + c]))
                sorted[m++] = t->tau[2 * i + c];
        qsort(sorted, (size_t)m, sizeof *sorted, cmp_float);
        t->median[c] = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
        if (!(t->median[c] > 0)) /* a channel that passes nothing: no tint to undo */
            t->median[c] = 1;
        if (fabs(t->median[c] - 1) >= TINT_MIN)
            t->present = 1;
    }
    free(sorted);
    return 0;
}

double tint_at(const Tint *t, int c, double fx, double fy)
{
    if (c == 0)
        return 1;
    double x = fx * t->w - 0.5, y = fy * t->h - 0.5;
    int x0 = (int)floor(x), y0 = (int)floor(y);
    double sum = 0, wsum = 0;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int px = x0 + i, py = y0 + j;
            if (px < 0 || py < 0 || px >= t->w || py >= t->h)
                continue;
            double w = (i ? x - x0 : 1 - (x - x0)) * (j ? y - y0 : 1 - (y - y0));
            float v = t->tau[2 * ((size_t)py * t->w + px) + c - 1];
            if (w > 0 && isfinite(v) && v > 0) {
                sum += w * v;
                wsum += w;
            }
        }
    return wsum > 0 ? sum / wsum : t->median[c - 1];
}

void tint_undo(Image *img, const Image *base, const Tint *t)
{
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            double fx = (x + 0.5) / img->width, fy = (y + 0.5) / img->height;
            float *p = img->pixels + ((size_t)y * img->width + x) * img->channels;
            const float *b = base->pixels + ((size_t)y * base->width + x) * base->channels;
            for (int c = 1; c < 3 && c < img->channels && c < base->channels; c++)
                p[c] = (float)(b[c] + (p[c] - b[c]) / tint_at(t, c, fx, fy));
        }
}

void tint_apply(double *xyz, int w, int h, const double m[3][3], const double inv[3][3], const Tint *t)
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double *v = xyz + 3 * ((size_t)y * w + x), rgb[3];
            for (int i = 0; i < 3; i++)
                rgb[i] = (m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]) * tint_at(t, i, (x + 0.5) / w, (y + 0.5) / h);
            for (int i = 0; i < 3; i++)
                v[i] = inv[i][0] * rgb[0] + inv[i][1] * rgb[1] + inv[i][2] * rgb[2];
        }
}

void tint_free(Tint *t)
{
    free(t->tau);
    t->tau = NULL;
}
