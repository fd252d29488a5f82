/* bowview.h — where the bows fall in the image, for an author placing them: the antisolar
 * point's position and how much of the primary's and secondary's circles the rain in view
 * shows.
 *
 * From two passes POV-Ray rendered for any camera: the grey pass gives each rain
 * sub-pixel's angle α from the antisolar point, the light probe its azimuth ψ around that
 * point (iris.inc: 0 to the right, 90 the bows' top, for a viewer facing away from the
 * sun). A bow's share in view is the share of its circle's azimuths (5 deg bins) that some
 * rain sub-pixel at its angle sees. The antisolar point is where a perspective camera
 * puts the direction α = 0: the image position as a projective map of the direction
 * (α, ψ), fitted to the rain's pixels (a 3x3 homography); a camera that is not a
 * perspective one (or an eye not the camera's) leaves the fit's error large, and then only
 * the rain pixel nearest the point is given. Only the rain seen directly counts: the rain
 * the probe does not see (iris.inc draws it there not to be seen in mirrors) and the rain
 * whose angles mix along its ray (rain_mixed: through glass) is counted apart, and when it
 * is most of the rain in view the report says so. */
#ifndef IRIS_BOWVIEW_H
#define IRIS_BOWVIEW_H

#include <stdio.h>

#include "phase.h"
#include "rain.h"

typedef struct {
    int w, h;
    float *psi_deg; /* [h][w] azimuth around the antisolar point, deg; NaN where no rain */
    unsigned char *unknown; /* [h][w] 1 where the probe has NaN (POV-Ray's fault): not known */
} BowAzimuth;

#define BOWVIEW_BINS 72 /* 5 deg each */
#define BOWVIEW_ARCS 3  /* the widest arcs reported */

typedef struct {
    double deg;                   /* the bow's angle from the antisolar point */
    double in_view;               /* share of its circle in view, 0..1 */
    int narcs;                    /* arcs in view, widest first (at most BOWVIEW_ARCS) */
    int arc_from[BOWVIEW_ARCS];   /* azimuth, deg, counter-clockwise from .. */
    int arc_to[BOWVIEW_ARCS];     /* .. to */
} BowCircle;

typedef struct {
    BowCircle primary, secondary;
    int rain;                   /* rain sub-pixels seen directly: the probe saw them (it sees
                                 * no rain in mirrors or water), their angles not mixed */
    int seen;                   /* rain sub-pixels in view, however seen (the grey pass) */
    int mirrored;               /* of those, not in the probe: seen in mirrors or water */
    int mixed;                  /* of those, in the probe but their angles mixed along the
                                 * ray (glass, or an eye not the camera's) */
    int unreadable;             /* of those, at an angle no ray has (outside 0-180 deg: the
                                 * grey pass's moments unsettled by the scene's own media) */
    int unknown;                /* of those, where the probe has NaN values: not known how */
    double unsettled_deg2;      /* the median, over the rain seen directly, of its α variance
                                 * beyond its footprint's (rain_extra_var): 0 but for
                                 * rounding, unless the scene's own media unsettle it */
    int fitted;                 /* the perspective fit held */
    double x_px, y_px;          /* the antisolar point, output pixels from the top left */
    int behind;                 /* it lies behind the camera */
    double fit_rms_px;          /* the fit's error over the rain's pixels */
    double farthest_deg;        /* the largest α of the rain seen directly */
    double nearest_deg;         /* the rain pixel seeing the rain nearest to it: its α .. */
    double nearest_x, nearest_y; /* .. and its place, output pixels */
} BowView;

/* The peak of band k's phase function between lo and hi deg of α. */
double bowview_peak_deg(const PhaseSet *ps, int k, double lo, double hi);

/* Measures the view; g's sub-pixels are ss x ss per output pixel. Returns 0, or -1 when
 * no rain is in view, or next to none: v->seen sub-pixels with the rain's light, fewer
 * than BOWVIEW_FEW of every sub-pixel (a few specks of it are no bow to report on). */
#define BOWVIEW_FEW 1e-3
int bowview_measure(const RainGrey *g, const BowAzimuth *az, int ss, double primary_deg, double secondary_deg,
                    BowView *v);

/* When neither bow falls on the lit rain seen directly, one warning line saying so and
 * where that rain lies (else nothing). */
void bowview_warn(const BowView *v, FILE *f);

/* One line for the author, "compositor: bows: ..."; and the same as name=value lines. */
void bowview_print(const BowView *v, int w, int h, FILE *f);
int bowview_write(const BowView *v, int w, int h, const char *path);

#endif
