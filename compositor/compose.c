/* compose.c — compose.csv parser (see compose.h). */
#include "compose.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"

void compose_free(Compose *c)
{
    free(c->rain_gain);
    free(c->grey_scale);
    for (int b = 0; b < UPSAMPLE_BASES; b++)
        free(c->basis[b]);
    memset(c, 0, sizeof *c);
}

/* compose.csv's fields: one per band's value, then one per upsampling basis. */
enum { F_INDEX, F_LAMBDA, F_GAIN, F_GREY, F_REF, F_SCALE, F_VOXEL, F_BASIS, F_COUNT = F_BASIS + UPSAMPLE_BASES };

/* Each field's column in the header line (text, len long) into col; 0, or -1. */
static int compose_columns(const char *text, size_t len, int col[F_COUNT])
{
    static const char *const names[F_BASIS] = { "index", "lambda_nm", "rain_gain", "grey_gain", "alpha_ref_deg",
                                                "grey_scale", "voxel_deg" };
    for (int f = 0; f < F_COUNT; f++) {
        char name[32];
        if (f >= F_BASIS) {
            snprintf(name, sizeof name, "basis_%s", upsample_names[f - F_BASIS]);
            name[6] = (char)(name[6] - 'A' + 'a');
        }
        if ((col[f] = csv_field_index(text, len, f < F_BASIS ? names[f] : name)) < 0)
            return -1;
    }
    return 0;
}

/* c's arrays for count bands; 0, or -1 (out of memory, c freed). */
static int compose_alloc(Compose *c, int count)
{
    c->count = count;
    c->rain_gain = malloc(sizeof(double) * (size_t)count);
    c->grey_scale = malloc(sizeof(double) * (size_t)count);
    int ok = c->rain_gain && c->grey_scale;
    for (int b = 0; b < UPSAMPLE_BASES; b++)
        ok = ok && (c->basis[b] = malloc(sizeof(double) * (size_t)count)) != NULL;
    if (ok)
        return 0;
    compose_free(c);
    return -1;
}

/* Band k's row, its fields' values v, into c. NULL, or why it cannot be taken. */
static const char *compose_row(Compose *c, const BandSet *bs, int k, const double v[F_COUNT])
{
    if (k >= bs->count || v[F_INDEX] != k || fabs(v[F_LAMBDA] - bs->lambda_nm[k]) > 1e-6)
        return "its bands are not those of bands.csv";
    if (!(v[F_GAIN] >= 1) || !(v[F_GREY] >= 1) || !(v[F_REF] >= 0 && v[F_REF] <= 180) || !(v[F_SCALE] >= 0) ||
        !(v[F_VOXEL] > 0 && v[F_VOXEL] <= 180))
        return "a gain below 1, a reference angle or voxel outside 0..180 deg, or a negative scale";
    c->rain_gain[k] = v[F_GAIN];
    c->grey_scale[k] = v[F_SCALE];
    c->grey_gain = v[F_GREY];
    c->alpha_ref_deg = c->fine_ref_deg = v[F_REF];
    c->alpha_sign = 1.0;
    c->voxel_deg = v[F_VOXEL];
    for (int b = 0; b < UPSAMPLE_BASES; b++)
        c->basis[b][k] = v[F_BASIS + b];
    return NULL;
}

int compose_parse(const char *text, const BandSet *bs, Compose *c, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    size_t len = strcspn(text, "\r\n");
    int col[F_COUNT];
    if (compose_columns(text, len, col) != 0)
        return fail_at_line(err, errlen, "compose.csv", 1, "header lacks a field compose.csv needs (tablegen writes it)");
    if (compose_alloc(c, bs->count) != 0)
        return fail_at_line(err, errlen, "compose.csv", 1, "out of memory");
    int k = 0, lineno = 1;
    const char *why = NULL;
    for (const char *line = text + len; *line && !why; line += len) {
        line += strspn(line, "\r\n");
        lineno++;
        len = strcspn(line, "\r\n");
        if (len == 0)
            continue;
        double v[F_COUNT];
        for (int f = 0; f < F_COUNT && !why; f++)
            if (csv_field_value(line, len, col[f], &v[f]) != 0)
                why = "a field is missing or not a number";
        if (!why && !(why = compose_row(c, bs, k, v)))
            k++;
    }
    if (!why && k != bs->count)
        why = "fewer bands than bands.csv";
    if (!why)
        return 0;
    compose_free(c);
    return fail_at_line(err, errlen, "compose.csv", lineno, why);
}

int compose_load(const char *path, const BandSet *b, Compose *c, char *err, size_t errlen)
{
    char *text = csv_read_text(path, "compose table", err, errlen);
    if (!text)
        return -1;
    int rc = compose_parse(text, b, c, err, errlen);
    free(text);
    return rc;
}

double compose_sun(const Compose *c, int k, const double rgb[3])
{
    return upsample_colour(c->basis, k, rgb);
}
