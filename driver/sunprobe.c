/* sunprobe.c — the scene's sun, from POV-Ray, before the render (sunprobe.h). */
#define _GNU_SOURCE
#include "../common/spawn.h"
#include "sunprobe.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../common/fail.h"
#include "sceneinfo.h"
#include "setup.h"
#include "util.h"

static int remove_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st, (void)flag, (void)ftw;
    return remove(path) && errno != ENOENT ? -1 : 0;
}

/* The scratch folder's in/: the links a pass's POV-Ray options name (plan_pov_argv). */
static int links(const plan *p, const char *dir, const char *tables)
{
    char *in = xprintf("%s/in", dir), *povinc = xstrdup(p->inc);
    int rc = mkdir(in, 0777);
    const char *name[4] = {"scene.pov", "dir", "povinc", "tables"}, *to[4] = {p->scene, p->scene_dir, povinc, tables};
    for (int i = 0; i < 4 + p->libs.n && !rc; i++) {
        char *n = i < 4 ? xprintf("%s/%s", in, name[i]) : xprintf("%s/lib%d", in, i - 3);
        rc = symlink(i < 4 ? to[i] : p->libs.v[i - 4], n);
        free(n);
    }
    free(in);
    free(povinc);
    return rc;
}

/* In the child: POV-Ray's private home (povray_child_env). */
static void child_env(void *cache) { povray_child_env(cache); }

/* POV-Ray on the scene in dir, its output in dir/probe.log. Its exit status, or -1. */
static int run_pov(const plan *p, const char *dir, int f)
{
    args_list a = {0};
    plan_pass ps;
    memset(&ps, 0, sizeof ps);
    ps.w = ps.h = 1;
    args_push(&a, "povray");
    plan_pov_argv(p, &ps, "in", "probe.exr", &a);
    list_pushf(&a, "Declare=%s=%d", IRIS_SDL_PASS_KIND, IRIS_KIND_SCENE);
    args_push(&a, "Declare=Iris__Write_Info=1");
    if (f >= 0)
        plan_frame_opts(p, f, &a);
    for (int i = 0; i < p->declares.n; i++)
        args_push(&a, p->declares.v[i]);
    for (int i = 0; i < p->pov.n; i++)
        args_push(&a, p->pov.v[i]);
    char *log = xprintf("%s/probe.log", dir), **v = list_argv(&a);
    spawn_opts o = {.dir = dir, .log = log, .in_null = 1, .death_signal = SIGKILL, .search = 1,
                    .before_exec = child_env, .arg = p->cache};
    int rc = spawn_run(v, &o);
    free(v);
    list_free(&a);
    free(log);
    return rc;
}

/* POV-Ray's own words when it failed: the log's last "Parse Error" line, or its last line. */
static void pov_reason(const char *dir, char *out, size_t n)
{
    char *log = xprintf("%s/probe.log", dir);
    char *s = read_file(log, NULL);
    free(log);
    snprintf(out, n, "no output");
    for (char *l = s ? strtok(s, "\n") : NULL; l; l = strtok(NULL, "\n"))
        if (*l && (strstr(l, "Error") || !strstr(out, "Error")))
            snprintf(out, n, "%s", l);
    free(s);
}

int sunprobe_elevation(const plan *p, const char *tables, int f, double *elev_deg, char *err, size_t errlen)
{
    const char *tmp = getenv("TMPDIR");
    char *dir = xprintf("%s/iris-sun.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        int rc = fail_with(-1, err, errlen, "cannot make a scratch folder for the scene's sun (%s): %s", dir,
                           strerror(errno));
        free(dir);
        return rc;
    }
    int rc = 0;
    char why[512];
    sceneinfo si;
    char *info = xprintf("%s/iris_scene.txt", dir);
    if (links(p, dir, tables))
        rc = fail_with(-1, err, errlen, "cannot link the scene into %s: %s", dir, strerror(errno));
    else if (run_pov(p, dir, f) != 0) {
        pov_reason(dir, why, sizeof why);
        rc = fail_with(-1, err, errlen, "POV-Ray failed on the scene while iris read its sun: %s", why);
    } else if (sceneinfo_read(info, &si, why, sizeof why) != 0 || !si.has_sun)
        rc = fail_with(-1, err, errlen, "the scene has no Iris_Sun: tables of drops that are not spheres are for "
                                        "one sun elevation, which iris takes from it (or give --sun-elevation-deg "
                                        "in the scene's .tables)");
    else
        *elev_deg = asin(fmax(-1.0, fmin(1.0, sceneinfo_sun_height(&si)))) * 180.0 / M_PI;
    nftw(dir, remove_one, 8, FTW_DEPTH | FTW_PHYS);
    free(info);
    free(dir);
    return rc;
}
