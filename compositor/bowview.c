/* bowview.c — where the bows fall in the image (see bowview.h). */
#define _POSIX_C_SOURCE 200809L
#include "bowview.h"

#include "../common/maths.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEG (PI / 180.0)
#define FIT_MIN_POINTS 12
#define FIT_MAX_RMS_PX 1.0 /* above this the camera is taken for not a perspective one */

double bowview_peak_deg(const PhaseSet *ps, int k, double lo, double hi)
{
    double best = -1, at = 0.5 * (lo + hi);
    for (int i = 0; i < ps->nbins; i++) {
        double mid = 0.5 * (ps->edge[i] + ps->edge[i + 1]);
        double p = ps->p[(size_t)k * ps->nbins + i];
        if (mid >= lo && mid <= hi && p > best) {
            best = p;
            at = mid;
        }
    }
    return at;
}

/* The arcs of a circle's bins that are in view: runs of set bins, widest first. */
static void circle_arcs(const unsigned char *bin, BowCircle *c)
{
    int n = 0, start = -1;
    for (int i = 0; i < BOWVIEW_BINS; i++)
        n += bin[i];
    c->in_view = (double)n / BOWVIEW_BINS;
    c->narcs = 0;
    if (n == 0)
        return;
    if (n == BOWVIEW_BINS) {
        c->narcs = 1;
        c->arc_from[0] = 0;
        c->arc_to[0] = 360;
        return;
    }
    for (int i = 0; i < BOWVIEW_BINS; i++) /* a run starts after an unset bin */
        if (!bin[i] && bin[(i + 1) % BOWVIEW_BINS]) {
            start = (i + 1) % BOWVIEW_BINS;
            break;
        }
    int from[BOWVIEW_BINS], len[BOWVIEW_BINS], runs = 0;
    for (int j = 0; j < BOWVIEW_BINS; j++) {
        int i = (start + j) % BOWVIEW_BINS;
        if (!bin[i])
            continue;
        if (j == 0 || !bin[(i + BOWVIEW_BINS - 1) % BOWVIEW_BINS]) {
            from[runs] = i;
            len[runs++] = 0;
        }
        len[runs - 1]++;
    }
    for (int a = 0; a < BOWVIEW_ARCS && a < runs; a++) {
        int w = a;
        for (int r = a + 1; r < runs; r++)
            if (len[r] > len[w])
                w = r;
        int f = from[w], l = len[w];
        from[w] = from[a];
        len[w] = len[a];
        from[a] = f;
        len[a] = l;
        c->arc_from[a] = f * 360 / BOWVIEW_BINS;
        c->arc_to[a] = ((f + l) * 360 / BOWVIEW_BINS) % 360;
        c->narcs++;
    }
}

/* Symmetric 9x9 eigenproblem by cyclic Jacobi rotations: the eigenvector of the smallest
 * eigenvalue into v. */
static void smallest_eigenvector(double a[9][9], double v[9])
{
    double e[9][9] = { { 0 } };
    for (int i = 0; i < 9; i++)
        e[i][i] = 1;
    for (int sweep = 0; sweep < 60; sweep++) {
        double off = 0;
        for (int p = 0; p < 9; p++)
            for (int q = p + 1; q < 9; q++)
                off += a[p][q] * a[p][q];
        if (off < 1e-30)
            break;
        for (int p = 0; p < 9; p++)
            for (int q = p + 1; q < 9; q++) {
                if (fabs(a[p][q]) < 1e-300)
                    continue;
                double th = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
                double t = (th >= 0 ? 1 : -1) / (fabs(th) + sqrt(th * th + 1));
                double c = 1 / sqrt(t * t + 1), s = t * c;
                for (int k = 0; k < 9; k++) { /* columns p, q */
                    double kp = a[k][p], kq = a[k][q];
                    a[k][p] = c * kp - s * kq;
                    a[k][q] = s * kp + c * kq;
                }
                for (int k = 0; k < 9; k++) { /* rows p, q */
                    double pk = a[p][k], qk = a[q][k];
                    a[p][k] = c * pk - s * qk;
                    a[q][k] = s * pk + c * qk;
                }
                for (int k = 0; k < 9; k++) {
                    double kp = e[k][p], kq = e[k][q];
                    e[k][p] = c * kp - s * kq;
                    e[k][q] = s * kp + c * kq;
                }
            }
    }
    int m = 0;
    for (int i = 1; i < 9; i++)
        if (a[i][i] < a[m][m])
            m = i;
    for (int k = 0; k < 9; k++)
        v[k] = e[k][m];
}

