/*
 * model_api.c: the first API of fdc/fdc.h (fdc_open, fdc_rhs, fdc_run_csv):
 * a built model, its states and its right-hand side, a run to CSV.
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <string.h>

#include "build.h"
#include "csvout.h"
#include "solver.h"

fdc_model *fdc_open(const char *diagram_path, char *err, size_t errlen) {
  fdc_diag diag;
  fdc_diag_init(&diag, NULL);
  fdc_model *m = fdc_model_load(diagram_path, NULL, 0, NULL, &diag);
  if (!m && err && errlen) snprintf(err, errlen, "%s", diag.first);
  return m;
}

int fdc_num_states(const fdc_model *m) { return m->nx; }

const char *fdc_state_name(const fdc_model *m, int i) {
  return i >= 0 && i < m->nx ? m->state_names[i] : NULL;
}

void fdc_initial_state(const fdc_model *m, double *x0) {
  memcpy(x0, m->x0, (size_t)m->nx * sizeof *x0);
}

void fdc_rhs(fdc_model *m, double t, const double *x, double *dx) {
  fdc_model_derivatives(m, t, x, dx);
}

int fdc_run_csv(fdc_model *m, FILE *out, char *msg, size_t msglen) {
  fdc_csv csv;
  fdc_csv_init(&csv, out);
  fdc_sink sink = {fdc_csv_begin, fdc_csv_row, &csv};
  fdc_run_result res;
  int status = fdc_simulate(m, NULL, &sink, NULL, &res);
  if (fdc_csv_finish(&csv) != 0 && status == FDC_OK) status = FDC_ERR_IO;
  if (msg && msglen) snprintf(msg, msglen, "%s", res.message);
  return status;
}

void fdc_close(fdc_model *m) { fdc_model_free(m); }
