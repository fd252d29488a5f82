/* test_driver_log.c — driver/povlog.c on POV-Ray 3.7 logs (fixtures cut from real pass
 * logs: wrapped parse warnings, "Possible Parse Error", a parse error in an include, an
 * isosurface's render-time warnings after "File: X  Line: N"), the render's summary of
 * warnings and its printed lines; and driver/sceneinfo.c on good, empty, missing and
 * damaged iris_scene.txt files. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../../driver/povlog.h"
#include "../../driver/sceneinfo.h"
#include "../lib/tap.h"

#define SCENE "/home/u/my scenes/warns.pov"
#define INC "/opt/iris/povinc" /* iris.inc's folder */

static char tmp[] = "/tmp/test_driver_log.XXXXXX";
static char path[4096];

/* Writes TEXT (n bytes) as tmp/NAME; returns its path (valid until the next call). */
static const char *write_n(const char *name, const char *text, size_t n)
{
    snprintf(path, sizeof path, "%s/%s", tmp, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(text, 1, n, f) != n || fclose(f)) {
        perror(path);
        exit(2);
    }
    return path;
}

static const char *write_file(const char *name, const char *text) { return write_n(name, text, strlen(text)); }

/* LOG's messages (read with SCENE and INC); rc: povlog_read's. */
static povlog read_log(const char *name, const char *log, const char *scene, const char *root, int *rc)
{
    povlog l = {0};
    *rc = povlog_read(&l, write_file(name, log), scene, root);
    return l;
}

static int msg_is(const povlog *l, int i, povlog_kind kind, const char *text)
{
    if (i >= l->n)
        return 0;
    if (l->msg[i].kind != kind || strcmp(l->msg[i].text, text) != 0) {
        printf("# message %d: %s \"%s\"\n", i, l->msg[i].kind == POVLOG_WARNING ? "warning" : "error", l->msg[i].text);
        return 0;
    }
    return 1;
}

/* ---- real logs ------------------------------------------------------------------------ */

/* cliche.pov's grey pass: its image map missing (POV-Ray only warns, then fails). */
static const char log_cliche[] =
    "  OpenEXR 3.1.5 and Imath 3.1.5, Copyright (c) Contributors to the OpenEXR\n"
    " Project.\n"
    "\n"
    "==== [Parsing...] ==========================================================\n"
    "File 'in/scene.pov' line 105: Possible Parse Error: Cannot find file 'sign',\n"
    " even after trying to append file type extension.\n"
    "File 'in/scene.pov' line 105: Possible Parse Error: Cannot find image file.\n"
    "Fatal error in parser: Cannot open file.\n"
    "Render failed\n";

static void test_cliche(void)
{
    int rc;
    povlog l = read_log("cliche.log", log_cliche, SCENE, INC, &rc);
    tap_ok(rc == 0 && l.n == 3, "cliche: 3 messages (%d)", l.n);
    tap_ok(msg_is(&l, 0, POVLOG_WARNING, SCENE " line 105: Possible Parse Error: Cannot find file 'sign', "
                                         "even after trying to append file type extension."),
           "cliche: a wrapped \"Possible Parse Error\" is a warning, joined, at the scene's line");
    tap_ok(msg_is(&l, 1, POVLOG_WARNING, SCENE " line 105: Possible Parse Error: Cannot find image file."),
           "cliche: the second warning");
    tap_ok(msg_is(&l, 2, POVLOG_ERROR, "Fatal error in parser: Cannot open file."),
           "cliche: \"Fatal error in parser\" is an error");
    const char *e = povlog_first_error(&l);
    tap_ok(e && strcmp(e, "Fatal error in parser: Cannot open file.") == 0, "cliche: the first error");
    povlog_free(&l);
    tap_ok(l.n == 0 && l.msg == NULL, "povlog_free empties the log");
}

/* rainbow.pov's scene pass: a warning in the scene's folder (in/dir/), and POV-Ray's long
 * #version warning over seven lines. */
