/* test_driver_args.c — iris's settings (driver/opt.c) and its command line and INI files
 * (driver/args.c): POV-Ray's switches and keys, what iris reads, passes on, refuses and
 * drops, every setting's type check, long options, and the lists made from the table. */
#define _POSIX_C_SOURCE 200809L
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../../driver/args.h"
#include "../../driver/opt.h"
#include "../lib/tap.h"

#define ERRLEN 512

static char err[ERRLEN];
static char tmpdir[] = "/tmp/iris_args_XXXXXX";

/* args_parse over the words given (NULL-terminated), into a fresh A. */
static int vparse(args *a, va_list ap)
{
    char *argv[64];
    int n = 0;
    argv[n++] = "iris";
    for (char *s; n < 63 && (s = va_arg(ap, char *));)
        argv[n++] = s;
    argv[n] = NULL;
    err[0] = '\0';
    args_init(a);
    return args_parse(a, n, argv, err, sizeof err);
}

static int parse(args *a, ...)
{
    va_list ap;
    va_start(ap, a);
    int rc = vparse(a, ap);
    va_end(ap);
    return rc;
}

/* Parsing the words fails (2) with a one-line reason holding WANT. */
static int refused(const char *want, ...)
{
    args a;
    va_list ap;
    va_start(ap, want);
    int rc = vparse(&a, ap);
    va_end(ap);
    args_free(&a);
    int ok = rc == 2 && strstr(err, want) && !strchr(err, '\n');
    if (!ok)
        printf("# rc %d, err '%s', wanted '%s'\n", rc, err, want);
    return ok;
}

/* Parsing the words succeeds and setting id reads WANT. */
static int gives(int id, const char *want, ...)
{
    args a;
    va_list ap;
    va_start(ap, want);
    int rc = vparse(&a, ap);
    va_end(ap);
    int ok = rc == 0 && !strcmp(a.opt.text[id], want);
    if (!ok)
        printf("# rc %d, err '%s', got '%s', wanted '%s'\n", rc, err, rc ? "" : a.opt.text[id], want);
    args_free(&a);
    return ok;
}

static char *tmp_file(const char *name, const char *text)
{
    size_t n = strlen(tmpdir) + strlen(name) + 2;
    char *path = malloc(n);
    if (!path)
        abort();
    snprintf(path, n, "%s/%s", tmpdir, name);
    FILE *f = fopen(path, "w");
    if (!f || fputs(text, f) < 0 || fclose(f))
        abort();
    return path;
}

static int list_is(const args_list *l, const char *const *want, int n)
{
    if (l->n != n)
        return 0;
    for (int i = 0; i < n; i++)
        if (strcmp(l->v[i], want[i]))
            return 0;
    return 1;
}

static void test_pov_command_line(void)
{
    args a;
    int rc = parse(&a, "+Iscenes/meadow.pov", "+W320", "+H240", "+A0.3", NULL);
    tap_ok(rc == 0, "POV-Ray's command line parses");
    tap_ok(!strcmp(a.opt.text[OPT_SCENE], "scenes/meadow.pov") && a.opt.given[OPT_SCENE], "+I sets the scene");
    tap_ok(!strcmp(a.opt.text[OPT_WIDTH], "320") && a.opt.num[OPT_WIDTH] == 320, "+W320 sets the width");
    tap_ok(!strcmp(a.opt.text[OPT_HEIGHT], "240") && a.opt.num[OPT_HEIGHT] == 240, "+H240 sets the height");
    tap_ok(!strcmp(a.opt.text[OPT_ANTIALIAS], "0.3") && a.opt.given[OPT_ANTIALIAS], "+A0.3 sets the threshold");
    tap_ok(a.pov.n == 0 && a.declares.n == 0 && a.libs.n == 0, "nothing passed on");
    tap_ok(!a.opt.given[OPT_MODE] && !strcmp(a.opt.text[OPT_MODE], "fast"), "the rest keep their defaults");
    args_free(&a);

    rc = parse(&a, "+iscenes/meadow.pov", "+w320", "+h240", "+a0.2", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_SCENE], "scenes/meadow.pov") && a.opt.num[OPT_WIDTH] == 320 &&
               a.opt.num[OPT_HEIGHT] == 240 && !strcmp(a.opt.text[OPT_ANTIALIAS], "0.2"),
           "lowercase switches are the same");
    args_free(&a);

    rc = parse(&a, "-W100", "-H50", NULL);
    tap_ok(rc == 0 && a.opt.num[OPT_WIDTH] == 100 && a.opt.num[OPT_HEIGHT] == 50, "-W and -H set the size too");
    args_free(&a);

    rc = parse(&a, "scenes/meadow.pov", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_SCENE], "scenes/meadow.pov"), "a .pov argument is the scene");
    args_free(&a);
    rc = parse(&a, "My Scene.POV", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_SCENE], "My Scene.POV"), ".POV in any case is the scene");
    args_free(&a);
    rc = parse(&a, "Input_File_Name=a.pov", "input_file_name=\"b c.pov\"", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_SCENE], "b c.pov"), "Input_File_Name= (any case, quoted) sets the scene");
    args_free(&a);
    rc = parse(&a, "Width=800", "HEIGHT=600", NULL);
    tap_ok(rc == 0 && a.opt.num[OPT_WIDTH] == 800 && a.opt.num[OPT_HEIGHT] == 600, "Width= Height=");
    args_free(&a);
}

