/*
 * bench_util.h: the clocks and the median the benchmark programs share.
 * Evaluation timings use the thread's CPU time (on a busy machine the time
 * the thread spends descheduled is not the code's); flights, wall time.
 */
#ifndef FDC_BENCH_UTIL_H
#define FDC_BENCH_UTIL_H

#include <stdlib.h>
#include <time.h>

static inline double bench_clock_ns(clockid_t which) {
  struct timespec ts;
  clock_gettime(which, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static inline double now_ns(void) { return bench_clock_ns(CLOCK_THREAD_CPUTIME_ID); }
static inline double wall_ns(void) { return bench_clock_ns(CLOCK_MONOTONIC); }

static inline int bench_cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of v[0 .. n-1]; sorts v. */
static inline double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, bench_cmp_double);
  return v[n / 2];
}

#endif
