/* plan.c — a render's plan: frames, passes, their keys and why each renders (plan.h). */
#define _GNU_SOURCE
#include "plan.h"

#include <cjson/cJSON.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "sceneinfo.h"
#include "util.h"

static plan_pass *pass_add(plan_frame *fr, const char *name, const char *label, pass_kind kind, int w, int h,
                           double aa)
{
    fr->pass = xrealloc(fr->pass, (size_t)(fr->npass + 1) * sizeof *fr->pass);
    plan_pass *ps = &fr->pass[fr->npass++];
    memset(ps, 0, sizeof *ps);
    ps->name = xstrdup(name);
    ps->label = xstrdup(label);
    ps->kind = kind;
    ps->w = w;
    ps->h = h;
    ps->aa = aa;
    char *k = xprintf("Declare=%s=%d", IRIS_SDL_PASS_KIND, (int)kind);
    args_push(&ps->opts, k);
    free(k);
    return ps;
}

static void push_list(args_list *to, const args_list *from)
{
    for (int i = 0; i < from->n; i++)
        args_push(to, from->v[i]);
}

/* POV-Ray's animation options for frame f alone: POV-Ray sets clock, clock_delta,
 * frame_number, initial_frame and final_frame as in its own loop. */
void plan_frame_opts(const plan *p, int f, args_list *l)
{
    char *s[6] = {xprintf("+KFI%d", p->first), xprintf("+KFF%d", p->last), xprintf("+KI%s", p->clock0),
                  xprintf("+KF%s", p->clock1), xprintf("+SF%d", f), xprintf("+EF%d", f)};
    for (int i = 0; i < 4; i++)
        args_push(l, s[i]);
    if (p->cyclic)
        args_push(l, "+KC");
    for (int i = 4; i < 6; i++)
        args_push(l, s[i]);
    for (int i = 0; i < 6; i++)
        free(s[i]);
}

/* The rain passes of one light (water: 0 the sun's, else the water's): the grey pass, or
 * PACK bands a pass (pol: of all the light 0, of the light polarized along the bow 1 or
 * across it 2, iris.inc's Iris__Pass_Pol); cond: if_scene; fine: the grey pass's fine
 * variant 0 not needed (a linear working space), 1 needed, IF_NONLINEAR not known yet. */
static void rain_passes(const plan *p, plan_frame *fr, const char *fl, int water, int grey, int pol, int cond,
                        int fine, const args_list *fo)
{
    int ws = p->w * p->ss, hs = p->h * p->ss;
    if (grey) {
        /* the grey pass, its φ variant for the fast path's tables of p(θ, φ), and its
         * fine variant for a working space other than linear */
        static const char *const variant[] = {"", "_phi", "_fine"};
        static const char *const declare[] = {NULL, "Declare=Iris__Pass_Phi=1", "Declare=Iris__Pass_Fine=1"};
        for (int v = 0; v < 3; v++) {
            if ((v == 1 && !(p->fast && p->phi)) || (v == 2 && !(p->fast && fine)))
                continue;
            char *name = xprintf("pass_grey%s%s", variant[v], water ? "_water" : "");
            char *label = xprintf("%s%s", fl, name + 5);
            plan_pass *ps = pass_add(fr, name, label, KIND_GREY, ws, hs, 0);
            free(name);
            free(label);
            if (declare[v])
                args_push(&ps->opts, declare[v]);
            if (water)
                args_push(&ps->opts, "Declare=Iris__Light=1");
            push_list(&ps->opts, fo);
            ps->if_scene = cond | (v == 2 && fine == IF_NONLINEAR ? IF_NONLINEAR : 0);
        }
        return;
    }
    for (int first = 0; first < p->nbands; first += p->pack) {
        int count = p->nbands - first < p->pack ? p->nbands - first : p->pack;
        const char *sp[] = {"", "s", "p"};
        char *name = xprintf("pass_%s%s%03d", sp[pol], water ? "w" : "", first / p->pack);
        char *label = xprintf("%s%s%s%s_%d-%d", fl, water ? "water" : "bands", pol ? "_" : "", sp[pol], first + 1,
                              first + count);
        plan_pass *ps = pass_add(fr, name, label, KIND_BANDS, ws, hs, 0);
        char *a = xprintf("Declare=Iris__Pass=%d", first), *b = xprintf("Declare=Iris__Pass_Bands=%d", count);
        args_push(&ps->opts, a);
        args_push(&ps->opts, b);
        if (pol)
            args_push(&ps->opts, pol == 1 ? "Declare=Iris__Pass_Pol=1" : "Declare=Iris__Pass_Pol=2");
        if (water)
            args_push(&ps->opts, "Declare=Iris__Light=1");
        push_list(&ps->opts, fo);
        ps->if_scene = cond;
        free(a);
        free(b);
        free(name);
        free(label);
    }
}

