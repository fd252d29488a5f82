/* main.c — iris: renders any POV-Ray scene with Iris' spectral rain, called the way
 * povray is (`iris +Iscene.pov +W640 +H480 +A0.3 +Oout/scene.png`, an INI file,
 * Declare=..., any other POV-Ray option passed to every pass; Iris's own settings as long
 * options or Iris_ INI keys: opt.h).
 *
 * The scene renders as written, in RGB (the scene pass, with the rain's extinction); the
 * rain's in-scattered light is rendered apart and made spectral (the fast path's grey pass,
 * or the bands mode's passes through the df3 tables) and composited (compositor/) into
 * OUT/NAME.png (sRGB) and .exr (linear). The steps and why each runs: plan.c; the passes'
 * records: record.c; running them: run.c (or farm_submit.c on Slurm); a frame's compositing:
 * frame.c. Passes are kept in band folders, BANDS/<scene key>/<options>, one render at a
 * time in each (a lock), one render at a time of each output.
 * Exit status: 0 done, 2 bad input or a failed step (one line on stderr), 130 interrupted
 * (finished passes are kept; the next run renders only the rest). */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "setup.h"
#include "args.h"
#include "cache.h"
#include "../common/spawn.h"
#include "../common/files.h"
#include "../common/defaults.h"
#include "place.h"
#include "farm.h"
#include "plan.h"
#include "povlog.h"
#include "hash.h"
#include "run.h"
#include "tables.h"
#include "util.h"

static void print_plan(const plan *p, const char *scene_name)
{
    int npasses = 0, nreasons = 0;
    for (int f = 0; f < p->nframes; f++)
        for (int k = 0; k < p->frame[f].npass; k++)
            npasses += !p->frame[f].pass[k].if_scene;
    char also[160] = "";
    if (p->maybe)
        snprintf(also, sizeof also, " (and %d if the scene has %s: its scene pass will say)", p->maybe,
                 PLAN_CONDITIONS);
    char farm[32] = "";
    if (!strcmp(p->farm, "slurm"))
        snprintf(farm, sizeof farm, ", FARM=slurm");
    const char *mode = p->fast ? "fast" : "bands";
    if (p->anim)
        printf("render: %s, frames %d-%d of %d-%d (%d) at %dx%d, MODE=%s: %d bands, %d POV-Ray passes, %d to render%s, "
               "%d jobs%s\n",
               scene_name, p->from, p->to, p->first, p->last, p->nframes, p->w, p->h, mode, p->nbands, npasses, p->todo,
               also, p->jobs, farm);
    else
        printf("render: %s at %dx%d, MODE=%s: %d bands, %d POV-Ray passes, %d to render%s, %d jobs%s\n", scene_name,
               p->w, p->h, mode, p->nbands, npasses, p->todo, also, p->jobs, farm);
    /* One line per stale pass; an animation's first render would list every pass. */
    int limit = p->anim && p->todo > 12 ? 6 : p->todo;
    for (int f = 0; f < p->nframes; f++)
        for (int k = 0; k < p->frame[f].npass; k++) {
            const plan_pass *ps = &p->frame[f].pass[k];
            if (!ps->why || ps->if_scene)
                continue;
            if (nreasons++ < limit)
                printf("pass %s: %s\n", ps->label, ps->why);
        }
    if (nreasons > limit)
        printf("... and %d more passes\n", nreasons - limit);
    fflush(stdout);
}

/* POV-Ray's warnings in the render's pass logs (a cached pass's too: its image is in the
 * render), each once, after the passes that raised it. */
static void pov_warnings(const plan *p)
{
    povlog_summary s = {0};
    for (int f = 0; f < p->nframes; f++)
        for (int k = 0; k < p->frame[f].npass; k++) {
            const plan_pass *ps = &p->frame[f].pass[k];
            char *log = xprintf("%s/%s.log", p->frame[f].dir, ps->name);
            povlog l = {0};
            if (access(log, F_OK) == 0 && povlog_read(&l, log, p->scene, p->inc) == 0) {
                povlog_summary_add(&s, ps->label, &l);
                /* What iris.inc says (Iris_Bow_Where), once: from the scene pass, the image's size. */
                if (ps->kind == KIND_SCENE)
                    povlog_notes_print(&l, stderr);
            }
            povlog_free(&l);
            free(log);
        }
    fflush(stdout);
    povlog_summary_print(&s, stderr);
    povlog_summary_free(&s);
}

static int movie(const plan *p)
{
    char *sh = xprintf("%s/movie.sh", p->scripts), *dir = xstrdup(p->out_dir), *a = xprintf("%d", p->from),
         *b = xprintf("%d", p->to), *fps = xprintf("%g", p->fps), *dg = xprintf("%d", plan_frame_digits(p));
    char *const argv[] = {sh, dir, p->name, a, b, fps, dg, NULL};
    fflush(stdout);
    spawn_opts o = {.death_signal = SIGKILL};
    int rc = spawn_run(argv, &o);
    free(sh);
    free(dir);
    free(a);
    free(b);
    free(fps);
    free(dg);
    return rc == 0 ? 0 : 2;
}

