/* sceneinfo.c — reading and checking a scene pass's iris_scene.txt: every line known, with its count of numbers, each number as
 * iris.inc writes one (no "nan", "inf" or hex), the sun's colour >= 0 and its direction
 * not 0. The first sun, gamma and encoding line count; water counts when any water line's
 * flag is 1. Fields are split at spaces and tabs, as awk does. */
#define _POSIX_C_SOURCE 200809L
#include "sceneinfo.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FIELDS 7   /* the longest line: sun R G B X Y Z */

static int bad(char *why, size_t whylen, int lineno, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* "line N: WHY" into why; returns -1. */
static int bad(char *why, size_t whylen, int lineno, const char *fmt, ...)
{
    if (why && whylen) {
        int n = lineno > 0 ? snprintf(why, whylen, "line %d: ", lineno) : 0;
        va_list ap;
        va_start(ap, fmt);
        if (n >= 0 && (size_t)n < whylen)
            vsnprintf(why + n, whylen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* s's digits from *p on; returns how many. */
static int digits(const char *s, size_t *p)
{
    size_t start = *p;
    while (is_digit(s[*p]))
        (*p)++;
    return (int)(*p - start);
}

/* Whether s is a number as awk's /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/. */
static int number_shape(const char *s)
{
    size_t p = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (digits(s, &p)) {
        if (s[p] == '.') {
            p++;
            digits(s, &p);
        }
    } else if (s[p] != '.' || (p++, !digits(s, &p))) {
        return 0;
    }
    if (s[p] == 'e' || s[p] == 'E') {
        p++;
        if (s[p] == '-' || s[p] == '+')
            p++;
        if (!digits(s, &p))
            return 0;
    }
    return s[p] == '\0';
}

/* Field s as a number into *v: 0, or -1 when it is none, -2 when it is out of range
 * (the C locale's strtod: iris never sets a locale). */
static int number(const char *s, double *v)
{
    char *end;
    if (!number_shape(s))
        return -1;
    *v = strtod(s, &end);
    if (*end != '\0')
        return -1;
    return isfinite(*v) ? 0 : -2;
}

/* A shown field: at most 32 bytes of it, others than printable ASCII as '?'. */
static void shown(const char *s, char out[40])
{
    size_t n = 0;
    for (; s[n] && n < 32; n++)
        out[n] = (s[n] >= 0x20 && s[n] < 0x7f) ? s[n] : '?';
    strcpy(out + n, s[n] ? "..." : "");
}

typedef struct {
    const char *name;
    int numbers;
} line_kind;

static const line_kind kinds[] = {{"sun", 6}, {"gamma", 1}, {"encoding", 3}, {"water", 2}, {"polarizer", 1},
                                  {"sunlight", 1}, {"rain", 1}};

/* Splits line (changed) at spaces and tabs; returns the count of its fields, the first
 * MAX_FIELDS of them in field. */
static int split(char *line, char *field[MAX_FIELDS])
{
    int n = 0;
    char *save;
    for (char *tok = strtok_r(line, " \t", &save); tok; tok = strtok_r(NULL, " \t", &save))
        if (n++ < MAX_FIELDS)
            field[n - 1] = tok;
    return n;
}

/* The line's numbers into v, checked against its kind. */
static int line_numbers(char **field, int nfield, double *v, int lineno, char *why, size_t whylen)
{
    char show[40];
    const line_kind *k = NULL;
    shown(nfield ? field[0] : "", show);
    for (size_t i = 0; nfield && i < sizeof kinds / sizeof *kinds; i++)
        if (strcmp(field[0], kinds[i].name) == 0)
            k = &kinds[i];
    if (!nfield)
        return bad(why, whylen, lineno, "an empty line");
    if (!k)
        return bad(why, whylen, lineno, "unknown line '%s'", show);
    if (nfield - 1 != k->numbers)
        return bad(why, whylen, lineno, "'%s' takes %d number%s, not %d", k->name, k->numbers,
                   k->numbers > 1 ? "s" : "", nfield - 1);
    for (int i = 1; i < nfield; i++) {
        int rc = number(field[i], &v[i - 1]);
        shown(field[i], show);
        if (rc)
            return bad(why, whylen, lineno, "'%s' is %s", show, rc == -1 ? "not a number" : "out of range");
    }
    return 0;
}

/* A line's meaning into s. */
static int line_read(char *line, sceneinfo *s, int lineno, char *why, size_t whylen)
{
    char *field[MAX_FIELDS];
    double v[MAX_FIELDS];
    int n = split(line, field);
    if (line_numbers(field, n, v, lineno, why, whylen))
        return -1;
    if (strcmp(field[0], "sun") == 0) {
        if (v[0] < 0 || v[1] < 0 || v[2] < 0)
            return bad(why, whylen, lineno, "the sun's colour is negative");
        if (v[3] * v[3] + v[4] * v[4] + v[5] * v[5] == 0)
            return bad(why, whylen, lineno, "the direction to the sun is 0");
        if (!s->has_sun) {
            s->has_sun = 1;
            memcpy(s->sun_rgb, v, sizeof s->sun_rgb);
            memcpy(s->sun_dir, v + 3, sizeof s->sun_dir);
        }
    } else if (strcmp(field[0], "gamma") == 0 && !s->has_gamma) {
        s->has_gamma = 1;
        s->gamma = v[0];
    } else if (strcmp(field[0], "encoding") == 0 && !s->has_encoding) {
        s->has_encoding = 1;
        memcpy(s->encoding, v, sizeof s->encoding);
    } else if (strcmp(field[0], "water") == 0 && v[1] == 1) {
        s->water = 1;
    } else if (strcmp(field[0], "rain") == 0 && v[0] == 1) {
        s->rain = 1;
    } else if (strcmp(field[0], "polarizer") == 0 && !s->has_polarizer) {
        if (!(fabs(v[0]) <= 1e6))
            return bad(why, whylen, lineno, "the polarizer's angle is beyond 1e6 deg");
        s->has_polarizer = 1;
        s->polarizer_deg = v[0];
    } else if (strcmp(field[0], "sunlight") == 0 && !s->has_sunlight) {
        if (!(fabs(v[0]) <= 90))
            return bad(why, whylen, lineno, "the sunlight's elevation is beyond -90..90 deg");
        s->has_sunlight = 1;
        s->sunlight_deg = v[0];
    }
    return 0;
}

static void defaults(sceneinfo *s) { *s = (sceneinfo){.gamma = 1}; }

/* f's lines into s. */
static int read_lines(FILE *f, sceneinfo *s, char *why, size_t whylen)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t got;
    int lineno = 0, rc = 0;
    while (!rc && (errno = 0, got = getline(&line, &cap, f)) >= 0) {
        lineno++;
        if (got > 0 && line[got - 1] == '\n')
            line[--got] = '\0';
        if (strlen(line) != (size_t)got)
            rc = bad(why, whylen, lineno, "a NUL byte");
        else
            rc = line_read(line, s, lineno, why, whylen);
    }
    if (!rc && (ferror(f) || errno))   /* getline's ENOMEM sets no error flag */
        rc = bad(why, whylen, 0, "cannot be read: %s", strerror(errno));
    free(line);
    return rc;
}

int sceneinfo_read(const char *path, sceneinfo *s, char *why, size_t whylen)
{
    defaults(s);
    if (why && whylen)
        why[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f) {
        if (errno == ENOENT || errno == ENOTDIR)
            return 1;
        return bad(why, whylen, 0, "cannot be read: %s", strerror(errno));
    }
    int rc = read_lines(f, s, why, whylen);
    fclose(f);
    if (rc)
        defaults(s);
    return rc;
}

double sceneinfo_sun_height(const sceneinfo *s) { return s->sun_dir[1]; }

int sceneinfo_nonlinear(const sceneinfo *s) { return fabs(s->gamma - 1.0) >= 1e-6; }