/* What the frame's scene pass recorded: 1 when its iris_scene.txt reads, 0 when it is
 * missing or damaged (not known yet). */
static int frame_info(const plan_frame *fr, sceneinfo *si)
{
    char why[256];
    char *path = xprintf("%s/iris_scene.txt", fr->dir);
    int rc = sceneinfo_read(path, si, why, sizeof why);
    free(path);
    return rc == 0;
}

/* Whether the frame needs its light polarized along the bow: 1 yes, 2 not known until its
 * scene pass runs (it may declare Iris_Polarizer), 0 no. */
static int frame_polarized(const plan *p, int known, const sceneinfo *si)
{
    if (p->has_polarizer || p->stokes)
        return 1;
    return known ? si->has_polarizer : 2;
}

static void frame_passes(const plan *p, plan_frame *fr)
{
    char *fl = fr->number < 0 ? xstrdup("") : xprintf("f%04d-", fr->number);
    args_list fo = {0};
    if (fr->number >= 0)
        plan_frame_opts(p, fr->number, &fo);
    sceneinfo si;
    int known = frame_info(fr, &si);
    /* water: 1 the scene pass recorded it, 2 not known yet, 0 none */
    int water = known ? si.water : 2, pol = p->fast ? 0 : frame_polarized(p, known, &si);
    int wcond = water == 2 ? IF_WATER : 0, pcond = pol == 2 ? IF_POLARIZER : 0;
    /* The rain passes wait for the scene pass to say the scene has rain, unless it said
     * so last time or the scene's text names a rain macro (then they run beside it). */
    int rcond = (known && si.rain) || p->rain_hint ? 0 : IF_RAIN;
    int fine = known ? sceneinfo_nonlinear(&si) : IF_NONLINEAR;
    int first_rain = fr->npass;
    for (int w = water ? 1 : 0; w >= 0; w--) {
        int cond = (w ? wcond : 0) | rcond;
        /* MODE=bands, polarized: the bow's direction, and the light along it and across it
         * (which add up to all the light: not rendered when it is known to be polarized) */
        if (pol != 1)
            rain_passes(p, fr, fl, w, p->fast, 0, cond, fine, &fo);
        for (int k = 0; pol && k < 3; k++)
            rain_passes(p, fr, fl, w, k == 0, k, cond | pcond, 0, &fo);
    }
    int ws = p->w * p->ss, hs = p->h * p->ss, wq = (p->w + 3) / 4, hq = (p->h + 3) / 4;
    char *l;
    plan_pass *ps = pass_add(fr, "pass_scene", l = xprintf("%sscene", fl), KIND_SCENE, p->w, p->h, p->aa);
    free(l);
    args_push(&ps->opts, "Declare=Iris__Write_Info=1");
    push_list(&ps->opts, &fo);
    /* The compositor's base: the scene sampled as the rain passes are (iris.inc's kind 3). */
    ps = pass_add(fr, "pass_base", l = xprintf("%sbase", fl), KIND_BASE, ws, hs, 0);
    free(l);
    ps->if_scene = rcond;
    push_list(&ps->opts, &fo);
    /* The light probe (kind 4) at a quarter of the size, its tint variant (the rain lit
     * white at its eye: how the scene colours the rain's light on its way), and their base. */
    ps = pass_add(fr, "pass_light", l = xprintf("%slight", fl), KIND_LIGHT, wq, hq, 0);
    free(l);
    ps->if_scene = rcond;
    push_list(&ps->opts, &fo);
    ps = pass_add(fr, "pass_light_tint", l = xprintf("%slight_tint", fl), KIND_LIGHT, wq, hq, 0);
    free(l);
    ps->if_scene = rcond;
    args_push(&ps->opts, "Declare=Iris__Pass_Tint=1");
    push_list(&ps->opts, &fo);
    ps = pass_add(fr, "pass_light_base", l = xprintf("%slight_base", fl), KIND_BASE, wq, hq, 0);
    free(l);
    ps->if_scene = rcond;
    args_push(&ps->opts, "Declare=Iris__Pass_Probe_Base=1");
    push_list(&ps->opts, &fo);
    for (int k = first_rain; k < fr->npass; k++)
        fr->pass[k].rain_pass = fr->pass[k].kind != KIND_SCENE;
    list_free(&fo);
    free(fl);
}

