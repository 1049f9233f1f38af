/*
 * progress.h: one updating progress line on a terminal for work that takes
 * more than about a second (a run, a batch):
 *
 *   t = 312.4 s of 600 s  52%  38x real time  8 s left
 *
 * Nothing is shown when the stream is not a terminal or quiet is set, or
 * for work that ends within the first second. The line is redrawn at most
 * ten times a second and erased at the end.
 */
#ifndef FDC_PROGRESS_H
#define FDC_PROGRESS_H

#include <stdio.h>

typedef struct fdc_progress {
  FILE *out;          /* NULL: disabled */
  double start, stop; /* the simulated span */
  double wall0, last_draw, delay;
  int shown;
  const char *what; /* count mode: what is counted for */
} fdc_progress;

/* Progress of simulated time from start to stop, on stream (stderr). The
   delay before the line appears is 1 s, or FDC_PROGRESS_DELAY seconds
   from the environment (for tests). */
void fdc_progress_init(fdc_progress *p, FILE *stream, double start, double stop,
                       int quiet);
void fdc_progress_update(fdc_progress *p, double t);
/* Work without a known end (a trim): the line shows a count and a value,
   "trim: 5210 evaluations, largest rate 3.1e-06 (2 s)". */
void fdc_progress_init_count(fdc_progress *p, FILE *stream, const char *what, int quiet);
void fdc_progress_count(fdc_progress *p, long count, double value);
/* fdc_progress_count as a trim's on_evaluation callback (ctx: the progress). */
void fdc_progress_on_evaluation(void *ctx, long evaluations, double max_rate);

/* A batch of total cases: "batch: 1200 of 5000 cases  24%  800 cases/s  5 s left". */
void fdc_progress_init_cases(fdc_progress *p, FILE *stream, long long total, int quiet);
void fdc_progress_cases(fdc_progress *p, long long done);

/* Erases the line, if one was shown. */
void fdc_progress_done(fdc_progress *p);

#endif
