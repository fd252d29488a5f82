/* setup.c — a render's plan from iris's arguments (setup.h): the scene, the settings, the
 * tables, the band folder, POV-Ray's and iris's identity, the frames and passes. */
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
#include <time.h>
#include <unistd.h>

#include "../common/spawn.h"
#include "anim.h"
#include "cache.h"
#include "place.h"
#include "setup.h"
#include "args.h"
#include "plan.h"
#include "hash.h"
#include "sunprobe.h"
#include "tables.h"
#include "util.h"

static void (*die_fn)(const char *why, void *arg);
static void *die_arg;

void die_tell(void (*fn)(const char *why, void *arg), void *arg)
{
    die_fn = fn;
    die_arg = arg;
}

/* m with its control bytes (a binary INI file's, a name's) shown escaped as \xNN, malloc'd
 * (NULL: out of memory). */
static char *die_escaped(const char *m)
{
    buf b = {0};
    for (const unsigned char *c = (const unsigned char *)m; *c; c++)
        if (*c < 0x20 || *c == 0x7f)
            buf_printf(&b, "\\x%02x", *c);
        else
            buf_add(&b, (const char *)c, 1);
    if (!b.failed)
        return buf_take(&b);
    free(b.s);
    return NULL;
}

/* One line on stderr, "render: " and the message, its control bytes shown escaped: nothing
 * in a bad input drives the terminal. */
int die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *m = NULL;
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    va_start(ap, fmt);
    if (n >= 0 && (m = malloc((size_t)n + 1)))
        vsnprintf(m, (size_t)n + 1, fmt, ap);
    va_end(ap);
    char *why = die_escaped(m ? m : fmt);
    fflush(stdout);
    fprintf(stderr, "render: %s\n", why ? why : fmt);
    if (die_fn && why)
        die_fn(why, die_arg);
    free(why);
    free(m);
    exit(2);
}

/* A program on PATH, its full path (NULL: none). */
char *on_path(const char *prog)
{
    const char *path = getenv("PATH");
    if (!path)
        return NULL;
    char *copy = xstrdup(path), *save = NULL, *found = NULL;
    for (char *d = strtok_r(copy, ":", &save); d && !found; d = strtok_r(NULL, ":", &save)) {
        char *f = xprintf("%s/%s", *d ? d : ".", prog);
        if (access(f, X_OK) == 0)
            found = f;
        else
            free(f);
    }
    free(copy);
    return found;
}

/* A program's identity: the first 16 hex digits of its SHA-256, kept in build/ids by its
 * path, device, inode, size, content and change times (hashing povray's 3.4 MB took 35 ms
 * of every render). A change time no edit can set back, as the records' rule (record.h):
 * a file changed less than a second before it is hashed is not kept. */
