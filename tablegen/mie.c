/* mie.c — the Lorenz–Mie series: coefficients a_n, b_n, efficiencies, amplitudes. */
#include "mie.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/maths.h"

int mie_terms(double x)
{
    double c = cbrt(x);
    double n = x < 8 ? x + 4 * c + 1 : x < 4200 ? x + 4.05 * c + 2 : x + 4 * c + 2;
    return (int)n;
}

/* D_n(z) = psi_n'(z) / psi_n(z) for n = 0 .. n_max - 1, by downward recurrence from D = 0
 * far above n_max. The start must clear the turning point n ~ |z| by a margin growing
 * like |z|^(1/3): with only max(n_max, |z|) + 15, water drops at x = 100 and 1e4 missed
 * Wiscombe's Qsca in the 5th and 3rd digit (the start error had not yet died out). */
static double complex *log_derivative(double complex z, int n_max)
{
    int start = (int)(fmax(n_max, cabs(z)) + 15 + 4 * cbrt(cabs(z)));
    double complex *d = malloc(sizeof *d * (size_t)n_max), dn = 0;
    if (!d)
        return NULL;
    for (int n = start; n > 0; n--) {
        dn = n / z - 1.0 / (dn + n / z); /* now D_{n-1} */
        if (n - 1 < n_max)
            d[n - 1] = dn;
    }
    return d;
}

int mie_sphere(MieSphere *s, double complex m, double x)
{
    memset(s, 0, sizeof *s);
    if (!(x > 0) || x > 1e6)
        return -1;
    int nt = mie_terms(x);
    double complex *d = log_derivative(m * x, nt + 1);
    s->a = malloc(sizeof *s->a * (size_t)nt);
    s->b = malloc(sizeof *s->b * (size_t)nt);
    if (!d || !s->a || !s->b) {
        free(d);
        mie_free(s);
        return -1;
    }
    s->x = x;
    s->m = m;
    s->nterms = nt;
    /* Riccati–Bessel psi_n(x) and xi_n(x) = psi_n - i chi_n, upward from n = -1, 0. */
    double psi0 = cos(x), psi1 = sin(x);
    double complex xi0 = cos(x) + I * sin(x), xi1 = sin(x) - I * cos(x);
    double qext = 0, qsca = 0;
    double complex back = 0;
    for (int n = 1; n <= nt; n++) {
        double psi = (2 * n - 1) / x * psi1 - psi0;
        double complex xi = (2 * n - 1) / x * xi1 - xi0;
        double complex da = d[n] / m + n / x, db = m * d[n] + n / x;
        double complex an = (da * psi - psi1) / (da * xi - xi1);
        double complex bn = (db * psi - psi1) / (db * xi - xi1);
        s->a[n - 1] = an;
        s->b[n - 1] = bn;
        qext += (2 * n + 1) * creal(an + bn);
        qsca += (2 * n + 1) * (creal(an * conj(an)) + creal(bn * conj(bn)));
        back += (2 * n + 1) * (n % 2 ? -1.0 : 1.0) * (an - bn);
        psi0 = psi1;
        psi1 = psi;
        xi0 = xi1;
        xi1 = xi;
    }
    double gq = 0;
    for (int n = 1; n <= nt; n++) {
        double complex an = s->a[n - 1], bn = s->b[n - 1];
        gq += (2.0 * n + 1) / (n * (n + 1.0)) * creal(an * conj(bn));
        if (n < nt)
            gq += n * (n + 2.0) / (n + 1.0) * creal(an * conj(s->a[n]) + bn * conj(s->b[n]));
    }
    s->qext = 2 / (x * x) * qext;
    s->qsca = 2 / (x * x) * qsca;
    s->qback = creal(back * conj(back)) / (x * x);
    s->g = 4 / (x * x) * gq / s->qsca;
    free(d);
    return 0;
}

void mie_free(MieSphere *s)
{
    free(s->a);
    free(s->b);
    memset(s, 0, sizeof *s);
}

void mie_amplitudes(const MieSphere *s, double mu, double complex *s1, double complex *s2)
{
    /* Angular functions pi_n, tau_n by upward recurrence (Bohren & Huffman 4.47). */
    double pi0 = 0, pi1 = 1;
    double complex a1 = 0, a2 = 0;
    for (int n = 1; n <= s->nterms; n++) {
        double tau = n * mu * pi1 - (n + 1) * pi0;
        double f = (2.0 * n + 1) / (n * (n + 1.0));
        a1 += f * (s->a[n - 1] * pi1 + s->b[n - 1] * tau);
        a2 += f * (s->a[n - 1] * tau + s->b[n - 1] * pi1);
        double pi2 = ((2.0 * n + 1) * mu * pi1 - (n + 1.0) * pi0) / n;
        pi0 = pi1;
        pi1 = pi2;
    }
    *s1 = a1;
    *s2 = a2;
}

double mie_phase(const MieSphere *s, double mu)
{
    double complex s1, s2;
    mie_amplitudes(s, mu, &s1, &s2);
    double i = creal(s1 * conj(s1)) + creal(s2 * conj(s2));
    return i / (2 * PI * s->x * s->x * s->qsca);
}
