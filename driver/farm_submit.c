/* farm_submit.c — a plan submitted to a Slurm cluster and waited for (farm.h's farm_run;
 * the tasks themselves: farm_task.c). Prefix submit_ (farm_run and farm_keep_argv: farm.h).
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
 * iris-frame after both), then waits with squeue, printing progress from the progress
 * folder: done_LABEL (run.c), frame_NNNN (run.c), more_LABEL (a water pass its scene pass
 * asked for), retried_JOB_TASK and failed_LABEL (farm_task.c). The render fails with the
 * first failed_* file's message. */
#define _GNU_SOURCE
#include "../common/files.h"
#include "farm.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "args.h"
#include "farm_cmd.h"
#include "run.h"
#include "util.h"

#define ARRAY_MAX 1000 /* tasks per job array: Slurm's default MaxArraySize is 1001 */

static int kept_argc;
static char **kept_argv;

void farm_keep_argv(int argc, char **argv)
{
    kept_argc = argc;
    kept_argv = argv;
}

typedef struct {
    plan *p;
    char *work, *farm, *progress, *script;
    args_list opts;            /* FARM_OPTS, its words */
    args_list jobs;            /* every job id submitted */
    sigset_t sigs, old_mask;   /* the signals that stop the farm (blocked), the mask before */
    double t0;                 /* when the submitting began */
} submit_ctx;

/* One sbatch call's job arrays: LIST's N lines, ARRAY_MAX tasks an array at most. */
typedef struct {
    const char *name, *list; /* the job's name (iris-pass...), its list in the farm folder */
    int n;
    const char *after;       /* colon-separated job ids it waits for (afterok), or NULL */
    int kill;                /* --kill-on-invalid-dep: a failed one cancels it, not left pending */
} submit_spec;

/* ---- text ---- */

/* The first line of s, malloc'd. */
static char *submit_line(const char *s)
{
    char *l = xstrdup(s);
    l[strcspn(l, "\r\n")] = '\0';
    return l;
}

/* The first non-empty line of s, malloc'd ("" when none). */
static char *submit_first_line(const char *s)
{
    while (s && (*s == '\n' || *s == '\r' || *s == ' ' || *s == '\t'))
        s++;
    return submit_line(s ? s : "");
}

/* How many lines of s hold more than blanks. */
static int submit_lines(const char *s)
{
    int n = 0;
    for (const char *e; s && *s; s = e) {
        e = s + strcspn(s, "\n");
        int blank = 1;
        for (const char *x = s; x < e; x++)
            blank &= *x == ' ' || *x == '\t' || *x == '\r';
        n += !blank;
        if (*e)
            e++;
    }
    return n;
}

/* s in single quotes for sh. */
static char *submit_quote(const char *s)
{
    buf q = {0};
    buf_str(&q, "'");
    for (; *s; s++)
        if (*s == '\'')
            buf_str(&q, "'\\''");
        else
            buf_add(&q, s, 1);
    buf_str(&q, "'");
    return xbuf_take(&q);
}

/* The job ids submitted, joined by commas. */
static char *submit_jobs_joined(const submit_ctx *c)
{
    buf s = {0};
    for (int i = 0; i < c->jobs.n; i++)
        buf_printf(&s, "%s%s", i ? "," : "", c->jobs.v[i]);
    return xbuf_take(&s);
}

/* ---- the progress folder ---- */

typedef struct {
    int done, more, frames, retried, failed;
} submit_counts;

static int submit_has_prefix(const char *s, const char *p) { return !strncmp(s, p, strlen(p)); }

static void submit_count(const char *progress, submit_counts *c)
{
    memset(c, 0, sizeof *c);
    DIR *d = opendir(progress);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        const char *n = e->d_name;
        if (strstr(n, ".tmp")) /* a file being written (write_file_atomic) */
            continue;
        c->done += submit_has_prefix(n, "done_");
        c->more += submit_has_prefix(n, "more_");
        c->frames += submit_has_prefix(n, "frame_");
        c->retried += submit_has_prefix(n, "retried_");
        c->failed += submit_has_prefix(n, "failed_");
    }
    if (d)
        closedir(d);
}

