/* sun.h — a sun of finite size: the table as seen under a solar disc instead of a point.
 *
 * Sunlight comes from a disc of angular diameter D (0.53° for the real sun), so what a drop
 * sends towards the eye at scattering angle θ is the table averaged over the disc: the
 * point-sun table convolved in θ with the disc's profile across it, a semicircle
 * K(u) ∝ √(ρ² − u²), ρ = D/2 (away from θ = 0° and 180°, where the disc's curvature
 * matters, this is exact to first order in ρ). It washes out a single drop size's fine
 * ripple and softens every caustic; bows wider than the disc keep their shape. */
#ifndef IRIS_SUN_H
#define IRIS_SUN_H

#include "buckets.h"
#include "droplet.h"

/* Convolves every column and polarization of t with the disc of diameter_deg, on the
 * layout's voxel grid: each voxel's energy is spread over its neighbours by the profile,
 * which keeps the total (the convolution of p would, to first order in ρ cot θ, everywhere
 * but next to 0° and 180°, where it would not). Rescales each polarization to its energy
 * before and returns the largest relative change that removed (rounding), or -1 when out
 * of memory. diameter_deg 0 leaves t as it is. */
double sun_disc_blur(DropletTable *t, const BucketLayout *b, double diameter_deg);

#endif
