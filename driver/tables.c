/* tables.c — the table set a scene renders with (tables.h). */
#define _GNU_SOURCE
#include "../common/spawn.h"
#include "tables.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../common/defaults.h"
#include "../common/fail.h"
#include "hash.h"
#include "util.h"

char *tables_scene_key(const char *full)
{
    char *base = path_base(full);
    size_t n = strlen(base);
    if (n > 4 && !strcmp(base + n - 4, ".pov"))
        base[n - 4] = '\0';
    for (char *c = base; *c; c++)
        if (!((*c >= 'A' && *c <= 'Z') || (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '.' ||
              *c == '_' || *c == '-'))
            *c = '_';
    char hex[HASH_HEX];
    hash_mem(full, strlen(full), hex);
    hex[12] = '\0';
    char *key = xprintf("%s%s-%s", (base[0] == '-' || base[0] == '.') ? "_" : "", base, hex);
    free(base);
    return key;
}

static int hash16(const char *path, char out[17])
{
    char hex[HASH_HEX];
    if (hash_file(path, hex))
        return -1;
    memcpy(out, hex, 16);
    out[16] = '\0';
    return 0;
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* 16 hex digits of the SHA-256 of the CSV files in DATA, concatenated in name order. */
static int data_hash(const char *data, char out[17])
{
    char *dir = xstrdup(data);
    DIR *d = opendir(dir);
    if (!d)
        return free(dir), -1;
    char **names = NULL;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l > 4 && !strcmp(e->d_name + l - 4, ".csv")) {
            names = xrealloc(names, (size_t)(n + 1) * sizeof *names);
            names[n++] = xstrdup(e->d_name);
        }
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof *names, cmp_str);
    size_t len = 0, cap = 1 << 16;
    char *all = xmalloc(cap);
    int rc = 0;
    for (int i = 0; i < n; i++) {
        char *f = xprintf("%s/%s", dir, names[i]);
        size_t m;
        char *s = read_file(f, &m);
        if (!s)
            rc = -1;
        else {
            if (len + m > cap)
                all = xrealloc(all, cap = 2 * (len + m));
            memcpy(all + len, s, m);
            len += m;
        }
        free(s);
        free(f);
        free(names[i]);
    }
    free(names);
    free(dir);
    char hex[HASH_HEX];
    hash_mem(all, len, hex);
    free(all);
    memcpy(out, hex, 16);
    out[16] = '\0';
    return rc;
}

/* The sidecar's words (comments dropped), joined by spaces, and as a list. */
static char *sidecar_args(const char *path, args_list *words)
{
    char *text = read_file(path, NULL);
    if (!text)
        return NULL;
    size_t cap = 64, len = 0;
    char *joined = xmalloc(cap);
    joined[0] = '\0';
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        char *s = line;
        while (*s == ' ' || *s == '\t')
            s++;
        if (*s == '#')
            continue;
        for (char *w = s, *end; *w;) {
            while (*w == ' ' || *w == '\t' || *w == '\r')
                w++;
            if (!*w)
                break;
            for (end = w; *end && *end != ' ' && *end != '\t' && *end != '\r'; end++) {
            }
            char *word = strndup(w, (size_t)(end - w));
            args_push(words, word);
            size_t wl = strlen(word);
            if (len + wl + 2 > cap)
                joined = xrealloc(joined, cap = 2 * (len + wl + 2));
            if (len)
                joined[len++] = ' ';
            memcpy(joined + len, word, wl + 1);
            len += wl;
            free(word);
            w = end;
        }
    }
    free(text);
    return joined;
}

static int run_tool(args_list *a, int quiet_stdout)
{
    char **v = list_argv(a);
    /* tablegen's report goes to stderr, raingen's nowhere: stdout is the render's; tablegen
     * dies with iris (it keeps the old set whole) */
    spawn_opts o = {.out = quiet_stdout ? SPAWN_NULL : 2, .death_signal = SIGKILL};
    int rc = spawn_run(v, &o);
    free(v);
    return rc == 0 ? 0 : -1;
}

static char *key_text(const char *data_dir, const char *bin, const char *opts, const char *step)
{
    char tg[17], rg[17], data[17];
    char *t = xprintf("%s/tablegen", bin), *r = xprintf("%s/raingen", bin);
    int ok = hash16(t, tg) == 0 && hash16(r, rg) == 0 && data_hash(data_dir, data) == 0;
    free(t);
    free(r);
    return ok ? xprintf("tablegen %s\nraingen %s\ndata %s\noptions %s --step %s\n", tg, rg, data, opts, step) : NULL;
}

static int key_matches(const char *dir, const char *key)
{
    char *inc = xprintf("%s/iris_bands.inc", dir), *curtain = xprintf("%s/rain_curtain.df3", dir),
         *kf = xprintf("%s/.tables-key", dir);
    char *old = read_file(kf, NULL);
    int ok = file_exists(inc) && file_exists(curtain) && old && !strcmp(old, key);
    free(inc);
    free(curtain);
    free(kf);
    free(old);
    return ok;
}

