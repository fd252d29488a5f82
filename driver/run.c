/* run.c — a plan rendered on this machine (run.h). */
#define _GNU_SOURCE
#include "run.h"
#include "../common/spawn.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../common/image_io.h"
#include "frame.h"
#include "povlog.h"
#include "setup.h"
#include "sceneinfo.h"
#include "util.h"

/* strace: only opens stop POV-Ray (a seccomp filter); paths in hex (-xx), so any name is read back. */
static const char *const trace_opts[] = {"strace", "-f", "--seccomp-bpf", "-qq", "-xx", "-e",
                                         "trace=open,openat,creat", "-e", "signal=none", "-o"};

typedef enum { T_PASS, T_FRAME } task_type;
typedef enum { ST_WAIT, ST_RUN, ST_DONE, ST_FAIL, ST_SKIP } task_state;

typedef struct {
    task_type type;
    int frame, pass;        /* indices into the plan */
    int *dep, ndep;
    task_state st;
    pid_t pid;
    double t0;
    struct timespec start;  /* wall clock, for the record */
    char *tmp, *trace, *rca_tmp, *log;
    int radiosity;
    int traced;             /* the pass started under strace */
    int restarts;           /* started again after POV-Ray's own start timed out */
    /* a frame's compositing: its command line, key, and what it reads and writes */
    args_list argv, reads, outs;
    rec_key key;
} task;

static plan *P;
static task *T;
static int NT, running, failed, done_passes, done_frames, more_passes, composited;
static char *fail_msg;
static double t_start;
static sigset_t old_mask;

/* ---- processes ---- */

/* In a pass's child, before exec: signals as iris found them; nothing if iris is gone
 * already (its parent-death signal came too late to be set); POV-Ray's private home. */
static void child_setup(void *pov_home)
{
    struct sigaction dfl = {.sa_handler = SIG_DFL};
    sigaction(SIGINT, &dfl, NULL);
    sigaction(SIGTERM, &dfl, NULL);
    sigaction(SIGHUP, &dfl, NULL);
    sigaction(SIGPIPE, &dfl, NULL);
    sigprocmask(SIG_SETMASK, &old_mask, NULL);
    if (getppid() == 1)
        _exit(127);
    if (pov_home)
        povray_child_env(P->cache);
}

/* A pass's program in DIR, its output into LOG, killed with iris (common/spawn.c). */
static pid_t spawn(const char *dir, const args_list *argv, const char *log, int pov_home)
{
    char **v = list_argv(argv);
    spawn_opts o = {.dir = dir, .log = log, .in_null = 1, .death_signal = SIGKILL, .search = 1,
                    .say_exec_error = 1, .who = "iris", .before_exec = child_setup,
                    .arg = pov_home ? (void *)1 : NULL};
    pid_t pid = spawn_start(v, &o);
    free(v);
    return pid;
}

int run_exec_child(int argc, char **argv)
{
    /* strace's child: a POV-Ray that outlives its strace would render on unseen. */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() == 1 || argc < 1)
        return 127;
    execvp(argv[0], argv);
    fprintf(stderr, "iris: cannot run %s: %s\n", argv[0], strerror(errno));
    return 127;
}

/* ---- passes ---- */

static plan_frame *frame_of(const task *t) { return &P->frame[t->frame]; }
static plan_pass *pass_of(const task *t) { return &P->frame[t->frame].pass[t->pass]; }

static char *in_frame(const task *t, const char *fmt, const char *name)
{
    char *rel = xprintf(fmt, name, (long)getpid());
    char *full = xprintf("%s/%s", frame_of(t)->dir, rel);
    free(rel);
    return full;
}

static void file_unlink(const plan_frame *fr, const char *name, const char *ext)
{
    char *f = xprintf("%s/%s%s", fr->dir, name, ext);
    unlink(f);
    free(f);
}

/* strace's child: iris_exec among iris's programs (iris --exec where it is missing). */
static char *exec_helper(int *helper)
{
    char *e = exe_path();
    if (e) {
        char *h = xprintf("%s/iris_exec", P->bin);
        if (access(h, X_OK) == 0) {
            free(e);
            *helper = 1;
            return h;
        }
        free(h);
    }
    *helper = 0;
    return e ? e : xstrdup("iris");
}

