/* test_driver_farm.c — Slurm submission (driver/farm_submit.c) against fake sbatch, squeue,
 * scancel and scontrol written here, which log their arguments: an animation's stale
 * passes as one job array, the passes waiting for the water after it, the frames'
 * compositing after both; every array --requeue, the frames --kill-on-invalid-dep, the
 * farm's own options passed; the wait ends when squeue lists no job; an sbatch that
 * refuses gives exit 2 and cancels what was submitted. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../../driver/farm.h"
#include "../../driver/plan.h"
#include "../../driver/util.h"
#include "../lib/tap.h"

static char dir[] = "/tmp/iris-farm.XXXXXX";

static void script(const char *name, const char *body)
{
    char *path = xprintf("%s/bin/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (f) {
        fprintf(f, "#!/bin/sh\n%s", body);
        fclose(f);
    }
    chmod(path, 0755);
    free(path);
}

/* sbatch logs its arguments, one a line, then "--"; the frames' array marks every frame
 * done (as its tasks would); it answers job ids 101, 102, ... */
static void fakes(int refuse_water)
{
    char *log = xprintf("%s/sbatch.log", dir), *n = xprintf("%s/n", dir), *prog = xprintf("%s/work/progress", dir);
    char *body = xprintf("for a in \"$@\"; do echo \"$a\"; done >>'%s'; echo -- >>'%s'\n"
                         "%s"
                         "case \"$*\" in *iris-frame*) for f in 1 2 3; do touch '%s'/frame_000$f; done ;; esac\n"
                         "i=$(cat '%s' 2>/dev/null || echo 100); i=$((i + 1)); echo $i >'%s'; echo \"$i;cluster\"\n",
                         log, log,
                         refuse_water ? "case \"$*\" in *iris-water*) echo 'sbatch: error: invalid partition' >&2; exit 1 ;; esac\n" : "",
                         prog, n, n);
    script("sbatch", body);
    unlink(n); /* job ids from 101 again */
    char *sc = xprintf("echo \"$@\" >>'%s/scancel.log'\n", dir);
    script("scancel", sc);
    script("squeue", "exit 0\n");
    script("scontrol", "exit 0\n");
    free(sc);
    free(body);
    free(log);
    free(n);
    free(prog);
}

static void animation(plan *p)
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
    p->farm = xstrdup("slurm");
    p->farm_opts = xstrdup("--partition=render --cpus-per-task=2");
    p->w = 32, p->h = 24, p->ss = 1, p->pack = 3, p->nbands = 21, p->jobs = 2, p->trace = 1, p->fast = 1;
    p->rain_hint = 1; /* the scene's text names its rain */
    p->anim = 1, p->first = 1, p->last = 3, p->from = 1, p->to = 3;
    p->clock0 = xstrdup("0"), p->clock1 = xstrdup("1");
    p->pov_id = xstrdup("pov"), p->iris_id = xstrdup("iris");
    plan_build(p);
    plan_decide(p);
}

/* The sbatch calls' arguments: call k's lines, joined by spaces. */
static char *call(int k)
{
    char *log = xprintf("%s/sbatch.log", dir);
    char *text = read_file(log, NULL);
    free(log);
    if (!text)
        return xstrdup("");
    char *c = text;
    for (int i = 0; i < k && c; i++) {
        c = strstr(c, "\n--\n");
        c = c ? c + 4 : NULL;
    }
    char *out = xstrdup(c ? c : "");
    char *end = strstr(out, "\n--\n");
    if (end)
        *end = '\0';
    for (char *s = out; *s; s++)
        if (*s == '\n')
            *s = ' ';
    free(text);
    return out;
}

int main(int argc, char **argv)
{
    if (!mkdtemp(dir))
        return 1;
    char *bin = xprintf("%s/bin", dir), *path = xprintf("%s:%s", bin, getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin");
    mkdir_p(bin);
    setenv("PATH", path, 1);
    farm_keep_argv(argc, argv);
    fakes(0);
    plan p;
    animation(&p);
    char *prog = xprintf("%s/progress", p.work);
    mkdir_p(prog);
    int rc = farm_run(&p);
    tap_ok(rc == 0, "3 frames: submitted, waited for, every frame done (exit %d)", rc);
    char *c0 = call(0), *c1 = call(1), *c2 = call(2), *c3 = call(3);
    tap_ok(strstr(c0, "--job-name=iris-pass") && strstr(c0, "--array=0-17") && strstr(c0, "--parsable") && strstr(c0, "--requeue"),
           "first the passes: one array of the 18 stale passes (6 a frame), --requeue: %.90s", c0);
    tap_ok(strstr(c1, "--job-name=iris-water") && strstr(c1, "--array=0-8") && strstr(c1, "--dependency=afterok:101") &&
               strstr(c1, "--kill-on-invalid-dep=yes"),
           "then the 9 passes that wait for their scene pass (water, the grey pass's fine variants), after the "
           "passes (afterok:101)");
    tap_ok(strstr(c2, "--job-name=iris-frame") && strstr(c2, "--array=0-2") && strstr(c2, "--dependency=afterok:101:102") &&
               strstr(c2, "--kill-on-invalid-dep=yes"),
           "then the 3 frames' compositing, after both (afterok:101:102), cancelled if one fails");
    tap_ok(strstr(c0, "--partition=render") && strstr(c0, "--cpus-per-task=2") && strstr(c2, "--partition=render"),
           "the farm's own sbatch options reach every array");
    tap_ok(strstr(c0, "task.sh passes.txt 0") != NULL && !*c3, "each array runs the farm's task script on its list from task 0, and nothing more is submitted");
    char *list = xprintf("%s/work/farm/passes.txt", dir), *text = read_file(list, NULL);
    tap_ok(text && strstr(text, "pass frame_0001 pass_grey\n") && strstr(text, "pass frame_0003 pass_light_base\n"),
           "the list names each step by its frame folder and pass: %.40s", text ? text : "-");
    free(text);
    free(list);
    free(c0), free(c1), free(c2), free(c3);
    plan_free(&p);
    /* An sbatch that refuses the water's array: exit 2, the passes' job cancelled. */
    char *log = xprintf("%s/sbatch.log", dir);
    unlink(log);
    free(log);
    fakes(1);
    animation(&p);
    rc = farm_run(&p);
    char *sl = xprintf("%s/scancel.log", dir), *cancelled = read_file(sl, NULL);
    tap_ok(rc == 2 && cancelled && strstr(cancelled, "101"), "sbatch refusing the water's array: exit %d, the passes' job cancelled (%s)", rc,
           cancelled ? cancelled : "none");
    free(cancelled);
    free(sl);
    plan_free(&p);
    char *rm = xprintf("rm -rf '%s'", dir);
    if (system(rm)) {
    }
    free(rm);
    free(prog);
    free(bin);
    free(path);
    return tap_done();
}
