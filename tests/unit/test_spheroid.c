/* test_spheroid.c — physics checks of the spheroid tracer (tablegen/spheroid.h).
 *
 * Axis ratio 1 against the sphere's tracer (droplet.h) slice by slice in φ; energy
 * conservation per ray and over all (θ, φ), with total internal reflection; and the bows
 * at the top of a flattened drop against a second method written here: a 2-D trace in the
 * vertical plane of the sun through the drop's elliptical section (Snell and reflection
 * as 2-D vectors, the extreme deviation by dense sampling and golden-section search),
 * with Fresnel's factors along that ray in the Stokes sine/tangent form.
 *
 * Populations (populations.h): a mixture against the mean of its populations' own tables,
 * a mixture of one against that population's table; Beard & Chuang's axis ratio against
 * the published polynomial evaluated here in its other units (cm); their outlines against
 * Mishchenko's 4 mm drop and the fit, the outline tracer against the sphere's, its energy;
 * Marshall-Palmer rain of Beard-Chuang spheroids, whose primary's top moves in with the
 * rain rate. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../common/water.h"
#include "../../tablegen/buckets.h"
#include "../../tablegen/droplet.h"
#include "../../tablegen/dropshape.h"
#include "../../tablegen/populations.h"
#include "../../tablegen/sizes.h"
#include "../../tablegen/spheroid.h"
#include "../lib/tap.h"

#include "../../common/maths.h"
#define DEG (PI / 180.0)

static BucketLayout layout;

static SpheroidParams params(double lambda_nm, uint64_t rays, double axis_ratio, double elevation_deg,
                             double cant_deg, int nphi)
{
    SpheroidParams p = { .ray = { lambda_nm, 8, rays, 1 },
                         .spec = { .shape = SPHEROID_SHAPE_SPHEROID, .axis_ratio = axis_ratio,
                                   .sun_elevation_deg = elevation_deg, .cant_deg = cant_deg },
                         .nphi = nphi };
    return p;
}

/* Total variation distance between two phase functions of θ (pol 0 s, 1 p, 2 both):
 * half the integral of |p1 − p2| over the sphere. */
static double tv_distance(const DropletTable *a, const DropletTable *b, int pol)
{
    double tv = 0;
    for (int bin = 0; bin < layout.nbins; bin++)
        tv += fabs(droplet_phase(a, &layout, -1, bin, pol) - droplet_phase(b, &layout, -1, bin, pol)) *
              buckets_solid_angle(&layout, bin);
    return 0.5 * tv;
}

static double bin_bow_deg(int bin)
{
    return 180.0 - 0.5 * (buckets_theta_lo_deg(&layout, bin) + buckets_theta_hi_deg(&layout, bin));
}

/* Slices j0..j1 − 1 of s merged: their p is the mean of theirs. */
static int merge_slices(const SpheroidSlices *s, int j0, int j1, DropletTable *out)
{
    DropletParams dp = { s->slice[0].lambda_nm, s->slice[0].max_k, s->slice[0].rays, 1 };
    if (droplet_alloc(out, &layout, &dp) != 0)
        return -1;
    size_t len = 2 * (size_t)out->ncols * (size_t)out->nbins;
    for (int j = j0; j < j1; j++)
        for (size_t k = 0; k < len; k++)
            out->energy[k] += s->slice[j].energy[k] / (j1 - j0);
    return 0;
}

/* The worst total variation between the sphere and s's slices merged by `group` (pol 0 s,
 * 1 p, 2 both); *at the worst group's first slice. */
static double worst_tv(const SpheroidSlices *s, const DropletTable *sphere, int group, int pol, int *at)
{
    double worst = 0;
    for (int j = 0; j < s->nphi; j += group) {
        DropletTable m;
        if (merge_slices(s, j, j + group, &m) != 0)
            return 1e9;
        double tv = tv_distance(&m, sphere, pol);
        if (tv > worst) {
            worst = tv;
            *at = j;
        }
        droplet_free(&m);
    }
    return worst;
}

/* Axis ratio 1 is a sphere: every φ's p(θ), and its s and p parts, is the sphere's table.
 * Total variation 2e-4 takes about 36 / N per slice of N rays (the jitter's noise in the
 * finest bins), so the 5 deg slices are checked at that noise and 45 deg ones at 2e-4. */
