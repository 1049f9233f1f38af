/*
 * batch_plan.h: a batch study's plan (<batch>, docs/fdc.xsd, docs/batch.md)
 * and the values of its cases.
 *
 * The cases are the grid's points (every combination of the <grid>
 * variables, the last one fastest) times the <random> draws: case i is
 * grid point i / draws, draw i % draws. A case's random values depend
 * only on the plan's seed, the case index and the variable's place in the
 * plan (a counter-based generator), never on which thread or shard runs
 * it or in what order.
 */
#ifndef FDC_BATCH_PLAN_H
#define FDC_BATCH_PLAN_H

#include <stdint.h>

#include "diag.h"

/* Most cases one plan may hold. */
#define FDC_BATCH_MAX_CASES 1000000000000LL

typedef enum fdc_batch_dist {
  FDC_BATCH_LIST = 0,  /* grid: values[] */
  FDC_BATCH_UNIFORM,   /* lo .. hi */
  FDC_BATCH_NORMAL,    /* mean a, sd b, optionally truncated to lo .. hi */
  FDC_BATCH_LOGNORMAL, /* ln x ~ N(a, b), optionally truncated to lo .. hi */
  FDC_BATCH_SEED       /* an integer 1 .. 2^31 - 1 */
} fdc_batch_dist;

typedef struct fdc_batch_var {
  char *name;   /* the results column */
  char *target; /* as written: a --set path, a data entry, an input, a state, trim.X */
  fdc_batch_dist dist;
  double *values; /* FDC_BATCH_LIST */
  long nvalues;
  double a, b, lo, hi;
  double cdf_lo, cdf_hi; /* truncation in standard-normal terms */
  long line;             /* in the plan */
} fdc_batch_var;

typedef enum fdc_batch_metric_kind {
  FDC_METRIC_FINAL = 0,
  FDC_METRIC_MIN,
  FDC_METRIC_MAX,
  FDC_METRIC_RMS,
  FDC_METRIC_STOP_TIME,
  FDC_METRIC_TRIM
} fdc_batch_metric_kind;

typedef struct fdc_batch_metric {
  char *name;
  fdc_batch_metric_kind kind;
  char *ref; /* signal element, or trim variable ("residual": the largest |F|) */
  long line;
} fdc_batch_metric;

typedef struct fdc_batch_trim {
  int enabled, fly; /* fly: run the flight after the trim (default 1) */
  char *kind, *free, *fix, *drift, *states;
  double V, H, psi, gamma, climb_rate, rate, phi, tol;
  int has_V, has_H, has_psi, has_gamma, has_climb_rate, has_rate, has_phi, has_tol;
  long max_iter;
  long line;
} fdc_batch_trim;

typedef struct fdc_batch_plan {
  char *path;    /* the plan file */
  char *diagram; /* relative to the current directory */
  char *init;    /* operating point, or NULL */
  char *case_log_dir;
  uint64_t seed;
  uint64_t hash; /* of the plan file's bytes: parts of one study carry it */
  double start, stop, dt_out;
  int has_start, has_stop, has_dt_out;
  fdc_batch_var *vars; /* the grid's, then the random ones */
  int nvars, ngrid;
  long long draws; /* 1 without <random> */
  long long ncases;
  fdc_batch_trim trim;
  fdc_batch_metric *metrics;
  int nmetrics;
} fdc_batch_plan;

/* Reads and checks a plan; 0, or -1 after located errors. */
int fdc_batch_plan_load(fdc_batch_plan *p, const char *path, fdc_diag *diag);

void fdc_batch_plan_free(fdc_batch_plan *p);

/* The nvars values of case index (0 <= index < ncases) into out. */
void fdc_batch_case_values(const fdc_batch_plan *p, long long index, double *out);

/* The uniform number in (0, 1) the generator gives for (seed, index,
   stream): a pure function of the three. */
double fdc_batch_uniform(uint64_t seed, long long index, int stream);

/* FNV-1a, 64 bits. */
uint64_t fdc_batch_hash(const void *data, size_t n, uint64_t h);

#endif
