/* test_driver_plan.c — iris's plan (driver/plan.c) built from settings made here: the
 * passes of each mode, water passes before the scene pass has spoken, an animation's
 * frames and their POV-Ray options, each pass's key and argv, and the cache decisions
 * (plan_decide) against records written here: missing, up to date, a changed option, a
 * damaged iris_scene.txt, no tracing, and which passes wait for the scene pass. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../../driver/plan.h"
#include "../../driver/util.h"
#include "../lib/tap.h"

static char dir[] = "/tmp/iris-plan.XXXXXX";

static void base_plan(plan *p, int fast)
{
    memset(p, 0, sizeof *p);
    p->inc = xstrdup("/root-of-iris/povinc");
    p->cache = xstrdup("/root-of-iris/build");
    p->scene = xprintf("%s/s.pov", dir);
    p->scene_dir = xstrdup(dir);
    p->tables = xprintf("%s/tables", dir);
    p->work = xprintf("%s/work", dir);
    p->out_dir = xprintf("%s/out", dir);
    p->name = xstrdup("s");
    p->w = 64, p->h = 48, p->ss = 2, p->pack = 3, p->nbands = 21, p->jobs = 2, p->trace = 1, p->fast = fast;
    p->aa = 0.3;
    p->rain_hint = 1; /* the scene's text names its rain: its rain passes run beside its scene pass */
    p->pov_id = xstrdup("povray-id");
    p->iris_id = xstrdup("iris-id");
    args_push(&p->declares, "Declare=Rain=a b");
    args_push(&p->pov, "+Q5");
}

static const plan_pass *find(const plan_frame *fr, const char *name)
{
    for (int k = 0; k < fr->npass; k++)
        if (!strcmp(fr->pass[k].name, name))
            return &fr->pass[k];
    return NULL;
}

static int has(const args_list *l, const char *s)
{
    for (int i = 0; i < l->n; i++)
        if (!strcmp(l->v[i], s))
            return i;
    return -1;
}

static void put(char *path, const char *text);
static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* write_text, the path freed after */
static void put(char *path, const char *text)
{
    write_text(path, text);
    free(path);
}

/* A record for pass ps as a render would leave it: its image (and the scene pass its
 * iris_scene.txt, which must be written first) and the scene as read. */
static void fake_record(const plan_frame *fr, const plan_pass *ps)
{
    char *img = plan_pass_image(fr, ps), *rec = xprintf("%s/%s.rec", fr->dir, ps->name);
    char *info = xprintf("%s/iris_scene.txt", fr->dir);
    write_text(img, "an image");
    const char *reads[1] = {NULL};
    char *scene = xprintf("%s/s.pov", dir);
    reads[0] = scene;
    const char *outs[2] = {img, info};
    char err[256];
    struct timespec start;
    clock_gettime(CLOCK_REALTIME, &start);
    start.tv_sec += 10; /* nothing here changed while it "ran" */
    rec_write_files(rec, &ps->key, reads, 1, outs, ps->kind == KIND_SCENE ? 2 : 1, start, err, sizeof err);
    free(img);
    free(rec);
    free(scene);
    free(info);
}