static void test_sphere_limit(void)
{
    const uint64_t rays = 2000000;
    const int group = SPHEROID_PHI_BINS / 4;
    DropletTable sphere, mean;
    SpheroidSlices s;
    DropletParams dp = { 550, 8, 4000000, 7 };
    SpheroidParams p = params(550, rays, 1.0, 0, 0, SPHEROID_PHI_BINS);
    if (!tap_ok(droplet_trace(&sphere, &layout, &dp) == 0 && spheroid_trace(&mean, &s, &layout, &p) == 0,
                "trace a sphere (droplet.c) and a spheroid of axis ratio 1"))
        return;
    int at[3], fine_at = 0;
    double worst[3], fine = worst_tv(&s, &sphere, 1, 2, &fine_at), noise = 1.5 * 36.0 * SPHEROID_PHI_BINS / (double)rays;
    for (int pol = 0; pol < 3; pol++)
        worst[pol] = worst_tv(&s, &sphere, group, pol, &at[pol]);
    tap_ok(worst[2] <= 2e-4, "axis ratio 1, sun at the horizon, 550 nm, %llu rays: p(theta) in every 45 deg of phi is the "
           "sphere's: total variation <= 2e-4 (worst %.2e, phi %g-%g deg)", (unsigned long long)rays, worst[2],
           spheroid_phi_lo_deg(&s, at[2]), spheroid_phi_hi_deg(&s, at[2] + group - 1));
    tap_ok(worst[0] <= 2e-4 && worst[1] <= 2e-4, "and its s and p parts likewise (worst %.2e and %.2e)", worst[0], worst[1]);
    tap_ok(fine <= noise, "every 5 deg slice is the sphere's within the jitter's noise: total variation %.2e <= %.2e "
           "(phi %g-%g deg)", fine, noise, spheroid_phi_lo_deg(&s, fine_at), spheroid_phi_hi_deg(&s, fine_at));
    tap_ok(tv_distance(&mean, &sphere, 2) <= 5e-5, "its phi-average too (%.2e <= 5e-5)", tv_distance(&mean, &sphere, 2));
    droplet_free(&mean);
    spheroid_free(&s);
    droplet_free(&sphere);
}

/* A sphere does not care where the sun is or how it is tilted: the same jitter gives the
 * same table to rounding, slice by slice. */
static void test_sphere_turned(void)
{
    DropletTable a, b;
    SpheroidSlices sa, sb;
    SpheroidParams p = params(550, 50000, 1.0, 0, 0, SPHEROID_PHI_BINS), q = params(550, 50000, 1.0, 35, 10, SPHEROID_PHI_BINS);
    spheroid_trace(&a, &sa, &layout, &p);
    spheroid_trace(&b, &sb, &layout, &q);
    double worst = 0;
    for (int j = 0; j < sa.nphi; j++)
        for (int pol = 0; pol < 3; pol++)
            worst = fmax(worst, tv_distance(&sa.slice[j], &sb.slice[j], pol));
    tap_ok(worst <= 1e-9, "a sphere canted by 10 deg under a 35 deg sun gives a vertical one's table under a sun at the "
           "horizon, every slice (total variation %.1e)", worst);
    droplet_free(&a);
    droplet_free(&b);
    spheroid_free(&sa);
    spheroid_free(&sb);
}

/* Σ of a table's energy over every column, bin and polarization (unpolarized). */
static double table_energy(const DropletTable *t)
{
    double e = 0;
    for (int c = 0; c < t->ncols; c++)
        for (int bin = 0; bin < t->nbins; bin++)
            e += droplet_energy(t, c, bin, 2);
    return e;
}

static void energy_case(double axis_ratio, double elevation_deg, double cant_deg)
{
    DropletTable mean;
    SpheroidSlices s;
    SpheroidParams p = params(650, 40000, axis_ratio, elevation_deg, cant_deg, SPHEROID_PHI_BINS);
    if (spheroid_trace(&mean, &s, &layout, &p) != 0) {
        tap_ok(0, "trace axis ratio %g", axis_ratio);
        return;
    }
    double slices = 0;
    for (int j = 0; j < s.nphi; j++)
        slices += table_energy(&s.slice[j]) / s.nphi;
    tap_ok(s.worst_ray_error <= 1e-12 && fabs(slices - 1) <= 1e-12 && fabs(table_energy(&mean) - 1) <= 1e-12,
           "axis ratio %g, sun %g deg high, canting %g deg: every ray hands out its power to %.1e (<= 1e-12); over all "
           "(theta, phi) %.1e, the phi-average %.1e (%llu total internal reflections, %llu rays let go trapped)",
           axis_ratio, elevation_deg, cant_deg, s.worst_ray_error, fabs(slices - 1), fabs(table_energy(&mean) - 1),
           (unsigned long long)s.total_reflections, (unsigned long long)s.trapped);
    droplet_free(&mean);
    spheroid_free(&s);
}

static void test_energy(void)
{
    energy_case(1.0, 0, 0);
    energy_case(0.95, 0, 0);
    energy_case(0.7, 20, 10);
    energy_case(0.5, 60, 30);
}

/* --- the second method: 2-D rays in the vertical plane of the sun (sun at the horizon). */

typedef struct {
    double x, z;
} V2;

static V2 v2(double x, double z) { V2 v = { x, z }; return v; }
static double dot2(V2 a, V2 b) { return a.x * b.x + a.z * b.z; }

/* The ellipse x² + z²/c² = 1: its outward unit normal at p. */
static V2 normal2(V2 p, double c)
{
    V2 m = v2(p.x, p.z / (c * c));
    double l = sqrt(dot2(m, m));
    return v2(m.x / l, m.z / l);
}

/* Refraction of d at a surface of unit normal m (either side) from index n1 into n2;
 * returns 0 past the critical angle. *cos_i and *cos_t: the angles' cosines. */
static int snell2(V2 *d, V2 m, double n1, double n2, double *cos_i, double *cos_t)
{
    double c = -dot2(*d, m);
    if (c < 0) {
        m = v2(-m.x, -m.z);
        c = -c;
    }
    double eta = n1 / n2, s2 = eta * eta * (1 - c * c);
    if (s2 >= 1)
        return 0;
    double ct = sqrt(1 - s2);
    *d = v2(eta * d->x + (eta * c - ct) * m.x, eta * d->z + (eta * c - ct) * m.z);
    *cos_i = c;
    *cos_t = ct;
    return 1;
}