static char *id16(const char *cache_dir, const char *what, const char *path)
{
    char hex[HASH_HEX];
    char *real = realpath(path, NULL);
    struct stat st;
    if (!real || stat(real, &st))
        die("cannot read %s ('%s')", what, path);
    char *cache = xprintf("%s/ids", cache_dir);
    char *me = xprintf("%llu %llu %lld %lld.%09ld %lld.%09ld ", (unsigned long long)st.st_dev,
                       (unsigned long long)st.st_ino, (long long)st.st_size, (long long)st.st_mtim.tv_sec,
                       st.st_mtim.tv_nsec, (long long)st.st_ctim.tv_sec, st.st_ctim.tv_nsec);
    size_t n = 0, ml = strlen(me), rl = strlen(real);
    char *text = read_file(cache, &n), *found = NULL;
    for (char *l = text; l && *l;) {
        char *nl = strchr(l, '\n');
        size_t len = nl ? (size_t)(nl - l) : strlen(l);
        /* "HEX16 " + me + path */
        if (len == 17 + ml + rl && l[16] == ' ' && !strncmp(l + 17, me, ml) && !strncmp(l + 17 + ml, real, rl)) {
            found = xprintf("%.16s", l);
            break;
        }
        l = nl ? nl + 1 : l + len;
    }
    if (found) {
        free(text);
        free(me);
        free(cache);
        free(real);
        return found;
    }
    if (hash_file(real, hex))
        die("cannot read %s ('%s')", what, path);
    hex[16] = '\0';
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    if (now.tv_sec - st.st_ctim.tv_sec > 1 && now.tv_sec - st.st_mtim.tv_sec > 1) {
        /* the other programs' lines kept, this one's replaced */
        size_t cap = n + 64 + ml + rl, len = 0;
        char *out = xmalloc(cap);
        for (char *l = text; l && *l;) {
            char *nl = strchr(l, '\n');
            size_t ll = nl ? (size_t)(nl - l) : strlen(l);
            if (!(ll > 17 + ml + rl && l[ll - rl - 1] == ' ' && !strncmp(l + ll - rl, real, rl))) {
                memcpy(out + len, l, ll);
                len += ll;
                out[len++] = '\n';
            }
            l = nl ? nl + 1 : l + ll;
        }
        len += (size_t)snprintf(out + len, cap - len, "%s %s%s\n", hex, me, real);
        if (write_file_atomic(cache, out, len)) { /* kept next time, or hashed again */
        }
        free(out);
    }
    free(text);
    free(me);
    free(cache);
    free(real);
    return xprintf("%s", hex);
}

/* Runs argv quietly; its exit status, or -1. */
int run_quiet(char *const argv[], const char *capture, size_t n, char *out)
{
    int fd[2];
    if (pipe2(fd, O_CLOEXEC))
        return -1;
    /* its output into the pipe (or nowhere); it dies with iris */
    spawn_opts o = {.in_null = 1, .out = capture ? fd[1] : SPAWN_NULL, .err = capture ? fd[1] : SPAWN_NULL,
                    .death_signal = SIGKILL, .search = 1};
    pid_t pid = spawn_start(argv, &o);
    close(fd[1]);
    size_t got = 0;
    ssize_t r;
    while (out && got + 1 < n && (r = read(fd[0], out + got, n - 1 - got)) > 0)
        got += (size_t)r;
    if (out)
        out[got] = '\0';
    close(fd[0]);
    return pid < 0 ? -1 : spawn_wait(pid);
}

/* Recording what POV-Ray reads needs strace, and ptrace permitted: strace on the PATH is
 * taken to trace; a pass whose strace cannot (run.c: it fails having logged no open) is
 * rendered again untraced, and so is every pass after it. */
static int can_trace(void)
{
    char *s = on_path("strace");
    free(s);
    return s != NULL;
}

/* A name without folder and .pov is a scene of the project (SCENE=fogbow). */
static char *scene_path(const char *scenes, const char *arg)
{
    if (!*arg)
        die("no scene: give +Iscene.pov (or a scene's name in scenes/, e.g. fogbow)");
    char *in_scenes = xprintf("%s/%s.pov", scenes, arg);
    char *s = access(arg, F_OK) != 0 && file_exists(in_scenes) ? in_scenes : (free(in_scenes), xstrdup(arg));
    if (in_scenes != s)
        in_scenes = NULL;
    if (strchr(s, '\n'))
        die("the scene's path has a line break in it; rename the file or its folder");
    if (!file_exists(s))
        die("scene '%s' does not exist", s);
    char *full = path_full(s);
    if (!full || access(full, R_OK))
        die("scene '%s' is not readable", s);
    free(s);
    return full;
}

char *default_name(const char *scene)
{
    char *base = path_base(scene);
    size_t n = strlen(base);
    if (n > 4 && !strcmp(base + n - 4, ".pov"))
        base[n - 4] = '\0';
    return base;
}

/* The key of a compositor check: its arguments, each file among them (also as
 * --opt=FILE) by its content's identity, the compositor's own, and every file of data/
 * (the CIE tables and illuminants it reads). 64 hex digits and a NUL into key. */
