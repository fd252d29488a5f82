/* spheroid_wave.c — interference for the traced slices of one drop size (spheroid_wave.h). */
#include "spheroid_wave.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airy.h"
#include "section.h"
#include "../common/maths.h"

#define WAVE_LIT_DEG 6.0    /* the window: this far into the lit side of the section's bow */
#define WAVE_DARK_DEG 2.0   /* and this far into its dark side */
#define WAVE_CAL_LO 2.5     /* the geometric scale matched this far into the lit side ... */
#define WAVE_CAL_HI 5.5     /* ... to this */
#define WAVE_SAMPLES 4      /* points a bin's wave intensity is averaged over */
#define WAVE_BRANCH_MAX 20000 /* rays sampled along each branch */
#define WAVE_NEAR_ZETA 0.02 /* the caustic's limits taken this near it */

/* One branch of rays from the rainbow ray outwards: impact parameter, angle (deg), the
 * far-field phase k (L − x . o), Fresnel's product per polarization and the cumulated
 * power from the rainbow ray. */
typedef struct {
    int n;
    double s[WAVE_BRANCH_MAX], th[WAVE_BRANCH_MAX], ph[WAVE_BRANCH_MAX];
    double amp[2][WAVE_BRANCH_MAX], cum[2][WAVE_BRANCH_MAX];
} Branch;

typedef struct {
    SectionBow bow;
    double gamma;
    Branch br[2];
    double c_ai[2], c_aip[2]; /* the dark side's Airy coefficients per polarization */
} Bow;

/* Samples a branch from the rainbow ray towards DIR until the rays stop leaving or pass
 * the window. */
static void sample_branch(const SectionDrop *d, Bow *w, int dir, double k_um, Branch *br)
{
    double hw = fmax(d->a_um, d->c_um), ds = hw / 4000.0, reach = (WAVE_LIT_DEG + 0.5) * PI / 180.0;
    br->n = 0;
    for (int i = 0; i < WAVE_BRANCH_MAX; i++) {
        double s = w->bow.s_um + dir * ds * i;
        SectionRay r = section_ray(d, s);
        if (!r.ok || fabs(s) >= hw)
            break;
        int m = br->n++;
        br->s[m] = s;
        br->th[m] = r.theta;
        br->ph[m] = section_far_phase(&r, k_um);
        for (int pol = 0; pol < 2; pol++) {
            br->amp[pol][m] = r.amp[pol];
            br->cum[pol][m] = m ? br->cum[pol][m - 1] + 0.5 * ds * (r.amp[pol] * r.amp[pol] +
                                                                 br->amp[pol][m - 1] * br->amp[pol][m - 1])
                                : 0.0;
        }
        if (w->bow.lit * (r.theta - w->bow.theta_deg * PI / 180.0) > reach)
            break;
    }
}

/* Where on the branch the angle is th (rad): the index i with th between i and i + 1
 * and the fraction; −1 where the branch does not reach it. */
static int locate(const Bow *w, const Branch *br, double th, double *f)
{
    int lit = w->bow.lit, lo = 0, hi = br->n - 1; /* lit (th[i] - th) rises along the branch */
    if (br->n < 2 || lit * (br->th[lo] - th) > 0 || lit * (br->th[hi] - th) <= 0)
        return -1;
    while (hi - lo > 1) {
        int m = (lo + hi) / 2;
        *(lit * (br->th[m] - th) <= 0 ? &lo : &hi) = m;
    }
    double a = lit * (br->th[lo] - th), b = lit * (br->th[hi] - th);
    *f = a / (a - b);
    return lo;
}

static double lerp(const double *v, int i, double f) { return v[i] + f * (v[i + 1] - v[i]); }

/* The wave's intensity per radian at th (rad) on the lit side, by the uniform approximation:
 * the two rays' signed amplitudes per unit angle, their phase difference; NAN without two. */
static double lit_intensity(const Bow *w, double th, int pol, double *zeta_out, double *sum, double *diff)
{
    double a[2], ph[2];
    for (int b = 0; b < 2; b++) {
        const Branch *br = &w->br[b];
        double f;
        int i = locate(w, br, th, &f);
        if (i < 0)
            return NAN;
        double dth = fabs(br->th[i + 1] - br->th[i]) / fabs(br->s[i + 1] - br->s[i]);
        a[b] = lerp(br->amp[pol], i, f) / sqrt(dth);
        ph[b] = lerp(br->ph, i, f);
    }
    double zeta = pow(0.75 * fabs(ph[1] - ph[0]), 2.0 / 3.0), ai = airy_ai(-zeta), aip = airy_aip(-zeta);
    *sum = PI * (a[0] + a[1]) * (a[0] + a[1]) * sqrt(zeta);
    *diff = PI * (a[0] - a[1]) * (a[0] - a[1]) / sqrt(zeta);
    if (zeta_out)
        *zeta_out = zeta;
    return *sum * ai * ai + *diff * aip * aip;
}

/* The dark side's continuation: the lit side's two terms at the caustic (taken a little
 * into the lit side), on Airy's functions of the dark side's argument. */