typedef struct {
    double u, v, d[3]; /* image position (-1..1 each way) and direction (U, V, antisolar) */
    int use;
} FitPoint;

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The projective map from direction to image, fitted to the points in use (DLT). */
static void fit_homography(const FitPoint *pt, int n, double h[9])
{
    double a[9][9] = { { 0 } };
    for (int i = 0; i < n; i++) {
        if (!pt[i].use)
            continue;
        const double *d = pt[i].d;
        double r1[9] = { -d[0], -d[1], -d[2], 0, 0, 0, pt[i].u * d[0], pt[i].u * d[1], pt[i].u * d[2] };
        double r2[9] = { 0, 0, 0, -d[0], -d[1], -d[2], pt[i].v * d[0], pt[i].v * d[1], pt[i].v * d[2] };
        for (int p = 0; p < 9; p++)
            for (int q = 0; q < 9; q++)
                a[p][q] += r1[p] * r1[q] + r2[p] * r2[q];
    }
    smallest_eigenvector(a, h);
}

/* Squared error of point i in output pixels. */
static double fit_err2(const double h[9], const FitPoint *p, int w, int hh)
{
    double z = dot3(h + 6, p->d);
    double du = (dot3(h, p->d) / z - p->u) * 0.5 * w, dv = (dot3(h + 3, p->d) / z - p->v) * 0.5 * hh;
    return du * du + dv * dv;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The perspective fit, robust to rain seen otherwise than directly that the probe and
 * the mixing test let through (through rippled water, say: smooth but off the camera):
 * first refitted to the better half of the points (those within the median error, or 1
 * px), FIT_TRIM_ROUNDS times, then to every point within 3 times the median error of
 * those (or 1 px), twice. It holds when those points are at least half of them and
 * within FIT_MAX_RMS_PX. */
#define FIT_TRIM_ROUNDS 4
static void fit_point(FitPoint *pt, int n, int w, int hh, BowView *v, double hout[9], double *keep_out)
{
    double h[9], rms = 0, *e2 = malloc(sizeof(double) * (size_t)n), *all = malloc(sizeof(double) * (size_t)n);
    int used = 0, rounds = FIT_TRIM_ROUNDS + 3;
    for (int round = 0; e2 && all && round < rounds; round++) {
        fit_homography(pt, n, h);
        double sum = 0;
        used = 0;
        for (int i = 0; i < n; i++) {
            all[i] = fit_err2(h, &pt[i], w, hh);
            if (pt[i].use) {
                e2[used++] = all[i];
                sum += all[i];
            }
        }
        rms = used ? sqrt(sum / used) : INFINITY;
        if (round == rounds - 1 || used == 0)
            break;
        double keep;
        if (round < FIT_TRIM_ROUNDS) {
            memcpy(e2, all, sizeof(double) * (size_t)n);
            qsort(e2, (size_t)n, sizeof *e2, cmp_double);
            keep = fmax(e2[n / 2], 1.0);
        } else {
            qsort(e2, (size_t)used, sizeof *e2, cmp_double);
            keep = fmax(9 * e2[used / 2], 1.0);
        }
        for (int i = 0; i < n; i++)
            pt[i].use = all[i] <= keep;
        *keep_out = keep;
    }
    if (!e2 || !all)
        used = 0;
    int half = 2 * used >= n;
    if (!half && all) { /* the error over every point, as the report gives it */
        double sum = 0;
        for (int i = 0; i < n; i++)
            sum += all[i];
        rms = sqrt(sum / n);
    }
    free(e2);
    free(all);
    v->fit_rms_px = rms;
    v->fitted = half && used >= FIT_MIN_POINTS && isfinite(rms) && rms <= FIT_MAX_RMS_PX && h[8] != 0;
    if (!v->fitted)
        return;
    memcpy(hout, h, sizeof h);
    v->x_px = (h[2] / h[8] + 1) * 0.5 * w;
    v->y_px = (h[5] / h[8] + 1) * 0.5 * hh;
    double zs = 0; /* the side of the camera the rain's directions are on */
    for (int i = 0; i < n; i++)
        if (pt[i].use)
            zs += dot3(h + 6, pt[i].d);
    v->behind = (zs > 0) != (h[8] > 0);
}

/* ψ at a grey sub-pixel's centre: the probe (a quarter of the size) interpolated
 * bilinearly round the circle (ψ wraps at 360), over the neighbours that saw rain. */
static float psi_at(const BowAzimuth *az, const RainGrey *g, int x, int y)
{
    double fx = (x + 0.5) * az->w / g->w - 0.5, fy = (y + 0.5) * az->h / g->h - 0.5;
    int x0 = (int)floor(fx), y0 = (int)floor(fy);
    double c = 0, s = 0, wsum = 0;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int px = x0 + i, py = y0 + j;
            if (px < 0 || py < 0 || px >= az->w || py >= az->h)
                continue;
            float psi = az->psi_deg[(size_t)py * az->w + px];
            double w = (i ? fx - x0 : 1 - (fx - x0)) * (j ? fy - y0 : 1 - (fy - y0));
            if (!isfinite(psi) || w <= 0)
                continue;
            c += w * cos(psi * DEG);
            s += w * sin(psi * DEG);
            wsum += w;
        }
    if (wsum <= 0 || (c == 0 && s == 0))
        return NAN;
    double a = atan2(s, c) / DEG;
    return (float)(a < 0 ? a + 360 : a);
}

