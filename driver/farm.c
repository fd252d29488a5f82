/* farm.c — a plan rendered by a Slurm cluster (farm.h).
 *
 * farm_run writes WORK/farm/ (removed and made again first):
 *   argv        the command line iris got, each argument NUL-terminated (argv[0] not)
 *   cwd         the folder it ran in (no newline added)
 *   passes.txt  "pass FRAME PASS" a line: the stale passes (FRAME the frame's folder in
 *               the band folder, "." for a still; PASS the pass's name, pass_grey)
 *   water.txt   "water FRAME PASS": the stale passes that render only if the frame's
 *               scene pass records water (or, in MODE=bands, a polarizer: if_scene)
 *   frames.txt  "frame FRAME": every frame's compositing
 *   task.sh     the batch script: #!/bin/sh, exec IRIS --task FARM_DIR "$@"
 *   jobs.txt    the job ids submitted, one a line
 *   logs/       the tasks' output, NAME_JOB_TASK.out
 * and submits with sbatch (iris-pass, iris-water after it: the passes that wait for their
 * scene pass to say they are needed, water's and the grey pass's fine variants;
 * iris-frame after both), then
 * waits with squeue. Each task (farm_task_main) runs the step in a child process and
 * watches it: a step that fails leaves progress/failed_LABEL (its message) and is
 * requeued once (progress/retried_JOB_TASK); its second attempt first removes the old
 * message. The progress folder counts the rest: done_LABEL (run.c), frame_NNNN (run.c),
 * more_LABEL (a water pass its scene pass asked for). */
#define _GNU_SOURCE
#include "../common/files.h"
#include "farm.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "args.h"
#include "run.h"
#include "setup.h"
#include "util.h"

#define ARRAY_MAX 1000 /* tasks per job array: Slurm's default MaxArraySize is 1001 */

static int kept_argc;
static char **kept_argv;

void farm_keep_argv(int argc, char **argv)
{
    kept_argc = argc;
    kept_argv = argv;
}

/* ---- processes (no shell) ---- */

static sigset_t farm_sigs, farm_old_mask;

/* Runs argv with stdin /dev/null. Its stdout (and stderr too with merge) into *out,
 * malloc'd, NUL-terminated; without merge its stderr into *err likewise (err NULL: to
 * /dev/null). Returns its exit status, or -1 (it could not run, or a signal ended it). */
static int run_cmd(char *const argv[], char **out, char **err, int merge)
{
    int po[2], pe[2] = {-1, -1};
    if (pipe(po))
        return -1;
    if (!merge && err && pipe(pe)) {
        close(po[0]);
        close(po[1]);
        return -1;
    }
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        signal(SIGPIPE, SIG_DFL);
        sigprocmask(SIG_SETMASK, &farm_old_mask, NULL);
        int null = open("/dev/null", O_RDWR);
        dup2(null, 0);
        dup2(po[1], 1);
        dup2(merge ? po[1] : pe[1] >= 0 ? pe[1] : null, 2);
        close(po[0]);
        close(po[1]);
        if (pe[0] >= 0) {
            close(pe[0]);
            close(pe[1]);
        }
        execvp(argv[0], argv);
        fprintf(stderr, "cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    close(po[1]);
    if (pe[1] >= 0)
        close(pe[1]);
    /* Output and errors are read in turn; the commands run here (sbatch, squeue,
     * scancel, scontrol) write a few lines, far less than a pipe holds. */
    int fds[2] = {po[0], pe[0]};
    char **to[2] = {out, err};
    for (int i = 0; i < 2; i++) {
        if (fds[i] < 0)
            continue;
        size_t cap = 256, len = 0;
        char *buf = xmalloc(cap);
        ssize_t r;
        while ((r = read(fds[i], buf + len, cap - len - 1)) != 0) {
            if (r < 0) {
                if (errno == EINTR)
                    continue;
                break;
            }
            len += (size_t)r;
            if (cap - len < 2)
                buf = xrealloc(buf, cap *= 2);
        }
        buf[len] = '\0';
        close(fds[i]);
        if (to[i])
            *to[i] = buf;
        else
            free(buf);
    }
    int st;
    if (pid < 0)
        return -1;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR)
            return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The first non-empty line of s, malloc'd ("" when none). */
static char *first_line(const char *s)
{
    while (s && (*s == '\n' || *s == '\r' || *s == ' ' || *s == '\t'))
        s++;
    if (!s)
        return xstrdup("");
    size_t n = strcspn(s, "\r\n");
    char *l = xmalloc(n + 1);
    memcpy(l, s, n);
    l[n] = '\0';
    return l;
}

/* l's strings as an argv, NULL-terminated (the strings are l's). */
static char **argv_of(const args_list *l)
{
    char **v = xmalloc((size_t)(l->n + 1) * sizeof *v);
    memcpy(v, l->v, (size_t)l->n * sizeof *v);
    v[l->n] = NULL;
    return v;
}

/* ---- the progress folder ---- */

typedef struct {
    int done, more, frames, retried, failed;
} farm_counts;

static int has_prefix(const char *s, const char *p) { return !strncmp(s, p, strlen(p)); }

static void count_progress(const char *progress, farm_counts *c)
{
    memset(c, 0, sizeof *c);
    DIR *d = opendir(progress);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        const char *n = e->d_name;
        if (strstr(n, ".tmp")) /* a file being written (write_file_atomic) */
            continue;
        c->done += has_prefix(n, "done_");
        c->more += has_prefix(n, "more_");
        c->frames += has_prefix(n, "frame_");
        c->retried += has_prefix(n, "retried_");
        c->failed += has_prefix(n, "failed_");
    }
    if (d)
        closedir(d);
}

