/* test_driver_record.c — driver/record.c with strace.c and hash.c: a step's record from an
 * strace log (reads, absent paths, writes, O_DIRECTORY, interrupted calls, the system's
 * files, paths through the working folder's links), why a step must run again in
 * record.h's order, escaping, SHA-256 against published vectors, the hash cache, a real
 * strace run, and rec_why's speed on a pass's worth of files. Fixtures live in a mkdtemp folder:
 *
 *   ROOT/src/   scene.pov inc.inc "sp ace\n\\é.inc"   (in/scene.pov, in/dir)
 *   ROOT/tables/ t.inc many/f00.inc..f59.inc          (in/tables)
 *   ROOT/lib/   abs.inc written.txt creat.txt plugin.so   (absolute paths)
 *   ROOT/outside.inc ROOT/catme.txt
 *   ROOT/work/  the working folder: in/ (links), povray.ini, pass.exr, pass.rec */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../../driver/hash.h"
#include "../../driver/record.h"
#include "../lib/tap.h"

static char root[PATH_MAX];
static const char weird[] = "sp ace\n\\\xc3\xa9.inc";
static int last_rc;

/* ---- fixtures --------------------------------------------------------------------------- */

static void bail(const char *what)
{
    printf("Bail out! %s: %s\n", what, strerror(errno));
    exit(1);
}

/* ROOT + "/" + the formatted path, in one of a ring of buffers. */
static const char *P(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static const char *P(const char *fmt, ...)
{
    static char ring[32][PATH_MAX * 2];
    static int next;
    char *b = ring[next++ % 32];
    int n = snprintf(b, PATH_MAX, "%s/", root);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b + n, sizeof ring[0] - (size_t)n, fmt, ap);
    va_end(ap);
    return b;
}

static void put(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, n, f) != n || fclose(f))
        bail(path);
}

static void puts_file(const char *path, const char *text) { put(path, text, strlen(text)); }

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 16, len = 0, got;
    char *b = malloc(cap + 1);
    while (b && (got = fread(b + len, 1, cap - len, f)) > 0)
        if ((len += got) == cap)
            b = realloc(b, (cap *= 2) + 1);
    fclose(f);
    if (!b)
        bail("out of memory");
    b[len] = '\0';
    if (n)
        *n = len;
    return b;
}

/* The SHA-256 of a text, as the record should have it (by the in-memory hash). */
static const char *hash_of(const char *text)
{
    static char ring[8][HASH_HEX];
    static int next;
    char *h = ring[next++ % 8];
    if (hash_mem(text, strlen(text), h))
        bail("hash_mem");
    return h;
}

/* One strace line: PREFIX "PATH in hex" SUFFIX. */
static void op(FILE *t, const char *prefix, const char *path, const char *suffix)
{
    fputs(prefix, t);
    putc('"', t);
    for (const unsigned char *p = (const unsigned char *)path; *p; p++)
        fprintf(t, "\\x%02x", *p);
    putc('"', t);
    fputs(suffix, t);
    putc('\n', t);
}

static void mkdir_or_bail(const char *path)
{
    if (mkdir(path, 0777))
        bail(path);
}

static void link_or_bail(const char *target, const char *path)
{
    if (symlink(target, path))
        bail(path);
}

static void make_tree(void)
{
    strcpy(root, "/tmp/iris_record_XXXXXX");
    if (!mkdtemp(root))
        bail("mkdtemp");
    const char *dirs[] = {"src", "tables", "tables/many", "lib", "work", "work/in", "work2"};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++)
        mkdir_or_bail(P("%s", dirs[i]));
    puts_file(P("src/scene.pov"), "#include \"inc.inc\"\nsphere { 0, 1 }\n");
    puts_file(P("src/inc.inc"), "#declare A = 1;\n");
    puts_file(P("src/%s", weird), "weird\n");
    puts_file(P("tables/t.inc"), "#declare T = 2;\n");
    puts_file(P("lib/abs.inc"), "#declare B = 3;\n");
    puts_file(P("lib/written.txt"), "written\n");
    puts_file(P("lib/creat.txt"), "creat\n");
    puts_file(P("lib/plugin.so"), "not really a library\n");
    puts_file(P("outside.inc"), "outside\n");
    puts_file(P("catme.txt"), "cat me\n");
    puts_file(P("work/povray.ini"), "; probe\n");
    puts_file(P("work/pass.exr"), "image v1");
    puts_file(P("work2/out.txt"), "out");
    char big[16384];
    for (int i = 0; i < 60; i++) {
        memset(big, 'a' + i % 26, sizeof big);
        put(P("tables/many/f%02d.inc", i), big, sizeof big);
    }
    puts_file(P("lib/future.inc"), "from the future\n");
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    struct timespec ahead[2] = {{t.tv_sec + 86400, 0}, {t.tv_sec + 86400, 0}};
    if (utimensat(AT_FDCWD, P("lib/future.inc"), ahead, 0))
        bail("utimensat");
    link_or_bail("../../src/scene.pov", P("work/in/scene.pov"));
    link_or_bail(P("src"), P("work/in/dir"));
    link_or_bail(P("tables"), P("work/in/tables"));
}