/* Whether the probe pixel under grey sub-pixel (x, y) saw rain: it sees the rain seen
 * directly only, so where it saw none the grey pass's rain is seen in a mirror. */
static int probe_sees(const BowAzimuth *az, const RainGrey *g, int x, int y)
{
    int px = (int)((x + 0.5) * az->w / g->w), py = (int)((y + 0.5) * az->h / g->h);
    if (px >= az->w)
        px = az->w - 1;
    if (py >= az->h)
        py = az->h - 1;
    return isfinite(az->psi_deg[(size_t)py * az->w + px]);
}

/* Whether α jumps about at lit sub-pixel (x, y): along x or y, with both neighbours lit,
 * its second difference above JUMPY_DEG and above its slope. Rain seen directly has α
 * smooth across the image (its second difference a small part of its slope, but at the
 * antisolar point itself); rain seen through rippled water or uneven glass does not. */
#define JUMPY_DEG 0.5
static int probe_sees(const BowAzimuth *az, const RainGrey *g, int x, int y);
static int jumpy(const RainGrey *g, const BowAzimuth *az, int x, int y)
{
    const RainSample *s = g->at;
    size_t i = (size_t)y * g->w + x;
    for (int axis = 0; axis < 2; axis++) {
        size_t step = axis ? (size_t)g->w : 1;
        int has_prev = axis ? y > 0 : x > 0, has_next = axis ? y + 1 < g->h : x + 1 < g->w;
        if (!has_prev || !has_next || !(s[i - step].s > 0) || !(s[i + step].s > 0))
            continue;
        /* Beside a mirror's edge its neighbour sees other angles: not a jump of its own. */
        if (!probe_sees(az, g, axis ? x : x - 1, axis ? y - 1 : y) || !probe_sees(az, g, axis ? x : x + 1, axis ? y + 1 : y))
            continue;
        /* At the antisolar point α = |the angle| has a kink: within two steps of it. */
        if (s[i].alpha <= 2 * fmax(fabs(s[i + step].alpha - s[i].alpha), fabs(s[i].alpha - s[i - step].alpha)))
            continue;
        double d1 = 0.5 * fabs(s[i + step].alpha - s[i - step].alpha);
        double d2 = fabs(s[i + step].alpha - 2.0 * s[i].alpha + s[i - step].alpha);
        if (d2 > JUMPY_DEG && d2 > d1)
            return 1;
    }
    return 0;
}