/* Fresnel in the Stokes forms r_s = −sin(i−t)/sin(i+t), r_p = tan(i−t)/tan(i+t). */
static void stokes_r(double cos_i, double cos_t, double *rs, double *rp)
{
    double i = acos(fmin(1, cos_i)), t = acos(fmin(1, cos_t));
    if (i < 1e-9) {
        *rs = *rp = 0; /* not reached: the bows' rays are oblique */
        return;
    }
    *rs = pow(sin(i - t) / sin(i + t), 2);
    *rp = pow(tan(i - t) / tan(i + t), 2);
}

typedef struct {
    double theta_deg;  /* scattering angle */
    double up;         /* the exit's component along up (< 0: seen at the bow's top) */
    double ws, wp;     /* Fresnel weights T R^k T of s and p */
    int ok;
} Ray2;

/* A ray of sunlight from elevation e_deg, offset h from the centre across it (along up,
 * the vertical across the light), through the ellipse of axis ratio c: k internal
 * reflections. */
static Ray2 trace2(double c, double n, double e_deg, double h, int k)
{
    Ray2 r = { 0, 0, 1, 1, 0 };
    V2 d0 = v2(cos(e_deg * DEG), -sin(e_deg * DEG)), up = v2(-d0.z, d0.x), d = d0, q = v2(h * up.x, h * up.z);
    double a = d.x * d.x + d.z * d.z / (c * c), b = q.x * d.x + q.z * d.z / (c * c);
    double disc = b * b - a * (q.x * q.x + q.z * q.z / (c * c) - 1), ci, ct, rs, rp;
    if (disc < 0)
        return r; /* misses the drop */
    double t = (-b - sqrt(disc)) / a;
    V2 p = v2(q.x + t * d.x, q.z + t * d.z);
    if (!snell2(&d, normal2(p, c), 1, n, &ci, &ct))
        return r;
    stokes_r(ci, ct, &rs, &rp);
    r.ws *= 1 - rs;
    r.wp *= 1 - rp;
    for (int j = 0; j <= k; j++) {
        a = d.x * d.x + d.z * d.z / (c * c);
        b = p.x * d.x + p.z * d.z / (c * c);
        t = -2 * b / a;
        p = v2(p.x + t * d.x, p.z + t * d.z);
        V2 m = normal2(p, c);
        if (j == k)
            break;
        double dm = dot2(d, m), cos_i = fabs(dm), s2 = n * n * (1 - cos_i * cos_i);
        if (s2 >= 1)
            return r; /* totally reflected: not a ray of this order's bow */
        stokes_r(cos_i, sqrt(1 - s2), &rs, &rp);
        r.ws *= rs;
        r.wp *= rp;
        d = v2(d.x - 2 * dm * m.x, d.z - 2 * dm * m.z);
    }
    if (!snell2(&d, normal2(p, c), n, 1, &ci, &ct))
        return r;
    stokes_r(ct, ci, &rs, &rp); /* the same interface seen from outside: R is the same */
    r.ws *= 1 - rs;
    r.wp *= 1 - rp;
    r.theta_deg = acos(fmax(-1, fmin(1, dot2(d, d0)))) / DEG;
    r.up = dot2(d, up);
    r.ok = 1;
    return r;
}

/* The order's bow at the top (or the bottom) of the bow: the extreme θ of the rays seen
 * there (the primary's least θ, the secondary's greatest), by dense sampling then golden
 * section. */
static Ray2 bow_end(double c, double n, double e_deg, int k, int top)
{
    const int m = 40000;
    double sign = k == 1 ? 1 : -1, best = 1e9, hb = 0;
    for (int j = 1; j < m; j++) {
        double h = -1 + 2.0 * j / m;
        Ray2 r = trace2(c, n, e_deg, h, k);
        if (r.ok && (top ? r.up < 0 : r.up > 0) && sign * r.theta_deg < best) {
            best = sign * r.theta_deg;
            hb = h;
        }
    }
    double lo = hb - 2.0 / m, hi = hb + 2.0 / m, g = (sqrt(5) - 1) / 2;
    for (int it = 0; it < 100; it++) {
        double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
        if (sign * trace2(c, n, e_deg, a, k).theta_deg < sign * trace2(c, n, e_deg, b, k).theta_deg)
            hi = b;
        else
            lo = a;
    }
    return trace2(c, n, e_deg, 0.5 * (lo + hi), k);
}

static Ray2 top_bow(double c, double n, int k) { return bow_end(c, n, 0, k, 1); }

static double descartes_bow_deg(double n, int k)
{
    double i = acos(sqrt((n * n - 1.0) / (k * k + 2.0 * k))), r = asin(sin(i) / n);
    double d = fmod(2.0 * (i - r) + k * (PI - 2.0 * r), 2.0 * PI);
    return 180 - (d > PI ? 2.0 * PI - d : d) / DEG;
}