static int pass_start(task *t)
{
    plan_frame *fr = frame_of(t);
    plan_pass *ps = pass_of(t);
    char *rca = xprintf("%s/pass_scene.rca", fr->dir);
    /* The image there is out of date: gone before its new record is written. */
    file_unlink(fr, ps->name, ".exr");
    file_unlink(fr, ps->name, ".rec");
    t->radiosity = 0;
    if (ps->kind == KIND_SCENE) {
        /* What the scene pass records of the scene is its own. */
        unlink(rca);
        file_unlink(fr, "iris_scene", ".txt");
        t->radiosity = 1;
    } else if (file_size(rca) > 0) {
        t->radiosity = 2;
    }
    free(rca);
    char *rel_tmp = xprintf(".%s.tmp%ld-.exr", ps->name, (long)getpid());
    char *rel_rca = xprintf(".%s.rca.tmp%ld", ps->name, (long)getpid());
    t->tmp = xprintf("%s/%s", fr->dir, rel_tmp);
    t->rca_tmp = xprintf("%s/%s", fr->dir, rel_rca);
    t->trace = in_frame(t, ".%s.trace%ld", ps->name);
    t->log = xprintf("%s/%s.log", fr->dir, ps->name);
    args_list a = {0};
    char *exe = NULL;
    t->traced = P->trace;
    if (t->traced) {
        for (size_t i = 0; i < sizeof trace_opts / sizeof *trace_opts; i++)
            args_push(&a, trace_opts[i]);
        args_push(&a, t->trace);
        int helper;
        args_push(&a, exe = exec_helper(&helper));
        if (!helper)
            args_push(&a, "--exec");
    }
    args_push(&a, "povray");
    plan_pass_argv(P, ps, rel_tmp, t->radiosity, rel_rca, &a);
    clock_gettime(CLOCK_REALTIME, &t->start);
    t->t0 = now_s();
    t->pid = spawn(fr->dir, &a, t->log, 1);
    list_free(&a);
    free(exe);
    free(rel_tmp);
    free(rel_rca);
    return t->pid > 0 ? 0 : -1;
}

/* The image POV-Ray wrote, under the temporary name (renamed to it if POV-Ray numbered it
 * as an animation's frame). */
static int numbered_output(task *t)
{
    if (file_size(t->tmp) > 0)
        return 0;
    plan_frame *fr = frame_of(t);
    char *prefix = xprintf(".%s.tmp%ld-", pass_of(t)->name, (long)getpid());
    DIR *d = opendir(fr->dir);
    int found = -1;
    struct dirent *e;
    while (d && (e = readdir(d))) {
        size_t n = strlen(prefix), len = strlen(e->d_name);
        if (strncmp(e->d_name, prefix, n) || len < n + 5 || strcmp(e->d_name + len - 4, ".exr"))
            continue;
        char *f = xprintf("%s/%s", fr->dir, e->d_name);
        if (file_size(f) > 0 && rename(f, t->tmp) == 0)
            found = 0;
        free(f);
    }
    if (d)
        closedir(d);
    free(prefix);
    return found;
}

static void task_fail(const char *msg)
{
    failed++;
    if (!fail_msg)
        fail_msg = xstrdup(msg);
}

/* task_fail with a message as printf would print it. */
static void task_failf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void task_failf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *m = vxprintf(fmt, ap);
    va_end(ap);
    task_fail(m);
    free(m);
}

/* The free bytes on the disk of folder dir (-1: not known). */
static long long free_bytes(const char *dir)
{
    struct statvfs v;
    return statvfs(dir, &v) ? -1 : (long long)v.f_bavail * (long long)v.f_frsize;
}

static void pov_failed(task *t)
{
    povlog l = {0};
    povlog_read(&l, t->log, P->scene, P->inc);
    const char *why = povlog_first_error(&l);
    char *base = path_base(P->scene);
    plan_frame *fr = frame_of(t);
    long long left = free_bytes(fr->dir);
    /* a full disk under the band folder: POV-Ray only says its render halted */
    char *msg = left >= 0 && left < (1LL << 20)
                    ? xprintf("POV-Ray failed on %s (pass %s): the band folder's disk is full (%lld KiB free on it, "
                              "under %s): free space there, or give the passes another folder with BANDS= "
                              "(--bands-dir)%s%s",
                              base, pass_of(t)->label, left / 1024, fr->dir, why ? "; POV-Ray said: " : "",
                              why ? why : "")
                : why ? xprintf("POV-Ray failed on %s (pass %s): %s", base, pass_of(t)->label, why)
                      : xprintf("POV-Ray failed on %s (pass %s): see %s", base, pass_of(t)->label, t->log);
    task_fail(msg);
    free(msg);
    free(base);
    povlog_free(&l);
}

