/*
 * batch_metrics.h: a batch case's summary metrics, gathered by a sink as
 * the flight runs (final value, minimum, maximum and RMS of a signal
 * element over the output rows; the time a stop condition fired) and
 * from the trim (a trim variable's value, the largest residual).
 */
#ifndef FDC_BATCH_METRICS_H
#define FDC_BATCH_METRICS_H

#include "batch_plan.h"
#include "csvout.h"
#include "model.h"
#include "solver.h"
#include "trim.h"

typedef struct fdc_batch_acc {
  int signal, element;
  double final, min, max, sumsq;
  long n;
} fdc_batch_acc;

typedef struct fdc_batch_summary {
  const fdc_batch_plan *plan;
  fdc_batch_acc *acc; /* one per metric */
  fdc_csv *log;       /* the case's full log as well, or NULL */
} fdc_batch_summary;

/* Checks every metric's signal against m; errors located at the plan. */
int fdc_batch_summary_init(fdc_batch_summary *s, const fdc_batch_plan *plan,
                           const fdc_model *m, fdc_diag *diag);

/* Looks the signals up again in m (a model built again for a case). */
int fdc_batch_summary_bind(fdc_batch_summary *s, const fdc_model *m, char *err,
                           size_t len);

/* The output calls the metrics' signals need (and the stop conditions'),
   for fdc_simulate_rows: a summary row evaluates nothing else. 0, or -1
   when out of memory. */
int fdc_batch_summary_calls(const fdc_batch_summary *s, const fdc_model *m,
                            fdc_calls *out);

/* The sink's two functions (ctx: the summary). */
int fdc_batch_summary_begin(void *ctx, const fdc_model *m);
int fdc_batch_summary_row(void *ctx, const fdc_model *m, double t);

/* The flight's metrics into metrics[] (by the plan's order). */
void fdc_batch_summary_finish(const fdc_batch_summary *s, const fdc_run_result *res,
                              double *metrics);

/* The trim's metrics into metrics[]. */
void fdc_batch_summary_trim(const fdc_batch_summary *s, const fdc_trim_result *tr,
                            double *metrics);

void fdc_batch_summary_free(fdc_batch_summary *s);

#endif
