/* rain.c — decoding the rain passes into the rain's light per band (see rain.h). */
#include "rain.h"

#include <math.h>
#include <stdlib.h>

/* A half float keeps 11 bits: a stored value v is exact to within |v| · 2^-11. */
#define HALF_EPS (1.0 / 2048.0)
/* A pixel mixes angles when its measured α variance exceeds its footprint's by this
 * much (deg²) and by several times the variance's own rounding error. */
#define MIXED_VAR_DEG2 0.25

static void add(RainCanvas *c, size_t sub_x, size_t sub_y, int k, double light)
{
    size_t o = (sub_y / (size_t)c->ss) * (size_t)c->w + sub_x / (size_t)c->ss;
    double l = light * c->sun[k] / ((double)c->ss * c->ss);
    for (int i = 0; i < 3; i++)
        c->xyz[3 * o + i] += l * c->xyz_w[k][i];
    if (c->bands)
        c->bands[o * (size_t)c->nbands + k] += (float)l;
}

void rain_add_band(RainCanvas *c, int k, const Image *pass, int ch, const Image *base, double gain)
{
    for (size_t y = 0; y < (size_t)pass->height; y++)
        for (size_t x = 0; x < (size_t)pass->width; x++) {
            size_t i = y * (size_t)pass->width + x;
            double v = pass->pixels[i * (size_t)pass->channels + (size_t)ch];
            if (base)
                v -= base->pixels[i * (size_t)base->channels + (size_t)ch];
            add(c, x, y, k, v / gain);
        }
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* How much the scene's own light differs between the grey pass and its base, beyond
 * half-float rounding: nothing for passes POV-Ray renders alike, but radiosity's samples,
 * jittered patterns, area lights and crand differ from run to run, some in proportion to
 * the light (rel) and some not (abs). The rain only adds light, so where the grey pass is
 * darker than its base that is the scene's noise: the 99.5th percentile of those
 * differences, relative and absolute, stands for the noise everywhere. */
typedef struct {
    double rel, abs;
} PassNoise;

/* The q-quantile (0..1) of v[0..m), which it sorts. */
static double quantile(double *v, size_t m, double q)
{
    qsort(v, m, sizeof *v, by_value);
    return v[(size_t)(q * (double)(m - 1))];
}

static PassNoise pass_noise(const Image *g, const Image *b)
{
    size_t n = (size_t)g->width * (size_t)g->height, m = 0;
    PassNoise noise = { 0.0, 0.0 };
    double *r = malloc(sizeof(double) * (n ? n : 1)), *d = malloc(sizeof(double) * (n ? n : 1));
    for (size_t i = 0; r && d && i < n; i++) {
        const float *gp = g->pixels + i * (size_t)g->channels, *bp = b->pixels + i * (size_t)b->channels;
        double e = fmax(0.0, (double)bp[0] - gp[0] - HALF_EPS * (fabs(gp[0]) + fabs(bp[0])));
        if (gp[0] < bp[0]) {
            d[m] = e;
            r[m++] = e / (fabs(bp[0]) + 1e-9);
        }
    }
    if (r && d && m >= 100) { /* fewer: too few to tell noise from rounding */
        noise.rel = quantile(r, m, 0.995);
        noise.abs = quantile(d, m, 0.995);
    }
    free(r);
    free(d);
    return noise;
}

/* The scene's noise in a stored value whose base is b. */
static double noise_at(const PassNoise *n, double b) { return fmax(n->rel * fabs(b), n->abs); }

int rain_decode_grey(const Image *g, const Image *b, const Compose *cp, RainGrey *out)
{
    size_t n = (size_t)g->width * (size_t)g->height;
    double G = cp->grey_gain, ref = cp->alpha_ref_deg;
    PassNoise noise = b ? pass_noise(g, b) : (PassNoise){ 0.0, 0.0 };
    out->w = g->width;
    out->h = g->height;
    out->at = calloc(n ? n : 1, sizeof *out->at);
    if (!out->at)
        return -1;
    for (size_t i = 0; i < n; i++) {
        const float *gp = g->pixels + i * (size_t)g->channels;
        const float *bp = b ? b->pixels + i * (size_t)b->channels : NULL;
        double v[3];
        for (int c = 0; c < 3; c++)
            v[c] = (gp[c] - (bp ? bp[c] : 0.0f)) / G;
        /* Rain light below the rounding of what the pass stored is no rain at all. */
        double floor = 4.0 * (HALF_EPS * fabs(gp[0]) + (bp ? noise_at(&noise, bp[0]) : 0.0)) / G + 1e-12;
        if (!(v[0] > floor))
            continue;
        RainSample *s = &out->at[i];
        double u = cp->alpha_sign * v[1] / v[0], u2 = v[2] / v[0];
        s->s = (float)v[0];
        s->alpha = (float)(ref + 180.0 * u);
        s->var = (float)(180.0 * 180.0 * (u2 - u * u));
        /* Each stored value is rounded to HALF_EPS of itself (the pass and the base): the
         * error that carries into u, u² and so into the variance. */
        double e[3];
        for (int c = 0; c < 3; c++)
            e[c] = (HALF_EPS * (fabs(gp[c]) + (bp ? fabs(bp[c]) : 0.0)) + (bp ? noise_at(&noise, bp[c]) : 0.0)) / G;
        double eu = (e[1] + fabs(u) * e[0]) / v[0], eu2 = (e[2] + u2 * e[0]) / v[0];
        s->var_noise = (float)(180.0 * 180.0 * (eu2 + 2.0 * fabs(u) * eu + eu * eu));
    }
    return 0;
}

void rain_grey_free(RainGrey *g)
{
    free(g->at);
    g->at = NULL;
}

/* How α changes from sub-pixel i to its lit neighbours along one axis (deg per sub-pixel). */
static double slope(const RainSample *s, size_t i, size_t step, int has_prev, int has_next)
{
    int p = has_prev && s[i - step].s > 0, q = has_next && s[i + step].s > 0;
    if (p && q)
        return 0.5 * (s[i + step].alpha - s[i - step].alpha);
    if (q)
        return s[i + step].alpha - s[i].alpha;
    if (p)
        return s[i].alpha - s[i - step].alpha;
    return 0.0;
}

void rain_footprint(const RainGrey *g, int x, int y, double *gx, double *gy)
{
    size_t i = (size_t)y * g->w + x;
    *gx = slope(g->at, i, 1, x > 0, x + 1 < g->w);
    *gy = slope(g->at, i, (size_t)g->w, y > 0, y + 1 < g->h);
}

/* Whether the footprint along one axis is measured: a lit neighbour there, or no
 * neighbour at all (an image one sub-pixel across, which spans nothing along it). */
static int footprint_known(const RainSample *s, size_t i, size_t step, int has_prev, int has_next)
{
    return (!has_prev && !has_next) || (has_prev && s[i - step].s > 0) || (has_next && s[i + step].s > 0);
}

/* Sub-pixel i's α variance beyond its footprint's (deg²); its footprint's slopes in gx, gy. */
static double extra_var(const RainSample *sub, size_t i, size_t x, size_t y, size_t w, size_t h, double *gx,
                        double *gy)
{
    *gx = slope(sub, i, 1, x > 0, x + 1 < w);
    *gy = slope(sub, i, w, y > 0, y + 1 < h);
    return sub[i].var - (*gx * *gx + *gy * *gy) / 12.0;
}

/* How far below its footprint's a sub-pixel's measured variance falls, at the 90th
 * percentile of those that fall below: no pixel sees less spread than its footprint, so
 * that is the scene's noise between the passes (crand, radiosity, jitter), measured where
 * the rain is, even when it fills the view and no pixel of the scene alone is left to
 * measure it from (pass_noise). Not higher: the pixels beside a mirror's edge, whose
 * neighbours see other angles, overstate their footprint by far. A pixel mixes angles
 * only well above it. 0 if none. */
static double var_noise_tail(const RainSample *sub, size_t w, size_t h)
{
    size_t m = 0;
    double *below = malloc(sizeof(double) * (w * h > 0 ? w * h : 1)), gx, gy, tail = 0.0;
    if (!below)
        return 0.0;
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            size_t i = y * w + x;
            double extra = sub[i].s > 0 ? extra_var(sub, i, x, y, w, h, &gx, &gy) : 0.0;
            if (extra < 0)
                below[m++] = -extra;
        }
    if (m >= 100)
        tail = quantile(below, m, 0.9);
    free(below);
    return tail;
}