/* The hand-written log of one pass: every kind of line record.c must read or skip. */
static void make_trace(void)
{
    FILE *t = fopen(P("trace.log"), "w");
    if (!t)
        bail("trace.log");
    /* system files, by where the system keeps them (a library is not one: plugin.so below) */
    const char *sys[] = {"/etc/ld.so.cache", "/usr/lib/locale/C.utf8/LC_CTYPE",
                         "/usr/lib/x86_64-linux-gnu/gconv/gconv-modules.cache", "/proc/self/maps", "/dev/urandom",
                         "/etc/localtime", "/usr/share/locale/locale.alias"};
    for (size_t i = 0; i < sizeof sys / sizeof sys[0]; i++)
        op(t, "100 openat(AT_FDCWD, ", sys[i], ", O_RDONLY|O_CLOEXEC) = 3");
    op(t, "100 openat(AT_FDCWD, ", "povray.ini", ", O_RDONLY) = 3");
    op(t, "100 openat(AT_FDCWD, ", P("work/povray.ini"), ", O_RDONLY) = 3");
    op(t, "100 openat(AT_FDCWD, ", "in/scene.pov", ", O_RDONLY) = 4");
    op(t, "100 openat(AT_FDCWD, ", "in/scene.pov", ", O_RDONLY) = 4");
    op(t, "100 openat(AT_FDCWD, ", P("lib/plugin.so"), ", O_RDONLY|O_CLOEXEC) = 3");
    op(t, "100 openat(AT_FDCWD, ", "in/dir/inc.inc", ", O_RDONLY <unfinished ...>");
    op(t, "101 openat(AT_FDCWD, ", P("lib/abs.inc"), ", O_RDONLY) = 5");
    op(t, "102 openat(AT_FDCWD, ", "in/tables/gone.inc", ", O_RDONLY <unfinished ...>");
    fputs("100 <... openat resumed>) = 6\n", t);
    fputs("102 <... openat resumed>) = -1 ENOENT (No such file or directory)\n", t);
    op(t, "100 openat(AT_FDCWD, ", P("lib/nothere.inc"), ", O_RDONLY) = -1 ENOENT (No such file or directory)");
    op(t, "100 openat(AT_FDCWD, ", P("src"), ", O_RDONLY|O_NONBLOCK|O_CLOEXEC|O_DIRECTORY) = 7");
    op(t, "100 openat(AT_FDCWD, ", P("lib/nodir"), ", O_RDONLY|O_CLOEXEC|O_DIRECTORY) = -1 ENOENT (No such file or directory)");
    op(t, "100 open(", P("lib"), ", O_RDONLY) = 7");
    op(t, "100 openat(AT_FDCWD, ", P("lib/written.txt"), ", O_RDONLY) = 8");
    op(t, "100 openat(AT_FDCWD, ", P("lib/written.txt"), ", O_WRONLY|O_CREAT|O_TRUNC, 0666) = 8");
    op(t, "100 creat(", P("lib/creat.txt"), ", 0644) = 9");
    op(t, "100 open(", P("lib/creat.txt"), ", O_RDONLY) = 9");
    op(t, "100 open(", ".//in/tables/t.inc", ", O_RDONLY|O_LARGEFILE) = 10");
    char w[64];
    snprintf(w, sizeof w, "in/dir/%s", weird);
    op(t, "100 openat(AT_FDCWD, ", w, ", O_RDONLY) = 11");
    op(t, "100 openat(AT_FDCWD, ", "in/unknown/x.inc", ", O_RDONLY) = 12");
    op(t, "100 openat(AT_FDCWD, ", "../outside.inc", ", O_RDONLY) = 13");
    op(t, "100 openat(AT_FDCWD, ", "sub/../x.inc", ", O_RDONLY) = 14");
    op(t, "100 openat(AT_FDCWD, ", P("lib/denied.inc"), ", O_RDONLY) = -1 EACCES (Permission denied)");
    op(t, "100 openat(5, ", "../catme.txt", ", O_RDONLY) = 15");
    op(t, "103 openat(AT_FDCWD, ", P("lib/never.inc"), ", O_RDONLY <unfinished ...>");
    op(t, "100 openat(AT_FDCWD, ", "pass.exr", ", O_WRONLY|O_CREAT|O_TRUNC, 0666) = 16");
    fputs("100 +++ exited with 0 +++\n", t);
    if (fclose(t))
        bail("trace.log");
}

static void make_key(rec_key *k, const char *size, const char *extra)
{
    rec_key_add(k, "povray", "3.7.0.10 unix");
    rec_key_add(k, "size", size);
    rec_key_add(k, "options", "+A0.3 Declare=X=1");
    if (extra)
        rec_key_add(k, extra, "1");
}

static strace_link links[3];

static void make_links(void)
{
    static char a[PATH_MAX], b[PATH_MAX], c[PATH_MAX];
    snprintf(a, sizeof a, "%s", P("src/scene.pov"));
    snprintf(b, sizeof b, "%s", P("src"));
    snprintf(c, sizeof c, "%s/", P("tables"));    /* a trailing slash is not doubled */
    links[0] = (strace_link){"scene.pov", a};
    links[1] = (strace_link){"dir", b};
    links[2] = (strace_link){"tables", c};
}

static struct timespec now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    return t;
}

/* A start after every edit so far: no file counts as changed while the step ran. */
/* A render's start a second after every edit so far (whole seconds from now could be
 * within the file times' stamping lag, which counts as changed while it rendered). */