static void test_output(void)
{
    args a;
    int rc = parse(&a, "+Oout/x.png", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], "out") && !strcmp(a.opt.text[OPT_NAME], "x"),
           "+Oout/x.png: out and name");
    args_free(&a);
    rc = parse(&a, "+Ox.png", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], ".") && !strcmp(a.opt.text[OPT_NAME], "x"),
           "+Ox.png: out is .");
    args_free(&a);
    rc = parse(&a, "+Orenders/sub/", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], "renders/sub") && !a.opt.given[OPT_NAME] &&
               !strcmp(a.opt.text[OPT_NAME], ""),
           "+Ofolder/ sets only out");
    args_free(&a);
    rc = parse(&a, "+O/x.tar.exr", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], "/") && !strcmp(a.opt.text[OPT_NAME], "x.tar"),
           "+O/x.tar.exr: out /, only the last extension goes");
    args_free(&a);
    rc = parse(&a, "+Oa.tga", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], ".") && !strcmp(a.opt.text[OPT_NAME], "a.tga"),
           "+Oa.tga: another extension stays in the name (a.tga.png, as povray writes)");
    args_free(&a);
    rc = parse(&a, "+Oshot.", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_NAME], "shot"), "+Oshot.: the final '.' goes");
    args_free(&a);
    rc = parse(&a, "+Iscene.pov", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], "") && !a.opt.given[OPT_OUT],
           "no +O: out unset (beside the scene, as POV-Ray)");
    args_free(&a);
    rc = parse(&a, "+Oa//b", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], "a") && !strcmp(a.opt.text[OPT_NAME], "b"),
           "+Oa//b: doubled slashes, no extension");
    args_free(&a);
    rc = parse(&a, "Output_File_Name=\"my out/the name.png\"", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_OUT], "my out") && !strcmp(a.opt.text[OPT_NAME], "the name"),
           "Output_File_Name= quoted, with spaces");
    args_free(&a);
    tap_ok(refused("+O", "+O", NULL), "+O without a path is refused");
    tap_ok(refused("NAME (--name)", "+Oout/..", NULL), "+Oout/.. gives no file name");
    tap_ok(gives(OPT_NAME, "y", "+Oout/x.png", "--name=y", NULL), "--name after +O wins");
}

static void test_antialias(void)
{
    args a;
    int rc = parse(&a, "-A", NULL);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_ANTIALIAS], "0") && a.opt.num[OPT_ANTIALIAS] == 0 && a.aa_on == 0,
           "-A: off");
    args_free(&a);
    tap_ok(gives(OPT_ANTIALIAS, "0.3", "+A", NULL), "+A alone: on at 0.3");
    tap_ok(gives(OPT_ANTIALIAS, "0.2", "-A0.2", "+A", NULL), "-A0.2 then +A: the remembered 0.2");
    tap_ok(gives(OPT_ANTIALIAS, "0", "-A0.2", NULL), "-A0.2 alone: off");
    tap_ok(gives(OPT_ANTIALIAS, "0", "+A0.1", "-A", NULL), "+A0.1 then -A: off");
    tap_ok(gives(OPT_ANTIALIAS, "0.1", "+A0.1", "-A", "+A", NULL), "+A0.1 -A +A: 0.1 again");
    tap_ok(gives(OPT_ANTIALIAS, "0", "Antialias=off", NULL), "Antialias=off");
    tap_ok(gives(OPT_ANTIALIAS, "0.3", "-A", "Antialias=on", NULL), "Antialias=on");
    tap_ok(gives(OPT_ANTIALIAS, "0", "Antialias_Threshold=0.5", NULL), "Antialias_Threshold= alone: off, as POV-Ray");
    tap_ok(gives(OPT_ANTIALIAS, "0.5", "Antialias_Threshold=0.5", "Antialias=on", NULL), "... until Antialias=on");
    tap_ok(gives(OPT_ANTIALIAS, "0", "Antialias_Threshold=0.5", "Antialias=off", NULL),
           "Antialias_Threshold then Antialias=off");
    tap_ok(gives(OPT_ANTIALIAS, "0.5", "-A", "Antialias_Threshold=0.5", "+A", NULL), "a threshold while off waits");
    tap_ok(gives(OPT_ANTIALIAS, "0.7", "--antialias=0.7", "-A", "+A", NULL), "--antialias is a threshold too");
    tap_ok(gives(OPT_ANTIALIAS, "0.3", "--antialias=0", "+A", NULL), "--antialias=0 is off, +A then 0.3");
    tap_ok(gives(OPT_ANTIALIAS, "0.2", "-A", "Iris_Antialias=0.2", NULL), "Iris_Antialias=0.2 turns it on");
    rc = parse(&a, "+W320", NULL);
    tap_ok(rc == 0 && !a.opt.given[OPT_ANTIALIAS] && a.aa_on == -1 && !strcmp(a.opt.text[OPT_ANTIALIAS], "0"),
           "no AA option: POV-Ray's default, off, not given");
    args_free(&a);
    rc = parse(&a, "--antialias=0.3", NULL);
    tap_ok(rc == 0 && a.aa_iris == 1, "--antialias: iris's (make's AA: +AM2 +R2 unless asked)");
    args_free(&a);
    rc = parse(&a, "--antialias=0.3", "+A0.2", NULL);
    tap_ok(rc == 0 && a.aa_iris == 0, "... and POV-Ray's +A after it: POV-Ray's");
    args_free(&a);
    rc = parse(&a, "+AM2", "+AG1", NULL);
    tap_ok(rc == 0 && !a.opt.given[OPT_ANTIALIAS] && a.pov.n == 2 && !strcmp(a.pov.v[0], "+AM2"),
           "+AM2 and +AG are POV-Ray's, passed on");
    args_free(&a);
    tap_ok(refused("AA (--antialias, +A) must be a number 0..3, not '5'", "+A5", NULL), "+A5 is refused");
    tap_ok(refused("AA (--antialias, +A)", "-A4", NULL), "-A4 is refused too");
    tap_ok(refused("Antialias must be on or off", "Antialias=maybe", NULL), "Antialias=maybe is refused");
}

