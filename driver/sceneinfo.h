/* sceneinfo.h — what a scene pass recorded of its scene: iris_scene.txt, written by
 * iris.inc's Iris_Sun and Iris_Water when Iris__Write_Info is set. Its lines:
 *   sun R G B X Y Z      the sun's colour (each >= 0) and the direction to it (not 0); with a
 *                        sunlight line, the multiplier of the direct sun's light
 *   sunlight E           the sun is natural sunlight (Iris_Sunlight, ILLUMINANT=sun): the
 *                        direct sun E deg high (-90..90)
 *   gamma G              the working space the passes were written in (assumed_gamma; 0 the
 *                        sRGB curve)
 *   encoding F REF SIGN  the rain passes' encoding in it (the compositor's --pass-encoding)
 *   water N FLAG         FLAG 1: the scene has Iris_Water with its reflection rainbow
 *   polarizer DEG        the scene's Iris_Polarizer: a polarizer's axis, deg from the
 *                        image's horizontal
 *   rain FLAG            FLAG 1: a rain macro ran (Iris_Rain, Iris_Rain_Fn, Iris_Rain_Map):
 *                        without it the scene has no rain, and its scene pass is the render
 * An empty file is a scene without Iris_Sun. Any other line, a line with the wrong count
 * of numbers, or a value out of range makes the record damaged: the scene pass renders
 * again (a damaged record is never read as a sun of 1). */
#ifndef IRIS_SCENEINFO_H
#define IRIS_SCENEINFO_H

#include <stddef.h>

typedef struct {
    int has_sun;
    double sun_rgb[3], sun_dir[3];
    int has_gamma;
    double gamma;             /* 1 when none */
    int has_encoding;
    double encoding[3];
    int water;                /* 1: the scene has water with its reflection rainbow */
    int rain;                 /* 1: the scene has rain (a rain macro ran) */
    int has_polarizer;
    double polarizer_deg;     /* the scene's Iris_Polarizer */
    int has_sunlight;
    double sunlight_deg;      /* the direct sun's elevation its light is computed for */
} sceneinfo;

/* Reads PATH (a pass folder's iris_scene.txt). Returns 0 (read, or an empty file: no sun),
 * 1 when the file is missing, or -1 when it is damaged or cannot be read (why: "line N:
 * what is wrong with it", or "cannot be read: ..."). Numbers are as awk's
 * /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ (no "nan", "inf" or hex) and
 * finite; the first sun, gamma, encoding, polarizer and sunlight line counts, and any water line with FLAG 1.
 * Unless it returns 0, s is as for a scene without Iris_Sun (gamma 1). */
int sceneinfo_read(const char *path, sceneinfo *s, char *why, size_t whylen);
/* The sun's height: the y of the direction to it as written (iris.inc writes it as a unit
 * vector, so the cosine of its zenith angle); 0 without a sun. */
double sceneinfo_sun_height(const sceneinfo *s);
/* 1 when the passes were written in a working space other than linear (gamma not 1, or
 * 0: the sRGB curve), where the grey pass needs its fine variant; else 0. */
int sceneinfo_nonlinear(const sceneinfo *s);

#endif