static const char log_rainbow[] =
    "==== [Parsing...] ==========================================================\n"
    "File 'in/dir/rainbow.pov' line 9: Parse Warning: New instance of assumed_gamma\n"
    " ignored\n"
    "Parse Warning: This scene had other declarations preceding the first #version\n"
    " directive. Please be aware that as of POV-Ray 3.7, unless already specified via\n"
    " an INI option, a #version is expected as the first declaration in a scene file.\n"
    " If this is not done, POV-Ray may apply compatibility settings to some features\n"
    " that are intended to make pre-3.7 scenes render as designed. You are strongly\n"
    " encouraged to add a #version statement to the scene to make your intent clear.\n"
    " Future versions of POV-Ray may make the presence of a #version mandatory.\n"
    "==== [Rendering...] ========================================================\n"
    "POV-Ray finished\n";

static void test_rainbow(void)
{
    int rc;
    povlog l = read_log("rainbow.log", log_rainbow, SCENE, INC, &rc);
    tap_ok(rc == 0 && l.n == 2, "rainbow: 2 messages (%d)", l.n);
    tap_ok(msg_is(&l, 0, POVLOG_WARNING, "/home/u/my scenes/rainbow.pov line 9: Parse Warning: New instance of assumed_gamma ignored"),
           "rainbow: in/dir/ named as the scene's folder");
    tap_ok(msg_is(&l, 1, POVLOG_WARNING,
                  "Parse Warning: This scene had other declarations preceding the first #version directive. "
                  "Please be aware that as of POV-Ray 3.7, unless already specified via an INI option, a #version "
                  "is expected as the first declaration in a scene file. If this is not done, POV-Ray may apply "
                  "compatibility settings to some features that are intended to make pre-3.7 scenes render as "
                  "designed. You are strongly encouraged to add a #version statement to the scene to make your "
                  "intent clear. Future versions of POV-Ray may make the presence of a #version mandatory."),
           "rainbow: a warning over seven lines joined, without a place");
    tap_ok(povlog_first_error(&l) == NULL, "rainbow: no error");
    povlog_free(&l);

    l = read_log("rainbow.log", log_rainbow, "rain.pov", NULL, &rc);
    tap_ok(rc == 0 && msg_is(&l, 0, POVLOG_WARNING, "rainbow.pov line 9: Parse Warning: New instance of assumed_gamma ignored"),
           "rainbow: a scene without a folder: in/dir/ named as nothing");
    povlog_free(&l);
}

/* An isosurface scene (its include warns): render-time warnings after "File: X  Line: N". */
static const char log_iso[] =
    "==== [Parsing...] ==========================================================\n"
    "File 'in/povinc/foo.inc' line 2: Parse Warning: inc warns 3.25\n"
    "----------------------------------------------------------------------------\n"
    "Parser Statistics\n"
    "==== [Rendering...] ========================================================\n"
    "File: in/scene.pov  Line: 6\n"
    "Shutdown Warning: The maximum gradient found was 1531.531, but max_gradient of\n"
    " the isosurface was set to 0.100. The isosurface may contain holes! Adjust\n"
    " max_gradient to get a proper rendering of the isosurface.\n"
    "File: in/scene.pov  Line: 7\n"
    "Shutdown Warning: The maximum gradient found was 2425.323, but max_gradient of\n"
    " the isosurface was set to 0.200. The isosurface may contain holes! Adjust\n"
    " max_gradient to get a proper rendering of the isosurface.\n"
    "----------------------------------------------------------------------------\n"
    "Render Statistics\n";

#define ISO_TAIL "but max_gradient of the isosurface was set to 0.100. The isosurface may contain holes! " \
                 "Adjust max_gradient to get a proper rendering of the isosurface."

