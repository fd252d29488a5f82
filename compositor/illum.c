/* illum.c — the bands' CIE weights under the illuminant and the XYZ → sRGB matrix
 * (illum.h). */
#include "illum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/cie.h"
#include "../common/colour.h"
#include "../common/home.h"
#include "../common/sunlight.h"
#include "status.h"

/* 0 when the illuminant is a light over the bands' range: nowhere negative, somewhere
 * positive; -1 negative somewhere, 1 zero everywhere (its white would be 0/0). */
static int illuminant_check(const CieTable *t, const BandSet *bands)
{
    double lo = bands->lo_nm[0], hi = bands->hi_nm[bands->count - 1], top = 0;
    for (int i = 0; i < t->n; i++) {
        double lam = t->lambda0_nm + i, v = t->v[(size_t)i * t->ncomp];
        if (lam < lo - 1 || lam > hi + 1)
            continue;
        if (!(v >= 0))
            return -1;
        top = fmax(top, v);
    }
    return top > 0 ? 0 : 1;
}

/* --illuminant sun: the direct sun's spectrum at --sun-elevation through --atmosphere's
 * air (common/sunlight.c, the model tablegen's Iris__Sunlight_Rgb comes from), and its
 * luminance relative to the sun above the air, which scales --sun. */
static int direct_sun(const CompositorOptions *o, const CieTable *cmf, const BandSet *bands, CieTable *illum,
                      Colour *col, char *err, size_t errlen)
{
    SunAtmosphere a;
    SunData *d = malloc(sizeof *d);
    if (!d)
        return snprintf(err, errlen, "out of memory"), -1;
    int rc = sunlight_read(o->atmosphere, &a, err, errlen);
    if (!rc)
        rc = sunlight_load(d, home_data(), err, errlen);
    if (!rc && sunlight_table(d, &a, o->sun_elevation_deg, cmf, bands, illum, &col->sun_scale) != 0) {
        snprintf(err, errlen, "the bands reach outside the CIE or sunlight tables");
        rc = -1;
    }
    free(d);
    if (!rc)
        snprintf(col->illum_name, sizeof col->illum_name,
                 "the direct sun %.2f deg high (turbidity %g, angstrom %g, ozone %g cm, water %g cm, %g km up; "
                 "luminance %.4g of the sun above the air)",
                 o->sun_elevation_deg, a.turbidity, a.angstrom, a.ozone_cm, a.water_cm, a.altitude_km, col->sun_scale);
    return rc;
}

/* The illuminant --illuminant names into *illum and its name into col->illum_name, checked
 * to be a light over the bands; 0, or non-zero with the reason in err. */
static int pick_illuminant(const CompositorOptions *o, const CieTable *cmf, const BandSet *bands, CieTable *illum,
                           Colour *col, char *err, size_t errlen)
{
    int rc = 0;
    if (strcmp(o->illuminant, "sun") == 0) {
        rc = direct_sun(o, cmf, bands, illum, col, err, errlen);
    } else if (strcmp(o->illuminant, "d65") == 0 || strcmp(o->illuminant, "D65") == 0) {
        rc = cie_load(illum, o->d65_path, 1, err, errlen);
        /* Iris's own table by its name in the data folder: no image holds a folder's path */
        const char *data = home_data(), *own = o->d65_path;
        size_t dn = strlen(data);
        if (!strncmp(own, data, dn) && own[dn] == '/')
            snprintf(col->illum_name, sizeof col->illum_name, "CIE D65 (Iris's data/%s)", own + dn + 1);
        else
            snprintf(col->illum_name, sizeof col->illum_name, "CIE D65 (%s)", own);
    } else if (strcmp(o->illuminant, "e") == 0 || strcmp(o->illuminant, "E") == 0) {
        rc = cie_illuminant_e(illum, cmf);
        snprintf(err, errlen, "out of memory");
        snprintf(col->illum_name, sizeof col->illum_name, "CIE E (equal energy)");
    } else {
        rc = cie_load(illum, o->illuminant, 1, err, errlen);
        snprintf(col->illum_name, sizeof col->illum_name, "%s", o->illuminant);
    }
    if (rc == 0 && (rc = illuminant_check(illum, bands)) != 0)
        snprintf(err, errlen, "'%s' is %s over the bands' %g-%g nm: a light's spectrum is positive somewhere "
                 "and nowhere negative (give a spectrum, or d65 or e)", o->illuminant,
                 rc < 0 ? "negative" : "zero everywhere", bands->lo_nm[0], bands->hi_nm[bands->count - 1]);
    return rc;
}

