/* runconfig.c: the diagram's experiment with the command line over it (see runconfig.h).
 */
#include "runconfig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "seed.h"
#include "settings_check.h"
#include "solver.h"

/* One <experiment> element over c. 0, or -1 after reporting. */
static int read_element(fdc_run_config *c, const fdc_net_setting *el, fdc_diag *diag) {
  double order = 0, max_steps = (double)c->max_steps;
  int rc = 0;
  rc |= fdc_net_setting_number(el, "start", &c->start, diag);
  rc |= fdc_net_setting_number(el, "stop", &c->stop, diag);
  rc |= fdc_net_setting_number(el, "rtol", &c->rtol, diag);
  rc |= fdc_net_setting_number(el, "atol", &c->atol, diag);
  rc |= fdc_net_setting_number(el, "step", &c->step, diag);
  rc |= fdc_net_setting_number(el, "max-step", &c->max_step, diag);
  rc |= fdc_net_setting_number(el, "dt-out", &c->dt_out, diag);
  rc |= fdc_net_setting_number(el, "order", &order, diag);
  rc |= fdc_net_setting_number(el, "max-steps", &max_steps, diag);
  /* Converting an out-of-range double to an integer is undefined. */
  if (order > 100) {
    fdc_error_at(diag, el->at.file, el->at.line,
                 "order='%g': ARKODE's methods go up to order 8 or so", order);
    rc = -1;
  } else if (max_steps > 1e15) {
    fdc_error_at(diag, el->at.file, el->at.line, "max-steps='%g' is above 1e15",
                 max_steps);
    rc = -1;
  } else {
    c->order = (int)order;
    c->max_steps = (long)max_steps;
  }
  const char *seed = fdc_net_setting_get(el, "seed");
  if (seed && fdc_seed_parse(seed, &c->seed) != 0) {
    fdc_error_at(diag, el->at.file, el->at.line,
                 "seed='%s' is not an integer from 0 to 18446744073709551615", seed);
    rc = -1;
  }
  const char *method = fdc_net_setting_get(el, "method");
  char err[300];
  if (method && fdc_method_parse(method, c, err, sizeof err) != 0) {
    fdc_error_at(diag, el->at.file, el->at.line, "method='%s': %s", method, err);
    rc = -1;
  }
  return rc;
}

/* The command line's settings over c. 0, or -1 after reporting. */
static int merge(fdc_run_config *c, const fdc_run_overrides *o, fdc_diag *diag) {
  if (o->has_start) c->start = o->start;
  if (o->has_stop) c->stop = o->stop;
  if (o->has_rtol) c->rtol = o->rtol;
  if (o->has_atol) c->atol = o->atol;
  if (o->has_step) c->step = o->step;
  if (o->has_seed) c->seed = o->seed;
  if (o->has_dt_out) {
    c->dt_out = o->dt_out;
    c->dt_out_given = 1;
  }
  if (o->output) c->output = o->output;
  char err[300];
  if (o->method && fdc_method_parse(o->method, c, err, sizeof err) != 0) {
    fdc_error_at(diag, NULL, 0, "--method '%s': %s", o->method, err);
    return -1;
  }
  return 0;
}

/* The times, once they are final; sets dt_out to its default unless given.
   0, or -1 after an error at file:line (file NULL: the command line). */
static int check_times(fdc_run_config *x, fdc_diag *diag, const char *file, long line) {
  double span = x->stop - x->start;
  if (!(x->stop > x->start)) {
    fdc_error_at(diag, file, line, "stop (%g) must be after start (%g)", x->stop,
                 x->start);
    return -1;
  }
  if (!isfinite(span)) {
    fdc_error_at(diag, file, line,
                 "the time span from start (%g) to stop (%g) is not a finite number",
                 x->start, x->stop);
    return -1;
  }
  if (!x->dt_out_given) x->dt_out = span / 100.0;
  if (span / x->dt_out > 1e8) {
    /* A run that could never finish writing is refused up front. */
    fdc_error_at(diag, file, line, "dt-out='%g' asks for %.3g output rows; at most 1e8",
                 x->dt_out, span / x->dt_out);
    return -1;
  }
  return 0;
}

/* The settings ARKODE can honour (settings_check.h), each located where its
   values came from: the command line when it set one of them, otherwise
   file:line. 0, or -1 after reporting. */
static int check_settings(const fdc_run_config *c, const fdc_run_overrides *o,
                          fdc_diag *diag, const char *file, long line) {
  const struct {
    int (*check)(const fdc_run_config *, char *, size_t);
    int from_cli;
  } checks[] = {
      {fdc_settings_check_tolerances, o->has_rtol || o->has_atol},
      {fdc_settings_check_order, o->method != NULL},
      {fdc_settings_check_resolution,
       o->has_start || o->has_stop || o->has_dt_out || o->has_step},
      {fdc_settings_check_steps, o->has_step || o->has_dt_out},
  };
  char err[400];
  for (size_t i = 0; i < sizeof checks / sizeof checks[0]; i++) {
    if (checks[i].check(c, err, sizeof err) == 0) continue;
    fdc_error_at(diag, checks[i].from_cli ? NULL : file, checks[i].from_cli ? 0 : line,
                 "%s", err);
    return -1;
  }
  return 0;
}

int fdc_run_config_make(fdc_run_config *c, const fdc_netlist *nl,
                        const fdc_run_overrides *cli, fdc_diag *diag) {
  static const fdc_run_overrides none = {0};
  const fdc_run_overrides *o = cli ? cli : &none;
  *c = (fdc_run_config){.stop = 10,
                        .rtol = 1e-6,
                        .atol = 1e-8,
                        .max_steps = 100000,
                        .seed = FDC_DEFAULT_SEED};
  int rc = 0;
  for (int k = 0; k < nl->nexperiments; k++)
    rc |= read_element(c, &nl->experiments[k], diag);
  if (rc != 0) return -1;
  c->dt_out_given = c->dt_out > 0;
  if (merge(c, o, diag) != 0) return -1;
  /* The last <experiment> is where the times are checked, unless the
     command line set one of them. */
  const fdc_net_setting *at =
      nl->nexperiments > 0 ? &nl->experiments[nl->nexperiments - 1] : NULL;
  int times_from_cli = o->has_start || o->has_stop || o->has_dt_out;
  const char *file = at ? at->at.file : nl->path;
  long line = at ? at->at.line : 0;
  if (check_times(c, diag, times_from_cli ? NULL : file, times_from_cli ? 0 : line) != 0)
    return -1;
  return check_settings(c, o, diag, file, line);
}