/* The first line of the first failed_* file (by name), or NULL when there is none. */
static char *first_failure(const char *progress)
{
    DIR *d = opendir(progress);
    struct dirent *e;
    char *first = NULL;
    while (d && (e = readdir(d)))
        if (has_prefix(e->d_name, "failed_") && !strstr(e->d_name, ".tmp") && (!first || strcmp(e->d_name, first) < 0)) {
            free(first);
            first = xstrdup(e->d_name);
        }
    if (d)
        closedir(d);
    if (!first)
        return NULL;
    char *path = xprintf("%s/%s", progress, first);
    char *s = read_file(path, NULL);
    char *l = xstrdup("");
    if (s) {
        size_t n = strcspn(s, "\r\n");
        free(l);
        l = xmalloc(n + 1);
        memcpy(l, s, n);
        l[n] = '\0';
    }
    free(s);
    free(path);
    free(first);
    return l;
}

static int touch(const char *path)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0)
        return -1;
    return close(fd);
}

static int write_text(const char *path, const char *text) { return write_file_atomic(path, text, strlen(text)); }

/* ---- submitting ---- */

typedef struct {
    plan *p;
    char *work, *farm, *progress, *script;
    args_list opts;  /* FARM_OPTS, its words */
    args_list jobs;  /* every job id submitted */
} farm_ctx;

static char *shell_quote(const char *s)
{
    size_t n = strlen(s), len = 0;
    char *q = xmalloc(4 * n + 3);
    q[len++] = '\'';
    for (const char *c = s; *c; c++) {
        if (*c == '\'') {
            memcpy(q + len, "'\\''", 4);
            len += 4;
        } else {
            q[len++] = *c;
        }
    }
    q[len++] = '\'';
    q[len] = '\0';
    return q;
}

static void cancel_all(farm_ctx *c)
{
    if (!c->jobs.n)
        return;
    args_list a = {0};
    args_push(&a, "scancel");
    for (int i = 0; i < c->jobs.n; i++)
        args_push(&a, c->jobs.v[i]);
    char **v = argv_of(&a);
    run_cmd(v, NULL, NULL, 0);
    free(v);
    list_free(&a);
}

static char *jobs_joined(const farm_ctx *c, char sep)
{
    size_t len = 0;
    for (int i = 0; i < c->jobs.n; i++)
        len += strlen(c->jobs.v[i]) + 1;
    char *s = xmalloc(len + 1);
    s[0] = '\0';
    for (int i = 0, at = 0; i < c->jobs.n; i++) {
        if (i)
            s[at++] = sep;
        strcpy(s + at, c->jobs.v[i]);
        at += (int)strlen(c->jobs.v[i]);
    }
    return s;
}

