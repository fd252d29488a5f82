/* view.h — the camera of an Iris scene, read back from iris_view.txt (written by
 * Iris_Camera in the pass iris records the scene from), so tools can map each pixel to
 * its viewing ray and to its angle from the antisolar point, exactly as POV-Ray shot it. */
#ifndef IRIS_VIEW_H
#define IRIS_VIEW_H

#include <stddef.h>

typedef struct {
    int width, height;
    double location[3], look_at[3], angle_deg, sun[3];
    /* derived: POV-Ray's perspective camera with sky y */
    double dir[3], right[3], up[3], anti[3], e_up[3], e_right[3];
} View;

/* Returns 0, or -1 if the file is missing or malformed. */
int view_read(const char *path, View *v);
/* The same from text in memory (the fuzz target's entry). */
int view_parse(const char *text, size_t len, View *v);
/* Angle from the antisolar point and azimuth around it (0 = up, + = right), degrees,
 * and the ray's world elevation sine, for the centre of pixel (i, j). */
void view_pixel(const View *v, double i, double j, double *alpha_deg, double *azimuth_deg,
                double *ray_y);
/* The pixel (fractional) whose ray is at alpha, azimuth; -1 if behind the camera. */
int view_find(const View *v, double alpha_deg, double azimuth_deg, double *i, double *j);

#endif
