/* section.c — rays through a drop's elliptical plane section, and its rainbow (section.h). */
#include "section.h"

#include <math.h>

#include "../common/fresnel.h"
#include "../common/maths.h"

#define SECTION_SCAN 4000      /* impact parameters scanned for the stationary angle */
#define SECTION_TOL 1e-12      /* the rainbow ray's impact parameter, of the half-width */
#define SECTION_D2_STEP 1e-4   /* the second difference's step, of the half-width */

typedef struct { double x, y; } vec2;

static vec2 v2(double x, double y) { return (vec2){x, y}; }
static vec2 add(vec2 a, vec2 b) { return v2(a.x + b.x, a.y + b.y); }
static vec2 scale(vec2 a, double s) { return v2(a.x * s, a.y * s); }
static double dot(vec2 a, vec2 b) { return a.x * b.x + a.y * b.y; }

/* The incident light's direction: from the sun at elev_deg, on the +x side, downwards. */
static vec2 incident(const SectionDrop *d)
{
    double e = d->elev_deg * PI / 180.0;
    return v2(-cos(e), -sin(e));
}

/* The outward unit normal of the ellipse at P. */
static vec2 normal_at(const SectionDrop *d, vec2 p)
{
    vec2 g = v2(p.x / (d->a_um * d->a_um), p.y / (d->c_um * d->c_um));
    return scale(g, 1.0 / sqrt(dot(g, g)));
}

/* The roots of the line P + t V meeting the ellipse, t0 <= t1; 0 when it misses. */
static int meet(const SectionDrop *d, vec2 p, vec2 v, double *t0, double *t1)
{
    double ia = 1.0 / (d->a_um * d->a_um), ic = 1.0 / (d->c_um * d->c_um);
    double A = v.x * v.x * ia + v.y * v.y * ic, B = 2.0 * (p.x * v.x * ia + p.y * v.y * ic);
    double C = p.x * p.x * ia + p.y * p.y * ic - 1.0, disc = B * B - 4.0 * A * C;
    if (disc <= 0.0)
        return 0;
    double q = -0.5 * (B + copysign(sqrt(disc), B)); /* the stable pair of roots */
    double r0 = q / A, r1 = q != 0.0 ? C / q : r0;
    *t0 = fmin(r0, r1);
    *t1 = fmax(r0, r1);
    return 1;
}

/* V refracted through a surface of normal N facing it (N . V < 0), index ratio eta (from
 * over to); 0 past the critical angle. */
static int refract(vec2 v, vec2 nrm, double eta, vec2 *out)
{
    double ci = -dot(nrm, v), k = 1.0 - eta * eta * (1.0 - ci * ci);
    if (k < 0.0)
        return 0;
    *out = add(scale(v, eta), scale(nrm, eta * ci - sqrt(k)));
    return 1;
}

/* Through the water from P along V to the far side: the point, and the length. */
static vec2 cross_water(const SectionDrop *d, vec2 p, vec2 v, double *len)
{
    double t0, t1;
    if (!meet(d, p, v, &t0, &t1))
        t1 = 0.0;
    *len = fabs(t1) > fabs(t0) ? t1 : t0; /* the root that is not P itself */
    return add(p, scale(v, *len));
}

/* The ray's k internal reflections and its way out, from entry point E along V inside. */
static void inside(const SectionDrop *d, vec2 e, vec2 v, SectionRay *r)
{
    double len, inv_n = 1.0 / d->n;
    vec2 p = e;
    for (int bounce = 0; bounce <= d->k; bounce++) {
        p = cross_water(d, p, v, &len);
        r->path_um += d->n * len;
        vec2 nrm = normal_at(d, p);
        double cj = dot(v, nrm); /* the internal incidence's cosine */
        if (bounce < d->k) {
            FresnelAmplitude f = fresnel_amplitude(cj, inv_n);
            if (1.0 - d->n * d->n * (1.0 - cj * cj) < 0.0)
                return; /* totally reflected: a path of another kind */
            r->amp[0] *= f.as;
            r->amp[1] *= f.ap;
            v = add(v, scale(nrm, -2.0 * cj));
            continue;
        }
        FresnelReflectance out = fresnel_dielectric(cj, inv_n);
        vec2 o;
        if (!refract(v, scale(nrm, -1.0), d->n, &o))
            return;
        r->o[0] = o.x;
        r->o[1] = o.y;
        r->amp[0] *= sqrt(1.0 - out.rs);
        r->amp[1] *= sqrt(1.0 - out.rp);
        r->x[0] = p.x;
        r->x[1] = p.y;
        r->ok = 1;
    }
}