static int interrupted(void)
{
    sigset_t pend;
    if (sigpending(&pend))
        return 0;
    for (int s = 1; s < NSIG; s++)
        if (sigismember(&farm_sigs, s) && sigismember(&pend, s)) {
            struct timespec zero = {0, 0};
            sigtimedwait(&farm_sigs, NULL, &zero);
            return s;
        }
    return 0;
}

/* Sleeps secs, or less when a signal of farm_sigs comes: returns it, or 0. */
static int sleep_or_signal(double secs)
{
    struct timespec ts = {(time_t)secs, (long)((secs - (double)(time_t)secs) * 1e9)};
    int sig = sigtimedwait(&farm_sigs, NULL, &ts);
    return sig > 0 ? sig : 0;
}

/* LIST's n lines as job arrays of ARRAY_MAX tasks at most, with extra sbatch options; their
 * ids joined by ':' in *ids (for --dependency). 0, or 2 when sbatch refused (said, and
 * every job so far cancelled), or 130 when a signal came. */
static int arrays(farm_ctx *c, const char *name, const char *list, int n, const args_list *extra, char **ids)
{
    size_t cap = 64, len = 0;
    char *all = xmalloc(cap);
    all[0] = '\0';
    for (int first = 0; first < n; first += ARRAY_MAX) {
        int count = n - first < ARRAY_MAX ? n - first : ARRAY_MAX;
        args_list a = {0};
        char *s;
        args_push(&a, "sbatch");
        args_push(&a, "--parsable");
        args_push(&a, s = xprintf("--job-name=%s", name));
        free(s);
        args_push(&a, s = xprintf("--array=0-%d", count - 1));
        free(s);
        args_push(&a, "--requeue");
        args_push(&a, "--export=ALL");
        args_push(&a, s = xprintf("--output=%s/logs/%s_%%A_%%a.out", c->farm, name));
        free(s);
        args_push(&a, s = xprintf("--chdir=%s", c->work));
        free(s);
        for (int i = 0; i < c->opts.n; i++)
            args_push(&a, c->opts.v[i]);
        for (int i = 0; extra && i < extra->n; i++)
            args_push(&a, extra->v[i]);
        args_push(&a, c->script);
        args_push(&a, list);
        args_push(&a, s = xprintf("%d", first));
        free(s);
        char **v = argv_of(&a), *out = NULL, *err = NULL;
        int rc = run_cmd(v, &out, &err, 0);
        free(v);
        list_free(&a);
        char *id = first_line(out);
        id[strcspn(id, "; \t")] = '\0';
        if (rc != 0 || !*id) {
            char *why = first_line(err);
            fflush(stdout);
            fprintf(stderr, "render: sbatch refused the %s jobs: %s\n", name,
                    *why ? why : rc < 0 ? "it could not run" : "it printed no job id");
            free(why);
            free(id);
            free(out);
            free(err);
            free(all);
            cancel_all(c);
            return 2;
        }
        args_push(&c->jobs, id);
        char *jl = xprintf("%s/jobs.txt", c->farm);
        FILE *f = fopen(jl, "a");
        if (f) {
            fprintf(f, "%s\n", id);
            fclose(f);
        }
        free(jl);
        size_t l = strlen(id);
        if (len + l + 2 > cap)
            all = xrealloc(all, cap = 2 * (len + l + 2));
        if (len)
            all[len++] = ':';
        memcpy(all + len, id, l + 1);
        len += l;
        free(id);
        free(out);
        free(err);
        if (interrupted()) {
            free(all);
            return 130;
        }
    }
    *ids = all;
    return 0;
}

/* ---- waiting ---- */

/* The jobs not ended yet (squeue lists a job while it is pending, running or requeued; an
 * ended one is left out by the state filter, one Slurm has forgotten is an invalid id), or
 * -1 when squeue has failed for a minute (*why: its message). */
