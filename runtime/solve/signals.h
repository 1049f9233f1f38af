/*
 * signals.h: the signals that end a run early, and how. SIGINT, SIGTERM,
 * SIGHUP, SIGALRM, SIGUSR1 and SIGUSR2 set a flag that the solver polls:
 * the run stops after the row under way, every whole row is kept, and it
 * exits 7 ("interrupted"). SIGXFSZ (a file size limit, ulimit -f) is
 * ignored, so the write that passes the limit fails with EFBIG and is
 * handled like a full disk (exit 5, the file cut back to its last whole
 * row). SIGPIPE keeps its default (a reader that went away ends fdcrun,
 * as it ends any program in a pipeline); SIGKILL cannot be caught.
 */
#ifndef FDC_SIGNALS_H
#define FDC_SIGNALS_H

#include <signal.h>

/* 0, or FDC_SIGNAL_BASE + the number of the signal that asked the run to
   stop (SIGHUP is 1, so the number alone would look like any other flag). */
#define FDC_SIGNAL_BASE 0x100
extern volatile sig_atomic_t fdc_signal_caught;

/* Installs the handlers above; 0, or -1 if one could not be. */
int fdc_signals_catch(void);

/* Only the SIGXFSZ part: for commands that do not poll the flag (trim,
   lin), whose writes then fail with EFBIG and are reported. */
int fdc_signals_file_limit(void);

/* "SIGHUP" and the like for a value of fdc_signal_caught; NULL for a flag
   that no signal set. */
const char *fdc_signal_name(int flag);

#endif
