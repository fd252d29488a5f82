/* raypath.c — 2-D ray geometry in a unit circle: refraction and reflection as vectors. */
#include "raypath.h"

#include <math.h>

typedef struct { double x, y; } Vec2;

static Vec2 vec(double x, double y) { Vec2 v = { x, y }; return v; }
static double dot2(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
static Vec2 axpy(double a, Vec2 x, Vec2 y) { return vec(a * x.x + y.x, a * x.y + y.y); }

/* Snell in vector form: d hits a surface with normal m facing it, eta = n_from / n_to. */
static Vec2 refract(Vec2 d, Vec2 m, double eta)
{
    double cos_i = -dot2(m, d);
    double cos_t = sqrt(fmax(0.0, 1.0 - eta * eta * (1.0 - cos_i * cos_i)));
    return axpy(eta * cos_i - cos_t, m, vec(eta * d.x, eta * d.y));
}

static Vec2 reflect(Vec2 d, Vec2 m)
{
    return axpy(-2.0 * dot2(d, m), m, d);
}

static void put(RayPath *p, Vec2 v)
{
    p->x[p->npoints] = v.x;
    p->y[p->npoints] = v.y;
    p->npoints++;
}

int raypath_trace(double n, double b, int k, double start, double tail, RayPath *p)
{
    if (!(b >= 0.0 && b < 1.0) || k < -1 || k > RAYPATH_MAX_POINTS - 5 || !(n > 1.0))
        return -1;
    p->npoints = 0;
    Vec2 d = vec(1.0, 0.0), at = vec(-sqrt(1.0 - b * b), b);
    put(p, vec(-start, b));
    put(p, at);
    if (k < 0) {
        put(p, axpy(tail, reflect(d, at), at));
        return 0;
    }
    d = refract(d, at, 1.0 / n);
    for (int bounce = 0; bounce <= k; bounce++) {
        at = axpy(-2.0 * dot2(at, d), d, at); /* next point on the circle along d */
        put(p, at);
        if (bounce < k)
            d = reflect(d, at);
    }
    d = refract(d, vec(-at.x, -at.y), n);
    put(p, axpy(tail, d, at));
    return 0;
}
