/* spheroid.h — geometric-optics scattering by one spheroidal water drop, for one
 * wavelength: the phase function p(θ, φ) of a falling raindrop flattened by the air.
 *
 * The drop is a spheroid of horizontal semi-axis 1 and vertical semi-axis axis_ratio
 * (oblate below 1), its symmetry axis vertical or, with canting, tilted at random: each
 * horizontal component of the tilt Gaussian with standard deviation cant_deg, drop by
 * drop. Parallel unpolarized light comes from the sun at sun_elevation_deg above the
 * horizon. Rays are stratified over the drop's shadow, an ellipse (equal-area strata in
 * u = ρ² and azimuth ψ of the unit disc it is stretched from, one jittered ray each), and
 * each is followed in 3-D through every order as droplet.h does for spheres: external
 * reflection, k internal reflections, the tail until DROPLET_TAIL_EPS is left inside and
 * that remainder put where the next exit goes, so every ray hands out exactly its power.
 * At each interface the field is resolved into that interface's own plane of incidence
 * (s perpendicular to it, p = s × direction for every wave) and Fresnel's amplitudes
 * applied, complex past the critical angle: unlike a sphere, a spheroid totally reflects
 * some skew rays, and the phases make their light elliptical. Unpolarized light is traced
 * as two orthogonal linear polarizations whose intensities add at the end.
 *
 * Each exit is binned by scattering angle θ (the layout's bins) and by φ, the azimuth
 * around the antisolar direction of where the light is seen: φ = 0 above the antisolar
 * point (the bow's top: the exit direction's component across the sunlight points down),
 * 90 deg its sides (left and right folded together: a vertical axis, and canting of
 * random azimuth, are mirror-symmetric about the vertical plane through the sun), 180 deg
 * the bottom. As in droplet.h, s is the light polarized perpendicular to the scattering
 * plane (the sunlight's direction and the exit's), along the bow; phase_s and phase_p are
 * twice the perpendicular and the parallel parts of the scattered unpolarized light, so
 * phase is their mean.
 *
 * A table may mix populations of drops (populations.h): spheroids of several axis ratios,
 * or Beard & Chuang's equilibrium outlines (dropshape.h), whose crossings are found by
 * Newton's steps on the drop's gauge and whose rays cover their measured shadow; each
 * population is traced with its own rays and stream and added with its share. */
#ifndef IRIS_SPHEROID_H
#define IRIS_SPHEROID_H

#include <stdint.h>

#include "buckets.h"
#include "droplet.h"
#include "dropshape.h"

#define SPHEROID_PHI_BINS 36 /* tablegen's φ bins: 5 deg each over 0..180 deg */
#define SPHEROID_PHI_MAX 360  /* most φ bins a trace takes */
#define SPHEROID_POPULATIONS_MAX 64 /* drop populations one table mixes */
#define SPHEROID_DEFAULT_RADII 16   /* radius nodes of a distribution of non-spherical drops */

/* sphere: no shape options; spheroid: axis ratio, canting; beard-chuang: Beard & Chuang's
 * equilibrium outline of each drop size (dropshape.h), its axis vertical. */
typedef enum { SPHEROID_SHAPE_SPHERE, SPHEROID_SHAPE_SPHEROID, SPHEROID_SHAPE_BEARD_CHUANG } SpheroidShape;
static const char *const spheroid_shape_names[3] = { "sphere", "spheroid", "beard-chuang" };
/* Where a spheroid's axis ratio comes from: one value, a mixture of populations
 * (--axis-ratio A1:F1,...), or each drop size's Beard-Chuang value. */
typedef enum { SPHEROID_AXIS_FIXED, SPHEROID_AXIS_MIXTURE, SPHEROID_AXIS_BEARD_CHUANG } SpheroidAxisRule;
static const char *const spheroid_axis_rule_names[3] = { "fixed", "mixture", "beard-chuang" };

