/* test_section.c — a drop's plane section and its rainbow (tablegen/section.c), against the
 * sphere's Descartes ray and Airy's D'' (tablegen/airy.c), an independent trace written
 * here, and a wave calculation of its own: the Huygens–Fresnel integral over the exit
 * wavefront of that trace, whose maxima are the bow's and its supernumeraries' in that
 * section, to compare with Airy's theory of the section's rainbow ray. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../../common/fresnel.h"
#include "../../common/water.h"
#include "../../tablegen/airy.h"
#include "../../tablegen/buckets.h"
#include "../../tablegen/dropshape.h"
#include "../../tablegen/droplet.h"
#include "../../tablegen/spheroid.h"
#include "../../tablegen/wave.h"
#include "../../tablegen/section.h"
#include "../lib/tap.h"

#define PI_ 3.14159265358979323846
#define AI2_MAX1 1.01879297 /* the first two maxima of Ai²(−z) */
#define AI2_MAX2 3.24819758

/* ---- a trace of its own: the ellipse mapped onto the unit circle ----------------------- */

typedef struct { double a, c, n; int k; double dx, dy; } Drop;

/* Where P + t V leaves the ellipse (the farther root), through the unit circle of the
 * scaled plane (x / a, y / c); t and the outward normal there. */
static int far_hit(const Drop *d, const double p[2], const double v[2], int entry, double *t, double nrm[2])
{
    double px = p[0] / d->a, py = p[1] / d->c, vx = v[0] / d->a, vy = v[1] / d->c;
    double A = vx * vx + vy * vy, B = px * vx + py * vy, C = px * px + py * py - 1.0, D = B * B - A * C;
    if (D < 0)
        return 0;
    *t = entry ? (-B - sqrt(D)) / A : (-B + sqrt(D)) / A;
    double x = p[0] + *t * v[0], y = p[1] + *t * v[1];
    double gx = x / (d->a * d->a), gy = y / (d->c * d->c), g = hypot(gx, gy);
    nrm[0] = gx / g;
    nrm[1] = gy / g;
    return 1;
}

/* Snell's law by angles: V turned to the refracted direction about the normal N. */
static int snell(const double v[2], const double nrm[2], double eta, double out[2])
{
    double ci = -(v[0] * nrm[0] + v[1] * nrm[1]), si = (v[0] * nrm[1] - v[1] * nrm[0]);
    double st = eta * si;
    if (fabs(st) > 1)
        return 0;
    double ct = sqrt(1 - st * st);
    /* the refracted direction: -N cos t plus the tangent, on the incident ray's side */
    double tx = -nrm[1], ty = nrm[0], s = si >= 0 ? -1 : 1;
    (void)ci;
    out[0] = -nrm[0] * ct + s * tx * fabs(st);
    out[1] = -nrm[1] * ct + s * ty * fabs(st);
    return 1;
}

typedef struct { int ok; double theta, x[2], o[2], path, amp; } Ray;

static Ray trace(const Drop *d, double s)
{
    Ray r = {0};
    double v[2] = {d->dx, d->dy}, across[2] = {-d->dy, d->dx}, p[2], t, nrm[2], w[2];
    double far = 4 * fmax(d->a, d->c);
    p[0] = s * across[0] - far * v[0];
    p[1] = s * across[1] - far * v[1];
    if (!far_hit(d, p, v, 1, &t, nrm))
        return r;
    p[0] += t * v[0];
    p[1] += t * v[1];
    double ci = -(v[0] * nrm[0] + v[1] * nrm[1]);
    r.amp = sqrt(1 - fresnel_dielectric(ci, d->n).rs);
    r.path = p[0] * v[0] + p[1] * v[1];
    if (!snell(v, nrm, 1 / d->n, w))
        return r;
    for (int b = 0; b <= d->k; b++) {
        if (!far_hit(d, p, w, 0, &t, nrm))
            return r;
        p[0] += t * w[0];
        p[1] += t * w[1];
        r.path += d->n * t;
        double cj = w[0] * nrm[0] + w[1] * nrm[1];
        if (b < d->k) {
            r.amp *= fresnel_amplitude(cj, 1 / d->n).as;
            w[0] -= 2 * cj * nrm[0];
            w[1] -= 2 * cj * nrm[1];
            continue;
        }
        double in[2] = {-nrm[0], -nrm[1]};
        if (!snell(w, in, d->n, r.o))
            return r;
        r.amp *= sqrt(1 - fresnel_dielectric(cj, 1 / d->n).rs);
    }
    r.x[0] = p[0];
    r.x[1] = p[1];
    r.theta = acos(fmax(-1, fmin(1, r.o[0] * v[0] + r.o[1] * v[1])));
    r.ok = 1;
    return r;
}