static void check_key(const plan *p, char *const argv[], char key[HASH_HEX])
{
    args_list t = {0};
    for (int i = 0; argv[i]; i++) {
        const char *eq = argv[i][0] == '-' ? strchr(argv[i], '=') : NULL, *f = eq ? eq + 1 : argv[i];
        char *id = file_exists(f) ? id16(p->cache, "a file the compositor reads", f) : NULL;
        if (!id)
            list_pushf(&t, "%s", argv[i]);
        else if (eq)
            list_pushf(&t, "%.*s=id:%s", (int)(eq - argv[i]), argv[i], id);
        else
            list_pushf(&t, "id:%s", id);
        free(id);
    }
    char *data = xstrdup(p->data);
    DIR *d = opendir(data);
    for (struct dirent *e; d && (e = readdir(d));) {
        char *f = xprintf("%s/%s", data, e->d_name);
        char *id = e->d_name[0] != '.' && file_exists(f) ? id16(p->cache, "a data file", f) : NULL;
        if (id)
            list_pushf(&t, "%s id:%s", e->d_name, id);
        free(id);
        free(f);
    }
    if (d)
        closedir(d);
    free(data);
    size_t n = 0;
    for (int i = 0; i < t.n; i++)
        n += strlen(t.v[i]) + 1;
    char *all = xmalloc(n + 1), *c = all;
    for (int i = 0; i < t.n; i++)
        c += sprintf(c, "%s\n", t.v[i]);
    hash_mem(all, (size_t)(c - all), key);
    free(all);
    list_free(&t);
}

/* build/checked: the keys of the compositor checks that passed, newest last (at most 64). */
static int check_known(const char *file, const char *key)
{
    char *text = read_file(file, NULL);
    int hit = 0;
    for (char *l = text; l && *l && !hit;) {
        char *nl = strchr(l, '\n');
        hit = nl && (size_t)(nl - l) == strlen(key) && !strncmp(l, key, strlen(key));
        l = nl ? nl + 1 : l + strlen(l);
    }
    free(text);
    return hit;
}

static void check_keep(const char *file, const char *key)
{
    char *text = read_file(file, NULL);
    size_t n = text ? strlen(text) : 0, lines = 0, kl = strlen(key);
    for (size_t i = 0; i < n; i++)
        lines += text[i] == '\n';
    char *from = text;
    while (from && lines >= 64 && strchr(from, '\n'))
        from = strchr(from, '\n') + 1, lines--;
    size_t keep = from ? strlen(from) : 0;
    char *out = xmalloc(keep + kl + 2);
    memcpy(out, from ? from : "", keep);
    memcpy(out + keep, key, kl);
    out[keep + kl] = '\n';
    if (write_file_atomic(file, out, keep + kl + 1)) { /* checked again next time */
    }
    free(out);
    free(text);
}

/* The compositor checks its own options (EV, ILLUMINANT) now, not after an hour of
 * rendering; a check that passed for the same arguments and files is not run again
 * (check_key: a compositor process is 50 ms of a rainless scene's render). */
static void check_compositor(const plan *p)
{
    char *co = xprintf("%s/compositor", p->bin), *bands = xprintf("%s/bands.csv", p->tables),
         *comp = xprintf("%s/compose.csv", p->tables), *ev = xprintf("%.17g", p->ev);
    /* ILLUMINANT=sun: the direct sun of the table set's air; its elevation is the scene's */
    char *air = xprintf("--atmosphere=%s/atmosphere.csv", p->tables);
    int sun = !strcmp(p->illuminant, "sun");
    char *const argv[] = {co,         "--bands",    bands,      "--compose", comp,     "--illuminant",
                          p->illuminant, "--exposure", ev,         "--tonemap", p->tonemap, "--weights",
                          "/dev/null", sun ? "--sun-elevation=90" : NULL, air, NULL};
    char out[2048], key[HASH_HEX];
    check_key(p, argv, key);
    char *known = xprintf("%s/checked", p->cache);
    int rc = check_known(known, key) ? 0 : run_quiet(argv, "capture", sizeof out, out);
    if (rc == 0 && !check_known(known, key))
        check_keep(known, key);
    free(known);
    if (rc != 0) {
        char *nl = strchr(out, '\n');
        if (nl)
            *nl = '\0';
        const char *why = !strncmp(out, "compositor: ", 12) ? out + 12 : out;
        die("%s", *why ? why : "the compositor refuses its options");
    }
    free(co);
    free(bands);
    free(comp);
    free(ev);
    free(air);
}