static int queued(farm_ctx *c, int *unreachable, char **why)
{
    char *ids = jobs_joined(c, ',');
    char *const argv[] = {"squeue", "-h", "-j", ids, "-t", "PD,R,CG,CF,S,RQ,RF,RH,RS,SO", "-o", "%i", NULL};
    char *out = NULL;
    int rc = run_cmd(argv, &out, NULL, 1), n = 0;
    free(ids);
    if (rc == 0) {
        *unreachable = 0;
        for (char *s = out, *e; s && *s; s = e) {
            e = s + strcspn(s, "\n");
            int blank = 1;
            for (char *x = s; x < e; x++)
                blank &= *x == ' ' || *x == '\t' || *x == '\r';
            n += !blank;
            if (*e)
                e++;
        }
    } else if (out && strstr(out, "Invalid job id")) {
        n = 0;
    } else if (++*unreachable >= 60) {
        *why = first_line(out);
        n = -1;
    } else {
        n = 1;
    }
    free(out);
    return n;
}

static char *list_text(const plan *p, int water, int frames, int *count)
{
    size_t cap = 256, len = 0;
    char *s = xmalloc(cap);
    s[0] = '\0';
    *count = 0;
    for (int f = 0; f < p->nframes; f++) {
        const plan_frame *fr = &p->frame[f];
        for (int k = 0; k <= fr->npass; k++) {
            char *line;
            if (k == fr->npass) {
                if (!frames)
                    continue;
                line = xprintf("frame %s\n", fr->rel);
            } else {
                const plan_pass *ps = &fr->pass[k];
                if (frames || !ps->why || !ps->if_scene != !water)
                    continue;
                line = xprintf("%s %s %s\n", water ? "water" : "pass", fr->rel, ps->name);
            }
            size_t l = strlen(line);
            if (len + l + 1 > cap)
                s = xrealloc(s, cap = 2 * (len + l + 1));
            memcpy(s + len, line, l + 1);
            len += l;
            free(line);
            ++*count;
        }
    }
    return s;
}

/* sbatch's options for an array that runs after the jobs AFTER (colon-separated ids, or
 * NULL: none); with kill, a failed one cancels it instead of leaving it pending. */
static void after_jobs(args_list *extra, const char *after, int kill)
{
    if (after)
        list_pushf(extra, "--dependency=afterok:%s", after);
    if (kill)
        args_push(extra, "--kill-on-invalid-dep=yes");
}

static int farm_write(farm_ctx *c, int *np, int *nw, int *nf)
{
    char *logs = xprintf("%s/logs", c->farm);
    files_remove_tree(c->farm);
    int bad = mkdir_p(logs);
    free(logs);
    if (bad)
        return fprintf(stderr, "render: cannot create '%s/logs': %s\n", c->farm, strerror(errno)), -1;
    /* argv: the arguments, each NUL-terminated */
    size_t len = 0;
    for (int i = 1; i < kept_argc; i++)
        len += strlen(kept_argv[i]) + 1;
    char *av = xmalloc(len + 1), *at = av;
    for (int i = 1; i < kept_argc; i++) {
        size_t l = strlen(kept_argv[i]) + 1;
        memcpy(at, kept_argv[i], l);
        at += l;
    }
    char *cwd = getcwd(NULL, 0), *exe = exe_path();
    char *files[6] = {xprintf("%s/argv", c->farm), xprintf("%s/cwd", c->farm), xprintf("%s/passes.txt", c->farm),
                      xprintf("%s/water.txt", c->farm), xprintf("%s/frames.txt", c->farm),
                      xprintf("%s/jobs.txt", c->farm)};
    char *texts[6] = {NULL, NULL, list_text(c->p, 0, 0, np), list_text(c->p, 1, 0, nw), list_text(c->p, 0, 1, nf),
                      xstrdup("")};
    int rc = 0;
    if (!cwd || !exe) {
        fprintf(stderr, "render: cannot tell %s\n", !cwd ? "the current folder" : "where iris itself is");
        rc = -1;
    } else if (write_file_atomic(files[0], av, len) || write_text(files[1], cwd)) {
        rc = -1;
    }
    for (int i = 2; i < 6 && !rc; i++)
        if (write_text(files[i], texts[i]))
            rc = -1;
    if (!rc) {
        char *qe = shell_quote(exe), *qf = shell_quote(c->farm);
        char *sh = xprintf("#!/bin/sh\n# iris's Slurm task (driver/farm.c): one step of the render in %s\nexec %s --task %s "
                           "\"$@\"\n",
                           c->work, qe, qf);
        if (write_text(c->script, sh) || chmod(c->script, 0755))
            rc = -1;
        free(sh);
        free(qe);
        free(qf);
    }
    if (rc && cwd && exe)
        fprintf(stderr, "render: cannot write the farm's files in '%s': %s\n", c->farm, strerror(errno));
    for (int i = 0; i < 6; i++) {
        free(files[i]);
        free(texts[i]);
    }
    free(av);
    free(cwd);
    free(exe);
    return rc;
}

