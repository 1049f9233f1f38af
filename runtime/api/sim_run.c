/*
 * sim_run.c: stepping and running an fdc_sim: reset, advance, get, and runs
 * that hand their rows to a callback or to arrays.
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <math.h>
#include <string.h>

#include "sim_internal.h"
#include "solver.h"

/* ---- stepping -------------------------------------------------------------------- */

int fdc_sim_reset(fdc_sim *s) {
  fdc_model *m = s->m;
  s->t_now = m->run.start;
  memcpy(s->x_now, m->x0, (size_t)m->nx * sizeof *s->x_now);
  m->t_segment = s->t_now;
  fdc_model_outputs(m, s->t_now, s->x_now);
  return sim_ok(s);
}

double fdc_sim_time(const fdc_sim *s) { return s->t_now; }

void fdc_sim_state(const fdc_sim *s, double *x) {
  memcpy(x, s->x_now, (size_t)s->m->nx * sizeof *x);
}

/* After a run: where it ended. */
static int ended(fdc_sim *s, const fdc_run_result *res) {
  fdc_model *m = s->m;
  if (res->rows > 0) {
    /* fdc_simulate leaves the state of its last row in work_x. */
    s->t_now = res->t_end;
    memcpy(s->x_now, m->work_x, (size_t)m->nx * sizeof *s->x_now);
  }
  m->t_segment = s->t_now;
  fdc_model_outputs(m, s->t_now, s->x_now);
  if (res->status != FDC_OK) return sim_fail(s, res->status, "%s", res->message);
  if (res->message[0])
    sim_fail(s, FDC_OK, "%s", res->message);
  else
    sim_ok(s);
  return FDC_OK;
}

int fdc_sim_advance(fdc_sim *s, double t) {
  if (!isfinite(t) || t < s->t_now)
    return sim_fail(s, FDC_ERR_USAGE, "advance to t = %g: the time reached is %.17g", t,
                    s->t_now);
  if (t == s->t_now) return sim_ok(s);
  fdc_model *m = s->m;
  /* A run restarts the sampled blocks' states and hits at its start: from
     the middle of a flight that would lose them. */
  if (m->nsampled > 0 && s->t_now != m->run.start)
    return sim_fail(
        s, FDC_ERR_USAGE,
        "advance: the diagram has sampled blocks, which can be stepped from the "
        "start only (fdc_sim_reset), not from t = %.17g",
        s->t_now);
  /* The run's configuration for one span from the time reached (no output
     times in between), put back after. */
  fdc_run_config saved = m->run;
  m->run.start = s->t_now;
  m->run.stop = t;
  /* Sampled blocks are hit as a run hits them, on the run's own output
     times (the solver takes a hit due by an output time at that time). */
  if (m->nsampled == 0) m->run.dt_out = t - s->t_now;
  fdc_run_result res;
  fdc_simulate(m, s->x_now, NULL, NULL, &res);
  m->run = saved;
  return ended(s, &res);
}

int fdc_sim_get(fdc_sim *s, const char *name, double *values, int max, int *n) {
  fdc_model *m = s->m;
  int sig, el;
  char err[700];
  const double *v;
  int w;
  if (fdc_model_find_signal(m, name, &sig, &el, err, sizeof err) == 0) {
    v = m->signals[sig].data + (el < 0 ? 0 : el);
    w = el < 0 ? m->signals[sig].width : 1;
  } else {
    int k = fdc_model_find_state(m, name);
    if (k < 0) return sim_fail(s, FDC_ERR_USAGE, "get '%s': %s", name, err);
    v = s->x_now + k;
    w = 1;
  }
  if (n) *n = w;
  if (w > max)
    return sim_fail(s, FDC_ERR_USAGE, "get '%s': %d values, room for %d", name, w, max);
  memcpy(values, v, (size_t)w * sizeof *values);
  return sim_ok(s);
}

typedef struct row_sink {
  fdc_sim *s;
  fdc_row_fn fn;
  void *ctx;
} row_sink;

static int sink_row(void *ctx, const fdc_model *m, double t) {
  row_sink *r = ctx;
  fdc_sim *s = r->s;
  for (int j = 0; j < s->ncols; j++)
    s->row[j] = m->signals[s->cols[j].signal].data[s->cols[j].element];
  return r->fn ? r->fn(r->ctx, t, s->row, s->ncols) : 0;
}

int fdc_sim_run(fdc_sim *s, fdc_row_fn row, void *ctx) {
  fdc_sim_reset(s);
  row_sink r = {s, row, ctx};
  fdc_sink sink = {NULL, sink_row, &r};
  fdc_run_result res;
  fdc_simulate(s->m, s->x_now, &sink, NULL, &res);
  return ended(s, &res);
}

long fdc_sim_max_rows(const fdc_sim *s) {
  const fdc_run_config *x = &s->m->run;
  /* A row at the start, one per output interval (the last at the stop
     time), and one at a stop condition. */
  return (long)ceil((x->stop - x->start) / x->dt_out) + 2;
}

typedef struct arrays {
  double *t, *values;
  long max, n;
} arrays;

static int array_row(void *ctx, double t, const double *values, int ncols) {
  arrays *a = ctx;
  if (a->n >= a->max) return 1;
  a->t[a->n] = t;
  memcpy(a->values + (size_t)a->n * (size_t)ncols, values,
         (size_t)ncols * sizeof *values);
  a->n++;
  return 0;
}

int fdc_sim_run_arrays(fdc_sim *s, double *t, double *values, long max_rows,
                       long *nrows) {
  arrays a = {t, values, max_rows, 0};
  int st = fdc_sim_run(s, array_row, &a);
  if (nrows) *nrows = a.n;
  if (st == FDC_ERR_IO)
    return sim_fail(s, st,
                    "run: more rows than the %ld the arrays hold (fdc_sim_max_rows)",
                    max_rows);
  return st;
}