/* ---- the wave: Huygens–Fresnel over the exit wavefront -------------------------------- */

/* |U(theta)|² on the half S of impact parameters from s0 to s1 (n samples): the field on
 * the exit wavefront, amplitude A sqrt(|d sigma / ds|) (sigma across the exit rays) and
 * phase k L, summed toward the direction u(theta) on the rays' own side of the incident
 * light; the ends tapered (a cosine over a fifth) so that the cut-off wavefront adds no
 * ripple of its own. */
static void huygens(const Drop *d, double s0, double s1, int n, double lambda, const double *theta, int nt,
                    double *out, double turn)
{
    double k = 2 * PI_ / lambda, ds = (s1 - s0) / (n - 1);
    double complex *u = calloc((size_t)nt, sizeof *u);
    Ray prev = trace(d, s0 - ds), cur = trace(d, s0);
    for (int i = 0; i < n; i++) {
        double s = s0 + i * ds;
        Ray next = trace(d, s + ds);
        if (!prev.ok || !cur.ok || !next.ok) {
            prev = cur, cur = next;
            continue;
        }
        /* the exit rays' spacing across their direction, per unit s */
        double dxs = (next.x[0] - prev.x[0]) / (2 * ds), dys = (next.x[1] - prev.x[1]) / (2 * ds);
        double sigma = fabs(dxs * -cur.o[1] + dys * cur.o[0]);
        double f = (double)i / (n - 1), taper = 1;
        if (f < 0.2) taper = 0.5 - 0.5 * cos(PI_ * f / 0.2);
        if (f > 0.8) taper = 0.5 - 0.5 * cos(PI_ * (1 - f) / 0.2);
        double a = cur.amp * sqrt(sigma) * taper * ds;
        for (int j = 0; j < nt; j++) {
            /* u: at angle theta from the incident direction, turned as the rays are */
            double c = cos(theta[j]), sn = turn * sin(theta[j]);
            double ux = d->dx * c - d->dy * sn, uy = d->dx * sn + d->dy * c;
            u[j] += a * cexp(I * k * (cur.path - (cur.x[0] * ux + cur.x[1] * uy)));
        }
        prev = cur, cur = next;
    }
    for (int j = 0; j < nt; j++)
        out[j] = creal(u[j] * conj(u[j]));
    free(u);
}

/* The first two local maxima of y[] (scanned from the rainbow angle towards the lit side:
 * theta[] ascending), interpolated by a parabola; deg. */
static int two_maxima(const double *theta, const double *y, int nt, double m[2])
{
    int found = 0;
    for (int j = 1; j + 1 < nt && found < 2; j++)
        if (y[j] > y[j - 1] && y[j] >= y[j + 1]) {
            double den = y[j - 1] - 2 * y[j] + y[j + 1], off = den != 0 ? 0.5 * (y[j - 1] - y[j + 1]) / den : 0;
            m[found++] = (theta[j] + off * (theta[1] - theta[0])) * 180 / PI_;
        }
    return found;
}

/* ---- the checks ---------------------------------------------------------------------- */