static void test_ini(void)
{
    char *main_ini = tmp_file("scene.ini", "; Iris test settings\r\n"
                                           "\n"
                                           "   +W320 +H240   ; two switches on a line\r\n"
                                           "Width = 400\n"
                                           "Iris_Rain_Only=on\n"
                                           "iris_mode=BANDS ; a comment after\n"
                                           "Declare=Sky=rgb <0.2, 0.3, 0.9>\n"
                                           "Quality=9\n"
                                           "+I\"my scene.pov\" --ev 2\n"
                                           "-j 3 --rain-out -j5\n"
                                           "[Hi]\n"
                                           "+W1920 +H1080\n"
                                           "Iris_EV=1.5\n"
                                           "[ Lo ]\n"
                                           "+W160\n");
    args a;
    int rc = parse(&a, main_ini, NULL);
    tap_ok(rc == 0, "an INI file reads (%s)", err);
    tap_ok(a.opt.num[OPT_WIDTH] == 400 && a.opt.num[OPT_HEIGHT] == 240, "its switches, later Width wins, no section");
    tap_ok(!strcmp(a.opt.text[OPT_RAIN_ONLY], "1") && !strcmp(a.opt.text[OPT_MODE], "bands"),
           "Iris_ keys, any case, values normalized");
    tap_ok(a.declares.n == 1 && !strcmp(a.declares.v[0], "Declare=Sky=rgb <0.2, 0.3, 0.9>"),
           "Declare with spaces in its value is one option");
    tap_ok(a.pov.n == 1 && !strcmp(a.pov.v[0], "Quality=9"), "Quality=9 passed on");
    tap_ok(!strcmp(a.opt.text[OPT_SCENE], "my scene.pov"), "a quoted +I on a switch line");
    tap_ok(!strcmp(a.opt.text[OPT_EV], "2"), "--ev 2 on an INI line");
    tap_ok(!strcmp(a.opt.text[OPT_JOBS], "5") && !strcmp(a.opt.text[OPT_RAIN_OUT], "1"), "-j 3 --rain-out -j5 on an INI line");
    args_free(&a);

    size_t n = strlen(main_ini) + 8;
    char *hi = malloc(n), *lo = malloc(n), *missing = malloc(n + 8);
    if (!hi || !lo || !missing)
        abort();
    snprintf(hi, n, "%s[hi]", main_ini);
    snprintf(lo, n, "%s[Lo]", main_ini);
    snprintf(missing, n + 8, "%s[Missing]", main_ini);
    rc = parse(&a, hi, NULL);
    tap_ok(rc == 0 && a.opt.num[OPT_WIDTH] == 1920 && a.opt.num[OPT_HEIGHT] == 1080 &&
               !strcmp(a.opt.text[OPT_EV], "1.5"),
           "file.ini[hi]: that section, any case");
    tap_ok(rc == 0 && !a.opt.given[OPT_MODE] && a.pov.n == 0, "file.ini[Hi]: not the lines before it");
    args_free(&a);
    rc = parse(&a, lo, NULL);
    tap_ok(rc == 2 && strstr(err, "has no section [Lo]; it has [ Lo ]"), "[ Lo ] is not [Lo], as in POV-Ray: the message names it (%s)", err);
    args_free(&a);
    snprintf(lo, n, "%s[ lo ]", main_ini);
    rc = parse(&a, lo, NULL);
    tap_ok(rc == 0 && a.opt.num[OPT_WIDTH] == 160 && a.opt.num[OPT_HEIGHT] == 120, "file.ini[ lo ]: the section [ Lo ], its lines alone");
    args_free(&a);
    tap_ok(refused("no section [Missing]", missing, NULL), "a missing section is an error");

    tap_ok(gives(OPT_WIDTH, "400", "+W320", main_ini, NULL), "+W320 scene.ini: the INI's Width wins");
    tap_ok(gives(OPT_WIDTH, "320", main_ini, "+W320", NULL), "scene.ini +W320: +W320 wins");

    char *bad = tmp_file("bad.ini", "+W320\n\nIris_Colour=blue\n");
    tap_ok(refused("line 3: unknown Iris setting 'Iris_Colour'", bad, NULL), "an unknown Iris_ key, with its line");
    char *badval = tmp_file("badval.ini", "; x\nWidth=wide\n");
    tap_ok(refused("badval.ini line 2: W (--width, +W) must be a whole number 1..16384 (pixels), not 'wide'",
                   badval, NULL),
           "a bad value names the file and line");
    tap_ok(refused("cannot read the INI file 'nonexistent.ini'", "nonexistent.ini", NULL),
           "an unreadable INI file is named");
    tap_ok(refused("cannot read the INI file", tmpdir, NULL), "a folder as an INI file is refused");

    char *inner = tmp_file("inner.ini", "\xEF\xBB\xBF+H99\n"); /* with a UTF-8 byte order mark */
    size_t on = strlen(inner) + 16;
    char *outer_text = malloc(on);
    if (!outer_text)
        abort();
    snprintf(outer_text, on, "+W11\n%s\n", inner);
    char *outer = tmp_file("outer.ini", outer_text);
    rc = parse(&a, outer, NULL);
    tap_ok(rc == 0 && a.opt.num[OPT_WIDTH] == 11 && a.opt.num[OPT_HEIGHT] == 99, "an INI file names another (a BOM skipped)");
    args_free(&a);
    size_t ln = strlen(tmpdir) + 32;
    char *loop_text = malloc(ln);
    if (!loop_text)
        abort();
    snprintf(loop_text, ln, "%s/loop.ini\n", tmpdir);
    char *loop = tmp_file("loop.ini", loop_text);
    tap_ok(refused("more than 16 deep", loop, NULL), "INI files naming themselves stop");

    char *paths[] = {main_ini, bad, badval, inner, outer, loop};
    for (size_t i = 0; i < sizeof paths / sizeof *paths; i++) {
        unlink(paths[i]);
        free(paths[i]);
    }
    free(hi);
    free(lo);
    free(missing);
    free(outer_text);
    free(loop_text);
}

static void test_later_wins(void)
{
    tap_ok(gives(OPT_WIDTH, "200", "--width=100", "+W200", NULL), "--width then +W: +W");
    tap_ok(gives(OPT_WIDTH, "100", "+W200", "--width", "100", NULL), "+W then --width: --width");
    tap_ok(gives(OPT_WIDTH, "300", "Width=300", NULL) && gives(OPT_WIDTH, "5", "Width=300", "Iris_Width=5", NULL),
           "Width= then Iris_Width=");
    tap_ok(gives(OPT_MODE, "fast", "--mode=bands", "--mode=fast", NULL), "the last --mode");
    tap_ok(gives(OPT_SCENE, "b.pov", "a.pov", "+Ib.pov", NULL), "the last scene");
}