/* The name of the first failed_* file (by name), malloc'd, or NULL when there is none. */
static char *submit_first_failed(const char *progress)
{
    DIR *d = opendir(progress);
    struct dirent *e;
    char *first = NULL;
    while (d && (e = readdir(d)))
        if (submit_has_prefix(e->d_name, "failed_") && !strstr(e->d_name, ".tmp") && (!first || strcmp(e->d_name, first) < 0)) {
            free(first);
            first = xstrdup(e->d_name);
        }
    if (d)
        closedir(d);
    return first;
}

/* The first line of the first failed_* file ("" when it cannot be read), or NULL when there
 * is none. */
static char *submit_first_failure(const char *progress)
{
    char *name = submit_first_failed(progress);
    if (!name)
        return NULL;
    char *path = xprintf("%s/%s", progress, name), *s = read_file(path, NULL);
    char *l = submit_line(s ? s : "");
    free(s);
    free(path);
    free(name);
    return l;
}

/* ---- signals and cancelling ---- */

/* A signal of c->sigs pending: taken, and returned (0: none). */
static int submit_interrupted(const submit_ctx *c)
{
    sigset_t pend;
    if (sigpending(&pend))
        return 0;
    for (int s = 1; s < NSIG; s++)
        if (sigismember(&c->sigs, s) && sigismember(&pend, s)) {
            struct timespec zero = {0, 0};
            sigtimedwait(&c->sigs, NULL, &zero);
            return s;
        }
    return 0;
}

/* Sleeps secs, or less when a signal of c->sigs comes: returns it, or 0. */
static int submit_sleep(const submit_ctx *c, double secs)
{
    struct timespec ts = {(time_t)secs, (long)((secs - (double)(time_t)secs) * 1e9)};
    int sig = sigtimedwait(&c->sigs, NULL, &ts);
    return sig > 0 ? sig : 0;
}

static void submit_cancel_all(submit_ctx *c)
{
    if (!c->jobs.n)
        return;
    args_list a = {0};
    args_push(&a, "scancel");
    for (int i = 0; i < c->jobs.n; i++)
        args_push(&a, c->jobs.v[i]);
    char **v = list_argv(&a);
    farm_cmd(v, NULL, NULL, 0, &c->old_mask);
    free(v);
    list_free(&a);
}

static void submit_say_interrupted(void)
{
    fflush(stdout);
    fprintf(stderr, "render: interrupted; the farm's jobs are cancelled, finished passes are kept, run again to resume\n");
}

/* Interrupted: every job cancelled, and said. */
static void submit_stop(submit_ctx *c)
{
    submit_cancel_all(c);
    submit_say_interrupted();
}

/* ---- the farm folder ---- */

/* The list of the stale passes (water: those that wait for their scene pass), or with frames
 * of the frames; *count its lines. */
static char *submit_list(const plan *p, int water, int frames, int *count)
{
    buf s = {0};
    *count = 0;
    for (int f = 0; f < p->nframes; f++) {
        const plan_frame *fr = &p->frame[f];
        if (frames) {
            buf_printf(&s, "frame %s\n", fr->rel);
            ++*count;
            continue;
        }
        for (int k = 0; k < fr->npass; k++) {
            const plan_pass *ps = &fr->pass[k];
            if (!ps->why || !ps->if_scene != !water)
                continue;
            buf_printf(&s, "%s %s %s\n", water ? "water" : "pass", fr->rel, ps->name);
            ++*count;
        }
    }
    return xbuf_take(&s);
}

/* FARM_DIR/NAME, n bytes of text: 0 or -1 (errno). */
static int submit_put(const submit_ctx *c, const char *name, const char *text, size_t n)
{
    char *path = xprintf("%s/%s", c->farm, name);
    int rc = write_file_atomic(path, text, n);
    free(path);
    return rc;
}

