/* anim.h — the animation a render asks for, in POV-Ray's terms: FRAMES / CLOCK / SUBSET /
 * CYCLIC (make's variables, iris's --frames ...) or POV-Ray's own options (+KFI +KFF +KI
 * +KF +SF +EF +KC and their INI keys, args.h), one of the two. Every pass of frame F then
 * runs with +KFIa +KFFb +KIc0 +KFc1 +SFF +EFF, so POV-Ray itself sets clock, clock_delta,
 * frame_number, initial_frame and final_frame as it would in its own loop. */
#ifndef IRIS_ANIM_H
#define IRIS_ANIM_H

#include <stddef.h>

#include "args.h"
#include "plan.h"

/* Sets p->anim, first, last, from, to, cyclic, clock0, clock1. Returns 0, or 2 with the
 * reason in err. */
int anim_parse(const args *a, plan *p, char *err, size_t errlen);

#endif
