/* povlog.c — POV-Ray's messages in a pass's log (a port of scripts/pov_log.awk), and the
 * warnings of a whole render, each once (a port of render.sh's pov_warnings).
 *
 * A log is read line by line: a "File: X  Line: N" line remembers where the next message
 * comes from; a message's first line ("...Warning:", "...Error:", "Fatal error in parser:")
 * starts a message; lines starting with a space continue it; any other line ends it. A
 * message is kept with its runs of spaces made one and the pass folder's link paths
 * (in/scene.pov, in/dir/, in/povinc/) named as the user knows them. */
#define _POSIX_C_SOURCE 200809L
#include "povlog.h"

#include "../common/buf.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static int starts(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }
static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_alpha(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

/* ---- recognising lines ---------------------------------------------------------------- */

/* "File: X  Line: N" (/^File: .*  *Line: [0-9]+$/): where a render-time message comes from. */
static int is_location(const char *s)
{
    size_t n = strlen(s), d = n;
    if (!starts(s, "File: "))
        return 0;
    while (d > 0 && is_digit(s[d - 1]))
        d--;
    if (d == n || d < 6 + 1 + 6)   /* digits; "File: ", a space, "Line: " before them */
        return 0;
    return strncmp(s + d - 6, "Line: ", 6) == 0 && s[d - 7] == ' ';
}

/* A location line's place as "X line N: " (the first " +Line: " made " line "). */
static int location_where(const char *s, buf *where)
{
    const char *rest = s + 6, *k = strstr(rest, " Line: "), *run = k;
    while (run > rest && run[-1] == ' ')
        run--;
    buf_clear(where);
    if (buf_add(where, rest, (size_t)(run - rest)) || buf_str(where, " line ") ||
        buf_str(where, k + 7) || buf_str(where, ": "))
        return -1;
    return 0;
}

/* At s: "Warning", "Error" or "error", then optionally " in [a-z]+", then ':'. */
static int keyword_colon(const char *s)
{
    static const char *const word[] = {"Warning", "Error", "error"};
    for (size_t i = 0; i < sizeof word / sizeof *word; i++) {
        if (!starts(s, word[i]))
            continue;
        const char *k = s + strlen(word[i]);
        if (*k == ':')
            return 1;
        if (starts(k, " in ") && k[4] >= 'a' && k[4] <= 'z') {
            for (k += 4; *k >= 'a' && *k <= 'z'; k++)
                ;
            if (*k == ':')
                return 1;
        }
    }
    return 0;
}

/* /^[A-Za-z ]*(Warning|Error|error)( in [a-z]+)?:/ */
static int message_words(const char *s)
{
    for (const char *q = s;; q++) {
        if (keyword_colon(q))
            return 1;
        if (!is_alpha(*q) && *q != ' ')
            return 0;
    }
}

/* The length of a "File 'X' line N: " prefix at s, or 0. */
static size_t file_prefix(const char *s)
{
    const char *p = s + 6;
    if (!starts(s, "File '"))
        return 0;
    p += strcspn(p, "'");
    if (!starts(p, "' line ") || !is_digit(p[7]))
        return 0;
    for (p += 7; is_digit(*p); p++)
        ;
    return starts(p, ": ") ? (size_t)(p + 2 - s) : 0;
}

/* A message's first line (pov_log.awk's message regex). */
static int is_message(const char *s)
{
    size_t pre = file_prefix(s);
    return (pre && message_words(s + pre)) || message_words(s);
}

/* Whether "Warning" or "Possible" starts in [first, end). */
static int warns_in(const char *first, const char *end)
{
    static const char *const word[] = {"Warning", "Possible"};
    for (const char *q = first; q < end; q++)
        for (size_t i = 0; i < sizeof word / sizeof *word; i++)
            if (starts(q, word[i]))
                return 1;
    return 0;
}

/* /^[^:]*(: [^:]*)?(Warning|Possible)/: "Warning" or "Possible" before the first colon,
 * or between a first ": " and the next colon ("Possible Parse Error" is a warning). */
static povlog_kind kind_of(const char *line)
{
    const char *c1 = line + strcspn(line, ":");
    if (warns_in(line, c1))
        return POVLOG_WARNING;
    if (c1[0] == ':' && c1[1] == ' ') {
        const char *c2 = c1 + 1 + strcspn(c1 + 1, ":");
        if (warns_in(c1 + 1, c2))
            return POVLOG_WARNING;
    }
    return POVLOG_ERROR;
}

/* ---- naming a message ----------------------------------------------------------------- */

typedef struct {
    const char *scene;   /* NULL: in/scene.pov and in/dir/ kept */
    size_t dirlen;       /* the scene's folder: its first dirlen bytes (with the '/') */
    const char *inc;     /* iris.inc's folder, in/povinc's target; NULL: in/povinc/ kept */
    size_t inclen;       /* without trailing slashes */
} naming;

static naming naming_for(const char *scene, const char *inc)
{
    naming nm = {0};
    if (scene && *scene) {
        const char *slash = strrchr(scene, '/');
        nm.scene = scene;
        nm.dirlen = slash ? (size_t)(slash + 1 - scene) : 0;
    }
    if (inc && *inc) {
        nm.inc = inc;
        nm.inclen = strlen(inc);
        while (nm.inclen > 1 && inc[nm.inclen - 1] == '/')
            nm.inclen--;
        if (nm.inclen == 1 && inc[0] == '/')
            nm.inclen = 0;   /* "/" + "/iris.inc" */
    }
    return nm;
}

/* Whether a link path may start at AT: at the start of text, or after a character that cannot
 * be part of a longer path ("domain/scene.pov" is not in/scene.pov). */
static int path_starts_after(const char *text, const char *at)
{
    if (at == text)
        return 1;
    char c = at[-1];
    return !(is_alpha(c) || is_digit(c) || strchr("_.-/~+", c));
}

/* Appends the link path at s as named, returning its length, or 0 when none starts there
 * (-1: out of memory). */
static long named_link(const naming *nm, const char *s, buf *out)
{
    if (nm->scene && starts(s, "in/scene.pov"))
        return buf_str(out, nm->scene) ? -1 : 12;
    if (nm->scene && starts(s, "in/dir/"))
        return buf_add(out, nm->scene, nm->dirlen) ? -1 : 7;
    if (nm->inc && starts(s, "in/povinc/"))
        return buf_add(out, nm->inc, nm->inclen) || buf_str(out, "/") ? -1 : 10;
    return 0;
}

/* msg with runs of spaces made one and its link paths named, into out. */
static int named_text(const naming *nm, const char *msg, buf *out)
{
    buf flat = {0};
    int rc = 0;
    for (const char *p = msg; *p && !rc; p++)
        if (!(*p == ' ' && p[1] == ' '))
            rc = buf_add(&flat, p, 1);
    buf_clear(out);
    for (const char *p = flat.s; p && *p && !rc;) {
        long n = path_starts_after(flat.s, p) ? named_link(nm, p, out) : 0;
        if (n < 0)
            rc = -1;
        else if (n > 0)
            p += n;
        else
            rc = buf_add(out, p++, 1);
    }
    if (!rc && !out->s)
        rc = buf_str(out, "");
    free(flat.s);
    return rc;
}

/* ---- reading a log -------------------------------------------------------------------- */

static int log_push(povlog *l, povlog_kind kind, char *text)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 16;
        povlog_msg *m = realloc(l->msg, (size_t)cap * sizeof *m);
        if (!m)
            return -1;
        l->msg = m;
        l->cap = cap;
    }
    l->msg[l->n++] = (povlog_msg){kind, text};
    return 0;
}