static char *make_set(const char *bin, const char *dir, const char *what, args_list *words, const char *opts,
                      const char *step, const char *key, const char *sidecar, char *err, size_t errlen)
{
    fprintf(stderr, "render: %s: tablegen %s --step %s\n", what, opts, step);
    args_list a = {0};
    char *tg = xprintf("%s/tablegen", bin);
    args_push(&a, tg);
    for (int i = 0; i < words->n; i++)
        args_push(&a, words->v[i]);
    const char *tail[] = {"--step", step, "--quiet", "--out", dir};
    for (int i = 0; i < 5; i++)
        args_push(&a, tail[i]);
    int rc = run_tool(&a, 0);
    list_free(&a);
    free(tg);
    if (rc) {
        fail_with(2, err, errlen, "tablegen failed on the options%s%s", sidecar ? " in " : "", sidecar ? sidecar : "");
        return NULL;
    }
    /* tablegen replaces the set whole or not at all; once it has, the old key goes: a
     * rebuild stopped here leaves a set with no key, never new tables under the old key. */
    char *kf = xprintf("%s/.tables-key", dir);
    if (unlink(kf) && errno != ENOENT) {
        fail_with(2, err, errlen, "cannot renew the tables in '%s'", dir);
        free(kf);
        return NULL;
    }
    char *rg = xprintf("%s/raingen", bin);
    args_push(&a, rg);
    args_push(&a, "--out");
    args_push(&a, dir);
    rc = run_tool(&a, 1);
    list_free(&a);
    free(rg);
    if (rc || write_file_atomic(kf, key, strlen(key))) {
        fail_with(2, err, errlen, rc ? "raingen failed for %s" : "cannot write the tables' key in %s", dir);
        free(kf);
        return NULL;
    }
    free(kf);
    return xstrdup(dir);
}

/* The sidecar of SCENE (SCENE.tables), or NULL. */
static char *sidecar_of(const char *scene)
{
    if (!scene)
        return NULL;
    char *s = xstrdup(scene);
    size_t n = strlen(s);
    if (n > 4 && !strcmp(s + n - 4, ".pov"))
        s[n - 4] = '\0';
    char *sidecar = xprintf("%s.tables", s);
    free(s);
    if (!file_exists(sidecar))
        free(sidecar), sidecar = NULL;
    return sidecar;
}

int tables_need_sun(const char *scene)
{
    char *sidecar = sidecar_of(scene);
    args_list w = {0};
    char *opts = sidecar ? sidecar_args(sidecar, &w) : NULL;
    int shaped = 0, typed = 0;
    for (int i = 0; i < w.n; i++) {
        shaped |= !strcmp(w.v[i], "--axis-ratio") || (!strcmp(w.v[i], "--shape") && i + 1 < w.n && strcmp(w.v[i + 1], "sphere"));
        typed |= !strcmp(w.v[i], "--sun-elevation-deg");
    }
    list_free(&w);
    free(opts);
    free(sidecar);
    return shaped && !typed;
}

static char *tables_make(const char *data, const char *shipped, const char *bin, const char *build,
                         const char *scene, const char *step, double sun_deg, char *err, size_t errlen);

char *tables_for(const char *data, const char *shipped, const char *bin, const char *build, const char *scene,
                 const char *step, char *err, size_t errlen)
{
    return tables_make(data, shipped, bin, build, scene, step, NAN, err, errlen);
}

char *tables_for_sun(const char *data, const char *bin, const char *build, const char *scene, const char *step,
                     double sun_elevation_deg, char *err, size_t errlen)
{
    return tables_make(data, NULL, bin, build, scene, step, sun_elevation_deg, err, errlen);
}

static char *tables_make(const char *data, const char *shipped, const char *bin, const char *build,
                         const char *scene, const char *step, double sun_deg, char *err, size_t errlen)
{
    int is_default = 0;
    args_list words = {0};
    char *sidecar = sidecar_of(scene), *opts = NULL, *dir, *what;
    if (sidecar) {
        opts = sidecar_args(sidecar, &words);
        char *key = tables_scene_key(scene), *base = path_base(scene);
        if (!isnan(sun_deg)) { /* the scene's sun, to 0.1 deg */
            char e[32];
            snprintf(e, sizeof e, "%.1f", sun_deg);
            args_push(&words, "--sun-elevation-deg");
            args_push(&words, e);
            char *o = xprintf("%s%s--sun-elevation-deg %s", opts ? opts : "", opts && *opts ? " " : "", e);
            free(opts);
            opts = o;
            dir = xprintf("%s/tables-%s-step%s-sun%s", build, key, step, e);
        } else {
            dir = xprintf("%s/tables-%s-step%s", build, key, step);
        }
        size_t n = strlen(base);
        if (n > 4 && !strcmp(base + n - 4, ".pov"))
            base[n - 4] = '\0';
        what = xprintf("tables for %s", base);
        free(key);
        free(base);
    } else if (!strcmp(step, IRIS_STEP_NM_TEXT)) {
        is_default = 1;
        dir = xprintf("%s/tables", build);
        what = xstrdup("default tables");
    } else {
        dir = xprintf("%s/tables-step%s", build, step);
        what = xprintf("default tables at %s nm", step);
    }
    if (!opts)
        opts = xstrdup("");
    char *result = NULL, *key = NULL;
    char *tg = xprintf("%s/tablegen", bin), *rg = xprintf("%s/raingen", bin);
    if (access(tg, X_OK) || access(rg, X_OK))
        fail_with(2, err, errlen, "no tablegen or raingen in '%s': run make", bin);
    else if (!(key = key_text(data, bin, opts, step)))
        fail_with(2, err, errlen, "cannot read tablegen, raingen or data/ to key the tables");
    else if (is_default && shipped && *shipped && key_matches(shipped, key))
        result = xstrdup(shipped); /* installed with iris, made by the same tablegen */
    else if (key_matches(dir, key))
        result = xstrdup(dir);
    else
        result = make_set(bin, dir, what, &words, opts, step, key, sidecar, err, errlen);
    free(tg);
    free(rg);
    free(key);
    free(dir);
    free(what);
    free(opts);
    free(sidecar);
    list_free(&words);
    return result;
}
