/* mie.h — Lorenz–Mie scattering by a homogeneous sphere (first step of the wave-optics
 * issue; not yet used by tablegen's tables).
 *
 * Conventions of Bohren & Huffman (1983): relative index m = n + i kappa (kappa >= 0),
 * size parameter x = 2 pi r / lambda. The series is summed to Wiscombe's (1980) number of
 * terms; the logarithmic derivative D_n(mx) comes from downward recurrence, which is
 * stable for any n, so the code stays accurate up to x ~ 1e4 and beyond. */
#ifndef IRIS_MIE_H
#define IRIS_MIE_H

#include <complex.h>

typedef struct {
    double x;
    double complex m;
    int nterms;
    double complex *a, *b;   /* [nterms], a[k] is a_{k+1} */
    double qext, qsca, qback, g;
} MieSphere;

/* Wiscombe's criterion for the number of series terms. */
int mie_terms(double x);
/* Computes the coefficients and efficiencies. Returns 0, or -1 for x <= 0, x > 1e6 or
 * no memory. */
int mie_sphere(MieSphere *s, double complex m, double x);
void mie_free(MieSphere *s);
/* Scattering amplitudes S1 (perpendicular) and S2 (parallel) at cos(theta) = mu. */
void mie_amplitudes(const MieSphere *s, double mu, double complex *s1, double complex *s2);
/* Unpolarized phase function at mu, per steradian: (|S1|^2 + |S2|^2) / (2 pi x^2 Qsca),
 * which integrates to 1 over the sphere. */
double mie_phase(const MieSphere *s, double mu);

#endif