/* The 2-D method itself: a circle gives Descartes; the figures for red light. */
static void test_second_method(double n)
{
    double sphere1 = 180 - top_bow(1.0, n, 1).theta_deg, sphere2 = 180 - top_bow(1.0, n, 2).theta_deg;
    double top1 = 180 - top_bow(0.95, n, 1).theta_deg, top2 = 180 - top_bow(0.95, n, 2).theta_deg;
    tap_ok(fabs(sphere1 - descartes_bow_deg(n, 1)) < 1e-6 && fabs(sphere2 - descartes_bow_deg(n, 2)) < 1e-6,
           "2-D trace through a circle: the bows at Descartes' %.4f and %.4f deg (%.1e, %.1e)", descartes_bow_deg(n, 1),
           descartes_bow_deg(n, 2), sphere1 - descartes_bow_deg(n, 1), sphere2 - descartes_bow_deg(n, 2));
    printf("# 650 nm, 2-D vertical section of axis ratio 0.95: primary's top %.3f deg (sphere %.3f, %.3f inside), "
           "secondary's %.3f deg (sphere %.3f, %.3f outside)\n", top1, sphere1, sphere1 - top1, top2, sphere2, top2 - sphere2);
    tap_ok(fabs(top1 - 36.9) < 0.05 && fabs(sphere1 - 42.3) < 0.05 && fabs(sphere1 - top1 - 5.4) < 0.05 &&
               fabs(top2 - sphere2 - 0.6) < 0.05,
           "it reproduces issue 27's figures for red light (650 nm): the primary's top %.2f deg against %.2f, %.2f deg "
           "inside (36.9, 42.3, 5.4); the secondary's %.2f deg outside (0.6)", top1, sphere1, sphere1 - top1, top2 - sphere2);
}

/* The 3-D tracer against the 2-D one at the top of the bow, and the sides against the
 * sphere's: a flattened drop (axis ratio 0.95) under a sun at the horizon, red light. */
static void test_top_and_sides(void)
{
    const double lambda = 650, c = 0.95, n = water_index(lambda);
    test_second_method(n);
    DropletTable mean, sphere;
    SpheroidSlices s;
    SpheroidParams p = params(lambda, 400000, c, 0, 0, SPHEROID_PHI_BINS);
    DropletParams dp = { lambda, 8, 1000000, 3 };
    if (!tap_ok(spheroid_trace(&mean, &s, &layout, &p) == 0 && droplet_trace(&sphere, &layout, &dp) == 0,
                "trace the spheroid and the sphere at %g nm", lambda))
        return;
    Ray2 r1 = top_bow(c, n, 1), r2 = top_bow(c, n, 2);
    int b1 = droplet_peak_bin(&s.slice[0], &layout, DROPLET_COL_K(1));
    int b2 = droplet_peak_bin(&s.slice[0], &layout, DROPLET_COL_K(2));
    double d1 = bin_bow_deg(b1) - (180 - r1.theta_deg), d2 = bin_bow_deg(b2) - (180 - r2.theta_deg);
    tap_ok(fabs(d1) <= 0.05 && fabs(d2) <= 0.05,
           "phi 0-5 deg (the top): the 3-D primary peaks at %.3f deg, the 2-D trace %.3f (%+.3f); the secondary %.3f, "
           "%.3f (%+.3f): within 0.05 deg", bin_bow_deg(b1), 180 - r1.theta_deg, d1, bin_bow_deg(b2),
           180 - r2.theta_deg, d2);
    /* Fresnel along the 2-D ray: at the top the scattering plane is every interface's
     * plane of incidence, so the light keeps the polarization it has there. */
    double dop1 = (r1.ws - r1.wp) / (r1.ws + r1.wp), dop2 = (r2.ws - r2.wp) / (r2.ws + r2.wp);
    double ps1 = droplet_phase(&s.slice[0], &layout, -1, b1, 0), pp1 = droplet_phase(&s.slice[0], &layout, -1, b1, 1);
    double ps2 = droplet_phase(&s.slice[0], &layout, -1, b2, 0), pp2 = droplet_phase(&s.slice[0], &layout, -1, b2, 1);
    double t1 = (ps1 - pp1) / (ps1 + pp1), t2 = (ps2 - pp2) / (ps2 + pp2);
    tap_ok(fabs(t1 - dop1) <= 0.03 && fabs(t2 - dop2) <= 0.03,
           "and is polarized there as Fresnel says along the 2-D ray: primary %.3f (2-D %.3f), secondary %.3f (%.3f), "
           "within 0.03", t1, dop1, t2, dop2);
    int sb1 = droplet_peak_bin(&sphere, &layout, DROPLET_COL_K(1)), sb2 = droplet_peak_bin(&sphere, &layout, DROPLET_COL_K(2));
    int side = 1;
    for (int j = SPHEROID_PHI_BINS / 2 - 1; j <= SPHEROID_PHI_BINS / 2; j++) {
        int a1 = droplet_peak_bin(&s.slice[j], &layout, DROPLET_COL_K(1));
        int a2 = droplet_peak_bin(&s.slice[j], &layout, DROPLET_COL_K(2));
        side &= abs(a1 - sb1) <= 1 && abs(a2 - sb2) <= 1;
        printf("# phi %g-%g deg: primary %.3f deg, secondary %.3f deg (sphere %.3f, %.3f)\n", spheroid_phi_lo_deg(&s, j),
               spheroid_phi_hi_deg(&s, j), bin_bow_deg(a1), bin_bow_deg(a2), bin_bow_deg(sb1), bin_bow_deg(sb2));
    }
    tap_ok(side, "phi 85-95 deg (the sides): both bows within one bin of the sphere's");
    droplet_free(&mean);
    droplet_free(&sphere);
    spheroid_free(&s);
}

