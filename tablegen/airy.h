/* airy.h — Airy's theory of the rainbow (Airy 1838; van de Hulst 1957, §13.2).
 *
 * Near the rainbow angle of order k (k internal reflections) the wavefront leaving the
 * drop is cubic, and the far field is the Airy function: the energy per radian of
 * scattering angle is K Ai²(−z), with z = γ Δ, Δ the angle from Descartes' ray towards
 * the lit side (rad), γ = x^(2/3) (2 / D'')^(1/3), x = 2πa/λ and D'' = d²D/db² the
 * curvature of the deviation D against impact parameter b (radius 1) at the rainbow ray.
 * K is fixed by matching the two geometric rays far on the lit side, where the mean of
 * Ai²(−z) is 1 / (2π √z): K = 8π T b_R √γ / √(2 D''), T the Fresnel factor
 * (1 − R)² R^k of the polarization at the rainbow ray.
 *
 * Valid where the deviation is quadratic in b, i.e. within a few degrees of the bow, and
 * for large drops: the theory neglects the change of amplitude across the wavefront and
 * the curvature of the drop surface, so it places the bows of drops below ~50 µm wrongly
 * (tests/test_wave.c measures it against Mie). The same neglect makes its polarization
 * approximate: each polarization gets the rainbow ray's Fresnel factor T, so p's fringes are
 * s's, while in Mie theory p's supernumeraries fall on s's minima (the inner ray passes
 * Brewster's angle 0.8 deg inside the bow at 550 nm; tests/test_wave.c prints both). */
#ifndef IRIS_AIRY_H
#define IRIS_AIRY_H

/* The Airy function Ai(z), absolute error below 1e-9 for all real z. */
double airy_ai(double z);

typedef struct {
    int k;              /* internal reflections */
    double theta_deg;   /* Descartes' scattering angle, 0 = forward */
    int lit_sign;       /* +1: geometric rays exist for θ > θ_R (primary); −1: θ < θ_R */
    double b;           /* impact parameter of the rainbow ray, radius 1 */
    double d2;          /* D'' at the rainbow ray, rad */
    double t[2];        /* Fresnel factor (1 − R)² R^k, s then p */
} AiryBow;

/* The rainbow ray of order k ≥ 1 in water of index n. */
AiryBow airy_bow(double n, int k);
/* γ of the bow for size parameter x, 1/rad. */
double airy_gamma(const AiryBow *w, double x);
/* Energy fraction per radian at angle delta (rad, towards the lit side) for pol (0 s, 1 p). */
double airy_energy_density(const AiryBow *w, double x, double delta, int pol);
/* The same two geometric rays in the quadratic approximation: 4 T b / √(2 D'' Δ) on the
 * lit side, 0 on the dark side; ∫ over [d0, d1] (rad). */
double airy_geometric_energy(const AiryBow *w, double d0, double d1, int pol);

#endif