/* argv, cwd and the lists (their lines in *np, *nw, *nf): 0 or -1 (errno). */
static int submit_write_files(const submit_ctx *c, const char *cwd, int *np, int *nw, int *nf)
{
    static const char *const names[4] = {"passes.txt", "water.txt", "frames.txt", "jobs.txt"};
    char *texts[4] = {submit_list(c->p, 0, 0, np), submit_list(c->p, 1, 0, nw), submit_list(c->p, 0, 1, nf),
                      xstrdup("")};
    buf av = {0}; /* argv: the arguments, each NUL-terminated */
    for (int i = 1; i < kept_argc; i++)
        buf_add(&av, kept_argv[i], strlen(kept_argv[i]) + 1);
    size_t avn = av.n;
    char *avs = xbuf_take(&av);
    int rc = submit_put(c, "argv", avs, avn) || submit_put(c, "cwd", cwd, strlen(cwd)) ? -1 : 0;
    for (int i = 0; i < 4 && !rc; i++)
        rc = submit_put(c, names[i], texts[i], strlen(texts[i]));
    for (int i = 0; i < 4; i++)
        free(texts[i]);
    free(avs);
    return rc;
}

/* task.sh, which runs exe --task on the farm folder: 0 or -1 (errno). */
static int submit_write_script(const submit_ctx *c, const char *exe)
{
    char *qe = submit_quote(exe), *qf = submit_quote(c->farm);
    char *sh = xprintf("#!/bin/sh\n"
                       "# iris's Slurm task (driver/farm_task.c): one step of the render in %s\n"
                       "exec %s --task %s \"$@\"\n",
                       c->work, qe, qf);
    int rc = farm_write_text(c->script, sh) || chmod(c->script, 0755) ? -1 : 0;
    free(sh);
    free(qe);
    free(qf);
    return rc;
}

/* The farm folder made again with what the tasks read (the top of this file). 0, or -1
 * (said); *np, *nw, *nf: the lists' lines. */
static int submit_write(submit_ctx *c, int *np, int *nw, int *nf)
{
    char *logs = xprintf("%s/logs", c->farm);
    files_remove_tree(c->farm);
    int bad = mkdir_p(logs);
    free(logs);
    if (bad)
        return fprintf(stderr, "render: cannot create '%s/logs': %s\n", c->farm, strerror(errno)), -1;
    char *cwd = getcwd(NULL, 0), *exe = exe_path();
    int rc = 0;
    if (!cwd || !exe) {
        fprintf(stderr, "render: cannot tell %s\n", !cwd ? "the current folder" : "where iris itself is");
        rc = -1;
    } else if (submit_write_files(c, cwd, np, nw, nf) || submit_write_script(c, exe)) {
        fprintf(stderr, "render: cannot write the farm's files in '%s': %s\n", c->farm, strerror(errno));
        rc = -1;
    }
    free(cwd);
    free(exe);
    return rc;
}

/* ---- submitting ---- */

/* sbatch's command line for s's array of count tasks from line first. */
static void submit_sbatch_args(args_list *a, const submit_ctx *c, const submit_spec *s, int first, int count)
{
    args_push(a, "sbatch");
    args_push(a, "--parsable");
    list_pushf(a, "--job-name=%s", s->name);
    list_pushf(a, "--array=0-%d", count - 1);
    args_push(a, "--requeue");
    args_push(a, "--export=ALL");
    list_pushf(a, "--output=%s/logs/%s_%%A_%%a.out", c->farm, s->name);
    list_pushf(a, "--chdir=%s", c->work);
    for (int i = 0; i < c->opts.n; i++)
        args_push(a, c->opts.v[i]);
    if (s->after)
        list_pushf(a, "--dependency=afterok:%s", s->after);
    if (s->kill)
        args_push(a, "--kill-on-invalid-dep=yes");
    args_push(a, c->script);
    args_push(a, s->list);
    list_pushf(a, "%d", first);
}

/* A job id sbatch gave, kept for squeue and scancel and in jobs.txt. */
static void submit_record(submit_ctx *c, const char *id)
{
    args_push(&c->jobs, id);
    char *jl = xprintf("%s/jobs.txt", c->farm);
    FILE *f = fopen(jl, "a");
    if (f) {
        fprintf(f, "%s\n", id);
        fclose(f);
    }
    free(jl);
}

/* One job array: s's count lines from first. Its id, or NULL when sbatch refused (said, and
 * every job so far cancelled). */