static struct timespec after_edits(void)
{
    struct timespec t = now();
    t.tv_sec += 1;
    return t;
}

static const char *record_path(void) { return P("work/pass.rec"); }
static const char *image_path(void) { return P("work/pass.exr"); }

static int write_pass(const rec_key *k, struct timespec start, char *err, size_t errlen)
{
    static char image[PATH_MAX];
    snprintf(image, sizeof image, "%s", image_path());
    const char *outs[] = {image};
    return rec_write(record_path(), k, P("trace.log"), P("work"), links, 3, outs, 1, start, err, errlen);
}

/* Why the pass must render, or "" (last_rc: rec_why's return). */
static const char *why_of(const rec_key *k, const char *below)
{
    static char why[4096];
    static char image[PATH_MAX];
    snprintf(image, sizeof image, "%s", image_path());
    const char *outs[] = {image};
    last_rc = rec_why(record_path(), k, outs, 1, below, why, sizeof why);
    return last_rc ? why : "";
}

static int says(const rec_key *k, const char *below, const char *expect)
{
    const char *got = why_of(k, below);
    int ok = last_rc == (expect[0] != '\0') && !strcmp(got, expect);
    if (!ok)
        printf("# expected \"%s\", got \"%s\" (rc %d)\n", expect, got, last_rc);
    return ok;
}

/* ---- escaping and hashing --------------------------------------------------------------- */

static void test_escape(void)
{
    char out[256], back[256];
    int rc = rec_escape("a b\\\n\xc3\xa9", out, sizeof out);
    tap_ok(rc == 0 && !strcmp(out, "a\\x20b\\\\\\x0a\\xc3\\xa9"),
           "rec_escape: space, backslash, newline and UTF-8 bytes escaped (%s)", out);
    char all[256];
    for (int i = 1; i < 256; i++)
        all[i - 1] = (char)i;
    all[255] = '\0';
    const char *cases[] = {all, "plain/path.inc", weird, "\\\\x41", "tab\there", ""};
    int good = 1;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        size_t n = 4 * strlen(cases[i]) + 1;
        char *e = malloc(n), *d = malloc(n);
        good &= e && d && rec_escape(cases[i], e, n) == 0 && strcspn(e, " \n\t") == strlen(e) &&
                rec_unescape(e, d, strlen(e) + 1) == 0 && !strcmp(d, cases[i]);
        free(e);
        free(d);
    }
    tap_ok(good, "rec_escape and rec_unescape round-trip every byte 1..255, spaces, newlines, backslashes");
    tap_ok(rec_escape("a b", out, 6) == -1 && rec_escape("a b", out, 7) == 0,
           "rec_escape refuses a buffer one byte short (\"a\\x20b\" needs 7)");
    const char *bad[] = {"\\q", "\\x4", "\\xzz", "a b", "end\\", "\\x00", "new\nline", "\xc3\xa9"};
    int refused = 0;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        refused += rec_unescape(bad[i], back, sizeof back) == -1;
    tap_ok(refused == (int)(sizeof bad / sizeof bad[0]),
           "rec_unescape refuses bad escapes and raw bytes that needed one (%d of 8)", refused);
    tap_ok(rec_unescape("\\x41\\\\", back, 3) == 0 && !strcmp(back, "A\\") && rec_unescape("\\x41\\\\", back, 2) == -1,
           "rec_unescape decodes \\x41 and \\\\ and refuses a buffer too short");
}

