/*
 * solver.h: running a model through time with SUNDIALS ARKODE.
 *
 * Every SUNDIALS call of the time integration lives in solver.c, so the
 * integrator can change without touching blocks. The run is split into
 * segments at the blocks' declared events (the solver stops exactly
 * there and restarts); rows go to a sink at every output time, at each
 * stop condition and at the final time.
 */
#ifndef FDC_SOLVER_H
#define FDC_SOLVER_H

#include <signal.h>

#include "model.h"

/* Most states the implicit method's dense Newton matrix is made for
   (2000^2 doubles are 32 MB). */
#define FDC_MAX_DENSE_STATES 2000

typedef struct fdc_sink {
  /* Called once before the first row; nonzero stops the run (I/O error). */
  int (*begin)(void *ctx, const fdc_model *m);
  /* One row at time t; the model's signals hold the values at t. */
  int (*row)(void *ctx, const fdc_model *m, double t);
  void *ctx;
} fdc_sink;

typedef struct fdc_run_result {
  int status;     /* FDC_OK, FDC_ERR_SOLVER, FDC_ERR_INTERRUPT, FDC_ERR_IO */
  int exit_code;  /* what fdcrun should exit with */
  double t_end;   /* time of the last row written */
  int stop_fired; /* index of the stop condition that ended the run, or -1 */
  long steps;
  long rhs_evals;
  long rows;
  int located; /* message begins with the failed block's file:line */
  char message[900];
} fdc_run_result;

/*
 * Runs m from m->run.start with initial state x0 (m->x0 when NULL).
 * interrupt, when non-NULL, is polled: a nonzero value ends the run with
 * the rows so far. Afterwards m->work_x holds the state at res->t_end.
 * Returns res->status.
 */
int fdc_simulate(fdc_model *m, const double *x0, const fdc_sink *sink,
                 volatile sig_atomic_t *interrupt, fdc_run_result *res);

/*
 * The same, where the sink reads only some signals: a row evaluates only
 * the output calls rows lists (fdc_plan_calls_for those signals, which
 * takes in the stop conditions' too), every output when rows is NULL.
 * The run and the signals listed are exactly fdc_simulate's.
 */
int fdc_simulate_rows(fdc_model *m, const double *x0, const fdc_sink *sink,
                      const fdc_calls *rows, volatile sig_atomic_t *interrupt,
                      fdc_run_result *res);

/*
 * Sets x->method and x->table from a method name: erk (explicit, the
 * default), implicit, or one of ARKODE's Butcher table names. -1 with a
 * message for a name fdc does not know.
 */
int fdc_method_parse(const char *text, fdc_run_config *x, char *err, size_t len);

#endif
