/* fresnel.c — Fresnel amplitude coefficients and their squares, written in the cosine form. */
#include "fresnel.h"

#include <complex.h>
#include <math.h>

FresnelAmplitude fresnel_amplitude(double cos_i, double eta)
{
    FresnelAmplitude a;
    double sin2_i = 1.0 - cos_i * cos_i;
    double sin2_t = sin2_i / (eta * eta);
    if (sin2_t >= 1.0) { /* total internal reflection: cannot happen entering water */
        a.as = a.ap = 1.0;
        return a;
    }
    double cos_t = sqrt(1.0 - sin2_t);
    a.as = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    a.ap = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return a;
}

FresnelReflectance fresnel_dielectric(double cos_i, double eta)
{
    FresnelAmplitude a = fresnel_amplitude(cos_i, eta);
    FresnelReflectance f = { a.as * a.as, a.ap * a.ap };
    return f;
}

FresnelComplex fresnel_amplitude_complex(double cos_i, double eta)
{
    FresnelComplex c;
    double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
    c.total = sin2_t >= 1.0;
    if (!c.total) {
        FresnelAmplitude a = fresnel_amplitude(cos_i, eta);
        c.as = a.as;
        c.ap = a.ap;
        return c;
    }
    double kappa = sqrt(sin2_t - 1.0); /* cos t = i kappa */
    c.as = (cos_i - I * eta * kappa) / (cos_i + I * eta * kappa);
    c.ap = (eta * cos_i - I * kappa) / (eta * cos_i + I * kappa);
    return c;
}
