/* cie.h — CIE 1931 colorimetry for Iris: the observer and illuminant tables, per-band
 * weights (CMF × illuminant integrated over each band's interval), and the XYZ → linear
 * sRGB matrix. tablegen (RGB → spectrum bases) and the compositor both use this module,
 * so a band's colour is computed in exactly one place. */
#ifndef IRIS_CIE_H
#define IRIS_CIE_H

#include <stddef.h>

#include "bands.h"

/* A function of wavelength tabulated every 1 nm from lambda0_nm; up to 3 components. */
typedef struct {
    int n, ncomp;
    double lambda0_nm;
    double *v; /* [n][ncomp] */
} CieTable;

/* Reads a "wavelength,c1[,c2,c3]" CSV with a header line and 1 nm spacing. Returns 0, or
 * -1 with a one-line reason in err. */
int cie_load(CieTable *t, const char *path, int ncomp, char *err, size_t errlen);
/* The same from text in memory (the fuzz target's entry). */
int cie_parse(CieTable *t, const char *text, size_t len, int ncomp, char *err, size_t errlen);
/* The equal-energy illuminant E (1 everywhere) over the range of another table. */
int cie_illuminant_e(CieTable *t, const CieTable *like);
void cie_free(CieTable *t);

/* ∫_lo^hi cmf_c(λ) · illum(λ) dλ for c = x, y, z (trapezoid on the 1 nm grid, with
 * linear interpolation at fractional edges). */
void cie_band_xyz(const CieTable *cmf, const CieTable *illum, double lo_nm, double hi_nm,
                  double xyz[3]);

/* weights[k] = XYZ of band k, scaled so that a reflector of 1 in every band has Y = 1.
 * Returns 0, or -1 if the bands reach outside either table. */
int cie_band_weights(const CieTable *cmf, const CieTable *illum, const BandSet *bands,
                     double (*weights)[3]);

/* XYZ → linear sRGB for sRGB's primaries (ITU-R BT.709) and the given white, so that the
 * white maps exactly to (1, 1, 1). Iris passes the band set's own D65 white. */
void cie_srgb_matrix(const double white_xyz[3], double m[3][3]);

/* sRGB's (BT.709) primaries, CIE xy: R, G, B. */
extern const double cie_srgb_primaries[3][2];

#endif
