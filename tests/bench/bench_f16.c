/*
 * bench_f16: what one evaluation of the F-16's right-hand side costs
 * through the runtime (fdc_model_derivatives on diagrams/f16.xml: Lookup
 * and Fcn blocks over FDC's 12 ODEs) next to the same arithmetic hand-fused
 * in C (f16_fused.c), where the time goes block by block, and 60 s flights
 * with output at 100 Hz written as CSV, the F-16's and the Beaver's.
 *
 *   build/tests/bench/bench_f16
 *
 * Figures only, printed; nothing here is a timed test. It first checks
 * that runtime and fused function give the same xdot at three states (to
 * 1e-10 relative: muparser's ^ and constants round differently) and
 * exits 1 if they do not.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "build.h"
#include "csvout.h"
#include "f16_fused.h"
#include "instance.h"
#include "model.h"
#include "oppoint.h"
#include "solver.h"

enum { NX = 13, BATCHES = 101, N = 20000 };

/* run: the run settings over the diagram's, or NULL. */
static fdc_model *load_with(const char *rel, const fdc_run_overrides *run) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", FDC_SOURCE_DIR, rel);
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  const char *dirs[] = {FDC_SOURCE_DIR "/lib"};
  fdc_build_options opt = {.run = run};
  fdc_model *m = fdc_model_load(path, dirs, 1, &opt, &d);
  if (!m) {
    fprintf(stderr, "bench_f16: %s did not load\n", path);
    exit(3);
  }
  return m;
}

static fdc_model *load(const char *rel) { return load_with(rel, NULL); }

static const fdc_value *param(fdc_model *m, const char *path, const char *name) {
  fdc_model_block *mb = fdc_model_find_block(m, path);
  int k = mb ? fdc_param_index(mb->b.type, name) : -1;
  if (k < 0) {
    fprintf(stderr, "bench_f16: no parameter %s on block '%s'\n", name, path);
    exit(3);
  }
  return &mb->values[k];
}

/* A Lookup block's breakpoints and table. */
static f16_table table(fdc_model *m, const char *path) {
  const fdc_value *b1 = param(m, path, "bp1"), *b2 = param(m, path, "bp2");
  f16_table t = {b1->v, NULL, b1->count, 0, param(m, path, "table")->v};
  if (b2->count > 1) t.bp2 = b2->v, t.n2 = b2->count;
  return t;
}

static void fill(f16_fused *f, fdc_model *m) {
  f->damp = table(m, "f16.aero.damp");
  f->cx = table(m, "f16.aero.cx");
  f->cz = table(m, "f16.aero.cz");
  f->cm = table(m, "f16.aero.cm");
  f->cl = table(m, "f16.aero.cl");
  f->cn = table(m, "f16.aero.cn");
  f->dlda = table(m, "f16.aero.dlda");
  f->dldr = table(m, "f16.aero.dldr");
  f->dnda = table(m, "f16.aero.dnda");
  f->dndr = table(m, "f16.aero.dndr");
  f->tidle = table(m, "f16.engine.tidle");
  f->tmil = table(m, "f16.engine.tmil");
  f->tmax = table(m, "f16.engine.tmax");
  memcpy(f->gm1, param(m, "f16.gravity", "GM1")->v, sizeof f->gm1);
  memcpy(f->gm2, param(m, "f16.eom.odes.pqrdot", "GM2")->v, sizeof f->gm2);
  f->g0 = param(m, "f16.airdata.adc", "p1")->v[0];
  f->xcg = param(m, "f16.aero.buildup", "p1")->v[0];
  f->xcgr = param(m, "f16.aero.buildup", "p2")->v[0];
  f->he = param(m, "f16.engine.thrust", "p1")->v[0];
}

typedef struct bench {
  fdc_model *m;
  f16_fused f;
  double *u; /* the Constant's four values */
  double x[NX], dx[NX];
} bench;

typedef struct state_case {
  const char *what;
  double x[NX], u[4];
} state_case;

/* Model order: POW, V alpha beta p q r psi theta phi xe ye H. */
static const state_case cases[] = {
    {"the book's check case",
     {90, 500, 0.5, -0.2, 0.7, -0.8, 0.9, -1, 1, -1, 1000, 900, 10000},
     {0.9, 20, -15, -20}},
    {"level trim, 502 ft/s",
     {8.9964605750826419, 502, 0.036910941446854244, 0, 0, 0, 0, 0, 0.036910941446854237,
      0, 0, 0, 0},
     {0.13853496419899336, -0.75877986738716197, 0, 0}},
    {"turn, 0.3 rad/s",
     {64.123608724973451, 502, 0.23926279906774117, 0.0005062688363354752,
      -0.014996193845221001, 0.29338110788625499, 0.060849319680585996, 0,
      0.050008153738436346, 1.3662888227348646, 0, 0, 0},
     {0.83496001805581688, -1.4817671348734189, 0.09552655225311342,
      -0.41179818137461532}},
};