/* Whether the probe pixel under grey sub-pixel (x, y) has NaN values (repaired to 0): whether
 * it saw rain is not known there. */
static int probe_unknown(const BowAzimuth *az, const RainGrey *g, int x, int y)
{
    if (!az->unknown)
        return 0;
    int px = (int)((x + 0.5) * az->w / g->w), py = (int)((y + 0.5) * az->h / g->h);
    return az->unknown[(size_t)(py < az->h ? py : az->h - 1) * az->w + (px < az->w ? px : az->w - 1)];
}

/* How grey sub-pixel (x, y), lit, is seen: 0 in a mirror (the probe sees no rain there), 1
 * otherwise than directly (its angles mixed or jumping: glass, rippled water), 2 directly,
 * its azimuth into *psi; 3 at no angle a ray can have, 4 not known (the probe's NaN). */
static int seen_how(const RainGrey *g, const BowAzimuth *az, int x, int y, double tail, float *psi)
{
    /* An angle no ray can have: the grey pass's moments disagree there (the scene's own
     * media or fog sampled otherwise than in its base), unreadable (3). */
    double a = g->at[(size_t)y * g->w + x].alpha;
    if (!(a >= -0.5 && a <= 180.5)) {
        *psi = NAN;
        return 3;
    }
    if (probe_unknown(az, g, x, y)) {
        *psi = NAN;
        return 4;
    }
    *psi = probe_sees(az, g, x, y) ? psi_at(az, g, x, y) : NAN;
    if (!isfinite(*psi))
        return 0;
    return rain_mixed(g, x, y, tail) || jumpy(g, az, x, y) ? 1 : 2;
}