/* In the child: POV-Ray's private home (povray_child_env). */
static void child_env(void *cache) { povray_child_env(cache); }

/* iris --plain=OUT.exr ...: one ordinary RGB POV-Ray render of the scene (no rain passes:
 * iris.inc then renders the rain in R, G and B from the three bands weighing most in sRGB),
 * with the command line the passes get: the reference of the colour round trip and the
 * benchmark's baseline. */
static int plain_render(const args *a, const char *out)
{
    plan p;
    setup_plan(&p, a, 1);
    cache_started(p.cache_lock);
    povray_conf(p.cache);
    /* A folder of its own beside OUT (mkdtemp: no one can foresee it or plant in it) for
     * its link folder in/ and POV-Ray's image, renamed over OUT when whole. */
    char *dir = path_dir(out), *log = xprintf("%s.log", out), *stage = xprintf("%s/.plain.XXXXXX", dir);
    if (!mkdtemp(stage))
        die("cannot make a folder beside '%s': %s", out, strerror(errno));
    const char *sb = strrchr(stage, '/') + 1;
    char *tmp = xprintf("%s/out.exr", sb), *full_tmp = xprintf("%s/out.exr", stage);
    free(p.work);
    p.work = xstrdup(stage);
    make_links(&p);
    args_list v = {0};
    plan_pass ps = {.w = p.w, .h = p.h, .aa = p.aa};
    args_push(&v, "povray");
    char *in = xprintf("%s/in", sb); /* its link folder, relative to OUT's */
    plan_pov_argv(&p, &ps, in, tmp, &v);
    free(in);
    for (int i = 0; i < p.declares.n; i++)
        args_push(&v, p.declares.v[i]);
    for (int i = 0; i < p.pov.n; i++)
        args_push(&v, p.pov.v[i]);
    char **exec_v = list_argv(&v);
    spawn_opts o = {.dir = dir, .log = log, .death_signal = SIGKILL, .search = 1, .before_exec = child_env,
                    .arg = p.cache};
    int rc = -1;
    for (int tries = 0; tries < 4; tries++) {
        fflush(stdout);
        if ((rc = spawn_run(exec_v, &o)) == 0 || !povlog_start_timed_out(log))
            break; /* else POV-Ray gave up starting its threads (a busy machine): again */
    }
    struct stat ost;
    int ours = lstat(out, &ost) != 0 || (S_ISREG(ost.st_mode) && ost.st_uid == geteuid());
    int ok = rc == 0 && ours && rename(full_tmp, out) == 0;
    files_remove_tree(stage);
    if (!ours)
        die("'%s' is not replaced: it is not a regular file of yours (a symlink?)", out);
    if (!ok)
        die("POV-Ray failed on %s (log: %s)", p.scene, log);
    return 0;
}

/* iris --povray ARGS...: POV-Ray as iris runs it (its private povray.conf), reading its
 * own povray.ini (POVINI, the system's) as povray does: no iris reads it for it here. */
static int povray_as_iris(char **argv)
{
    char *cache = place_cache("");
    povray_conf(cache);
    char *home = xprintf("%s/povhome", cache);
    setenv("HOME", home, 1);
    argv[0] = "povray";
    execvp("povray", argv);
    die("cannot run povray: %s", strerror(errno));
}

/* iris --version: iris's, and POV-Ray's as it says it (povray --version). */
static void print_version(void)
{
    printf("iris %s\n", opt_version);
    char out[4096] = "", *const argv[] = {"povray", "--version", NULL};
    char *pov = on_path("povray"), *line = NULL;
    if (pov && run_quiet(argv, "capture", sizeof out, out) >= 0)
        for (char *l = strtok(out, "\n"); l && !line; l = strtok(NULL, "\n"))
            if (!strncmp(l, "POV-Ray ", 8))
                line = l;
    printf("%s\n", line ? line : pov ? "POV-Ray: its version unknown (povray --version said none)"
                                       : "POV-Ray: not installed (povray not on PATH)");
    free(pov);
}

/* iris --library-path: what plain povray needs to find iris.inc and the default tables. */
static void print_library_path(const args *a)
{
    const home_dirs *h = place_home();
    printf("Library_Path=%s\n", h->inc);
    if (h->installed) {
        printf("Library_Path=%s\n", h->tables);
    } else {
        char *cache = place_cache(a->opt.text[OPT_CACHE_DIR]);
        printf("Library_Path=%s/tables\n", cache);
        free(cache);
    }
}

