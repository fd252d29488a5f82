/* fresnel.h — Fresnel power reflectance of a dielectric interface, s and p kept apart. */
#ifndef IRIS_FRESNEL_H
#define IRIS_FRESNEL_H

typedef struct {
    double rs; /* power reflectance, s (TE) polarization */
    double rp; /* power reflectance, p (TM) polarization */
} FresnelReflectance;

/* Light in a medium of index 1 hits a medium of relative index eta at incidence
 * angle with cosine cos_i. Returns R_s, R_p (T = 1 - R). By Stokes' relations the
 * reflectance from inside at the refracted angle is the same, which the droplet
 * tracer relies on for every internal bounce. */
FresnelReflectance fresnel_dielectric(double cos_i, double eta);

#endif
