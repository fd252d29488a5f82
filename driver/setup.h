/* setup.h — a render's plan from iris's arguments: the scene (a path, or a scene's name in
 * scenes/), the settings checked against each other, the table set (made if needed:
 * tables.h), the compositor's own check of its options, the band folder
 * (BANDS/<scene key>/<size>-<mode>[-packP]-aa<AA>-ss<SS>-t<tag of the tables and every
 * POV-Ray option>), POV-Ray's and iris's identity (their binaries' SHA-256), whether strace
 * can trace here, and the frames and passes (plan_build). Bad input ends iris: one line
 * "render: WHY" on stderr, exit 2. */
#ifndef IRIS_SETUP_H
#define IRIS_SETUP_H

#include "args.h"
#include "plan.h"

/* dry: make no folder (--explain, --plan-json). */
void setup_plan(plan *p, const args *a, int dry);

/* The private POV-Ray home (povray.conf), the band folder's link folder in/ and each
 * frame's, and temporary files a killed render left there. */
void povray_conf(const char *root);
/* In a child about to run POV-Ray: HOME the private one (povray.conf) and POVINI its empty
 * iris.ini: the povray.ini iris read is already in the options iris gives it. */
void povray_child_env(const char *root);
void make_links(const plan *p);
void remove_leftovers(const plan *p);

/* "render: WHY" on stderr, exit 2. */
int die(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));
/* die also hands WHY (as printed, without "render: ") to fn(WHY, arg) before it exits (a
 * farm task's status pipe); fn NULL: no more. */
void die_tell(void (*fn)(const char *why, void *arg), void *arg);
char *on_path(const char *prog);
char *default_name(const char *scene);
/* Runs argv; with capture, its output (n bytes at most) in out. Its exit status, or -1. */
int run_quiet(char *const argv[], const char *capture, size_t n, char *out);

#endif
