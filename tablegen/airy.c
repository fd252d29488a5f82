/* airy.c — the Airy function and its derivative; Airy's rainbow near a bow of order k, s and p. */
#include "airy.h"

#include <math.h>

#include "droplet.h"
#include "../common/fresnel.h"

#include "../common/maths.h"
#define AI0 0.355028053887817239   /* Ai(0) */
#define AIP0 0.258819403792806798  /* −Ai'(0) */

/* Maclaurin series of Ai (deriv 0) or Ai' (deriv 1); used on [−8, 5], where cancellation
 * costs at most ~1e-10. Ai = Ai(0) f − |Ai'(0)| g, f = Σ 3^k (1/3)_k z^3k / (3k)!,
 * g = Σ 3^k (2/3)_k z^(3k+1) / (3k+1)!, summed term by term, or their derivatives. */
static double ai_series(double z, int deriv)
{
    double z3 = z * z * z, f, g, tf, tg;
    if (deriv) { /* f' = z²/2 + …, g' = 1 + … */
        f = tf = 0.5 * z * z;
        g = tg = 1.0;
    } else {
        f = tf = 1.0;
        g = tg = z;
    }
    for (int k = 0; k < 200; k++) {
        if (deriv) { /* tf: f's term k + 1 → k + 2, tg: g's term k → k + 1 */
            tf *= z3 / ((3 * k + 3) * (3 * k + 5));
            tg *= z3 / ((3 * k + 1) * (3 * k + 3));
        } else {
            tf *= z3 / ((3 * k + 2) * (3 * k + 3));
            tg *= z3 / ((3 * k + 3) * (3 * k + 4));
        }
        f += tf;
        g += tg;
        if (fabs(tf) + fabs(tg) < 1e-17 * (fabs(f) + fabs(g)))
            break;
    }
    return AI0 * f - AIP0 * g;
}

/* Coefficients u_k (deriv 0) or v_k = −(6k + 1)/(6k − 1) u_k (deriv 1) of the asymptotic
 * expansions of Ai and Ai' (Abramowitz & Stegun 10.4.58; DLMF 9.7.2). */
static double uv_coef(int k, int deriv)
{
    double u = 1.0;
    for (int j = 1; j <= k; j++)
        u *= (6.0 * j - 5) * (6.0 * j - 3) * (6.0 * j - 1) / ((2.0 * j - 1) * 216.0 * j);
    return deriv && k > 0 ? -(6.0 * k + 1) / (6.0 * k - 1) * u : u;
}

/* Sum of the asymptotic series in 1/zeta, stopped at its smallest term. */
static void asym_sums(double zeta, int alternate, int deriv, double *p, double *q)
{
    double sp = 0, sq = 0, last = INFINITY;
    for (int k = 0; k < 40; k++) {
        double term = uv_coef(k, deriv) / pow(zeta, k);
        if (fabs(term) > last)
            break;
        last = fabs(term);
        if (alternate) { /* oscillatory side: P = Σ (−1)^j c_2j ζ^−2j, Q = Σ (−1)^j c_2j+1 ζ^−2j−1 */
            double s = ((k / 2) % 2) ? -1.0 : 1.0;
            if (k % 2)
                sq += s * term;
            else
                sp += s * term;
        } else { /* decaying side: Σ (−1)^k c_k ζ^−k */
            sp += (k % 2 ? -1.0 : 1.0) * term;
        }
    }
    *p = sp;
    *q = sq;
}

/* Ai (deriv 0) or Ai' (deriv 1): the series near 0, else the asymptotic forms (DLMF 9.7.5,
 * 9.7.6, 9.7.9, 9.7.11), ζ = (2/3)|z|^(3/2):
 *   Ai(z)  ~  e^−ζ P / (2√π z^¼),         Ai(−a)  ~ (sin(ζ + π/4) P − cos(ζ + π/4) Q) / (√π a^¼),
 *   Ai'(z) ~ −e^−ζ P z^¼ / (2√π),         Ai'(−a) ~ −(cos(ζ + π/4) P + sin(ζ + π/4) Q) a^¼ / √π. */
static double airy_ai_or_derivative(double z, int deriv)
{
    if (z >= -8.0 && z <= 5.0)
        return ai_series(z, deriv);
    double a = fabs(z), zeta = 2.0 / 3.0 * a * sqrt(a), p, q;
    if (z > 0) {
        asym_sums(zeta, 0, deriv, &p, &q);
        if (deriv)
            return -exp(-zeta) * pow(a, 0.25) / (2.0 * sqrt(PI)) * p;
        return exp(-zeta) / (2.0 * sqrt(PI) * pow(a, 0.25)) * p;
    }
    asym_sums(zeta, 1, deriv, &p, &q);
    double ph = zeta + PI / 4;
    if (deriv)
        return -(cos(ph) * p + sin(ph) * q) * pow(a, 0.25) / sqrt(PI);
    return (sin(ph) * p - cos(ph) * q) / (sqrt(PI) * pow(a, 0.25));
}