static void test_fast(void)
{
    plan p;
    base_plan(&p, 1);
    plan_build(&p);
    tap_ok(p.nframes == 1 && p.frame[0].number == -1 && !strcmp(p.frame[0].rel, "."), "a still has one frame, in the band folder itself");
    const plan_frame *fr = &p.frame[0];
    const char *names[] = {"pass_grey_water", "pass_grey_fine_water", "pass_grey", "pass_grey_fine", "pass_scene",
                           "pass_base", "pass_light", "pass_light_tint", "pass_light_base"};
    int order = 1;
    for (int k = 0; k < 9 && k < fr->npass; k++)
        order &= !strcmp(fr->pass[k].name, names[k]);
    tap_ok(fr->npass == 9 && order, "fast: the water's grey pass and its fine variant (not known yet), grey, its fine "
           "variant (not known yet), scene, base, light, light tint, light base, in that order (%d)", fr->npass);
    const plan_pass *lt = find(fr, "pass_light_tint"), *lb = find(fr, "pass_light_base");
    tap_ok(lt && lb && lt->kind == KIND_LIGHT && has(&lt->opts, "Declare=Iris__Pass_Tint=1") >= 0 && lb->kind == KIND_BASE &&
               has(&lb->opts, "Declare=Iris__Pass_Probe_Base=1") >= 0 && lt->w == lb->w && lt->h == lb->h,
           "the tint probe: a light pass with Declare=Iris__Pass_Tint=1, the size of the probe's base, which says it is "
           "the probe's (Declare=Iris__Pass_Probe_Base=1)");
    const plan_pass *fw = find(fr, "pass_grey_fine_water"), *fg = find(fr, "pass_grey_fine");
    tap_ok(fw && fg && fw->if_scene == (IF_WATER | IF_NONLINEAR) && fg->if_scene == IF_NONLINEAR &&
               has(&fg->opts, "Declare=Iris__Pass_Fine=1") >= 0 && has(&fw->opts, "Declare=Iris__Light=1") >= 0,
           "the fine variants wait for the scene pass to find a working space other than linear (and water)");
    const plan_pass *w = find(fr, "pass_grey_water"), *g = find(fr, "pass_grey"), *s = find(fr, "pass_scene"),
                    *l = find(fr, "pass_light");
    tap_ok(w && w->if_scene && has(&w->opts, "Declare=Iris__Light=1") >= 0, "the water pass waits for the scene pass and lights the rain by the water");
    tap_ok(g && g->w == 128 && g->h == 96 && g->aa == 0 && s && s->w == 64 && s->aa == 0.3,
           "rain passes SS x larger without anti-aliasing, the scene pass at the size with the user's");
    tap_ok(l && l->w == 16 && l->h == 12, "the light probe at a quarter of the size, rounded up (%dx%d)", l ? l->w : 0, l ? l->h : 0);
    args_list a = {0};
    plan_pass_argv(&p, s, "T.exr", 1, "R.rca", &a);
    int kind = has(&a, "Declare=Iris__Pass_Kind=0"), info = has(&a, "Declare=Iris__Write_Info=1"),
        dec = has(&a, "Declare=Rain=a b"), q = has(&a, "+Q5");
    tap_ok(has(&a, "+Iin/scene.pov") == 0 && has(&a, "+OT.exr") > 0 && has(&a, "+FE") > 0 && has(&a, "+A0.3") > 0 &&
               has(&a, "+AM2") < 0 && has(&a, "+R2") < 0 && has(&a, "+WT2") > 0 && has(&a, "-D") > 0,
           "the scene pass's POV-Ray options: the scene and search path through in/, its output, EXR, +A0.3 with POV-Ray's "
           "own method and depth, threads");
    list_free(&a);
    p.aa_iris = 1; /* make render's AA (--antialias): Iris's method 2 at depth 2 */
    plan_pass_argv(&p, s, "T.exr", 1, "R.rca", &a);
    tap_ok(has(&a, "+A0.3") > 0 && has(&a, "+AM2") > has(&a, "+A0.3") && has(&a, "+R2") > 0,
           "... with --antialias (make's AA): +A0.3 +AM2 +R2");
    p.aa_iris = 0;
    tap_ok(kind > 0 && has(&a, "+RFO") > kind && has(&a, "+RFR.rca") > kind && info > kind && dec > info && q > dec,
           "... then its kind, radiosity saved, its own options, the scene's Declare= (a value with a space kept whole), POV-Ray's options last");
    list_free(&a);
    plan_pass_argv(&p, g, "G.exr", 2, NULL, &a);
    tap_ok(has(&a, "-A") > 0 && has(&a, "+RFI") > 0 && has(&a, "Declare=Iris__Radiosity_Cache=1") > 0,
           "a rain pass: no anti-aliasing, radiosity loaded from the scene pass's cache");
    list_free(&a);
    int keyed = 0;
    for (int i = 0; i < s->key.n; i++)
        keyed += strstr(s->key.line[i], "povray-id") || strstr(s->key.line[i], "iris-id") || strstr(s->key.line[i], "64x48") ||
                 strstr(s->key.line[i], "+Q5");
    tap_ok(keyed == 4, "the scene pass's key holds POV-Ray's and iris's identity, its size and every option (%d of 4)", keyed);
    plan_free(&p);
}

