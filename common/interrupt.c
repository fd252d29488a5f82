/* interrupt.c — the signal handler behind interrupt_guard. */
#define _POSIX_C_SOURCE 200809L
#include "interrupt.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

static volatile InterruptCleanup guarded;

static void on_signal(int sig)
{
    (void)sig;
    if (guarded)
        guarded();
    _exit(130);
}

static const int interrupts[] = { SIGINT, SIGTERM, SIGHUP };
#define N_INTERRUPTS (int)(sizeof interrupts / sizeof interrupts[0])

void interrupt_guard(InterruptCleanup cleanup)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    guarded = cleanup;
    for (int k = 0; k < N_INTERRUPTS; k++)
        sigaction(interrupts[k], &sa, NULL);
}

void interrupt_hold(sigset_t *old)
{
    sigset_t hold;
    sigemptyset(&hold);
    for (int k = 0; k < N_INTERRUPTS; k++)
        sigaddset(&hold, interrupts[k]);
    sigprocmask(SIG_BLOCK, &hold, old);
}

void interrupt_release(const sigset_t *old)
{
    sigprocmask(SIG_SETMASK, old, NULL);
}