int rain_add_grey(RainCanvas *c, const RainGrey *g, const Compose *cp, const PhaseSet *ps, int footprint,
                  RainStats *st)
{
    size_t w = (size_t)g->w, h = (size_t)g->h;
    const RainSample *sub = g->at;
    double *p = malloc(sizeof(double) * (size_t)c->nbands);
    if (!p)
        return -1;
    st->rain_pixels = st->mixed_pixels = 0;
    st->max_spread_deg = 0.0;
    double tail = var_noise_tail(sub, w, h);
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            size_t i = y * w + x;
            if (!(sub[i].s > 0))
                continue;
            st->rain_pixels++;
            double gx, gy, extra = extra_var(sub, i, x, y, w, h, &gx, &gy);
            /* A sub-pixel whose neighbours along an axis are all unlit (the rain's edge, a
             * fisheye's rim) has no measured footprint there: it is not taken for a mixed one. */
            int known = footprint_known(sub, i, 1, x > 0, x + 1 < w) && footprint_known(sub, i, w, y > 0, y + 1 < h);
            if (known && extra > MIXED_VAR_DEG2 && extra > 4.0 * sub[i].var_noise && extra > 4.0 * tail) {
                /* Several angles in one pixel (rain seen directly and reflected, say): a box
                 * as wide as the measured spread, instead of the footprint's. */
                st->mixed_pixels++;
                double spread = fmin(sqrt(12.0 * sub[i].var), 180.0);
                st->max_spread_deg = fmax(st->max_spread_deg, spread);
                phase_mean(ps, sub[i].alpha, spread, 0.0, p);
            } else if (footprint == RAIN_POINT) {
                phase_mean(ps, sub[i].alpha, 0.0, 0.0, p);
            } else if (footprint == RAIN_DF3) {
                phase_mean(ps, sub[i].alpha, cp->voxel_deg, 0.0, p);
            } else {
                phase_mean(ps, sub[i].alpha, gx, gy, p);
            }
            for (int k = 0; k < c->nbands; k++)
                add(c, x, y, k, cp->grey_scale[k] * p[k] * sub[i].s);
        }
    free(p);
    return 0;
}