static void test_animation(void)
{
    args a;
    int rc = parse(&a, "+KFI1", "+KFF24", "+KI0", "+KF2.5", "+SF3", "+EF5", "+KC", NULL);
    tap_ok(rc == 0 && !strcmp(a.kfi, "1") && !strcmp(a.kff, "24") && !strcmp(a.ki, "0") && !strcmp(a.kf, "2.5") &&
               !strcmp(a.sf, "3") && !strcmp(a.ef, "5") && a.cyclic == 1,
           "+KFI +KFF +KI +KF +SF +EF +KC");
    tap_ok(a.pov.n == 0, "the animation's switches are not passed on");
    args_free(&a);
    rc = parse(&a, "+kfi2", "+kff9", "-kc", NULL);
    tap_ok(rc == 0 && !strcmp(a.kfi, "2") && !strcmp(a.kff, "9") && a.cyclic == 0, "lowercase, and -KC");
    args_free(&a);
    rc = parse(&a, "Initial_Frame=1", "Final_Frame=24", "Initial_Clock=0", "Final_Clock=1", "Subset_Start_Frame=2",
               "subset_end_frame=4", "Cyclic_Animation=on", NULL);
    tap_ok(rc == 0 && !strcmp(a.kfi, "1") && !strcmp(a.kff, "24") && !strcmp(a.ki, "0") && !strcmp(a.kf, "1") &&
               !strcmp(a.sf, "2") && !strcmp(a.ef, "4") && a.cyclic == 1,
           "the INI keys");
    args_free(&a);
    rc = parse(&a, "Cyclic_Animation=off", NULL);
    tap_ok(rc == 0 && a.cyclic == 0, "Cyclic_Animation=off");
    args_free(&a);
    rc = parse(&a, NULL);
    tap_ok(rc == 0 && !strcmp(a.kfi, "") && !strcmp(a.kff, "") && !strcmp(a.ki, "") && !strcmp(a.ef, "") &&
               a.cyclic == -1,
           "no animation: empty fields, cyclic -1");
    args_free(&a);
    rc = parse(&a, "+K0.5", NULL);
    tap_ok(rc == 0 && a.pov.n == 1 && !strcmp(a.pov.v[0], "+K0.5") && !strcmp(a.ki, ""), "+K0.5 passed on");
    args_free(&a);
    tap_ok(refused("Cyclic_Animation must be on or off", "Cyclic_Animation=sometimes", NULL),
           "Cyclic_Animation=sometimes is refused");
}

static void test_passthrough(void)
{
    args a;
    const char *want[] = {"Quality=9", "+Q9", "+UA", "+WT2", "-J", "+HIhead.inc", "+SU", "+SP8", "-", "Radiosity=on"};
    int rc = parse(&a, "Quality=9", "+Q9", "+W320", "+UA", "+WT2", "-J", "+HIhead.inc", "+SU", "+SP8", "-",
                   "Radiosity = on", NULL);
    tap_ok(rc == 0 && list_is(&a.pov, want, 10), "passed on in order, as given");
    tap_ok(a.opt.num[OPT_WIDTH] == 320, "between them +W320 is read");
    args_free(&a);
    rc = parse(&a, "Declare=Rain=2", "declare=Wind=0.5", "+Lpovinc", "Library_Path=/usr/share/povray", NULL);
    const char *decl[] = {"Declare=Rain=2", "Declare=Wind=0.5"}, *libs[] = {"povinc", "/usr/share/povray"};
    tap_ok(rc == 0 && list_is(&a.declares, decl, 2), "Declare= in order");
    tap_ok(rc == 0 && list_is(&a.libs, libs, 2), "+L and Library_Path= in order");
    args_free(&a);
    tap_ok(refused("Declare= needs Name=value", "Declare=Rain", NULL), "Declare= without a value is refused");
    tap_ok(refused("+L (Library_Path) needs a folder", "+L", NULL), "+L without a folder is refused");
    rc = parse(&a, "--declares=Declare=A=1 +KFI1  +KFF24 Quality=4 --mode bands", NULL);
    const char *da[] = {"Declare=A=1"};
    tap_ok(rc == 0 && list_is(&a.declares, da, 1) && !strcmp(a.kfi, "1") && !strcmp(a.kff, "24") && a.pov.n == 1 &&
               !strcmp(a.pov.v[0], "Quality=4") && !strcmp(a.opt.text[OPT_MODE], "bands"),
           "--declares: its words read as options");
    args_free(&a);
    rc = parse(&a, "", "+W320", "", NULL);
    tap_ok(rc == 0 && a.pov.n == 0 && a.opt.num[OPT_WIDTH] == 320, "empty words are skipped");
    args_free(&a);
}

static void test_refusals(void)
{
    const char *part = "a part of the image (+SR/+ER/+SC/+EC) cannot be composited";
    tap_ok(refused(part, "+SC0.1", NULL), "+SC refused");
    tap_ok(refused(part, "+EC0.9", NULL), "+EC refused");
    tap_ok(refused(part, "+SR10", NULL), "+SR refused");
    tap_ok(refused(part, "-er20", NULL), "-er refused");
    tap_ok(refused(part, "+S10", NULL), "+S10 (the old start row) refused");
    tap_ok(refused(part, "+E20", NULL), "+E20 refused");
    tap_ok(refused("drop 'Start_Column=0.1'", "Start_Column=0.1", NULL), "Start_Column= refused");
    tap_ok(refused(part, "End_Column=0.9", NULL), "End_Column= refused");
    tap_ok(refused(part, "start_row=1", NULL), "Start_Row= refused");
    tap_ok(refused(part, "End_Row=2", NULL), "End_Row= refused");
    const char *type = "iris writes OUT/NAME.png and .exr";
    tap_ok(refused(type, "+FT", NULL), "+FT refused");
    tap_ok(refused("drop '+FJ'", "+FJ", NULL), "+FJ refused, named");
    tap_ok(refused(type, "-FP", NULL), "-FP refused");
    tap_ok(refused(type, "+FN8x", NULL), "+FN8x refused");
    tap_ok(refused(type, "Output_File_Type=T", NULL), "Output_File_Type=T refused");
    tap_ok(refused(type, "Output_File_Type=", NULL), "Output_File_Type= refused");
    args a;
    int rc = parse(&a, "+F", "-F", "+FN", "+fn16", "+FE", "Output_File_Type=N", "Output_File_Type=e", NULL);
    tap_ok(rc == 0 && a.pov.n == 0, "PNG and EXR file types are dropped");
    args_free(&a);
    rc = parse(&a, "+D", "-D", "+D0", "Display=off", "+P", "-P", "Pause_When_Done=on", "+V", "-V", "Verbose=on",
               "+GA", "-GA", "+GFfile.txt", "-GS", "Output_to_File=on", "All_Console=off", NULL);
    tap_ok(rc == 0 && a.pov.n == 0, "display, pause, verbosity, streams dropped silently");
    args_free(&a);
}