static char *escaped_args(const args_list *l)
{
    size_t cap = 64, len = 0;
    char *s = xmalloc(cap);
    s[0] = '\0';
    for (int i = 0; i < l->n; i++) {
        size_t need = 4 * strlen(l->v[i]) + 2;
        char *e = xmalloc(need);
        if (rec_escape(l->v[i], e, need))
            e[0] = '\0';
        size_t el = strlen(e);
        if (len + el + 2 > cap)
            s = xrealloc(s, cap = 2 * (len + el + 2));
        if (len)
            s[len++] = ' ';
        memcpy(s + len, e, el + 1);
        len += el;
        free(e);
    }
    return s;
}

static void pass_key(const plan *p, const plan_frame *fr, plan_pass *ps)
{
    char *v;
    rec_key_add(&ps->key, "povray", p->pov_id);
    rec_key_add(&ps->key, "iris", p->iris_id);
    rec_key_add(&ps->key, "scene", p->scene);
    rec_key_add(&ps->key, "povray.ini", p->povini ? p->povini : "none");
    /* POV-Ray's own environment that changes what it reads (its include path); POVINI and
     * HOME it gets from iris (povray_child_env) */
    rec_key_add(&ps->key, "POVINC", getenv("POVINC") ? getenv("POVINC") : "unset");
    rec_key_add(&ps->key, "tables", fr->tables);
    rec_key_add(&ps->key, "size", v = xprintf("%dx%d", ps->w, ps->h));
    free(v);
    /* the threshold, and Iris's method and depth when --antialias gave it (plan_pov_argv) */
    rec_key_add(&ps->key, "antialiasing", v = xprintf("%g%s", ps->aa, ps->aa > 0 && p->aa_iris ? " +AM2 +R2" : ""));
    free(v);
    rec_key_add(&ps->key, "libraries", v = escaped_args(&p->libs));
    free(v);
    args_list all = {0};
    push_list(&all, &ps->opts);
    push_list(&all, &p->declares);
    push_list(&all, &p->pov);
    rec_key_add(&ps->key, "options", v = escaped_args(&all));
    free(v);
    list_free(&all);
}

int plan_frame_digits(const plan *p)
{
    int d = 1;
    for (long n = (long)p->last + (p->cyclic ? 1 : 0); n >= 10; n /= 10)
        d++;
    return d;
}

void plan_build(plan *p)
{
    p->nframes = p->anim ? p->to - p->from + 1 : 1;
    p->frame = xmalloc((size_t)p->nframes * sizeof *p->frame);
    for (int i = 0; i < p->nframes; i++) {
        plan_frame *fr = &p->frame[i];
        memset(fr, 0, sizeof *fr);
        fr->number = p->anim ? p->from + i : -1;
        fr->rel = p->anim ? xprintf("frame_%04d", fr->number) : xstrdup(".");
        fr->dir = p->anim ? xprintf("%s/%s", p->work, fr->rel) : xstrdup(p->work);
        /* POV-Ray's names: OUT/NAME.png, a frame OUT/NAMEnn.png, its number as wide as the
         * last frame's (one more in a cyclic animation, as POV-Ray counts it) */
        fr->out = p->anim ? xprintf("%s/%s%0*d", p->out_dir, p->name, plan_frame_digits(p), fr->number)
                          : xprintf("%s/%s", p->out_dir, p->name);
        fr->tables = xstrdup(p->frame_tables ? p->frame_tables[i] : p->tables);
        frame_passes(p, fr);
        for (int k = 0; k < fr->npass; k++)
            pass_key(p, fr, &fr->pass[k]);
    }
}

char *plan_pass_image(const plan_frame *fr, const plan_pass *ps) { return xprintf("%s/%s.exr", fr->dir, ps->name); }

