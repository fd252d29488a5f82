/* raypath.h — the path of one ray through a drop, in the plane of incidence, as points.
 * For figures: the same Snell and reflection laws as droplet.c, but followed as geometry
 * (a unit circle, light from the left travelling +x) instead of as angles. */
#ifndef IRIS_RAYPATH_H
#define IRIS_RAYPATH_H

#define RAYPATH_MAX_POINTS 70

typedef struct {
    int npoints;
    double x[RAYPATH_MAX_POINTS], y[RAYPATH_MAX_POINTS];
} RayPath;

/* Ray at impact parameter b (0..1) in water of index n; k = -1 for the external
 * reflection, else k internal reflections (k ≤ 60). The path starts at x = -start, and
 * its last segment leaves the drop for length tail. Returns 0, or -1 for bad arguments. */
int raypath_trace(double n, double b, int k, double start, double tail, RayPath *p);

#endif