static void cache_flags(const args *a)
{
    const home_dirs *h = place_home();
    char *cache = place_cache(a->opt.text[OPT_CACHE_DIR]);
    double cap = a->opt.num[OPT_CACHE_MAX];
    if (a->flag[FLAG_CACHE_CLEAN]) {
        int n = cache_trim(cache, h->installed, cap, 1, stdout);
        if (n < 0)
            die("a render is starting in '%s' (it holds the cache's lock): clean it again in a moment", cache);
        printf("cache: cleaned, %d removed\n", n);
    }
    if (a->flag[FLAG_CACHE])
        cache_show(cache, h->installed, cap, stdout);
    free(cache);
}

static void info_flags(const args *a)
{
    const int *f = a->flag;
    if (f[FLAG_HELP])
        opt_print_help(stdout);
    else if (f[FLAG_VERSION])
        print_version();
    else if (f[FLAG_MAN])
        opt_print_man(stdout);
    else if (f[FLAG_LIBRARY_PATH])
        print_library_path(a);
    else if (f[FLAG_CACHE] || f[FLAG_CACHE_CLEAN])
        cache_flags(a);
    else if (f[FLAG_MAKE_VARS])
        opt_print_make_vars(stdout);
    else if (f[FLAG_MAKE_ARGS])
        opt_print_make_args(stdout);
    else if (f[FLAG_README_TABLE])
        opt_print_readme_table(stdout);
    else
        return;
    exit(0);
}

/* The locks of a render: its band folder's, then its output's (one render at a time of
 * each output, whatever band folder it renders in: CACHE/locks/<hash of its path>.lock).
 * Held until iris exits. */
static void take_locks(const plan *p)
{
    char *lf = xprintf("%s/.lock", p->work), *what = xprintf("'%s'", p->work);
    int fd = lock_file(lf, what);
    if (fd < 0)
        die("cannot lock the band folder ('%s'): %s", lf, strerror(errno));
    cache_touch(fd); /* its last use (cache.h) */
    free(lf);
    free(what);
    char *ld = xprintf("%s/locks", p->cache), *full = path_full(p->out_dir);
    char hex[HASH_HEX];
    char *key = xprintf("%s/%s", full ? full : p->out_dir, p->name);
    hash_mem(key, strlen(key), hex);
    hex[16] = '\0';
    if (mkdir_p(ld))
        die("cannot create '%s'", ld);
    lf = xprintf("%s/%s.lock", ld, hex);
    what = xprintf("the output '%s/%s'", p->out_dir, p->name);
    if (lock_file(lf, what) < 0)
        die("cannot lock the output ('%s'): %s", lf, strerror(errno));
    free(lf);
    free(what);
    free(ld);
    free(full);
    free(key);
}