static char *submit_array(submit_ctx *c, const submit_spec *s, int first, int count)
{
    args_list a = {0};
    submit_sbatch_args(&a, c, s, first, count);
    char **v = list_argv(&a), *out = NULL, *err = NULL;
    int rc = farm_cmd(v, &out, &err, 0, &c->old_mask);
    free(v);
    list_free(&a);
    char *id = submit_first_line(out);
    id[strcspn(id, "; \t")] = '\0'; /* --parsable: "ID[;CLUSTER]" */
    if (rc == 0 && *id) {
        submit_record(c, id);
    } else {
        char *why = submit_first_line(err);
        fflush(stdout);
        fprintf(stderr, "render: sbatch refused the %s jobs: %s\n", s->name,
                *why ? why : rc < 0 ? "it could not run" : "it printed no job id");
        free(why);
        free(id);
        id = NULL;
        submit_cancel_all(c);
    }
    free(out);
    free(err);
    return id;
}

/* s's lines as job arrays; their ids joined by ':' in *ids (for --dependency). 0, or 2 when
 * sbatch refused (said, and every job so far cancelled), or 130 when a signal came. */
static int submit_arrays(submit_ctx *c, const submit_spec *s, char **ids)
{
    buf all = {0};
    for (int first = 0; first < s->n; first += ARRAY_MAX) {
        char *id = submit_array(c, s, first, s->n - first < ARRAY_MAX ? s->n - first : ARRAY_MAX);
        if (!id) {
            free(all.s);
            return 2;
        }
        buf_printf(&all, "%s%s", all.n ? ":" : "", id);
        free(id);
        if (submit_interrupted(c)) {
            free(all.s);
            return 130;
        }
    }
    *ids = xbuf_take(&all);
    return 0;
}

/* The passes, the passes that wait for their scene pass after them, the frames after both;
 * then the line that says so. 0, 2 or 130 (as submit_arrays). */
static int submit_all(submit_ctx *c, int np, int nw, int nf)
{
    char *after = NULL, *ids = NULL;
    submit_spec pass = {"iris-pass", "passes.txt", np, NULL, 0};
    int rc = np > 0 ? submit_arrays(c, &pass, &after) : 0;
    submit_spec water = {"iris-water", "water.txt", nw, after, after != NULL};
    if (!rc && nw > 0 && !(rc = submit_arrays(c, &water, &ids))) {
        char *both = after ? xprintf("%s:%s", after, ids) : xstrdup(ids);
        free(after);
        free(ids);
        after = both;
        ids = NULL;
    }
    submit_spec frame = {"iris-frame", "frames.txt", nf, after, 1};
    if (!rc && !(rc = submit_arrays(c, &frame, &ids))) {
        char *joined = submit_jobs_joined(c);
        printf("render: submitted to Slurm: jobs %s (%d + %d passes, %d frames); logs in %s/logs\n", joined, np, nw,
               nf, c->farm);
        fflush(stdout);
        free(joined);
    }
    free(after);
    free(ids);
    return rc;
}

/* ---- waiting ---- */

/* The jobs not ended yet (squeue lists a job while it is pending, running or requeued; an
 * ended one is left out by the state filter, one Slurm has forgotten is an invalid id), or
 * -1 when squeue has failed for a minute (*why: its message). */
static int submit_queued(submit_ctx *c, int *unreachable, char **why)
{
    char *ids = submit_jobs_joined(c);
    char *const argv[] = {"squeue", "-h", "-j", ids, "-t", "PD,R,CG,CF,S,RQ,RF,RH,RS,SO", "-o", "%i", NULL};
    char *out = NULL;
    int rc = farm_cmd(argv, &out, NULL, 1, &c->old_mask), n;
    free(ids);
    if (rc == 0) {
        *unreachable = 0;
        n = submit_lines(out);
    } else if (out && strstr(out, "Invalid job id")) {
        n = 0;
    } else if (++*unreachable >= 60) {
        *why = submit_first_line(out);
        n = -1;
    } else {
        n = 1;
    }
    free(out);
    return n;
}

