/* fresnel.h — Fresnel reflection of a dielectric interface, s and p kept apart: the
 * amplitude coefficients and the power reflectances, their squares. */
#ifndef IRIS_FRESNEL_H
#define IRIS_FRESNEL_H

typedef struct {
    double rs; /* power reflectance, s (TE) polarization */
    double rp; /* power reflectance, p (TM) polarization */
} FresnelReflectance;

typedef struct {
    double as; /* amplitude reflection coefficient, s: negative for every incidence */
    double ap; /* amplitude reflection coefficient, p: changes sign at Brewster's angle */
} FresnelAmplitude;

/* Light in a medium of index 1 hits a medium of relative index eta at incidence
 * angle with cosine cos_i. Returns r_s, r_p (real: no total reflection entering water;
 * past the critical angle, where they are complex, both are given as 1, their modulus). */
FresnelAmplitude fresnel_amplitude(double cos_i, double eta);

/* The same interface's R_s = r_s², R_p = r_p² (T = 1 - R). By Stokes' relations the
 * reflectance from inside at the refracted angle is the same (r' = −r), which the droplet
 * tracer relies on for every internal bounce. */
FresnelReflectance fresnel_dielectric(double cos_i, double eta);

/* The amplitudes where they may be complex: light inside water meeting air (eta < 1)
 * past the critical angle is totally reflected, |r_s| = |r_p| = 1, each with a phase of
 * its own (cos t = i sqrt(sin^2 t - 1)), so linear polarization turns elliptical. A sphere
 * never does this; a spheroid's skew rays do. Below the critical angle, fresnel_amplitude's. */
typedef struct {
    double _Complex as, ap;
    int total;  /* 1 past the critical angle: nothing is transmitted */
} FresnelComplex;
FresnelComplex fresnel_amplitude_complex(double cos_i, double eta);

#endif
