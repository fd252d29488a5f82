/* plan.h — a render's plan, typed: its frames, each frame's POV-Ray passes (argv arrays,
 * never a string split again), why each pass must render, and each frame's compositing.
 *
 * The scene renders as written in RGB (the scene pass), and the rain's light apart: in the
 * fast mode one grey pass, in the bands mode one pass per PACK bands; a base pass (the
 * scene sampled as the rain passes are), the light probe and its base. With water
 * (iris_scene.txt says so) the rain has a second light with passes of its own; before the
 * frame's scene pass has ever run that is not known, and those passes wait for it
 * (if_scene). So do MODE=bands's passes of the polarized light (a polarizer or the Stokes
 * images: the light polarized along the bow, band by band, and the grey pass for the bow's
 * direction) when only the scene can say it has a polarizer (Iris_Polarizer). */
#ifndef IRIS_PLAN_H
#define IRIS_PLAN_H

#include "../common/passes.h"
#include "args.h"
#include "record.h"
#include "sceneinfo.h"

/* iris.inc's Iris__Pass_Kind */
typedef enum {
    KIND_SCENE = IRIS_KIND_SCENE, KIND_GREY = IRIS_KIND_GREY, KIND_BANDS = IRIS_KIND_BANDS, KIND_BASE = IRIS_KIND_BASE,
    KIND_LIGHT = IRIS_KIND_LIGHT
} pass_kind; /* common/passes.h */

enum { IF_WATER = 1, IF_POLARIZER = 2, IF_RAIN = 4, IF_NONLINEAR = 8 };

typedef struct {
    char *name;       /* "pass_grey": the image NAME.exr, its record NAME.rec, log NAME.log */
    char *label;      /* "grey", "bands_1-3", "f0002-scene" */
    pass_kind kind;
    int w, h;
    double aa;        /* POV-Ray's +A threshold; 0 off */
    int if_scene;     /* renders only if the frame's scene pass records what it is for:
                         water (IF_WATER), a polarizer (IF_POLARIZER), rain (IF_RAIN),
                         a working space other than linear (IF_NONLINEAR), or all they say */
    args_list opts;   /* its own POV-Ray options (Declare=Iris__Pass_Kind=..., the frame's) */
    rec_key key;      /* what its record must match */
    char *why;        /* why it renders, or NULL: up to date */
    int rain_pass;    /* a pass of the rain's (all but the scene pass): none renders when
                         the frame's up-to-date scene pass records no rain (plan_decide) */
    int after_scene;  /* it waits for its frame's scene pass: that renders now and may leave
                         radiosity's cache (unless its last run left an empty one), or it
                         is a conditional pass (if_scene) */
} plan_pass;

typedef struct {
    int number;       /* the animation's frame number; -1 a still */
    char *rel;        /* "." or "frame_0002": its folder in the band folder */
    char *dir;        /* the folder's full path */
    char *out;        /* the output without extension: OUT/NAME or OUT/NAME/NAME_0002 */
    char *tables;     /* its table set: the plan's, or for drops that are not spheres the set
                         for its own sun's elevation (plan.frame_tables) */
    plan_pass *pass;
    int npass;
} plan_frame;

typedef struct {
    /* where */
    char *bin, *scene, *scene_dir, *tables, *work, *bands_root, *out_dir, *name;
    /* Iris's home (place.h): iris.inc's folder, data/, scenes/, scripts (movie.sh), the
     * shipped default table set ("" in a checkout), and the cache folder */
    char *inc, *data, *scenes, *scripts, *shipped, *cache;
    int cache_lock;   /* the cache's lock (cache.h), held while the render starts */
    char **frame_tables; /* [nframes] each frame's set when its sun sets it (tables_for_sun),
                            else NULL: every frame has tables */
    /* how */
    int w, h, ss, pack, nbands, jobs, trace, fast, rain_only, rain_out;
    int rain_hint;    /* the scene's text or an include of it names a rain macro
                         (sceneinfo_mentions): its rain passes start with its scene pass;
                         else they wait for it to say it has rain (IF_RAIN) */
    int phi;          /* the tables hold p(θ, φ) (droplet_phi.csv): the fast path renders the
                         grey passes' φ variants (Iris__Pass_Phi) too */
    double aa, ev, fps;
    int aa_iris;      /* the scene pass's +A came from --antialias (make's AA): +AM2 +R2 */
    char *povini;     /* "path sha" of the povray.ini iris read, or "none" (the keys') */
    char *illuminant, *tonemap, *footprint, *farm, *farm_opts;
    int movie;
    /* polarization: POLARIZER given (then polarizer_deg), EXTINCTION, STOKES */
    int has_polarizer, stokes;
    double polarizer_deg, extinction;
    args_list declares, pov, libs;
    /* the animation: anim 0 a still */
    int anim, first, last, from, to, cyclic;
    char *clock0, *clock1;
    /* what */
    plan_frame *frame;
    int nframes;
    int todo, maybe;  /* passes to render; water passes that may */
    char *pov_id, *iris_id;
} plan;

/* The frames, their passes and keys, from the settings in p (all but frame, todo, maybe). */
void plan_build(plan *p);
/* Decides each pass's why (records, the scene pass's iris_scene.txt, tracing) and counts
 * todo and maybe. */
void plan_decide(plan *p);
/* The POV-Ray argv of pass ps of frame fr (after "povray"), with TMP_IMAGE as its output;
 * radiosity: 0 none, 1 the scene pass saves its cache, 2 a pass loads it. */
void plan_pass_argv(const plan *p, const plan_pass *ps, const char *tmp_image, int radiosity,
                    const char *rca_tmp, args_list *argv);
/* The POV-Ray options every pass and the plain render share (the scene and the search
 * path through the link folder IN, relative to POV-Ray's folder: "in" for a pass; the
 * output, size, anti-aliasing, threads, quiet). */
void plan_pov_argv(const plan *p, const plan_pass *ps, const char *in, const char *tmp_image, args_list *argv);
/* iris --explain: the plan and why each pass renders; --plan-json: the same as JSON. */
void plan_print_explain(const plan *p, FILE *f);
/* The plan as JSON (a cJSON tree, the caller's to delete), as plan_print_json prints it. */
struct cJSON *plan_json(const plan *p);
void plan_print_json(const plan *p, FILE *f);
/* The pass's outputs' full paths (its image), for records. */
char *plan_pass_image(const plan_frame *fr, const plan_pass *ps);
void plan_free(plan *p);

/* How many digits a frame's number takes in its output's name: the last frame's (one more
 * when cyclic), as POV-Ray's animationprocessing.cpp counts them. */
int plan_frame_digits(const plan *p);
/* POV-Ray's animation options for frame f alone (+KFI +KFF +KI +KF [+KC] +SF +EF). */
void plan_frame_opts(const plan *p, int f, args_list *l);

/* What conditional passes wait for, all told (the plan's summary). */
#define PLAN_CONDITIONS "rain, water, a polarizer or a working space other than linear"
/* What a conditional pass (if_scene) waits to learn, as --explain says it. */
const char *plan_condition(int if_scene);
/* Whether a scene pass's record si says every condition of if_scene holds. */
int plan_condition_holds(int if_scene, const sceneinfo *si);

#endif