double airy_ai(double z)
{
    return airy_ai_or_derivative(z, 0);
}

double airy_aip(double z)
{
    return airy_ai_or_derivative(z, 1);
}

/* The wave's amplitude on the outgoing wavefront per unit impact parameter b, for order k
 * and polarization pol: its square is the incident power 2b db (per unit cross-section π)
 * times the Fresnel factor, √(2b) (1 − r²) r^k with r the interface's amplitude coefficient
 * at incidence sin i = b (t t' = 1 − r², and r' = −r inside, a constant sign). For p it
 * changes sign where the internal reflection passes Brewster's angle. */
static double path_amplitude(double n, int k, double b, int pol)
{
    FresnelAmplitude f = fresnel_amplitude(sqrt(1.0 - b * b), n);
    double r = pol ? f.ap : f.as;
    return sqrt(2.0 * b) * (1.0 - r * r) * pow(r, k);
}

#define AIRY_DB 1e-5 /* step of the amplitude's central difference in b */

AiryBow airy_bow(double n, int k)
{
    AiryBow w;
    DescartesRay d = droplet_descartes(n, k);
    double dev = fmod(d.deviation, 2.0 * PI);
    w.k = k;
    w.lit_sign = dev <= PI ? 1 : -1;
    w.theta_deg = (dev <= PI ? dev : 2.0 * PI - dev) * 180.0 / PI;
    w.b = sin(d.incidence);
    double b = w.b, ci = cos(d.incidence), cr = cos(d.refraction);
    /* D(b) = 2(i − r) + k(π − 2r), sin i = b, sin r = b / n:
     * D''  = 2b / cos³i − 2(k + 1) b / (n³ cos³r),
     * D''' = 2(1 + 2b²) / cos⁵i − 2(k + 1)(n² + 2b²) / (n⁵ cos⁵r). */
    double d2 = 2.0 * b / (ci * ci * ci) - 2.0 * (k + 1) * b / (n * n * n * cr * cr * cr);
    double d3 = 2.0 * (1 + 2 * b * b) / pow(ci, 5) - 2.0 * (k + 1) * (n * n + 2 * b * b) / pow(n * cr, 5);
    w.d2 = fabs(d2);
    FresnelReflectance f = fresnel_dielectric(ci, n);
    w.t[0] = (1 - f.rs) * (1 - f.rs) * pow(f.rs, k);
    w.t[1] = (1 - f.rp) * (1 - f.rp) * pow(f.rp, k);
    for (int pol = 0; pol < 2; pol++) {
        double a = path_amplitude(n, k, b, pol);
        double da = (path_amplitude(n, k, b + AIRY_DB, pol) - path_amplitude(n, k, b - AIRY_DB, pol)) /
                    (2.0 * AIRY_DB);
        w.amp[pol] = a;
        w.slope[pol] = da - a * d3 / (6.0 * d2); /* the amplitude's slope and the rays' divergence (airy.h) */
    }
    return w;
}

double airy_gamma(const AiryBow *w, double x)
{
    return pow(x, 2.0 / 3.0) * cbrt(2.0 / w->d2);
}

double airy_energy_density(const AiryBow *w, double x, double delta, int pol)
{
    double g = airy_gamma(w, x), a0 = w->amp[pol], a1 = w->slope[pol] * g / x;
    double ai = airy_ai(-g * delta), aip = airy_aip(-g * delta);
    return 4.0 * PI * sqrt(g) / sqrt(2.0 * w->d2) * (a0 * a0 * ai * ai + a1 * a1 * aip * aip);
}

double airy_geometric_energy(const AiryBow *w, double d0, double d1, int pol)
{
    d0 = fmax(d0, 0.0);
    d1 = fmax(d1, 0.0);
    double a0 = w->amp[pol], a1 = w->slope[pol];
    /* 2 (a0² + 2 a1² Δ / D'') / √(2 D'' Δ), integrated */
    return 2.0 / sqrt(2.0 * w->d2) *
           (2.0 * a0 * a0 * (sqrt(d1) - sqrt(d0)) + 4.0 * a1 * a1 / (3.0 * w->d2) * (d1 * sqrt(d1) - d0 * sqrt(d0)));
}