static int csv_rows(const char *path)
{
    char *s = read_file(path, NULL);
    if (!s)
        return -1;
    int n = 0;
    for (char *c = s; *c; c++)
        n += *c == '\n';
    free(s);
    return n - 1;
}

/* The band folder: BANDS/<scene key>/<size>-<mode>[-packP]-aa<AA>-ss<SS>-t<tag>, the tag
 * from the tables and every POV-Ray option the passes get. */
static char *band_folder(const plan *p, const char *bands_root)
{
    size_t cap = 256, len = 0;
    char *all = xmalloc(cap);
    const args_list *lists[] = {&p->declares, &p->pov, &p->libs};
    len = (size_t)snprintf(all, cap, "%s", p->tables) + 1;
    for (int l = 0; l < 3; l++)
        for (int i = 0; i < lists[l]->n; i++) {
            size_t m = strlen(lists[l]->v[i]) + 1;
            if (len + m + 2 > cap)
                all = xrealloc(all, cap = 2 * (len + m + 2));
            memcpy(all + len, lists[l]->v[i], m);
            len += m;
        }
    char hex[HASH_HEX];
    hash_mem(all, len, hex);
    free(all);
    hex[12] = '\0';
    char *key = tables_scene_key(p->scene);
    char *pack = p->fast ? xstrdup("") : xprintf("-pack%d", p->pack);
    char *w = xprintf("%s/%s/%dx%d-%s%s-aa%g-ss%d-t%s", bands_root, key, p->w, p->h, p->fast ? "fast" : "bands", pack,
                      p->aa, p->ss, hex);
    free(key);
    free(pack);
    return w;
}


/* Debian's POV-Ray reads and writes only in permitted folders: a private HOME in the
 * cache (povhome/) holds a povray.conf that permits reading everywhere and writing below the folder
 * POV-Ray runs in; the user's own ~/.povray is neither read nor changed. */
void povray_conf(const char *cache)
{
    char *dir = xprintf("%s/povhome/.povray/3.7", cache), *conf = xprintf("%s/povray.conf", dir);
    /* iris.ini: the passes' POVINI, empty (povray_child_env) */
    char *ini = xprintf("%s/iris.ini", dir);
    static const char text[] = "[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n"
                               "[Permitted Paths]\nread* = /\nread+write* = .\n";
    int made = 0;
    if (!file_exists(conf)) {
        if (mkdir_p(dir) || write_file_atomic(conf, text, sizeof text - 1))
            die("cannot write POV-Ray's settings under '%s/povhome'", cache);
        made = 1;
    }
    if (!file_exists(ini)) {
        if (mkdir_p(dir) || write_file_atomic(ini, "", 0))
            die("cannot write POV-Ray's settings under '%s/povhome'", cache);
        made = 1;
    }
    if (made) {
        /* A file POV-Ray reads counts as changed while a pass ran when it is newer than the
         * pass's start less a clock tick (record.h): made now, it is older than that. */
        struct timespec tick = {0, 20000000};
        nanosleep(&tick, NULL);
    }
    free(ini);
    free(dir);
    free(conf);
}

void povray_child_env(const char *cache)
{
    char *home = xprintf("%s/povhome", cache), *ini = xprintf("%s/.povray/3.7/iris.ini", home);
    setenv("HOME", home, 1);
    setenv("POVINI", ini, 1);
    free(home);
    free(ini);
}