static void test_iso(void)
{
    int rc;
    povlog l = read_log("iso.log", log_iso, SCENE, INC, &rc);
    tap_ok(rc == 0 && l.n == 3, "iso: 3 messages (%d)", l.n);
    tap_ok(msg_is(&l, 0, POVLOG_WARNING, INC "/foo.inc line 2: Parse Warning: inc warns 3.25"),
           "iso: in/povinc/ named as the project's povinc/");
    tap_ok(msg_is(&l, 1, POVLOG_WARNING, SCENE " line 6: Shutdown Warning: The maximum gradient found was 1531.531, " ISO_TAIL),
           "iso: a render-time warning at the place its \"File: X  Line: N\" line names");
    tap_ok(msg_is(&l, 2, POVLOG_WARNING, SCENE " line 7: Shutdown Warning: The maximum gradient found was 2425.323, "
                                         "but max_gradient of the isosurface was set to 0.200. The isosurface may "
                                         "contain holes! Adjust max_gradient to get a proper rendering of the isosurface."),
           "iso: the second one at its own line");
    povlog_free(&l);

    l = read_log("iso.log", log_iso, SCENE, NULL, &rc);
    tap_ok(rc == 0 && msg_is(&l, 0, POVLOG_WARNING, "in/povinc/foo.inc line 2: Parse Warning: inc warns 3.25"),
           "iso: without a root, in/povinc/ kept");
    povlog_free(&l);
    l = read_log("iso.log", log_iso, NULL, INC "//", &rc);
    tap_ok(rc == 0 && l.n == 3 && msg_is(&l, 0, POVLOG_WARNING, INC "/foo.inc line 2: Parse Warning: inc warns 3.25") &&
               msg_is(&l, 1, POVLOG_WARNING, "in/scene.pov line 6: Shutdown Warning: The maximum gradient found was 1531.531, " ISO_TAIL),
           "iso: without a scene, in/scene.pov kept; the root's trailing slashes dropped");
    povlog_free(&l);
}

/* A parse error in an include, and one in the scene. */
static const char log_parse_error[] =
    "==== [Parsing...] ==========================================================\n"
    "File 'in/povinc/bad.inc' line 2: Parse Error: Expected 'numeric expression', ;\n"
    " found instead\n"
    "Fatal error in parser: Cannot parse input.\n"
    "Render failed\n";

static const char log_scene_error[] =
    "==== [Parsing...] ==========================================================\n"
    "File 'in/scene.pov' line 4: Parse Error: No matching } in 'sphere', box found instead\n"
    "Fatal error in parser: Cannot parse input.\n"
    "Render failed\n";

static void test_parse_errors(void)
{
    int rc;
    povlog l = read_log("bad.log", log_parse_error, SCENE, INC, &rc);
    const char *want = INC "/bad.inc line 2: Parse Error: Expected 'numeric expression', ; found instead";
    const char *e = povlog_first_error(&l);
    tap_ok(rc == 0 && l.n == 2 && msg_is(&l, 0, POVLOG_ERROR, want), "parse error: an error, wrapped, in the include");
    tap_ok(e && strcmp(e, want) == 0, "parse error: the first error is the parse error, not the fatal one");
    tap_ok(msg_is(&l, 1, POVLOG_ERROR, "Fatal error in parser: Cannot parse input."), "parse error: then the fatal error");
    /* a second log appends */
    rc = povlog_read(&l, write_file("bad2.log", log_scene_error), SCENE, INC);
    tap_ok(rc == 0 && l.n == 4 && msg_is(&l, 2, POVLOG_ERROR, SCENE " line 4: Parse Error: No matching } in 'sphere', box found instead"),
           "parse error: a second log's messages appended");
    e = povlog_first_error(&l);
    tap_ok(e && strcmp(e, want) == 0, "parse error: the first error still the first log's");
    povlog_free(&l);
}

/* ---- the rules, on made-up lines ------------------------------------------------------ */

