/* populations.c — a table's drop populations from its shape options and drop sizes. */
#include "populations.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/maths.h"
#include "dropshape.h"

double populations_spheroid_shadow(double axis_ratio, double sun_elevation_deg)
{
    double e = sun_elevation_deg * PI / 180.0, a = pow(axis_ratio, -1.0 / 3.0), c = pow(axis_ratio, 2.0 / 3.0);
    return a * sqrt(a * a * sin(e) * sin(e) + c * c * cos(e) * cos(e));
}

static SpheroidPopulation *grow(Populations *p)
{
    SpheroidPopulation *n = realloc(p->pop, sizeof *n * (size_t)(p->count + 1));
    if (!n)
        return NULL;
    p->pop = n;
    memset(&n[p->count], 0, sizeof *n);
    return &n[p->count++];
}

/* A spheroid population of weight w standing for radius r_um. */
static const char *add_spheroid(Populations *p, double axis_ratio, double w, double r_um)
{
    SpheroidPopulation *q = grow(p);
    if (!q)
        return "out of memory";
    q->shape = SPHEROID_SHAPE_SPHEROID;
    q->axis_ratio = axis_ratio;
    q->weight = w;
    q->radius_um = r_um;
    return NULL;
}

/* Node k's population: its Beard-Chuang spheroid or outline; *w_out its weight (number
 * times shadow, in units of the unit sphere's). Spheres (small drops) merge into one. */
static const char *add_node(Populations *p, const SpheroidSpec *spec, double r_um, double number, int *sphere)
{
    double d_mm = 2e-3 * r_um, e = spec->sun_elevation_deg;
    if (spec->shape == SPHEROID_SHAPE_SPHEROID || dropshape_bc_axis_ratio(d_mm) >= 1.0) {
        double a = dropshape_bc_axis_ratio(d_mm), w = number * r_um * r_um * populations_spheroid_shadow(a, e);
        if (a >= 1.0 && *sphere >= 0) { /* another sphere: the same population */
            SpheroidPopulation *q = &p->pop[*sphere];
            q->radius_um = (q->radius_um * q->weight + r_um * w) / (q->weight + w);
            q->weight += w;
            return NULL;
        }
        if (a >= 1.0)
            *sphere = p->count;
        return add_spheroid(p, a, w, r_um);
    }
    if (d_mm > DROPSHAPE_SERIES_MAX_MM)
        return "Beard-Chuang outlines turn concave past 5.5 mm diameter: keep drops to 2750 um radius (--radius-max)";
    SpheroidPopulation *q = grow(p);
    if (!q)
        return "out of memory";
    double c[DROPSHAPE_TERMS];
    dropshape_bc_series(d_mm, c);
    dropshape_outline(c, &q->outline);
    if (!(q->outline.min_curvature > 0))
        return "a Beard-Chuang outline is not convex: keep drops to 2750 um radius (--radius-max)";
    double area = dropshape_shadow(&q->outline, e, DROPSHAPE_COVER_MARGIN, q->shadow_rho);
    double r_per_a2 = pow(3.0 * q->outline.volume / (4.0 * PI), 2.0 / 3.0); /* (r_eq / a)^2 */
    q->shape = SPHEROID_SHAPE_BEARD_CHUANG;
    q->axis_ratio = q->outline.axis_ratio;
    q->radius_um = r_um;
    q->weight = number * r_um * r_um * area / (PI * r_per_a2);
    return NULL;
}

static const char *by_size(Populations *p, const SpheroidSpec *spec, const SizesNodes *sizes)
{
    double limit_um = spec->shape == SPHEROID_SHAPE_SPHEROID ? 500.0 * DROPSHAPE_FIT_MAX_MM : 500.0 * DROPSHAPE_SERIES_MAX_MM;
    if (sizes->hi_um > limit_um * (1 + 1e-12))
        return spec->shape == SPHEROID_SHAPE_SPHEROID
                   ? "the Beard-Chuang axis-ratio fit holds up to 7 mm diameter: keep drops to 3500 um radius (--radius-max)"
                   : "Beard-Chuang outlines turn concave past 5.5 mm diameter: keep drops to 2750 um radius (--radius-max)";
    int sphere = -1;
    for (int k = 0; k < sizes->count; k++) {
        const char *why = add_node(p, spec, sizes->radius_um[k], sizes->number[k], &sphere);
        if (why)
            return why;
    }
    return NULL;
}

/* Weights summing to 1, and the rays shared out by them: min(count, POPULATION_RAYS_MAX)
 * times rays in all. */
static void share(Populations *p, uint64_t rays)
{
    double sum = 0, total = (double)rays * (p->count < POPULATION_RAYS_MAX ? p->count : POPULATION_RAYS_MAX);
    for (int c = 0; c < p->count; c++)
        sum += p->pop[c].weight;
    for (int c = 0; c < p->count; c++) {
        SpheroidPopulation *q = &p->pop[c];
        q->weight = p->count == 1 ? 1.0 : q->weight / sum;
        double n = llround(total * q->weight);
        q->rays = p->count == 1 ? rays : n < POPULATION_MIN_RAYS ? POPULATION_MIN_RAYS : (uint64_t)n;
    }
}

const char *populations_build(const SpheroidSpec *spec, const SizesNodes *sizes, uint64_t rays, Populations *out)
{
    memset(out, 0, sizeof *out);
    const char *why = NULL;
    if (spec->shape == SPHEROID_SHAPE_BEARD_CHUANG || spec->axis_rule == SPHEROID_AXIS_BEARD_CHUANG)
        why = sizes && sizes->count > 0 ? by_size(out, spec, sizes) : "Beard-Chuang shapes need drop sizes";
    else if (spec->axis_rule == SPHEROID_AXIS_MIXTURE)
        for (int c = 0; !why && c < spec->npop; c++)
            why = add_spheroid(out, spec->pop_axis_ratio[c], spec->pop_share[c], 0.0);
    else
        why = add_spheroid(out, spec->axis_ratio, 1.0, 0.0);
    if (why) {
        populations_free(out);
        return why;
    }
    share(out, rays);
    return NULL;
}

const char *populations_build_sized(const SpheroidSpec *spec, const SizesNodes *sizes, uint64_t rays, Populations *out)
{
    memset(out, 0, sizeof *out);
    if (!sizes || sizes->count < 1)
        return "the drops' interference needs drop sizes";
    const char *why = NULL;
    int bc = spec->shape == SPHEROID_SHAPE_BEARD_CHUANG || spec->axis_rule == SPHEROID_AXIS_BEARD_CHUANG;
    for (int k = 0; !why && k < sizes->count; k++) {
        double r = sizes->radius_um[k];
        if (bc) {
            int sphere = -1; /* never merged: a sphere's bow depends on its size */
            why = add_node(out, spec, r, sizes->number[k], &sphere);
        } else {
            double w = sizes->number[k] * r * r * populations_spheroid_shadow(spec->axis_ratio, spec->sun_elevation_deg);
            why = add_spheroid(out, spec->axis_ratio, w, r);
        }
    }
    if (why) {
        populations_free(out);
        return why;
    }
    share(out, rays);
    return NULL;
}

void populations_free(Populations *p)
{
    free(p->pop);
    memset(p, 0, sizeof *p);
}
