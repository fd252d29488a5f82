/* farm_task.c — one farm task on a Slurm node: `iris --task FARM_DIR LIST FIRST` (farm.h's
 * farm_task_main; what it runs is written by farm_submit.c). Prefix task_.
 *
 * The task finds its line in FARM_DIR/LIST (FIRST + $SLURM_ARRAY_TASK_ID) and runs that
 * step in a child process, which rebuilds the plan from the render's saved command line
 * (FARM_DIR/argv, FARM_DIR/cwd) and tells this process on a status pipe, one line each:
 *   label LABEL     the step's label, as soon as it is known
 *   failed WHY      why it failed (run_failure, its own checks, or die's message)
 * This process watches it, whatever way it ends: a step that fails leaves WHY in
 * progress/failed_LABEL (progress/failed_task_JOB_TASK before a label is known) and is
 * requeued once (progress/retried_JOB_TASK); its second attempt first removes the old
 * message. The child's output goes to the task's log as it is. */
#define _GNU_SOURCE
#include "farm.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "args.h"
#include "farm_cmd.h"
#include "run.h"
#include "setup.h"
#include "util.h"

/* The task: its farm folder, progress folder, Slurm's ids for it, and its line. */
typedef struct {
    const char *farm, *job, *task;
    char *pdir, *line;
} task_ctx;

/* Which step of the plan a line names. */
typedef struct {
    int f, k;              /* the frame, and the pass (-1 for a frame's compositing) */
    int is_frame, is_water;
    const char *name;      /* the pass's name (NULL for a frame) */
} task_ref;

static const char *task_env(const char *name, const char *def)
{
    const char *v = getenv(name);
    return v && *v ? v : def;
}

static int task_touch(const char *path)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0)
        return -1;
    return close(fd);
}

/* ---- the step, in the child ---- */

/* "TAG TEXT" (TEXT's first line) on the status pipe. */
static void task_status(int fd, const char *tag, const char *text)
{
    char *l = xprintf("%s %.*s\n", tag, (int)strcspn(text, "\n"), text);
    if (write(fd, l, strlen(l)) < 0) { /* the watcher names the failure otherwise */ }
    free(l);
}

