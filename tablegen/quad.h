/* quad.h — Gauss–Legendre quadrature, shared by the wave-optics bin integrals, the
 * Airy bows and the drop-size averages. */
#ifndef IRIS_QUAD_H
#define IRIS_QUAD_H

#define QUAD_MAX_ORDER 64

/* Nodes t[k] and weights w[k] of the n-point rule on [-1, 1], 1 <= n <= QUAD_MAX_ORDER.
 * Exact for polynomials of degree 2n - 1. Returns 0, or -1 for n out of range. */
int quad_gauss_legendre(int n, double *t, double *w);

#endif