static void test_bands(void)
{
    plan p;
    base_plan(&p, 0);
    p.pack = 2;
    mkdir_p(p.work);
    put(xprintf("%s/iris_scene.txt", p.work), "sun 1 1 1 0 0.5 -1\ngamma 1\n");
    plan_build(&p);
    const plan_frame *fr = &p.frame[0];
    int bands = 0, water = 0, last_ok = 0;
    for (int k = 0; k < fr->npass; k++) {
        bands += !strncmp(fr->pass[k].name, "pass_0", 6) || !strncmp(fr->pass[k].name, "pass_1", 6);
        water += !strncmp(fr->pass[k].name, "pass_w", 6);
        if (!strcmp(fr->pass[k].name, "pass_010"))
            last_ok = has(&fr->pass[k].opts, "Declare=Iris__Pass=20") >= 0 && has(&fr->pass[k].opts, "Declare=Iris__Pass_Bands=1") >= 0 &&
                      !strcmp(fr->pass[k].label, "bands_21-21");
    }
    tap_ok(bands == 11 && last_ok, "bands, 21 at 2 a pass: 11 passes, the last band 21 alone (%d)", bands);
    tap_ok(water == 0, "no water passes when the scene pass recorded none (%d)", water);
    plan_free(&p);
}

/* Count of fr's passes whose name starts with prefix, and how many of them wait on cond. */
static int count_passes(const plan_frame *fr, const char *prefix, int cond, int *waiting)
{
    int n = 0;
    *waiting = 0;
    for (int k = 0; k < fr->npass; k++)
        if (!strncmp(fr->pass[k].name, prefix, strlen(prefix))) {
            n++;
            *waiting += fr->pass[k].if_scene == cond;
        }
    return n;
}

/* MODE=bands polarized: the light along the bow and across it, and the grey pass for its
 * direction; from POLARIZER, from the scene's record, or waiting for the scene pass. */
static void test_bands_polarized(void)
{
    /* 0: POLARIZER given; 1: the scene recorded a polarizer; 2: it recorded none; 3: nothing recorded */
    const char *info[] = {"sun 1 1 1 0 0.5 -1\nrain 1\n", "sun 1 1 1 0 0.5 -1\npolarizer 30\n", "sun 1 1 1 0 0.5 -1\nrain 1\n", NULL};
    for (int c = 0; c < 4; c++) {
        plan p;
        base_plan(&p, 0);
        p.has_polarizer = c == 0;
        mkdir_p(p.work);
        char *path = xprintf("%s/iris_scene.txt", p.work);
        unlink(path);
        if (info[c])
            write_text(path, info[c]);
        free(path);
        plan_build(&p);
        const plan_frame *fr = &p.frame[0];
        int ws, wp, wt, wg, ww;
        int s = count_passes(fr, "pass_s0", IF_POLARIZER, &ws), pp = count_passes(fr, "pass_p0", IF_POLARIZER, &wp);
        int total = count_passes(fr, "pass_0", 0, &wt), grey = count_passes(fr, "pass_grey", IF_POLARIZER, &wg);
        int water_s = count_passes(fr, "pass_sw", IF_WATER | IF_POLARIZER, &ww);
        const plan_pass *s0 = find(fr, "pass_s000"), *p0 = find(fr, "pass_p000");
        int opts = s0 && p0 && has(&s0->opts, "Declare=Iris__Pass_Pol=1") >= 0 && has(&p0->opts, "Declare=Iris__Pass_Pol=2") >= 0;
        if (c == 0)
            tap_ok(s == 7 && pp == 7 && ws == 0 && total == 0 && grey == 1 && wg == 0 && opts,
                   "bands, POLARIZER given: 7 passes along the bow, 7 across it, none of all the light, the grey pass; "
                   "none waiting (%d, %d, %d, %d)", s, pp, total, grey);
        else if (c == 1)
            tap_ok(s == 7 && pp == 7 && ws == 0 && total == 0 && opts,
                   "bands, the scene recorded a polarizer: the same passes (%d, %d, %d)", s, pp, total);
        else if (c == 2)
            tap_ok(s == 0 && pp == 0 && grey == 0 && total == 7,
                   "bands, the scene recorded none: only the light's 7 passes (%d, %d, %d)", s, pp, total);
        else
            tap_ok(s == 7 && ws == 7 && pp == 7 && wp == 7 && total == 7 && water_s == 7 && ww == 7 && grey == 2 &&
                       wg == 1,
                   "bands, nothing recorded yet: the light's passes, and along and across the bow (with the water's) "
                   "waiting for the scene pass to say (%d of %d, %d, %d)", ws, s, total, ww);
        plan_free(&p);
    }
}

