/* raingen.c — writes df3 rain density fields for povinc's Iris_Rain_Map.
 *
 * A rain curtain: full density in the middle of the unit cube, soft edges towards its
 * sides and top (the cloud base), and seeded value noise so the shafts look like rain,
 * not fog. x and z span the curtain, y is height. Values are 16-bit, 0..1 in POV-Ray.
 * Usage: raingen [--out DIR] [--size N] [--seed S] [--edge F]; writes DIR/rain_curtain.df3. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/outdir.h"
#include "rain_options.h"
#include "rng.h"

static double smoothstep(double e0, double e1, double x)
{
    double t = (x - e0) / (e1 - e0);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return t * t * (3 - 2 * t);
}

/* Hash of an integer lattice point to [0, 1). */
static double lattice(uint64_t seed, int x, int y, int z)
{
    uint64_t s = seed ^ ((uint64_t)(uint32_t)x * 0x9E3779B1ull) ^
                 ((uint64_t)(uint32_t)y * 0x85EBCA77ull << 20) ^ ((uint64_t)(uint32_t)z * 0xC2B2AE3Dull << 40);
    return rng_uniform(&s);
}

/* Trilinear value noise at (x, y, z) in lattice units. */
static double value_noise(uint64_t seed, double x, double y, double z)
{
    int x0 = (int)floor(x), y0 = (int)floor(y), z0 = (int)floor(z);
    double fx = smoothstep(0, 1, x - x0), fy = smoothstep(0, 1, y - y0), fz = smoothstep(0, 1, z - z0);
    double v = 0.0;
    for (int k = 0; k < 8; k++) {
        int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
        double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
        v += w * lattice(seed, x0 + dx, y0 + dy, z0 + dz);
    }
    return v;
}

static double curtain(const RainOptions *o, double u, double v, double w)
{
    double e = o->edge;
    double sides = smoothstep(0, e, u) * smoothstep(0, e, 1 - u) * smoothstep(0, e, w) *
                   smoothstep(0, e, 1 - w);
    double top = smoothstep(0, e, 1 - v);
    /* Rain shafts: noise stretched along y (falling streaks), two octaves. */
    double n = 0.65 * value_noise(o->seed, u * 8, v * 2, w * 8) +
               0.35 * value_noise(o->seed + 1, u * 23, v * 5, w * 23);
    return sides * top * (0.35 + 0.65 * n);
}

int main(int argc, char **argv)
{
    RainOptions o;
    char err[1024];
    OutDir d;
    switch (rain_options_parse(&o, argc, argv, err, sizeof err)) {
    case RAIN_HELP:
        rain_options_usage(stdout);
        return 0;
    case RAIN_BAD:
        fprintf(stderr, "raingen: %s\n", err);
        return 2;
    }
    if (outdir_begin(&d, o.out, err, sizeof err) != 0) {
        fprintf(stderr, "raingen: %s\n", err);
        return 2;
    }
    outdir_guard_signals(&d);
    FILE *f = outdir_open(&d, "rain_curtain.df3");
    if (f) {
        int n = o.size;
        for (int k = 0; k < 3; k++) {
            fputc(n >> 8, f);
            fputc(n & 0xFF, f);
        }
        for (int z = 0; z < n; z++)
            for (int y = 0; y < n; y++)
                for (int x = 0; x < n; x++) {
                    double v = curtain(&o, (x + 0.5) / n, (y + 0.5) / n, (z + 0.5) / n);
                    unsigned q = (unsigned)lround(v * 65535.0);
                    fputc((int)(q >> 8), f);
                    fputc((int)(q & 0xFF), f);
                }
    }
    if (!f || outdir_close(f) != 0 || outdir_commit(&d, err, sizeof err) != 0) {
        fprintf(stderr, "raingen: cannot write rain_curtain.df3 in '%s'\n", o.out);
        outdir_abort(&d);
        return 1;
    }
    return 0;
}