static int check_agreement(bench *bn) {
  int ok = 1;
  double scale[NX] = {0};
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    memcpy(bn->u, cases[c].u, sizeof cases[c].u);
    double a[NX], b[NX];
    fdc_model_derivatives(bn->m, 0.0, cases[c].x, a);
    f16_fused_xdot(&bn->f, cases[c].x, bn->u, b);
    double worst = 0;
    for (int i = 0; i < NX; i++) {
      /* Trimmed rates are residuals of terms that cancel: compare them
         against the size each has at the check case (the first). */
      if (c == 0) scale[i] = fmax(fabs(a[i]), fabs(b[i]));
      double ref = fmax(fmax(fabs(a[i]), fabs(b[i])), scale[i]);
      worst = fmax(worst, fabs(a[i] - b[i]) / ref);
    }
    printf("  %-24s max relative difference %.2g\n", cases[c].what, worst);
    if (!(worst <= 1e-10)) ok = 0;
  }
  return ok;
}

static void eval_runtime(bench *bn) { fdc_model_derivatives(bn->m, 0.0, bn->x, bn->dx); }
static void eval_fused(bench *bn) { f16_fused_xdot(&bn->f, bn->x, bn->u, bn->dx); }

static double time_it(void (*what)(bench *), bench *bn) {
  double t[BATCHES];
  for (int k = 0; k < 3 * N; k++)
    what(bn);
  for (int b = 0; b < BATCHES; b++) {
    double t0 = now_ns();
    for (int k = 0; k < N; k++)
      what(bn);
    t[b] = (now_ns() - t0) / N;
  }
  return median(t, BATCHES);
}

static void per_block(bench *bn, double total) {
  fdc_model *m = bn->m;
  fdc_model_derivatives(m, 0.0, bn->x, bn->dx);
  double by_type[3] = {0}, sum = 0;
  printf("\nper call of the evaluation (the block function alone, median of %d x %d):\n",
         BATCHES, N);
  for (int k = 0; k < m->plan.nrhs_calls; k++) {
    const fdc_call *c = &m->plan.rhs_calls[k];
    double t[BATCHES];
    for (int b = 0; b < BATCHES; b++) {
      double t0 = now_ns();
      for (int i = 0; i < N; i++)
        c->fn(c->b, 0.0);
      t[b] = (now_ns() - t0) / N;
    }
    double ns = median(t, BATCHES);
    sum += ns;
    const char *type = c->b->type->name;
    by_type[strcmp(type, "Lookup") == 0 ? 0 : strcmp(type, "Fcn") == 0 ? 1 : 2] += ns;
    printf("  %-28s %-10s %7.1f ns\n", c->b->path, type, ns);
  }
  printf("  look-ups %.1f ns, expressions %.1f ns, the other blocks %.1f ns; the rest "
         "(loop, copies) %.1f ns of %.1f\n",
         by_type[0], by_type[1], by_type[2], total - sum, total);
}

/* A 60 s flight with output every 0.01 s written as CSV to a temporary
   file: median wall time of five. */
static void flight(const char *rel) {
  double t[5];
  fdc_run_result res;
  for (int k = 0; k < 5; k++) {
    fdc_run_overrides run = {.stop = 60, .has_stop = 1, .dt_out = 0.01, .has_dt_out = 1};
    fdc_model *m = load_with(rel, &run);
    FILE *out = tmpfile();
    fdc_csv csv;
    fdc_csv_init(&csv, out);
    fdc_sink sink = {fdc_csv_begin, fdc_csv_row, &csv};
    double t0 = wall_ns();
    int rc = fdc_simulate(m, NULL, &sink, NULL, &res);
    if (fdc_csv_finish(&csv) != 0) rc = 5;
    t[k] = (wall_ns() - t0) / 1e6;
    fclose(out);
    fdc_model_free(m);
    if (rc != 0) {
      fprintf(stderr, "bench_f16: %s failed: %s\n", rel, res.message);
      exit(4);
    }
  }
  printf("  %-22s 60 s at 100 Hz: %6.2f ms wall (median of 5); %ld steps, %ld rhs "
         "evaluations, %ld rows\n",
         rel, median(t, 5), res.steps, res.rhs_evals, res.rows);
}

int main(void) {
  bench bn = {0};
  bn.m = load("diagrams/f16.xml");
  fill(&bn.f, bn.m);
  char err[600];
  if (fdc_input_slot(bn.m, "u.y.thtl", &bn.u, err, sizeof err) != 0) {
    fprintf(stderr, "bench_f16: %s\n", err);
    return 3;
  }
  printf("runtime against the fused function:\n");
  if (!check_agreement(&bn)) {
    fprintf(stderr, "bench_f16: the runtime and the fused function disagree\n");
    return 1;
  }
  memcpy(bn.x, cases[0].x, sizeof bn.x);
  memcpy(bn.u, cases[0].u, sizeof cases[0].u);
  double rt = time_it(eval_runtime, &bn), fu = time_it(eval_fused, &bn);
  printf("\none right-hand side at the check case (median of %d batches of %d):\n",
         BATCHES, N);
  printf("  runtime (fdc_model_derivatives, %d calls) %7.1f ns\n", bn.m->plan.nrhs_calls,
         rt);
  printf("  fused (f16_fused_xdot)                   %7.1f ns\n", fu);
  printf("  ratio runtime / fused                    %7.2f\n", rt / fu);
  per_block(&bn, rt);
  printf("\nflights through fdc_simulate, CSV to a file:\n");
  flight("diagrams/f16.xml");
  flight("diagrams/beaver.xml");
  fdc_model_free(bn.m);
  return 0;
}
