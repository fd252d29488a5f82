/* fresnel.c — Fresnel amplitude coefficients squared, written in the cosine form. */
#include "fresnel.h"

#include <math.h>

FresnelReflectance fresnel_dielectric(double cos_i, double eta)
{
    FresnelReflectance f;
    double sin2_i = 1.0 - cos_i * cos_i;
    double sin2_t = sin2_i / (eta * eta);
    if (sin2_t >= 1.0) { /* total internal reflection: cannot happen entering water */
        f.rs = f.rp = 1.0;
        return f;
    }
    double cos_t = sqrt(1.0 - sin2_t);
    double as = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    double ap = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    f.rs = as * as;
    f.rp = ap * ap;
    return f;
}