static void test_sha256(void)
{
    char h[HASH_HEX];
    hash_mem("abc", 3, h);
    tap_ok(!strcmp(h, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"),
           "SHA-256(\"abc\") is the published ba7816bf...f20015ad");
    hash_mem("", 0, h);
    tap_ok(!strcmp(h, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"),
           "SHA-256 of nothing is the published e3b0c442...7852b855");
    const char *two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    hash_mem(two, strlen(two), h);
    tap_ok(!strcmp(h, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"),
           "SHA-256 of the published two-block message is 248d6a61...19db06c1");
    puts_file(P("abc.txt"), "abc");
    tap_ok(hash_file(P("abc.txt"), h) == 0 &&
               !strcmp(h, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"),
           "hash_file of a file holding \"abc\" gives the same");
    size_t n = 200001;
    char *big = malloc(n), hm[HASH_HEX];
    if (!big)
        bail("malloc");
    for (size_t i = 0; i < n; i++)
        big[i] = (char)(i * 7 + i / 251);
    put(P("big.bin"), big, n);
    hash_mem(big, n, hm);
    free(big);
    tap_ok(hash_file(P("big.bin"), h) == 0 && !strcmp(h, hm),
           "hash_file over several read chunks equals the in-memory hash (200001 bytes)");
    errno = 0;
    tap_ok(hash_file(P("src"), h) == -1 && errno == EISDIR && hash_file(P("nothing"), h) == -1 &&
               errno == ENOENT,
           "hash_file refuses a folder (EISDIR) and a missing file (ENOENT)");
}

/* The hash cache: a file changed a moment ago is hashed each time (a second edit could
 * leave its size and times as they were); an unchanged older one once. cache.bin is made
 * before the fixtures' pause, and hashed again after it. */
static double seconds(struct timespec a, struct timespec b)
{
    return (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
}

static void test_cache_fresh(void)
{
    size_t n = 32 << 20;
    char *big = calloc(n, 1), h1[HASH_HEX], h2[HASH_HEX];
    if (!big)
        bail("calloc");
    put(P("cache.bin"), big, n);
    free(big);
    struct timespec old = {now().tv_sec - 3600, 0}, times[2] = {old, old};
    /* its content time set back an hour; its change time is now: not kept, hashed anew */
    utimensat(AT_FDCWD, P("cache.bin"), times, 0);
    unsigned long long b0 = hash_bytes_read();
    int a = hash_file(P("cache.bin"), h1);
    unsigned long long b1 = hash_bytes_read();
    int b = hash_file(P("cache.bin"), h2);
    unsigned long long b2 = hash_bytes_read();
    tap_ok(a == 0 && b == 0 && !strcmp(h1, h2) && b1 - b0 == n && b2 - b1 == n,
           "a file changed a moment ago is not kept in the cache: hashed again (%llu bytes read, then %llu)", b1 - b0,
           b2 - b1);
}

static void test_cache_old(void)
{
    char h1[HASH_HEX], h2[HASH_HEX];
    int a = hash_file(P("cache.bin"), h1);
    unsigned long long b1 = hash_bytes_read();
    int b = hash_file(P("cache.bin"), h2);
    unsigned long long b2 = hash_bytes_read();
    tap_ok(a == 0 && b == 0 && !strcmp(h1, h2) && b2 == b1,
           "an unchanged file older than a second comes from the cache (32 MiB: %llu bytes read again)", b2 - b1);
    unlink(P("cache.bin"));
}

/* ---- writing ---------------------------------------------------------------------------- */

static char *line_for(char *buf, size_t n, const char *kind, const char *hash, const char *path)
{
    char e[PATH_MAX * 4];
    rec_escape(path, e, sizeof e);
    if (hash)
        snprintf(buf, n, "%s %s %s\n", kind, hash, e);
    else
        snprintf(buf, n, "%s %s\n", kind, e);
    return buf;
}

static void test_write(void)
{
    rec_key k = {0};
    make_key(&k, "320x240", NULL);
    char err[512] = "", expect[16384] = "", l[PATH_MAX * 5];
    int rc = write_pass(&k, now(), err, sizeof err);
    tap_ok(rc == 0, "rec_write writes the pass's record (%s)", rc ? err : "no error");
    strcat(expect, "iris record 1\nkey povray 3.7.0.10 unix\nkey size 320x240\nkey options +A0.3 Declare=X=1\n");
    strcat(expect, line_for(l, sizeof l, "output", hash_of("image v1"), image_path()));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("#include \"inc.inc\"\nsphere { 0, 1 }\n"), P("src/scene.pov")));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("not really a library\n"), P("lib/plugin.so")));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("#declare B = 3;\n"), P("lib/abs.inc")));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("#declare A = 1;\n"), P("src/inc.inc")));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("#declare T = 2;\n"), P("tables/t.inc")));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("weird\n"), P("src/%s", weird)));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("outside\n"), P("work/../outside.inc")));
    strcat(expect, line_for(l, sizeof l, "absent", NULL, P("tables/gone.inc")));
    strcat(expect, line_for(l, sizeof l, "absent", NULL, P("lib/nothere.inc")));
    strcat(expect, "end\n");
    char *got = slurp(record_path(), NULL);
    int same = got && !strcmp(got, expect);
    tap_ok(same, "the record: key lines, the image, each file read once in the log's order (an interrupted call "
                 "where it resumed, links mapped to their targets, a weird name escaped, a library by content), "
                 "each absent path; no system file, folder, file also written, unknown link, working-folder file, "
                 "failed or unfinished call");
    if (!same)
        printf("# expected:\n%s# got:\n%s", expect, got ? got : "(nothing)\n");
    free(got);
    tap_ok(says(&k, NULL, ""), "rec_why: the pass just recorded is up to date");

    DIR *d = opendir(P("work"));
    int temps = 0;
    for (struct dirent *e; d && (e = readdir(d));)
        temps += strstr(e->d_name, ".tmp") != NULL;
    if (d)
        closedir(d);
    tap_ok(d && temps == 0, "no temporary file is left beside the record");
    rec_key_free(&k);
}

/* Whether paths holds exactly want[0..n-1], in order (else both lists, as comments). */
static int paths_are(const strace_paths *paths, const char *const *want, int n)
{
    int same = paths->n == n;
    for (int i = 0; same && i < n; i++)
        same = !strcmp(paths->v[i], want[i]);
    if (!same) {
        for (int i = 0; i < n; i++)
            printf("# expected %s\n", want[i]);
        for (int i = 0; i < paths->n; i++)
            printf("# got %s\n", paths->v[i]);
    }
    return same;
}

/* strace.c alone: the opens as the log has them, before the record's own rules (a file
 * also written, a folder opened without O_DIRECTORY) leave some out. */