static char *pass_why(const plan *p, const plan_frame *fr, const plan_pass *ps)
{
    char why[4096];
    char *image = plan_pass_image(fr, ps), *rec = xprintf("%s/%s.rec", fr->dir, ps->name);
    char *info = xprintf("%s/iris_scene.txt", fr->dir);
    const char *outs[2] = {image, info}; /* the scene pass's record of the scene, by content */
    int stale = rec_why(rec, &ps->key, outs, ps->kind == KIND_SCENE ? 2 : 1, p->scene_dir, why, sizeof why);
    free(image);
    free(rec);
    free(info);
    if (stale)
        return xstrdup(why);
    if (ps->kind == KIND_SCENE) {
        sceneinfo si;
        char *path = xprintf("%s/iris_scene.txt", fr->dir);
        int rc = sceneinfo_read(path, &si, why, sizeof why);
        free(path);
        if (rc == 1)
            return xstrdup("its record of the scene (iris_scene.txt) is missing");
        if (rc < 0)
            return xstrdup("its record of the scene (iris_scene.txt) is damaged");
    }
    if (!p->trace)
        return xstrdup("its record cannot be kept");
    return NULL;
}

/* Which passes wait for their frame's scene pass (plan_pass.after_scene). */
static void frame_order(plan_frame *fr)
{
    int scene_stale = 0;
    for (int k = 0; k < fr->npass; k++)
        scene_stale |= fr->pass[k].kind == KIND_SCENE && fr->pass[k].why;
    char *rca = xprintf("%s/pass_scene.rca", fr->dir);
    long cache = file_size(rca);
    free(rca);
    for (int k = 0; k < fr->npass; k++) {
        plan_pass *ps = &fr->pass[k];
        ps->after_scene = scene_stale && ps->kind != KIND_SCENE && ps->why && (ps->if_scene || cache != 0);
    }
}

static void pass_free(plan_pass *ps)
{
    free(ps->name);
    free(ps->label);
    free(ps->why);
    list_free(&ps->opts);
    rec_key_free(&ps->key);
}

/* A frame whose scene pass is up to date and records no rain: its scene pass is its
 * render, its rain passes none of it. */
static void drop_rain(plan_frame *fr)
{
    int fresh = 0;
    for (int k = 0; k < fr->npass; k++)
        fresh |= fr->pass[k].kind == KIND_SCENE && !fr->pass[k].why;
    sceneinfo si;
    if (!fresh || !frame_info(fr, &si) || si.rain)
        return;
    int n = 0;
    for (int k = 0; k < fr->npass; k++) {
        if (fr->pass[k].rain_pass)
            pass_free(&fr->pass[k]);
        else
            fr->pass[n++] = fr->pass[k];
    }
    fr->npass = n;
}

void plan_decide(plan *p)
{
    p->todo = p->maybe = 0;
    for (int i = 0; i < p->nframes; i++) {
        for (int k = 0; k < p->frame[i].npass; k++) {
            plan_pass *ps = &p->frame[i].pass[k];
            free(ps->why);
            ps->why = pass_why(p, &p->frame[i], ps);
        }
        drop_rain(&p->frame[i]);
        for (int k = 0; k < p->frame[i].npass; k++) {
            plan_pass *ps = &p->frame[i].pass[k];
            if (ps->if_scene)
                p->maybe++;
            else if (ps->why)
                p->todo++;
        }
        frame_order(&p->frame[i]);
    }
}

void plan_pov_argv(const plan *p, const plan_pass *ps, const char *in, const char *tmp_image, args_list *a)
{
    list_pushf(a, "+I%s/scene.pov", in);
    list_pushf(a, "+O%s", tmp_image);
    args_push(a, "+FE");
    list_pushf(a, "+W%d", ps->w);
    list_pushf(a, "+H%d", ps->h);
    list_pushf(a, "+L%s/dir", in);
    for (int i = 0; i < p->libs.n; i++) {
        list_pushf(a, "+L%s/lib%d", in, i + 1);
    }
    list_pushf(a, "+L%s/povinc", in);
    list_pushf(a, "+L%s/tables", in);
    if (ps->aa > 0) {
        list_pushf(a, "+A%g", ps->aa);
        /* POV-Ray's method and depth unless asked (+AM/+R among p->pov, after these);
         * make render's AA (--antialias) keeps Iris's own, method 2 at depth 2 */
        if (p->aa_iris) {
            args_push(a, "+AM2");
            args_push(a, "+R2");
        }
    } else {
        args_push(a, "-A");
    }
    list_pushf(a, "+WT%d", p->jobs);
    const char *quiet[] = {"-D", "-V", "-GS", "-GR"};
    for (int i = 0; i < 4; i++)
        args_push(a, quiet[i]);
}

