/* home.c — where Iris's own files are (home.h). */
#define _GNU_SOURCE
#include "home.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fail.h"

#ifndef IRIS_BIN_TO_ROOT
#define IRIS_BIN_TO_ROOT "../.."
#endif

static int is_file(const char *dir, const char *name)
{
    char f[HOME_PATH_MAX + 64];
    struct stat st;
    return snprintf(f, sizeof f, "%s/%s", dir, name) < (int)sizeof f && stat(f, &st) == 0 && S_ISREG(st.st_mode);
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* dir + "/" + rel made canonical into out; 0, or -1 when it does not exist. */
static int resolve(const char *dir, const char *rel, char *out)
{
    char joined[2 * HOME_PATH_MAX], real[PATH_MAX];
    if (snprintf(joined, sizeof joined, "%s%s%s", dir, *rel ? "/" : "", rel) >= (int)sizeof joined ||
        !realpath(joined, real) || strlen(real) >= HOME_PATH_MAX)
        return -1;
    strcpy(out, real);
    return 0;
}

/* A + "/" + B into out ("" when too long: found nowhere). */
static void put(char *out, const char *a, const char *b)
{
    if (snprintf(out, HOME_PATH_MAX, "%s%s%s", a, *b ? "/" : "", b) >= HOME_PATH_MAX)
        out[0] = '\0';
}

/* The layout whose root is ROOT: installed (iris.inc in it) or a checkout (povinc/iris.inc). */
static int layout(home_dirs *h, const char *root)
{
    put(h->root, root, "");
    if (is_file(root, "iris.inc")) {
        h->installed = 1;
        put(h->inc, root, "");
        put(h->tables, root, "tables");
    } else if (is_file(root, "povinc/iris.inc")) {
        h->installed = 0;
        put(h->inc, root, "povinc");
        h->tables[0] = '\0';
    } else {
        return -1;
    }
    put(h->data, root, "data");
    put(h->scenes, root, "scenes");
    return is_dir(h->data) ? 0 : -1;
}

int home_find(home_dirs *h, char *err, size_t errlen)
{
    char exe[PATH_MAX], bin[HOME_PATH_MAX], root[HOME_PATH_MAX];
    memset(h, 0, sizeof *h);
    if (!realpath("/proc/self/exe", exe) || strlen(exe) >= HOME_PATH_MAX)
        return fail_with(-1, err, errlen, "cannot read the running program's own path (/proc/self/exe)");
    put(bin, exe, "");
    *strrchr(bin, '/') = '\0';
    const char *env = getenv("IRIS_HOME");
    if (env && *env) {
        if (resolve(env, "", root) || layout(h, root))
            return fail_with(-1, err, errlen,
                             "IRIS_HOME='%s' holds no iris.inc and data/ (nor povinc/iris.inc): set it to an "
                             "installed share/iris or a checkout, or unset it",
                             env);
    } else {
        /* bin/iris beside share/, libexec/iris/PROG two below it, a checkout's BUILD/bin */
        const char *ups[] = {"../share/iris", "../../share/iris", IRIS_BIN_TO_ROOT};
        int found = 0;
        for (int i = 0; i < 3 && !found; i++)
            found = resolve(bin, ups[i], root) == 0 && layout(h, root) == 0;
        if (!found)
            return fail_with(-1, err, errlen,
                             "cannot find Iris's files (iris.inc and data/) from '%s': install it (make install) "
                             "or set IRIS_HOME to its share/iris",
                             bin);
    }
    if (is_file(bin, "tablegen"))
        put(h->libexec, bin, "");
    else if (resolve(bin, "../libexec/iris", h->libexec))
        return fail_with(-1, err, errlen, "no tablegen beside '%s' nor in '%s/../libexec/iris': install Iris again",
                         exe, bin);
    if (h->installed)
        put(h->scripts, h->libexec, "");
    else
        put(h->scripts, h->root, "scripts");
    return 0;
}

const char *home_data(void)
{
    static int tried;
    static home_dirs h;
    static const char *found;
    if (!tried) {
        char err[256];
        tried = 1;
        home_find(&h, err, sizeof err); /* the data folder is found before the programs are */
        found = h.data[0] && is_dir(h.data) ? h.data : "data";
    }
    return found;
}

const char *home_data_file(const char *name, char *out, size_t outlen)
{
    snprintf(out, outlen, "%s/%s", home_data(), name);
    return out;
}
