/* progress.c: a progress line on a terminal (see progress.h). */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const double REDRAW_INTERVAL = 0.1; /* s */

static double wall_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void fdc_progress_init(fdc_progress *p, FILE *stream, double start, double stop,
                       int quiet) {
  memset(p, 0, sizeof *p);
  p->start = start;
  p->stop = stop;
  p->wall0 = wall_s();
  p->delay = 1.0;
  const char *d = getenv("FDC_PROGRESS_DELAY");
  if (d && *d) {
    char *end;
    double v = strtod(d, &end);
    if (!*end && v >= 0 && v < 3600) p->delay = v;
  }
  if (!quiet && stream && isatty(fileno(stream)) && stop > start) p->out = stream;
}

/* Time to draw: past the delay and the redraw interval. Sets *elapsed. */
static int due(fdc_progress *p, double *elapsed) {
  if (!p->out) return 0;
  double now = wall_s();
  *elapsed = now - p->wall0;
  if (*elapsed < p->delay || now - p->last_draw < REDRAW_INTERVAL) return 0;
  p->last_draw = now;
  p->shown = 1;
  return 1;
}

void fdc_progress_init_count(fdc_progress *p, FILE *stream, const char *what, int quiet) {
  fdc_progress_init(p, stream, 0, 1, quiet);
  p->what = what;
}

void fdc_progress_count(fdc_progress *p, long count, double value) {
  double elapsed;
  if (!due(p, &elapsed)) return;
  fprintf(p->out, "\r%s: %ld evaluations, largest rate %.2g (%.0f s)\033[K", p->what,
          count, value, elapsed);
  fflush(p->out);
}

void fdc_progress_on_evaluation(void *ctx, long evaluations, double max_rate) {
  fdc_progress_count(ctx, evaluations, max_rate);
}

/* The fraction of the span done at t, and the wall time left, as text. */
static double fraction_done(const fdc_progress *p, double t, double elapsed, char *left,
                            size_t len) {
  double done = (t - p->start) / (p->stop - p->start);
  if (!(done >= 0)) done = 0;
  if (done > 1) done = 1;
  if (done > 0) {
    double rest = elapsed * (1 - done) / done;
    if (rest < 120)
      snprintf(left, len, "%.0f s left", ceil(rest));
    else
      snprintf(left, len, "%.0f min left", ceil(rest / 60));
  } else {
    snprintf(left, len, "time left unknown");
  }
  return done;
}

void fdc_progress_init_cases(fdc_progress *p, FILE *stream, long long total, int quiet) {
  fdc_progress_init(p, stream, 0, (double)total, quiet);
}

void fdc_progress_cases(fdc_progress *p, long long done_cases) {
  double elapsed;
  if (!due(p, &elapsed)) return;
  char left[48];
  double done = fraction_done(p, (double)done_cases, elapsed, left, sizeof left);
  fprintf(p->out, "\rbatch: %lld of %.0f cases  %3.0f%%  %.3g cases/s  %s\033[K",
          done_cases, p->stop, 100 * done, (double)done_cases / elapsed, left);
  fflush(p->out);
}

void fdc_progress_update(fdc_progress *p, double t) {
  double elapsed;
  if (!due(p, &elapsed)) return;
  char left[48];
  double done = fraction_done(p, t, elapsed, left, sizeof left);
  double speed = (t - p->start) / elapsed;
  /* \r and erase-to-end: the line is rewritten where it is. */
  fprintf(p->out, "\rt = %.4g s of %.4g s  %3.0f%%  %.3gx real time  %s\033[K", t,
          p->stop, 100 * done, speed, left);
  fflush(p->out);
}

void fdc_progress_done(fdc_progress *p) {
  if (p->out && p->shown) {
    fputs("\r\033[K", p->out);
    fflush(p->out);
  }
  p->shown = 0;
}