/* POV-Ray gets no user path on its command line (it takes none with a double quote or a
 * non-ASCII letter): a link folder in/ holds scene.pov, dir (its folder), povinc, tables
 * and lib1.. (the +L folders), read by these names from the folder POV-Ray runs in. */
static void link_one(const char *in, const char *name, const char *target)
{
    char *tmp = xprintf("%s/.%s.%ld", in, name, (long)getpid()), *to = xprintf("%s/%s", in, name);
    unlink(tmp);
    if (symlink(target, tmp) || rename(tmp, to))
        die("cannot make the link folder '%s': %s", in, strerror(errno));
    free(tmp);
    free(to);
}

/* A link folder: the scene, its folder, povinc, TABLES and the libraries. */
static void make_in(const plan *p, const char *in, const char *tables)
{
    char *povinc = xstrdup(p->inc);
    if (mkdir_p(in))
        die("cannot make the link folder '%s'", in);
    link_one(in, "scene.pov", p->scene);
    link_one(in, "dir", p->scene_dir);
    link_one(in, "povinc", povinc);
    link_one(in, "tables", tables);
    for (int i = 0; i < p->libs.n; i++) {
        char *n = xprintf("lib%d", i + 1);
        link_one(in, n, p->libs.v[i]);
        free(n);
    }
    free(povinc);
}

void make_links(const plan *p)
{
    char *in = xprintf("%s/in", p->work);
    make_in(p, in, p->tables);
    /* Each frame's in/ is the band folder's, or (a sun that moves over drops that are not
     * spheres) in-SET, with the table set for its own sun. */
    for (int f = 0; f < p->nframes && p->anim; f++) {
        const plan_frame *fr = &p->frame[f];
        char *d = xprintf("%s/frame_%04d", p->work, p->from + f), *l = xprintf("%s/in", d), *target;
        if (mkdir_p(d))
            die("cannot create the frame folder '%s'", d);
        if (strcmp(fr->tables, p->tables)) {
            char *set = path_base(fr->tables), *own = xprintf("%s/in-%s", p->work, set);
            make_in(p, own, fr->tables);
            target = xprintf("../in-%s", set);
            free(set);
            free(own);
        } else {
            target = xstrdup("../in");
        }
        char *tmp = xprintf("%s.%ld", l, (long)getpid());
        unlink(tmp);
        if (symlink(target, tmp) || rename(tmp, l))
            die("cannot create the frame folder '%s'", d);
        free(tmp);
        free(target);
        free(d);
        free(l);
    }
    free(in);
}

/* Temporary files a killed render left (it held this band folder's lock, as we do now). */
void remove_leftovers(const plan *p)
{
    for (int f = 0; f < p->nframes; f++) {
        char *dir = p->frame[f].dir;
        DIR *d = opendir(dir);
        struct dirent *e;
        while (d && (e = readdir(d)))
            if (!strncmp(e->d_name, ".pass_", 6)) {
                char *x = xprintf("%s/%s", dir, e->d_name);
                unlink(x);
                free(x);
            }
        if (d)
            closedir(d);
    }
}

static void output_folder_check(const char *out)
{
    char *probe = xstrdup(out);
    while (access(probe, F_OK) != 0) {
        char *up = path_dir(probe);
        free(probe);
        probe = up;
    }
    char *real = realpath(probe, NULL);
    if (!dir_exists(probe) || access(probe, W_OK) || (real && !strncmp(real, "/proc", 5)))
        die("cannot write to the output folder '%s'", out);
    free(real);
    free(probe);
}