typedef struct {
    povlog *l;
    naming nm;
    buf msg, where, line;
    povlog_kind kind;
} reader;

/* The message being read, if any, into l. */
static int flush(reader *r)
{
    buf named = {0};
    if (r->msg.n == 0)
        return 0;
    if (named_text(&r->nm, r->msg.s, &named)) {
        free(named.s);
        return -1;
    }
    char *text = buf_take(&named);
    if (!text || log_push(r->l, r->kind, text)) {
        free(text);
        return -1;
    }
    buf_clear(&r->msg);
    return 0;
}

/* A message's first line, after the location line's place: its "File 'X' line N: " (a
 * message starting "File '" has one) made "X line N: ". */
static int start_message(reader *r, const char *s)
{
    const char *rest = s;
    r->kind = kind_of(s);
    buf_clear(&r->msg);
    if (buf_add(&r->msg, r->where.s ? r->where.s : "", r->where.n))
        return -1;
    buf_clear(&r->where);
    if (file_prefix(s)) {
        const char *q = strstr(s + 6, "' line ");
        if (buf_add(&r->msg, s + 6, (size_t)(q - s - 6)) || buf_str(&r->msg, " line "))
            return -1;
        rest = q + 7;
    }
    return buf_str(&r->msg, rest);
}

/* A line of iris.inc's own (#debug): "iris.inc: " and no POV-Ray message. */
static int is_note(const char *s) { return starts(s, "iris.inc: ") && !is_message(s); }