static void print_interrupted(void)
{
    fflush(stdout);
    fprintf(stderr, "render: interrupted; the farm's jobs are cancelled, finished passes are kept, run again to resume\n");
}

static int submit_and_wait(farm_ctx *c)
{
    plan *p = c->p;
    int np, nw, nf, rc;
    if (farm_write(c, &np, &nw, &nf))
        return 2;
    double t0 = now_s();
    char *after = NULL, *ids = NULL;
    if (np > 0 && (rc = arrays(c, "iris-pass", "passes.txt", np, NULL, &after)))
        goto stopped;
    if (nw > 0) {
        args_list extra = {0};
        after_jobs(&extra, after, after != NULL);
        rc = arrays(c, "iris-water", "water.txt", nw, &extra, &ids);
        list_free(&extra);
        if (rc)
            goto stopped;
        char *both = after ? xprintf("%s:%s", after, ids) : xstrdup(ids);
        free(after);
        free(ids);
        after = both;
        ids = NULL;
    }
    {
        args_list extra = {0};
        after_jobs(&extra, after, 1);
        rc = arrays(c, "iris-frame", "frames.txt", nf, &extra, &ids);
        list_free(&extra);
        if (rc)
            goto stopped;
        free(ids);
        ids = NULL;
    }
    free(after);
    after = NULL;
    char *joined = jobs_joined(c, ',');
    printf("render: submitted to Slurm: jobs %s (%d + %d passes, %d frames); logs in %s/logs\n", joined, np, nw, nf,
           c->farm);
    fflush(stdout);
    free(joined);

    int unreachable = 0, last[3] = {-1, -1, -1};
    farm_counts k;
    for (;;) {
        char *why = NULL;
        int n = queued(c, &unreachable, &why);
        if (n < 0) {
            cancel_all(c);
            fflush(stdout);
            fprintf(stderr, "render: squeue failed for a minute: %s\n", why);
            free(why);
            return 2;
        }
        count_progress(c->progress, &k);
        if (k.done != last[0] || k.frames != last[1] || k.retried != last[2]) {
            double e = now_s() - t0;
            int todo = p->todo + k.more;
            double eta = k.done > 0 ? e / k.done * (todo - k.done) : 0;
            char again[64] = "";
            if (k.retried)
                snprintf(again, sizeof again, "  (%d tasks failed once, requeued)", k.retried);
            printf("farm: passes %d of %d, frames %d of %d  elapsed %.1f s  ETA %.1f s%s\n", k.done, todo, k.frames,
                   nf, e, eta, again);
            fflush(stdout);
            last[0] = k.done, last[1] = k.frames, last[2] = k.retried;
        }
        if (n == 0)
            break;
        if (sleep_or_signal(1)) {
            rc = 130;
            goto stopped;
        }
    }
    /* Failures stay in progress/failed_* (a retried task that succeeded removed its own).
     * A shared filesystem may show a node's last files some seconds late (NFS attribute
     * caches). */
    for (int i = 0; i < 30; i++) {
        char *msg = first_failure(c->progress);
        if (msg) {
            char *why = *msg ? xstrdup(msg) : xprintf("the farm's jobs failed (see %s/logs)", c->farm);
            run_set_failure(why); /* the render's last line, after POV-Ray's warnings */
            free(why);
            free(msg);
            return 1;
        }
        count_progress(c->progress, &k);
        if (k.frames >= nf)
            break;
        if (sleep_or_signal(1)) {
            print_interrupted();
            return 130;
        }
    }
    if (k.frames < nf) {
        char *msg = xprintf("the farm's jobs ended with %d of %d frames done and no task's message (see %s/logs)",
                            k.frames, nf, c->farm);
        char *f = xprintf("%s/failed_farm", c->progress), *line = xprintf("%s\n", msg);
        write_text(f, line);
        run_set_failure(msg);
        free(f);
        free(line);
        free(msg);
        return 1;
    }
    return 0;
stopped:
    free(after);
    free(ids);
    if (rc == 130) {
        cancel_all(c);
        print_interrupted();
    }
    return rc;
}