/* A sun 20 deg high: the bow's top and bottom see the drop differently (35.4 and 41.5 deg
 * for the primary): slice 0 against the 2-D trace's top, the last slice against its bottom. */
static void test_high_sun(void)
{
    const double lambda = 650, c = 0.95, e = 20, n = water_index(lambda);
    DropletTable mean;
    SpheroidSlices s;
    SpheroidParams p = params(lambda, 300000, c, e, 0, SPHEROID_PHI_BINS);
    if (!tap_ok(spheroid_trace(&mean, &s, &layout, &p) == 0, "trace the spheroid under a %g deg sun", e))
        return;
    double worst = 0;
    char what[256] = "";
    for (int end = 0; end < 2; end++)
        for (int k = 1; k <= 2; k++) {
            double want = 180 - bow_end(c, n, e, k, !end).theta_deg;
            double got = bin_bow_deg(droplet_peak_bin(&s.slice[end ? s.nphi - 1 : 0], &layout, DROPLET_COL_K(k)));
            worst = fmax(worst, fabs(got - want));
            snprintf(what + strlen(what), sizeof what - strlen(what), "%s%s %s %.3f (2-D %.3f)", end || k > 1 ? ", " : "",
                     end ? "bottom" : "top", k == 1 ? "primary" : "secondary", got, want);
        }
    tap_ok(worst <= 0.05, "sun %g deg high, axis ratio %g, %g nm: %s: within 0.05 deg (worst %.3f)", e, c, lambda, what, worst);
    droplet_free(&mean);
    spheroid_free(&s);
}

static void test_determinism(void)
{
    DropletTable a, b;
    SpheroidSlices sa, sb;
    SpheroidParams p = params(500, 5000, 0.8, 10, 5, SPHEROID_PHI_BINS);
    spheroid_trace(&a, &sa, &layout, &p);
    spheroid_trace(&b, &sb, &layout, &p);
    size_t len = 2 * (size_t)a.ncols * (size_t)a.nbins * sizeof(double);
    int same = !memcmp(a.energy, b.energy, len);
    for (int j = 0; j < sa.nphi; j++)
        same &= !memcmp(sa.slice[j].energy, sb.slice[j].energy, len);
    tap_ok(same, "the same parameters and seed give the same tables, bit for bit");
    droplet_free(&b);
    spheroid_free(&sb);
    p.ray.seed = 2;
    spheroid_trace(&b, &sb, &layout, &p);
    tap_ok(memcmp(a.energy, b.energy, len) != 0, "another seed other jitter");
    droplet_free(&a);
    droplet_free(&b);
    spheroid_free(&sa);
    spheroid_free(&sb);
    p.nphi = 0;
    tap_ok(spheroid_trace(&a, &sa, &layout, &p) == -1 && !sa.slice && !a.energy, "0 phi bins are refused, nothing left allocated");
}

/* --- populations: mixtures, Beard-Chuang shapes, drop sizes. */

static size_t table_len(const DropletTable *t) { return 2 * (size_t)t->ncols * (size_t)t->nbins; }

/* The worst total variation over 45 deg groups of phi between a and the mean of b and c
 * (c NULL: b itself). */
static double worst_tv_mean(const SpheroidSlices *a, const SpheroidSlices *b, const SpheroidSlices *c)
{
    const int group = SPHEROID_PHI_BINS / 4;
    double worst = 0;
    for (int j = 0; j < a->nphi; j += group) {
        DropletTable ma, mb, mc;
        if (merge_slices(a, j, j + group, &ma) || merge_slices(b, j, j + group, &mb) ||
            merge_slices(c ? c : b, j, j + group, &mc))
            return 1e9;
        for (size_t k = 0; k < table_len(&mb); k++)
            mb.energy[k] = 0.5 * (mb.energy[k] + mc.energy[k]);
        worst = fmax(worst, tv_distance(&ma, &mb, 2));
        droplet_free(&ma);
        droplet_free(&mb);
        droplet_free(&mc);
    }
    return worst;
}

static SpheroidPopulation spheroid_pop(double axis_ratio, double weight, uint64_t rays)
{
    SpheroidPopulation q;
    memset(&q, 0, sizeof q);
    q.shape = SPHEROID_SHAPE_SPHEROID;
    q.axis_ratio = axis_ratio;
    q.weight = weight;
    q.rays = rays;
    return q;
}

/* A twinned bow's mixture 1:0.5,0.95:0.5 is the mean of the sphere's and the spheroid's
 * tables, within the jitter's noise: that of two mixtures of other seeds. A mixture of
 * one population is its table, to the bit. */
