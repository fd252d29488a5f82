/* populations.h — the drop populations a non-spherical table mixes (spheroid.h's
 * SpheroidPopulation), from the options: one spheroid (--axis-ratio A), a mixture of
 * spheroids (--axis-ratio A1:F1,A2:F2,..., F each one's share of the scattering
 * cross-section; a twinned bow's two populations), or one population per radius node of
 * a drop-size distribution, each with its size's Beard-Chuang axis ratio (--axis-ratio
 * beard-chuang) or outline (--shape beard-chuang).
 *
 * Sizes: the nodes are equal-volume radii r with their number weights (sizes.h). In
 * geometric optics a drop's table does not depend on its size, only its shape does, and
 * each drop scatters in proportion to the light it intercepts, its shadow: the weights are
 * number × shadow area in the sunlight of the tables' elevation E. A spheroid of axis
 * ratio A and the volume of the sphere of radius r has semi-axes a = r A^(-1/3)
 * (horizontal) and c = r A^(2/3) (vertical), and its shadow along a direction at
 * elevation E is an ellipse of area pi a sqrt(a² sin²E + c² cos²E); an outline's shadow
 * is measured (dropshape_shadow). Nodes of the same shape (the small drops, spheres) are
 * one population. The rays are shared out in proportion to the weights (at least
 * POPULATION_MIN_RAYS each), min(P, POPULATION_RAYS_MAX) times the band's rays for P
 * populations: each population's rays are stratified on their own, which leaves each
 * about one ray's weight of noise per bin, so that a mixture of P populations of rays
 * shared out is noisier than one shape of as many rays, by up to P times (Marshall-Palmer
 * rain at 5 mm/h in 64 radii, 39 populations: 2.1e-3 in total variation per 45 deg of
 * phi between two seeds at 2e6 rays shared out, where one shape's table is within 1.1e-4
 * of the sphere's (test_spheroid); 1.1e-3 with three times the rays). Three times the
 * rays keep a table set of spheroids within about three times a single spheroid's cost. */
#ifndef IRIS_POPULATIONS_H
#define IRIS_POPULATIONS_H

#include <stdint.h>

#include "sizes.h"
#include "spheroid.h"

#define POPULATION_MIN_RAYS 360 /* ten per psi stratum of the tracer */
#define POPULATION_RAYS_MAX 3   /* a mixture's rays, times the band's at most */

typedef struct {
    int count;
    SpheroidPopulation *pop;
} Populations;

/* The shadow area of a spheroid of axis ratio A over that of the sphere of its volume,
 * in sunlight from elevation sun_elevation_deg. */
double populations_spheroid_shadow(double axis_ratio, double sun_elevation_deg);

/* Builds the populations: sizes NULL without drop sizes. Returns NULL, or a static
 * message (no memory, drops past the shapes' range, a concave outline). */
const char *populations_build(const SpheroidSpec *spec, const SizesNodes *sizes, uint64_t rays, Populations *out);
/* The same for wave optics (--model airy): every size node its own population, with its
 * radius, spheres too (their bows' interference depends on their size). */
const char *populations_build_sized(const SpheroidSpec *spec, const SizesNodes *sizes, uint64_t rays, Populations *out);
void populations_free(Populations *p);

#endif
