/* section.h — the rainbow of a drop's plane section (issue 40's first part).
 *
 * A falling drop is flattened: a spheroid whose axis is vertical. The rays that make the
 * bow's top lie in its vertical section through the axis, an ellipse of semi-axes a
 * (across the axis) and c (along it), the sunlight coming in at the sun's elevation; the
 * rays of the bow's sides, under a low sun, lie in its equator, a circle of radius a. In a
 * plane section the rays stay in the plane, and the section's own rainbow ray, where the
 * scattering angle is stationary across the impact parameter, sets where the bow falls
 * and, through the curvature D'' of the angle against the impact parameter, Airy's
 * spacing of its supernumeraries (Fraser 1983, JOSA 73:1626: the flattening that moves the
 * top's bow outward as drops grow is what keeps a shower's supernumeraries in step there).
 *
 * section_ray traces one ray of impact parameter s (um, signed across the incident light)
 * through k internal reflections, in 2-D, with Snell's law and Fresnel's amplitudes at the
 * section's own local normals; section_bow finds the section's rainbow ray on one half of
 * the impact parameters and its D''; section_gamma is Airy's gamma for it, so that the
 * bow's maxima fall at z / gamma from the rainbow angle towards the lit side, z the maxima
 * of Ai²(−z) (1.0188, 3.2482, 4.8201, ...).
 *
 * At a = c this is the sphere's Descartes ray and airy.c's D'' (tests/unit/test_section.c);
 * against a wave calculation of its own (the Huygens–Fresnel integral over the exit
 * wavefront of an independent trace) the peaks of a 0.25 mm drop agree within 0.1 deg for
 * axis ratios 0.95 and 0.98. A plane section through the axis or the equator is exact for
 * the rays in it; others (the bow between top and side) are not plane for a spheroid. */
#ifndef IRIS_SECTION_H
#define IRIS_SECTION_H

typedef struct {
    double a_um, c_um; /* semi-axes across the drop's axis and along it */
    double elev_deg;   /* the incident light's elevation in the section (the sun's; 0: along a) */
    double n;          /* water's index */
    int k;             /* internal reflections, 1 (primary) or more */
} SectionDrop;

typedef struct {
    int ok;            /* 0: the ray misses, or does not leave after k reflections */
    double theta;      /* scattering angle between the incident and the exit direction, rad */
    double turn;       /* the exit direction's side: sign of the cross product incident x exit */
    double x[2], o[2]; /* exit point (um) and direction */
    double path_um;    /* optical path from the line through the drop's centre across the light */
    double amp[2];     /* the product of Fresnel's amplitude coefficients, s and p */
} SectionRay;

/* The plane section of a spheroid (semi-axes a_um across its vertical axis, c_um along it)
 * in which the sunlight (the sun elev_deg high) is scattered by theta_deg towards the bow at
 * azimuth phi_deg round the antisolar point (0: the bow's top, 90: its side, as the
 * observer sees it): the plane of the incident and the scattered direction through the
 * drop's centre, an ellipse, with its semi-axes and the light's elevation in it, and in
 * *turn the way (SectionRay's turn) the rays bound for that azimuth turn. Exact where the
 * plane is one of the spheroid's planes of symmetry (the top's and the bottom's vertical
 * section; the side's equator under a sun at the horizon): there the rays stay in it. */
SectionDrop section_of_spheroid(double a_um, double c_um, double elev_deg, double phi_deg, double theta_deg,
                                double n, int k, int *turn);


/* A ray's phase in the far field, k (L − x . o) at wavenumber k_um (rad/um): two rays that
 * leave in the same direction interfere with the difference of theirs. */
double section_far_phase(const SectionRay *r, double k_um);

/* The ray entering at impact parameter s (um from the centre, across the incident light;
 * positive on the side counter-clockwise of it). */
SectionRay section_ray(const SectionDrop *d, double s_um);

typedef struct {
    double s_um;       /* impact parameter of the rainbow ray */
    double theta_deg;  /* its scattering angle */
    double d2;         /* |d²theta / ds²| there, rad / um² */
    int lit;           /* +1: rays exist at angles above theta (primary), −1 below */
} SectionBow;

/* The rainbow ray of d on the half of impact parameters of sign SIDE (+1, −1): 0, or −1
 * when there is none (no stationary angle). */
int section_bow(const SectionDrop *d, int side, SectionBow *out);

/* section_bow on the half of d's impact parameters whose rainbow ray turns as TURN says
 * (section_of_spheroid's): 0, or −1 when neither half's does. */
int section_bow_turning(const SectionDrop *d, int turn, SectionBow *out);

/* Airy's gamma for the bow at wavelength lambda_um: (2 pi / lambda)^(2/3) (2 / d2)^(1/3),
 * 1/rad (airy.h, with D'' per unit length). */
double section_gamma(const SectionBow *w, double lambda_um);

/* The scattering angle (deg) of the bow's maximum at Ai²'s maximum z (1.0188: the bow;
 * 3.2482: its first supernumerary...) by the uniform approximation (Chester, Friedman &
 * Ursell 1957): where the phase difference of the two rays that leave at that angle, one
 * each side of the rainbow ray, k (L − x . o) of one minus the other's, is (4/3) z^(3/2).
 * Airy's theory takes that difference as (4/3) (gamma (theta − theta_R))^(3/2), which holds
 * near the rainbow ray only. NAN where there is no such angle within 6 deg of it. */
double section_maximum(const SectionDrop *d, const SectionBow *w, double z, double lambda_um);

#endif
