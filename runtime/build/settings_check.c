/* settings_check.c: the run settings fdcrun refuses (see settings_check.h). */
#include "settings_check.h"

#include "solver.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

int fdc_settings_check_tolerances(const fdc_run_config *x, char *err, size_t len) {
  if (!(x->rtol >= FDC_MIN_RTOL)) {
    snprintf(err, len,
             "rtol=%g is below %g: a double carries about 16 digits, so ARKODE cannot "
             "honour a tighter relative tolerance",
             x->rtol, FDC_MIN_RTOL);
    return -1;
  }
  if (x->rtol > FDC_MAX_RTOL) {
    snprintf(err, len, "rtol=%g is above %g, an error as large as the value itself",
             x->rtol, FDC_MAX_RTOL);
    return -1;
  }
  if (!(x->atol >= FDC_MIN_ATOL) || !isfinite(x->atol)) {
    snprintf(err, len, "atol=%g must be at least %g and finite", x->atol, FDC_MIN_ATOL);
    return -1;
  }
  return 0;
}

int fdc_settings_check_order(const fdc_run_config *x, char *err, size_t len) {
  if (x->order == 0) return 0;
  if (x->table[0]) {
    snprintf(err, len,
             "order=%d with method %s: a named table has its own order; give one or the "
             "other",
             x->order, x->table);
    return -1;
  }
  /* The orders SUNDIALS 6.4 has default tables for (ERKSTEP_DEFAULT_q,
     ARKSTEP_DEFAULT_DIRK_q); for any other ARKODE falls back silently. */
  static const int erk[] = {2, 3, 4, 5, 6, 8}, dirk[] = {2, 3, 4, 5};
  int implicit = x->method == FDC_METHOD_IMPLICIT;
  const int *have = implicit ? dirk : erk;
  size_t n = implicit ? sizeof dirk / sizeof dirk[0] : sizeof erk / sizeof erk[0];
  for (size_t i = 0; i < n; i++)
    if (have[i] == x->order) return 0;
  char list[64] = "";
  for (size_t i = 0; i < n; i++) {
    size_t at = strlen(list);
    snprintf(list + at, sizeof list - at, "%s%d",
             i == 0       ? ""
             : i + 1 == n ? " and "
                          : ", ",
             have[i]);
  }
  snprintf(err, len, "order=%d: the %s method has orders %s", x->order,
           implicit ? "implicit" : "explicit (erk)", list);
  return -1;
}

/* One interval against the time resolution near t_max. */
static int resolved(const char *what, double dt, double t_max, char *err, size_t len) {
  double spacing = nextafter(t_max, INFINITY) - t_max;
  double least = FDC_TIME_RESOLUTION * spacing;
  if (dt <= 0 || dt >= least) return 0;
  snprintf(err, len,
           "%s%g is too fine for times near %g, where a double resolves only %.3g: "
           "use at least %.3g, or times nearer 0",
           what, dt, t_max, spacing, least);
  return -1;
}

int fdc_settings_check_resolution(const fdc_run_config *x, char *err, size_t len) {
  double t_max = fmax(fabs(x->start), fabs(x->stop));
  if (resolved("the span from start to stop, ", x->stop - x->start, t_max, err, len) != 0)
    return -1;
  if (resolved("dt-out=", x->dt_out, t_max, err, len) != 0) return -1;
  if (resolved("step=", x->step, t_max, err, len) != 0) return -1;
  return resolved("max-step=", x->max_step, t_max, err, len);
}

int fdc_settings_check_steps(const fdc_run_config *x, char *err, size_t len) {
  if (!(x->step > 0)) return 0;
  if (x->max_step > 0) {
    snprintf(err, len,
             "step=%g fixes the step size, and max-step=%g would not bound it: give one "
             "or the other",
             x->step, x->max_step);
    return -1;
  }
  if (x->step > x->dt_out) {
    snprintf(err, len,
             "step=%g is longer than dt-out=%g: each output time ends a step, so the "
             "solver would take shorter ones; use a step of at most %g",
             x->step, x->dt_out, x->dt_out);
    return -1;
  }
  return 0;
}

int fdc_settings_check_model(const fdc_model *m, char *err, size_t len) {
  /* nx^2 doubles: a diagram with 10^5 states would ask for 80 GB. */
  if (m->run.method == FDC_METHOD_IMPLICIT && m->nx > FDC_MAX_DENSE_STATES) {
    snprintf(
        err, len,
        "the implicit method handles at most %d states (its Newton matrix is dense); "
        "this diagram has %d: use method erk",
        FDC_MAX_DENSE_STATES, m->nx);
    return -1;
  }
  return 0;
}

int fdc_settings_check_stop_exit(double code, char *err, size_t len) {
  if (code == 0 || (code >= FDC_STOP_EXIT_MIN && code <= FDC_STOP_EXIT_MAX)) return 0;
  snprintf(err, len,
           "exit=%g: a stop condition exits with 0 or a code from %d to %d (1 to 8 are "
           "fdcrun's own, 126 and up a shell reads as a failure to run or a signal)",
           code, FDC_STOP_EXIT_MIN, FDC_STOP_EXIT_MAX);
  return -1;
}