static void sphere_limit(void)
{
    const double lambdas[] = {0.45, 0.55, 0.65};
    for (int l = 0; l < 3; l++)
        for (int k = 1; k <= 2; k++) {
            double n = water_index(lambdas[l] * 1000);
            SectionDrop d = {250, 250, 0, n, k};
            SectionBow b;
            AiryBow a = airy_bow(n, k);
            int rc = section_bow(&d, 1, &b);
            double dth = fabs(b.theta_deg - a.theta_deg), rd2 = fabs(b.d2 * 250 * 250 / a.d2 - 1);
            tap_ok(rc == 0 && dth < 1e-6 && rd2 < 1e-4 && b.lit == (k == 1 ? 1 : -1),
                      "axis ratio 1, %.0f nm, k = %d: the section's rainbow ray is Descartes' (%.7f deg, airy.c's "
                      "%.7f) and its D'' airy.c's (relative %.1e)", lambdas[l] * 1000, k, b.theta_deg, a.theta_deg, rd2);
        }
}

static void same_trace(void)
{
    /* the module's rays against this file's, across an ellipse under a 20 deg sun */
    SectionDrop d = {260, 240, 20, 1.3335, 1};
    Drop e = {260, 240, 1.3335, 1, -cos(20 * PI_ / 180), -sin(20 * PI_ / 180)};
    double worst = 0;
    int n = 0;
    for (int i = -99; i <= 99; i++) {
        double s = 2.5 * i;
        SectionRay r = section_ray(&d, s);
        Ray q = trace(&e, s);
        if (r.ok != q.ok) {
            worst = INFINITY;
            break;
        }
        if (!r.ok)
            continue;
        n++;
        worst = fmax(worst, fabs(r.theta - q.theta) + fabs(r.path_um - q.path) * 1e-3 + fabs(r.amp[0] - q.amp));
    }
    tap_ok(worst < 1e-9 && n > 150, "an ellipse 260 x 240 um under a 20 deg sun: the section's %d rays are this "
              "test's own trace (angles, paths, amplitudes within %.1e)", n, worst);
}

/* A drop of equal-volume radius R_UM and axis ratio Q, seen in its vertical section with
 * the sun at the horizon: Airy's maxima of the section's bow against the wave's. */
static double hf_095[2]; /* the wave's maxima at axis ratio 0.95, for the tables' check */

static void against_wave(double r_um, double q, double lambda_um)
{
    double a = r_um * pow(q, -1.0 / 3.0), c = r_um * pow(q, 2.0 / 3.0), n = water_index(lambda_um * 1000);
    SectionDrop d = {a, c, 0, n, 1};
    SectionBow b;
    if (section_bow(&d, 1, &b) != 0) {
        tap_ok(0, "axis ratio %.2f: the section has a rainbow ray", q);
        return;
    }
    double g = section_gamma(&b, lambda_um);
    double airy1 = b.theta_deg + AI2_MAX1 / g * 180 / PI_, airy2 = b.theta_deg + AI2_MAX2 / g * 180 / PI_;
    /* the wave: the rays within 70 um of the rainbow ray, angles from 0.3 deg short of it */
    enum { NT = 1600, NS = 24000 };
    double *theta = malloc(NT * sizeof *theta), *y = malloc(NT * sizeof *y);
    for (int j = 0; j < NT; j++)
        theta[j] = (b.theta_deg - 0.3 + 3.0 * j / NT) * PI_ / 180;
    Drop e = {a, c, n, 1, -1, 0};
    SectionRay probe = section_ray(&d, b.s_um);
    huygens(&e, b.s_um - 70, fmin(b.s_um + 70, a * 0.9999), NS, lambda_um, theta, NT, y, probe.turn);
    double m[2] = {0, 0};
    int found = two_maxima(theta, y, NT, m);
    if (q == 0.95)
        hf_095[0] = m[0], hf_095[1] = m[1];
    double u1 = section_maximum(&d, &b, AI2_MAX1, lambda_um), u2 = section_maximum(&d, &b, AI2_MAX2, lambda_um);
    tap_ok(found == 2 && fabs(m[0] - u1) < 0.1 && fabs(m[1] - u2) < 0.1,
           "%.2f mm, axis ratio %.2f, %.0f nm, the top's section (Descartes %.3f deg): the primary's peak at %.3f "
           "deg and the first supernumerary at %.3f by the section's rays (uniform approximation), %.3f and %.3f "
           "by the Huygens-Fresnel integral over the exit wavefront (each within 0.1 deg; Airy's cubic "
           "wavefront: %.3f and %.3f)",
           r_um / 1000, q, lambda_um * 1000, b.theta_deg, u1, u2, m[0], m[1], airy1, airy2);
    free(theta);
    free(y);
}