typedef struct {
    SpheroidShape shape;
    double axis_ratio;        /* vertical over horizontal semi-axis (SPHEROID_AXIS_FIXED) */
    SpheroidAxisRule axis_rule;
    int npop;                 /* SPHEROID_AXIS_MIXTURE: the populations' axis ratios and */
    double pop_axis_ratio[SPHEROID_POPULATIONS_MAX];
    double pop_share[SPHEROID_POPULATIONS_MAX]; /* shares of the scattering cross-section */
    double sun_elevation_deg; /* the sun above the horizon, deg */
    double cant_deg;          /* σ of each horizontal component of the axis's tilt, deg (0: vertical) */
} SpheroidSpec;

/* One population of identical drops in a table's mixture: a spheroid (axis ratio 1: a
 * sphere through the same tracer) or a Beard-Chuang outline with its shadow in the
 * table's sunlight (dropshape.h), its share of the rain's scattering cross-section and
 * the rays it is traced with. */
typedef struct {
    SpheroidShape shape;      /* SPHEROID_SHAPE_SPHEROID or SPHEROID_SHAPE_BEARD_CHUANG */
    double axis_ratio;        /* spheroid's; an outline's own (height over width) */
    double radius_um;         /* the equal-volume radius it stands for (0: any size) */
    double weight;            /* share of the scattering cross-section; they sum to 1 */
    uint64_t rays;
    DropOutline outline;      /* beard-chuang */
    double shadow_rho[DROPSHAPE_PSI_BINS]; /* beard-chuang: its shadow, covered (dropshape_shadow) */
} SpheroidPopulation;

typedef struct {
    DropletParams ray;  /* wavelength, orders, rays per band (all φ together), seed */
    SpheroidSpec spec;  /* the sun's elevation, canting; without populations, the drop */
    int nphi;           /* φ bins over 0..180 deg, 1..SPHEROID_PHI_MAX */
    const SpheroidPopulation *pop; /* [npop] the mixture traced; NULL: spec's one spheroid */
    int npop;
    int wave;           /* 1: each population of a size gets its bows' interference (spheroid_wave.h) */
} SpheroidParams;

/* The table split by φ: slice j holds φ in [j, j + 1) · 180 / nphi deg, its energies
 * times nphi, so that droplet_phase(&slice[j], ...) is p(θ, φ) in 1/sr (normalized as the
 * whole table: ∫ p dΩ = 1 over the sphere of directions) and the slices' mean is the
 * φ-average, the table of the same drops seen all round the bow. */
typedef struct {
    int nphi;
    DropletTable *slice;      /* [nphi] */
    double worst_ray_error;   /* largest |power a ray handed out / its incident power − 1| */
    uint64_t total_reflections; /* internal hits past the critical angle */
    uint64_t trapped;         /* rays let go after DROPLET_TAIL_MAX_ORDERS reflections */
    uint64_t missed;          /* Beard-Chuang rays through the shadow's cover that miss the drop */
    uint64_t unconverged;     /* Beard-Chuang crossings the root finding left unfinished */
} SpheroidSlices;

/* Traces one band into *mean (the φ-average, a table like droplet_trace's) and *s: each
 * population with its own rays and random stream (population 0 the band's own, so a
 * mixture of one is that population's table to the bit), scaled by its weight.
 * Returns 0, or -1 when out of memory or nphi is out of range (both left empty). */
int spheroid_trace(DropletTable *mean, SpheroidSlices *s, const BucketLayout *b, const SpheroidParams *p);
/* The solar disc (sun.h) on every slice, in θ, and *mean made their mean again. Returns
 * the largest rescaling (sun_disc_blur's), or -1 when out of memory. */
double spheroid_sun_blur(DropletTable *mean, SpheroidSlices *s, const BucketLayout *b, double diameter_deg);
void spheroid_free(SpheroidSlices *s);

double spheroid_phi_lo_deg(const SpheroidSlices *s, int j);
double spheroid_phi_hi_deg(const SpheroidSlices *s, int j);

#endif