/* Each band's weights under the illuminant into col->xyz_w; the bands' D65 white, summed,
 * into col->white and the XYZ → sRGB matrix for it into col->m. */
static int band_weights(const CompositorOptions *o, const BandSet *bands, const CieTable *cmf, const CieTable *d65,
                        const CieTable *illum, Colour *col)
{
    int rc = 0;
    double (*white)[3] = malloc(sizeof *white * (size_t)bands->count);
    col->xyz_w = malloc(sizeof *col->xyz_w * (size_t)bands->count);
    if (!white || !col->xyz_w)
        rc = status_bad("out of memory");
    else if (cie_band_weights(cmf, d65, bands, white) != 0 || cie_band_weights(cmf, illum, bands, col->xyz_w) != 0)
        rc = status_bad("the bands in '%s' reach outside the CIE or illuminant tables", o->bands_path);
    if (!rc) {
        double w[3] = { 0, 0, 0 };
        for (int k = 0; k < bands->count; k++)
            for (int c = 0; c < 3; c++)
                w[c] += white[k][c];
        cie_srgb_matrix(w, col->m);
        memcpy(col->white, w, sizeof w);
    }
    free(white);
    return rc;
}

int illum_load(const CompositorOptions *o, const BandSet *bands, Colour *col)
{
    CieTable cmf, d65, illum = { 0 };
    char err[1024];
    if (cie_load(&cmf, o->cmf_path, 3, err, sizeof err) != 0)
        return status_bad("%s", err);
    if (cie_load(&d65, o->d65_path, 1, err, sizeof err) != 0) {
        cie_free(&cmf);
        return status_bad("%s", err);
    }
    col->sun_scale = 1.0;
    int rc = pick_illuminant(o, &cmf, bands, &illum, col, err, sizeof err);
    if (rc != 0)
        rc = status_bad("illuminant: %s", err);
    else
        rc = band_weights(o, bands, &cmf, &d65, &illum, col);
    cie_free(&cmf);
    cie_free(&d65);
    cie_free(&illum);
    return rc;
}

void illum_free(Colour *col)
{
    free(col->xyz_w);
    col->xyz_w = NULL;
}

/* --weights: each band's XYZ weight and its colour on a display, at its brightest. */
static int write_weights(const char *path, const BandSet *bands, const Colour *col)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return status_io("cannot write '%s': %s", path);
    fputs("index,lambda_nm,lo_nm,hi_nm,X,Y,Z,r,g,b\n", f);
    for (int k = 0; k < bands->count; k++) {
        double rgb[3];
        colour_xyz_to_srgb(col->m, col->xyz_w[k], rgb);
        double top = fmax(rgb[0], fmax(rgb[1], rgb[2]));
        fprintf(f, "%d,%g,%g,%g,%.9g,%.9g,%.9g,%.6f,%.6f,%.6f\n", k, bands->lambda_nm[k], bands->lo_nm[k],
                bands->hi_nm[k], col->xyz_w[k][0], col->xyz_w[k][1], col->xyz_w[k][2],
                top > 0 ? colour_srgb_encode_clipped(rgb[0] / top) : 0, top > 0 ? colour_srgb_encode_clipped(rgb[1] / top) : 0,
                top > 0 ? colour_srgb_encode_clipped(rgb[2] / top) : 0);
    }
    if (fclose(f) != 0)
        return status_io("cannot write '%s': %s", path);
    return 0;
}

/* --gamut: the sRGB primaries (a closed triangle) and the bands' white, CIE xy. */
static int write_gamut(const char *path, const Colour *col)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return status_io("cannot write '%s': %s", path);
    double s = col->white[0] + col->white[1] + col->white[2];
    fprintf(f, "name,x,y\nR,%g,%g\nG,%g,%g\nB,%g,%g\nR,%g,%g\nwhite,%.6f,%.6f\n", cie_srgb_primaries[0][0],
            cie_srgb_primaries[0][1], cie_srgb_primaries[1][0], cie_srgb_primaries[1][1],
            cie_srgb_primaries[2][0], cie_srgb_primaries[2][1], cie_srgb_primaries[0][0],
            cie_srgb_primaries[0][1], col->white[0] / s, col->white[1] / s);
    if (fclose(f) != 0)
        return status_io("cannot write '%s': %s", path);
    return 0;
}

int illum_write_csv(const CompositorOptions *o, const BandSet *bands, const Colour *col)
{
    int rc = o->weights ? write_weights(o->weights, bands, col) : 0;
    if (!rc && o->gamut)
        rc = write_gamut(o->gamut, col);
    return rc;
}
