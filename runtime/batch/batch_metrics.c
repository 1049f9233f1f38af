/* batch_metrics.c: summary metrics of a batch case (see batch_metrics.h). */
#define _POSIX_C_SOURCE 200809L
#include "batch_metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int is_signal_metric(const fdc_batch_metric *mt) {
  return mt->kind <= FDC_METRIC_RMS;
}

static int find(const fdc_model *m, const fdc_batch_metric *mt, fdc_batch_acc *a,
                char *err, size_t len) {
  if (fdc_model_find_signal(m, mt->ref, &a->signal, &a->element, err, len) != 0)
    return -1;
  if (a->element < 0) {
    if (m->signals[a->signal].width != 1) {
      snprintf(err, len, "metric '%s': signal '%s' has %d elements; name one", mt->name,
               mt->ref, m->signals[a->signal].width);
      return -1;
    }
    a->element = 0;
  }
  return 0;
}

int fdc_batch_summary_init(fdc_batch_summary *s, const fdc_batch_plan *plan,
                           const fdc_model *m, fdc_diag *diag) {
  memset(s, 0, sizeof *s);
  s->plan = plan;
  s->acc = calloc((size_t)plan->nmetrics + 1, sizeof *s->acc);
  if (!s->acc) {
    fdc_error_at(diag, plan->path, 0, "out of memory");
    return -1;
  }
  int rc = 0;
  for (int k = 0; k < plan->nmetrics; k++) {
    const fdc_batch_metric *mt = &plan->metrics[k];
    char err[700];
    if (is_signal_metric(mt) && find(m, mt, &s->acc[k], err, sizeof err) != 0) {
      fdc_error_at(diag, plan->path, mt->line, "%s", err);
      rc = -1;
    }
  }
  return rc;
}

int fdc_batch_summary_bind(fdc_batch_summary *s, const fdc_model *m, char *err,
                           size_t len) {
  for (int k = 0; k < s->plan->nmetrics; k++)
    if (is_signal_metric(&s->plan->metrics[k]) &&
        find(m, &s->plan->metrics[k], &s->acc[k], err, len) != 0)
      return -1;
  return 0;
}

int fdc_batch_summary_calls(const fdc_batch_summary *s, const fdc_model *m,
                            fdc_calls *out) {
  int *signals = malloc(((size_t)s->plan->nmetrics + 1) * sizeof *signals);
  if (!signals) return -1;
  int n = 0;
  for (int k = 0; k < s->plan->nmetrics; k++)
    if (is_signal_metric(&s->plan->metrics[k])) signals[n++] = s->acc[k].signal;
  int rc = fdc_plan_calls_for(m, signals, n, out);
  free(signals);
  return rc;
}

int fdc_batch_summary_begin(void *ctx, const fdc_model *m) {
  fdc_batch_summary *s = ctx;
  for (int k = 0; k < s->plan->nmetrics; k++) {
    fdc_batch_acc *a = &s->acc[k];
    a->n = 0;
    a->sumsq = 0;
    a->min = INFINITY;
    a->max = -INFINITY;
    a->final = NAN;
  }
  return s->log ? fdc_csv_begin(s->log, m) : 0;
}

int fdc_batch_summary_row(void *ctx, const fdc_model *m, double t) {
  fdc_batch_summary *s = ctx;
  for (int k = 0; k < s->plan->nmetrics; k++) {
    if (!is_signal_metric(&s->plan->metrics[k])) continue;
    fdc_batch_acc *a = &s->acc[k];
    double v = m->signals[a->signal].data[a->element];
    a->final = v;
    if (v < a->min) a->min = v;
    if (v > a->max) a->max = v;
    a->sumsq += v * v;
    a->n++;
  }
  return s->log ? fdc_csv_row(s->log, m, t) : 0;
}

void fdc_batch_summary_finish(const fdc_batch_summary *s, const fdc_run_result *res,
                              double *metrics) {
  for (int k = 0; k < s->plan->nmetrics; k++) {
    const fdc_batch_acc *a = &s->acc[k];
    switch (s->plan->metrics[k].kind) {
    case FDC_METRIC_FINAL:
      metrics[k] = a->n ? a->final : NAN;
      break;
    case FDC_METRIC_MIN:
      metrics[k] = a->n ? a->min : NAN;
      break;
    case FDC_METRIC_MAX:
      metrics[k] = a->n ? a->max : NAN;
      break;
    case FDC_METRIC_RMS:
      metrics[k] = a->n ? sqrt(a->sumsq / (double)a->n) : NAN;
      break;
    case FDC_METRIC_STOP_TIME:
      metrics[k] = res->stop_fired >= 0 ? res->t_end : NAN;
      break;
    case FDC_METRIC_TRIM:
      break;
    }
  }
}

void fdc_batch_summary_trim(const fdc_batch_summary *s, const fdc_trim_result *tr,
                            double *metrics) {
  for (int k = 0; k < s->plan->nmetrics; k++) {
    const fdc_batch_metric *mt = &s->plan->metrics[k];
    if (mt->kind != FDC_METRIC_TRIM) continue;
    if (strcmp(mt->ref, "residual") == 0) {
      metrics[k] = tr->max_residual;
      continue;
    }
    for (int i = 0; i < tr->nvar; i++) {
      const char *name = tr->var[i].name;
      const char *dot = strrchr(name, '.');
      if (strcmp(name, mt->ref) == 0 || (dot && strcmp(dot + 1, mt->ref) == 0))
        metrics[k] = tr->var[i].value;
    }
  }
}

void fdc_batch_summary_free(fdc_batch_summary *s) {
  free(s->acc);
  memset(s, 0, sizeof *s);
}