void plan_pass_argv(const plan *p, const plan_pass *ps, const char *tmp_image, int radiosity, const char *rca_tmp,
                    args_list *a)
{
    plan_pov_argv(p, ps, "in", tmp_image, a);
    args_push(a, ps->opts.v[0]); /* Declare=Iris__Pass_Kind */
    /* Radiosity is computed once, by the scene pass, as the scene asks; the other passes
     * load its cache and gather almost nothing of their own (iris.inc's
     * Iris__Radiosity_Cache), so their differences are the rain's light alone. */
    if (radiosity == 1) {
        args_push(a, "+RFO");
        list_pushf(a, "+RF%s", rca_tmp);
    } else if (radiosity == 2) {
        args_push(a, "+RFI");
        args_push(a, "+RFpass_scene.rca");
        args_push(a, "Declare=Iris__Radiosity_Cache=1");
    }
    for (int i = 1; i < ps->opts.n; i++)
        args_push(a, ps->opts.v[i]);
    push_list(a, &p->declares);
    push_list(a, &p->pov);
}

void plan_free(plan *p)
{
    for (int i = 0; i < p->nframes; i++) {
        plan_frame *fr = &p->frame[i];
        for (int k = 0; k < fr->npass; k++)
            pass_free(&fr->pass[k]);
        free(fr->pass);
        free(fr->rel);
        free(fr->dir);
        free(fr->out);
        free(fr->tables);
        if (p->frame_tables)
            free(p->frame_tables[i]);
    }
    free(p->frame_tables);
    p->frame_tables = NULL;
    free(p->frame);
    p->frame = NULL;
    p->nframes = 0;
    char **text[] = {&p->inc, &p->data, &p->scenes, &p->scripts, &p->shipped, &p->cache, &p->bin,    &p->scene,     &p->scene_dir, &p->tables,  &p->work,
                     &p->bands_root, &p->out_dir, &p->name,     &p->illuminant, &p->tonemap, &p->footprint,
                     &p->farm,       &p->farm_opts, &p->clock0, &p->clock1,    &p->pov_id,  &p->iris_id, &p->povini};
    for (size_t i = 0; i < sizeof text / sizeof *text; i++) {
        free(*text[i]);
        *text[i] = NULL;
    }
    list_free(&p->declares);
    list_free(&p->pov);
    list_free(&p->libs);
}

/* What a conditional pass waits for: each condition, what --explain says of it alone and
 * among others, and whether a scene pass's record says it holds. */
static int finds_rain(const sceneinfo *s) { return s->rain; }
static int finds_water(const sceneinfo *s) { return s->water; }
static int finds_polarizer(const sceneinfo *s) { return s->has_polarizer; }
static const struct {
    int flag;
    const char *alone, *among;
    int (*holds)(const sceneinfo *);
} conditions[] = {
    {IF_RAIN, "rain (a rain macro)", "rain", finds_rain},
    {IF_WATER, "water", "water", finds_water},
    {IF_POLARIZER, "a polarizer (Iris_Polarizer)", "a polarizer", finds_polarizer},
    {IF_NONLINEAR, "a working space other than linear (assumed_gamma)", "a working space other than linear",
     sceneinfo_nonlinear},
};

int plan_condition_holds(int if_scene, const sceneinfo *si)
{
    for (size_t i = 0; i < sizeof conditions / sizeof *conditions; i++)
        if ((if_scene & conditions[i].flag) && !conditions[i].holds(si))
            return 0;
    return 1;
}

const char *plan_condition(int if_scene)
{
    static char buf[256];
    int n = 0, total = 0;
    for (size_t i = 0; i < sizeof conditions / sizeof *conditions; i++)
        total += !!(if_scene & conditions[i].flag);
    size_t len = (size_t)snprintf(buf, sizeof buf, "renders if its scene pass finds");
    for (size_t i = 0; i < sizeof conditions / sizeof *conditions && len < sizeof buf; i++)
        if (if_scene & conditions[i].flag) {
            const char *sep = n == 0 ? " " : n == total - 1 ? " and " : ", ";
            len += (size_t)snprintf(buf + len, sizeof buf - len, "%s%s", sep, total == 1 ? conditions[i].alone : conditions[i].among);
            n++;
        }
    return buf;
}