static void settings(plan *p, const args *a)
{
    const opt_values *o = &a->opt;
    p->w = (int)o->num[OPT_WIDTH];
    p->h = (int)o->num[OPT_HEIGHT];
    p->aa = o->num[OPT_ANTIALIAS];
    p->aa_iris = a->aa_iris;
    /* POV-Ray's povray.ini that iris read (its options are the passes'): in every key */
    if (a->povini) {
        char hex[HASH_HEX];
        char *real = realpath(a->povini, NULL);
        if (!real || hash_file(real, hex))
            die("cannot read POV-Ray's povray.ini ('%s')", a->povini);
        hex[16] = '\0';
        p->povini = xprintf("%s %s", real, hex);
        free(real);
    } else {
        p->povini = xstrdup("none");
    }
    p->ss = (int)o->num[OPT_SS];
    p->pack = (int)o->num[OPT_PACK];
    p->fast = !strcmp(o->text[OPT_MODE], "fast");
    p->rain_only = (int)o->num[OPT_RAIN_ONLY];
    p->rain_out = (int)o->num[OPT_RAIN_OUT];
    p->has_polarizer = *o->text[OPT_POLARIZER] != '\0';
    p->polarizer_deg = o->num[OPT_POLARIZER];
    p->extinction = o->num[OPT_EXTINCTION];
    p->stokes = (int)o->num[OPT_STOKES];
    p->ev = o->num[OPT_EV];
    p->fps = o->num[OPT_FPS];
    p->movie = (int)o->num[OPT_MOVIE];
    p->illuminant = xstrdup(o->text[OPT_ILLUMINANT]);
    p->tonemap = xstrdup(o->text[OPT_TONEMAP]);
    p->footprint = xstrdup(o->text[OPT_FOOTPRINT]);
    p->farm = xstrdup(o->text[OPT_FARM]);
    p->farm_opts = xstrdup(o->text[OPT_FARM_OPTS]);
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    p->jobs = *o->text[OPT_JOBS] ? (int)o->num[OPT_JOBS] : (int)(cores > 0 ? cores : 1);
    for (int i = 0; i < a->declares.n; i++)
        args_push(&p->declares, a->declares.v[i]);
    /* ILLUMINANT=sun: iris.inc's Iris_Sun takes its Strength times the direct sun's light
     * at its elevation (Iris_Sunlight), for the surfaces; the compositor gives the rain its
     * spectrum (frame.c). */
    if (!strcmp(p->illuminant, "sun"))
        args_push(&p->declares, "Declare=Iris__Sunlight=1");
    for (int i = 0; i < a->pov.n; i++)
        args_push(&p->pov, a->pov.v[i]);
    if (a->libs.n > 64)
        die("at most 64 library folders (+L), not %d", a->libs.n);
    for (int i = 0; i < a->libs.n; i++) {
        char *full = realpath(a->libs.v[i], NULL);
        if (!full)
            die("library folder (+L) '%s' does not exist", a->libs.v[i]);
        args_push(&p->libs, full);
        free(full);
    }
}

/* ---- does the scene name a rain macro? ---- */

#define RAIN_SCAN_FILES 256

typedef struct {
    const plan *p;
    char *seen[RAIN_SCAN_FILES];
    int nseen;
} rain_scan;

/* An include's file as POV-Ray finds it: the scene's folder, the +L folders; NULL when
 * none is found (POV-Ray's own includes, found elsewhere, name no rain macro). */
static char *rain_find(const rain_scan *r, const char *name)
{
    if (name[0] == '/')
        return file_exists(name) ? xstrdup(name) : NULL;
    char *f = xprintf("%s/%s", r->p->scene_dir, name);
    for (int i = 0; !file_exists(f) && i < r->p->libs.n; i++) {
        free(f);
        f = xprintf("%s/%s", r->p->libs.v[i], name);
    }
    if (file_exists(f))
        return f;
    free(f);
    return NULL;
}

/* 1 when FILE or a file it includes names a rain macro (Iris_Rain...), or includes a file
 * by a name it computes (it may); iris.inc itself does not count. */
