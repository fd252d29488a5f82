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

void interrupt_guard(InterruptCleanup cleanup)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    guarded = cleanup;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}
