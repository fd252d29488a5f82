/* quad.c — Gauss–Legendre nodes by Newton's method on P_n (Golub–Welsch not needed at n ≤ 64). */
#include "quad.h"

#include <math.h>

#include "../common/maths.h"

int quad_gauss_legendre(int n, double *t, double *w)
{
    if (n < 1 || n > QUAD_MAX_ORDER)
        return -1;
    for (int i = 0; i < (n + 1) / 2; i++) {
        double z = cos(PI * (i + 0.75) / (n + 0.5)), dp = 1.0;
        for (int it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = z;   /* P_0, P_1, then upward to P_n */
            for (int k = 2; k <= n; k++) {
                double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (z * p1 - p0) / (z * z - 1.0);
            double dz = p1 / dp;
            z -= dz;
            if (fabs(dz) < 1e-15)
                break;
        }
        t[i] = -z;
        t[n - 1 - i] = z;
        w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    return 0;
}
