/* signals.c: the signals that end a run early (see signals.h). */
#define _POSIX_C_SOURCE 200809L
#include "signals.h"

#include <string.h>

volatile sig_atomic_t fdc_signal_caught;

static const struct {
  int sig;
  const char *name;
} stopping[] = {
    {SIGINT, "SIGINT"},   {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"},
    {SIGALRM, "SIGALRM"}, {SIGUSR1, "SIGUSR1"}, {SIGUSR2, "SIGUSR2"},
};

static void on_signal(int sig) { fdc_signal_caught = FDC_SIGNAL_BASE + sig; }

int fdc_signals_catch(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESTART; /* a write under way is finished, not cut short */
  sigemptyset(&sa.sa_mask);
  int rc = 0;
  for (size_t i = 0; i < sizeof stopping / sizeof stopping[0]; i++)
    rc |= sigaction(stopping[i].sig, &sa, NULL);
  rc |= fdc_signals_file_limit();
  return rc == 0 ? 0 : -1;
}

int fdc_signals_file_limit(void) {
  struct sigaction ignore;
  memset(&ignore, 0, sizeof ignore);
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  return sigaction(SIGXFSZ, &ignore, NULL) == 0 ? 0 : -1;
}

const char *fdc_signal_name(int flag) {
  for (size_t i = 0; i < sizeof stopping / sizeof stopping[0]; i++)
    if (FDC_SIGNAL_BASE + stopping[i].sig == flag) return stopping[i].name;
  return NULL;
}