/* The section for a direction of the bow: a sphere's is its great circle; a spheroid's at
 * the top (and bottom) is its vertical section through the axis, the light at the sun's
 * elevation in it, its top and bottom the two halves of its impact parameters; at the side
 * under a sun at the horizon its equator, a circle of radius a. */
static void sections_of_spheroid(void)
{
    double n = water_index(550);
    int turn, ok = 1;
    for (int h = 0; h <= 40; h += 20)
        for (int phi = 0; phi < 360; phi += 45) {
            SectionDrop s = section_of_spheroid(250, 250, h, phi, 138, n, 1, &turn);
            SectionBow b;
            ok &= fabs(s.a_um - 250) < 1e-9 && fabs(s.c_um - 250) < 1e-9 && section_bow_turning(&s, turn, &b) == 0 &&
                  fabs(b.theta_deg - airy_bow(n, 1).theta_deg) < 1e-6;
        }
    tap_ok(ok, "a sphere's section for every 45 deg round the bow, under suns 0, 20 and 40 deg high, is its great "
           "circle, and its rainbow ray Descartes'");
    SectionDrop top = section_of_spheroid(260, 240, 20, 0, 138, n, 1, &turn), bottom, side;
    SectionBow bt, bb, bs, v1, v2;
    int tt = turn, tb;
    bottom = section_of_spheroid(260, 240, 20, 180, 138, n, 1, &tb);
    SectionDrop vert = {260, 240, 20, n, 1};
    int rc = section_bow_turning(&top, tt, &bt) | section_bow_turning(&bottom, tb, &bb) |
             section_bow(&vert, 1, &v1) | section_bow(&vert, -1, &v2);
    double lo = fmin(v1.theta_deg, v2.theta_deg), hi = fmax(v1.theta_deg, v2.theta_deg);
    tap_ok(rc == 0 && fabs(top.a_um - 260) < 1e-9 && fabs(top.c_um - 240) < 1e-9 && fabs(top.elev_deg - 20) < 1e-9 &&
               tt == -tb && fabs(fmin(bt.theta_deg, bb.theta_deg) - lo) < 1e-9 && fabs(fmax(bt.theta_deg, bb.theta_deg) - hi) < 1e-9 &&
               hi - lo > 0.1,
           "a 260 x 240 um spheroid under a 20 deg sun: its top's and bottom's section is the vertical one, the light "
           "20 deg up in it, top and bottom its two halves (%.3f and %.3f deg, the halves' %.3f and %.3f)",
           bt.theta_deg, bb.theta_deg, lo, hi);
    side = section_of_spheroid(260, 240, 0, 90, 138, n, 1, &turn);
    rc = section_bow_turning(&side, turn, &bs);
    tap_ok(fabs(side.a_um - 260) < 1e-9 && fabs(side.c_um - 260) < 1e-9 && rc == 0 &&
               fabs(bs.theta_deg - airy_bow(n, 1).theta_deg) < 1e-6,
           "... under a sun at the horizon its side's section is its equator, a circle of 260 um (%.3f x %.3f), the "
           "sphere's bow (%.4f deg)", side.a_um, side.c_um, bs.theta_deg);
}