static void test_rules(void)
{
    int rc;
    povlog l = read_log("rules.log",
                        "Parse Warning: runs   of    spaces  made one\n"
                        "   and in continuations\n"
                        "File: in/scene.pov  Line: 5\n"
                        "Render failed\n"
                        "Parse Warning: after another line, no place\n"
                        " stray continuation joined\n"
                        "Render failed\n"
                        " a stray continuation after a non-message: dropped\n"
                        "Warning: a bare warning\n"
                        "Parse Error: Possible problem (awk's rule: a warning)\n"
                        "Some Thing Error in parser: an error\n"
                        "Parse Warning: 'in/scene.pov' and \"in/dir/x.inc\" but not domain/scene.pov nor "
                        "a/in/dir/y nor main_in/povinc/z\n"
                        "File 'weird' name.inc' line 3: Parse Warning: no message (a quote in the name)\n"
                        "Error: no newline at the end",
                        SCENE, INC, &rc);
    tap_ok(rc == 0 && l.n == 7, "rules: 7 messages (%d)", l.n);
    tap_ok(msg_is(&l, 0, POVLOG_WARNING, "Parse Warning: runs of spaces made one and in continuations"),
           "rules: runs of spaces made one, continuations joined");
    tap_ok(msg_is(&l, 1, POVLOG_WARNING, "Parse Warning: after another line, no place stray continuation joined"),
           "rules: a location line's place dropped by a line between");
    tap_ok(msg_is(&l, 2, POVLOG_WARNING, "Warning: a bare warning"), "rules: a bare \"Warning:\"");
    tap_ok(msg_is(&l, 3, POVLOG_WARNING, "Parse Error: Possible problem (awk's rule: a warning)"),
           "rules: \"Possible\" in the second field makes a warning, as in pov_log.awk");
    tap_ok(msg_is(&l, 4, POVLOG_ERROR, "Some Thing Error in parser: an error"), "rules: \"X Error in word:\" an error");
    tap_ok(msg_is(&l, 5, POVLOG_WARNING, "Parse Warning: '" SCENE "' and \"/home/u/my scenes/x.inc\" but not "
                                         "domain/scene.pov nor a/in/dir/y nor main_in/povinc/z"),
           "rules: link paths renamed where a path starts, not inside longer paths");
    tap_ok(msg_is(&l, 6, POVLOG_ERROR, "Error: no newline at the end"), "rules: the last line without a newline");
    tap_ok(povlog_first_error(&l) == l.msg[4].text, "rules: the first error is the first of kind error");
    povlog_free(&l);

    /* Not messages. */
    l = read_log("none.log",
                 "Render Options\n  Quality:  9\nFile: x.pov Line 5\nFile:  Line: 5x\n"
                 "ParseWarning - no colon\nPOV-Ray finished\n ignored\n", SCENE, INC, &rc);
    tap_ok(rc == 0 && l.n == 0, "rules: statistics and look-alikes are no messages (%d)", l.n);
    povlog_free(&l);
    l = read_log("loc.log", "File:  Line: 12\nParse Warning: w\n", SCENE, INC, &rc);
    tap_ok(rc == 0 && msg_is(&l, 0, POVLOG_WARNING, " line 12: Parse Warning: w"),
           "rules: \"File:  Line: 12\" (an empty name) is a location, as awk's regex has it");
    povlog_free(&l);

    l = read_log("empty.log", "", SCENE, INC, &rc);
    tap_ok(rc == 0 && l.n == 0 && povlog_first_error(&l) == NULL, "rules: an empty log: no messages");
    povlog_free(&l);
    tap_ok(povlog_read(&l, "/nonexistent/pass_grey.log", SCENE, INC) == -1 && l.n == 0, "rules: a missing log: -1");
    povlog_free(&l);
}

/* A message of 300 lines (some 20,000 characters), and a NUL byte. */
static void test_long(void)
{
    size_t cap = 32 * 1024, n = 0;
    char *log = malloc(cap), *want = malloc(cap);
    if (!log || !want)
        exit(2);
    n += (size_t)snprintf(log + n, cap - n, "File 'in/scene.pov' line 1: Parse Warning: start\n");
    int w = snprintf(want, cap, SCENE " line 1: Parse Warning: start");
    for (int i = 0; i < 300; i++) {
        n += (size_t)snprintf(log + n, cap - n, "   word%03d of a very long message that POV-Ray wrapped for us\n", i);
        w += snprintf(want + w, cap - (size_t)w, " word%03d of a very long message that POV-Ray wrapped for us", i);
    }
    povlog l = {0};
    int rc = povlog_read(&l, write_file("long.log", log), SCENE, INC);
    tap_ok(rc == 0 && l.n == 1 && strcmp(l.msg[0].text, want) == 0 && strlen(want) > 16384,
           "a message of %zu characters kept whole", strlen(want));
    povlog_free(&l);
    static const char nul[] = "Parse Warning: a\0b\n";
    rc = povlog_read(&l, write_n("nul.log", nul, sizeof nul - 1), SCENE, INC);
    tap_ok(rc == 0 && msg_is(&l, 0, POVLOG_WARNING, "Parse Warning: ab"), "a NUL byte in a log dropped");
    povlog_free(&l);
    free(log);
    free(want);
}

/* ---- the render's warnings ------------------------------------------------------------ */

#define GRAD(N, M) "Shutdown Warning: The maximum gradient found was " N ", but max_gradient of\n" \
                   " the isosurface was set to " M ". The isosurface may contain holes! Adjust\n" \
                   " max_gradient to get a proper rendering of the isosurface.\n"
