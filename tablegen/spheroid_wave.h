/* spheroid_wave.h — interference for drops that are not spheres: the bows of the traced
 * φ slices of one drop size given their wave profile (issue 40).
 *
 * For each φ slice and each of the first two orders, the drop's plane section in that
 * direction (section.h: the vertical section through the axis at the top and the bottom,
 * the equator at the side under a low sun, an oblique ellipse between) gives the section's
 * rainbow ray and its two branches of rays, whose own phase difference places the bow and
 * its supernumeraries (the uniform approximation of Chester, Friedman & Ursell; Airy's
 * functions past the caustic on the dark side). Within WAVE_DARK_DEG before and
 * WAVE_LIT_DEG after the section's rainbow angle the slice's traced energy of that order
 * is the wave's intensity, scaled by the traced slice's energy over the section's two rays'
 * on the lit side (2.5 to 5.5 deg in), s and p each: the traced table keeps its energy
 * away from the bow and its three-dimensional ray density, the bow gets its fringes, and
 * no ray noise.
 * Exact where the section is a plane of the drop's symmetry; an approximation between,
 * where the rays of a spheroid leave the plane. */
#ifndef IRIS_SPHEROID_WAVE_H
#define IRIS_SPHEROID_WAVE_H

#include "buckets.h"
#include "spheroid.h"

/* Slices S of population POP (its radius_um and axis_ratio; a Beard-Chuang outline as the
 * spheroid of its axis ratio) traced for p's band and sun, water index n. 0, or −1 when
 * out of memory (S untouched). */
int spheroid_wave_population(SpheroidSlices *s, const BucketLayout *b, const SpheroidParams *p,
                             const SpheroidPopulation *pop, double n);

#endif