static void test_opens(void)
{
    static char w[PATH_MAX];
    snprintf(w, sizeof w, "%s", P("src/%s", weird));
    const char *read[] = {P("src/scene.pov"), P("lib/plugin.so"), P("lib/abs.inc"), P("src/inc.inc"), P("lib"),
                          P("lib/written.txt"), P("lib/creat.txt"), P("tables/t.inc"), w, P("work/../outside.inc")};
    const char *absent[] = {P("tables/gone.inc"), P("lib/nothere.inc")};
    strace_opens o;
    int rc = strace_read(P("trace.log"), P("work"), links, 3, &o);
    tap_ok(rc == 0 && paths_are(&o.read, read, 10) && paths_are(&o.absent, absent, 2),
           "strace_read: each file opened and found once, in the log's order, links mapped, the folder's own and "
           "the system's left out; each path tried and not found");
    tap_ok(rc == 0 && strace_wrote(&o, P("lib/written.txt")) && strace_wrote(&o, P("lib/creat.txt")) &&
               !strace_wrote(&o, P("src/scene.pov")) && !strace_wrote(&o, P("lib")),
           "strace_wrote: the files opened to write (O_WRONLY|O_CREAT, creat), and no other");
    strace_free(&o);
    errno = 0;
    rc = strace_read(P("no-trace.log"), P("work"), links, 3, &o);
    tap_ok(rc == -1 && errno == ENOENT && o.read.n == 0 && o.absent.n == 0,
           "strace_read of a missing log: -1, errno ENOENT, nothing opened");
    strace_free(&o);
    const char *given[] = {"/a", "/b", "/a", "/c", "/b"}, *once[] = {"/a", "/b", "/c"};
    rc = strace_known(given, 5, &o);
    tap_ok(rc == 0 && paths_are(&o.read, once, 3) && o.absent.n == 0 && !strace_wrote(&o, "/a"),
           "strace_known: the paths given, each once, in order; nothing absent or written");
    strace_free(&o);
}

static void test_write_errors(void)
{
    rec_key k = {0};
    make_key(&k, "320x240", NULL);
    char err[512] = "";
    size_t n0, n1;
    char *before = slurp(record_path(), &n0);
    const char *outs[] = {P("work/missing.exr")};
    int rc = rec_write(record_path(), &k, P("trace.log"), P("work"), links, 3, outs, 1, now(), err, sizeof err);
    char *after = slurp(record_path(), &n1);
    tap_ok(rc == -1 && strstr(err, "missing.exr") && before && after && n0 == n1 && !memcmp(before, after, n0),
           "rec_write fails on a missing output and leaves the old record as it was (%s)", err);
    free(before);
    free(after);
    const char *img[] = {image_path()};
    rc = rec_write(record_path(), &k, P("no-trace.log"), P("work"), links, 3, img, 1, now(), err, sizeof err);
    tap_ok(rc == -1 && strstr(err, "no-trace.log"), "rec_write fails on a missing trace, naming it (%s)", err);
    rc = rec_write(P("nofolder/pass.rec"), &k, P("trace.log"), P("work"), links, 3, img, 1, now(), err, sizeof err);
    tap_ok(rc == -1 && strstr(err, "cannot write"), "rec_write fails where it cannot write (%s)", err);
    rec_key broken = {0};
    rec_key_add(&broken, "povray", "x");
    broken.failed = 1;
    rc = rec_write(P("broken.rec"), &broken, P("trace.log"), P("work"), links, 3, img, 1, now(), err, sizeof err);
    tap_ok(rc == -1 && access(P("broken.rec"), F_OK) == -1 && rec_key_add(&broken, "a", "b") == -1,
           "a key an allocation failed for is refused (%s)", err);
    last_rc = rec_why(record_path(), &broken, img, 1, NULL, err, sizeof err);
    tap_ok(last_rc == 1, "rec_why counts a pass with such a key as stale (%s)", err);
    rec_key_free(&broken);
    rec_key_free(&k);
}

static void test_write_files(void)
{
    rec_key k = {0};
    rec_key_add(&k, "arg", "compositor");
    rec_key_add(&k, "arg", NULL);
    char err[512] = "", why[512], expect[4096] = "", l[PATH_MAX * 5];
    const char *reads[] = {P("src/scene.pov"), P("lib/plugin.so"), P("src/scene.pov"), P("lib/gone.csv")};
    const char *outs[] = {P("work2/out.txt")};
    int rc = rec_write_files(P("work2/frame.rec"), &k, reads, 4, outs, 1, after_edits(), err, sizeof err);
    strcat(expect, "iris record 1\nkey arg compositor\nkey arg \n");
    strcat(expect, line_for(l, sizeof l, "output", hash_of("out"), outs[0]));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("#include \"inc.inc\"\nsphere { 0, 1 }\n"), reads[0]));
    strcat(expect, line_for(l, sizeof l, "read", hash_of("not really a library\n"), reads[1]));
    strcat(expect, line_for(l, sizeof l, "read", "0000000000000000000000000000000000000000000000000000000000000000",
                            reads[3]));
    strcat(expect, "end\n");
    char *got = slurp(P("work2/frame.rec"), NULL);
    tap_ok(rc == 0 && got && !strcmp(got, expect),
           "rec_write_files: the reads as given, each once (a .so too), a missing one with the zero hash");
    free(got);
    last_rc = rec_why(P("work2/frame.rec"), &k, outs, 1, P("lib"), why, sizeof why);
    tap_ok(last_rc == 1 && !strcmp(why, "gone.csv is gone"), "... and rec_why says the missing one is gone (%s)",
           why);
    puts_file(P("lib/gone.csv"), "csv");
    rc = rec_write_files(P("work2/frame.rec"), &k, reads, 4, outs, 1, after_edits(), err, sizeof err);
    last_rc = rec_why(P("work2/frame.rec"), &k, outs, 1, NULL, why, sizeof why);
    tap_ok(rc == 0 && last_rc == 0, "... and once it exists and is recorded, the step is up to date");
    const char *future[] = {P("lib/future.inc")};
    rc = rec_write_files(P("work2/future.rec"), &k, future, 1, outs, 1, now(), err, sizeof err);
    got = slurp(P("work2/future.rec"), NULL);
    line_for(l, sizeof l, "read", hash_of("from the future\n"), future[0]);
    tap_ok(rc == 0 && got && strstr(got, l),
           "a file whose content time is ahead of the start (its change time before it) gets its hash: a change "
           "is told by the change time, which no one can set (a clock set wrong rendered every time)");
    free(got);
    puts_file(P("lib/just.inc"), "just made\n");
    struct timespec pause = {0, 40000000};
    nanosleep(&pause, NULL);
    const char *just[] = {P("lib/just.inc")};
    rc = rec_write_files(P("work2/just.rec"), &k, just, 1, outs, 1, now(), err, sizeof err);
    got = slurp(P("work2/just.rec"), NULL);
    line_for(l, sizeof l, "read", hash_of("just made\n"), just[0]);
    tap_ok(rc == 0 && got && strstr(got, l), "a file written 40 ms before the start keeps its hash (no whole second)");
    free(got);
    rec_key_free(&k);
}