static void dark_coefficients(Bow *w)
{
    double th = w->bow.theta_deg * PI / 180.0 + w->bow.lit * pow(WAVE_NEAR_ZETA, 1.5) / w->gamma;
    for (int pol = 0; pol < 2; pol++) {
        double sum = 0, diff = 0;
        if (isnan(lit_intensity(w, th, pol, NULL, &sum, &diff)))
            sum = diff = 0;
        w->c_ai[pol] = sum;
        w->c_aip[pol] = diff;
    }
}

/* The wave's intensity per radian at th (rad), either side. */
static double intensity(const Bow *w, double th, int pol)
{
    double delta = w->bow.lit * (th - w->bow.theta_deg * PI / 180.0), sum, diff;
    if (delta * w->gamma > pow(WAVE_NEAR_ZETA, 1.5)) {
        double v = lit_intensity(w, th, pol, NULL, &sum, &diff);
        return isnan(v) ? 0.0 : v;
    }
    double z = -w->gamma * delta, ai = airy_ai(z), aip = airy_aip(z);
    return w->c_ai[pol] * ai * ai + w->c_aip[pol] * aip * aip;
}

/* The geometric energy of the rays between the two that leave at th (rad). */
static double geometric_to(const Bow *w, double th, int pol)
{
    double e = 0, f;
    for (int b = 0; b < 2; b++) {
        int i = locate(w, &w->br[b], th, &f);
        if (i < 0)
            return w->bow.lit * (th - w->bow.theta_deg * PI / 180.0) <= 0 ? 0.0 : NAN;
        e += lerp(w->br[b].cum[pol], i, f);
    }
    return e;
}

static double bin_geometric(const Bow *w, double lo_deg, double hi_deg, int pol)
{
    double a = geometric_to(w, lo_deg * PI / 180, pol), b = geometric_to(w, hi_deg * PI / 180, pol);
    return isnan(a) || isnan(b) ? NAN : fabs(b - a);
}

/* Slice SL's order k: near the section's bow the traced energies are the wave's, on the
 * traced geometric scale (the section's rays matched to the slice over the lit side). */
static void correct_slice(DropletTable *sl, const BucketLayout *b, const Bow *w, int k)
{
    int col = DROPLET_COL_K(k), lit = w->bow.lit;
    double th_r = w->bow.theta_deg;
    for (int pol = 0; pol < 2; pol++) {
        double traced = 0, model = 0;
        for (int bin = 0; bin < b->nbins; bin++) {
            double lo = buckets_theta_lo_deg(b, bin), hi = buckets_theta_hi_deg(b, bin);
            double dl = lit * (0.5 * (lo + hi) - th_r), g = bin_geometric(w, lo, hi, pol);
            if (dl < WAVE_CAL_LO || dl > WAVE_CAL_HI || isnan(g))
                continue;
            traced += sl->energy[2 * ((size_t)col * b->nbins + bin) + pol];
            model += g;
        }
        if (!(model > 0) || !(traced > 0))
            continue;
        double alpha = traced / model;
        for (int bin = 0; bin < b->nbins; bin++) {
            double lo = buckets_theta_lo_deg(b, bin), hi = buckets_theta_hi_deg(b, bin);
            double dl = lit * (0.5 * (lo + hi) - th_r);
            if (dl < -WAVE_DARK_DEG || dl > WAVE_LIT_DEG || isnan(bin_geometric(w, lo, hi, pol)))
                continue;
            double wave = 0;
            for (int q = 0; q < WAVE_SAMPLES; q++)
                wave += intensity(w, (lo + (hi - lo) * (q + 0.5) / WAVE_SAMPLES) * PI / 180, pol);
            wave *= (hi - lo) * PI / 180 / WAVE_SAMPLES;
            sl->energy[2 * ((size_t)col * b->nbins + bin) + pol] = alpha * wave;
        }
    }
}

int spheroid_wave_population(SpheroidSlices *s, const BucketLayout *b, const SpheroidParams *p,
                             const SpheroidPopulation *pop, double n)
{
    double q = pop->axis_ratio > 0 ? pop->axis_ratio : 1.0, r = pop->radius_um;
    double a = r * pow(q, -1.0 / 3.0), c = r * pow(q, 2.0 / 3.0), lambda_um = p->ray.lambda_nm * 1e-3;
    Bow *w = malloc(sizeof *w);
    if (!w)
        return -1;
    for (int k = 1; k <= 2 && k <= p->ray.max_k; k++) {
        AiryBow sphere = airy_bow(n, k);
        for (int j = 0; j < s->nphi; j++) {
            double phi = 180.0 * (j + 0.5) / s->nphi;
            int turn;
            SectionDrop d = section_of_spheroid(a, c, p->spec.sun_elevation_deg, phi, sphere.theta_deg, n, k, &turn);
            memset(w, 0, sizeof *w);
            if (section_bow_turning(&d, turn, &w->bow) != 0)
                continue;
            w->gamma = section_gamma(&w->bow, lambda_um);
            for (int br = 0; br < 2; br++)
                sample_branch(&d, w, br ? 1 : -1, 2 * PI / lambda_um, &w->br[br]);
            dark_coefficients(w);
            correct_slice(&s->slice[j], b, w, k);
        }
    }
    free(w);
    return 0;
}
