/* water.c — Huibers' dispersion formula for water, the only source of n(λ) in Iris. */
#include "water.h"

double water_index(double lambda_nm)
{
    double l2 = lambda_nm * lambda_nm;
    double l4 = l2 * l2;
    return 1.3199 + 6878.0 / l2 - 1.132e9 / l4 + 1.11e14 / (l4 * l2);
}