/* The image reads back whole, or it is not a pass (a full disk POV-Ray did not report). */
static int image_ok(const char *path, char *err, size_t errlen)
{
    /* On its disk first (POV-Ray does not fsync), then read back whole. */
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0 || fsync(fd)) {
        snprintf(err, errlen, "cannot flush it to its disk: %s", strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    close(fd);
    Image img = {0};
    if (image_read(path, &img, err, errlen))
        return -1;
    image_free(&img);
    return 0;
}

static void write_progress(const char *label, double secs)
{
    char *f = xprintf("%s/progress/done_%s", P->work, label), *v = xprintf("%.3f\n", secs);
    if (write_file_atomic(f, v, strlen(v))) { /* make bench's figure only */ }
    free(f);
    free(v);
}

static void print_progress(const char *what, const char *label, double secs);

/* progress/frame_NNNN (frame_still): a frame composited or up to date (a farm counts them). */
static void frame_progress(const plan_frame *fr)
{
    char *f = fr->number >= 0 ? xprintf("%s/progress/frame_%04d", P->work, fr->number)
                              : xprintf("%s/progress/frame_still", P->work);
    int fd = open(f, O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd >= 0)
        close(fd);
    free(f);
}

static int pass_record(task *t, const char *image, char *err, size_t errlen)
{
    plan_frame *fr = frame_of(t);
    plan_pass *ps = pass_of(t);
    char *rec = xprintf("%s/%s.rec", fr->dir, ps->name);
    int rc = 0;
    if (t->traced) {
        char *lib[64];
        int nl = 4 + P->libs.n;
        strace_link *links = xmalloc((size_t)nl * sizeof *links);
        char *sd = path_dir(P->scene), *povinc = xstrdup(P->inc);
        links[0] = (strace_link){"scene.pov", P->scene};
        links[1] = (strace_link){"dir", sd};
        links[2] = (strace_link){"povinc", povinc};
        links[3] = (strace_link){"tables", fr->tables};
        for (int i = 0; i < P->libs.n && i < 64; i++) {
            lib[i] = xprintf("lib%d", i + 1);
            links[4 + i] = (strace_link){lib[i], P->libs.v[i]};
        }
        /* the scene pass's record of the scene too: the later steps read it, so an edit
         * of it (emptied, cut short, a digit changed) renders the scene pass again */
        char *info = xprintf("%s/iris_scene.txt", fr->dir);
        const char *outs[2] = {image, info};
        rc = rec_write(rec, &ps->key, t->trace, fr->dir, links, nl, outs, ps->kind == KIND_SCENE ? 2 : 1, t->start,
                       err, errlen);
        free(info);
        for (int i = 0; i < P->libs.n && i < 64; i++)
            free(lib[i]);
        free(links);
        free(sd);
        free(povinc);
    } else {
        /* Rendered untraced, it keeps no record: an old one would vouch for this image. */
        unlink(rec);
    }
    free(rec);
    return rc;
}

/* strace could not run POV-Ray at all (no ptrace here, no strace, a stand-in that fails):
 * it failed and logged no open, where POV-Ray's own start opens its libraries. */
static long long free_bytes(const char *dir);

static int strace_failed(const task *t, int status)
{
    /* (not where the band folder's disk is full: strace could not write its log there) */
    long long left = free_bytes(frame_of(t)->dir);
    return t->traced && !(WIFEXITED(status) && WEXITSTATUS(status) == 0) && file_size(t->trace) <= 0 &&
           !(left >= 0 && left < (1LL << 20));
}

/* POV-Ray gave up starting its render threads: nothing parsed, the pass is started again. */
static int start_timed_out(const task *t, int status)
{
    return !(WIFEXITED(status) && WEXITSTATUS(status) == 0) && povlog_start_timed_out(t->log);
}

/* The task's files dropped and the pass started again (0), or the failure told (-1). */
static int pass_restart(task *t)
{
    unlink(t->trace);
    free(t->tmp);
    free(t->rca_tmp);
    free(t->trace);
    free(t->log);
    t->tmp = t->rca_tmp = t->trace = t->log = NULL;
    running++;
    if (pass_start(t) == 0)
        return 0;
    running--;
    task_fail("cannot start POV-Ray");
    t->st = ST_FAIL;
    return -1;
}

/* A pass whose POV-Ray gave up starting its threads, or that strace could not run, is
 * started again (untraced from then on, for strace): 1; else 0. */
static int pass_retried(task *t, int status)
{
    if (t->restarts < 3 && start_timed_out(t, status)) {
        fflush(stdout);
        fprintf(stderr, "render: pass %s: POV-Ray timed out starting its threads (a busy machine): started again\n",
                pass_of(t)->label);
        t->restarts++;
        pass_restart(t);
        return 1;
    }
    if (strace_failed(t, status)) {
        /* From now on every pass renders untraced, keeping no record (the plan knew no
         * better: iris no longer runs strace once before the passes, 50 ms a render). */
        if (P->trace) {
            fflush(stdout);
            fprintf(stderr, "render: strace cannot trace POV-Ray here, so no pass can be known up to date: all render\n");
        }
        P->trace = 0;
        pass_restart(t);
        return 1;
    }
    return 0;
}

/* The scene pass's iris_scene.txt readable (an empty one written for a scene without
 * Iris_Sun) and on its disk: 1, or 0 with the failure told. */
static int scene_info_kept(const task *t)
{
    char *info = xprintf("%s/iris_scene.txt", frame_of(t)->dir);
    sceneinfo si;
    char why[512];
    int rc = sceneinfo_read(info, &si, why, sizeof why);
    /* A scene without Iris_Sun records nothing: an empty record says so. */
    if (rc == 1 && write_file_atomic(info, "", 0))
        rc = -1, snprintf(why, sizeof why, "cannot be written: %s", strerror(errno));
    /* on its disk before the pass's record vouches for it (POV-Ray does not fsync) */
    int fd = rc == 0 ? open(info, O_RDONLY | O_CLOEXEC) : -1;
    if (rc == 0 && (fd < 0 || fsync(fd)))
        rc = -1, snprintf(why, sizeof why, "cannot be flushed to its disk: %s", strerror(errno));
    if (fd >= 0)
        close(fd);
    if (rc < 0)
        task_failf("the scene pass wrote a damaged %s (%s)", info, why);
    free(info);
    return rc >= 0;
}

/* What a pass that ran to its end left, checked and kept: its image read back whole, the
 * scene pass's iris_scene.txt and radiosity cache, the image under its name, its record.
 * 1, or 0 with the failure told. */
static int pass_kept(task *t, const char *image)
{
    plan_pass *ps = pass_of(t);
    char err[1024];
    if (image_ok(t->tmp, err, sizeof err)) {
        task_failf("pass %s: POV-Ray's image '%s' does not read back (%s): is the disk full?", ps->label, t->tmp,
                   err);
        return 0;
    }
    if (ps->kind == KIND_SCENE && !scene_info_kept(t))
        return 0;
    if (t->radiosity == 1 && file_size(t->rca_tmp) >= 0) {
        char *rca = xprintf("%s/pass_scene.rca", frame_of(t)->dir);
        int kept = rename(t->rca_tmp, rca) == 0;
        free(rca);
        if (!kept) {
            task_fail("cannot keep the scene pass's radiosity cache");
            return 0;
        }
    }
    if (rename(t->tmp, image)) {
        task_failf("cannot rename '%s' to '%s': %s", t->tmp, image, strerror(errno));
        return 0;
    }
    if (pass_record(t, image, err, sizeof err)) {
        task_failf("pass %s: its record cannot be written: %s", ps->label, err);
        unlink(image);
        return 0;
    }
    return 1;
}

static void pass_finish(task *t, int status)
{
    plan_pass *ps = pass_of(t);
    if (pass_retried(t, status))
        return;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || numbered_output(t)) {
        pov_failed(t);
        t->st = ST_FAIL;
        return;
    }
    char *image = plan_pass_image(frame_of(t), ps);
    int ok = pass_kept(t, image);
    free(image);
    unlink(t->trace);
    if (!ok) {
        t->st = ST_FAIL;
        return;
    }
    double secs = now_s() - t->t0;
    write_progress(ps->label, secs);
    done_passes++;
    t->st = ST_DONE;
    print_progress("pass", ps->label, secs);
}