/* ---- why, in its order ------------------------------------------------------------------ */

static void put_record(const char *text) { puts_file(record_path(), text); }

/* The good record with FROM (its first occurrence) replaced by TO. */
static void put_edited(const char *good, const char *from, const char *to)
{
    const char *at = strstr(good, from);
    if (!at)
        bail(from);
    size_t n = strlen(good) + strlen(to) + 1;
    char *s = malloc(n);
    if (!s)
        bail("malloc");
    snprintf(s, n, "%.*s%s%s", (int)(at - good), good, to, at + strlen(from));
    put_record(s);
    free(s);
}

/* The good record without its read lines. */
static void put_without_reads(const char *good)
{
    char *s = malloc(strlen(good) + 1), *o = s;
    if (!s)
        bail("malloc");
    for (const char *p = good; *p;) {
        size_t len = strcspn(p, "\n") + 1;
        if (strncmp(p, "read ", 5))
            memcpy(o, p, len), o += len;
        p += len;
    }
    *o = '\0';
    put_record(s);
    free(s);
}

static void test_order(void)
{
    rec_key k = {0}, k2 = {0}, longer = {0}, shorter = {0};
    make_key(&k, "320x240", NULL);
    make_key(&k2, "640x480", NULL);
    make_key(&longer, "320x240", "radiosity");
    rec_key_add(&shorter, "povray", "3.7.0.10 unix");
    rec_key_add(&shorter, "size", "320x240");
    char *good = slurp(record_path(), NULL);
    if (!good)
        bail("the record");
    /* every fault at once; each check must name the first one in record.h's order */
    puts_file(P("src/inc.inc"), "#declare A = 2;\n");
    puts_file(P("lib/nothere.inc"), "found earlier\n");
    unlink(image_path());
    tap_ok(says(&k2, NULL, "not rendered yet"), "an output missing comes first: \"not rendered yet\"");
    puts_file(image_path(), "image v2");
    unlink(record_path());
    tap_ok(says(&k2, NULL, "no record of the files it read"), "then a missing record");
    put_record("");
    tap_ok(says(&k2, NULL, "its record of the files it read is empty"), "then an emptied record (0 bytes): empty");
    put_edited(good, "end\n", "");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "a record without its end line: damaged");
    put_edited(good, "end\n", "en");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "a record cut in its end line: damaged");
    put_edited(good, "read ", "read X");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "a garbled hash: damaged");
    put_edited(good, "key size", "kex size");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "a line of no known kind: damaged");
    put_edited(good, "/src/", "/s\\qc/");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "a bad escape in a path: damaged");
    put_edited(good, "/src/", "/s c/");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "an unescaped space in a path: damaged");
    put_edited(good, "iris record 1", "iris record 2");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "another format's header: damaged");
    put_edited(good, "end\n", "end\nend\n");
    tap_ok(says(&k2, NULL, "its record of the files it read is damaged"), "a line after the end line: damaged");
    put_without_reads(good);
    tap_ok(says(&k2, NULL, "its record of the files it read is empty"), "a record with no read line: empty");
    put_record(good);
    tap_ok(says(&k2, NULL, "its image is not the one POV-Ray wrote (truncated or changed)"),
           "then an image other than the one recorded");
    puts_file(image_path(), "image v1");
    tap_ok(says(&k2, NULL, "size changed"), "then the first key line that differs, by its first word");
    tap_ok(says(&longer, NULL, "radiosity changed"), "... a key line the record lacks, by its word");
    tap_ok(says(&shorter, NULL, "options changed"), "... a key line the key lacks: \"options changed\"");
    put_edited(good, "key povray 3.7.0.10 unix", "key povray 3.7.0.10\\x20unix");
    tap_ok(says(&k, NULL, "povray changed"), "... an escaped space is not a space");
    put_record(good);
    tap_ok(says(&k, P("lib"), "nothere.inc now exists, ahead of the file it read on the search path"),
           "then an absent path that appeared (shown below SHOW_BELOW)");
    unlink(P("lib/nothere.inc"));
    tap_ok(says(&k, P("src"), "inc.inc changed"), "then a file read that changed (shown below SHOW_BELOW)");
    char full[PATH_MAX + 16];
    snprintf(full, sizeof full, "%s changed", P("src/inc.inc"));
    tap_ok(says(&k, NULL, full), "... or by its full path without SHOW_BELOW");
    puts_file(P("src/inc.inc"), "#declare A = 1;\n");
    tap_ok(says(&k, NULL, ""), "its content back, the pass is up to date again (a new content time alone is not a change)");
    free(good);
    rec_key_free(&k);
    rec_key_free(&k2);
    rec_key_free(&longer);
    rec_key_free(&shorter);
}