static int read_line(reader *r, const char *s)
{
    if (is_note(s)) {
        if (flush(r))
            return -1;
        buf_clear(&r->where);
        r->kind = POVLOG_NOTE;
        return buf_str(&r->msg, s);
    }
    if (is_location(s))
        return flush(r) || location_where(s, &r->where) ? -1 : 0;
    if (is_message(s))
        return flush(r) || start_message(r, s) ? -1 : 0;
    if (s[0] == ' ' && r->msg.n > 0)
        return buf_str(&r->msg, s);
    buf_clear(&r->where);
    return flush(r);
}

/* One line of f into line, without its newline (NUL bytes dropped): 1, 0 at the end of
 * f, or -1 when it cannot be read. */
static int next_line(FILE *f, buf *line)
{
    errno = 0;
    ssize_t got = getline(&line->s, &line->cap, f);
    if (got < 0)
        return ferror(f) || errno ? -1 : 0;   /* getline's ENOMEM sets no error flag */
    size_t n = 0;
    for (ssize_t i = 0; i < got; i++)
        if (line->s[i] != '\0' && line->s[i] != '\n')
            line->s[n++] = line->s[i];
    line->s[n] = '\0';
    line->n = n;
    return 1;
}

int povlog_read(povlog *l, const char *log, const char *scene, const char *inc)
{
    FILE *f = fopen(log, "r");
    if (!f)
        return -1;
    reader r = {.l = l, .nm = naming_for(scene, inc)};
    int got, rc = 0;
    while (!rc && (got = next_line(f, &r.line)) != 0)
        rc = got < 0 ? -1 : read_line(&r, r.line.s);
    if (!rc)
        rc = flush(&r);
    if (fclose(f) && !rc)
        rc = -1;
    free(r.msg.s);
    free(r.where.s);
    free(r.line.s);
    return rc;
}

void povlog_free(povlog *l)
{
    for (int i = 0; i < l->n; i++)
        free(l->msg[i].text);
    free(l->msg);
    *l = (povlog){0};
}

void povlog_notes_print(const povlog *l, FILE *f)
{
    for (int i = 0; i < l->n; i++)
        if (l->msg[i].kind == POVLOG_NOTE)
            fprintf(f, "render: %s\n", l->msg[i].text);
}

const char *povlog_first_error(const povlog *l)
{
    for (int i = 0; i < l->n; i++)
        if (l->msg[i].kind == POVLOG_ERROR)
            return l->msg[i].text;
    return NULL;
}

/* ---- the render's warnings ------------------------------------------------------------ */

/* The length of a leading "X line N: " (/^[^:]* line [0-9]+: /), or 0. */
static size_t place_len(const char *text)
{
    const char *c = text + strcspn(text, ":"), *d = c;
    if (c[0] != ':' || c[1] != ' ')
        return 0;
    while (d > text && is_digit(d[-1]))
        d--;
    if (d == c || d - text < 6 || strncmp(d - 6, " line ", 6) != 0)
        return 0;
    return (size_t)(c + 2 - text);
}

/* A warning's key: its place, then its words with each number (/[0-9]+(\.[0-9]+)?/) '#'. */
static char *warning_key(const char *text)
{
    size_t place = place_len(text);
    buf key = {0};
    int rc = buf_add(&key, text, place);
    for (const char *p = text + place; *p && !rc;) {
        if (!is_digit(*p)) {
            rc = buf_add(&key, p++, 1);
            continue;
        }
        while (is_digit(*p))
            p++;
        if (p[0] == '.' && is_digit(p[1]))
            for (p++; is_digit(*p); p++)
                ;
        rc = buf_add(&key, "#", 1);
    }
    if (rc) {
        free(key.s);
        return NULL;
    }
    return buf_take(&key);
}

/* A pass's label without its frame's prefix (/^f[0-9]+-/). */
static const char *pass_name(const char *label)
{
    const char *p = label + 1;
    if (label[0] != 'f' || !is_digit(*p))
        return label;
    while (is_digit(*p))
        p++;
    return *p == '-' ? p + 1 : label;
}

static void warning_free(povlog_warning *w)
{
    free(w->key);
    free(w->text);
    free(w->passes);
    for (int i = 0; i < w->npass; i++)
        free(w->pass_names[i]);
    free(w->pass_names);
    free(w->pass_times);
}

/* The warning of KEY, made (its text TEXT) when it is new; NULL when out of memory. */
static povlog_warning *summary_find(povlog_summary *s, const char *key, const char *text)
{
    for (int i = 0; i < s->n; i++)
        if (strcmp(s->w[i].key, key) == 0)
            return &s->w[i];
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 8;
        povlog_warning *w = realloc(s->w, (size_t)cap * sizeof *w);
        if (!w)
            return NULL;
        s->w = w;
        s->cap = cap;
    }
    povlog_warning w = {.key = strdup(key), .text = strdup(text), .passes = strdup("")};
    if (!w.key || !w.text || !w.passes) {
        warning_free(&w);
        return NULL;
    }
    s->w[s->n] = w;
    return &s->w[s->n++];
}