/* "render: WHY" on stderr and "failed WHY" on the status pipe; returns 2. */
static int task_fail(int fd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int task_fail(int fd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *why = NULL;
    if (vasprintf(&why, fmt, ap) < 0)
        why = NULL;
    va_end(ap);
    fprintf(stderr, "render: %s\n", why ? why : fmt);
    task_status(fd, "failed", why ? why : fmt);
    free(why);
    return 2;
}

/* die's message, on the status pipe too (arg: its descriptor). */
static void task_die_status(const char *why, void *arg) { task_status(*(const int *)arg, "failed", why); }

/* The render's saved command line, in *argv (NULL-terminated; kept: the plan's arguments
 * point into it), and its folder made the current one. 0, or 2 (said). */
static int task_saved_argv(const char *farm, int *argc, char ***argv, int status_fd)
{
    char *cwd = xprintf("%s/cwd", farm), *avf = xprintf("%s/argv", farm);
    size_t cwd_n = 0, av_n = 0;
    char *dir = read_file(cwd, &cwd_n), *av = read_file(avf, &av_n);
    if (!dir || !av)
        return task_fail(status_fd, "cannot read the farm's %s", !dir ? cwd : avf);
    if (chdir(dir))
        return task_fail(status_fd, "cannot go to the render's folder '%s' on this node: %s", dir, strerror(errno));
    int n = 1;
    for (size_t i = 0; i < av_n; i++)
        n += av[i] == '\0';
    char **v = xmalloc((size_t)(n + 1) * sizeof *v);
    v[0] = "iris";
    for (size_t i = 0, j = 1; j < (size_t)n; j++) {
        v[j] = av + i;
        i += strlen(av + i) + 1;
    }
    v[n] = NULL;
    *argc = n;
    *argv = v;
    free(cwd);
    free(avf);
    free(dir);
    return 0;
}

/* The plan rebuilt from the render's command line, in the farm's band folder, with the
 * task's CPUs. 0, or 2 (said). */
static int task_plan(plan *p, const char *farm, int status_fd)
{
    int argc = 0;
    char **argv = NULL;
    int rc = task_saved_argv(farm, &argc, &argv, status_fd);
    if (rc)
        return rc;
    args a;
    args_init(&a);
    char err[2048];
    if (args_povray_ini(&a, err, sizeof err) || args_parse(&a, argc, argv, err, sizeof err))
        return task_fail(status_fd, "%s", err);
    setup_plan(p, &a, 0);
    char *work = realpath(p->work, NULL), *mine = work ? xprintf("%s/farm", work) : NULL, *farm_real = realpath(farm, NULL);
    rc = !mine || !farm_real || strcmp(mine, farm_real);
    free(work);
    free(mine);
    free(farm_real);
    if (rc)
        return task_fail(status_fd, "this task's plan renders in '%s', not in the farm's band folder '%s'", p->work,
                         farm);
    long cpus = strtol(task_env("SLURM_CPUS_PER_TASK", "1"), NULL, 10);
    p->jobs = cpus > 0 && cpus < 100000 ? (int)cpus : 1;
    return 0;
}

/* The step LINE names ("pass FRAME PASS", "water FRAME PASS", "frame FRAME"), in *s: 0, or
 * -1 when it is not needed (its scene pass has not asked for it: said), or 2 (no such step:
 * said). */
static int task_find(const plan *p, char *line, task_ref *s, int status_fd)
{
    char *save = NULL, *kind = strtok_r(line, " ", &save), *rel = strtok_r(NULL, " ", &save),
         *name = strtok_r(NULL, " ", &save);
    *s = (task_ref){.f = -1, .k = -1, .name = name};
    for (int i = 0; rel && i < p->nframes; i++)
        if (!strcmp(p->frame[i].rel, rel))
            s->f = i;
    s->is_frame = kind && !strcmp(kind, "frame"), s->is_water = kind && !strcmp(kind, "water");
    if (s->f < 0 || (!s->is_frame && (!name || (!s->is_water && strcmp(kind, "pass")))))
        return task_fail(status_fd, "farm task '%s %s': no such step in the plan", kind ? kind : "", rel ? rel : "");
    if (s->is_frame)
        return 0;
    const plan_frame *fr = &p->frame[s->f];
    for (int i = 0; i < fr->npass; i++)
        if (!strcmp(fr->pass[i].name, name))
            s->k = i;
    if (s->k < 0 && !s->is_water)
        return task_fail(status_fd, "farm task: frame '%s' has no pass %s in the plan", rel, name);
    if (s->k < 0) { /* the frame's scene pass recorded no water (or what else): nothing to render */
        printf("%s is not needed: the scene pass of %s found nothing it is for (%s)\n", name, fr->rel, PLAN_CONDITIONS);
        return -1;
    }
    if (fr->pass[s->k].if_scene) { /* its scene pass has said nothing: no water */
        printf("%s is not needed: it %s, and the scene pass of %s has not recorded it\n", name,
               plan_condition(fr->pass[s->k].if_scene), fr->rel);
        return -1;
    }
    return 0;
}

/* The step s under its label: its old failure removed, run here. run_one_pass's status. */
static int task_run(plan *p, const task_ref *s, const char *label)
{
    char *progress = xprintf("%s/progress", p->work), *old = xprintf("%s/failed_%s", progress, label);
    unlink(old); /* a retried task's message of its first attempt */
    int rc;
    if (s->is_frame) {
        rc = run_one_frame(p, s->f);
    } else {
        if (s->is_water) {
            char *more = xprintf("%s/more_%s", progress, label);
            task_touch(more);
            free(more);
        }
        p->todo = 1; /* its progress line: "pass 1 of 1" */
        rc = run_one_pass(p, s->f, s->k);
    }
    free(old);
    free(progress);
    return rc;
}

/* The step of LINE, run in this process: the plan rebuilt from the saved command line. Its
 * label and its failure's message go to status_fd. */
static int task_step(const char *farm, char *line, int status_fd)
{
    plan p;
    task_ref s;
    int rc = task_plan(&p, farm, status_fd);
    if (!rc)
        rc = task_find(&p, line, &s, status_fd);
    if (rc)
        return rc < 0 ? 0 : rc;
    const plan_frame *fr = &p.frame[s.f];
    char *label = !s.is_frame        ? xstrdup(fr->pass[s.k].label)
                  : fr->number >= 0 ? xprintf("composite_frame_%04d", fr->number)
                                    : xstrdup("composite_still");
    task_status(status_fd, "label", label);
    rc = task_run(&p, &s, label);
    if (rc && rc != 130)
        task_status(status_fd, "failed", run_failure());
    fflush(stdout);
    free(label);
    return rc;
}

/* ---- the watcher ---- */

/* Line FIRST + $SLURM_ARRAY_TASK_ID of FARM_DIR/LIST, malloc'd, or NULL (said). */
static char *task_line(const task_ctx *t, const char *list_name, const char *first)
{
    long index = strtol(first, NULL, 10) + strtol(t->task, NULL, 10);
    char *listf = xprintf("%s/%s", t->farm, list_name);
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
    if (!line || !*line)
        fprintf(stderr, "farm_task: no task %ld in %s\n", strtol(first, NULL, 10) + strtol(t->task, NULL, 10), listf);
    free(listf);
    if (line && !*line) {
        free(line);
        line = NULL;
    }
    return line;
}

/* The step started in a child (task_step), its status to stp[1], dying with this process:
 * its pid, or -1 (said). Its stdout and stderr are this process's. */
static pid_t task_start(const task_ctx *t, int stp[2])
{
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        fprintf(stderr, "farm_task: cannot fork: %s\n", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        close(stp[0]);
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        die_tell(task_die_status, &stp[1]);
        exit(task_step(t->farm, xstrdup(t->line), stp[1]));
    }
    close(stp[1]);
    return pid;
}

/* The value of status's line "TAG VALUE" (the last one), malloc'd, or NULL. */
static char *task_status_value(const char *status, const char *tag)
{
    size_t n = strlen(tag);
    const char *v = NULL;
    for (const char *s = status; *s; s += strcspn(s, "\n"), s += *s == '\n')
        if (!strncmp(s, tag, n) && s[n] == ' ')
            v = s + n + 1;
    if (!v)
        return NULL;
    char *r = xstrdup(v);
    r[strcspn(r, "\n")] = '\0';
    return r;
}

/* The step failed with exit rc: its message (the status pipe's, else one naming the task)
 * in progress/failed_LABEL. */
static void task_record(const task_ctx *t, int rc, const char *status)
{
    char *label = task_status_value(status, "label"), *why = task_status_value(status, "failed");
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    char *msg = why && *why ? xprintf("%s\n", why)
                            : xprintf("a farm task (%s) failed with exit %d on %s; see its log in %s/logs\n", t->line,
                                      rc, host, t->farm);
    char *ff = label && *label ? xprintf("%s/failed_%s", t->pdir, label)
                               : xprintf("%s/failed_task_%s_%s", t->pdir, t->job, t->task);
    if (farm_write_text(ff, msg))
        fprintf(stderr, "farm_task: cannot write '%s': %s\n", ff, strerror(errno));
    free(ff);
    free(msg);
    free(label);
    free(why);
}

/* A first failure requeued (Slurm ends a requeued task at once and ignores how it exits;
 * it runs it again after the cluster's credential lifetime, cred_expire, 2 minutes by
 * default): 1 when it is, 0 when it is not (a second attempt, or scontrol failed). */
static int task_requeue(const task_ctx *t, int rc)
{
    if (strcmp(task_env("SLURM_RESTART_COUNT", "0"), "0"))
        return 0;
    fprintf(stderr, "farm_task: failed (exit %d); requeued for a second attempt\n", rc);
    char *rf = xprintf("%s/retried_%s_%s", t->pdir, t->job, t->task), *rl = xprintf("%s\n", t->line),
         *id = xprintf("%s_%s", t->job, t->task);
    farm_write_text(rf, rl);
    char *const sc[] = {"scontrol", "requeue", id, NULL};
    int req = farm_cmd(sc, NULL, NULL, 0, NULL);
    free(rf);
    free(rl);
    free(id);
    return req == 0;
}

/* The step run in a child and watched, whatever way it ends: a failure leaves its message
 * in progress/failed_LABEL, and a first failure is requeued. The task's exit status. */
static int task_watch(const task_ctx *t)
{
    int stp[2];
    if (pipe(stp)) {
        fprintf(stderr, "farm_task: cannot make a pipe: %s\n", strerror(errno));
        return 2;
    }
    pid_t pid = task_start(t, stp);
    if (pid < 0)
        return 2;
    buf status = {0};
    buf_read_fd(&status, stp[0]);
    close(stp[0]);
    char *text = xbuf_take(&status);
    int st = 0;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    int rc = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    /* else done, or stopped (scancel, preemption): Slurm decides */
    int failed = rc != 0 && rc != 130 && !WIFSIGNALED(st);
    if (failed)
        task_record(t, rc, text);
    free(text);
    return failed && task_requeue(t, rc) ? 0 : rc;
}

int farm_task_main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: iris --task FARM_DIR LIST FIRST   (a Slurm array task of FARM=slurm)\n");
        return 2;
    }
    task_ctx t = {.farm = argv[0], .job = task_env("SLURM_ARRAY_JOB_ID", task_env("SLURM_JOB_ID", "0")),
                  .task = task_env("SLURM_ARRAY_TASK_ID", "0")};
    if (!(t.line = task_line(&t, argv[1], argv[2])))
        return 2;
    char *up = path_dir(t.farm);
    t.pdir = xprintf("%s/progress", up);
    free(up);
    char *fallback = xprintf("%s/failed_task_%s_%s", t.pdir, t.job, t.task);
    unlink(fallback); /* an earlier attempt's message, before it knew its label */
    free(fallback);
    int rc = task_watch(&t);
    free(t.pdir);
    free(t.line);
    return rc;
}