/* ---- frames ---- */

static char *frame_record(const plan_frame *fr) { return xprintf("%s/composite.rec", fr->dir); }

/* The record counts a file changed within about a clock tick (10 ms) of the step's start
 * as changed while it ran: the passes iris itself just renamed into place (and the scene
 * pass's iris_scene.txt) are given that long first. */
static void settle(const plan_frame *fr)
{
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    double latest = 0, t_now = (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
    for (int k = 0; k <= fr->npass; k++) {
        char *f = k < fr->npass ? plan_pass_image(fr, &fr->pass[k]) : xprintf("%s/iris_scene.txt", fr->dir);
        struct stat st;
        if (stat(f, &st) == 0) {
            double c = (double)st.st_ctim.tv_sec + 1e-9 * (double)st.st_ctim.tv_nsec;
            double m = (double)st.st_mtim.tv_sec + 1e-9 * (double)st.st_mtim.tv_nsec;
            latest = c > latest ? c : latest;
            latest = m > latest ? m : latest;
        }
        free(f);
    }
    double wait = latest + 0.015 - t_now;
    if (wait > 0 && wait < 1) {
        struct timespec ts = {0, (long)(wait * 1e9)};
        nanosleep(&ts, NULL);
    }
}

static int frame_start(task *t)
{
    plan_frame *fr = frame_of(t);
    char *dir = path_dir(fr->out);
    if (mkdir_p(dir)) {
        task_failf("cannot create the output folder '%s': %s", dir, strerror(errno));
        free(dir);
        return -1;
    }
    free(dir);
    if (!P->rain_out) {
        file_unlink(fr, "rain", ".exr");
        file_unlink(fr, "bands", ".txt");
    }
    char *rec = frame_record(fr);
    unlink(rec);
    free(rec);
    settle(fr);
    t->log = xprintf("%s/composite.err", fr->dir);
    clock_gettime(CLOCK_REALTIME, &t->start);
    t->t0 = now_s();
    t->pid = spawn(NULL, &t->argv, t->log, 0);
    return t->pid > 0 ? 0 : -1;
}

static void show_file(const char *path)
{
    size_t n;
    char *s = read_file(path, &n);
    fflush(stdout);
    if (s && n)
        fwrite(s, 1, n, stderr);
    free(s);
}

/* The frame's compositing, worked out once (frame.h) for its check, its run and its
 * record. Returns 0, or -1 with the reason in err (a damaged iris_scene.txt). */
static int frame_prepare(task *t, char *err, size_t errlen)
{
    plan_frame *fr = frame_of(t);
    if (frame_argv(P, fr, &t->argv, err, errlen))
        return -1;
    frame_key(&t->argv, &t->key);
    frame_files(P, fr, &t->reads, &t->outs);
    return 0;
}

/* 1 when the frame's record matches: its outputs are up to date; else why in why. */
static int frame_up_to_date(const task *t, char *why, size_t whylen)
{
    char *rec = frame_record(frame_of(t));
    int ok = !rec_why(rec, &t->key, (const char *const *)t->outs.v, t->outs.n, NULL, why, whylen);
    free(rec);
    return ok;
}

/* An image the compositor writes (bands.txt, iris's own, comes after it). */
static int path_is_image(const char *p)
{
    size_t n = strlen(p);
    return (n > 4 && !strcmp(p + n - 4, ".png")) || (n > 4 && !strcmp(p + n - 4, ".exr"));
}

/* The compositor failed: the last line of its messages, the error that stopped it (its
 * report and warnings come first), told. */
static void compositor_failed(const task *t)
{
    const plan_frame *fr = frame_of(t);
    size_t n;
    char *s = read_file(t->log, &n), *last = s;
    while (s && n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r'))
        s[--n] = '\0';
    for (char *c = s; c && *c; c++)
        if (*c == '\n' && c[1])
            last = c + 1;
    if (last && *last)
        task_fail(last);
    else
        task_failf("the compositor failed on %s", fr->number < 0 ? "still" : fr->rel);
    free(s);
}

/* Each image the compositor was to write there and whole (a compositor exiting 0 is not
 * proof it wrote them): 1, or 0 with the failure told. */
static int frame_images_whole(const task *t)
{
    char err[1024];
    for (int i = 0; i < t->outs.n; i++)
        if (path_is_image(t->outs.v[i]) && image_ok(t->outs.v[i], err, sizeof err)) {
            task_failf("the compositor exited as if done but '%s' is not a whole image (%s): the "
                       "render is not done",
                       t->outs.v[i], err);
            return 0;
        }
    return 1;
}

/* bands.txt (RAIN_OUT): the rain image's channel of each band, a line each. */
static void write_bands_txt(const plan_frame *fr)
{
    size_t cap = 64, len = 0;
    char *txt = xmalloc(cap);
    for (int k = 0; k < P->nbands; k++) {
        char *line = xprintf("%s/rain.exr:%d\n", fr->dir, k);
        size_t l = strlen(line);
        if (len + l + 1 > cap)
            txt = xrealloc(txt, cap = 2 * (len + l + 1));
        memcpy(txt + len, line, l);
        len += l;
        free(line);
    }
    char *bt = xprintf("%s/bands.txt", fr->dir);
    if (write_file_atomic(bt, txt, len))
        task_fail("cannot write bands.txt");
    free(bt);
    free(txt);
}

/* Every file the compositor read, as it listed them (compositor/readlog.c), added to
 * those the plan knows it reads. 1, or 0 (said) when it left no list. */
static int compositor_reads(task *t)
{
    char *rl = xprintf("%s/composite.reads", frame_of(t)->dir), *lines = read_file(rl, NULL);
    for (char *l = lines, *nl; l && *l; l = nl ? nl + 1 : l + strlen(l)) {
        nl = strchr(l, '\n');
        if (nl)
            *nl = '\0';
        if (*l == '/')
            args_push(&t->reads, l);
    }
    int listed = lines != NULL;
    free(lines);
    if (!listed)
        fprintf(stderr, "render: the compositor left no list of what it read (%s): its step is not recorded\n", rl);
    unlink(rl);
    free(rl);
    return listed;
}

/* The compositing's record, of what it read (LISTED: it said), or none. */
static void frame_record_write(const task *t, int listed)
{
    char err[1024];
    char *rec = frame_record(frame_of(t));
    if (!listed)
        unlink(rec);
    else if (rec_write_files(rec, &t->key, (const char *const *)t->reads.v, t->reads.n, (const char *const *)t->outs.v,
                             t->outs.n, t->start, err, sizeof err))
        fprintf(stderr, "render: the compositing's record is not kept (%s): it runs again next time\n", err);
    free(rec);
}

static void frame_finish(task *t, int status)
{
    plan_frame *fr = frame_of(t);
    show_file(t->log); /* the compositor's warnings */
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        compositor_failed(t);
        t->st = ST_FAIL;
        return;
    }
    if (!frame_images_whole(t)) {
        t->st = ST_FAIL;
        return;
    }
    if (P->rain_out)
        write_bands_txt(fr);
    frame_record_write(t, compositor_reads(t));
    done_frames++;
    frame_progress(fr);
    t->st = ST_DONE;
    if (fr->number >= 0)
        printf("frame %04d wrote %s.png and .exr (%d of %d frames done)\n", fr->number, fr->out, done_frames,
               P->nframes);
}

/* ---- progress ---- */

static void print_progress(const char *what, const char *label, double secs)
{
    (void)what;
    int todo = P->todo + more_passes;
    double e = now_s() - t_start;
    double eta = done_passes > 0 ? e / done_passes * (todo - done_passes) : 0;
    char frames[64] = "";
    if (P->anim)
        snprintf(frames, sizeof frames, "  frames done %d of %d", done_frames, P->nframes);
    if (isatty(1)) {
        printf("\r\033[Kpass %d of %d  %-12s %.1f s  elapsed %.1f s  ETA %.1f s%s", done_passes, todo, label, secs, e,
               eta, frames);
        if (done_passes == todo)
            putchar('\n');
    } else {
        printf("pass %d of %d  %-12s %.1f s  elapsed %.1f s  ETA %.1f s%s\n", done_passes, todo, label, secs, e, eta,
               frames);
    }
    fflush(stdout);
}

/* ---- the pool ---- */

static void task_add(task_type type, int frame, int pass)
{
    T = xrealloc(T, (size_t)(NT + 1) * sizeof *T);
    memset(&T[NT], 0, sizeof *T);
    T[NT].type = type;
    T[NT].frame = frame;
    T[NT].pass = pass;
    T[NT].pid = -1;
    NT++;
}

static void dep_add(task *t, int d)
{
    t->dep = xrealloc(t->dep, (size_t)(t->ndep + 1) * sizeof *t->dep);
    t->dep[t->ndep++] = d;
}

/* The tasks: the frames' stale passes, then each frame's compositing. A frame's other
 * passes wait for its scene pass when that may leave radiosity's cache for them (unless
 * its last run left an empty one) and to learn whether the scene has what the conditional
 * passes wait for (if_scene: PLAN_CONDITIONS).
 * The passes of frame i wait for frame i - window's compositing, so frames come out in
 * order while JOBS stay busy. */
static void tasks_build(void)
{
    int window = 2 + (P->jobs * P->nframes + P->todo - 1) / (P->todo > 0 ? P->todo : 1);
    int *frame_task = xmalloc((size_t)P->nframes * sizeof *frame_task);
    for (int f = 0; f < P->nframes; f++) {
        plan_frame *fr = &P->frame[f];
        int first = NT, scene = -1;
        for (int k = 0; k < fr->npass; k++)
            if (fr->pass[k].why) {
                if (fr->pass[k].kind == KIND_SCENE)
                    scene = NT;
                task_add(T_PASS, f, k);
            }
        for (int i = first; i < NT; i++) {
            if (scene >= 0 && pass_of(&T[i])->after_scene)
                dep_add(&T[i], scene);
            if (f >= window)
                dep_add(&T[i], frame_task[f - window]);
        }
        int last = NT;
        task_add(T_FRAME, f, -1);
        for (int i = first; i < last; i++)
            dep_add(&T[NT - 1], i);
        frame_task[f] = NT - 1;
    }
    free(frame_task);
}

static int deps_state(const task *t)
{
    for (int i = 0; i < t->ndep; i++) {
        task_state s = T[t->dep[i]].st;
        if (s == ST_FAIL)
            return -1;
        if (s != ST_DONE && s != ST_SKIP)
            return 0;
    }
    return 1;
}

/* A conditional pass once its scene pass has run: it renders only if the scene has what
 * it is for (water, a polarizer). */
static int scene_needs(const task *t)
{
    sceneinfo si;
    char why[256];
    char *info = xprintf("%s/iris_scene.txt", frame_of(t)->dir);
    int rc = sceneinfo_read(info, &si, why, sizeof why), c = pass_of(t)->if_scene;
    free(info);
    return rc == 0 && plan_condition_holds(c, &si);
}

static int task_start(task *t)
{
    if (t->type == T_FRAME) {
        plan_frame *fr = frame_of(t);
        char why[1024] = "", err[1024];
        if (frame_prepare(t, err, sizeof err)) {
            task_fail(err);
            return t->st = ST_FAIL, -1;
        }
        frame_warn_sun(P, fr);
        if (frame_up_to_date(t, why, sizeof why)) {
            done_frames++;
            frame_progress(fr);
            t->st = ST_DONE;
            if (fr->number >= 0)
                printf("frame %04d is up to date: %s.png\n", fr->number, fr->out);
            return 0;
        }
        /* A frame composited before says why it is composited again. */
        composited++;
        if (fr->number >= 0 && strcmp(why, "not rendered yet"))
            printf("frame %04d: composited again: %s\n", fr->number, why);
        if (frame_start(t))
            return t->st = ST_FAIL, -1;
    } else {
        if (pass_of(t)->if_scene) {
            if (!scene_needs(t))
                return t->st = ST_SKIP, 0;
            more_passes++;
        }
        if (pass_start(t)) {
            task_fail("cannot start POV-Ray");
            return t->st = ST_FAIL, -1;
        }
    }
    t->st = ST_RUN;
    running++;
    return 0;
}

static void start_ready(void)
{
    for (int i = 0; i < NT && running < P->jobs && !failed; i++) {
        task *t = &T[i];
        if (t->st != ST_WAIT)
            continue;
        int d = deps_state(t);
        if (d < 0)
            t->st = ST_FAIL;
        else if (d > 0)
            task_start(t);
    }
}

static void reap(void)
{
    int status;
    pid_t pid;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
        for (int i = 0; i < NT; i++) {
            task *t = &T[i];
            if (t->st != ST_RUN || t->pid != pid)
                continue;
            running--;
            t->pid = -1;
            if (t->type == T_PASS)
                pass_finish(t, status);
            else
                frame_finish(t, status);
        }
    }
}

