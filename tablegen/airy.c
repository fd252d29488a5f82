/* airy.c — the Airy function and Airy's rainbow near a bow of order k. */
#include "airy.h"

#include <math.h>

#include "droplet.h"
#include "../common/fresnel.h"

#include "../common/maths.h"
#define AI0 0.355028053887817239   /* Ai(0) */
#define AIP0 0.258819403792806798  /* −Ai'(0) */

/* Maclaurin series; used on [−8, 5], where cancellation costs at most ~1e-10. */
static double ai_series(double z)
{
    double z3 = z * z * z, f = 1.0, g = z, tf = 1.0, tg = z;
    for (int k = 0; k < 200; k++) {
        tf *= z3 / ((3 * k + 2) * (3 * k + 3));
        tg *= z3 / ((3 * k + 3) * (3 * k + 4));
        f += tf;
        g += tg;
        if (fabs(tf) + fabs(tg) < 1e-17 * (fabs(f) + fabs(g)))
            break;
    }
    return AI0 * f - AIP0 * g;
}

/* Coefficients u_k of the asymptotic expansions (Abramowitz & Stegun 10.4.58). */
static double u_coef(int k)
{
    double u = 1.0;
    for (int j = 1; j <= k; j++)
        u *= (6.0 * j - 5) * (6.0 * j - 3) * (6.0 * j - 1) / ((2.0 * j - 1) * 216.0 * j);
    return u;
}

/* Sum of the asymptotic series in 1/zeta, stopped at its smallest term. */
static void asym_sums(double zeta, int alternate, double *p, double *q)
{
    double sp = 0, sq = 0, last = INFINITY;
    for (int k = 0; k < 40; k++) {
        double term = u_coef(k) / pow(zeta, k);
        if (term > last)
            break;
        last = term;
        if (alternate) { /* oscillatory side: P = Σ (−1)^j u_2j ζ^−2j, Q = Σ (−1)^j u_2j+1 ζ^−2j−1 */
            double s = ((k / 2) % 2) ? -1.0 : 1.0;
            if (k % 2)
                sq += s * term;
            else
                sp += s * term;
        } else { /* decaying side: Σ (−1)^k u_k ζ^−k */
            sp += (k % 2 ? -1.0 : 1.0) * term;
        }
    }
    *p = sp;
    *q = sq;
}

double airy_ai(double z)
{
    if (z >= -8.0 && z <= 5.0)
        return ai_series(z);
    double a = fabs(z), zeta = 2.0 / 3.0 * a * sqrt(a), p, q;
    if (z > 0) {
        asym_sums(zeta, 0, &p, &q);
        return exp(-zeta) / (2.0 * sqrt(PI) * pow(a, 0.25)) * p;
    }
    asym_sums(zeta, 1, &p, &q);
    double ph = zeta + PI / 4;
    return (sin(ph) * p - cos(ph) * q) / (sqrt(PI) * pow(a, 0.25));
}

AiryBow airy_bow(double n, int k)
{
    AiryBow w;
    DescartesRay d = droplet_descartes(n, k);
    double dev = fmod(d.deviation, 2.0 * PI);
    w.k = k;
    w.lit_sign = dev <= PI ? 1 : -1;
    w.theta_deg = (dev <= PI ? dev : 2.0 * PI - dev) * 180.0 / PI;
    w.b = sin(d.incidence);
    double ci = cos(d.incidence), cr = cos(d.refraction);
    /* D(b) = 2(i − r) + k(π − 2r): D'' = 2b / cos³i − 2(k + 1) b / (n³ cos³r). */
    w.d2 = fabs(2.0 * w.b / (ci * ci * ci) - 2.0 * (k + 1) * w.b / (n * n * n * cr * cr * cr));
    FresnelReflectance f = fresnel_dielectric(ci, n);
    w.t[0] = (1 - f.rs) * (1 - f.rs) * pow(f.rs, k);
    w.t[1] = (1 - f.rp) * (1 - f.rp) * pow(f.rp, k);
    return w;
}

double airy_gamma(const AiryBow *w, double x)
{
    return pow(x, 2.0 / 3.0) * cbrt(2.0 / w->d2);
}

double airy_energy_density(const AiryBow *w, double x, double delta, int pol)
{
    double g = airy_gamma(w, x);
    double kk = 8.0 * PI * w->t[pol] * w->b * sqrt(g) / sqrt(2.0 * w->d2);
    double ai = airy_ai(-g * delta);
    return kk * ai * ai;
}

double airy_geometric_energy(const AiryBow *w, double d0, double d1, int pol)
{
    d0 = fmax(d0, 0.0);
    d1 = fmax(d1, 0.0);
    return 4.0 * w->t[pol] * w->b / sqrt(2.0 * w->d2) * 2.0 * (sqrt(d1) - sqrt(d0));
}
