/* signal_cleanup: temporary output files removed on SIGINT/SIGTERM/SIGHUP (see signal_cleanup.h).
 * The registry is the program's one piece of global state: a signal handler can reach nothing
 * else. It is filled before the run starts and only read by the handler. */
#define _POSIX_C_SOURCE 200809L
#include "signal_cleanup.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "atomic_file.h"

#define MAX_PATHS 8

static char tmp_paths[MAX_PATHS][4200];
static volatile sig_atomic_t n_paths;

static void on_signal(int sig)
{
    for (int i = 0; i < n_paths; i++)
        unlink(tmp_paths[i]); /* async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);
}

void cd_cleanup_on_signal(const char *path)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction sa;
    if (!path || strcmp(path, "-") == 0 || n_paths >= MAX_PATHS)
        return;
    cd_atomic_tmp_name(path, tmp_paths[n_paths], sizeof tmp_paths[0]);
    n_paths++;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        /* a signal the caller ignores (nohup) stays ignored */
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
            sigaction(sigs[i], &sa, NULL);
    }
}