static void temp_cleanup(void)
{
    for (int i = 0; i < NT; i++) {
        task *t = &T[i];
        if (t->tmp)
            unlink(t->tmp);
        if (t->rca_tmp)
            unlink(t->rca_tmp);
        if (t->trace)
            unlink(t->trace);
        if (t->type == T_PASS && t->st == ST_RUN)
            numbered_output(t) == 0 ? unlink(t->tmp) : 0;
    }
}

/* Stops every running child (TERM, then KILL after 10 s) and removes temporary files. */
static void run_stop_all(void)
{
    if (!T)
        return;
    for (int i = 0; i < NT; i++)
        if (T[i].st == ST_RUN && T[i].pid > 0)
            kill(T[i].pid, SIGTERM);
    /* Wait (up to 10 s) until every child is gone, POV-Ray too. */
    for (int n = 0; n < 100 && running > 0; n++) {
        int status;
        pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid > 0) {
            for (int i = 0; i < NT; i++)
                if (T[i].pid == pid)
                    T[i].pid = -1, running--;
            continue;
        }
        if (pid < 0)
            break;
        struct timespec ts = {0, 100000000};
        nanosleep(&ts, NULL);
    }
    for (int i = 0; i < NT; i++)
        if (T[i].pid > 0)
            kill(T[i].pid, SIGKILL);
    while (waitpid(-1, NULL, 0) > 0) {
    }
    temp_cleanup();
}