static void test_reads(void)
{
    rec_key k = {0};
    make_key(&k, "320x240", NULL);
    char err[512] = "", msg[PATH_MAX + 64];
    unlink(P("lib/abs.inc"));
    snprintf(msg, sizeof msg, "%s is gone", P("lib/abs.inc"));
    tap_ok(says(&k, NULL, msg), "a file read that is gone");
    puts_file(P("lib/abs.inc"), "#declare B = 3;\n");
    tap_ok(says(&k, NULL, ""), "... back as it was: up to date");

    const char *weird_msg = "sp ace\\x0a\\\\\\xc3\\xa9.inc changed";
    puts_file(P("src/%s", weird), "weirder\n");
    tap_ok(says(&k, P("src"), weird_msg), "a weird name changed, shown escaped on one line (%s)", weird_msg);
    puts_file(P("src/%s", weird), "weird\n");

    /* changed after the step began: by content time (set ahead), by change time (chmod) */
    struct timespec start = now(), ahead[2] = {{start.tv_sec + 86400, 0}, {start.tv_sec + 86400, 0}};
    utimensat(AT_FDCWD, P("tables/t.inc"), ahead, 0);
    chmod(P("outside.inc"), 0640);
    int rc = write_pass(&k, start, err, sizeof err);
    char *rec = slurp(record_path(), NULL);
    char zl[PATH_MAX * 5], zl2[PATH_MAX * 5];
    const char *zero = "0000000000000000000000000000000000000000000000000000000000000000";
    line_for(zl, sizeof zl, "read", zero, P("tables/t.inc"));
    line_for(zl2, sizeof zl2, "read", zero, P("work/../outside.inc"));
    tap_ok(rc == 0 && rec && strstr(rec, zl), "a file whose content time is after the start gets the zero hash");
    tap_ok(rc == 0 && rec && strstr(rec, zl2),
           "a file whose inode changed after the start (chmod, its content time a second older) gets it too");
    /* the first zero line names the reason (a file rewritten just before may come first) */
    char *first = rec ? strstr(rec, "\nread 0000000000000000000000000000000000000000000000000000000000000000 ") : NULL;
    if (first) {
        first += 71;
        first[strcspn(first, "\n")] = '\0';
        rec_unescape(first, first, strlen(first) + 1);
    }
    snprintf(msg, sizeof msg, "%s changed while it rendered", first ? first : "?");
    tap_ok(first && says(&k, NULL, msg), "... and the pass renders again: \"changed while it rendered\"");
    free(rec);
    chmod(P("outside.inc"), 0644);
    utimensat(AT_FDCWD, P("tables/t.inc"), NULL, 0);
    rc = write_pass(&k, after_edits(), err, sizeof err);
    tap_ok(rc == 0 && says(&k, NULL, ""), "rendered again after those edits, it is up to date (%s)", rc ? err : "ok");

    /* an edit that keeps the size and sets the content time back: the change time gives it away */
    struct stat st;
    stat(P("src/scene.pov"), &st);
    char h[HASH_HEX];
    hash_file(P("src/scene.pov"), h);    /* in the cache */
    puts_file(P("src/scene.pov"), "#include \"inc.inc\"\nsphere { 0, 2 }\n");
    struct timespec back[2] = {st.st_atim, st.st_mtim};
    utimensat(AT_FDCWD, P("src/scene.pov"), back, 0);
    struct stat st2;
    stat(P("src/scene.pov"), &st2);
    tap_ok(st2.st_size == st.st_size && st2.st_mtim.tv_sec == st.st_mtim.tv_sec &&
               st2.st_mtim.tv_nsec == st.st_mtim.tv_nsec && says(&k, P("src"), "scene.pov changed"),
           "an edit keeping size and content time (utimensat) is seen: the cache is keyed by the change time too");
    puts_file(P("src/scene.pov"), "#include \"inc.inc\"\nsphere { 0, 1 }\n");
    tap_ok(says(&k, NULL, ""), "... its content back, up to date");

    /* a gone file with the zero hash is gone first */
    rc = write_pass(&k, (struct timespec){0, 0}, err, sizeof err);
    unlink(P("src/scene.pov"));
    snprintf(msg, sizeof msg, "%s is gone", P("src/scene.pov"));
    tap_ok(rc == 0 && says(&k, NULL, msg), "a file both gone and changed while it rendered is gone");
    puts_file(P("src/scene.pov"), "#include \"inc.inc\"\nsphere { 0, 1 }\n");
    rc = write_pass(&k, after_edits(), err, sizeof err);
    tap_ok(rc == 0 && says(&k, NULL, ""), "recorded again, up to date");
    rec_key_free(&k);
}