static void test_mixture(void)
{
    const uint64_t rays = 400000;
    SpheroidPopulation mix[2] = { spheroid_pop(1.0, 0.5, rays / 2), spheroid_pop(0.95, 0.5, rays / 2) };
    SpheroidParams p = params(650, rays, 1.0, 0, 0, SPHEROID_PHI_BINS), q = p;
    p.pop = mix;
    p.npop = 2;
    DropletTable m[5];
    SpheroidSlices s[5];
    SpheroidParams seed2 = p, one = params(650, rays, 0.95, 0, 0, SPHEROID_PHI_BINS);
    seed2.ray.seed = 2;
    q.spec.axis_ratio = 1.0;
    int bad = spheroid_trace(&m[0], &s[0], &layout, &p) | spheroid_trace(&m[1], &s[1], &layout, &q) |
              spheroid_trace(&m[2], &s[2], &layout, &one) | spheroid_trace(&m[3], &s[3], &layout, &seed2);
    if (!tap_ok(!bad, "trace a mixture, its two populations on their own, and the mixture with another seed"))
        return;
    double tv = worst_tv_mean(&s[0], &s[1], &s[2]), noise = worst_tv_mean(&s[0], &s[3], NULL);
    tap_ok(tv <= 1.2 * noise, "axis ratios 1:0.5,0.95:0.5 (650 nm, sun at the horizon, %llu rays): every 45 deg of phi "
           "is the mean of the sphere's and the 0.95 spheroid's tables: total variation %.2e, within 1.2 x that of "
           "two mixtures of other seeds (%.2e)", (unsigned long long)rays, tv, noise);
    SpheroidPopulation single = spheroid_pop(0.95, 1.0, rays);
    SpheroidParams alone = one;
    alone.pop = &single;
    alone.npop = 1;
    spheroid_trace(&m[4], &s[4], &layout, &alone);
    int same = !memcmp(m[4].energy, m[2].energy, table_len(&m[2]) * sizeof(double));
    for (int j = 0; j < s[2].nphi; j++)
        same &= !memcmp(s[4].slice[j].energy, s[2].slice[j].energy, table_len(&m[2]) * sizeof(double));
    tap_ok(same, "a mixture of one population (0.95:1) is that spheroid's table, bit for bit");
    for (int k = 0; k < 5; k++) {
        droplet_free(&m[k]);
        spheroid_free(&s[k]);
    }
}

/* Beard & Chuang's axis ratio against the fit as Brandes et al. (2002) print it, in cm,
 * evaluated term by term; the flattening the issue quotes (about 5 % at 0.8 mm radius,
 * 20 % at 2 mm); spheres below 0.45 mm. */
static void test_bc_axis_ratio(void)
{
    const double d_mm[] = { 1.0, 1.6, 2.0, 3.0, 4.0, 5.0, 7.0 };
    double worst = 0;
    for (size_t i = 0; i < sizeof d_mm / sizeof d_mm[0]; i++) {
        double d = d_mm[i] / 10.0; /* cm */
        double want = 1.0048 + 0.0057 * d - 2.628 * pow(d, 2) + 3.682 * pow(d, 3) - 1.677 * pow(d, 4);
        worst = fmax(worst, fabs(dropshape_bc_axis_ratio(d_mm[i]) - want));
    }
    tap_ok(worst < 1e-12, "Beard-Chuang axis ratio at 1..7 mm diameter is Brandes et al.'s polynomial in cm (worst %.1e)",
           worst);
    double a08 = dropshape_bc_axis_ratio(1.6), a2 = dropshape_bc_axis_ratio(4.0);
    tap_ok(1 - a08 > 0.03 && 1 - a08 < 0.07 && 1 - a2 > 0.15 && 1 - a2 < 0.25,
           "drops of 0.8 mm radius are %.1f %% short, of 2 mm %.1f %% (about 5 %% and 20 %%)", 100 * (1 - a08),
           100 * (1 - a2));
    tap_ok(dropshape_bc_axis_ratio(0.1) == 1.0 && dropshape_bc_axis_ratio(0.44) == 1.0 && dropshape_bc_axis_ratio(0.46) < 1.0,
           "drops below 0.45 mm diameter are spheres (%.6f at 0.46 mm)", dropshape_bc_axis_ratio(0.46));
}

/* The outlines: the 4 mm row is Mishchenko's distorted drop (ampld.lp.f, DROP); each
 * outline's height over width is the fit's within 1.5 %; the base (t = 180 deg) is the
 * flatter pole; convex up to 5.5 mm, concave at 6 mm; all zero (a sphere) below 0.45 mm. */