static void test_animation(void)
{
    plan p;
    base_plan(&p, 1);
    p.anim = 1, p.first = 1, p.last = 10, p.from = 3, p.to = 4, p.cyclic = 1;
    p.clock0 = xstrdup("0"), p.clock1 = xstrdup("2.5");
    plan_build(&p);
    tap_ok(p.nframes == 2 && p.frame[0].number == 3 && !strcmp(p.frame[1].rel, "frame_0004"), "SUBSET 3-4 of 1-10: two frames, in frame_0003/ and frame_0004/");
    const plan_pass *g = find(&p.frame[1], "pass_grey");
    int a = has(&g->opts, "+KFI1"), b = has(&g->opts, "+KFF10"), c = has(&g->opts, "+KI0"), d = has(&g->opts, "+KF2.5"),
        e = has(&g->opts, "+KC"), f = has(&g->opts, "+SF4"), h = has(&g->opts, "+EF4");
    tap_ok(a > 0 && b > 0 && c > 0 && d > 0 && e > 0 && f > 0 && h > 0, "frame 4's passes: the whole animation's options and +SF4 +EF4");
    tap_ok(!strcmp(g->label, "f0004-grey"), "its labels say the frame (%s)", g->label);
    /* POV-Ray's frame names: NAME and the number, as wide as the last frame's (10, and
     * one more for +KC: 2 digits), beside each other in the output folder */
    char *want = xprintf("%s/out/s04", dir);
    tap_ok(!strcmp(p.frame[1].out, want), "its output %s", p.frame[1].out);
    free(want);
    plan_free(&p);
}

static void test_decide(void)
{
    plan p;
    base_plan(&p, 1);
    mkdir_p(p.work);
    put(xprintf("%s/s.pov", dir), "// the scene\n");
    char *info = xprintf("%s/iris_scene.txt", p.work);
    unlink(info);
    free(info);
    plan_build(&p);
    plan_decide(&p);
    tap_ok(p.todo == 6 && p.maybe == 3, "nothing rendered: 6 passes to render and 3 if there is water or a working "
           "space other than linear (%d, %d)", p.todo, p.maybe);
    const plan_pass *g = find(&p.frame[0], "pass_grey");
    tap_ok(g->why && !strcmp(g->why, "not rendered yet") && g->after_scene, "... each 'not rendered yet', waiting for the scene pass (no cache known)");
    put(xprintf("%s/iris_scene.txt", p.work), "sun 1 1 1 0 0.5 -1\nrain 1\n");
    for (int k = 0; k < p.frame[0].npass; k++)
        fake_record(&p.frame[0], &p.frame[0].pass[k]);
    plan_free(&p);
    base_plan(&p, 1);
    plan_build(&p);
    plan_decide(&p);
    tap_ok(p.todo == 0 && p.maybe == 0, "every record matching: nothing to render, and no water pass (%d)", p.todo);
    put(xprintf("%s/iris_scene.txt", p.work), "sun garbage\n");
    plan_decide(&p);
    const plan_pass *s = find(&p.frame[0], "pass_scene");
    tap_ok(p.todo == 1 && s->why && strstr(s->why, "iris_scene.txt is not the one it wrote"), "a damaged iris_scene.txt: the scene pass alone renders (%s)", s->why ? s->why : "-");
    g = find(&p.frame[0], "pass_grey");
    tap_ok(!g->after_scene, "... and nothing else waits for it, having nothing to render");
    put(xprintf("%s/iris_scene.txt", p.work), "sun 1 1 1 0 0.5 -1\nrain 1\n");
    plan_free(&p);
    base_plan(&p, 1);
    args_push(&p.pov, "+Q9");
    plan_build(&p);
    plan_decide(&p);
    g = find(&p.frame[0], "pass_grey");
    tap_ok(p.todo == 6 && g->why && !strcmp(g->why, "options changed"), "a new POV-Ray option: every pass, 'options changed' (%s)", g->why ? g->why : "-");
    plan_free(&p);
    base_plan(&p, 1);
    p.trace = 0;
    plan_build(&p);
    plan_decide(&p);
    tap_ok(p.todo == 6, "where strace cannot trace, every pass renders (%d)", p.todo);
    plan_free(&p);
    base_plan(&p, 1);
    put(xprintf("%s/iris_scene.txt", p.work), "sun 1 1 1 0 0.5 -1\nrain 1\ngamma 2.2\n");
    plan_build(&p);
    plan_decide(&p);
    g = find(&p.frame[0], "pass_grey_fine");
    tap_ok(g && !g->if_scene && !find(&p.frame[0], "pass_grey_fine_water"),
           "a scene pass that recorded assumed_gamma 2.2 and no water: the grey pass's fine variant, unconditionally");
    plan_free(&p);
    base_plan(&p, 1);
    put(xprintf("%s/iris_scene.txt", p.work), "sun 1 1 1 0 0.5 -1\nrain 1\ngamma 1\n");
    plan_build(&p);
    tap_ok(!find(&p.frame[0], "pass_grey_fine"), "... and at assumed_gamma 1, none");
    plan_free(&p);
    sceneinfo si = {.gamma = 2.2};
    int dry = plan_condition_holds(IF_NONLINEAR | IF_WATER, &si);
    si.water = 1;
    int wet = plan_condition_holds(IF_NONLINEAR | IF_WATER, &si);
    si.gamma = 1;
    int linear = plan_condition_holds(IF_NONLINEAR | IF_WATER, &si);
    tap_ok(!dry && wet && !linear && plan_condition_holds(0, &si),
           "a fine water pass renders only where the scene pass records water and a gamma other than 1 (%d %d %d)",
           dry, wet, linear);
}