/* ---- a real strace run ------------------------------------------------------------------ */

static void test_strace(void)
{
    const char *what = "a real strace run of cat records the file it read and its C library, no locale, and is up to "
                       "date";
    char cmd[PATH_MAX * 4], err[512] = "", why[512] = "";
    const char *log = P("work2/strace.log"), *file = P("catme.txt");
    int ran = 0;
    const char *opts[] = {"--seccomp-bpf ", ""};
    for (int i = 0; i < 2 && !ran; i++) {
        snprintf(cmd, sizeof cmd,
                 "cd '%s' && strace -f %s-qq -xx -e trace=open,openat,creat -e signal=none -o '%s' cat '%s' "
                 ">/dev/null 2>&1",
                 P("work2"), opts[i], log, file);
        ran = system(cmd) == 0;
    }
    if (!ran) {
        printf("ok %d - %s # SKIP strace cannot trace here\n", ++tap_count, what);
        return;
    }
    rec_key k = {0};
    rec_key_add(&k, "arg", "cat");
    const char *outs[] = {P("work2/out.txt")};
    int rc = rec_write(P("work2/cat.rec"), &k, log, P("work2"), NULL, 0, outs, 1, after_edits(), err, sizeof err);
    char *rec = slurp(P("work2/cat.rec"), NULL), l[PATH_MAX * 5];
    line_for(l, sizeof l, "read", hash_of("cat me\n"), file);
    last_rc = rec_why(P("work2/cat.rec"), &k, outs, 1, NULL, why, sizeof why);
    tap_ok(rc == 0 && rec && strstr(rec, l) && strstr(rec, "/libc.so") && !strstr(rec, "locale") && last_rc == 0,
           "%s (%s)", what, rc ? err : last_rc ? why : "ok");
    free(rec);
    rec_key_free(&k);
}

/* ---- speed ------------------------------------------------------------------------------ */

static void test_speed(void)
{
    FILE *t = fopen(P("many.log"), "w");
    if (!t)
        bail("many.log");
    char p[64];
    for (int i = 0; i < 60; i++) {
        snprintf(p, sizeof p, "in/tables/many/f%02d.inc", i);
        op(t, "200 openat(AT_FDCWD, ", p, ", O_RDONLY) = 3");
        for (int j = 0; j < 3; j++) {    /* the search path's tries */
            snprintf(p, sizeof p, "in/dir/f%02d_%d.inc", i, j);
            op(t, "200 openat(AT_FDCWD, ", p, ", O_RDONLY) = -1 ENOENT (No such file or directory)");
        }
    }
    fclose(t);
    rec_key k = {0};
    make_key(&k, "320x240", NULL);
    char err[512] = "", why[512] = "";
    const char *outs[] = {image_path()}, *rec = P("work/many.rec");
    int rc = rec_write(rec, &k, P("many.log"), P("work"), links, 3, outs, 1, after_edits(), err, sizeof err);
    hash_cache_clear();
    struct timespec t0 = now();
    unsigned long long b0 = hash_bytes_read();
    int stale = rec_why(rec, &k, outs, 1, NULL, why, sizeof why);
    unsigned long long b1 = hash_bytes_read();
    struct timespec t1 = now();
    enum { RUNS = 200 };
    for (int i = 0; i < RUNS; i++)
        stale |= rec_why(rec, &k, outs, 1, NULL, why, sizeof why);
    struct timespec t2 = now();
    unsigned long long b2 = hash_bytes_read();
    double cold = seconds(t0, t1), warm = seconds(t1, t2) / RUNS;
    /* the times for the reader (the speed target is make bench's); what is checked is that
     * the cache spares the hashing */
    printf("# rec_why on 60 read files (16 KiB each) and 180 absent paths: %.0f us with an empty cache, %.0f us "
           "cached\n",
           1e6 * cold, 1e6 * warm);
    tap_ok(rc == 0 && !stale && b1 - b0 >= 60 * 16384 && b2 - b1 < 16384,
           "rec_why on a record of 60 files read and 180 absent hashes them once: %llu bytes, then none of them in %d "
           "more runs (%llu bytes: the output, written a moment ago)", b1 - b0, (int)RUNS, b2 - b1);
    hash_cache_clear();
    rec_key_free(&k);
}

/* ---- cleaning up ------------------------------------------------------------------------ */

static void remove_tree(const char *path)
{
    struct stat st;
    if (lstat(path, &st))
        return;
    if (S_ISDIR(st.st_mode)) {
        DIR *d = opendir(path);
        for (struct dirent *e; d && (e = readdir(d));) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                continue;
            char sub[PATH_MAX * 2];
            snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
            remove_tree(sub);
        }
        if (d)
            closedir(d);
        rmdir(path);
    } else {
        unlink(path);
    }
}

int main(void)
{
    make_tree();
    make_links();
    make_trace();
    test_cache_fresh();
    /* the fixtures a second old: their times before any step's start, and cacheable */
    struct timespec pause = {1, 100000000};
    nanosleep(&pause, NULL);
    test_cache_old();
    test_escape();
    test_sha256();
    test_write();
    test_opens();
    test_write_errors();
    test_write_files();
    test_order();
    test_reads();
    test_strace();
    test_speed();
    hash_cache_clear();
    remove_tree(root);
    return tap_done();
}