/* The median of v[0..n-1], n > 0 (v is sorted). */
static double median(double *v, size_t n)
{
    qsort(v, n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* How far off the fitted camera a sub-pixel may lie and count as seen directly, besides
 * the fit's own bound: ψ interpolated from the quarter-size probe, from one side at the
 * rain's edges, is off by up to half a probe pixel. */
#define SUB_OFF_PX 3.0

/* The unit direction of (α, ψ) in the antisolar frame. */
static void direction(double alpha_deg, double psi_deg, double d[3])
{
    double a = alpha_deg * DEG, p = psi_deg * DEG;
    d[0] = sin(a) * cos(p);
    d[1] = sin(a) * sin(p);
    d[2] = cos(a);
}

/* What bowview_measure works with: the grey pass and the probe, the output's size, the
 * fitted camera, and what the rain seen directly shows so far. */
typedef struct {
    const RainGrey *g;
    const BowAzimuth *az;
    int ss, w, h;
    double tail;        /* rain_noise_tail(g) */
    double hfit[9];     /* the fitted camera (with v->fitted) .. */
    double keep;        /* .. and its bound on a point's error, px² */
    unsigned char pbin[BOWVIEW_BINS], sbin[BOWVIEW_BINS]; /* azimuths where each bow is seen */
    double *extra;      /* the variance beyond the footprint of the rain seen directly */
    size_t nextra;
} Measure;

/* The fit first: one point per probe pixel with rain seen directly, at the grey sub-pixel
 * under its centre (its α, and ψ interpolated there). */
static void measure_fit(Measure *m, BowView *v)
{
    const RainGrey *g = m->g;
    const BowAzimuth *az = m->az;
    float psi;
    FitPoint *pt = malloc(sizeof *pt * (size_t)az->w * az->h);
    int n = 0;
    for (int py = 0; pt && py < az->h; py++)
        for (int px = 0; px < az->w; px++) {
            int gx = (int)((px + 0.5) * g->w / az->w), gy = (int)((py + 0.5) * g->h / az->h);
            const RainSample *s = &g->at[(size_t)gy * g->w + gx];
            if (!(s->s > 0) || seen_how(g, az, gx, gy, m->tail, &psi) != 2)
                continue;
            pt[n] = (FitPoint){ 2 * (gx + 0.5) / g->w - 1, 2 * (gy + 0.5) / g->h - 1, { 0, 0, 0 }, 1 };
            direction(s->alpha, psi, pt[n].d);
            n++;
        }
    if (pt && n >= FIT_MIN_POINTS)
        fit_point(pt, n, m->w, m->h, v, m->hfit, &m->keep);
    free(pt);
}

/* How lit sub-pixel (x, y) is seen (seen_how), its azimuth into *psi: with a perspective
 * camera found, rain far off it is not seen directly either (through rippled water or
 * glass that left its angles smooth). */
static int measure_how(const Measure *m, const BowView *v, int x, int y, float *psi)
{
    const RainGrey *g = m->g;
    const RainSample *s = &g->at[(size_t)y * g->w + x];
    int how = seen_how(g, m->az, x, y, m->tail, psi);
    if (how == 2 && v->fitted) {
        FitPoint q = { 2 * (x + 0.5) / g->w - 1, 2 * (y + 0.5) / g->h - 1, { 0, 0, 0 }, 1 };
        direction(s->alpha, *psi, q.d);
        if (fit_err2(m->hfit, &q, m->w, m->h) > fmax(m->keep, SUB_OFF_PX * SUB_OFF_PX))
            how = 1;
    }
    return how;
}

/* Sub-pixel (x, y), its rain seen directly at azimuth psi: its extra variance, the farthest
 * and nearest α, and the bows' bins its footprint in α reaches. */
static void measure_direct(Measure *m, BowView *v, int x, int y, float psi)
{
    const RainGrey *g = m->g;
    const RainSample *s = &g->at[(size_t)y * g->w + x];
    v->rain++;
    double e = rain_extra_var(g, x, y);
    if (m->extra && isfinite(e))
        m->extra[m->nextra++] = e;
    v->farthest_deg = fmax(v->farthest_deg, s->alpha);
    if (s->alpha < v->nearest_deg) {
        v->nearest_deg = s->alpha;
        v->nearest_x = (x + 0.5) / m->ss;
        v->nearest_y = (y + 0.5) / m->ss;
    }
    double gx, gy; /* the sub-pixel's footprint in α (rain.c) */
    rain_footprint(g, x, y, &gx, &gy);
    double tol = fmax(0.5, fmax(fabs(gx), fabs(gy)));
    int bin = (int)(fmod(psi + 360.0, 360.0) / (360.0 / BOWVIEW_BINS)) % BOWVIEW_BINS;
    if (fabs(s->alpha - v->primary.deg) <= tol)
        m->pbin[bin] = 1;
    if (fabs(s->alpha - v->secondary.deg) <= tol)
        m->sbin[bin] = 1;
}

int bowview_measure(const RainGrey *g, const BowAzimuth *az, int ss, double primary_deg, double secondary_deg,
                    BowView *v)
{
    Measure m = { .g = g, .az = az, .ss = ss, .w = g->w / ss, .h = g->h / ss, .tail = rain_noise_tail(g) };
    memset(v, 0, sizeof *v);
    v->primary.deg = primary_deg;
    v->secondary.deg = secondary_deg;
    v->nearest_deg = INFINITY;
    measure_fit(&m, v);
    /* Then every sub-pixel, counted by how it is seen; the variance beyond the footprint
     * of the rain seen directly, for its median. */
    m.extra = malloc(sizeof *m.extra * ((size_t)g->w * g->h + 1));
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++) {
            if (!(g->at[(size_t)y * g->w + x].s > 0))
                continue;
            v->seen++;
            float psi;
            switch (measure_how(&m, v, x, y, &psi)) {
            case 3: v->unreadable++; break;
            case 4: v->unknown++; break;
            case 0: v->mirrored++; break;
            case 1: v->mixed++; break;
            default: measure_direct(&m, v, x, y, psi);
            }
        }
    v->unsettled_deg2 = m.nextra ? median(m.extra, m.nextra) : 0;
    free(m.extra);
    circle_arcs(m.pbin, &v->primary);
    circle_arcs(m.sbin, &v->secondary);
    return v->seen == 0 || (double)v->seen < BOWVIEW_FEW * g->w * g->h ? -1 : 0;
}

static void circle_text(const char *name, const BowCircle *c, FILE *f)
{
    fprintf(f, "%s (%.1f deg) %.0f %% of its circle in view", name, c->deg, 100 * c->in_view);
    for (int a = 0; a < c->narcs; a++)
        fprintf(f, "%s%d-%d", a ? ", " : " (azimuth ", c->arc_from[a], c->arc_to[a]);
    if (c->narcs)
        fprintf(f, " deg)");
}

/* How much of the rain in view is not seen directly, in percent. */
static double indirect_pct(const BowView *v) { return v->seen ? 100.0 * (v->mirrored + v->mixed) / v->seen : 0; }

/* Where the rain not seen directly is seen: in mirrors or water (the probe does not see
 * it), through glass (its angles mixed along the ray), or both. */
static const char *indirect_where(const BowView *v)
{
    if (v->mixed == 0)
        return "in mirrors or water";
    if (v->mirrored == 0)
        return "through glass or in curved mirrors (its angles vary along the ray), or lit for an eye that is not "
               "the camera's";
    return "in mirrors, water or glass, or lit for an eye that is not the camera's";
}

/* The median variance beyond the footprint (deg²) above which the angles are unsettled:
 * the corpus's scenes whose bows stand where they should read under 1.3 (advanced/abyss.pov's
 * sea, 1.6 deg off, reads 21). */
#define UNSETTLED_DEG2 4.0

void bowview_warn(const BowView *v, FILE *f)
{
    /* From a twentieth of the rain on: the noise that gives those no angle shifts the others'
     * angles too, where it is smaller (a scene's media round the rain: the bows drawn off). */
    if (20 * v->unreadable > v->seen)
        fprintf(f, "compositor: warning: %.0f %% of what the grey pass sees as the rain's light gives an angle no "
                   "ray can have: the scene's own media or fog, sampled otherwise with the rain in it than "
                   "without, unsettle the passes' difference: the rain's light drawn there is that noise, not "
                   "the rain's, and elsewhere the same noise, smaller, moves the bows off their angles; more "
                   "media samples in the scene's own media (samples, intervals) settle it\n",
                100.0 * v->unreadable / v->seen);
    /* With a perspective camera found (else the rain seen directly is not known well
     * enough): the variance beyond the footprint far from 0 where one angle is seen. */
    if (v->fitted && fabs(v->unsettled_deg2) > UNSETTLED_DEG2)
        fprintf(f, "compositor: warning: the grey pass reads the angles of the rain seen directly unsettled (their "
                   "spread %+.1f deg^2 off what each pixel spans, the median): the scene's own media or fog "
                   "round the rain, which POV-Ray lights otherwise with the rain in them, or glass mix into the "
                   "passes' difference, and the bows may stand up to %.1f deg off their angles; MODE=bands, "
                   "which decodes no angle, renders the rain's light as POV-Ray samples it\n",
                v->unsettled_deg2, sqrt(fabs(v->unsettled_deg2)));
    if (v->rain == 0 || v->primary.in_view > 0 || v->secondary.in_view > 0)
        return;
    fprintf(f, "compositor: warning: no bow is in view: the lit rain seen directly lies %.1f to %.1f deg from the "
               "antisolar point, and the primary (%.1f deg) and the secondary (%.1f deg) fall outside it, where "
               "the rain is in shadow or out of view; Iris_Bow_Sun(Eye, Look_At, Angle) gives a sun that puts the "
               "primary in view, or light the rain there\n",
            v->nearest_deg, v->farthest_deg, v->primary.deg, v->secondary.deg);
}

/* Where the antisolar point is, or why it is not located (most_indirect: most of the rain
 * in view is not seen directly). */
static void print_antisolar(const BowView *v, int w, int h, int most_indirect, FILE *f)
{
    if (v->fitted) {
        const char *where = v->x_px >= 0 && v->x_px <= w && v->y_px >= 0 && v->y_px <= h ? "in the view"
                            : v->y_px > h ? "below the view" : v->y_px < 0 ? "above the view"
                            : v->x_px < 0 ? "left of the view" : "right of the view";
        if (v->behind)
            fprintf(f, "the antisolar point is behind the camera (it looks towards the sun's side)");
        else
            fprintf(f, "the antisolar point is at pixel (%.0f, %.0f), %s", v->x_px, v->y_px, where);
    } else if (most_indirect) {
        /* Not a kind of camera: most rain is not seen directly, and what is says too little. */
        fprintf(f, "the antisolar point is not located: most of the rain in view (%.0f %%) is seen %s, not "
                   "directly",
                indirect_pct(v), indirect_where(v));
        fprintf(f, ", and the rain seen directly (%.0f %%) is too little to locate it", 100.0 - indirect_pct(v));
        if (v->mixed > v->mirrored)
            fprintf(f, " (or the rain is lit for an eye that is not the camera's)");
    } else if (v->fit_rms_px == 0 || !isfinite(v->fit_rms_px)) {
        fprintf(f, "the antisolar point is %.1f deg from the rain pixel (%.0f, %.0f) nearest to it (not located: "
                   "too little rain seen directly to fit a camera to it)",
                v->nearest_deg, v->nearest_x, v->nearest_y);
    } else if (20 * v->mixed > v->seen) {
        /* Much of the rain seen through glass: the rest may be bent smoothly by it too. */
        fprintf(f, "the antisolar point is %.1f deg from the rain pixel (%.0f, %.0f) nearest to it (not located: "
                   "the rain's angles fit no perspective camera, %.1f px off: %.0f %% of the rain in view is seen "
                   "at angles that vary along the ray, through glass or in curved mirrors, which bend the rest "
                   "too, or the rain's eye is not the camera's)",
                v->nearest_deg, v->nearest_x, v->nearest_y, v->fit_rms_px, 100.0 * v->mixed / v->seen);
    } else {
        fprintf(f, "the antisolar point is %.1f deg from the rain pixel (%.0f, %.0f) nearest to it (not located: "
                   "the rain's angles fit no perspective camera, %.1f px off: another kind of camera, the rain's "
                   "eye not the camera's, or a lens too narrow for the light probe's azimuths, which it keeps "
                   "to 0.2 deg)",
                v->nearest_deg, v->nearest_x, v->nearest_y, v->fit_rms_px);
    }
}

/* How much of each bow's circle is in view, and of which rain. */
static void print_circles(const BowView *v, int most_indirect, FILE *f)
{
    if (most_indirect && !v->fitted)
        fprintf(f, "of the rain seen directly: ");
    else if (!v->fitted && 20 * v->mixed > v->seen)
        fprintf(f, "of the other %.0f %% of the rain in view: ", 100.0 - indirect_pct(v));
    else if (v->mirrored + v->mixed > 0 && 100 * (v->mirrored + v->mixed) >= v->seen)
        fprintf(f, "of the rain seen directly (%.0f %% of the rain in view; the rest seen %s): ", 100.0 - indirect_pct(v),
                indirect_where(v));
    circle_text("primary", &v->primary, f);
    fprintf(f, ", ");
    circle_text("secondary", &v->secondary, f);
}

void bowview_print(const BowView *v, int w, int h, FILE *f)
{
    fprintf(f, "compositor: bows: ");
    int most_indirect = 2 * (v->mirrored + v->mixed) > v->seen;
    if (20 * v->unreadable > v->seen)
        fprintf(f, "%.0f %% of the rain in view gives the grey pass no angle a ray can have (the scene's own "
                   "media or fog along the ray; those pixels are left out here); ",
                100.0 * v->unreadable / v->seen);
    if (20 * v->unknown > v->seen)
        fprintf(f, "%.0f %% of the rain in view lies where the light probe has NaN values (POV-Ray's own "
                   "numerical fault, as its media can give): how it is seen is not known there, and it is left "
                   "out here; ",
                100.0 * v->unknown / v->seen);
    if (v->rain == 0 && v->unreadable + v->unknown > v->mirrored + v->mixed) {
        fprintf(f, "the antisolar point is not located\n");
        return;
    }
    if (v->rain == 0) {
        fprintf(f, "no rain is seen directly: all the rain in view is seen %s (its bows stand where they show "
                   "them); the antisolar point is not located%s\n",
                indirect_where(v), v->mixed > v->mirrored ? ", or the rain is lit for an eye that is not the camera's" : "");
        return;
    }
    print_antisolar(v, w, h, most_indirect, f);
    fprintf(f, "; ");
    print_circles(v, most_indirect, f);
    fprintf(f, " (azimuth counter-clockwise from the right, 90 the top, facing away from the sun)\n");
}

int bowview_write(const BowView *v, int w, int h, const char *path)
{
    char tmp[4200];
    if (snprintf(tmp, sizeof tmp, "%s.tmpXXXXXX", path) >= (int)sizeof tmp)
        return -1;
    int fd = mkstemp(tmp); /* renamed into place whole: never half a report */
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        if (fd >= 0)
            close(fd), unlink(tmp);
        return -1;
    }
    fprintf(f, "width=%d\nheight=%d\nrain_subpixels=%d\nrain_seen_subpixels=%d\nrain_mirrored_subpixels=%d\n"
               "rain_mixed_subpixels=%d\nrain_unreadable_subpixels=%d\nrain_unknown_subpixels=%d\nfitted=%d\n",
            w, h, v->rain, v->seen, v->mirrored, v->mixed, v->unreadable, v->unknown, v->fitted);
    if (v->fitted)
        fprintf(f, "antisolar_x=%.3f\nantisolar_y=%.3f\nantisolar_behind=%d\n", v->x_px, v->y_px, v->behind);
    fprintf(f, "farthest_deg=%.4f\nunsettled_deg2=%.4f\n", v->farthest_deg, v->unsettled_deg2);
    fprintf(f, "fit_rms_px=%.4f\nnearest_deg=%.4f\nnearest_x=%.2f\nnearest_y=%.2f\n", v->fit_rms_px,
            v->nearest_deg, v->nearest_x, v->nearest_y);
    const BowCircle *c[2] = { &v->primary, &v->secondary };
    const char *name[2] = { "primary", "secondary" };
    for (int i = 0; i < 2; i++) {
        fprintf(f, "%s_deg=%.3f\n%s_in_view=%.4f\n", name[i], c[i]->deg, name[i], c[i]->in_view);
        for (int a = 0; a < c[i]->narcs; a++)
            fprintf(f, "%s_arc%d=%d-%d\n", name[i], a + 1, c[i]->arc_from[a], c[i]->arc_to[a]);
    }
    if (ferror(f) | (fclose(f) != 0) || rename(tmp, path) != 0) {
        remove(tmp);
        return -1;
    }
    return 0;
}
