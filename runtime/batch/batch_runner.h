/*
 * batch_runner.h: running a batch study's cases on one model, over and
 * over, without reading any file again.
 *
 * A runner belongs to one thread. It keeps its own parsed diagram (so a
 * case may change a data entry in it) and a model built once. Between
 * cases it puts back what a case changes: the initial states and the
 * Constant values (a trim writes both; a case's input and state values
 * are written there). By the block contract (fdc/block.h) a run changes
 * nothing else in a model. A case that changes a block parameter or a
 * data entry is built again from the parsed documents with the new
 * values (as `--set` would build it); nothing is parsed again.
 *
 * This is the whole of what the batch command needs from a model, so
 * that it can move onto the public API without touching the rest.
 */
#ifndef FDC_BATCH_RUNNER_H
#define FDC_BATCH_RUNNER_H

#include "batch_plan.h"

typedef struct fdc_batch_runner fdc_batch_runner;

/* What one case gave. */
typedef struct fdc_batch_outcome {
  int status;         /* fdc_status: FDC_OK, FDC_ERR_NO_TRIM, FDC_ERR_SOLVER, ... */
  char message[1300]; /* why not, or "" */
  double *metrics;    /* plan->nmetrics values; NaN where there is none */
} fdc_batch_outcome;

/*
 * Loads the plan's diagram (and operating point), builds the model and
 * checks every target, signal and trim variable the plan names. NULL
 * after errors located at the plan (or the diagram).
 */
fdc_batch_runner *fdc_batch_runner_new(const fdc_batch_plan *plan,
                                       const char *const *lib_dirs, int nlib_dirs,
                                       fdc_diag *diag);

/* Runs case index with the plan's values for it (fdc_batch_case_values).
   out->metrics must have room for plan->nmetrics. Returns out->status. */
int fdc_batch_runner_run(fdc_batch_runner *r, long long index, const double *values,
                         fdc_batch_outcome *out);

void fdc_batch_runner_free(fdc_batch_runner *r);

#endif