static void test_bc_outlines(void)
{
    const double mishchenko[DROPSHAPE_TERMS] = { -0.0481, 0.0359, -0.1263, 0.0244, 0.0091, -0.0099,
                                                 0.0015, 0.0025, -0.0016, -0.0002, 0.0010 };
    double c[DROPSHAPE_TERMS], worst = 0, worst_axis = 0, at = 0;
    dropshape_bc_series(4.0, c);
    for (int n = 0; n < DROPSHAPE_TERMS; n++)
        worst = fmax(worst, fabs(c[n] - mishchenko[n]));
    tap_ok(worst < 1e-12, "the 4 mm outline's coefficients are Mishchenko's distorted water drop's (%.1e)", worst);
    int flat_base = 1, convex = 1;
    for (double d = 1.0; d <= 5.5 + 1e-9; d += 0.25) {
        DropOutline o;
        dropshape_bc_series(d, c);
        dropshape_outline(c, &o);
        double e = fabs(o.axis_ratio / dropshape_bc_axis_ratio(d) - 1);
        if (e > worst_axis) {
            worst_axis = e;
            at = d;
        }
        double top = 0, base = 0; /* second differences of r: the flatter pole bends less */
        for (int n = 0; n < DROPSHAPE_TERMS; n++) {
            top += n * n * c[n];
            base += n * n * c[n] * (n % 2 ? -1 : 1);
        }
        double r0 = 1, r1 = 1;
        for (int n = 0; n < DROPSHAPE_TERMS; n++) {
            r0 += c[n];
            r1 += c[n] * (n % 2 ? -1 : 1);
        }
        flat_base &= (r1 + base) / (r1 * r1) < (r0 + top) / (r0 * r0); /* curvature (r - r'') / r^2 at the poles */
        convex &= o.min_curvature > 0;
    }
    tap_ok(worst_axis < 0.015, "each outline's height over width is the fit's within 1.5 %% (worst %.2f %% at %.2f mm)",
           100 * worst_axis, at);
    tap_ok(flat_base, "every outline's base (180 deg from the top) is flatter than its top");
    DropOutline o6, o0;
    dropshape_bc_series(6.0, c);
    dropshape_outline(c, &o6);
    dropshape_bc_series(0.4, c);
    dropshape_outline(c, &o0);
    int zero = 1;
    for (int n = 0; n < DROPSHAPE_TERMS; n++)
        zero &= c[n] == 0.0;
    tap_ok(convex && o6.min_curvature < 0, "convex from 1 to 5.5 mm, concave at 6 mm (least curvature %.3f)", o6.min_curvature);
    tap_ok(zero && fabs(o0.volume - 4 * PI / 3) < 1e-9 && fabs(o0.axis_ratio - 1) < 1e-9,
           "a 0.4 mm drop is a sphere: no coefficients, volume 4 pi / 3 (%.12f)", o0.volume);
    /* Its shadow against the spheroid's of its height over width (equal volumes). */
    DropOutline o4;
    double rho[DROPSHAPE_PSI_BINS], worst_shadow = 0;
    dropshape_bc_series(4.0, c);
    dropshape_outline(c, &o4);
    for (int e = 0; e <= 60; e += 30) {
        double r2 = pow(3 * o4.volume / (4 * PI), 2.0 / 3.0);
        double got = dropshape_shadow(&o4, e, 0, rho) / (PI * r2), want = populations_spheroid_shadow(o4.axis_ratio, e);
        worst_shadow = fmax(worst_shadow, fabs(got / want - 1));
    }
    tap_ok(worst_shadow < 0.01, "the 4 mm outline's shadow in sunlight 0, 30 and 60 deg high is the equal-volume "
           "spheroid's of its axis ratio within 1 %% (%.2f %%)", 100 * worst_shadow);
}

/* An outline population of the given coefficients under the tracer's sun. */
static SpheroidPopulation outline_pop(const double *c, double elevation_deg, uint64_t rays)
{
    SpheroidPopulation q;
    memset(&q, 0, sizeof q);
    q.shape = SPHEROID_SHAPE_BEARD_CHUANG;
    dropshape_outline(c, &q.outline);
    q.axis_ratio = q.outline.axis_ratio;
    dropshape_shadow(&q.outline, elevation_deg, DROPSHAPE_COVER_MARGIN, q.shadow_rho);
    q.weight = 1.0;
    q.rays = rays;
    return q;
}

/* The outline tracer (Newton on the gauge, the shadow's cover) with no coefficients is
 * a sphere: as far from the sphere's table (droplet.c, 4e6 rays) as the spheroid tracer's
 * sphere of as many rays, whose noise it has (both 7e-4 at 3e5 rays, 1.7e-4 and 1.9e-4
 * at 1.2e6: the jitter, no bias); a 4 mm outline hands out every ray's power. */