#define GRAD_TEXT(N, M) "Shutdown Warning: The maximum gradient found was " N ", but max_gradient of the " \
                        "isosurface was set to " M ". The isosurface may contain holes! Adjust max_gradient " \
                        "to get a proper rendering of the isosurface."
#define OWN "File 'in/scene.pov' line 6: Parse Warning: a warning of the scene's own\n"
#define OWN_TEXT SCENE " line 6: Parse Warning: a warning of the scene's own"

static const char log_grey1[] = OWN
    "File: in/scene.pov  Line: 8\n" GRAD("1531.531", "0.500")
    "File: in/scene.pov  Line: 8\n" GRAD("2425.323", "0.500")
    "File: in/scene.pov  Line: 8\n" GRAD("17", "0.500")
    "File: in/scene.pov  Line: 9\n" GRAD("3.5", "0.500");
static const char log_scene1[] = OWN
    "File: in/scene.pov  Line: 8\n" GRAD("99.125", "0.500")
    "Fatal error in parser: not a warning\n";
static const char log_grey2[] = OWN
    "File: in/scene.pov  Line: 8\n" GRAD("12.25", "0.500")
    "File: in/scene.pov  Line: 9\n" GRAD("4", "0.500");
static const char log_fog[] = "Parse Warning: only the fog pass, 1.5.3 times\n";

static void add_pass(povlog_summary *s, const char *label, const char *name, const char *log)
{
    povlog l = {0};
    if (povlog_read(&l, write_file(name, log), SCENE, INC) || povlog_summary_add(s, label, &l)) {
        printf("# cannot read %s\n", name);
        exit(2);
    }
    povlog_free(&l);
}

/* What s prints, malloc'd. */
static char *printed(const povlog_summary *s)
{
    char *text = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&text, &n);
    if (!f)
        exit(2);
    povlog_summary_print(s, f);
    fclose(f);
    return text;
}

static void test_summary(void)
{
    povlog_summary s = {0};
    char *out = printed(&s);
    tap_ok(out && strcmp(out, "") == 0, "summary: none, nothing printed");
    free(out);

    add_pass(&s, "f0001-grey", "grey1.log", log_grey1);
    add_pass(&s, "f0001-scene", "scene1.log", log_scene1);
    add_pass(&s, "f0002-grey", "grey2.log", log_grey2);
    add_pass(&s, "fog", "fog.log", log_fog);
    tap_ok(s.n == 4, "summary: 4 warnings (%d)", s.n);
    if (s.n != 4) {
        povlog_summary_free(&s);
        return;
    }
    tap_ok(strcmp(s.w[1].key, SCENE " line 8: Shutdown Warning: The maximum gradient found was #, but max_gradient "
                              "of the isosurface was set to #. The isosurface may contain holes! Adjust max_gradient "
                              "to get a proper rendering of the isosurface.") == 0,
           "summary: the key: the place (its number kept), the words' numbers '#'");
    tap_ok(strcmp(s.w[1].text, SCENE " line 8: " GRAD_TEXT("1531.531", "0.500")) == 0, "summary: the first one's text");
    tap_ok(strcmp(s.w[0].passes, "grey, scene") == 0 && s.w[0].most == 1,
           "summary: a warning of two passes, the frame prefixes removed, each pass once (%s)", s.w[0].passes);
    tap_ok(strcmp(s.w[1].passes, "grey, scene") == 0 && s.w[1].most == 3,
           "summary: the same warning with other numbers: one, most 3 times in a pass (%d)", s.w[1].most);
    tap_ok(strcmp(s.w[2].passes, "grey") == 0 && s.w[2].most == 1,
           "summary: another line, another warning; once in each of two frames' grey is once a pass (%d)", s.w[2].most);
    tap_ok(strcmp(s.w[3].key, "Parse Warning: only the fog pass, #.# times") == 0 && strcmp(s.w[3].passes, "fog") == 0,
           "summary: '1.5.3' is two numbers; a label \"fog\" is no frame prefix (%s)", s.w[3].key);

    out = printed(&s);
    const char *want =
        "render: POV-Ray warns (passes grey, scene): " OWN_TEXT "\n"
        "render: POV-Ray warns (passes grey, scene; 3 times in a pass, the first shown): " SCENE " line 8: "
        GRAD_TEXT("1531.531", "0.500") "\n"
        "render: POV-Ray warns (pass grey): " SCENE " line 9: " GRAD_TEXT("3.5", "0.500") "\n"
        "render: POV-Ray warns (pass fog): Parse Warning: only the fog pass, 1.5.3 times\n";
    tap_ok(out && strcmp(out, want) == 0, "summary: the printed lines, exactly");
    if (out && strcmp(out, want) != 0)
        printf("# got:\n%s", out);
    free(out);
    povlog_summary_free(&s);
    tap_ok(s.n == 0 && s.w == NULL, "povlog_summary_free empties the summary");

    /* Errors are no warnings. */
    add_pass(&s, "grey", "bad.log", log_parse_error);
    tap_ok(s.n == 0, "summary: a log of errors only adds nothing");
    povlog_summary_free(&s);
}