/* The progress line, when the counts have changed since last (done, frames, retried). */
static void submit_progress(const submit_ctx *c, int nf, int last[3])
{
    submit_counts k;
    submit_count(c->progress, &k);
    if (k.done == last[0] && k.frames == last[1] && k.retried == last[2])
        return;
    double e = now_s() - c->t0;
    int todo = c->p->todo + k.more;
    double eta = k.done > 0 ? e / k.done * (todo - k.done) : 0;
    char again[64] = "";
    if (k.retried)
        snprintf(again, sizeof again, "  (%d tasks failed once, requeued)", k.retried);
    printf("farm: passes %d of %d, frames %d of %d  elapsed %.1f s  ETA %.1f s%s\n", k.done, todo, k.frames, nf, e,
           eta, again);
    fflush(stdout);
    last[0] = k.done, last[1] = k.frames, last[2] = k.retried;
}

/* Waits until squeue lists no job of the farm's, printing progress. 0, 2 (squeue failed for
 * a minute: said, the jobs cancelled) or 130 (a signal: the jobs cancelled, said). */
static int submit_wait(submit_ctx *c, int nf)
{
    int unreachable = 0, last[3] = {-1, -1, -1};
    for (;;) {
        char *why = NULL;
        int n = submit_queued(c, &unreachable, &why);
        if (n < 0) {
            submit_cancel_all(c);
            fflush(stdout);
            fprintf(stderr, "render: squeue failed for a minute: %s\n", why);
            free(why);
            return 2;
        }
        submit_progress(c, nf, last);
        if (n == 0)
            return 0;
        if (submit_sleep(c, 1)) {
            submit_stop(c);
            return 130;
        }
    }
}

/* A task's failure, the first failed_* file's: the render's failure. 1, or 0 when none. */
static int submit_failed(const submit_ctx *c)
{
    char *msg = submit_first_failure(c->progress);
    if (!msg)
        return 0;
    char *why = *msg ? xstrdup(msg) : xprintf("the farm's jobs failed (see %s/logs)", c->farm);
    run_set_failure(why); /* the render's last line, after POV-Ray's warnings */
    free(why);
    free(msg);
    return 1;
}

/* The jobs have ended: 0 when every frame is done, 1 when a task failed or frames are
 * missing (the render's failure set), 130 on a signal (said). */
static int submit_outcome(const submit_ctx *c, int nf)
{
    /* Failures stay in progress/failed_* (a retried task that succeeded removed its own).
     * A shared filesystem may show a node's last files some seconds late (NFS attribute
     * caches). */
    submit_counts k = {0};
    for (int i = 0; i < 30; i++) {
        if (submit_failed(c))
            return 1;
        submit_count(c->progress, &k);
        if (k.frames >= nf)
            return 0;
        if (submit_sleep(c, 1)) {
            submit_say_interrupted();
            return 130;
        }
    }
    char *msg = xprintf("the farm's jobs ended with %d of %d frames done and no task's message (see %s/logs)", k.frames,
                        nf, c->farm);
    char *f = xprintf("%s/failed_farm", c->progress), *line = xprintf("%s\n", msg);
    farm_write_text(f, line);
    run_set_failure(msg);
    free(f);
    free(line);
    free(msg);
    return 1;
}

static int submit_and_wait(submit_ctx *c)
{
    int np, nw, nf;
    if (submit_write(c, &np, &nw, &nf))
        return 2;
    c->t0 = now_s();
    int rc = submit_all(c, np, nw, nf);
    if (rc == 130)
        submit_stop(c);
    if (!rc)
        rc = submit_wait(c, nf);
    return rc ? rc : submit_outcome(c, nf);
}

int farm_run(plan *p)
{
    submit_ctx c = {0};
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
    sigemptyset(&c.sigs);
    sigaddset(&c.sigs, SIGINT);
    sigaddset(&c.sigs, SIGTERM);
    sigaddset(&c.sigs, SIGHUP);
    sigprocmask(SIG_BLOCK, &c.sigs, &c.old_mask);
    int rc = submit_and_wait(&c);
    sigprocmask(SIG_SETMASK, &c.old_mask, NULL);
    list_free(&c.opts);
    list_free(&c.jobs);
    free(c.work);
    free(c.farm);
    free(c.progress);
    free(c.script);
    return rc;
}