static void test_outline_tracer(void)
{
    const double zero[DROPSHAPE_TERMS] = { 0 };
    const uint64_t rays = 600000;
    SpheroidPopulation sph = outline_pop(zero, 0, rays);
    SpheroidParams p = params(550, rays, 1.0, 0, 0, SPHEROID_PHI_BINS), quadric = p;
    p.pop = &sph;
    p.npop = 1;
    DropletTable mean, qmean, sphere;
    SpheroidSlices s, qs;
    DropletParams dp = { 550, 8, 4000000, 7 };
    if (!tap_ok(spheroid_trace(&mean, &s, &layout, &p) == 0 && droplet_trace(&sphere, &layout, &dp) == 0 &&
                    spheroid_trace(&qmean, &qs, &layout, &quadric) == 0,
                "trace an outline without coefficients, a spheroid of axis ratio 1 and the sphere"))
        return;
    int at = 0;
    double worst = worst_tv(&s, &sphere, SPHEROID_PHI_BINS / 4, 2, &at), area = dropshape_shadow(&sph.outline, 0, 0, sph.shadow_rho);
    double noise = worst_tv(&qs, &sphere, SPHEROID_PHI_BINS / 4, 2, &at);
    tap_ok(worst <= 1.25 * noise && tv_distance(&mean, &sphere, 2) <= 1.25 * tv_distance(&qmean, &sphere, 2) &&
               s.unconverged == 0 && fabs(area / PI - 1) < 1e-3,
           "an outline without coefficients is a sphere: p(theta) in every 45 deg of phi as near the sphere's as the "
           "spheroid tracer's sphere (total variation %.2e and %.2e; phi-averages %.2e and %.2e; %llu rays, %.2f %% of "
           "them past the shadow); no crossing unconverged; its shadow pi to %.1e", worst, noise,
           tv_distance(&mean, &sphere, 2), tv_distance(&qmean, &sphere, 2), (unsigned long long)rays,
           100.0 * (double)s.missed / (double)rays, fabs(area / PI - 1));
    droplet_free(&qmean);
    spheroid_free(&qs);
    droplet_free(&mean);
    droplet_free(&sphere);
    spheroid_free(&s);
    double c[DROPSHAPE_TERMS];
    dropshape_bc_series(4.0, c);
    SpheroidPopulation bc = outline_pop(c, 20, 40000);
    p = params(650, 40000, 1.0, 20, 0, SPHEROID_PHI_BINS);
    p.pop = &bc;
    p.npop = 1;
    spheroid_trace(&mean, &s, &layout, &p);
    double slices = 0;
    for (int j = 0; j < s.nphi; j++)
        slices += table_energy(&s.slice[j]) / s.nphi;
    tap_ok(s.worst_ray_error <= 1e-12 && fabs(slices - 1) <= 1e-12 && s.unconverged == 0,
           "a 4 mm Beard-Chuang outline under a sun 20 deg high: every ray hands out its power to %.1e; over all "
           "(theta, phi) %.1e; %llu total internal reflections, %llu rays past the shadow, %llu crossings unconverged",
           s.worst_ray_error, fabs(slices - 1), (unsigned long long)s.total_reflections, (unsigned long long)s.missed,
           (unsigned long long)s.unconverged);
    droplet_free(&mean);
    spheroid_free(&s);
}

/* The mean angle from the antisolar point of the primary's light (k = 1) at the top of
 * the bow (phi 0-5 deg) between 30 and 43 deg, and its brightest bin there. */
static double top_primary_deg(const SpheroidSlices *s, double *peak_deg)
{
    double sum = 0, wsum = 0, best = -1;
    for (int bin = 0; bin < layout.nbins; bin++) {
        double a = bin_bow_deg(bin), e = droplet_energy(&s->slice[0], DROPLET_COL_K(1), bin, 2);
        if (a < 30 || a > 43)
            continue;
        sum += a * e;
        wsum += e;
        double p = droplet_phase(&s->slice[0], &layout, DROPLET_COL_K(1), bin, 2);
        if (p > best) {
            best = p;
            *peak_deg = a;
        }
    }
    return sum / wsum;
}

/* Marshall-Palmer rain of Beard-Chuang spheroids under a sun at the horizon: more rain,
 * bigger and flatter drops, the primary's top further in. */
static void test_rain_rate(void)
{
    const double rate[] = { 1, 5, 25, 100 };
    double top[4], peak[4] = { 0 };
    char what[256] = "";
    int ok = 1;
    for (int i = 0; i < 4; i++) {
        SizesSpec z = { SIZES_MARSHALL_PALMER, 0, 0, rate[i], 50, 2000, SPHEROID_DEFAULT_RADII };
        SpheroidSpec spec = { .shape = SPHEROID_SHAPE_SPHEROID, .axis_rule = SPHEROID_AXIS_BEARD_CHUANG };
        SizesNodes n;
        Populations pops;
        SpheroidParams p = params(650, 200000, 1.0, 0, 0, SPHEROID_PHI_BINS);
        DropletTable mean;
        SpheroidSlices s;
        if (sizes_nodes(&z, &n) || populations_build(&spec, &n, p.ray.rays, &pops)) {
            tap_ok(0, "Marshall-Palmer %g mm/h populations", rate[i]);
            return;
        }
        p.pop = pops.pop;
        p.npop = pops.count;
        ok &= spheroid_trace(&mean, &s, &layout, &p) == 0;
        top[i] = top_primary_deg(&s, &peak[i]);
        snprintf(what + strlen(what), sizeof what - strlen(what), "%s%g mm/h %.3f (peak %.2f)", i ? ", " : "",
                 rate[i], top[i], peak[i]);
        ok &= i == 0 || top[i] < top[i - 1];
        droplet_free(&mean);
        spheroid_free(&s);
        populations_free(&pops);
        sizes_free(&n);
    }
    tap_ok(ok, "Marshall-Palmer rain of Beard-Chuang spheroids, 650 nm, sun at the horizon: the primary's light at the "
           "top (phi 0-5 deg, 30-43 deg) is centred at %s deg: inwards as the rain rate rises", what);
}

int main(void)
{
    if (!tap_ok(buckets_init(&layout, 0.05, 10) == NULL, "default bins"))
        return tap_done();
    test_determinism();
    test_energy();
    test_top_and_sides();
    test_high_sun();
    test_sphere_turned();
    test_sphere_limit();
    test_bc_axis_ratio();
    test_bc_outlines();
    test_mixture();
    test_outline_tracer();
    test_rain_rate();
    buckets_free(&layout);
    return tap_done();
}