/* ---- iris_scene.txt ------------------------------------------------------------------- */

#define SUN "sun 1.000000000 0.950000000 0.900000000 0.000000000000 0.300000000000 -0.953939201417\n"

static int info(const char *text, sceneinfo *s, char *why, size_t whylen)
{
    return sceneinfo_read(write_file("iris_scene.txt", text), s, why, whylen);
}

static void test_scene_good(void)
{
    sceneinfo s;
    char why[256] = "";
    int rc = info(SUN "gamma 2.200000000\nencoding 4.000000000000 42.000000000 -1\nwater 0.000000000 1\n",
                  &s, why, sizeof why);
    tap_ok(rc == 0 && s.has_sun && s.sun_rgb[0] == 1 && s.sun_rgb[1] == 0.95 && s.sun_rgb[2] == 0.9,
           "sceneinfo: a good file's sun colour (%d %s)", rc, why);
    tap_ok(s.sun_dir[0] == 0 && s.sun_dir[1] == 0.3 && s.sun_dir[2] == -0.953939201417 && sceneinfo_sun_height(&s) == 0.3,
           "sceneinfo: the direction to the sun, its height the 6th field");
    tap_ok(s.has_gamma && s.gamma == 2.2, "sceneinfo: gamma");
    tap_ok(s.has_encoding && s.encoding[0] == 4 && s.encoding[1] == 42 && s.encoding[2] == -1, "sceneinfo: encoding");
    tap_ok(s.water == 1, "sceneinfo: water with its reflection rainbow");
    tap_ok(!s.has_polarizer, "sceneinfo: no polarizer line, no polarizer");
    rc = info(SUN "polarizer -30.5\npolarizer 10\n", &s, why, sizeof why);
    tap_ok(rc == 0 && s.has_polarizer && s.polarizer_deg == -30.5, "sceneinfo: the scene's Iris_Polarizer, the first line counting (%s)", why);
    tap_ok(!s.has_sunlight, "sceneinfo: no sunlight line, no natural sunlight");
    rc = info(SUN "sunlight 1.5\nsunlight 30\n", &s, why, sizeof why);
    tap_ok(rc == 0 && s.has_sunlight && s.sunlight_deg == 1.5, "sceneinfo: natural sunlight 1.5 deg high, the first line counting (%s)", why);

    rc = info(SUN "water\t0.5  0\n", &s, why, sizeof why);
    tap_ok(rc == 0 && s.water == 0 && s.has_sun, "sceneinfo: water without its rainbow (flag 0), tabs between fields");
    tap_ok(!s.has_gamma && s.gamma == 1 && !s.has_encoding, "sceneinfo: no gamma line: gamma 1");
    rc = info(SUN "water 0 0\nwater 1 1\n", &s, why, sizeof why);
    tap_ok(rc == 0 && s.water == 1, "sceneinfo: any water line with flag 1");
    rc = info("sun 1. .5 +2e-3 1E+2 -0.5 0\ngamma 0\ngamma 3\n", &s, why, sizeof why);
    tap_ok(rc == 0 && s.sun_rgb[0] == 1 && s.sun_rgb[1] == 0.5 && s.sun_rgb[2] == 0.002 && s.sun_dir[0] == 100 &&
               sceneinfo_sun_height(&s) == -0.5 && s.gamma == 0,
           "sceneinfo: numbers as awk's regex (1. .5 +2e-3 1E+2); the first gamma line counts (%s)", why);

    rc = info("sun 2 2 2 1 0 0\n" SUN, &s, why, sizeof why);
    tap_ok(rc == 0 && s.sun_rgb[0] == 2 && s.sun_dir[0] == 1 && sceneinfo_sun_height(&s) == 0,
           "sceneinfo: the first sun line counts, as scene_line's awk has it");
    rc = info("", &s, why, sizeof why);
    tap_ok(rc == 0 && !s.has_sun && s.gamma == 1 && !s.water, "sceneinfo: an empty file: no sun, gamma 1");
    snprintf(path, sizeof path, "%s/nothing/iris_scene.txt", tmp);
    rc = sceneinfo_read(path, &s, why, sizeof why);
    tap_ok(rc == 1 && !s.has_sun && s.gamma == 1, "sceneinfo: a missing file: 1");
    rc = sceneinfo_read(tmp, &s, why, sizeof why);
    tap_ok(rc == -1 && strncmp(why, "cannot be read", 14) == 0, "sceneinfo: a folder: -1 (%s)", why);
}