/* Fraser's effect in the sections: drops of Beard & Chuang's shapes, 0.1 to 0.6 mm in
 * radius, 550 nm, the sun at the horizon. At the bow's top (the vertical section) the first
 * supernumerary's angle from the antisolar point is stationary near 0.25 mm, flattening
 * pulling it in as fast as interference pushes it out, so a shower's supernumeraries stay
 * in step there; on the side (the equator, a circle) it moves out all the way. */
static void fraser(void)
{
    double n = water_index(550), best = -1, best_r = 0, side_lo = 1e9, side_hi = -1e9, top_lo = 1e9, top_hi = -1e9;
    int side_monotone = 1;
    double prev_side = -1;
    for (double r = 100; r <= 600.1; r += 12.5) {
        double q = dropshape_bc_axis_ratio(2 * r / 1000), a = r * pow(q, -1.0 / 3), c = r * pow(q, 2.0 / 3);
        SectionDrop top = {a, c, 0, n, 1}, side = {a, a, 0, n, 1};
        SectionBow bt, bs;
        if (section_bow(&top, 1, &bt) || section_bow(&side, 1, &bs)) {
            tap_ok(0, "Beard-Chuang drop of %.0f um: its sections have rainbow rays", r);
            return;
        }
        double t2 = 180 - section_maximum(&top, &bt, AI2_MAX2, 0.55), s2 = 180 - section_maximum(&side, &bs, AI2_MAX2, 0.55);
        if (t2 > best)
            best = t2, best_r = r;
        if (prev_side >= 0 && s2 <= prev_side)
            side_monotone = 0;
        prev_side = s2;
        if (r >= 150 && r <= 450) {
            top_lo = fmin(top_lo, t2), top_hi = fmax(top_hi, t2);
            side_lo = fmin(side_lo, s2), side_hi = fmax(side_hi, s2);
        }
    }
    tap_ok(best_r >= 200 && best_r <= 350 && side_monotone,
           "Fraser's effect, Beard-Chuang drops at 550 nm, the sun at the horizon: at the top the first "
           "supernumerary is stationary at %.0f um (%.3f deg from the antisolar point; 0.2-0.35 mm), spread %.3f deg "
           "over radii 0.15-0.45 mm, against %.3f deg on the side, where it moves out with size all the way",
           best_r, best, top_hi - top_lo, side_hi - side_lo);
}

/* ---- the tables: spheroid_wave.c on the traced slices -------------------------------- */

/* The traced slices of a spheroid of equal-volume radius R_UM and axis ratio Q, one band at
 * 550 nm, the sun at the horizon, with the bows' interference (--model airy): 0 or −1. */
static int wave_slices(double r_um, double q, uint64_t rays, BucketLayout *b, DropletTable *mean, SpheroidSlices *s)
{
    const double fine[1][2] = {{115, 165}};
    if (buckets_init_regions(b, 0.02, 25, fine, 1))
        return -1;
    SpheroidPopulation pop = {.shape = SPHEROID_SHAPE_SPHEROID, .axis_ratio = q, .radius_um = r_um, .weight = 1, .rays = rays};
    SpheroidParams p = {{550, 8, rays, 1}, {.shape = SPHEROID_SHAPE_SPHEROID, .axis_ratio = q}, SPHEROID_PHI_BINS, &pop, 1, 1};
    return spheroid_trace(mean, s, b, &p);
}

/* The first N maxima of slice J's s light on lo..hi deg (the bins' centres, a parabola). */
static int slice_maxima(const DropletTable *sl, const BucketLayout *b, double lo, double hi, double *m, int n)
{
    int found = 0;
    double prev2 = -1, prev = -1, th_prev = 0, step = 0;
    for (int bin = 0; bin < b->nbins && found < n; bin++) {
        double th = 0.5 * (buckets_theta_lo_deg(b, bin) + buckets_theta_hi_deg(b, bin));
        if (th < lo || th > hi)
            continue;
        double y = droplet_phase(sl, b, -1, bin, 0);
        if (prev2 >= 0 && prev > prev2 && prev >= y) {
            double den = prev2 - 2 * prev + y, off = den != 0 ? 0.5 * (prev2 - y) / den : 0;
            m[found++] = th_prev + off * step;
        }
        step = th - th_prev;
        prev2 = prev, prev = y, th_prev = th;
    }
    return found;
}