/* The index of pass NAME among w's, added (and to w->passes) when new; -1: out of memory. */
static int warning_pass(povlog_warning *w, const char *name)
{
    for (int i = 0; i < w->npass; i++)
        if (strcmp(w->pass_names[i], name) == 0)
            return i;
    size_t n = (size_t)w->npass + 1, len = strlen(w->passes);
    char **names = realloc(w->pass_names, n * sizeof *names);
    if (names)
        w->pass_names = names;
    int *times = names ? realloc(w->pass_times, n * sizeof *times) : NULL;
    if (times)
        w->pass_times = times;
    char *passes = times ? realloc(w->passes, len + 2 + strlen(name) + 1) : NULL;
    char *copy = passes ? strdup(name) : NULL;
    if (passes)
        w->passes = passes;
    if (!copy)
        return -1;
    sprintf(passes + len, "%s%s", len ? ", " : "", name);
    names[w->npass] = copy;
    times[w->npass] = 0;
    return w->npass++;
}

/* One warning of pass NAME. */
static int summary_count(povlog_summary *s, const char *name, const char *text)
{
    char *key = warning_key(text);
    povlog_warning *w = key ? summary_find(s, key, text) : NULL;
    free(key);
    int i = w ? warning_pass(w, name) : -1;
    if (i < 0)
        return -1;
    if (++w->pass_times[i] > w->most)
        w->most = w->pass_times[i];
    return 0;
}

int povlog_summary_add(povlog_summary *s, const char *label, const povlog *l)
{
    const char *name = pass_name(label);
    for (int i = 0; i < s->n; i++)   /* counts are per pass: this one starts at 0 */
        for (int j = 0; j < s->w[i].npass; j++)
            s->w[i].pass_times[j] = 0;
    for (int i = 0; i < l->n; i++)
        if (l->msg[i].kind == POVLOG_WARNING && summary_count(s, name, l->msg[i].text))
            return -1;
    return 0;
}

void povlog_summary_print(const povlog_summary *s, FILE *f)
{
    for (int i = 0; i < s->n; i++) {
        const povlog_warning *w = &s->w[i];
        fprintf(f, "render: POV-Ray warns (pass%s %s", w->npass > 1 ? "es" : "", w->passes);
        if (w->most > 1)
            fprintf(f, "; %d times in a pass, the first shown", w->most);
        fprintf(f, "): %s\n", w->text);
    }
}

void povlog_summary_free(povlog_summary *s)
{
    for (int i = 0; i < s->n; i++)
        warning_free(&s->w[i]);
    free(s->w);
    *s = (povlog_summary){0};
}

int povlog_start_timed_out(const char *log)
{
    FILE *f = fopen(log, "r");
    char line[512];
    int hit = 0, parsed = 0;
    while (f && fgets(line, sizeof line, f)) {
        hit |= strstr(line, "Timed out waiting for worker thread startup") != NULL;
        parsed |= strstr(line, "[Parsing") != NULL;
    }
    if (f)
        fclose(f);
    return hit && !parsed;
}

int povlog_facts_read(const char *log, povlog_facts *f)
{
    memset(f, 0, sizeof *f);
    FILE *in = fopen(log, "r");
    if (!in)
        return -1;
    buf t = {0};
    int rc = 0, c, space = 0;
    while (!rc && (c = getc(in)) != EOF) { /* whitespace runs as one space */
        int ws = c == ' ' || c == '\t' || c == '\r' || c == '\n';
        char ch = ws ? ' ' : (char)c;
        if (!ws || !space)
            rc = buf_add(&t, &ch, 1);
        space = ws;
    }
    fclose(in);
    if (rc || !t.s) {
        free(t.s);
        return rc ? -1 : 0;
    }
    const char *feat = strstr(t.s, "experimental feature(s):"), *mesh = feat ? strstr(feat, "mesh camera") : NULL;
    f->mesh_camera = mesh && mesh - feat < 200;
    const char *at = strstr(t.s, "Ray Tracer Version ");
    for (size_t n = 0; at && n < sizeof f->version - 1 && at[19 + n] &&
                       strchr("0123456789.abcdefghijklmnopqrstuvwxyz-+~", at[19 + n]);
         n++)
        f->version[n] = at[19 + n];
    free(t.s);
    return 0;
}