/* opt_set: the value's check, and V unchanged after a failure. */
static int set_ok(int id, const char *text, const char *stored)
{
    opt_values v;
    opt_defaults(&v);
    char e[ERRLEN] = "";
    int ok = opt_set(&v, id, text, e, sizeof e) == 0 && !strcmp(v.text[id], stored) && v.given[id];
    if (!ok)
        printf("# %s='%s': %s\n", opt_table[id].name, text, e);
    opt_free(&v);
    return ok;
}

static int set_bad(int id, const char *text, const char *want)
{
    opt_values v;
    opt_defaults(&v);
    char e[ERRLEN] = "";
    int ok = opt_set(&v, id, text, e, sizeof e) == -1 && strstr(e, want) && !strchr(e, '\n') && !v.given[id] &&
             !strcmp(v.text[id], opt_table[id].def);
    if (!ok)
        printf("# %s='%s': '%s', wanted '%s'\n", opt_table[id].name, text, e, want);
    opt_free(&v);
    return ok;
}

static void test_types(void)
{
    const char *w = "W (--width, +W) must be a whole number 1..16384 (pixels), not '";
    tap_ok(set_ok(OPT_WIDTH, "1", "1") && set_ok(OPT_WIDTH, "16384", "16384"), "width 1 and 16384");
    tap_ok(set_bad(OPT_WIDTH, "0", w) && set_bad(OPT_WIDTH, "16385", w), "width 0 and 16385");
    tap_ok(set_bad(OPT_WIDTH, "3.5", "not '3.5'") && set_bad(OPT_WIDTH, "abc", "not 'abc'") &&
               set_bad(OPT_WIDTH, "", "not ''") && set_bad(OPT_WIDTH, " 4", "not ' 4'") &&
               set_bad(OPT_WIDTH, "99999999999999999999", "1..16384"),
           "width: not whole, text, empty, spaced, huge");
    tap_ok(set_bad(OPT_HEIGHT, "-1", "H (--height, +H) must be a whole number 1..16384"), "height -1");
    tap_ok(set_ok(OPT_ANTIALIAS, "0", "0") && set_ok(OPT_ANTIALIAS, "3", "3") && set_ok(OPT_ANTIALIAS, ".25", ".25"),
           "antialias 0, 3, .25");
    tap_ok(set_bad(OPT_ANTIALIAS, "3.01", "AA (--antialias, +A) must be a number 0..3, not '3.01'") &&
               set_bad(OPT_ANTIALIAS, "-0.1", "0..3"),
           "antialias 3.01, -0.1");
    tap_ok(set_ok(OPT_STEP, "1", "1") && set_ok(OPT_STEP, "60", "60") && set_ok(OPT_STEP, "7.5", "7.5"),
           "step 1, 60, 7.5");
    tap_ok(set_bad(OPT_STEP, "0.99", "STEP (--step) must be a number 1..60 (nm), not '0.99'") &&
               set_bad(OPT_STEP, "61", "1..60") && set_bad(OPT_STEP, "", "not ''"),
           "step 0.99, 61, empty");
    tap_ok(set_ok(OPT_PACK, "1", "1") && set_ok(OPT_PACK, "3", "3") && set_bad(OPT_PACK, "4", "PACK (--pack)") &&
               set_bad(OPT_PACK, "0", "1..3"),
           "pack 1..3");
    tap_ok(set_ok(OPT_EV, "-20", "-20") && set_ok(OPT_EV, "20", "20") && set_ok(OPT_EV, "1e1", "1e1") &&
               set_ok(OPT_EV, "+1.5", "+1.5"),
           "ev -20, 20, 1e1, +1.5");
    tap_ok(set_bad(OPT_EV, "-20.5", "EV (--ev) must be a number -20..20 (stops)") && set_bad(OPT_EV, "inf", "'inf'") &&
               set_bad(OPT_EV, "nan", "'nan'") && set_bad(OPT_EV, "0x1", "'0x1'") && set_bad(OPT_EV, "1e", "'1e'") &&
               set_bad(OPT_EV, ".", "'.'") && set_bad(OPT_EV, "1.2.3", "'1.2.3'"),
           "ev -20.5, inf, nan, hex, 1e, ., 1.2.3");
    tap_ok(set_ok(OPT_SS, "1", "1") && set_ok(OPT_SS, "8", "8") && set_bad(OPT_SS, "9", "SS (--ss) must be") &&
               set_bad(OPT_SS, "0", "1..8"),
           "ss 1..8");
    tap_ok(set_ok(OPT_JOBS, "", "") && set_ok(OPT_JOBS, "1", "1") && set_ok(OPT_JOBS, "256", "256"),
           "jobs empty (unset), 1, 256");
    tap_ok(set_bad(OPT_JOBS, "0", "JOBS (--jobs) must be a whole number 1..256") && set_bad(OPT_JOBS, "257", "257"),
           "jobs 0, 257");
    tap_ok(set_ok(OPT_FPS, "1", "1") && set_ok(OPT_FPS, "240", "240") && set_ok(OPT_FPS, "29.97", "29.97") &&
               set_bad(OPT_FPS, "0.5", "FPS (--fps) must be a number 1..240") && set_bad(OPT_FPS, "241", "241"),
           "fps 1..240");
    tap_ok(set_bad(OPT_MODE, "x", "MODE (--mode) must be fast or bands, not 'x'"), "mode x: the brief's message");
    tap_ok(set_ok(OPT_MODE, "bands", "bands") && set_ok(OPT_MODE, "Fast", "fast") && set_bad(OPT_MODE, "", "not ''") &&
               set_bad(OPT_MODE, "fas", "not 'fas'") && set_bad(OPT_MODE, "fast|bands", "not 'fast|bands'"),
           "mode: bands, Fast, empty, a prefix, the list");
    tap_ok(set_bad(OPT_FOOTPRINT, "area", "FOOTPRINT (--footprint) must be pixel, point or df3, not 'area'") &&
               set_ok(OPT_FOOTPRINT, "df3", "df3"),
           "footprint's three choices");
    tap_ok(set_ok(OPT_TONEMAP, "CLIP", "clip") && set_bad(OPT_TONEMAP, "aces", "filmic or clip"), "tonemap");
    tap_ok(set_ok(OPT_FARM, "slurm", "slurm") && set_bad(OPT_FARM, "pbs", "FARM (--farm) must be local or slurm"),
           "farm");
    const char *yes[] = {"1", "on", "ON", "true", "True", "yes", "YES"}, *no[] = {"0", "off", "Off", "false", "FALSE",
                                                                                  "no", "No"};
    int all = 1;
    for (int i = 0; i < 7; i++)
        all &= set_ok(OPT_RAIN_ONLY, yes[i], "1") && set_ok(OPT_MOVIE, no[i], "0");
    tap_ok(all, "bool spellings store 1 and 0");
    tap_ok(set_bad(OPT_RAIN_OUT, "2", "RAIN_OUT (--rain-out) must be 0 or 1") && set_bad(OPT_CYCLIC, "", "not ''") &&
               set_bad(OPT_MOVIE, "y", "not 'y'"),
           "bool 2, empty, y");
    tap_ok(set_ok(OPT_SCENE, "", "") && set_ok(OPT_FRAMES, "", "") && set_ok(OPT_TABLES, "", "") &&
               set_ok(OPT_NAME, "", "") && set_ok(OPT_OUT, "", ""),
           "empty unsets a setting whose default is empty");
    tap_ok(set_bad(OPT_ILLUMINANT, "", "ILLUMINANT (--illuminant) must not be empty") &&
               set_bad(OPT_TONEMAP, "", "TONEMAP (--tonemap) must be filmic or clip, not ''"),
           "empty refused where the default is not");
    tap_ok(set_ok(OPT_ILLUMINANT, "my sun.csv", "my sun.csv") && set_ok(OPT_FRAMES, "1-24", "1-24"), "text as given");
    tap_ok(set_bad(OPT_SCENE, "a\nb.pov", "SCENE (--scene, +I) has a line break") &&
               set_bad(OPT_FARM_OPTS, "a\rb", "line break"),
           "line breaks refused");
    tap_ok(set_bad(OPT_NAME, "a/b", "NAME (--name) must be a file name") && set_bad(OPT_NAME, "..", "'..'") &&
               set_ok(OPT_NAME, "rain bow", "rain bow"),
           "name: no folder, not ..");
    opt_values v;
    opt_defaults(&v);
    char e[ERRLEN];
    tap_ok(opt_set(&v, OPT_COUNT, "1", e, sizeof e) == -1 && opt_set(&v, -1, "1", e, sizeof e) == -1,
           "opt_set refuses ids out of the table");
    tap_ok(opt_set(&v, OPT_SS, "4", e, sizeof e) == 0 && v.num[OPT_SS] == 4 &&
               opt_set(&v, OPT_RAIN_ONLY, "yes", e, sizeof e) == 0 && v.num[OPT_RAIN_ONLY] == 1 &&
               v.num[OPT_WIDTH] == 160 && v.num[OPT_HEIGHT] == 120 && v.num[OPT_ANTIALIAS] == 0 && v.num[OPT_EV] == 0,
           "num follows text; defaults' numbers");
    opt_free(&v);
    tap_ok(opt_parse_bool("Yes") == 1 && opt_parse_bool("OFF") == 0 && opt_parse_bool("") == -1 &&
               opt_parse_bool("2") == -1,
           "opt_parse_bool");
}