/* A scene without rain: one POV-Ray pass once its scene pass has said so; before, its
 * rain passes wait for that pass unless the scene's text names a rain macro. */
static void test_rainless(void)
{
    plan p;
    base_plan(&p, 1);
    p.rain_hint = 0;
    mkdir_p(p.work);
    char *info = xprintf("%s/iris_scene.txt", p.work);
    unlink(info);
    plan_build(&p);
    plan_decide(&p);
    const plan_pass *g = find(&p.frame[0], "pass_grey"), *s = find(&p.frame[0], "pass_scene");
    tap_ok(g && g->if_scene && s && !s->if_scene && p.todo == 1,
           "no rain named, nothing rendered: the scene pass renders, the rain passes wait for it (%d to render)", p.todo);
    put(xstrdup(info), "sun 1 1 1 0 0.5 -1\nrain 0\n");
    for (int k = 0; k < p.frame[0].npass; k++)
        fake_record(&p.frame[0], &p.frame[0].pass[k]);
    plan_free(&p);
    base_plan(&p, 1);
    p.rain_hint = 1; /* even where its text names one (a comment, a macro never called) */
    plan_build(&p);
    plan_decide(&p);
    tap_ok(p.frame[0].npass == 1 && !strcmp(p.frame[0].pass[0].name, "pass_scene") && p.todo == 0 && p.maybe == 0,
           "its scene pass recorded no rain: the render is that one pass (%d passes, %d to render)", p.frame[0].npass, p.todo);
    put(xstrdup(info), "sun 1 1 1 0 0.5 -1\nrain 1\n");
    plan_free(&p);
    base_plan(&p, 1);
    plan_build(&p);
    plan_decide(&p);
    tap_ok(p.frame[0].npass == 6, "it recorded rain: every pass (%d)", p.frame[0].npass);
    plan_free(&p);
    free(info);
}

/* The lock: a second holder waits until the first lets go, and says so. */
static void test_lock(void)
{
    char *lf = xprintf("%s/the.lock", dir);
    int fds[2];
    if (pipe(fds))
        return;
    pid_t pid = fork();
    if (pid == 0) {
        int fd = lock_file(lf, "x");
        if (write(fds[1], "l", 1) != 1)
            _exit(1);
        struct timespec hold = {0, 600000000};
        nanosleep(&hold, NULL);
        close(fd);
        _exit(fd < 0);
    }
    char c;
    if (read(fds[0], &c, 1) != 1)
        c = 0;
    FILE *saved = stderr, *err = tmpfile();
    stderr = err;
    double t0 = now_s();
    int fd = lock_file(lf, "the test's folder");
    double waited = now_s() - t0;
    stderr = saved;
    char said[256] = "";
    rewind(err);
    if (!fgets(said, sizeof said, err))
        said[0] = '\0';
    fclose(err);
    int st = 0;
    waitpid(pid, &st, 0);
    tap_ok(c == 'l' && fd >= 0 && waited > 0.4, "the lock: a second holder waits for the first to let go (%.2f s)", waited);
    tap_ok(strstr(said, "another render is using the test's folder; waiting for it to finish") != NULL, "... and says so: %.60s", said);
    close(fd);
    int again = lock_file(lf, "x");
    tap_ok(fd >= 0 && again >= 0, "... and closing it lets go: the next holder has it at once");
    close(again);
    tap_ok(lock_file("/nonexistent-folder/x.lock", "x") < 0, "a lock that cannot be made is -1, not a wait");
    free(lf);
}

int main(void)
{
    if (!mkdtemp(dir))
        return 1;
    test_fast();
    test_bands();
    test_bands_polarized();
    test_animation();
    test_decide();
    test_rainless();
    test_lock();
    char *rm = xprintf("rm -rf '%s'", dir);
    if (system(rm)) {
    }
    free(rm);
    return tap_done();
}
