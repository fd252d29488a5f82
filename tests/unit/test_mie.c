/* test_mie.c — the Lorenz–Mie module against published reference values, printed
 * precision: Wiscombe (1979, NCAR/TN-140, MIEV0 test cases) and Bohren & Huffman (1983,
 * appendix A). Agreement is required to one unit in the last printed digit. */
#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "../../tablegen/mie.h"
#include "../lib/tap.h"

#include "../../common/maths.h"

typedef struct {
    const char *source;
    double n, kappa, x;
    double qsca, g;     /* NAN where not published */
    double unit;        /* one unit in the last printed digit */
} Reference;

static const Reference refs[] = {
    { "Wiscombe case 9 (water)", 1.33, 1e-5, 1.0, 0.093923, 0.184517, 1e-6 },
    { "Wiscombe case 10 (water)", 1.33, 1e-5, 100.0, 2.096594, 0.868959, 1e-6 },
    { "Wiscombe case 11 (water, large x)", 1.33, 1e-5, 10000.0, 1.723857, 0.907840, 1e-6 },
    { "Wiscombe case 7", 0.75, 0, 10.0, 2.232265, 0.896473, 1e-6 },
    { "Wiscombe case 8 (large x)", 0.75, 0, 1000.0, 1.997908, 0.844944, 1e-6 },
    { "Wiscombe old case 1", 1.5, 0, 10.0, 2.8820, NAN, 1e-4 },
    { "Wiscombe old case 2", 1.5, 0, 100.0, 2.0944, NAN, 1e-4 },
    { "Wiscombe old case 3", 1.5, 0, 1000.0, 2.0139, NAN, 1e-4 },
};

static const char *gref(double g)
{
    static char buf[32];
    snprintf(buf, sizeof buf, "%.6f", g);
    return buf;
}

static void test_references(void)
{
    for (size_t k = 0; k < sizeof refs / sizeof refs[0]; k++) {
        const Reference *r = &refs[k];
        MieSphere s;
        if (!tap_ok(mie_sphere(&s, r->n + I * r->kappa, r->x) == 0, "%s: series computed", r->source))
            continue;
        double dq = fabs(s.qsca - r->qsca), dg = isnan(r->g) ? 0 : fabs(s.g - r->g);
        tap_ok(dq <= r->unit && dg <= r->unit,
               "%s, m = %g+%gi, x = %g: Qsca %.7f (ref %.*f), g %.7f (ref %s), %d terms", r->source, r->n,
               r->kappa, r->x, s.qsca, r->unit < 1e-5 ? 6 : 4, r->qsca, s.g, isnan(r->g) ? "not published" : gref(r->g),
               s.nterms);
        mie_free(&s);
    }
    /* Bohren & Huffman's example: m = 1.55, radius 0.525 um, lambda 0.6328 um. */
    MieSphere s;
    mie_sphere(&s, 1.55, 2 * PI * 0.525 / 0.6328);
    tap_ok(fabs(s.qext - 3.10543) <= 1e-5 && fabs(s.qsca - 3.10543) <= 1e-5 && fabs(s.qback - 2.92534) <= 1e-5 &&
               fabs(s.g - 0.63314) <= 1e-5,
           "Bohren & Huffman m = 1.55, x = 5.213: Qext %.5f Qsca %.5f Qback %.5f g %.5f (ref 3.10543 3.10543 2.92534 0.63314)",
           s.qext, s.qsca, s.qback, s.g);
    mie_free(&s);
}

/* Simpson over theta (the forward peak is ~1/x wide in theta, far narrower in mu): the
 * phase function must integrate to 1 over the sphere, and its mean cosine is g. */
static void test_normalization(double x)
{
    MieSphere s;
    mie_sphere(&s, 1.3343 + 0.0 * I, x);
    int n = 40000;
    double h = PI / n, sum = 0, sum_mu = 0;
    for (int k = 0; k <= n; k++) {
        double th = k * h, mu = cos(th), w = ((k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2)) * sin(th);
        double p = mie_phase(&s, mu);
        sum += w * p;
        sum_mu += w * p * mu;
    }
    double norm = 2 * PI * sum * h / 3, mean_mu = 2 * PI * sum_mu * h / 3;
    tap_ok(fabs(norm - 1) < 1e-6 && fabs(mean_mu - s.g) < 1e-6,
           "x = %g: phase integrates to 1 (%.8f) and its mean cosine is g (%.6f vs %.6f); Qext = Qsca for real m (%.2e)",
           x, norm, mean_mu, s.g, fabs(s.qext - s.qsca));
    mie_free(&s);
}

/* Rayleigh's limit (x << 1, Bohren & Huffman 5.2): the sphere is a dipole, S1 = -i x^3
 * (m^2 - 1)/(m^2 + 2) at every angle and S2 = S1 cos(theta), so s-polarized light is
 * isotropic and p-polarized light vanishes at 90 deg (polarization 1 there). The series
 * must agree to its first correction, of order x^2. */
static void test_rayleigh(double x)
{
    double m = 1.335;
    MieSphere s;
    if (!tap_ok(mie_sphere(&s, m, x) == 0, "x = %g: series computed", x))
        return;
    double complex want = -I * x * x * x * (m * m - 1) / (m * m + 2), s1, s2;
    double worst1 = 0, worst2 = 0;
    for (int deg = 0; deg <= 180; deg += 5) {
        double mu = cos(deg * PI / 180.0);
        mie_amplitudes(&s, mu, &s1, &s2);
        worst1 = fmax(worst1, cabs(s1 / want - 1));
        worst2 = fmax(worst2, cabs(s2 / s1 - mu));
    }
    mie_amplitudes(&s, 0.0, &s1, &s2);
    double i1 = creal(s1 * conj(s1)), i2 = creal(s2 * conj(s2)), dop = (i1 - i2) / (i1 + i2);
    tap_ok(worst1 < x * x && worst2 < x * x && dop > 1 - x * x,
           "Rayleigh limit, m = %g, x = %g (%d terms): S1 is the dipole's -i x^3 (m^2-1)/(m^2+2) within %.1e, "
           "S2/S1 is cos(theta) within %.1e (both < x^2 = %.1e), polarization at 90 deg %.8f",
           m, x, s.nterms, worst1, worst2, x * x, dop);
    mie_free(&s);
}

int main(void)
{
    tap_ok(mie_terms(100) == (int)(100 + 4.05 * cbrt(100) + 2), "Wiscombe's term count for x = 100 (%d)", mie_terms(100));
    test_references();
    test_normalization(10);
    test_normalization(100);
    test_rayleigh(0.01);
    test_rayleigh(0.05);
    return tap_done();
}
