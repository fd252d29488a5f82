/* airy.h — Airy's theory of the rainbow (Airy 1838; van de Hulst 1957, §13.2), with the
 * amplitude's change across the wavefront that polarizes its fringes (Können & de Boer,
 * "Polarized rainbow", Appl. Opt. 18, 1961, 1979).
 *
 * Near the rainbow angle of order k (k internal reflections) the wavefront leaving the
 * drop is cubic, and the far field is the Airy function: the energy per radian of
 * scattering angle is K Ai²(−z), with z = γ Δ, Δ the angle from Descartes' ray towards
 * the lit side (rad), γ = x^(2/3) (2 / D'')^(1/3), x = 2πa/λ and D'' = d²D/db² the
 * curvature of the deviation D against impact parameter b (radius 1) at the rainbow ray.
 * K is fixed by matching the two geometric rays far on the lit side, where the mean of
 * Ai²(−z) is 1 / (2π √z): K = 4π a0² √γ / √(2 D''), a0² = 2 b_R T, T the Fresnel factor
 * (1 − R)² R^k of the polarization at the rainbow ray.
 *
 * The two rays at Δ leave the wavefront at b_R ± u, u ≈ √(2Δ / D''), with amplitudes that
 * differ: to first order in u they are a0 ± a1 u, a1 = dA/db − a0 D''' / (6 D''), where
 * A(b) = √(2b) (1 − r²) r^k is the path's signed amplitude (r the Fresnel amplitude
 * coefficient, which for p changes sign at Brewster's angle) and the D''' term is the two
 * rays' unequal divergence 1 / |dD/db| (the uniform approximation of Chester, Friedman &
 * Ursell to this order). The wave is then a0 Ai(−z) + i (a1 γ / x) Ai'(−z), its energy
 * K [Ai²(−z) + β² Ai'²(−z)], β = a1 γ / (a0 x): the two terms are in quadrature. Far on
 * the lit side that is the two rays' interference, whose fringes turn over where one of
 * a0 ± a1 u passes zero, from z = 1 / β² on. For s the two terms of a1 nearly cancel (a1 / a0
 * = 0.80, against 3.07 for dA/db alone, at 550 nm; β = 0.033 at 0.25 mm): s is Airy's bow
 * of one amplitude within 0.3 % of its peak. For p (a1 / a0 = 19.4) the inner ray meets the
 * back of the drop below Brewster's angle from z = 1.5 on at 0.25 mm (3.9 at 1 mm), and p's
 * supernumeraries fall on s's minima, as in Mie's theory; with one amplitude, the rainbow
 * ray's, they were s's (tests/unit/test_wave.c measures both against Mie at 0.25, 0.5 and 1 mm).
 *
 * Valid where the deviation is quadratic in b, i.e. within a few degrees of the bow, and for
 * large drops: the theory neglects the curvature of the drop surface and the higher orders
 * in u of the amplitude and of the wavefront, so it places the bows of drops below ~50 µm
 * wrongly (tests/unit/test_wave.c measures it against Mie). */
#ifndef IRIS_AIRY_H
#define IRIS_AIRY_H

/* The Airy function Ai(z) and its derivative Ai'(z), absolute error below 1e-9 for all
 * real z. */
double airy_ai(double z);
double airy_aip(double z);

typedef struct {
    int k;              /* internal reflections */
    double theta_deg;   /* Descartes' scattering angle, 0 = forward */
    int lit_sign;       /* +1: geometric rays exist for θ > θ_R (primary); −1: θ < θ_R */
    double b;           /* impact parameter of the rainbow ray, radius 1 */
    double d2;          /* D'' at the rainbow ray, rad */
    double t[2];        /* Fresnel factor (1 − R)² R^k, s then p */
    double amp[2];      /* a0: the wavefront's amplitude at b, √(2b T) with the sign of r^k */
    double slope[2];    /* a1: the two rays' amplitudes are a0 ± a1 u at b_R ± u (see above) */
} AiryBow;

/* The rainbow ray of order k ≥ 1 in water of index n. */
AiryBow airy_bow(double n, int k);
/* γ of the bow for size parameter x, 1/rad. */
double airy_gamma(const AiryBow *w, double x);
/* Energy fraction per radian at angle delta (rad, towards the lit side) for pol (0 s, 1 p). */
double airy_energy_density(const AiryBow *w, double x, double delta, int pol);
/* The same two geometric rays, of amplitudes a0 ± a1 u, in the quadratic approximation:
 * 2 (a0² + 2 a1² Δ / D'') / √(2 D'' Δ) on the lit side, 0 on the dark side; ∫ over
 * [d0, d1] (rad). */
double airy_geometric_energy(const AiryBow *w, double d0, double d1, int pol);

#endif