static const char *kind_name(pass_kind k)
{
    static const char *const names[] = {"scene", "grey", "bands", "base", "light"};
    return names[k];
}

void plan_print_explain(const plan *p, FILE *f)
{
    fprintf(f, "scene %s\ntables %s\nband folder %s\n", p->scene, p->tables, p->work);
    for (int i = 0; i < p->nframes; i++) {
        const plan_frame *fr = &p->frame[i];
        if (fr->number >= 0)
            fprintf(f, "frame %d (%s) -> %s.png\n", fr->number, fr->rel, fr->out);
        else
            fprintf(f, "still -> %s.png\n", fr->out);
        for (int k = 0; k < fr->npass; k++) {
            const plan_pass *ps = &fr->pass[k];
            fprintf(f, "  pass %-14s %-5s %dx%d  %s\n", ps->label, kind_name(ps->kind), ps->w, ps->h,
                    ps->if_scene ? plan_condition(ps->if_scene)
                    : ps->why    ? ps->why
                                 : "up to date");
        }
        fprintf(f, "  compositing after its passes\n");
    }
    fprintf(f, "%d to render, %d if the scene has %s\n", p->todo, p->maybe, PLAN_CONDITIONS);
}

static cJSON *strings(const args_list *l)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; i < l->n; i++)
        cJSON_AddItemToArray(a, cJSON_CreateString(l->v[i]));
    return a;
}

static cJSON *pass_json(const plan *p, const plan_pass *ps)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", ps->name);
    cJSON_AddStringToObject(o, "label", ps->label);
    cJSON_AddStringToObject(o, "kind", kind_name(ps->kind));
    cJSON_AddNumberToObject(o, "width", ps->w);
    cJSON_AddNumberToObject(o, "height", ps->h);
    cJSON_AddNumberToObject(o, "antialias", ps->aa);
    cJSON_AddBoolToObject(o, "if_scene", ps->if_scene);
    cJSON_AddBoolToObject(o, "stale", ps->why != NULL);
    cJSON_AddBoolToObject(o, "after_scene", ps->after_scene);
    if (ps->why)
        cJSON_AddStringToObject(o, "why", ps->why);
    else
        cJSON_AddNullToObject(o, "why");
    args_list argv = {0};
    args_push(&argv, "povray");
    plan_pass_argv(p, ps, "OUTPUT.exr", ps->kind == KIND_SCENE ? 1 : 0, "RADIOSITY.rca", &argv);
    cJSON_AddItemToObject(o, "argv", strings(&argv));
    list_free(&argv);
    return o;
}

cJSON *plan_json(const plan *p)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "scene", p->scene);
    cJSON_AddStringToObject(root, "tables", p->tables);
    cJSON_AddStringToObject(root, "work", p->work);
    cJSON_AddStringToObject(root, "mode", p->fast ? "fast" : "bands");
    cJSON_AddNumberToObject(root, "width", p->w);
    cJSON_AddNumberToObject(root, "height", p->h);
    cJSON_AddNumberToObject(root, "bands", p->nbands);
    cJSON_AddNumberToObject(root, "jobs", p->jobs);
    cJSON_AddNumberToObject(root, "to_render", p->todo);
    cJSON_AddNumberToObject(root, "if_scene", p->maybe);
    cJSON_AddBoolToObject(root, "traced", p->trace);
    cJSON *frames = cJSON_AddArrayToObject(root, "frames");
    for (int i = 0; i < p->nframes; i++) {
        const plan_frame *fr = &p->frame[i];
        cJSON *o = cJSON_CreateObject();
        if (fr->number >= 0)
            cJSON_AddNumberToObject(o, "number", fr->number);
        else
            cJSON_AddNullToObject(o, "number");
        cJSON_AddStringToObject(o, "dir", fr->dir);
        cJSON_AddStringToObject(o, "out", fr->out);
        cJSON *passes = cJSON_AddArrayToObject(o, "passes");
        for (int k = 0; k < fr->npass; k++)
            cJSON_AddItemToArray(passes, pass_json(p, &fr->pass[k]));
        cJSON_AddItemToArray(frames, o);
    }
    return root;
}

void plan_print_json(const plan *p, FILE *f)
{
    cJSON *root = plan_json(p);
    char *s = cJSON_Print(root);
    if (s)
        fprintf(f, "%s\n", s);
    cJSON_free(s);
    cJSON_Delete(root);
}