static void test_long_options(void)
{
    tap_ok(gives(OPT_MODE, "bands", "--mode=bands", NULL), "--mode=bands");
    tap_ok(gives(OPT_MODE, "bands", "--mode", "bands", NULL), "--mode bands");
    tap_ok(gives(OPT_EV, "-2", "--ev", "-2", NULL), "--ev -2: a value may start with -");
    tap_ok(gives(OPT_RAIN_ONLY, "1", "--rain-only", NULL), "--rain-only alone is 1");
    tap_ok(gives(OPT_RAIN_ONLY, "0", "--rain-only", "--rain-only=off", NULL), "--rain-only=off");
    tap_ok(gives(OPT_SCENE, "x.pov", "--rain-only", "x.pov", NULL), "a bool takes no next word");
    tap_ok(gives(OPT_BANDS_DIR, "/tmp/b d", "--bands-dir", "/tmp/b d", NULL), "--bands-dir with a space");
    tap_ok(gives(OPT_FRAMES, "", "--frames=1-9", "--frames=", NULL), "--frames= unsets");
    tap_ok(refused("--mode needs a value", "--mode", NULL), "--mode at the end needs a value");
    tap_ok(refused("--mode needs a value", "--mode=bands", "--mode", NULL), "--mode last after --mode=bands");
    tap_ok(refused("MODE (--mode) must be fast or bands, not 'x'", "--mode=x", NULL), "--mode=x refused");
    args a;
    args_init(&a);
    err[0] = '\0';
    int rc = args_option(&a, "--step=7.5", NULL, err, sizeof err);
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_STEP], "7.5"), "args_option --step=7.5");
    rc = args_option(&a, "Width=abc", "x.ini line 3", err, sizeof err);
    tap_ok(rc == 2 && !strncmp(err, "x.ini line 3: W (--width, +W) must be", 37), "args_option names where");
    rc = args_option(&a, "--mode", "x.ini line 4", err, sizeof err);
    tap_ok(rc == 2 && strstr(err, "x.ini line 4: --mode needs a value"), "args_option: --mode alone");
    args_free(&a);
}

static void test_jobs(void)
{
    tap_ok(gives(OPT_JOBS, "4", "-j", "4", NULL), "-j 4");
    tap_ok(gives(OPT_JOBS, "6", "-j6", NULL), "-j6");
    tap_ok(gives(OPT_JOBS, "8", "--jobs", "8", NULL), "--jobs 8");
    tap_ok(gives(OPT_JOBS, "9", "--jobs=9", NULL), "--jobs=9");
    tap_ok(gives(OPT_JOBS, "", "-j3", "--jobs=", NULL), "--jobs= unsets");
    tap_ok(refused("-j needs a value", "-j", NULL), "-j at the end");
    tap_ok(refused("JOBS (--jobs) must be a whole number 1..256", "-j0", NULL), "-j0 refused");
    tap_ok(refused("not 'x'", "-jx", NULL), "-jx refused");
    args a;
    int rc = parse(&a, "-J", "+J0.5", NULL);
    tap_ok(rc == 0 && a.pov.n == 2 && !a.opt.given[OPT_JOBS], "-J and +J0.5 are POV-Ray's jitter");
    args_free(&a);
}

