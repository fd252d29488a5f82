/* interrupt.h — one way for every Iris program to be interrupted cleanly: on SIGINT,
 * SIGTERM or SIGHUP the program's cleanup removes what it had half written, and the
 * program exits 130, as a shell does. */
#ifndef IRIS_INTERRUPT_H
#define IRIS_INTERRUPT_H

#include <signal.h>

/* The cleanup runs inside the signal handler: async-signal-safe calls only (unlink,
 * rmdir), on data that is valid whenever the signal can arrive. */
typedef void (*InterruptCleanup)(void);

void interrupt_guard(InterruptCleanup cleanup);

/* Holds those signals back (a step that must not be cut in half, e.g. renaming a set of
 * files into place) until interrupt_release; a signal that came meanwhile is delivered
 * then. */
void interrupt_hold(sigset_t *old);
void interrupt_release(const sigset_t *old);

#endif