SectionRay section_ray(const SectionDrop *d, double s_um)
{
    SectionRay r = {0};
    vec2 v = incident(d), across = v2(-v.y, v.x), start = add(scale(across, s_um), scale(v, -4.0 * fmax(d->a_um, d->c_um)));
    double t0, t1;
    if (!meet(d, start, v, &t0, &t1))
        return r;
    vec2 e = add(start, scale(v, t0)), nrm = normal_at(d, e), w;
    double ci = -dot(nrm, v);
    FresnelReflectance in = fresnel_dielectric(ci, d->n);
    if (!refract(v, nrm, 1.0 / d->n, &w))
        return r;
    r.amp[0] = sqrt(1.0 - in.rs);
    r.amp[1] = sqrt(1.0 - in.rp);
    r.path_um = dot(e, v); /* from the line through the centre across the light */
    inside(d, e, w, &r);
    if (!r.ok)
        return r;
    vec2 o = v2(r.o[0], r.o[1]);
    r.theta = acos(fmax(-1.0, fmin(1.0, dot(v, o))));
    r.turn = v.x * o.y - v.y * o.x >= 0.0 ? 1.0 : -1.0;
    return r;
}

double section_far_phase(const SectionRay *r, double k_um)
{
    return k_um * (r->path_um - (r->x[0] * r->o[0] + r->x[1] * r->o[1]));
}

/* The half-width of the section across the incident light, um. */
static double half_width(const SectionDrop *d)
{
    vec2 v = incident(d);
    return sqrt(d->a_um * d->a_um * v.y * v.y + d->c_um * d->c_um * v.x * v.x);
}

/* The scattering angle at s, NAN where the ray does not leave. */
static double angle_at(const SectionDrop *d, double s)
{
    SectionRay r = section_ray(d, s);
    return r.ok ? r.theta : NAN;
}

/* The stationary angle's impact parameter between lo and hi (golden section; LIT +1: a
 * minimum of theta, −1 a maximum). */
static double refine(const SectionDrop *d, double lo, double hi, int lit, double tol)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = lit * angle_at(d, x1), f2 = lit * angle_at(d, x2);
    while (hi - lo > tol) {
        if (f1 < f2) {
            hi = x2, x2 = x1, f2 = f1;
            x1 = hi - g * (hi - lo), f1 = lit * angle_at(d, x1);
        } else {
            lo = x1, x1 = x2, f1 = f2;
            x2 = lo + g * (hi - lo), f2 = lit * angle_at(d, x2);
        }
    }
    return 0.5 * (lo + hi);
}

int section_bow(const SectionDrop *d, int side, SectionBow *out)
{
    double w = half_width(d), best[2] = {INFINITY, INFINITY};
    int at[2] = {-1, -1};
    for (int i = 1; i < SECTION_SCAN; i++) {
        double t = angle_at(d, side * w * i / SECTION_SCAN);
        if (isnan(t))
            continue;
        if (t < best[0]) best[0] = t, at[0] = i; /* a minimum: the lit side above it */
        if (-t < best[1]) best[1] = -t, at[1] = i;
    }
    /* the stationary angle is the extremum inside the half, not at its ends */
    int lit = at[0] > 2 && at[0] < SECTION_SCAN - 3 ? 1 : at[1] > 2 && at[1] < SECTION_SCAN - 3 ? -1 : 0;
    if (!lit)
        return -1;
    int i = at[lit > 0 ? 0 : 1];
    double lo = side * w * (i - 1) / SECTION_SCAN, hi = side * w * (i + 1) / SECTION_SCAN;
    double s = refine(d, fmin(lo, hi), fmax(lo, hi), lit, SECTION_TOL * w), h = SECTION_D2_STEP * w;
    double t0 = angle_at(d, s), tm = angle_at(d, s - h), tp = angle_at(d, s + h);
    if (isnan(t0) || isnan(tm) || isnan(tp))
        return -1;
    out->s_um = s;
    out->theta_deg = t0 * 180.0 / PI;
    out->d2 = fabs(tp - 2.0 * t0 + tm) / (h * h);
    out->lit = lit;
    return 0;
}

double section_gamma(const SectionBow *w, double lambda_um)
{
    return pow(2.0 * PI / lambda_um, 2.0 / 3.0) * cbrt(2.0 / w->d2);
}

/* The impact parameter between s_in (nearer the rainbow ray, angle below the target on the
 * lit side) and s_out where the scattering angle is theta (bisection); NAN if none. */
static double ray_at(const SectionDrop *d, double s_in, double s_out, double theta, int lit)
{
    double f_in = lit * (angle_at(d, s_in) - theta), f_out = lit * (angle_at(d, s_out) - theta);
    if (isnan(f_in) || isnan(f_out) || f_in > 0 || f_out < 0)
        return NAN;
    for (int i = 0; i < 200 && fabs(s_out - s_in) > 1e-13 * fabs(s_out); i++) {
        double m = 0.5 * (s_in + s_out), f = lit * (angle_at(d, m) - theta);
        if (isnan(f))
            return NAN;
        if (f < 0)
            s_in = m;
        else
            s_out = m;
    }
    return 0.5 * (s_in + s_out);
}

/* How far from the rainbow ray, toward the edge of the half, the rays still leave. */
static double reach(const SectionDrop *d, const SectionBow *w, int dir)
{
    double hw = half_width(d), step = 0.01 * hw, s = w->s_um;
    while (fabs(s + dir * step) < hw && !isnan(angle_at(d, s + dir * step)))
        s += dir * step;
    return s;
}

