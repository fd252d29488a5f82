/* sizes.c — number densities of the drop-size distributions and their radius nodes. */
#include "sizes.h"
#include "../common/maths.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define RANGE_CUT 1e-5   /* share of the peak cross-section density kept at the ends */
#define SCAN 4000        /* log-spaced scan points for the range */

const char *const sizes_names[4] = { "single", "gamma", "lognormal", "marshall-palmer" };

/* n(r), unnormalized, r in µm. */
static double sizes_density(const SizesSpec *s, double r)
{
    if (!(r > 0))
        return 0.0;
    switch (s->kind) {
    case SIZES_GAMMA: {
        double v = s->width, a = (1 - 3 * v) / v;
        /* in logs: r^a overflows for narrow distributions */
        return exp(a * log(r / s->radius_um) - (r - s->radius_um) / (s->radius_um * v));
    }
    case SIZES_LOGNORMAL: {
        double l = log(r / s->radius_um) / s->width;
        return exp(-0.5 * l * l) / r;
    }
    case SIZES_MARSHALL_PALMER: {
        double lambda_per_um = 4.1 * pow(s->rain_rate_mm_h, -0.21) * 1e-3;
        return exp(-lambda_per_um * 2.0 * r);
    }
    case SIZES_SINGLE:
        break;
    }
    return r == s->radius_um ? 1.0 : 0.0;
}

/* Where n(r) r² exceeds RANGE_CUT of its peak, scanning from r_lo to r_hi (µm). */
static void find_range(const SizesSpec *s, double r_lo, double r_hi, double *lo, double *hi)
{
    double peak = 0, step = log(r_hi / r_lo) / (SCAN - 1);
    for (int k = 0; k < SCAN; k++) {
        double r = r_lo * exp(k * step);
        peak = fmax(peak, sizes_density(s, r) * r * r);
    }
    *lo = r_hi;
    *hi = r_lo;
    for (int k = 0; k < SCAN; k++) {
        double r = r_lo * exp(k * step);
        if (sizes_density(s, r) * r * r >= RANGE_CUT * peak) {
            *lo = fmin(*lo, r);
            *hi = fmax(*hi, r);
        }
    }
}

static const char *check(const SizesSpec *s)
{
    if (s->kind == SIZES_MARSHALL_PALMER) {
        if (!(s->rain_rate_mm_h >= 0.01 && s->rain_rate_mm_h <= 500))
            return "Marshall-Palmer needs a rain rate in 0.01..500 mm/h (--rain-rate)";
    } else if (!(s->radius_um >= 0.01 && s->radius_um <= 5000)) {
        return "the drop radius must be 0.01..5000 um (--radius)";
    }
    if (s->kind == SIZES_GAMMA && !(s->width > 0 && s->width < 1.0 / 3.0))
        return "a gamma distribution needs an effective variance in (0, 1/3) (--width)";
    if (s->kind == SIZES_LOGNORMAL && !(s->width > 0 && s->width <= 2))
        return "a log-normal distribution needs a width (sigma of ln r) in (0, 2] (--width)";
    if (s->kind != SIZES_SINGLE && (s->nodes < 2 || s->nodes > 1000))
        return "the radius quadrature needs 2..1000 points (--radii)";
    if (s->r_min_um < 0 || s->r_max_um < 0 || (s->r_max_um > 0 && s->r_min_um >= s->r_max_um))
        return "--radius-min must be below --radius-max";
    return NULL;
}

const char *sizes_nodes(const SizesSpec *s, SizesNodes *out)
{
    memset(out, 0, sizeof *out);
    const char *why = check(s);
    if (why)
        return why;
    int n = s->kind == SIZES_SINGLE ? 1 : s->nodes;
    out->radius_um = malloc(sizeof(double) * (size_t)n);
    out->number = malloc(sizeof(double) * (size_t)n);
    if (!out->radius_um || !out->number) {
        sizes_free(out);
        return "out of memory";
    }
    out->count = n;
    if (n == 1) {
        out->radius_um[0] = out->lo_um = out->hi_um = s->radius_um;
        out->number[0] = 1.0;
        return NULL;
    }
    double centre = s->kind == SIZES_MARSHALL_PALMER ? 1e3 : s->radius_um, lo, hi;
    find_range(s, centre * 1e-3, centre * 1e2, &lo, &hi);
    if (s->r_min_um > 0)
        lo = fmax(lo, s->r_min_um);
    if (s->r_max_um > 0)
        hi = fmin(hi, s->r_max_um);
    if (!(lo < hi)) {
        sizes_free(out);
        return "--radius-min/--radius-max leave no drops of this distribution";
    }
    out->lo_um = lo;
    out->hi_um = hi;
    double step = log(hi / lo) / (n - 1), sum = 0;
    for (int k = 0; k < n; k++) {
        double r = lo * exp(k * step);
        out->radius_um[k] = r;
        /* trapezoid in ln r: dr = r d(ln r) */
        out->number[k] = sizes_density(s, r) * r * step * (k == 0 || k == n - 1 ? 0.5 : 1.0);
        sum += out->number[k];
    }
    if (!(sum > 0)) {
        sizes_free(out);
        return "the drop-size distribution has no drops in its range";
    }
    for (int k = 0; k < n; k++)
        out->number[k] /= sum;
    return NULL;
}

void sizes_free(SizesNodes *n)
{
    free(n->radius_um);
    free(n->number);
    memset(n, 0, sizeof *n);
}

const char *sizes_ripple_nodes(const SizesSpec *s, double lambda_min_nm, int *nodes)
{
    SizesNodes n;
    const char *why = sizes_nodes(s, &n);
    double lo = n.lo_um, hi = n.hi_um;
    sizes_free(&n);
    *nodes = s->nodes;
    if (why)
        return why;
    double k = 2.0 * PI / (lambda_min_nm * 1e-3); /* 1/µm */
    if (s->kind != SIZES_SINGLE && k * hi <= SIZES_RIPPLE_X_MAX)
        *nodes = (int)fmin(SIZES_RADII_MAX, fmax(s->nodes, ceil(k * (hi - lo) / SIZES_RIPPLE_DX)));
    return NULL;
}
