/* anim.c — the animation (anim.h); its checks and messages are those of make render. */
#define _GNU_SOURCE
#include "anim.h"

#include <regex.h>
#include <stdlib.h>
#include <string.h>

#include "../common/fail.h"
#include "util.h"

#define NUMBER "-?([0-9]+([.][0-9]*)?|[.][0-9]+)([eE][-+]?[0-9]+)?"

/* Matches s against the extended regex re; the submatches go to m. */
static int match(const char *re, const char *s, regmatch_t *m, size_t nm)
{
    regex_t r;
    if (regcomp(&r, re, REG_EXTENDED))
        return 0;
    int ok = regexec(&r, s, nm, m, 0) == 0;
    regfree(&r);
    return ok;
}

static char *sub(const char *s, regmatch_t m) { return strndup(s + m.rm_so, (size_t)(m.rm_eo - m.rm_so)); }

static int whole(const char *s, long *v)
{
    char *end;
    if (!*s)
        return 0;
    *v = strtol(s, &end, 10);
    return !*end && *v >= 0;
}

/* One source or the other: iris's --frames (make's FRAMES) or POV-Ray's +KFI/+KFF. */
static char *frames_text(const args *a, char *err, size_t errlen, int *bad)
{
    const char *frames = a->opt.text[OPT_FRAMES];
    if (!*a->kfi && !*a->kff)
        return xstrdup(frames);
    if (*frames) {
        *bad = fail_with(2, err, errlen,
                         "FRAMES=%s and POV-Ray's frame options (+KFI/+KFF) both set the frames: give one", frames);
        return NULL;
    }
    return xprintf("%s-%s", *a->kfi ? a->kfi : "1", *a->kff ? a->kff : "1");
}

static int parse_clock(const args *a, plan *p, char *err, size_t errlen)
{
    const char *clock = a->opt.text[OPT_CLOCK];
    char *c;
    if (*a->ki || *a->kf) {
        if (*clock)
            return fail_with(2, err, errlen,
                             "CLOCK=%s and POV-Ray's clock options (+KI/+KF) both set the clock: give one", clock);
        c = xprintf("%s-%s", *a->ki ? a->ki : "0", *a->kf ? a->kf : "1");
    } else {
        c = xstrdup(*clock ? clock : "0-1");
    }
    regmatch_t m[9];
    if (!match("^(" NUMBER ")-(" NUMBER ")$", c, m, 9)) {
        int rc = fail_with(2, err, errlen, "CLOCK must be C0-C1 (the clock at the first and last frame, numbers), not '%s'",
                           c);
        free(c);
        return rc;
    }
    p->clock0 = sub(c, m[1]);
    p->clock1 = sub(c, m[5]);
    free(c);
    return 0;
}

static int parse_subset(const args *a, plan *p, char *err, size_t errlen)
{
    const char *subset = a->opt.text[OPT_SUBSET];
    p->from = p->first;
    p->to = p->last;
    char *s;
    if (*a->sf || *a->ef) {
        if (*subset)
            return fail_with(2, err, errlen, "SUBSET=%s and POV-Ray's +SF/+EF both set the subset: give one", subset);
        s = xprintf("%s-%s", *a->sf ? a->sf : "first", *a->ef ? a->ef : "last");
    } else if (*subset) {
        s = xstrdup(subset);
    } else {
        return 0;
    }
    char *dash = strrchr(s, '-');
    long from, to;
    int ok = dash != NULL;
    if (ok) {
        *dash = '\0';
        from = strcmp(s, "first") ? (whole(s, &from) ? from : -1) : p->first;
        to = strcmp(dash + 1, "last") ? (whole(dash + 1, &to) ? to : -1) : p->last;
        *dash = '-';
        ok = from >= 0 && to >= 0;
    }
    if (!ok) {
        int rc = fail_with(2, err, errlen, "SUBSET must be A-B (frames to render, whole numbers), not '%s'", s);
        free(s);
        return rc;
    }
    if (from < p->first || to > p->last || from > to) {
        int rc = fail_with(2, err, errlen,
                           "SUBSET=%ld-%ld must lie within FRAMES=%d-%d, its first frame not after its last", from, to,
                           p->first, p->last);
        free(s);
        return rc;
    }
    free(s);
    p->from = (int)from;
    p->to = (int)to;
    return 0;
}

int anim_parse(const args *a, plan *p, char *err, size_t errlen)
{
    int bad = 0;
    char *frames = frames_text(a, err, errlen, &bad);
    if (!frames)
        return bad;
    p->cyclic = a->cyclic >= 0 ? a->cyclic : (int)a->opt.num[OPT_CYCLIC];
    p->anim = 0;
    if (!*frames) {
        free(frames);
        if (*a->opt.text[OPT_CLOCK] || *a->opt.text[OPT_SUBSET] || *a->ki || *a->kf || *a->sf || *a->ef)
            return fail_with(2, err, errlen, "CLOCK and SUBSET need an animation: give FRAMES=A-B too");
        if (p->cyclic)
            return fail_with(2, err, errlen, "CYCLIC=1 needs an animation: give FRAMES=A-B too");
        return 0;
    }
    long first = 1, last;
    char *dash = strchr(frames, '-');
    int ok;
    if (!dash) {
        ok = whole(frames, &last);
    } else {
        *dash = '\0';
        ok = whole(frames, &first) && whole(dash + 1, &last);
        *dash = '-';
    }
    if (!ok) {
        int rc = fail_with(2, err, errlen,
                           "FRAMES must be A-B (the first and last frame, whole numbers) or N (frames 1-N), not '%s'",
                           frames);
        free(frames);
        return rc;
    }
    if (last <= first) {
        int rc = fail_with(2, err, errlen,
                           "FRAMES=%s: an animation needs two frames or more (the last after the first); a still at one "
                           "clock value is +K<clock>",
                           frames);
        free(frames);
        return rc;
    }
    if (last - first >= 100000) {
        int rc = fail_with(2, err, errlen, "FRAMES=%s: more than 100000 frames", frames);
        free(frames);
        return rc;
    }
    free(frames);
    p->anim = 1;
    p->first = (int)first;
    p->last = (int)last;
    int rc = parse_clock(a, p, err, errlen);
    return rc ? rc : parse_subset(a, p, err, errlen);
}