/* The phase difference at theta_deg of the two rays on the lit side of W (section.h). */
static double section_phase_gap(const SectionDrop *d, const SectionBow *w, double theta_deg, double lambda_um)
{
    double th = theta_deg * PI / 180.0, k = 2.0 * PI / lambda_um, phase[2];
    for (int side = 0; side < 2; side++) {
        int dir = side ? 1 : -1;
        double s = ray_at(d, w->s_um, reach(d, w, dir), th, w->lit);
        if (isnan(s))
            return -1;
        SectionRay r = section_ray(d, s);
        phase[side] = section_far_phase(&r, k);
    }
    return fabs(phase[1] - phase[0]);
}

double section_maximum(const SectionDrop *d, const SectionBow *w, double z, double lambda_um)
{
    double want = 4.0 / 3.0 * pow(z, 1.5), lo = w->theta_deg, hi = w->theta_deg + w->lit * 6.0;
    if (section_phase_gap(d, w, hi, lambda_um) < want)
        return NAN;
    for (int i = 0; i < 60; i++) {
        double m = 0.5 * (lo + hi), g = section_phase_gap(d, w, m, lambda_um);
        if (g < 0)
            return NAN;
        if (g < want)
            lo = m;
        else
            hi = m;
    }
    return 0.5 * (lo + hi);
}

/* ---- the section of a spheroid for a direction of the bow ---------------------------- */

typedef struct { double x, y, z; } vec3;

static double dot3(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3 comb3(double p, vec3 a, double q, vec3 b) { return (vec3){p * a.x + q * b.x, p * a.y + q * b.y, p * a.z + q * b.z}; }

/* u^T Q v for the spheroid's quadratic form Q = diag(1/a², 1/a², 1/c²). */
static double form(vec3 u, vec3 v, double a, double c)
{
    return (u.x * v.x + u.y * v.y) / (a * a) + u.z * v.z / (c * c);
}

SectionDrop section_of_spheroid(double a_um, double c_um, double elev_deg, double phi_deg, double theta_deg,
                                double n, int k, int *turn)
{
    double h = elev_deg * PI / 180.0, f = phi_deg * PI / 180.0;
    vec3 d = {-cos(h), 0.0, -sin(h)};         /* the light's direction, from the sun at +x */
    vec3 up = {-sin(h), 0.0, cos(h)};         /* across it, in the vertical plane, upwards */
    vec3 across = {0.0, 1.0, 0.0};            /* across it, horizontal */
    vec3 b2 = comb3(cos(f), up, sin(f), across);
    /* the section's form in the basis (d, b2), and its principal axes */
    double m11 = form(d, d, a_um, c_um), m12 = form(d, b2, a_um, c_um), m22 = form(b2, b2, a_um, c_um);
    double mean = 0.5 * (m11 + m22), rad = sqrt(0.25 * (m11 - m22) * (m11 - m22) + m12 * m12);
    double l1 = mean - rad, l2 = mean + rad; /* l1: the major axis */
    double vx = m12, vy = l1 - m11;          /* the major axis in (d, b2) */
    if (m12 == 0.0)                          /* d and b2 are the axes themselves */
        vx = m11 <= m22 ? 1.0 : 0.0, vy = m11 <= m22 ? 0.0 : 1.0;
    double vn = hypot(vx, vy);
    vx /= vn, vy /= vn;
    /* the section's axes in space: x the major, the light coming from its +x side; y the
     * minor, upwards where the plane is not level (so the top's section is the vertical
     * one with the sun at its own elevation) */
    vec3 px = comb3(vx, d, vy, b2), py = comb3(-vy, d, vx, b2);
    if (dot3(d, px) > 0.0)
        px = comb3(-1.0, px, 0.0, px);
    if (py.z < 0.0)
        py = comb3(-1.0, py, 0.0, py);
    double dx = dot3(d, px), dy = dot3(d, py);
    SectionDrop s = {1.0 / sqrt(l1), 1.0 / sqrt(l2), atan2(-dy, -dx) * 180.0 / PI, n, k};
    /* the scattered direction o = cos(theta) d − sin(theta) b2 (the bow at phi, seen from
     * the eye, lies along −o): its turn from d in the section's coordinates */
    double th = theta_deg * PI / 180.0;
    vec3 o = comb3(cos(th), d, -sin(th), b2);
    double ox = dot3(o, px), oy = dot3(o, py);
    *turn = dx * oy - dy * ox >= 0.0 ? 1 : -1; /* SectionRay's turn for that way */
    return s;
}

int section_bow_turning(const SectionDrop *d, int turn, SectionBow *out)
{
    for (int side = 1; side >= -1; side -= 2) {
        SectionBow b;
        if (section_bow(d, side, &b) == 0 && section_ray(d, b.s_um).turn == turn) {
            *out = b;
            return 0;
        }
    }
    return -1;
}