int farm_run(plan *p)
{
    farm_ctx c = {0};
    c.p = p;
    c.work = realpath(p->work, NULL);
    if (!c.work)
        c.work = xstrdup(p->work);
    c.farm = xprintf("%s/farm", c.work);
    c.progress = xprintf("%s/progress", c.work);
    c.script = xprintf("%s/task.sh", c.farm);
    char *words = xstrdup(p->farm_opts ? p->farm_opts : ""), *save = NULL;
    for (char *w = strtok_r(words, " \t\n", &save); w; w = strtok_r(NULL, " \t\n", &save))
        args_push(&c.opts, w);
    free(words);
    sigemptyset(&farm_sigs);
    sigaddset(&farm_sigs, SIGINT);
    sigaddset(&farm_sigs, SIGTERM);
    sigaddset(&farm_sigs, SIGHUP);
    sigprocmask(SIG_BLOCK, &farm_sigs, &farm_old_mask);
    int rc = submit_and_wait(&c);
    sigprocmask(SIG_SETMASK, &farm_old_mask, NULL);
    list_free(&c.opts);
    list_free(&c.jobs);
    free(c.work);
    free(c.farm);
    free(c.progress);
    free(c.script);
    return rc;
}

/* ---- a task, on a node ---- */

static const char *env_or(const char *name, const char *def)
{
    const char *v = getenv(name);
    return v && *v ? v : def;
}

/* The step of line LINE ("pass FRAME PASS", "water FRAME PASS", "frame FRAME"), run in
 * this process: the plan rebuilt from the saved command line. Writes its label to
 * status_fd as soon as it is known, and its failure's message after it. */