static void test_unknown_and_flags(void)
{
    tap_ok(refused("unknown option '--colour' (iris --help", "--colour", NULL), "--colour is unknown");
    tap_ok(refused("unknown option '--colour'", "--colour=red", NULL), "--colour=red names the option alone");
    tap_ok(refused("unknown option '--Iris_Mode'", "--Iris_Mode=bands", NULL), "INI keys are not long options");
    tap_ok(refused("unknown option '--'", "--", NULL), "-- alone");
    tap_ok(refused("unknown Iris setting 'Iris_Colour'", "Iris_Colour=red", NULL), "Iris_Colour= is unknown");
    tap_ok(refused("cannot read the INI file 'Iris_Mode'", "Iris_Mode", NULL), "an Iris_ word without = is a file");
    args a;
    int rc = 0, all = 1;
    for (int f = 0; f < FLAG_COUNT; f++) { /* each flag alone, by its name and its alias */
        for (int k = 0; k < 2; k++) {
            const char *w = k ? opt_flags[f].alias : opt_flags[f].name;
            if (!w)
                continue;
            rc = parse(&a, w, NULL);
            for (int g = 0; g < FLAG_COUNT; g++)
                all &= rc == 0 && a.flag[g] == (g == f);
            args_free(&a);
        }
    }
    tap_ok(all, "every flag (%d), by its name and alias, sets itself alone", FLAG_COUNT);
    rc = parse(&a, "--help", "--explain", "--plan-json", "--make-vars", "--make-args", "--readme-table", NULL);
    tap_ok(rc == 0 && a.flag[FLAG_HELP] && a.flag[FLAG_EXPLAIN] && a.flag[FLAG_PLAN_JSON] && a.flag[FLAG_MAKE_VARS] &&
               a.flag[FLAG_MAKE_ARGS] && a.flag[FLAG_README_TABLE] && !a.flag[FLAG_CACHE],
           "several flags");
    args_free(&a);
    rc = parse(&a, "-h", NULL);
    tap_ok(rc == 0 && a.flag[FLAG_HELP] && !a.flag[FLAG_EXPLAIN], "-h");
    args_free(&a);
    rc = parse(&a, "+W320", NULL);
    all = rc == 0;
    for (int g = 0; g < FLAG_COUNT; g++)
        all &= !a.flag[g];
    tap_ok(all, "no flags by default");
    args_free(&a);
}

static void test_opt_find(void)
{
    tap_ok(opt_find("rain-only") == OPT_RAIN_ONLY, "opt_find rain-only");
    tap_ok(opt_find("Iris_Rain_Only") == OPT_RAIN_ONLY && opt_find("IRIS_RAIN_ONLY") == OPT_RAIN_ONLY &&
               opt_find("iris_rain-only") == OPT_RAIN_ONLY,
           "opt_find Iris_Rain_Only in any case");
    tap_ok(opt_find("Iris_Bands_Dir") == OPT_BANDS_DIR && opt_find("bands-dir") == OPT_BANDS_DIR, "bands-dir");
    tap_ok(opt_find("rain_only") == -1 && opt_find("Rain-Only") == -1 && opt_find("nope") == -1 &&
               opt_find("Iris_") == -1 && opt_find("Iris_Nope") == -1 && opt_find("") == -1 && opt_find(NULL) == -1,
           "opt_find: -1 for the rest");
    int all = 1;
    for (int i = 0; i < OPT_COUNT; i++) {
        char key[64];
        snprintf(key, sizeof key, "Iris_%s", opt_table[i].name);
        for (char *p = key; *p; p++)
            if (*p == '-')
                *p = '_';
        all &= opt_find(opt_table[i].name) == i && opt_find(key) == i;
    }
    tap_ok(all, "every setting by both names");
}

/* What F printed, and its number of lines. */
static char *printed(void (*print)(FILE *), int *lines)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    if (!f)
        abort();
    print(f);
    fclose(f);
    *lines = 0;
    for (char *p = buf; *p; p++)
        *lines += *p == '\n';
    return buf;
}

static int count_make_vars(void)
{
    int n = 0;
    for (int i = 0; i < OPT_COUNT; i++)
        n += opt_table[i].make_var != NULL;
    return n;
}

static int starts(const char *text, const char *prefix) { return !strncmp(text, prefix, strlen(prefix)); }

static int has_line(const char *text, const char *line)
{
    size_t n = strlen(line);
    for (const char *p = text; (p = strstr(p, line)); p++)
        if ((p == text || p[-1] == '\n') && p[n] == '\n')
            return 1;
    return 0;
}

static void test_make_vars(void)
{
    int lines, vars = count_make_vars(), all = 1;
    char *t = printed(opt_print_make_vars, &lines);
    tap_ok(vars == OPT_COUNT && lines == vars, "make vars: a line per setting (%d)", lines);
    tap_ok(starts(t, "SCENE ?= scenes/rainbow.pov\nW ?= 640\nH ?= 480\nAA ?= 0.3\nOUT ?= out\nNAME ?=\n"),
           "make vars: SCENE's make default first, in table order");
    tap_ok(has_line(t, "JOBS ?=") && has_line(t, "BANDS ?=") && !strstr(t, "?= \n"),
           "make vars: empty defaults without a trailing space");
    for (int i = 0; i < OPT_COUNT; i++) {
        char want[128];
        const char *d = opt_table[i].make_def ? opt_table[i].make_def : opt_table[i].def;
        snprintf(want, sizeof want, "%s ?=%s%s", opt_table[i].make_var, *d ? " " : "", d);
        all &= has_line(t, want);
    }
    tap_ok(all, "make vars: every setting's line");
    free(t);

    t = printed(opt_print_make_args, &lines);
    /* unexport, an export a setting, IRIS_ARGS, an argument a setting */
    tap_ok(lines == 2 * vars + 2, "make args: a line per setting twice, the unexport and the definition (%d)", lines);
    tap_ok(starts(t, "unexport SCENE W H AA OUT NAME ") && has_line(t, "export IRIS_ARG_SCENE := $(value SCENE)") &&
               has_line(t, "export IRIS_ARG_OUT := $(value OUT)") && strstr(t, "IRIS_ARGS = \\\n\t--scene=\"$$IRIS_ARG_SCENE\" \\\n"),
           "make args: the settings not exported themselves, each exported unexpanded as IRIS_ARG_*, scene first");
    tap_ok(has_line(t, "\t--out=\"$$IRIS_ARG_OUT\" \\") && has_line(t, "\t--width=\"$$IRIS_ARG_W\" \\") &&
               has_line(t, "\t--mode=\"$$IRIS_ARG_MODE\" \\") && !strstr(t, "$(OUT)") && !strstr(t, "$(W)"),
           "make args: every argument from the environment, quoted, none pasted by make");
    size_t n = strlen(t), tail = strlen(" \\\n\t--declares=\"$$IRIS_ARG_DECLARES\"\n");
    tap_ok(n > tail && !strcmp(t + n - tail, " \\\n\t--declares=\"$$IRIS_ARG_DECLARES\"\n"),
           "make args: --declares last, without a backslash");
    all = 1;
    for (int i = 0; i < OPT_COUNT; i++) {
        char want[64];
        snprintf(want, sizeof want, "\t--%s=", opt_table[i].name);
        all &= !opt_table[i].make_var || strstr(t, want) != NULL;
    }
    tap_ok(all, "make args: every setting");
    free(t);
}

