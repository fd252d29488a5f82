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

/* Adds light polarized along the bow, q = I_s − I_p of band k, at direction (cos 2t, sin 2t)
 * to the Stokes canvas: S1 = q cos 2t, S2 = q sin 2t. */
static void add_stokes(RainCanvas *c, size_t sub_x, size_t sub_y, int k, double q, double cos2t, double sin2t)
{
    size_t o = (sub_y / (size_t)c->ss) * (size_t)c->w + sub_x / (size_t)c->ss;
    double l = q * c->sun[k] / ((double)c->ss * c->ss);
    for (int i = 0; i < 3; i++) {
        c->stokes[6 * o + i] += l * cos2t * c->xyz_w[k][i];
        c->stokes[6 * o + 3 + i] += l * sin2t * c->xyz_w[k][i];
    }
    if (c->bands_stokes) {
        float *b = c->bands_stokes + 2 * (o * (size_t)c->nbands + (size_t)k);
        b[0] += (float)(l * cos2t);
        b[1] += (float)(l * sin2t);
    }
}

/* Counts light whose bow direction is unknown (Y of band k's light l), and the sub-pixel
 * once (pixel: its first band's call). */
static void unoriented(RainStats *st, const RainCanvas *c, int k, double l, int known, int pixel)
{
    double y = fabs(l * c->sun[k] * c->xyz_w[k][1]);
    st->light += y;
    if (!known) {
        st->unoriented_light += y;
        st->unoriented_pixels += pixel != 0;
    }
}