/* In the table: at axis ratio 1 the slices' bow is Airy's for the sphere (airy.c's table
 * at 0.25 mm: test_wave.c holds that within 0.05 deg of Mie's); at 0.95 the top's is the
 * Huygens-Fresnel integral's of its vertical section (against_wave's), its side the
 * sphere of its equator's. */
static void tables(void)
{
    BucketLayout b;
    DropletTable mean;
    SpheroidSlices s;
    double n = water_index(550);
    if (wave_slices(250, 1.0, 400000, &b, &mean, &s)) {
        tap_ok(0, "the wave slices of a 0.25 mm sphere are traced");
        return;
    }
    SectionDrop sphere = {250, 250, 0, n, 1};
    SectionBow w;
    section_bow(&sphere, 1, &w);
    double want[3], got[3] = {0, 0, 0};
    const double z[3] = {AI2_MAX1, AI2_MAX2, 4.82009921};
    for (int i = 0; i < 3; i++)
        want[i] = w.theta_deg + z[i] / section_gamma(&w, 0.55) * 180 / PI_;
    int f = slice_maxima(&s.slice[0], &b, w.theta_deg, w.theta_deg + 3.5, got, 3);
    tap_ok(f == 3 && fabs(got[0] - want[0]) < 0.05 && fabs(got[1] - want[1]) < 0.05 && fabs(got[2] - want[2]) < 0.05,
           "--model airy, axis ratio 1, 0.25 mm, 550 nm: the top slice's peak and first two supernumeraries at %.3f, "
           "%.3f, %.3f deg, Airy's for the sphere at %.3f, %.3f, %.3f (within 0.05 deg)",
           got[0], got[1], got[2], want[0], want[1], want[2]);
    spheroid_free(&s);
    droplet_free(&mean);
    buckets_free(&b);
    if (wave_slices(250, 0.95, 2000000, &b, &mean, &s)) {
        tap_ok(0, "the wave slices of a 0.25 mm spheroid are traced");
        return;
    }
    double top[2] = {0, 0}, side[2] = {0, 0}, a = 250 * pow(0.95, -1.0 / 3.0);
    int ft = slice_maxima(&s.slice[0], &b, 143.8, 147, top, 2), fs = slice_maxima(&s.slice[SPHEROID_PHI_BINS / 2], &b, 138, 141, side, 2);
    SectionDrop eq = {a, a, 0, n, 1};
    SectionBow we;
    section_bow(&eq, 1, &we);
    double s1 = section_maximum(&eq, &we, AI2_MAX1, 0.55), s2 = section_maximum(&eq, &we, AI2_MAX2, 0.55);
    tap_ok(ft == 2 && fabs(top[0] - hf_095[0]) < 0.1 && fabs(top[1] - hf_095[1]) < 0.1 && fs == 2 &&
               fabs(side[0] - s1) < 0.05 && fabs(side[1] - s2) < 0.05,
           "--model airy, axis ratio 0.95, 0.25 mm: the top slice's peak and first supernumerary at %.3f and %.3f deg "
           "(the vertical section's Huygens-Fresnel integral, above: %.3f and %.3f, within 0.1 deg), the side's "
           "at %.3f and %.3f (its equator's, a %.1f um sphere: %.3f and %.3f, within 0.05 deg)",
           top[0], top[1], hf_095[0], hf_095[1], side[0], side[1], a, s1, s2);
    spheroid_free(&s);
    droplet_free(&mean);
    buckets_free(&b);
}

int main(void)
{
    sphere_limit();
    same_trace();
    against_wave(250, 1.00, 0.55);
    against_wave(250, 0.98, 0.55);
    against_wave(250, 0.95, 0.55);
    sections_of_spheroid();
    fraser();
    tables();
    return tap_done();
}