/* TEXT is damaged, with the reason WANT. */
static void damaged(const char *text, const char *want, const char *what)
{
    sceneinfo s;
    char why[256] = "";
    int rc = info(text, &s, why, sizeof why);
    tap_ok(rc == -1 && strcmp(why, want) == 0 && !s.has_sun && s.gamma == 1 && !s.water,
           "sceneinfo: %s: -1, \"%s\"", what, why);
}

static void test_scene_damaged(void)
{
    damaged(SUN "garbage here\n", "line 2: unknown line 'garbage'", "a garbage line");
    damaged(SUN "\n", "line 2: an empty line", "an empty line");
    damaged("sun 1 1 1 0 1\n", "line 1: 'sun' takes 6 numbers, not 5", "a sun line short of a number");
    damaged(SUN "gamma 1 2\n", "line 2: 'gamma' takes 1 number, not 2", "a gamma line with 2 numbers");
    damaged("encoding 4 42 1 1 1 1 1 1 1 1\n", "line 1: 'encoding' takes 3 numbers, not 10", "a long encoding line");
    damaged("water 1\n", "line 1: 'water' takes 2 numbers, not 1", "a water line without its flag");
    damaged("polarizer\n", "line 1: 'polarizer' takes 1 number, not 0", "a polarizer line without its angle");
    damaged("polarizer 1e7\n", "line 1: the polarizer's angle is beyond 1e6 deg", "a polarizer angle beyond 1e6 deg");
    damaged("sunlight 91\n", "line 1: the sunlight's elevation is beyond -90..90 deg", "a sunlight elevation of 91 deg");
    damaged("sunlight\n", "line 1: 'sunlight' takes 1 number, not 0", "a sunlight line without its elevation");
    damaged("sun nan 1 1 0 1 0\n", "line 1: 'nan' is not a number", "\"nan\"");
    damaged("sun 1 1 1 0 inf 0\n", "line 1: 'inf' is not a number", "\"inf\"");
    damaged("sun 1 1 1 0 0x1p0 0\n", "line 1: '0x1p0' is not a number", "hex");
    damaged("gamma .\n", "line 1: '.' is not a number", "\".\"");
    damaged("gamma 1e\n", "line 1: '1e' is not a number", "\"1e\"");
    damaged("gamma 1,5\n", "line 1: '1,5' is not a number", "a decimal comma");
    damaged("gamma 1\r\n", "line 1: '1?' is not a number", "a carriage return (awk's fields keep it)");
    damaged("gamma 1e999\n", "line 1: '1e999' is out of range", "a number too large");
    damaged("sun 1 -0.1 1 0 1 0\n", "line 1: the sun's colour is negative", "a negative colour");
    damaged("sun 1 1 1 0 0 -0\n", "line 1: the direction to the sun is 0", "a zero direction");
    damaged("sun 1 1 1 0 1 0\nwater 0 1\nSun 1 1 1 0 1 0\n", "line 3: unknown line 'Sun'", "a later damaged line");
    damaged("sun 1 1 1 0 1 0\n\xff\x01 1\n", "line 2: unknown line '?\?'", "bytes shown as '?'");

    static const char nul[] = "gamma 1\0 2\n";
    sceneinfo s;
    char why[16];
    int rc = sceneinfo_read(write_n("iris_scene.txt", nul, sizeof nul - 1), &s, why, sizeof why);
    tap_ok(rc == -1 && strcmp(why, "line 1: a NUL b") == 0, "sceneinfo: a NUL byte, the reason cut to its buffer (%s)", why);
}

