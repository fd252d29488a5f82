/* place.c — where iris's files are (place.h). */
#define _GNU_SOURCE
#include "place.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "setup.h"
#include "util.h"

const home_dirs *place_home(void)
{
    static home_dirs h;
    static int found;
    char err[HOME_PATH_MAX + 256];
    if (!found && home_find(&h, err, sizeof err))
        die("%s", err);
    found = 1;
    return &h;
}

/* The XDG cache folder + "/iris": XDG_CACHE_HOME when it is a full path (the
 * specification ignores a relative one), else HOME/.cache. */
static char *xdg_cache(void)
{
    const char *x = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
    if (x && x[0] == '/')
        return xprintf("%s/iris", x);
    if (home && home[0] == '/')
        return xprintf("%s/.cache/iris", home);
    die("no folder for iris's cache: HOME and XDG_CACHE_HOME are unset or not full paths; set one, or give "
        "CACHE_DIR (--cache-dir)");
}

char *place_cache(const char *given)
{
    const home_dirs *h = place_home();
    char *dir = given && *given ? xstrdup(given) : h->installed ? xdg_cache() : xprintf("%s/build", h->root);
    if (strchr(dir, '\n'))
        die("the cache folder's name has a line break in it: give another CACHE_DIR");
    if (!dir_exists(dir)) {
        char *parent = path_dir(dir);
        if (mkdir_p(parent) || (mkdir(dir, 0700) && errno != EEXIST))
            die("cannot make the cache folder '%s': %s; give another CACHE_DIR (--cache-dir)", dir,
                strerror(errno));
        free(parent);
    }
    char *full = realpath(dir, NULL);
    if (!full || access(full, W_OK))
        die("cannot write in the cache folder '%s'; give another CACHE_DIR (--cache-dir)", dir);
    free(dir);
    return full;
}
