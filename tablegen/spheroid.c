/* spheroid.c — the 3-D vector ray tracer through a spheroidal drop: Snell, reflection,
 * Fresnel's complex amplitudes per interface, binned by θ and φ. */
#include "spheroid.h"
#include "spheroid_wave.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/fresnel.h"
#include "../common/maths.h"
#include "rng.h"
#include "sun.h"

#define DEG (PI / 180.0)
#define TILT_STREAM 0x5DEECE66Dull /* mixed into the band's stream for the canting draws */
#define PHI_CELLS 1024            /* lookup cells over the pseudo-angle's [0, 2] */
#define POPULATION_STREAM 0xD1B54A32D192ED03ull /* mixed in for each further population */
#define NEWTON_MAX 200            /* Newton steps for one crossing of a Beard-Chuang drop */
#define NEWTON_TOL 1e-13          /* its last step, in units of the drop's scale */

/* The inner loop's helpers are inline: called from a few places each, they would not be
 * at -O2, and their calls cost about 15 % of the time. */
typedef struct {
    double x, y, z;
} Vec3;

static Vec3 vec3(double x, double y, double z) { Vec3 v = { x, y, z }; return v; }
static double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static Vec3 axpy(double a, Vec3 x, Vec3 y) { return vec3(a * x.x + y.x, a * x.y + y.y, a * x.z + y.z); }
static Vec3 scale(double a, Vec3 x) { return vec3(a * x.x, a * x.y, a * x.z); }
static Vec3 cross(Vec3 a, Vec3 b)
{
    return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static Vec3 unit(Vec3 v) { return scale(1.0 / sqrt(dot(v, v)), v); }
static double norm2(double complex z) { return creal(z) * creal(z) + cimag(z) * cimag(z); }
static double clamp01(double x) { return x < 0.0 ? 0.0 : x > 1.0 ? 1.0 : x; }

/* The drop: x·Mx = 1 with M = I + q a aᵀ, a the symmetry axis, q = 1 / c² − 1 for the
 * axis ratio c (q = 0: the unit sphere). */
typedef struct {
    Vec3 axis;
    double q;
    const DropOutline *outline; /* a Beard-Chuang drop (the quadric's q unused), else NULL */
} Drop;

static Vec3 drop_m(const Drop *g, Vec3 v) { return axpy(g->q * dot(g->axis, v), g->axis, v); }
static Vec3 drop_normal(const Drop *g, Vec3 p) { return unit(drop_m(g, p)); } /* outward */
/* From p on the surface along d inwards to the surface's other side; *m its normal there.
 * The point is put back onto the surface along the ray from the centre, so rounding does
 * not pile up: it is off by rounding only, and one Newton step for 1 / sqrt(p·Mp) near 1
 * is exact. */
static Vec3 drop_across(const Drop *g, Vec3 p, Vec3 d, Vec3 *m)
{
    Vec3 md = drop_m(g, d);
    p = axpy(-2.0 * dot(p, md) / dot(d, md), d, p);
    double ap = dot(g->axis, p), k = 1.5 - 0.5 * (dot(p, p) + g->q * ap * ap);
    p = scale(k, p);
    *m = unit(axpy(g->q * ap * k, g->axis, p));
    return p;
}

/* Where the line q + t d first meets the drop (q inside its shadow). */
static Vec3 drop_entry(const Drop *g, Vec3 q, Vec3 d)
{
    Vec3 md = drop_m(g, d);
    double a = dot(d, md), b = dot(q, md), c = dot(q, drop_m(g, q)) - 1.0;
    return axpy((-b - sqrt(fmax(0.0, b * b - a * c))) / a, d, q);
}

/* A Beard-Chuang drop is its gauge gamma(x) = |x| / P(u), u = x.axis / |x| (dropshape.h):
 * 1 on the surface, below inside. For a convex drop it is a convex function of the
 * position, so along any line it crosses 1 at most twice, and Newton's steps from outside
 * the crossing toward it (the tangent lies under the curve) close in on it from that side
 * without passing it: from the bounding sphere inwards, the crossing nearest that end. */
static double gauge(const DropOutline *o, Vec3 axis, Vec3 x, Vec3 *grad)
{
    double l = sqrt(dot(x, x)), u = dot(x, axis) / l, p, dp;
    u = u < -1.0 ? -1.0 : u > 1.0 ? 1.0 : u;
    dropshape_eval(o->c, u, &p, &dp);
    Vec3 xh = scale(1.0 / l, x);
    *grad = axpy(-dp / (p * p), axpy(-u, xh, axis), scale(1.0 / p, xh)); /* outward */
    return l / p;
}

/* Newton along p + t d from t toward gamma = 1 (dir +1: t grows, from the line's far
 * side before the drop; -1: from beyond it). Returns 1 with *x the crossing put onto the
 * surface along the ray from the centre and *m its outward normal, or 0 when the line
 * passes by (the gauge turns while still outside) or leaves t_stop; *done is 0 when the
 * steps ran out. The last point evaluated is within NEWTON_TOL of the crossing: gamma's
 * gradient is the same all along the ray from the centre (gamma is homogeneous of degree
 * 1), so it is the normal at x / gamma(x), which is on the surface. */
static int newton_crossing(const Drop *g, Vec3 p, Vec3 d, double t, double dir, double t_stop, Vec3 *x, Vec3 *m,
                           int *done)
{
    *done = 1;
    for (int it = 0; it < NEWTON_MAX; it++) {
        Vec3 grad, at = axpy(t, d, p);
        double gamma = gauge(g->outline, g->axis, at, &grad), gm = gamma - 1.0, gd = dot(grad, d);
        if (!(dir * gd < 0.0) && gm > 0.0)
            return 0; /* past the gauge's least value, still outside: no crossing */
        double step = gd != 0.0 ? gm / gd : 0.0;
        if (fabs(step) <= NEWTON_TOL * g->outline->r_max || it + 1 == NEWTON_MAX) {
            *done = it + 1 < NEWTON_MAX;
            *x = scale(1.0 / gamma, at);
            *m = unit(grad);
            return 1;
        }
        t -= step;
        if (dir * (t - t_stop) > 0.0)
            return 0;
    }
    return 0;
}

/* From p on a Beard-Chuang drop along d inwards to its other side: from the bounding
 * sphere's exit back to the crossing (from a tighter bounding spheroid's, no fewer steps). */
static Vec3 outline_across(const Drop *g, Vec3 p, Vec3 d, Vec3 *m, uint64_t *unconverged)
{
    double r = g->outline->r_max, pd = dot(p, d);
    double t_out = -pd + sqrt(fmax(0.0, pd * pd - dot(p, p) + r * r));
    int done;
    Vec3 x, grad;
    if (!newton_crossing(g, p, d, t_out, -1.0, -r, &x, m, &done)) { /* grazing to rounding: it leaves where it is */
        gauge(g->outline, g->axis, p, &grad);
        *m = unit(grad);
        x = p;
    }
    if (!done)
        (*unconverged)++;
    return x;
}

/* Where the line q + t d first meets a Beard-Chuang drop, or 0 when it misses it. */
static int outline_entry(const Drop *g, Vec3 q, Vec3 d, Vec3 *p, Vec3 *m, uint64_t *unconverged)
{
    double r = g->outline->r_max, qd = dot(q, d), h = qd * qd - dot(q, q) + r * r;
    if (!(h > 0.0))
        return 0;
    int done;
    int hit = newton_crossing(g, q, d, -qd - sqrt(h), 1.0, -qd + sqrt(h), p, m, &done);
    if (!done)
        (*unconverged)++;
    return hit && done;
}

/* The drop's shadow on the plane through its centre across the light d: an ellipse of
 * semi-axis 1 along h1 (perpendicular to the axis) and b2 along h2 = d × h1. */
typedef struct {
    Vec3 h1, h2;
    double b2;
} Shadow;

static Shadow drop_shadow(const Drop *g, Vec3 d, Vec3 fallback_h1)
{
    Shadow s;
    Vec3 c = cross(g->axis, d);
    s.h1 = dot(c, c) > 1e-24 ? unit(c) : fallback_h1;
    s.h2 = cross(d, s.h1);
    double cos_g = dot(g->axis, d), c2 = 1.0 / (1.0 + g->q); /* axis ratio squared */
    s.b2 = sqrt(c2 * (1.0 - cos_g * cos_g) + cos_g * cos_g);
    return s;
}

/* The point of the shadow that v, a point of the unit disc across the light, is stretched
 * to: along h2 by b2, a symmetric map, so that a ray's azimuth in the shadow stays close to
 * its azimuth ψ around the light (the same for a sphere, however canted). */
static Vec3 shadow_point(const Shadow *s, Vec3 v)
{
    return axpy(s->b2 * dot(s->h2, v), s->h2, scale(dot(s->h1, v), s->h1));
}

static Vec3 reflect(Vec3 d, Vec3 m) { return axpy(-2.0 * dot(d, m), m, d); }

/* Snell in vector form: d meets a surface of normal m facing it, eta = n_from / n_to
 * (below the critical angle). */
static inline Vec3 refract(Vec3 d, Vec3 m, double eta)
{
    double cos_i = -dot(m, d);
    double cos_t = sqrt(fmax(0.0, 1.0 - eta * eta * (1.0 - cos_i * cos_i)));
    return axpy(eta * cos_i - cos_t, m, scale(eta, d));
}

/* The field of both input polarizations as Jones vectors [input][s, p] in the basis
 * (s, s × d) of the plane across the direction of travel d. */
typedef struct {
    Vec3 s;
    double complex e[2][2];
} Field;

/* The s direction of the plane of incidence (d, m); at normal incidence any is: keep's. */
static Vec3 incidence_s(Vec3 d, Vec3 m, Vec3 keep)
{
    Vec3 c = cross(d, m);
    return dot(c, c) > 1e-24 ? unit(c) : keep;
}

/* The field resolved in the plane of incidence on the surface of normal m: its new s,
 * along d × m, is c s + s' (s × d) with (c, s') ∝ (s·(d × m), −s·m), a rotation of the
 * basis in the plane across d. At normal incidence any basis is the plane's: kept. */
static inline void rebase(Field *f, Vec3 d, Vec3 m)
{
    double c = dot(f->s, cross(d, m)), s = -dot(f->s, m), l2 = c * c + s * s;
    if (!(l2 > 1e-24))
        return;
    double l = 1.0 / sqrt(l2);
    c *= l;
    s *= l;
    for (int i = 0; i < 2; i++) {
        double complex es = f->e[i][0], ep = f->e[i][1];
        f->e[i][0] = c * es + s * ep;
        f->e[i][1] = c * ep - s * es;
    }
    f->s = axpy(c, f->s, scale(s, cross(f->s, d)));
}

/* f's s and p parts times real amplitudes (refraction, reflection below the critical angle). */
static inline void times(Field *f, double as, double ap)
{
    for (int i = 0; i < 2; i++) {
        f->e[i][0] *= as;
        f->e[i][1] *= ap;
    }
}

static double complex cmul(double complex a, double complex b)
{
    return CMPLX(creal(a) * creal(b) - cimag(a) * cimag(b), creal(a) * cimag(b) + cimag(a) * creal(b));
}

/* The same past the critical angle, where they are complex (no C99 Annex G care for
 * infinities needed: everything is finite). */
static void times_complex(Field *f, double complex as, double complex ap)
{
    for (int i = 0; i < 2; i++) {
        f->e[i][0] = cmul(f->e[i][0], as);
        f->e[i][1] = cmul(f->e[i][1], ap);
    }
}

/* Σ |E|² over both inputs: 2 for an unpolarized ray of power 1. */
static inline double power(const Field *f)
{
    return norm2(f->e[0][0]) + norm2(f->e[0][1]) + norm2(f->e[1][0]) + norm2(f->e[1][1]);
}

typedef struct {
    Vec3 d0, up, side;     /* the sunlight's direction, and the frame φ is measured in */
    double n;
    int max_k, nphi;
    const BucketLayout *b;
    double vox_per_rad;
    double edge[SPHEROID_PHI_MAX + 1];    /* the slices' edges as pseudo-angles */
    unsigned short cell_slice[PHI_CELLS]; /* the slice at each cell's start */
    SpheroidSlices *out;
    double ray_sum;        /* power the current ray handed out */
    double hit_weight;     /* the weights of the rays that met the drop */
    uint64_t paths;
} Tracer;

/* A pseudo-angle in [0, 2], increasing with φ ∈ [0, π] of the direction (a, b ≥ 0):
 * 0 at φ = 0, 1 at 90 deg, 2 at 180 deg; no atan2 in the inner loop. */
static double pseudo_angle(double a, double b)
{
    double l = fabs(a) + b;
    if (!(l > 0))
        return 0.0;
    return a >= 0 ? b / l : 2.0 - b / l;
}

/* The φ slice of the view −dx, from the cell its pseudo-angle falls in and at most a
 * few steps past the edges inside that cell. */
static int slice_of(const Tracer *t, Vec3 dx)
{
    double q = pseudo_angle(-dot(dx, t->up), fabs(dot(dx, t->side)));
    int cell = (int)(q * (0.5 * PHI_CELLS));
    int j = t->cell_slice[cell < PHI_CELLS ? cell : PHI_CELLS - 1];
    while (j + 1 < t->nphi && q >= t->edge[j + 1])
        j++;
    return j;
}

/* θ's bin of the exit direction dx. */
static int bin_of(const Tracer *t, Vec3 dx)
{
    double c = dot(dx, t->d0);
    double th = acos(c < -1.0 ? -1.0 : c > 1.0 ? 1.0 : c);
    int v = (int)(th * t->vox_per_rad);
    return t->b->vox_bin[v < t->b->nvox ? v : t->b->nvox - 1];
}

/* Hands the light f (leaving along dx, ray weight w) to column col: its parts across and
 * along the scattering plane (d0, dx). */
static inline void deposit(Tracer *t, int col, Vec3 dx, const Field *f, double w)
{
    int bin = bin_of(t, dx), j = slice_of(t, dx);
    double total = power(f), across = 0.5 * total;
    Vec3 c = cross(t->d0, dx); /* across the scattering plane, of length sin θ */
    double c2 = dot(c, c);
    if (c2 > 1e-24) { /* else straight on or back: no plane, split evenly */
        double cs = dot(f->s, c), cp = dot(cross(f->s, dx), c);
        across = (norm2(cs * f->e[0][0] + cp * f->e[0][1]) + norm2(cs * f->e[1][0] + cp * f->e[1][1])) / c2;
    }
    double *e = t->out->slice[j].energy + 2 * ((size_t)col * (size_t)t->b->nbins + (size_t)bin);
    e[0] += w * across;
    e[1] += w * (total > across ? total - across : 0.0);
    t->ray_sum += 0.5 * w * total;
    t->paths++;
}

/* Inside from p along d with field f: every internal hit lets out what it transmits; once
 * no more than DROPLET_TAIL_EPS is left inside, all of it leaves at the next exit (in
 * whichever column: the orders up to max_k miss at most that much of a ray, which
 * droplet.c still traces through them all). */
static void trace_inside(Tracer *t, const Drop *g, Vec3 p, Vec3 d, Field f, double w)
{
    int tail = DROPLET_COL_K(t->max_k + 1);
    for (int k = 0;; k++) {
        Vec3 m;
        p = g->outline ? outline_across(g, p, d, &m, &t->out->unconverged) : drop_across(g, p, d, &m);
        rebase(&f, d, m);
        FresnelComplex a = fresnel_amplitude_complex(clamp01(dot(d, m)), 1.0 / t->n);
        int col = k <= t->max_k ? DROPLET_COL_K(k) : tail;
        if (a.total) {
            t->out->total_reflections++;
            times_complex(&f, a.as, a.ap);
        } else {
            double rs = creal(a.as), rp = creal(a.ap);
            Vec3 dx = refract(d, scale(-1.0, m), t->n);
            if (power(&f) <= DROPLET_TAIL_EPS) {
                deposit(t, col, dx, &f, w); /* all that is left */
                return;
            }
            Field x = f;
            times(&x, sqrt(clamp01(1.0 - rs * rs)), sqrt(clamp01(1.0 - rp * rp)));
            deposit(t, col, dx, &x, w);
            times(&f, rs, rp);
        }
        d = reflect(d, m);
        if (k == DROPLET_TAIL_MAX_ORDERS) { /* still bright: let it out where it goes */
            deposit(t, tail, d, &f, w);
            t->out->trapped++;
            return;
        }
    }
}

/* One ray of weight w through the point q of the drop's shadow plane. */
static void trace_ray(Tracer *t, const Drop *g, Vec3 q, double w)
{
    Vec3 p, m;
    if (!g->outline) {
        p = drop_entry(g, q, t->d0);
        m = drop_normal(g, p);
    } else if (!outline_entry(g, q, t->d0, &p, &m, &t->out->unconverged)) {
        t->out->missed++;
        return;
    }
    t->hit_weight += w;
    Field f = { incidence_s(t->d0, m, t->side), { { 1, 0 }, { 0, 1 } } };
    FresnelAmplitude a = fresnel_amplitude(clamp01(-dot(t->d0, m)), t->n);
    Field r = f;
    times(&r, a.as, a.ap);
    deposit(t, DROPLET_COL_EXT, reflect(t->d0, m), &r, w);
    times(&f, sqrt(1.0 - a.as * a.as), sqrt(1.0 - a.ap * a.ap));
    trace_inside(t, g, p, refract(t->d0, m, 1.0 / t->n), f, w);
}

/* A drop's axis: vertical, tilted by two Gaussian components of σ sigma_rad. */
static Vec3 drop_axis(double sigma_rad, uint64_t *rng)
{
    if (!(sigma_rad > 0))
        return vec3(0, 0, 1);
    double r = sigma_rad * sqrt(-2.0 * log(1.0 - rng_uniform(rng))), az = 2.0 * PI * rng_uniform(rng);
    double tx = r * cos(az), ty = r * sin(az), tilt = hypot(tx, ty);
    double k = tilt > 0 ? sin(tilt) / tilt : 1.0;
    return vec3(k * tx, k * ty, cos(tilt));
}

/* The rays' strata. u = ρ² is cut into as many equal cells as rays, one ray each, so the
 * φ-average is as quiet as a sphere's table of as many rays. ψ covers half the shadow,
 * [0, 180) deg: the drops and their canting are symmetric under the mirror through the
 * vertical plane of the sun (y → −y), which takes a ray to one of the other half that
 * scatters the same light into the same θ and folded φ. It is cut into npsi strata
 * aligned with the φ slices, and each block of npsi consecutive u cells gives stratum m
 * its cell (lattice·m + shift) mod npsi, shift random per block: every cell is as likely
 * to go to any stratum (unbiased), each stratum gets one ray per block (stratified in u
 * on its own), and the golden-ratio lattice spreads the cells of any run of neighbouring
 * strata evenly over the block, so wider ranges of φ are as well stratified as their
 * rays allow. The last, partial block's rays take ψ anywhere. */
typedef struct {
    int npsi, lattice;
    uint64_t rays;
    double sigma_rad, q;
    const SpheroidPopulation *pop;
} Strata;

static int gcd(int a, int b) { return b ? gcd(b, a % b) : a; }

/* The whole number nearest npsi / φ (the golden ratio) that is coprime with npsi. */
static int golden_lattice(int npsi)
{
    int g = (int)lround(npsi * 0.6180339887498949);
    for (int d = 0; d <= npsi; d++) {
        if (g - d >= 1 && gcd(g - d, npsi) == 1)
            return g - d;
        if (g + d < npsi && gcd(g + d, npsi) == 1)
            return g + d;
    }
    return 1;
}

/* The rays' mean shadow area (over π): canted drops' rays are weighted by the light each
 * drop intercepts. A compensated sum: the weights must add up to 1 to rounding. */
static double shadow_mean(const Tracer *t, const Strata *s, uint64_t rng)
{
    Drop g = { drop_axis(0, &rng), s->q, NULL };
    if (!(s->sigma_rad > 0))
        return drop_shadow(&g, t->d0, t->side).b2;
    double sum = 0, lost = 0;
    for (uint64_t i = 0; i < s->rays; i++) {
        g.axis = drop_axis(s->sigma_rad, &rng);
        double y = drop_shadow(&g, t->d0, t->side).b2 - lost, x = sum + y;
        lost = (x - sum) - y;
        sum = x;
    }
    return sum / (double)s->rays;
}

/* A Beard-Chuang drop's rays cover its shadow in sectors: the ray at (rho, psi) of the
 * unit disc goes to radius rho times the cover's radius in psi's bin, weighted by that
 * radius squared (uniform in area); the mean weight, so that they add up to about 1 (the
 * drop's table is scaled by the weight of the rays that met it, exactly). */
static double cover_mean(const SpheroidPopulation *pop)
{
    double sum = 0;
    for (int k = 0; k < DROPSHAPE_PSI_BINS; k++)
        sum += pop->shadow_rho[k] * pop->shadow_rho[k];
    return sum / DROPSHAPE_PSI_BINS;
}

/* The ray through (rho, psi) of the disc: its point in the plane across the light and
 * its weight (before the division by z). */
static Vec3 ray_point(const Tracer *t, const Strata *s, Drop *g, double rho, double psi, uint64_t *tilt, double *w)
{
    Vec3 v = axpy(rho * cos(psi), t->up, scale(rho * sin(psi), t->side));
    if (g->outline) {
        int k = (int)(psi * (DROPSHAPE_PSI_BINS / PI));
        double r = s->pop->shadow_rho[k < DROPSHAPE_PSI_BINS ? k : DROPSHAPE_PSI_BINS - 1];
        *w = r * r;
        return scale(r, v);
    }
    g->axis = drop_axis(s->sigma_rad, tilt);
    Shadow sh = drop_shadow(g, t->d0, t->side);
    *w = sh.b2;
    return shadow_point(&sh, v);
}

static void trace_strata(Tracer *t, const Strata *s, uint64_t jitter, uint64_t tilt)
{
    int outline = s->pop->shape == SPHEROID_SHAPE_BEARD_CHUANG;
    double z = (outline ? cover_mean(s->pop) : shadow_mean(t, s, tilt)) * (double)s->rays;
    uint64_t npsi = (uint64_t)s->npsi, full = s->rays / npsi * npsi, shift = 0;
    Drop g = { vec3(0, 0, 1), s->q, outline ? &s->pop->outline : NULL };
    for (uint64_t i = 0; i < s->rays; i++) {
        uint64_t m = i % npsi, cell = i;
        if (m == 0 && i < full)
            shift = rng_next(&jitter) % npsi;
        if (i < full)
            cell = i - m + ((uint64_t)s->lattice * m + shift) % npsi;
        double u = ((double)cell + rng_uniform(&jitter)) / (double)s->rays, rho = sqrt(u);
        double psi = i < full ? PI * ((double)m + rng_uniform(&jitter)) / s->npsi : PI * rng_uniform(&jitter), w;
        Vec3 q = ray_point(t, s, &g, rho, psi, &tilt, &w);
        w /= z;
        t->ray_sum = 0;
        trace_ray(t, &g, q, w);
        if (t->ray_sum > 0)
            t->out->worst_ray_error = fmax(t->out->worst_ray_error, fabs(t->ray_sum / w - 1.0));
    }
}

/* *mean as the slices' mean. */
static void slices_mean(DropletTable *mean, const SpheroidSlices *s)
{
    size_t len = 2 * (size_t)mean->ncols * (size_t)mean->nbins;
    for (size_t k = 0; k < len; k++) {
        double e = 0;
        for (int j = 0; j < s->nphi; j++)
            e += s->slice[j].energy[k];
        mean->energy[k] = e / s->nphi;
    }
}

static int alloc_slices(SpheroidSlices *s, const BucketLayout *b, const SpheroidParams *p)
{
    memset(s, 0, sizeof *s);
    s->slice = calloc((size_t)p->nphi, sizeof *s->slice);
    if (!s->slice)
        return -1;
    s->nphi = p->nphi;
    for (int j = 0; j < p->nphi; j++)
        if (droplet_alloc(&s->slice[j], b, &p->ray) != 0) {
            spheroid_free(s);
            return -1;
        }
    return 0;
}

static int alloc_all(DropletTable *mean, SpheroidSlices *s, const BucketLayout *b, const SpheroidParams *p)
{
    memset(s, 0, sizeof *s);
    if (droplet_alloc(mean, b, &p->ray) != 0)
        return -1;
    if (alloc_slices(s, b, p) != 0) {
        droplet_free(mean);
        return -1;
    }
    return 0;
}

/* The sunlight travels along +x and down, φ's up is across it in the vertical plane. */
static void tracer_init(Tracer *t, const SpheroidParams *p, const BucketLayout *b, double n, SpheroidSlices *s)
{
    double e = p->spec.sun_elevation_deg * DEG;
    memset(t, 0, sizeof *t);
    t->d0 = vec3(cos(e), 0, -sin(e));
    t->up = vec3(sin(e), 0, cos(e));
    t->side = vec3(0, 1, 0);
    t->n = n;
    t->max_k = p->ray.max_k;
    t->nphi = p->nphi;
    t->b = b;
    t->vox_per_rad = b->nvox / PI;
    for (int j = 0; j <= p->nphi; j++)
        t->edge[j] = pseudo_angle(cos(PI * j / p->nphi), sin(PI * j / p->nphi));
    for (int c = 0, j = 0; c < PHI_CELLS; c++) {
        while (j + 1 < p->nphi && 2.0 * c / PHI_CELLS >= t->edge[j + 1])
            j++;
        t->cell_slice[c] = (unsigned short)j;
    }
    t->out = s;
}

/* Population c's random stream: the band's own for the first, so that a mixture of one
 * is that population's table, and independent ones for the others. */
static uint64_t population_stream(uint64_t band, int c)
{
    if (c == 0)
        return band;
    uint64_t s = band ^ (POPULATION_STREAM * (uint64_t)c);
    return rng_next(&s);
}

/* One population into the scratch slices (cleared first), then weight times them into *s. */
static int trace_population(Tracer *t, SpheroidSlices *scratch, SpheroidSlices *s, const SpheroidParams *p,
                            const SpheroidPopulation *pop, int c)
{
    size_t len = 2 * (size_t)s->slice[0].ncols * (size_t)s->slice[0].nbins;
    for (int j = 0; j < scratch->nphi; j++)
        memset(scratch->slice[j].energy, 0, len * sizeof(double));
    Strata st = { p->nphi, golden_lattice(p->nphi), pop->rays, p->spec.cant_deg * DEG,
                  1.0 / (pop->axis_ratio * pop->axis_ratio) - 1.0, pop };
    uint64_t jitter = population_stream(droplet_band_stream(p->ray.seed, p->ray.lambda_nm), c);
    uint64_t tilt = jitter ^ TILT_STREAM;
    t->hit_weight = 0;
    trace_strata(t, &st, jitter, rng_next(&tilt));
    if (p->wave && pop->radius_um > 0 && spheroid_wave_population(scratch, t->b, p, pop, t->n) != 0)
        return -1;
    double f = pop->shape != SPHEROID_SHAPE_BEARD_CHUANG ? pop->weight
               : t->hit_weight > 0 ? pop->weight / t->hit_weight : 0.0;
    for (int j = 0; j < s->nphi; j++)
        for (size_t k = 0; k < len; k++)
            s->slice[j].energy[k] += f * scratch->slice[j].energy[k];
    return 0;
}

/* The spec's one spheroid as a population of all the rays. */
static void spec_population(const SpheroidParams *p, SpheroidPopulation *one)
{
    memset(one, 0, sizeof *one);
    one->shape = SPHEROID_SHAPE_SPHEROID;
    one->axis_ratio = p->spec.axis_ratio;
    one->weight = 1.0;
    one->rays = p->ray.rays;
}

int spheroid_trace(DropletTable *mean, SpheroidSlices *s, const BucketLayout *b, const SpheroidParams *p)
{
    memset(mean, 0, sizeof *mean);
    memset(s, 0, sizeof *s);
    SpheroidSlices scratch;
    if (p->nphi < 1 || p->nphi > SPHEROID_PHI_MAX || alloc_all(mean, s, b, p) != 0)
        return -1;
    if (alloc_slices(&scratch, b, p) != 0) {
        droplet_free(mean);
        spheroid_free(s);
        return -1;
    }
    SpheroidPopulation one;
    const SpheroidPopulation *pop = p->pop;
    int npop = p->npop;
    if (!pop) {
        spec_population(p, &one);
        pop = &one;
        npop = 1;
    }
    Tracer t;
    tracer_init(&t, p, b, mean->n, &scratch);
    int rc = 0;
    for (int c = 0; c < npop && rc == 0; c++)
        rc = trace_population(&t, &scratch, s, p, &pop[c], c);
    s->worst_ray_error = scratch.worst_ray_error;
    s->total_reflections = scratch.total_reflections;
    s->trapped = scratch.trapped;
    s->missed = scratch.missed;
    s->unconverged = scratch.unconverged;
    spheroid_free(&scratch);
    if (rc != 0) {
        droplet_free(mean);
        spheroid_free(s);
        return -1;
    }
    size_t len = 2 * (size_t)mean->ncols * (size_t)mean->nbins;
    for (int j = 0; j < s->nphi; j++)
        for (size_t k = 0; k < len; k++)
            s->slice[j].energy[k] *= s->nphi;
    slices_mean(mean, s);
    mean->paths = t.paths;
    return 0;
}

double spheroid_sun_blur(DropletTable *mean, SpheroidSlices *s, const BucketLayout *b, double diameter_deg)
{
    double worst = 0;
    for (int j = 0; j < s->nphi; j++) {
        double e = sun_disc_blur(&s->slice[j], b, diameter_deg);
        if (e < 0)
            return -1.0;
        worst = fmax(worst, e);
    }
    slices_mean(mean, s);
    return worst;
}

void spheroid_free(SpheroidSlices *s)
{
    for (int j = 0; s->slice && j < s->nphi; j++)
        droplet_free(&s->slice[j]);
    free(s->slice);
    memset(s, 0, sizeof *s);
}

double spheroid_phi_lo_deg(const SpheroidSlices *s, int j) { return 180.0 * j / s->nphi; }
double spheroid_phi_hi_deg(const SpheroidSlices *s, int j) { return 180.0 * (j + 1) / s->nphi; }
