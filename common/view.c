/* view.c — POV-Ray's perspective camera, recomputed from iris_view.txt. */
#define _POSIX_C_SOURCE 200809L
#include "view.h"

#include <math.h>
#include <stdio.h>

#include "maths.h"

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void scale_to(double a[3], double len)
{
    double s = len / sqrt(dot(a, a));
    for (int k = 0; k < 3; k++)
        a[k] *= s;
}

static int view_scan(FILE *f, View *v);

int view_read(const char *path, View *v)
{
    FILE *f = fopen(path, "r");
    return f ? view_scan(f, v) : -1;
}

int view_parse(const char *text, size_t len, View *v)
{
    FILE *f = len ? fmemopen((void *)text, len, "r") : NULL;
    return f ? view_scan(f, v) : -1;
}

/* Reads and closes f. */
static int view_scan(FILE *f, View *v)
{
    int n = fscanf(f, "width %d height %d location %lf %lf %lf look_at %lf %lf %lf angle %lf sun %lf %lf %lf",
                   &v->width, &v->height, &v->location[0], &v->location[1], &v->location[2], &v->look_at[0],
                   &v->look_at[1], &v->look_at[2], &v->angle_deg, &v->sun[0], &v->sun[1], &v->sun[2]);
    fclose(f);
    if (n != 12 || v->width < 1 || v->height < 1 || v->width > 65536 || v->height > 65536 ||
        !(v->angle_deg > 0 && v->angle_deg < 180))
        return -1;
    for (int k = 0; k < 3; k++)
        if (!isfinite(v->location[k]) || !isfinite(v->look_at[k]) || !isfinite(v->sun[k]))
            return -1;
    double dd[3] = { v->look_at[0] - v->location[0], v->look_at[1] - v->location[1],
                     v->look_at[2] - v->location[2] };
    /* A camera looking straight up or down, or at itself, or a zero sun, has no frame. */
    if (dot(dd, dd) < 1e-18 || dd[0] * dd[0] + dd[2] * dd[2] < 1e-12 * dot(dd, dd) ||
        dot(v->sun, v->sun) < 1e-18 || fabs(v->sun[1]) * fabs(v->sun[1]) > (1 - 1e-12) * dot(v->sun, v->sun))
        return -1;
    /* right = x * aspect, up = y, angle fixes |direction|; look_at re-aims them (sky y). */
    double aspect = (double)v->width / v->height, sky[3] = { 0, 1, 0 };
    for (int k = 0; k < 3; k++)
        v->dir[k] = v->look_at[k] - v->location[k];
    scale_to(v->dir, 0.5 * aspect / tan(0.5 * v->angle_deg * PI / 180.0));
    cross(sky, v->dir, v->right);
    scale_to(v->right, aspect);
    cross(v->dir, v->right, v->up);
    scale_to(v->up, 1.0);
    for (int k = 0; k < 3; k++)
        v->anti[k] = -v->sun[k];
    scale_to(v->anti, 1.0);
    for (int k = 0; k < 3; k++)
        v->e_up[k] = sky[k] - v->anti[k] * v->anti[1];
    scale_to(v->e_up, 1.0);
    cross(v->e_up, v->anti, v->e_right); /* left-handed: up x forward = right */
    return 0;
}

void view_pixel(const View *v, double i, double j, double *alpha_deg, double *azimuth_deg, double *ray_y)
{
    double u = (i + 0.5) / v->width - 0.5, t = 0.5 - (j + 0.5) / v->height, r[3];
    for (int k = 0; k < 3; k++)
        r[k] = v->dir[k] + u * v->right[k] + t * v->up[k];
    scale_to(r, 1.0);
    *alpha_deg = acos(fmax(-1.0, fmin(1.0, dot(r, v->anti)))) * 180.0 / PI;
    *azimuth_deg = atan2(dot(r, v->e_right), dot(r, v->e_up)) * 180.0 / PI;
    *ray_y = r[1];
}

int view_find(const View *v, double alpha_deg, double azimuth_deg, double *i, double *j)
{
    double a = alpha_deg * PI / 180.0, z = azimuth_deg * PI / 180.0, r[3];
    for (int k = 0; k < 3; k++)
        r[k] = cos(a) * v->anti[k] + sin(a) * (cos(z) * v->e_up[k] + sin(z) * v->e_right[k]);
    /* Solve r ∝ dir + u right + t up in the camera's (orthogonal) frame. */
    double d2 = dot(v->dir, v->dir), rd = dot(r, v->dir);
    if (rd <= 0)
        return -1;
    double s = d2 / rd;
    double u = s * dot(r, v->right) / dot(v->right, v->right);
    double t = s * dot(r, v->up) / dot(v->up, v->up);
    *i = (u + 0.5) * v->width - 0.5;
    *j = (0.5 - t) * v->height - 0.5;
    return 0;
}