static void tasks_free(void)
{
    for (int i = 0; i < NT; i++) {
        free(T[i].dep);
        free(T[i].tmp);
        free(T[i].trace);
        free(T[i].rca_tmp);
        free(T[i].log);
        list_free(&T[i].argv);
        list_free(&T[i].reads);
        list_free(&T[i].outs);
        rec_key_free(&T[i].key);
    }
    free(T);
    T = NULL;
    NT = 0;
}

static int pending(void)
{
    for (int i = 0; i < NT; i++)
        if (T[i].st == ST_WAIT || T[i].st == ST_RUN)
            return 1;
    return 0;
}

int run_local(plan *p)
{
    P = p;
    t_start = now_s();
    tasks_build();
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    sigprocmask(SIG_BLOCK, &set, &old_mask);
    int rc = 0;
    for (;;) {
        reap();
        if (!failed)
            start_ready();
        if (!running && (failed || !pending()))
            break;
        siginfo_t si;
        struct timespec ts = {1, 0};
        int sig = sigtimedwait(&set, &si, &ts);
        if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) {
            run_stop_all();
            fprintf(stderr, "render: interrupted; %d passes finished are kept, run again to resume\n", done_passes);
            rc = 130;
            break;
        }
    }
    sigprocmask(SIG_SETMASK, &old_mask, NULL);
    if (rc == 0 && failed)
        rc = 1; /* the reason (run_failure) is the render's last line, after POV-Ray's warnings */
    temp_cleanup();
    tasks_free();
    return rc;
}