/* '|' not escaped with '\' in LINE. */
static int cells(const char *line, size_t n)
{
    int k = 0;
    for (size_t i = 0; i < n; i++)
        k += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
    return k;
}

static void test_readme_and_help(void)
{
    int lines, all = 1;
    char *t = printed(opt_print_readme_table, &lines);
    tap_ok(lines == OPT_COUNT + 2, "readme: header, separator and a row per setting (%d)", lines);
    tap_ok(starts(t, "| make | iris | POV-Ray | default | what |\n|---|---|---|---|---|\n| `SCENE` |"), "readme: the header");
    tap_ok(strstr(t, "| `W` | `--width` | `+W` | `640` |") && strstr(t, "| `SCENE` | `--scene` | `+I` | `scenes/rainbow.pov` |") &&
               strstr(t, "| `JOBS` | `--jobs` |  |  |"),
           "readme: make's defaults, POV-Ray's spelling");
    for (const char *p = t; *p;) {
        size_t n = strcspn(p, "\n");
        all &= cells(p, n) == 6;
        p += n + (p[n] == '\n');
    }
    tap_ok(all, "readme: every row has five cells ('|' escaped)");
    all = 1;
    for (int i = 0; i < OPT_COUNT; i++) {
        char want[64];
        snprintf(want, sizeof want, "| `--%s` |", opt_table[i].name);
        all &= strstr(t, want) != NULL;
    }
    tap_ok(all, "readme: every setting");
    free(t);

    t = printed(opt_print_help, &lines);
    tap_ok(strstr(t, "iris +Iscene.pov +W640 +H480 +A0.3 +Oout/scene.png [Declare=...] [file.ini] [--option=value]") !=
               NULL,
           "help: the POV-Ray style usage");
    tap_ok(strstr(t, "--help") && strstr(t, "--explain") && strstr(t, "--plan-json") && strstr(t, "-j N"),
           "help: the flags");
    all = 1;
    int rows = 0;
    for (int i = 0; i < OPT_COUNT; i++) {
        char want[64];
        snprintf(want, sizeof want, "\n  --%s ", opt_table[i].name);
        const char *row = strstr(t, want);
        all &= row && strstr(row + 1, opt_table[i].help) && strchr(row + 1, '\n') > strstr(row + 1, opt_table[i].help);
        rows += row != NULL;
    }
    tap_ok(all && rows == OPT_COUNT, "help: a row per setting with its help (%d)", rows);
    free(t);
    all = 1;
    for (int i = 0; i < OPT_COUNT; i++)
        all &= opt_table[i].help && *opt_table[i].help && !strchr(opt_table[i].help, '\n') &&
               opt_table[i].name && opt_table[i].def;
    tap_ok(all, "every setting has a name, a default and a one-line help");
}

/* INI syntax as POV-Ray 3.7 parses it (processoptions.cpp's ParseFile). */
static void test_pov_ini(void)
{
    char *f = tmp_file("pov.ini", "# a hash comment\n"
                                  "+W96 +H72 # switches, then a comment\n"
                                  "Antialias = \"on\" ; spaces about '='\n"
                                  "Library_Path=/tmp/a, /tmp/b\n"
                                  "Output_File_Name=my shot.png ; an unquoted path with a space\n"
                                  "[320x240, AA 0.3]\n"
                                  "Width=320\n");
    args a;
    int rc = parse(&a, f, NULL);
    tap_ok(rc == 0 && a.opt.num[OPT_WIDTH] == 96 && a.opt.num[OPT_HEIGHT] == 72, "'#' comments, two switches a line");
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_ANTIALIAS], "0.3"), "Antialias = \"on\": POV-Ray's 0.3");
    tap_ok(rc == 0 && a.libs.n == 2 && !strcmp(a.libs.v[0], "/tmp/a") && !strcmp(a.libs.v[1], "/tmp/b"),
           "Key=a, b: two options");
    tap_ok(rc == 0 && !strcmp(a.opt.text[OPT_NAME], "my shot"), "an unquoted value with a space, to its comment");
    args_free(&a);
    size_t n = strlen(f) + 40;
    char *q = malloc(n);
    if (!q)
        abort();
    snprintf(q, n, "\"%s[320x240, AA 0.3]\"", f);
    tap_ok(gives(OPT_WIDTH, "320", q, NULL), "\"file.ini[Section]\" quoted, as POV-Ray's documentation writes it");
    snprintf(q, n, "%s[320x240, AA 0.3", f);
    tap_ok(refused("opens a section ('[') it does not close", q, NULL), "an unclosed section is refused");
    free(q);
    char *sl = tmp_file("slash.ini", "// not a comment\nWidth=8\n");
    tap_ok(refused("slash.ini line 1: '//' starts no comment", sl, NULL), "'//' is refused, as povray refuses it");
    char *bad = tmp_file("badkv.ini", "Width=\"8\n");
    tap_ok(refused("badkv.ini line 1: Width's value opens a quote", bad, NULL), "an unclosed quote is refused");
    tap_ok(refused("opens a quote", "\"x.ini", NULL), "an unclosed quote on the command line is refused");
    free(f);
    free(sl);
    free(bad);
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    test_pov_command_line();
    test_output();
    test_antialias();
    test_ini();
    test_pov_ini();
    test_later_wins();
    test_animation();
    test_passthrough();
    test_refusals();
    test_types();
    test_long_options();
    test_jobs();
    test_unknown_and_flags();
    test_opt_find();
    test_make_vars();
    test_readme_and_help();
    rmdir(tmpdir);
    return tap_done();
}