static int task_step(const char *farm, char *line, int status_fd)
{
    char *cwd = xprintf("%s/cwd", farm), *avf = xprintf("%s/argv", farm);
    size_t cwd_n = 0, av_n = 0;
    char *dir = read_file(cwd, &cwd_n), *av = read_file(avf, &av_n);
    if (!dir || !av) {
        fprintf(stderr, "render: cannot read the farm's %s\n", !dir ? cwd : avf);
        return 2;
    }
    if (chdir(dir)) {
        fprintf(stderr, "render: cannot go to the render's folder '%s' on this node: %s\n", dir, strerror(errno));
        return 2;
    }
    int argc = 1;
    for (size_t i = 0; i < av_n; i++)
        argc += av[i] == '\0';
    char **argv = xmalloc((size_t)(argc + 1) * sizeof *argv);
    argv[0] = "iris";
    for (size_t i = 0, n = 1; n < (size_t)argc; n++) {
        argv[n] = av + i;
        i += strlen(av + i) + 1;
    }
    argv[argc] = NULL;
    args a;
    args_init(&a);
    char err[2048];
    if (args_povray_ini(&a, err, sizeof err) || args_parse(&a, argc, argv, err, sizeof err)) {
        fprintf(stderr, "render: %s\n", err);
        return 2;
    }
    plan p;
    setup_plan(&p, &a, 0);
    char *work = realpath(p.work, NULL), *mine = work ? xprintf("%s/farm", work) : NULL, *farm_real = realpath(farm, NULL);
    if (!mine || !farm_real || strcmp(mine, farm_real)) {
        fprintf(stderr, "render: this task's plan renders in '%s', not in the farm's band folder '%s'\n", p.work, farm);
        return 2;
    }
    long cpus = strtol(env_or("SLURM_CPUS_PER_TASK", "1"), NULL, 10);
    p.jobs = cpus > 0 && cpus < 100000 ? (int)cpus : 1;

    char *save = NULL, *kind = strtok_r(line, " ", &save), *rel = strtok_r(NULL, " ", &save),
         *name = strtok_r(NULL, " ", &save);
    int f = -1, k = -1;
    for (int i = 0; rel && i < p.nframes; i++)
        if (!strcmp(p.frame[i].rel, rel))
            f = i;
    int is_frame = kind && !strcmp(kind, "frame"), is_water = kind && !strcmp(kind, "water");
    if (f < 0 || (!is_frame && (!name || (!is_water && strcmp(kind, "pass"))))) {
        fprintf(stderr, "render: farm task '%s %s': no such step in the plan\n", kind ? kind : "", rel ? rel : "");
        return 2;
    }
    plan_frame *fr = &p.frame[f];
    if (!is_frame)
        for (int i = 0; i < fr->npass; i++)
            if (!strcmp(fr->pass[i].name, name))
                k = i;
    if (!is_frame && k < 0) {
        if (is_water) { /* the frame's scene pass recorded no water (or what else): nothing to render */
            printf("%s is not needed: the scene pass of %s found nothing it is for (%s)\n", name, fr->rel,
                   PLAN_CONDITIONS);
            return 0;
        }
        fprintf(stderr, "render: farm task: frame '%s' has no pass %s in the plan\n", rel, name);
        return 2;
    }
    if (!is_frame && fr->pass[k].if_scene) { /* its scene pass has said nothing: no water */
        printf("%s is not needed: it %s, and the scene pass of %s has not recorded it\n", name,
               plan_condition(fr->pass[k].if_scene), fr->rel);
        return 0;
    }
    char *label = is_frame ? (fr->number >= 0 ? xprintf("composite_frame_%04d", fr->number) : xstrdup("composite_still"))
                           : xstrdup(fr->pass[k].label);
    char *msg = xprintf("%s\n", label);
    if (write(status_fd, msg, strlen(msg)) < 0) { /* the watcher names the failure otherwise */ }
    free(msg);
    char *progress = xprintf("%s/progress", p.work), *old = xprintf("%s/failed_%s", progress, label);
    unlink(old); /* a retried task's message of its first attempt */
    int rc;
    if (is_frame) {
        rc = run_one_frame(&p, f);
    } else {
        if (is_water) {
            char *more = xprintf("%s/more_%s", progress, label);
            touch(more);
            free(more);
        }
        p.todo = 1; /* its progress line: "pass 1 of 1" */
        rc = run_one_pass(&p, f, k);
    }
    const char *why = run_failure();
    if (rc && rc != 130 && why) {
        msg = xprintf("%s\n", why);
        if (write(status_fd, msg, strlen(msg)) < 0) { /* nothing more to do */ }
        free(msg);
    }
    fflush(stdout);
    free(old);
    free(progress);
    free(label);
    return rc;
}