/* The steps, the wait, the warnings and the last line. */
static int render_plan(plan *p)
{
    char *scene_name = default_name(p->scene);
    print_plan(p, scene_name);
    free(scene_name);
    char *prog = xprintf("%s/progress", p->work);
    /* its files (done_*, frame_*) gone, in this process (rm -rf took 10 ms) */
    DIR *d = opendir(prog);
    for (struct dirent *e; d && (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            char *f = xprintf("%s/%s", prog, e->d_name);
            if (unlink(f) && errno == EISDIR)
                files_remove_tree(f);
            free(f);
        }
    if (d)
        closedir(d);
    rmdir(prog);
    if (mkdir(prog, 0777))
        die("cannot create '%s'", prog);
    free(prog);
    double t0 = now_s();
    int rc = !strcmp(p->farm, "slurm") ? farm_run(p) : run_local(p);
    hash_store_save(); /* not kept: hashed again next time */
    pov_warnings(p);
    if (rc == 130)
        return 130;
    if (rc == 1)
        die("%s", run_failure());
    if (rc)
        return 2;
    double secs = now_s() - t0;
    if (!p->anim) {
        if (run_composited() || !strcmp(p->farm, "slurm"))
            printf("render: wrote %s/%s.png and %s/%s.exr in %.1f s\n", p->out_dir, p->name, p->out_dir, p->name, secs);
        else
            printf("render: %s/%s.png and %s/%s.exr are up to date (%.1f s)\n", p->out_dir, p->name, p->out_dir,
                   p->name, secs);
        return 0;
    }
    int dg = plan_frame_digits(p);
    printf("render: wrote %d frames, %s/%s%0*d..%0*d.png and .exr, in %.1f s\n", p->nframes, p->out_dir, p->name, dg,
           p->from, dg, p->to, secs);
    return p->movie ? movie(p) : 0;
}

/* --report=FILE: the plan as --plan-json prints it, written whole or not at all as the
 * render starts (FINISHED 0), and again with its "result" when it has finished: its exit
 * status and how many frames it composited (the rest were up to date; null for a farm,
 * whose nodes composite). A render that stops on an error leaves the first. */
static void write_report(const plan *p, const char *file, int finished, int rc)
{
    cJSON *root = plan_json(p);
    if (finished) {
        cJSON *r = cJSON_AddObjectToObject(root, "result");
        cJSON_AddNumberToObject(r, "exit", rc);
        if (strcmp(p->farm, "slurm"))
            cJSON_AddNumberToObject(r, "composited", run_composited());
        else
            cJSON_AddNullToObject(r, "composited");
    }
    char *json = cJSON_Print(root);
    cJSON_Delete(root);
    if (!json)
        die("cannot write the report: out of memory");
    char *text = xprintf("%s\n", json); /* as --plan-json prints it */
    cJSON_free(json);
    if (files_write_atomic(file, text, strlen(text)) != 0)
        die("cannot write the report '%s': %s (REPORT names a file in a folder that exists)", file, strerror(errno));
    free(text);
}

static int render(const args *a)
{
    plan p;
    int dry = a->flag[FLAG_EXPLAIN] || a->flag[FLAG_PLAN_JSON];
    /* the large files' hashes (the tables, POV-Ray's images) kept for the next render */
    char *cache = place_cache(a->opt.text[OPT_CACHE_DIR]), *store = xprintf("%s/hashes", cache);
    hash_store(store);
    free(store);
    free(cache);
    setup_plan(&p, a, dry);
    if (!dry) {
        take_locks(&p);
        povray_conf(p.cache);
        make_links(&p);
        remove_leftovers(&p);
    }
    cache_started(p.cache_lock);
    plan_decide(&p);
    if (!p.trace)
        fprintf(stderr, "render: strace cannot trace POV-Ray here, so no pass can be known up to date: all render\n");
    int rc = 0;
    const char *report = dry ? "" : a->opt.text[OPT_REPORT];
    if (*report)
        write_report(&p, report, 0, 0);
    if (a->flag[FLAG_PLAN_JSON])
        plan_print_json(&p, stdout);
    else if (a->flag[FLAG_EXPLAIN])
        plan_print_explain(&p, stdout);
    else
        rc = render_plan(&p);
    if (*report)
        write_report(&p, report, 1, rc);
    if (!dry) /* the cache under its cap; this render's entries are still held */
        cache_trim(p.cache, place_home()->installed, a->opt.num[OPT_CACHE_MAX], 0, stdout);
    plan_free(&p);
    return rc;
}

int main(int argc, char **argv)
{
    farm_keep_argv(argc, argv);
    if (argc > 1 && !strcmp(argv[1], "--exec"))
        return run_exec_child(argc - 2, argv + 2);
    if (argc > 1 && !strcmp(argv[1], "--make-tables")) { /* make tables; [SCENE|- [STEP|- [BUILD]]] */
        const home_dirs *h = place_home();
        char err[1024], *bin = xstrdup(h->libexec), *build = argc > 4 ? xstrdup(argv[4]) : place_cache("");
        char *scene = argc > 2 && strcmp(argv[2], "-") ? path_full(argv[2]) : NULL;
        if (argc > 2 && strcmp(argv[2], "-") && (!scene || !file_exists(scene)))
            die("scene '%s' does not exist", argv[2]);
        if (tables_need_sun(scene))
            die("the tables of '%s' follow its sun (drops that are not spheres): make render makes them, for the "
                "sun's elevation in each frame", argv[2]);
        char *dir = tables_for(h->data, h->tables, bin, build, scene, argc > 3 && strcmp(argv[3], "-") ? argv[3] : IRIS_STEP_NM_TEXT, err, sizeof err);
        if (!dir)
            die("%s", err);
        printf("%s\n", dir);
        free(dir);
        free(bin);
        return 0;
    }
    if (argc > 1 && !strcmp(argv[1], "--povray"))
        return povray_as_iris(argv + 1);
    const char *plain = NULL;
    if (argc > 1 && !strncmp(argv[1], "--plain=", 8)) {
        plain = argv[1] + 8;
        argv[1] = argv[0];
        argv++;
        argc--;
    }
    if (argc > 1 && !strcmp(argv[1], "--task"))
        return farm_task_main(argc - 2, argv + 2);
    /* make dies (TERM to make alone): iris stops, and stops what it started. */
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    signal(SIGPIPE, SIG_IGN);
    args a;
    args_init(&a);
    char err[2048];
    /* POV-Ray's povray.ini first, then the command line, as povray reads them */
    if (args_povray_ini(&a, err, sizeof err) || args_parse(&a, argc, argv, err, sizeof err))
        die("%s", err);
    info_flags(&a);
    if (plain)
        return plain_render(&a, plain);
    int rc = render(&a);
    args_free(&a);
    return rc;
}