/* One step alone, as a farm's task runs it: started, waited for, finished as in the pool. */
static int run_one(plan *p, task_type type, int frame, int pass)
{
    P = p;
    t_start = now_s();
    task_add(type, frame, pass);
    task *t = &T[0];
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    sigprocmask(SIG_BLOCK, &set, &old_mask);
    int rc = 0;
    if (task_start(t) == 0 && t->st == ST_RUN) {
        for (;;) {
            siginfo_t si;
            struct timespec ts = {0, 200000000};
            int sig = sigtimedwait(&set, &si, &ts);
            if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) {
                run_stop_all();
                rc = 130;
                break;
            }
            reap();
            if (t->st != ST_RUN)
                break;
        }
    }
    sigprocmask(SIG_SETMASK, &old_mask, NULL);
    if (!rc && (t->st == ST_FAIL || failed))
        rc = 1;
    if (rc == 1 && fail_msg) {
        fflush(stdout);
        fprintf(stderr, "render: %s\n", fail_msg);
    }
    temp_cleanup();
    tasks_free();
    return rc;
}

int run_composited(void) { return composited; }

const char *run_failure(void) { return fail_msg ? fail_msg : "a step failed"; }

void run_set_failure(const char *why)
{
    free(fail_msg);
    fail_msg = xstrdup(why);
}

int run_one_pass(plan *p, int frame, int pass) { return run_one(p, T_PASS, frame, pass); }
int run_one_frame(plan *p, int frame) { return run_one(p, T_FRAME, frame, -1); }