int farm_task_main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: iris --task FARM_DIR LIST FIRST   (a Slurm array task of FARM=slurm)\n");
        return 2;
    }
    const char *farm = argv[0], *job = env_or("SLURM_ARRAY_JOB_ID", env_or("SLURM_JOB_ID", "0")),
               *task = env_or("SLURM_ARRAY_TASK_ID", "0");
    long index = strtol(argv[2], NULL, 10) + strtol(task, NULL, 10);
    char *listf = xprintf("%s/%s", farm, argv[1]);
    char *list = read_file(listf, NULL), *line = NULL;
    for (char *s = list, *e; s && *s; s = e) {
        e = s + strcspn(s, "\n");
        if (*e)
            *e++ = '\0';
        if (index-- == 0) {
            line = xstrdup(s);
            break;
        }
    }
    free(list);
    if (!line || !*line) {
        fprintf(stderr, "farm_task: no task %ld in %s\n", strtol(argv[2], NULL, 10) + strtol(task, NULL, 10), listf);
        return 2;
    }
    free(listf);
    char *progress = path_dir(farm);
    char *pdir = xprintf("%s/progress", progress);
    free(progress);
    char *fallback = xprintf("%s/failed_task_%s_%s", pdir, job, task);
    unlink(fallback);

    /* The step runs in a child; this process watches it, whatever way it ends: a failure
     * leaves its message in progress/failed_LABEL, and a first failure is requeued. */
    int errp[2], stp[2];
    if (pipe(errp) || pipe(stp)) {
        fprintf(stderr, "farm_task: cannot make a pipe: %s\n", strerror(errno));
        return 2;
    }
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        fprintf(stderr, "farm_task: cannot fork: %s\n", strerror(errno));
        return 2;
    }
    if (pid == 0) {
        close(errp[0]);
        close(stp[0]);
        dup2(errp[1], 2);
        close(errp[1]);
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        char *l = xstrdup(line);
        exit(task_step(farm, l, stp[1]));
    }
    close(errp[1]);
    close(stp[1]);
    /* Its errors pass through; the last "render: " line is what a failure says. */
    char buf[4096], cur[1024] = "", said[1024] = "";
    size_t cl = 0;
    ssize_t r;
    while ((r = read(errp[0], buf, sizeof buf)) != 0) {
        if (r < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        if (write(2, buf, (size_t)r) < 0) { /* its log is gone: keep reading */ }
        for (ssize_t i = 0; i < r; i++) {
            if (buf[i] == '\n') {
                cur[cl] = '\0';
                if (!strncmp(cur, "render: ", 8))
                    snprintf(said, sizeof said, "%s", cur + 8);
                cl = 0;
            } else if (cl + 1 < sizeof cur) {
                cur[cl++] = buf[i];
            }
        }
    }
    close(errp[0]);
    char status[8192];
    size_t sl = 0;
    while (sl + 1 < sizeof status && (r = read(stp[0], status + sl, sizeof status - 1 - sl)) != 0) {
        if (r < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        sl += (size_t)r;
    }
    status[sl] = '\0';
    close(stp[0]);
    int st = 0;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    int rc = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    if (rc == 0)
        return 0;
    if (rc == 130 || WIFSIGNALED(st)) /* stopped (scancel, preemption): Slurm decides */
        return rc;
    /* status: "LABEL\n[MESSAGE\n]" */
    char *nl = strchr(status, '\n'), *label = NULL, *why = NULL;
    if (nl) {
        *nl = '\0';
        label = status;
        why = nl + 1;
        why[strcspn(why, "\n")] = '\0';
    }
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    char *msg = why && *why ? xprintf("%s\n", why)
                : *said     ? xprintf("%s\n", said)
                            : xprintf("a farm task (%s) failed with exit %d on %s; see its log in %s/logs\n", line, rc,
                                      host, farm);
    char *ff = label && *label ? xprintf("%s/failed_%s", pdir, label) : xstrdup(fallback);
    if (write_text(ff, msg))
        fprintf(stderr, "farm_task: cannot write '%s': %s\n", ff, strerror(errno));
    free(ff);
    free(msg);
    /* Slurm ends a requeued task at once and ignores how it exits; it runs it again after
     * the cluster's credential lifetime (cred_expire, 2 minutes by default). */
    if (!strcmp(env_or("SLURM_RESTART_COUNT", "0"), "0")) {
        fprintf(stderr, "farm_task: failed (exit %d); requeued for a second attempt\n", rc);
        char *rf = xprintf("%s/retried_%s_%s", pdir, job, task), *rl = xprintf("%s\n", line),
             *id = xprintf("%s_%s", job, task);
        write_text(rf, rl);
        char *const sc[] = {"scontrol", "requeue", id, NULL};
        int req = run_cmd(sc, NULL, NULL, 0);
        free(rf);
        free(rl);
        free(id);
        if (req == 0)
            return 0;
    }
    return rc;
}
