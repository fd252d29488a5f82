/* sizes.h — drop-size distributions and the radius quadrature that averages over them.
 *
 * A distribution is a number density n(r) per unit radius (any normalization). Tables
 * average the phase function over it with weights n(r) · C_sca(r) (wave.c); this module
 * only places the radii and their number weights.
 *   single            every drop has radius R
 *   gamma             Hansen & Travis (1974): n ∝ r^((1 − 3v)/v) exp(−r / (R v)),
 *                     R the effective (area-weighted mean) radius, v the effective variance
 *   lognormal         n ∝ (1/r) exp(−(ln r − ln R)² / (2 s²)), R the median radius, s = width
 *   marshall-palmer   Marshall & Palmer (1948): N(D) = 8000 m⁻³ mm⁻¹ exp(−Λ D),
 *                     Λ = 4.1 R^−0.21 mm⁻¹ for rain rate R in mm/h (D = 2r) */
#ifndef IRIS_SIZES_H
#define IRIS_SIZES_H

typedef enum { SIZES_SINGLE, SIZES_GAMMA, SIZES_LOGNORMAL, SIZES_MARSHALL_PALMER } SizesKind;

typedef struct {
    SizesKind kind;
    double radius_um;       /* single: radius; gamma: effective radius; lognormal: median */
    double width;           /* gamma: effective variance v; lognormal: s (of ln r) */
    double rain_rate_mm_h;  /* marshall-palmer */
    double r_min_um, r_max_um;  /* the radii integrated over; 0 = from the distribution */
    int nodes;              /* radius quadrature points (not for single) */
} SizesSpec;

typedef struct {
    int count;
    double *radius_um;
    double *number;   /* relative number of drops each node stands for; sums to 1 */
    double lo_um, hi_um;
} SizesNodes;

extern const char *const sizes_names[4];

/* Places the quadrature radii: log-spaced over the range where n(r) r² (the drops' share
 * of cross-section) is above 1e-5 of its peak, clipped to r_min..r_max, trapezoid weights
 * in ln r. Returns NULL, or a static message on bad parameters or no memory. */
const char *sizes_nodes(const SizesSpec *s, SizesNodes *out);
void sizes_free(SizesNodes *n);

/* Default radius quadrature: each drop's phase function ripples with its size parameter
 * x = 2πr/λ (period ~1.5); where that ripple is coarser than the bins (x below
 * SIZES_RIPPLE_X_MAX), only the radius quadrature averages it, so neighbouring radii must
 * differ in x by at most SIZES_RIPPLE_DX, with at most SIZES_RADII_MAX radii. */
#define SIZES_RIPPLE_DX 1.5
#define SIZES_RIPPLE_X_MAX 2000.0
#define SIZES_RADII_MAX 400

/* The radius nodes a distribution needs at the shortest wavelength lambda_min_nm: at
 * least s->nodes, more where the ripple asks (single drops: s->nodes). Returns NULL, or
 * a static message as sizes_nodes does. */
const char *sizes_ripple_nodes(const SizesSpec *s, double lambda_min_nm, int *nodes);

#endif