/* Iris_Bow_Where's #debug line, wrapped as POV-Ray wraps it, beside a warning: one note,
 * joined, printed as "render: iris.inc: ...", and not a warning nor an error. */
static const char log_note[] =
    "==== [Parsing...] ==========================================================\n"
    "iris.inc: Iris_Bow_Where: the antisolar point is 27.4 deg below and 46.6 deg\n"
    " left of the view's centre (52.4 deg from the view's direction, pixel (9.0,\n"
    " 110.6)\n"
    " in the view); primary (41.9 deg) in view, 36 % of its circle; secondary (51.2\n"
    " deg) in view, 35 % of its circle\n"
    "File 'in/scene.pov' line 9: Parse Warning: New instance of assumed_gamma ignored\n"
    "----------------------------------------------------------------------------\n";

static void test_note(void)
{
    int rc;
    povlog l = read_log("note.log", log_note, SCENE, INC, &rc);
    const char *want = "iris.inc: Iris_Bow_Where: the antisolar point is 27.4 deg below and 46.6 deg left of the "
                       "view's centre (52.4 deg from the view's direction, pixel (9.0, 110.6) in the view); primary "
                       "(41.9 deg) in view, 36 % of its circle; secondary (51.2 deg) in view, 35 % of its circle";
    tap_ok(rc == 0 && l.n == 2 && msg_is(&l, 0, POVLOG_NOTE, want) && l.msg[1].kind == POVLOG_WARNING &&
               povlog_first_error(&l) == NULL,
           "iris.inc's #debug line: one note, its wrapped lines joined, the warning after it kept, no error");
    char out[1024] = "";
    FILE *f = tmpfile();
    if (f) {
        povlog_notes_print(&l, f);
        rewind(f);
        if (!fgets(out, sizeof out, f))
            out[0] = 0;
        fclose(f);
    }
    tap_ok(strncmp(out, "render: iris.inc: Iris_Bow_Where: ", 34) == 0 && strstr(out, "35 % of its circle\n"),
           "the note printed as one line: %s", out);
    povlog_summary s = {0};
    povlog_summary_add(&s, "scene", &l);
    tap_ok(s.n == 1, "the summary of warnings leaves the note out (%d warnings)", s.n);
    povlog_summary_free(&s);
    povlog_free(&l);
}

/* A scene pass's log, read once for its facts: the version, a mesh camera across a wrap. */
static void test_facts(void)
{
    povlog_facts f;
    int rc = povlog_facts_read(write_file("facts.log",
                                          "Persistence of Vision(tm) Ray Tracer Version 3.7.0.10.unofficial (g++ @\n"
                                          " x86_64-pc-linux-gnu)\n"
                                          "This rendering uses the following experimental\n"
                                          "  feature(s): mesh   camera.\n"),
                               &f);
    tap_ok(rc == 0 && !strcmp(f.version, "3.7.0.10.unofficial") && f.mesh_camera,
           "facts: POV-Ray's version (%s) and a mesh camera named across a wrapped line", f.version);
    rc = povlog_facts_read(write_file("facts2.log", "POV-Ray finished\nfeature(s): mesh camera\n"), &f);
    tap_ok(rc == 0 && !*f.version && !f.mesh_camera, "facts: no version said, and 'mesh camera' without the "
           "experimental features' line is none");
    tap_ok(povlog_facts_read("/nonexistent/pass_scene.log", &f) == -1 && !*f.version && !f.mesh_camera,
           "facts: a missing log says nothing (-1)");
}

int main(void)
{
    if (!mkdtemp(tmp)) {
        perror("mkdtemp");
        return 2;
    }
    test_cliche();
    test_rainbow();
    test_iso();
    test_parse_errors();
    test_rules();
    test_long();
    test_summary();
    test_facts();
    test_note();
    test_scene_good();
    test_scene_damaged();
    char cmd[sizeof tmp + 16];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0)
        printf("# cannot remove %s\n", tmp);
    return tap_done();
}
