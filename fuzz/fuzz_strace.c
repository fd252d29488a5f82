/* fuzz_strace.c — libFuzzer target: a strace log as strace_read turns it into what a step
 * opened (driver/strace.c), for a working folder with links as run.c makes them. Each list
 * holds each path once, none of them empty (strace.h); a breach aborts. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tmpfile.h"

#include "../driver/strace.h"

/* Whether a list breaks its promise: an empty path, or one path twice. */
static int broken(const strace_paths *p)
{
    for (int i = 0; i < p->n; i++) {
        if (!p->v[i][0])
            return 1;
        for (int j = 0; j < i; j++)
            if (!strcmp(p->v[i], p->v[j]))
                return 1;
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *log = fuzz_file(data, size, 0, ".log");
    if (!log)
        return 0;
    static const strace_link links[] = {{"scene.pov", "/tmp/scene/rainbow.pov"}, {"dir", "/tmp/scene/"},
                                        {"tables", "/tmp/tables"}, {"lib1", "/usr/share/povray-3.7/include"}};
    strace_opens o;
    if (strace_read(log, "/tmp/work//", links, 4, &o) == 0 && (broken(&o.read) || broken(&o.absent)))
        abort();
    for (int i = 0; i < o.read.n; i++)
        strace_wrote(&o, o.read.v[i]);
    strace_free(&o);
    return 0;
}