static int rain_in(rain_scan *r, const char *file, int depth)
{
    char *real = realpath(file, NULL), *inc = xprintf("%s/iris.inc", r->p->inc), *pi = realpath(inc, NULL);
    int mine = real && pi && !strcmp(real, pi);
    free(inc);
    free(pi);
    if (!real || mine || depth > 32 || r->nseen >= RAIN_SCAN_FILES) {
        int rc = real && !mine ? 1 : 0; /* too deep or too many: it may */
        free(real);
        return rc;
    }
    for (int i = 0; i < r->nseen; i++)
        if (!strcmp(r->seen[i], real)) {
            free(real);
            return 0;
        }
    r->seen[r->nseen++] = real;
    char *text = read_file(real, NULL);
    if (!text)
        return 1;
    int found = strstr(text, "Iris_Rain") != NULL;
    for (char *c = text; !found && (c = strstr(c, "include")); c += 7) {
        char *h = c;
        while (h > text && (h[-1] == ' ' || h[-1] == '\t'))
            h--;
        if (h == text || h[-1] != '#')
            continue;
        char *q = c + 7;
        while (*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r')
            q++;
        char *end = *q == '"' ? strchr(q + 1, '"') : NULL;
        if (!end) {
            found = 1; /* a name it computes */
            break;
        }
        char *name = strndup(q + 1, (size_t)(end - q - 1)), *inc = rain_find(r, name);
        if (inc)
            found = rain_in(r, inc, depth + 1);
        free(inc);
        free(name);
    }
    free(text);
    return found;
}

static int scene_names_rain(const plan *p)
{
    rain_scan r = {.p = p};
    int rc = rain_in(&r, p->scene, 0);
    for (int i = 0; i < r.nseen; i++)
        free(r.seen[i]);
    return rc;
}

static void checks(const plan *p)
{
    if (p->movie && !p->anim)
        die("MOVIE=1 needs an animation: give FRAMES=A-B too");
    char *x;
    if (p->movie && !(x = on_path("ffmpeg")))
        die("MOVIE=1 needs ffmpeg (not on PATH): run make deps as root, or apt-get install ffmpeg");
    if (!strcmp(p->farm, "slurm")) {
        const char *need[] = {"sbatch", "squeue", "scancel", "scontrol"};
        for (int i = 0; i < 4; i++) {
            if (!(x = on_path(need[i])))
                die("FARM=slurm needs Slurm's %s on PATH (Debian: slurm-client), on a machine that can submit jobs",
                    need[i]);
            free(x);
        }
    }
    if (!(x = on_path("povray")))
        die("POV-Ray is not installed (povray not on PATH): run make deps as root");
    free(x);
}

/* Drops that are not spheres: each frame's table set for its own sun's elevation, which
 * POV-Ray reads off the scene (sunprobe.h) with the default set; p->tables is the first
 * frame's. One line says which elevations the sets are for. */
static void sun_tables(plan *p, const char *build, const char *step)
{
    char err[1024];
    char *probe_set = tables_for(p->data, p->shipped, p->bin, build, NULL, step, err, sizeof err);
    if (!probe_set)
        die("%s", err);
    int n = p->anim ? p->to - p->from + 1 : 1;
    p->frame_tables = xmalloc((size_t)n * sizeof *p->frame_tables);
    double lo = 90, hi = -90;
    for (int i = 0; i < n; i++) {
        double e;
        if (sunprobe_elevation(p, probe_set, p->anim ? p->from + i : -1, &e, err, sizeof err))
            die("%s", err);
        if (!(p->frame_tables[i] = tables_for_sun(p->data, p->bin, build, p->scene, step, e, err, sizeof err)))
            die("%s", err);
        lo = e < lo ? e : lo;
        hi = e > hi ? e : hi;
    }
    free(probe_set);
    p->tables = xstrdup(p->frame_tables[0]);
    if (n > 1 && hi - lo >= 0.05)
        fprintf(stderr, "render: the drops are not spheres: tables for the scene's sun from %.1f to %.1f deg high\n",
                lo, hi);
    else
        fprintf(stderr, "render: the drops are not spheres: tables for the scene's sun %.1f deg high\n", lo);
}

static void tables(plan *p, const args *a)
{
    char err[1024], *build = xstrdup(p->cache);
    const char *t = a->opt.text[OPT_TABLES];
    if (*t) {
        p->tables = realpath(t, NULL);
        if (!p->tables)
            p->tables = xstrdup(t);
    } else if (tables_need_sun(p->scene)) {
        sun_tables(p, build, a->opt.text[OPT_STEP]);
    } else if (!(p->tables = tables_for(p->data, p->shipped, p->bin, build, p->scene, a->opt.text[OPT_STEP], err, sizeof err))) {
        die("%s", err);
    }
    free(build);
    cache_hold_set(p->cache, p->tables);
    for (int i = 0; p->frame_tables && i < (p->anim ? p->to - p->from + 1 : 1); i++)
        cache_hold_set(p->cache, p->frame_tables[i]);
    const char *need[] = {"bands.csv", "iris_bands.inc", "compose.csv"};
    for (int i = 0; i < 3; i++) {
        char *f = xprintf("%s/%s", p->tables, need[i]);
        if (!file_exists(f))
            die("no tables in '%s' (or tables from an older tablegen): run make tables", p->tables);
        free(f);
    }
    char *co = xprintf("%s/compositor", p->bin);
    if (access(co, X_OK))
        die("no compositor in '%s': run make", p->bin);
    free(co);
    char *bands = xprintf("%s/bands.csv", p->tables);
    p->nbands = csv_rows(bands);
    free(bands);
    /* drops that are not spheres: p(θ, φ), which the fast path reads per pixel */
    char *phi = xprintf("%s/droplet_phi.csv", p->tables);
    p->phi = file_exists(phi);
    free(phi);
}

void setup_plan(plan *p, const args *a, int dry)
{
    char err[2048];
    memset(p, 0, sizeof *p);
    const home_dirs *h = place_home();
    p->bin = xstrdup(h->libexec);
    p->inc = xstrdup(h->inc);
    p->data = xstrdup(h->data);
    p->scenes = xstrdup(h->scenes);
    p->scripts = xstrdup(h->scripts);
    p->shipped = xstrdup(h->tables);
    p->cache = place_cache(a->opt.text[OPT_CACHE_DIR]);
    p->scene = scene_path(p->scenes, a->opt.text[OPT_SCENE]);
    p->scene_dir = path_dir(p->scene);
    p->name = *a->opt.text[OPT_NAME] ? xstrdup(a->opt.text[OPT_NAME]) : default_name(p->scene);
    if (!*p->name || strchr(p->name, '/') || !strcmp(p->name, ".") || !strcmp(p->name, ".."))
        die("NAME must be a file name for the output, without a folder, not '%s'", p->name);
    /* no +O: beside the scene, as POV-Ray writes it */
    p->out_dir = xstrdup(*a->opt.text[OPT_OUT] ? a->opt.text[OPT_OUT] : p->scene_dir);
    settings(p, a);
    if (anim_parse(a, p, err, sizeof err))
        die("%s", err);
    checks(p);
    p->cache_lock = cache_start(p->cache); /* released once its locks are taken (cache.h) */
    tables(p, a);
    check_compositor(p);
    const char *bands_root = a->opt.text[OPT_BANDS_DIR];
    p->bands_root = *bands_root ? xstrdup(bands_root) : xprintf("%s/bands", p->cache);
    if (p->bands_root[0] != '/') { /* the passes run in their own folders: a full path */
        char *cwd = getcwd(NULL, 0);
        if (!cwd)
            die("cannot read the current folder: %s", strerror(errno));
        char *full = xprintf("%s/%s", cwd, p->bands_root);
        free(p->bands_root);
        free(cwd);
        p->bands_root = full;
    }
    p->work = band_folder(p, p->bands_root);
    if (!dry && mkdir_p(p->work))
        die("cannot create the band folder '%s'", p->work);
    output_folder_check(p->out_dir);
    char *povray = on_path("povray");
    p->pov_id = id16(p->cache, "POV-Ray", povray);
    free(povray);
    p->iris_id = id16(p->cache, "iris itself", "/proc/self/exe");
    p->trace = can_trace();
    p->rain_hint = scene_names_rain(p);
    plan_build(p);
}
