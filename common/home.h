/* home.h — where Iris's own files are, found at run time from the running program's path
 * (or from IRIS_HOME): no binary holds the folder it was built in. Two layouts:
 *
 *   a checkout   ROOT/povinc/iris.inc, ROOT/data/, ROOT/scenes/; the programs in
 *                ROOT/build/bin (or another BUILD's bin: the Makefile compiles in the
 *                relative way up, IRIS_BIN_TO_ROOT, never a path)
 *   installed    PREFIX/bin/iris; PREFIX/libexec/iris/ (tablegen, raingen, the compositor);
 *                PREFIX/share/iris/ (iris.inc, data/, scenes/, tables/: the default set)
 *
 * IRIS_HOME, when set, names the folder with iris.inc (an installed share/iris) or a
 * checkout's root; the programs are still found beside the running one. */
#ifndef IRIS_HOME_H
#define IRIS_HOME_H

#include <stddef.h>

#define HOME_PATH_MAX 4096

typedef struct {
    int installed;                 /* 1: the installed layout, 0: a checkout */
    char root[HOME_PATH_MAX];      /* the checkout's root, or share/iris */
    char inc[HOME_PATH_MAX];       /* iris.inc's folder (POV-Ray's library folder) */
    char data[HOME_PATH_MAX];      /* the CIE tables, illuminants, sunlight data */
    char scenes[HOME_PATH_MAX];    /* Iris's own scenes */
    char libexec[HOME_PATH_MAX];   /* tablegen, raingen, compositor, iris_exec */
    char scripts[HOME_PATH_MAX];   /* movie.sh: the checkout's scripts/, or libexec */
    char tables[HOME_PATH_MAX];    /* installed: the default table set shipped; "" in a checkout */
} home_dirs;

/* Iris's folders for the running program. 0, or -1 with a one-line reason in err. */
int home_find(home_dirs *h, char *err, size_t errlen);
/* The data folder ("data" when none is found: the open that fails then names it; found
 * once, then kept). */
const char *home_data(void);
/* The data folder + "/" + NAME into out; out. */
const char *home_data_file(const char *name, char *out, size_t outlen);

#endif