void rain_add_band(RainCanvas *c, int k, const Image *pass, int ch, const Image *base, double gain,
                   const RainGrey *orient, double pol_weight, RainStats *st)
{
    int pol = c->stokes && orient && orient->w == pass->width && orient->h == pass->height;
    for (size_t y = 0; y < (size_t)pass->height; y++)
        for (size_t x = 0; x < (size_t)pass->width; x++) {
            size_t i = y * (size_t)pass->width + x;
            double v = pass->pixels[i * (size_t)pass->channels + (size_t)ch];
            if (base)
                v -= base->pixels[i * (size_t)base->channels + (size_t)ch];
            add(c, x, y, k, v / gain);
            if (!pol || pol_weight == 0.0 || v == 0.0)
                continue;
            double c2, s2;
            int known = rain_orientation(orient, (int)x, (int)y, &c2, &s2) == 0;
            unoriented(st, c, k, v / gain, known, k == 0 && pol_weight > 0);
            if (known)
                add_stokes(c, x, y, k, pol_weight * v / gain, c2, s2);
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

/* Sub-pixel i of a grey pass (or its φ variant) g minus its base b, over the gain G, into
 * v: 1 when its rain light is above the rounding of what the pass stored, else 0 (no rain
 * at all). */
static int moments(const Image *g, const Image *b, const PassNoise *noise, double G, size_t i, double v[3])
{
    const float *gp = g->pixels + i * (size_t)g->channels;
    const float *bp = b ? b->pixels + i * (size_t)b->channels : NULL;
    for (int c = 0; c < 3; c++)
        v[c] = (gp[c] - (bp ? bp[c] : 0.0f)) / G;
    double floor = 4.0 * (HALF_EPS * fabs(gp[0]) + (bp ? noise_at(noise, bp[0]) : 0.0)) / G + 1e-12;
    return v[0] > floor;
}

/* The error, over the gain G, of value v a pass stored over channel c of its base bp (NULL:
 * none): each stored value is rounded to HALF_EPS of itself (the pass and the base), and
 * the base carries the scene's noise. */
static double stored_error(double v, const float *bp, int c, const PassNoise *noise, double G)
{
    return (HALF_EPS * (fabs(v) + (bp ? fabs(bp[c]) : 0.0)) + (bp ? noise_at(noise, bp[c]) : 0.0)) / G;
}

int rain_decode_grey(const Image *g, const Image *b, const Compose *cp, RainGrey *out)
{
    size_t n = (size_t)g->width * (size_t)g->height;
    double G = cp->grey_gain, ref = cp->alpha_ref_deg;
    PassNoise noise = b ? pass_noise(g, b) : (PassNoise){ 0.0, 0.0 };
    out->w = g->width;
    out->h = g->height;
    out->dir = NULL;
    out->at = calloc(n ? n : 1, sizeof *out->at);
    if (!out->at)
        return -1;
    for (size_t i = 0; i < n; i++)
        out->at[i].phi = NAN;
    for (size_t i = 0; i < n; i++) {
        const float *gp = g->pixels + i * (size_t)g->channels;
        const float *bp = b ? b->pixels + i * (size_t)b->channels : NULL;
        double v[3];
        if (!moments(g, b, &noise, G, i, v))
            continue;
        RainSample *s = &out->at[i];
        double u = cp->alpha_sign * v[1] / v[0], u2 = v[2] / v[0];
        s->s = (float)v[0];
        s->alpha = (float)(ref + 180.0 * u);
        s->var = (float)(180.0 * 180.0 * (u2 - u * u));
        /* The stored values' error, which carries into u, u² and so into the variance. */
        double e[3];
        for (int c = 0; c < 3; c++)
            e[c] = stored_error(gp[c], bp, c, &noise, G);
        double eu = (e[1] + fabs(u) * e[0]) / v[0], eu2 = (e[2] + u2 * e[0]) / v[0];
        s->var_noise = (float)(180.0 * 180.0 * (eu2 + 2.0 * fabs(u) * eu + eu * eu));
    }
    return 0;
}

int rain_decode_fine(const Image *f, const Image *b, const Compose *cp, RainGrey *out)
{
    size_t n = (size_t)f->width * (size_t)f->height;
    PassNoise noise = b ? pass_noise(f, b) : (PassNoise){ 0.0, 0.0 };
    double G = cp->grey_gain, ref = cp->fine_ref_deg;
    for (size_t i = 0; i < n; i++) {
        RainSample *s = &out->at[i];
        if (!(s->s > 0))
            continue;
        const float *fp = f->pixels + i * (size_t)f->channels;
        const float *bp = b ? b->pixels + i * (size_t)b->channels : NULL;
        double v[3], e[3], S = s->s;
        for (int c = 0; c < 3; c++) {
            v[c] = (fp[c] - (bp ? bp[c] : 0.0)) / G;
            e[c] = stored_error(fp[c], bp, c, &noise, G);
        }
        /* S's own error, as the grey pass stored it (S G over the same base) */
        double eS = stored_error(S * G + (bp ? fabs(bp[0]) : 0.0), bp, 0, &noise, G);
        double u = (v[0] - v[1]) / S, u2 = v[2] / S;
        s->alpha = (float)(ref + 180.0 * u);
        s->var = (float)(180.0 * 180.0 * (u2 - u * u));
        double eu = (e[0] + e[1] + fabs(u) * eS) / S, eu2 = (e[2] + u2 * eS) / S;
        s->var_noise = (float)(180.0 * 180.0 * (eu2 + 2.0 * fabs(u) * eu + eu * eu));
    }
    return 0;
}

int rain_decode_phi(const Image *g, const Image *b, const Compose *cp, RainGrey *out)
{
    size_t n = (size_t)g->width * (size_t)g->height;
    PassNoise noise = b ? pass_noise(g, b) : (PassNoise){ 0.0, 0.0 };
    double G = cp->grey_gain, spread = RAIN_PHI_SPREAD_DEG / 180.0;
    for (size_t i = 0; i < n; i++) {
        double v[3];
        if (!(out->at[i].s > 0) || !moments(g, b, &noise, G, i, v))
            continue;
        double q = v[1] / v[0], var = v[2] / v[0] - q * q;
        if (q >= -0.01 && q <= 1.01 && var <= spread * spread)
            out->at[i].phi = (float)(180.0 * fmin(fmax(q, 0.0), 1.0));
    }
    return 0;
}

void rain_grey_free(RainGrey *g)
{
    free(g->at);
    free(g->dir);
    g->at = NULL;
    g->dir = NULL;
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

double rain_noise_tail(const RainGrey *g) { return var_noise_tail(g->at, (size_t)g->w, (size_t)g->h); }

/* Sub-pixel i at (x, y) mixes angles (see rain.h): its extra variance in *extra, its
 * footprint's slopes in *gx, *gy. */
static int mixed_at(const RainSample *sub, size_t i, size_t x, size_t y, size_t w, size_t h, double tail,
                    double *extra, double *gx, double *gy)
{
    *extra = extra_var(sub, i, x, y, w, h, gx, gy);
    /* A sub-pixel whose neighbours along an axis are all unlit (the rain's edge, a
     * fisheye's rim) has no measured footprint there: it is not taken for a mixed one. */
    int known = footprint_known(sub, i, 1, x > 0, x + 1 < w) && footprint_known(sub, i, w, y > 0, y + 1 < h);
    return known && *extra > MIXED_VAR_DEG2 && *extra > 4.0 * sub[i].var_noise && *extra > 4.0 * tail;
}

double rain_extra_var(const RainGrey *g, int x, int y)
{
    size_t i = (size_t)y * g->w + x, w = (size_t)g->w, h = (size_t)g->h;
    double gx, gy, extra = extra_var(g->at, i, (size_t)x, (size_t)y, w, h, &gx, &gy);
    int known = footprint_known(g->at, i, 1, x > 0, (size_t)x + 1 < w) && footprint_known(g->at, i, w, y > 0, (size_t)y + 1 < h);
    return g->at[i].s > 0 && known ? extra : NAN;
}

int rain_mixed(const RainGrey *g, int x, int y, double tail)
{
    double extra, gx, gy;
    size_t i = (size_t)y * g->w + x;
    return g->at[i].s > 0 && mixed_at(g->at, i, (size_t)x, (size_t)y, (size_t)g->w, (size_t)g->h, tail, &extra, &gx, &gy);
}

/* Whether sub-pixel (x, y) of g is inside and lit. */
static int lit_at(const RainGrey *g, int x, int y)
{
    return x >= 0 && y >= 0 && x < g->w && y < g->h && g->at[(size_t)y * g->w + x].s > 0;
}

/* The least-squares gradient (bx, by) of α over the lit sub-pixels within the reach of (x, y);
 * symmetric: only those whose mirror image through (x, y) is lit too, so that α's curvature
 * (the bow's circles) does not tilt it. Returns 0, or -1 when the points are too few or in
 * a line. */
static int alpha_gradient(const RainGrey *g, int x, int y, int symmetric, double *bx, double *by)
{
    const int R = RAIN_ORIENT_REACH;
    double n = 0, sx = 0, sy = 0, sa = 0, sxx = 0, syy = 0, sxy = 0, sxa = 0, sya = 0;
    double a0 = g->at[(size_t)y * g->w + x].alpha;
    for (int dy = -R; dy <= R; dy++)
        for (int dx = -R; dx <= R; dx++) {
            if (!lit_at(g, x + dx, y + dy) || (symmetric && !lit_at(g, x - dx, y - dy)))
                continue;
            double a = g->at[(size_t)(y + dy) * g->w + x + dx].alpha - a0;
            n++;
            sx += dx, sy += dy, sa += a;
            sxx += dx * dx, syy += dy * dy, sxy += dx * dy, sxa += dx * a, sya += dy * a;
        }
    if (n < 3)
        return -1;
    /* about the points' means */
    double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
    double cxa = sxa - sx * sa / n, cya = sya - sy * sa / n, det = cxx * cyy - cxy * cxy;
    if (!(det > 1e-9 * (cxx + cyy) * (cxx + cyy)))
        return -1;
    *bx = (cyy * cxa - cxy * cya) / det;
    *by = (cxx * cya - cxy * cxa) / det;
    return 0;
}

int rain_orientation(const RainGrey *g, int x, int y, double *cos2t, double *sin2t)
{
    if (g->dir) {
        const float *d = g->dir + 2 * ((size_t)y * g->w + x);
        *cos2t = d[0];
        *sin2t = d[1];
        return isnan(d[0]) ? -1 : 0;
    }
    double bx, by;
    if (alpha_gradient(g, x, y, 1, &bx, &by) != 0 && alpha_gradient(g, x, y, 0, &bx, &by) != 0)
        return -1;
    double r2 = bx * bx + by * by;
    if (!(r2 > 1e-16))
        return -1;
    /* the gradient (bx, −by) in axes with y up; t is 90° from it */
    *cos2t = (by * by - bx * bx) / r2;
    *sin2t = 2.0 * bx * by / r2;
    return 0;
}

int rain_orient_all(RainGrey *g)
{
    size_t n = (size_t)g->w * (size_t)g->h;
    float *dir = malloc(sizeof(float) * 2 * (n ? n : 1));
    if (!dir)
        return -1;
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++) {
            double c2 = NAN, s2 = NAN;
            float *d = dir + 2 * ((size_t)y * g->w + x);
            if (!(g->at[(size_t)y * g->w + x].s > 0) || rain_orientation(g, x, y, &c2, &s2) != 0)
                c2 = s2 = NAN;
            d[0] = (float)c2;
            d[1] = (float)s2;
        }
    g->dir = dir;
    return 0;
}

/* p (and p_s) at sub-pixel s: at its φ where the tables have φ and the pass gives it
 * (returns 1), else the mean over φ (0). tmp: [nbands]. */
static int sample_phase(const RainPhase *ph, const RainSample *s, int pol, double wa, double wb, double *tmp,
                        double *p, double *p_s)
{
    int at_phi = ph->phi && !isnan(s->phi);
    if (at_phi)
        phiset_mean(ph->phi, s->phi, s->alpha, wa, wb, tmp, p);
    else
        phase_mean(ph->p, s->alpha, wa, wb, p);
    if (pol && at_phi && ph->phi_s)
        phiset_mean(ph->phi_s, s->phi, s->alpha, wa, wb, tmp, p_s);
    else if (pol)
        phase_mean(ph->p_s, s->alpha, wa, wb, p_s);
    return at_phi;
}

/* The box of α sub-pixel i (at x, y of a w x h pass) averages p over, from wa to wb
 * about its mean: its footprint (rain_footprint), a point, or a df3 voxel; where it mixes
 * angles (returns 1), as wide as the measured spread. */
static int grey_box(const RainSample *sub, size_t i, size_t x, size_t y, size_t w, size_t h, double tail,
                    const Compose *cp, int footprint, RainStats *st, double *wa, double *wb)
{
    double gx, gy, extra;
    int mixed = mixed_at(sub, i, x, y, w, h, tail, &extra, &gx, &gy);
    *wa = gx, *wb = gy;
    if (mixed) {
        /* Several angles in one pixel (rain seen directly and reflected, say): a box
         * as wide as the measured spread, instead of the footprint's. */
        st->mixed_pixels++;
        *wa = fmin(sqrt(12.0 * sub[i].var), 180.0);
        *wb = 0.0;
        st->max_spread_deg = fmax(st->max_spread_deg, *wa);
    } else if (footprint == RAIN_POINT) {
        *wa = *wb = 0.0;
    } else if (footprint == RAIN_DF3) {
        *wa = cp->voxel_deg;
        *wb = 0.0;
    }
    return mixed;
}

/* Sub-pixel (x, y)'s light in every band, s its decoded sample and p the phase function
 * there per band. Returns its luminance (Y). */
static double grey_bands(RainCanvas *c, const Compose *cp, const RainSample *s, size_t x, size_t y, const double *p)
{
    double lum = 0.0;
    for (int k = 0; k < c->nbands; k++) {
        double v = cp->grey_scale[k] * p[k] * s->s;
        add(c, x, y, k, v);
        lum += fabs(v * c->sun[k] * c->xyz_w[k][1]);
    }
    return lum;
}

/* Its polarization onto the Stokes canvas: p_s the phase function of the light polarized
 * along the bow, dir the bow's direction there (cos 2t, sin 2t), or NULL: not known, the
 * light counted as unpolarized. */
static void grey_stokes(RainCanvas *c, const Compose *cp, RainStats *st, const RainSample *s, size_t x, size_t y,
                        const double *p, const double *p_s, const double *dir)
{
    for (int k = 0; k < c->nbands; k++) {
        double l = cp->grey_scale[k] * s->s;
        unoriented(st, c, k, l * p[k], dir != NULL, k == 0);
        if (dir) /* I_s − I_p = (2 p_s/2 − p) of the light */
            add_stokes(c, x, y, k, l * (p_s[k] - p[k]), dir[0], dir[1]);
    }
}

int rain_add_grey(RainCanvas *c, const RainGrey *g, const Compose *cp, const RainPhase *ph, int footprint,
                  RainStats *st)
{
    size_t w = (size_t)g->w, h = (size_t)g->h;
    const RainSample *sub = g->at;
    int pol = c->stokes && ph->p_s;
    double *p = malloc(sizeof(double) * (size_t)c->nbands * 3), *p_s = p + c->nbands, *tmp = p_s + c->nbands;
    if (!p)
        return -1;
    st->rain_pixels = st->mixed_pixels = st->unoriented_pixels = st->phi_unknown_pixels = 0;
    st->max_spread_deg = st->light = st->unoriented_light = st->phi_light = st->phi_unknown_light = 0.0;
    double tail = var_noise_tail(sub, w, h);
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            size_t i = y * w + x;
            if (!(sub[i].s > 0))
                continue;
            st->rain_pixels++;
            double wa, wb;
            int mixed = grey_box(sub, i, x, y, w, h, tail, cp, footprint, st, &wa, &wb);
            /* A pixel mixing angles mixes directions too: its polarization is not known. */
            double dir[2];
            int oriented = pol && !mixed && rain_orientation(g, (int)x, (int)y, &dir[0], &dir[1]) == 0;
            int at_phi = sample_phase(ph, &sub[i], oriented, wa, wb, tmp, p, p_s);
            double lum = grey_bands(c, cp, &sub[i], x, y, p);
            if (ph->phi) {
                st->phi_light += lum;
                st->phi_unknown_light += at_phi ? 0.0 : lum;
                st->phi_unknown_pixels += !at_phi;
            }
            if (pol)
                grey_stokes(c, cp, st, &sub[i], x, y, p, p_s, oriented ? dir : NULL);
        }
    free(p);
    return 0;
}
