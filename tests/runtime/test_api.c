/*
 * The C API of fdc/fdc.h (fdc_sim_*): every call, on a first-order lag
 * whose solution is known in closed form and on the Beaver.
 *
 * tests/runtime/diagrams/first_order.xml: dx/dt = K x + u with K = -1/tau
 * from a data entry (plant.K = -0.5, tau = 2 s), u = 2, x(0) = 1:
 *   x(t) = -u/K + (x0 + u/K) exp(K t)            (1)
 * = 4 - 3 exp(-t/2) as the diagram stands. Its steady state with x held at
 * x* is u = -K x*; its linear model is A = K, B = 1.
 *
 * The Beaver: FDC 1.4's published level trim (../shared/beaver-model.md,
 * "Published results" 2) and the pattern of its modes.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "rt_common.h"

#include "fdc/fdc.h"
#include "instance.h"
#include "model.h"

#define FIRST  "tests/runtime/diagrams/first_order.xml"
#define BEAVER "diagrams/beaver.xml"

static char tmpdir[256];

static int setup(void **state) {
  (void)state;
  rt_tmpdir("api", tmpdir, sizeof tmpdir);
  return 0;
}

static int teardown(void **state) {
  (void)state;
  return rt_rm_rf(tmpdir);
}

/* (1) */
static double lag(double t, double K, double u, double x0) {
  return -u / K + (x0 + u / K) * exp(K * t);
}

static fdc_sim *open_ok(const char *path, const fdc_open_options *opt) {
  char err[1024];
  int status = -1;
  fdc_sim *s = fdc_sim_open(path, opt, &status, err, sizeof err);
  if (!s) fprintf(stderr, "%s\n", err);
  assert_non_null(s);
  assert_int_equal(status, FDC_OK);
  return s;
}

static double get1(fdc_sim *s, const char *name) {
  double v = NAN;
  int n = 0;
  assert_int_equal(fdc_sim_get(s, name, &v, 1, &n), FDC_OK);
  assert_int_equal(n, 1);
  return v;
}

static int find_name(const char *const *names, int n, const char *name) {
  for (int i = 0; i < n; i++)
    if (strcmp(names[i], name) == 0) return i;
  return -1;
}

/* ---- opening and names ---- */

static void test_names(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  assert_int_equal(fdc_sim_num_states(s), 1);
  assert_string_equal(fdc_sim_state_name(s, 0), "x.y");
  assert_null(fdc_sim_state_name(s, 1));
  int n = fdc_sim_num_signals(s), found = 0;
  for (int i = 0; i < n; i++)
    if (strcmp(fdc_sim_signal_name(s, i), "rate.y") == 0) {
      found = 1;
      assert_int_equal(fdc_sim_signal_width(s, i), 1);
      assert_string_equal(fdc_sim_signal_element(s, i, 0), "rate.y");
    }
  assert_true(found);
  /* Parameters: every primitive block's, with its shape. */
  int np = fdc_sim_num_params(s), k = -1;
  for (int i = 0; i < np; i++)
    if (strcmp(fdc_sim_param_name(s, i), "k.K") == 0) k = i;
  assert_true(k >= 0);
  int rows, cols;
  fdc_sim_param_shape(s, k, &rows, &cols);
  assert_int_equal(rows, 1);
  assert_int_equal(cols, 1);
  assert_int_equal(fdc_sim_num_data(s), 1);
  assert_string_equal(fdc_sim_data_name(s, 0), "plant.K");
  assert_int_equal(fdc_sim_num_inputs(s), 1);
  assert_string_equal(fdc_sim_input_name(s, 0), "u.y");
  /* The log's columns by default. */
  assert_int_equal(fdc_sim_num_columns(s), 2);
  assert_string_equal(fdc_sim_column_name(s, 0), "x.y");
  assert_string_equal(fdc_sim_column_name(s, 1), "rate.y");
  fdc_sim_close(s);

  /* The Beaver's states and elements by FDC's names. */
  s = open_ok(BEAVER, NULL);
  assert_int_equal(fdc_sim_num_states(s), 12);
  assert_string_equal(fdc_sim_state_name(s, 0), "beaver.x.V");
  assert_string_equal(fdc_sim_state_name(s, 11), "beaver.x.H");
  const char *inputs[16];
  int nu = fdc_sim_num_inputs(s);
  for (int i = 0; i < nu && i < 16; i++)
    inputs[i] = fdc_sim_input_name(s, i);
  assert_true(find_name(inputs, nu, "uaero.y.de") >= 0);
  assert_true(find_name(inputs, nu, "uprop.y.pz") >= 0);
  /* Subsystems' parameters are listed after the blocks'. */
  int gm1 = -1, am = -1;
  for (int i = 0; i < fdc_sim_num_params(s); i++) {
    if (strcmp(fdc_sim_param_name(s, i), "beaver.GM1") == 0) gm1 = i;
    if (strcmp(fdc_sim_param_name(s, i), "beaver.aero.aeromod.AM") == 0) am = i;
  }
  assert_true(gm1 >= 0 && am >= 0 && am < gm1);
  fdc_sim_param_shape(s, gm1, &rows, &cols);
  assert_int_equal(rows, 0);
  fdc_sim_param_shape(s, am, &rows, &cols); /* beaver-model.md: AM is 6x19 */
  assert_int_equal(rows, 6);
  assert_int_equal(cols, 19);
  fdc_sim_close(s);
}

static void test_open_errors(void **state) {
  (void)state;
  char err[1024];
  int status;
  assert_null(
      fdc_sim_open("tests/runtime/diagrams/no_such.xml", NULL, &status, err, sizeof err));
  assert_int_equal(status, FDC_ERR_IO);
  assert_non_null(strstr(err, "no_such.xml"));
  /* An invalid diagram: located at its line. */
  assert_null(fdc_sim_open_string("<diagram name='bad'>\n<block type='Nope' name='a'/>\n"
                                  "</diagram>\n",
                                  NULL, &status, err, sizeof err));
  assert_int_equal(status, FDC_ERR_DIAGRAM);
  assert_non_null(strstr(err, "<string>:2: error:"));
  /* A --set for a parameter the diagram does not have. */
  const char *sets[] = {"k.Q=1"};
  fdc_open_options opt = {.sets = sets, .nsets = 1};
  assert_null(fdc_sim_open(FIRST, &opt, &status, err, sizeof err));
  assert_int_equal(status, FDC_ERR_DIAGRAM);
  assert_non_null(strstr(err, "k.Q"));
  const char *malformed[] = {"kK=1"};
  opt.sets = malformed;
  assert_null(fdc_sim_open(FIRST, &opt, &status, err, sizeof err));
  assert_int_equal(status, FDC_ERR_USAGE);
}

static void test_open_options(void **state) {
  (void)state;
  /* --set as fdcrun takes it: x(0) = 3 in (1). */
  const char *sets[] = {"x.x0=3"};
  fdc_open_options opt = {.sets = sets, .nsets = 1};
  fdc_sim *s = open_ok(FIRST, &opt);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -0.5, 2, 3), 1e-9);
  fdc_sim_close(s);

  /* A string diagram with a lib= include and a library directory. */
  const char *dirs[] = {"tests/runtime/diagrams/lib"};
  fdc_open_options lib = {.lib_dirs = dirs, .nlib_dirs = 1};
  int status;
  char err[1024];
  s = fdc_sim_open_string(
      "<diagram name='s'><experiment start='0' stop='1' rtol='1e-11' atol='1e-13'/>"
      "<block type='Integrator' name='i'><param name='x0'>2</param></block>"
      "<block type='Gain' name='g'><param name='K'>-1</param></block>"
      "<connect from='i.y' to='g.u'/><connect from='g.y' to='i.u'/></diagram>",
      &lib, &status, err, sizeof err);
  assert_non_null(s);
  /* dx/dt = -x, x(0) = 2: x(1) = 2/e. */
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "i.y"), 2 * exp(-1.0), 1e-9);
  fdc_sim_close(s);
}

/* The reference plan (every block called) gives the fast plan's rows bit
   for bit; a plan fdc does not have is refused. */
static void test_plan(void **state) {
  (void)state;
  fdc_open_options ref = {.plan = "reference"};
  fdc_sim *a = open_ok(BEAVER, NULL), *b = open_ok(BEAVER, &ref);
  enum { ROWS = 64, COLS = 64 };
  static double ta[ROWS], tb[ROWS], va[ROWS * COLS], vb[ROWS * COLS];
  long na, nb;
  assert_true(fdc_sim_num_columns(a) <= COLS);
  assert_int_equal(fdc_sim_set_experiment(a, "stop", "5"), FDC_OK);
  assert_int_equal(fdc_sim_set_experiment(b, "stop", "5"), FDC_OK);
  assert_int_equal(fdc_sim_set(a, "uaero.y.de", "-0.12"), FDC_OK);
  assert_int_equal(fdc_sim_set(b, "uaero.y.de", "-0.12"), FDC_OK);
  assert_int_equal(fdc_sim_run_arrays(a, ta, va, ROWS, &na), FDC_OK);
  assert_int_equal(fdc_sim_run_arrays(b, tb, vb, ROWS, &nb), FDC_OK);
  assert_int_equal(na, 51);
  assert_int_equal(nb, na);
  assert_memory_equal(va, vb, (size_t)na * (size_t)fdc_sim_num_columns(a) * sizeof *va);
  fdc_sim_close(a);
  fdc_sim_close(b);
  fdc_open_options bad = {.plan = "quick"};
  int status;
  char err[1024];
  assert_null(fdc_sim_open(FIRST, &bad, &status, err, sizeof err));
  assert_int_equal(status, FDC_ERR_USAGE);
  assert_non_null(strstr(err, "quick"));
}

/* ---- stepping and reading ---- */

static void test_advance_get_reset(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  assert_float_equal(fdc_sim_time(s), 0.0, 0);
  assert_float_equal(get1(s, "x.y"), 1.0, 0);
  /* rate = K x + u = -0.5 + 2 at the start. */
  assert_float_equal(get1(s, "rate.y"), 1.5, 1e-15);
  for (double t = 0.25; t <= 2.0; t += 0.25) {
    assert_int_equal(fdc_sim_advance(s, t), FDC_OK);
    assert_float_equal(fdc_sim_time(s), t, 0);
    double x = lag(t, -0.5, 2, 1);
    assert_float_equal(get1(s, "x.y"), x, 1e-9);
    assert_float_equal(get1(s, "rate.y"), -0.5 * x + 2, 1e-9);
    double xs;
    fdc_sim_state(s, &xs);
    assert_float_equal(xs, x, 1e-9);
  }
  /* Element syntax and whole signals. */
  double v[4];
  int n;
  assert_int_equal(fdc_sim_get(s, "x.y[1]", v, 4, &n), FDC_OK);
  assert_int_equal(n, 1);
  assert_float_equal(v[0], lag(2.0, -0.5, 2, 1), 1e-9);
  /* Backwards is refused; a bad name says what there is. */
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_get(s, "x.z", v, 4, &n), FDC_ERR_USAGE);
  assert_non_null(strstr(fdc_sim_error(s), "x.z"));
  assert_int_equal(fdc_sim_reset(s), FDC_OK);
  assert_float_equal(fdc_sim_time(s), 0.0, 0);
  assert_float_equal(get1(s, "x.y"), 1.0, 0);
  fdc_sim_close(s);

  /* The Beaver: room for a whole signal, and too little. */
  s = open_ok(BEAVER, NULL);
  double x[12];
  assert_int_equal(fdc_sim_get(s, "beaver.x", x, 12, &n), FDC_OK);
  assert_int_equal(n, 12);
  assert_float_equal(x[0], 35.0, 0); /* V as the diagram gives it */
  assert_float_equal(x[11], 609.6, 0);
  assert_int_equal(fdc_sim_get(s, "beaver.x", x, 11, &n), FDC_ERR_USAGE);
  fdc_sim_close(s);
}

/* A stop condition ends an advance where it fires: x = 1 + 2 t rises
   above 4 at t = 1.5 (ramp_stop.xml). */
static void test_advance_stop(void **state) {
  (void)state;
  fdc_sim *s = open_ok("tests/runtime/diagrams/ramp_stop.xml", NULL);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), 3.0, 1e-9);
  assert_int_equal(fdc_sim_advance(s, 5.0), FDC_OK);
  assert_non_null(strstr(fdc_sim_error(s), "x.y above 4"));
  assert_float_equal(fdc_sim_time(s), 1.5, 1e-9);
  assert_float_equal(get1(s, "x.y"), 4.0, 1e-8);
  fdc_sim_close(s);
}

/* Sampled blocks: one advance from the start, then refused; a run whole.
   sampled_staircase.xml integrates a hold of t, Ts = 0.25: at t = 1 by
   hand 0.25 (0 + 0.25 + 0.5 + 0.75) = 0.375. */
static void test_sampled(void **state) {
  (void)state;
  fdc_sim *s = open_ok("tests/runtime/diagrams/sampled_staircase.xml", NULL);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "int.y"), 0.375, 1e-12);
  assert_int_equal(fdc_sim_advance(s, 2.0), FDC_ERR_USAGE);
  assert_non_null(strstr(fdc_sim_error(s), "sampled"));
  const char *cols[] = {"int.y"};
  assert_int_equal(fdc_sim_select(s, cols, 1), FDC_OK);
  double t[32], v[32];
  long n;
  assert_int_equal(fdc_sim_run_arrays(s, t, v, 32, &n), FDC_OK);
  assert_int_equal(n, 17); /* 0, 0.125, ..., 2 */
  assert_float_equal(t[8], 1.0, 1e-15);
  assert_float_equal(v[8], 0.375, 1e-12);
  fdc_sim_close(s);
}

/* The first API on the model under a handle, and on its own. */
static void test_model_calls(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  assert_int_equal(fdc_sim_set(s, "x.x0", "3"), FDC_OK);
  fdc_model *m = fdc_sim_model(s);
  assert_int_equal(fdc_num_states(m), 1);
  double x0, dx;
  fdc_initial_state(m, &x0);
  assert_float_equal(x0, 3.0, 0);
  /* dx/dt = K x + u = -0.5 * 3 + 2. */
  fdc_rhs(m, 0.0, &x0, &dx);
  assert_float_equal(dx, 0.5, 1e-15);
  fdc_sim_close(s);

  char err[1024], path[600];
  m = fdc_open(FIRST, err, sizeof err);
  assert_non_null(m);
  snprintf(path, sizeof path, "%s/first.csv", tmpdir);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  assert_int_equal(fdc_run_csv(m, f, err, sizeof err), FDC_OK);
  fclose(f);
  char *text = rt_read_file(path);
  assert_non_null(strstr(text, "time,x.y,rate.y\n0,1,1.5\n"));
  free(text);
  fdc_close(m);
}

/* ---- runs ---- */

typedef struct rows {
  int n;
  double t[64], x[64];
} rows;

static int take_row(void *ctx, double t, const double *values, int ncols) {
  rows *r = ctx;
  assert_int_equal(ncols, 2);
  if (r->n >= 64) return 1;
  r->t[r->n] = t;
  r->x[r->n++] = values[0];
  return 0;
}

static void test_run(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  /* 0 to 2 s every 0.1 s: 21 rows, each on (1). */
  rows r = {0};
  assert_int_equal(fdc_sim_run(s, take_row, &r), FDC_OK);
  assert_int_equal(r.n, 21);
  for (int i = 0; i < r.n; i++) {
    assert_float_equal(r.t[i], 0.1 * i, 1e-12);
    assert_float_equal(r.x[i], lag(r.t[i], -0.5, 2, 1), 1e-9);
  }
  assert_float_equal(fdc_sim_time(s), 2.0, 0);
  /* A callback that refuses stops the run. */
  rows full = {.n = 64};
  assert_int_equal(fdc_sim_run(s, take_row, &full), FDC_ERR_IO);

  /* Arrays: chosen columns, a longer run. */
  const char *cols[] = {"rate.y", "x.y"};
  assert_int_equal(fdc_sim_select(s, cols, 2), FDC_OK);
  assert_int_equal(fdc_sim_set_experiment(s, "stop", "5"), FDC_OK);
  assert_int_equal(fdc_sim_set_experiment(s, "dt-out", "0.5"), FDC_OK);
  long max = fdc_sim_max_rows(s);
  assert_true(max >= 11);
  double *t = malloc((size_t)max * sizeof *t), *v = malloc((size_t)max * 2 * sizeof *v);
  long nrows;
  assert_int_equal(fdc_sim_run_arrays(s, t, v, max, &nrows), FDC_OK);
  assert_int_equal(nrows, 11);
  for (long i = 0; i < nrows; i++) {
    double x = lag(t[i], -0.5, 2, 1);
    assert_float_equal(v[2 * i + 1], x, 1e-9);
    assert_float_equal(v[2 * i], -0.5 * x + 2, 1e-9);
  }
  /* Arrays too short: what fits, and an error. */
  assert_int_equal(fdc_sim_run_arrays(s, t, v, 3, &nrows), FDC_ERR_IO);
  assert_int_equal(nrows, 3);
  free(t), free(v);
  const char *bad[] = {"x.why"};
  assert_int_equal(fdc_sim_select(s, bad, 1), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_num_columns(s), 2); /* as it was */
  assert_int_equal(fdc_sim_set_experiment(s, "dt-out", "-1"), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_set_experiment(s, "stpo", "1"), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_set_experiment(s, "method", "nope"), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_set_experiment(s, "method", "implicit"), FDC_OK);
  double start, stop, dt;
  fdc_sim_times(s, &start, &stop, &dt);
  assert_float_equal(stop, 5.0, 0);
  assert_float_equal(dt, 0.5, 0);
  fdc_sim_close(s);
}

/* ---- changing values ---- */

static void test_set(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  /* An input: u = 1. */
  assert_int_equal(fdc_sim_set(s, "u.y", "1"), FDC_OK);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -0.5, 1, 1), 1e-9);
  /* A data entry, in the middle of a run: tau = 1 from t = 1 on, from the
     state reached: x(2) = (1) over 1 s from x(1). */
  double x1 = get1(s, "x.y");
  assert_int_equal(fdc_sim_set(s, "plant.K", "-1"), FDC_OK);
  assert_float_equal(fdc_sim_time(s), 1.0, 0);
  assert_int_equal(fdc_sim_advance(s, 2.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -1.0, 1, x1), 1e-9);
  /* The input set before the rebuild is still 1. */
  assert_float_equal(get1(s, "u.y"), 1.0, 0);
  /* A block parameter overrides the data entry; then one element of it. */
  assert_int_equal(fdc_sim_set(s, "k.K", "-0.25"), FDC_OK);
  assert_int_equal(fdc_sim_reset(s), FDC_OK);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -0.25, 1, 1), 1e-9);
  assert_int_equal(fdc_sim_set(s, "k.K[1]", "-2"), FDC_OK);
  assert_int_equal(fdc_sim_reset(s), FDC_OK);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -2.0, 1, 1), 1e-9);
  /* Numbers directly: x0 = 5. */
  double five = 5;
  assert_int_equal(fdc_sim_set_values(s, "x.x0", &five, 1, 1), FDC_OK);
  assert_int_equal(fdc_sim_reset(s), FDC_OK);
  assert_float_equal(get1(s, "x.y"), 5.0, 0);
  fdc_sim_close(s);
}

static void test_set_errors(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  assert_int_equal(fdc_sim_advance(s, 0.5), FDC_OK);
  double before = get1(s, "x.y");
  /* A misspelt name: the nearest suggested. */
  assert_int_equal(fdc_sim_set(s, "k.k", "1"), FDC_ERR_USAGE);
  assert_non_null(strstr(fdc_sim_error(s), "did you mean 'k.K'"));
  assert_int_equal(fdc_sim_set(s, "plant.k", "1"), FDC_ERR_USAGE);
  assert_non_null(strstr(fdc_sim_error(s), "did you mean 'plant.K'"));
  assert_int_equal(fdc_sim_set(s, "nothing", "1"), FDC_ERR_USAGE);
  /* A shape the block refuses: the integrator's x0 gives the width of its
     output, which the Sum and Gain of width 1 do not take. Located. */
  assert_int_equal(fdc_sim_set(s, "x.x0", "1 2"), FDC_ERR_DIAGRAM);
  assert_non_null(strstr(fdc_sim_error(s), "first_order.xml:"));
  /* Not a number; an element that is not there; bad subscripts. */
  assert_int_equal(fdc_sim_set(s, "k.K", "fast"), FDC_ERR_DIAGRAM);
  assert_int_equal(fdc_sim_set(s, "k.K[2]", "1"), FDC_ERR_DIAGRAM);
  assert_non_null(strstr(fdc_sim_error(s), "1x1"));
  assert_int_equal(fdc_sim_set(s, "plant.K[1,2]", "1"), FDC_ERR_DIAGRAM);
  assert_int_equal(fdc_sim_set(s, "k.K[0]", "1"), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_set(s, "k.K[1", "1"), FDC_ERR_USAGE);
  assert_int_equal(fdc_sim_set(s, "u.y", "1 2"), FDC_ERR_DIAGRAM);
  /* A computed signal is not an input. */
  assert_int_equal(fdc_sim_set(s, "rate.y", "1"), FDC_ERR_USAGE);
  assert_non_null(strstr(fdc_sim_error(s), "Constant"));
  /* After all that, nothing changed. */
  assert_float_equal(fdc_sim_time(s), 0.5, 0);
  assert_float_equal(get1(s, "x.y"), before, 0);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -0.5, 2, 1), 1e-9);
  assert_string_equal(fdc_sim_error(s), "");
  fdc_sim_close(s);
}

/* ---- operating points ---- */

static void test_oppoint(void **state) {
  (void)state;
  char path[600];
  snprintf(path, sizeof path, "%s/op.xml", tmpdir);
  fdc_sim *s = open_ok(FIRST, NULL);
  assert_int_equal(fdc_sim_set(s, "x.x0", "3"), FDC_OK);
  assert_int_equal(fdc_sim_set(s, "u.y", "0.5"), FDC_OK);
  assert_int_equal(fdc_sim_write_oppoint(s, path), FDC_OK);
  fdc_sim_close(s);

  s = open_ok(FIRST, NULL);
  assert_int_equal(fdc_sim_apply_oppoint(s, path), FDC_OK);
  assert_float_equal(get1(s, "x.y"), 3.0, 0);
  assert_float_equal(get1(s, "u.y"), 0.5, 0);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -0.5, 0.5, 3), 1e-9);
  /* The point stays when another value changes: tau = 1 now. */
  assert_int_equal(fdc_sim_set(s, "plant.K", "-1"), FDC_OK);
  assert_int_equal(fdc_sim_reset(s), FDC_OK);
  assert_float_equal(get1(s, "x.y"), 3.0, 0);
  assert_int_equal(fdc_sim_advance(s, 1.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), lag(1.0, -1.0, 0.5, 3), 1e-9);
  assert_int_equal(fdc_sim_apply_oppoint(s, "tests/runtime/diagrams/none.xml"),
                   FDC_ERR_IO);
  char bad[600];
  snprintf(bad, sizeof bad, "%s/bad_op.xml", tmpdir);
  rt_write_file(bad, "<operating-point>\n<state name='x.q' value='1'/>\n"
                     "</operating-point>\n");
  assert_int_equal(fdc_sim_apply_oppoint(s, bad), FDC_ERR_DIAGRAM);
  assert_non_null(strstr(fdc_sim_error(s), "bad_op.xml:2:"));
  fdc_sim_close(s);

  /* From the options. */
  fdc_open_options opt = {.init = path};
  s = open_ok(FIRST, &opt);
  assert_float_equal(get1(s, "x.y"), 3.0, 0);
  fdc_sim_close(s);
}

/* ---- trim and linear models ---- */

static void test_trim_lin_first_order(void **state) {
  (void)state;
  fdc_sim *s = open_ok(FIRST, NULL);
  /* Held at x* = 3: u = -K x* = 1.5. */
  assert_int_equal(fdc_sim_set(s, "x.x0", "3"), FDC_OK);
  fdc_trim_request r;
  fdc_trim_request_init(&r);
  r.kind = "steady";
  r.fix = "x.y";
  r.free = "u.y";
  fdc_operating_point *p;
  assert_int_equal(fdc_sim_trim(s, &r, &p), FDC_OK);
  assert_non_null(p);
  assert_int_equal(p->status, FDC_OK);
  assert_int_equal(p->nu, 1);
  assert_string_equal(p->input_name[0], "u.y");
  assert_float_equal(p->u[0], 1.5, 1e-12);
  assert_float_equal(p->x[0], 3.0, 0);
  assert_true(p->max_residual <= 1e-12);
  /* The simulation starts there and stays. */
  assert_float_equal(get1(s, "u.y"), 1.5, 1e-12);
  assert_int_equal(fdc_sim_advance(s, 2.0), FDC_OK);
  assert_float_equal(get1(s, "x.y"), 3.0, 1e-9);

  /* A = K, B = 1; one real mode at K: time to half ln 2 / 0.5. */
  fdc_linear_model *lin;
  assert_int_equal(fdc_sim_lin(s, NULL, &lin), FDC_OK);
  assert_int_equal(lin->nx, 1);
  assert_int_equal(lin->nu, 1);
  assert_int_equal(lin->ny, 1);
  assert_float_equal(lin->A[0], -0.5, 1e-8);
  assert_float_equal(lin->B[0], 1.0, 1e-8);
  assert_float_equal(lin->C[0], 1.0, 1e-8);
  assert_float_equal(lin->D[0], 0.0, 1e-8);
  assert_string_equal(lin->x_name[0], "x.y");
  assert_string_equal(lin->u_name[0], "u.y");
  assert_float_equal(lin->x0[0], 3.0, 0);
  assert_float_equal(lin->u0[0], 1.5, 1e-12);
  assert_int_equal(lin->nmodes, 1);
  assert_float_equal(lin->modes[0].re, -0.5, 1e-8);
  assert_float_equal(lin->modes[0].t_half, log(2.0) / 0.5, 1e-6);
  fdc_linear_model_free(lin);

  /* The point applies to another handle. */
  fdc_sim *t = open_ok(FIRST, NULL);
  assert_int_equal(fdc_sim_apply_point(t, p), FDC_OK);
  assert_float_equal(get1(t, "x.y"), 3.0, 0);
  assert_float_equal(get1(t, "u.y"), 1.5, 1e-12);
  fdc_sim_close(t);
  fdc_operating_point_free(p);

  /* Bad requests. */
  r.free = "w.y";
  assert_int_equal(fdc_sim_trim(s, &r, &p), FDC_ERR_USAGE);
  assert_null(p);
  assert_non_null(strstr(fdc_sim_error(s), "w.y"));
  r.kind = "sideways";
  assert_int_equal(fdc_sim_trim(s, &r, &p), FDC_ERR_USAGE);
  fdc_lin_request lr = {.outputs = "x.q"};
  assert_int_equal(fdc_sim_lin(s, &lr, &lin), FDC_ERR_USAGE);
  assert_null(lin);
  lr = (fdc_lin_request){.subset = "long"};
  assert_int_equal(fdc_sim_lin(s, &lr, &lin), FDC_ERR_USAGE);
  fdc_sim_close(s);
}

static const fdc_lin_mode *mode(const fdc_linear_model *lin, const char *name) {
  for (int k = 0; k < lin->nmodes; k++)
    if (strcmp(lin->modes[k].name, name) == 0) return &lin->modes[k];
  fail_msg("no %s mode", name);
  return NULL;
}

static double var(const fdc_operating_point *p, const char *name) {
  for (int k = 0; k < p->nvar; k++)
    if (strcmp(p->var_name[k], name) == 0) return p->var_value[k];
  fail_msg("no trim variable %s", name);
  return NAN;
}

static void test_trim_lin_beaver(void **state) {
  (void)state;
  fdc_sim *s = open_ok(BEAVER, NULL);
  /* A subsystem parameter: whole, checked by the blocks that use it; one
     element of it is refused with the way round. */
  assert_int_equal(fdc_sim_set(s, "beaver.GM1", "1 2 3"), FDC_ERR_DIAGRAM);
  assert_non_null(strstr(fdc_sim_error(s), "must be a vector of 10 values, got 1x3"));
  /* One element of it: the mass, GM1(10) (beaver-model.md), from 2288.231
     kg to 2500, as every block inside sees it. */
  assert_int_equal(fdc_sim_set(s, "beaver.GM1[10]", "2500"), FDC_OK);
  const fdc_model *m = fdc_sim_model(s);
  int found = 0;
  for (int i = 0; i < m->nblocks; i++) {
    const fdc_model_block *mb = &m->blocks[i];
    int k = fdc_param_index(mb->b.type, "GM1");
    if (k < 0 || strncmp(mb->path, "beaver.", 7) != 0) continue;
    assert_float_equal(mb->values[k].v[9], 2500.0, 0);
    assert_float_equal(mb->values[k].v[0], 1.5875, 0); /* cbar kept */
    found++;
  }
  assert_true(found >= 5);
  assert_int_equal(fdc_sim_set(s, "beaver.GM1[11]", "1"), FDC_ERR_DIAGRAM);
  assert_non_null(strstr(fdc_sim_error(s), "1x10"));
  assert_int_equal(fdc_sim_set(s, "beaver.GM1[10]", "2288.231"), FDC_OK);
  /* Start away from the diagram's trimmed point. */
  assert_int_equal(fdc_sim_set(s, "uaero.y.de", "0"), FDC_OK);
  fdc_trim_request r;
  fdc_trim_request_init(&r);
  r.V = 35;
  r.H = 609.6;
  r.free = "de,da,dr,pz";
  fdc_operating_point *p;
  assert_int_equal(fdc_sim_trim(s, &r, &p), FDC_OK);
  /* FDC 1.4's published trim. FDC stopped its simplex at a cost near
     1e-13, so its last printed digits carry its residual: agreement within
     1e-7 rad and 1e-5 inches Hg (diagrams/beaver.xml: 4e-8 rad, 2e-6). */
  assert_float_equal(var(p, "beaver.x.alpha"), 0.218893146, 1e-7);
  assert_float_equal(var(p, "beaver.x.beta"), -0.0225956102, 1e-7);
  assert_float_equal(var(p, "uaero.y.de"), -0.108711003, 1e-7);
  assert_float_equal(var(p, "uaero.y.da"), 0.00809466546, 1e-7);
  assert_float_equal(var(p, "uaero.y.dr"), -0.0645833321, 1e-7);
  assert_float_equal(var(p, "uprop.y.pz"), 21.3996401, 1e-5);
  assert_float_equal(p->theta, 0.218893146, 1e-7);
  assert_true(p->max_residual <= 1e-12);
  assert_float_equal(get1(s, "beaver.x.V"), 35.0, 1e-12);
  assert_float_equal(get1(s, "uaero.y.de"), -0.108711003, 1e-7);

  fdc_linear_model *lin;
  assert_int_equal(fdc_sim_lin(s, NULL, &lin), FDC_OK);
  assert_int_equal(lin->nx, 12);
  assert_string_equal(lin->x_name[0], "beaver.x.V");
  /* The modes every FDC user knows: short period well damped and much
     faster than the lightly damped phugoid, whose period is near
     Lanchester's pi sqrt(2) V / g = 15.9 s; a damped Dutch roll. */
  const fdc_lin_mode *sp = mode(lin, "short period"), *ph = mode(lin, "phugoid"),
                     *dr = mode(lin, "Dutch roll");
  assert_true(sp->zeta > 0.4 && sp->zeta < 1.0);
  assert_true(ph->zeta > 0.0 && ph->zeta < 0.2);
  assert_true(sp->wn > 5 * ph->wn);
  double lanchester = 3.14159265358979 * sqrt(2.0) * 35 / 9.80665;
  assert_true(fabs(ph->period - lanchester) < 0.25 * lanchester);
  assert_true(dr->im > 0 && dr->zeta > 0 && dr->period > 1 && dr->period < 10);
  fdc_linear_model_free(lin);
  /* The longitudinal subset: V alpha q theta. */
  fdc_lin_request lr = {.subset = "long", .inputs = "de"};
  assert_int_equal(fdc_sim_lin(s, &lr, &lin), FDC_OK);
  assert_int_equal(lin->nx, 4);
  assert_int_equal(lin->nu, 1);
  assert_string_equal(lin->x_name[1], "beaver.x.alpha");
  assert_string_equal(lin->u_name[0], "uaero.y.de");
  fdc_linear_model_free(lin);
  fdc_operating_point_free(p);
  fdc_sim_close(s);
}

/* ---- models are independent ---- */

typedef struct flight {
  const char *de; /* elevator, rad */
  double *t, *v;
  long n, max;
  int ncols, status;
} flight;

/* 20 s of the Beaver after an elevator setting; every logged column. */
static void *fly(void *arg) {
  flight *f = arg;
  int status;
  char err[1024];
  fdc_sim *s = fdc_sim_open(BEAVER, NULL, &status, err, sizeof err);
  f->status = status;
  if (!s) return NULL;
  fdc_sim_set(s, "uaero.y.de", f->de);
  fdc_sim_set_experiment(s, "stop", "20");
  f->max = fdc_sim_max_rows(s);
  f->ncols = fdc_sim_num_columns(s);
  f->t = malloc((size_t)f->max * sizeof *f->t);
  f->v = malloc((size_t)f->max * (size_t)f->ncols * sizeof *f->v);
  f->status = fdc_sim_run_arrays(s, f->t, f->v, f->max, &f->n);
  fdc_sim_close(s);
  return NULL;
}

static void test_threads(void **state) {
  (void)state;
  flight alone[2] = {{.de = "-0.12"}, {.de = "-0.09"}};
  flight both[2] = {{.de = "-0.12"}, {.de = "-0.09"}};
  fly(&alone[0]);
  fly(&alone[1]);
  pthread_t th[2];
  for (int i = 0; i < 2; i++)
    assert_int_equal(pthread_create(&th[i], NULL, fly, &both[i]), 0);
  for (int i = 0; i < 2; i++)
    pthread_join(th[i], NULL);
  for (int i = 0; i < 2; i++) {
    assert_int_equal(alone[i].status, FDC_OK);
    assert_int_equal(both[i].status, FDC_OK);
    assert_int_equal(both[i].n, alone[i].n);
    assert_int_equal(alone[i].n, 201); /* 0 to 20 s every 0.1 s */
    assert_int_equal(both[i].ncols, alone[i].ncols);
    /* Bit for bit. */
    assert_memory_equal(both[i].t, alone[i].t, (size_t)alone[i].n * sizeof(double));
    assert_memory_equal(both[i].v, alone[i].v,
                        (size_t)alone[i].n * (size_t)alone[i].ncols * sizeof(double));
  }
  /* The two flights differ (each thread flew its own model): V at 20 s. */
  long last = (alone[0].n - 1) * alone[0].ncols;
  assert_true(fabs(alone[0].v[last] - alone[1].v[last]) > 1e-3);
  for (int i = 0; i < 2; i++) {
    free(alone[i].t), free(alone[i].v);
    free(both[i].t), free(both[i].v);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_names),
      cmocka_unit_test(test_open_errors),
      cmocka_unit_test(test_open_options),
      cmocka_unit_test(test_plan),
      cmocka_unit_test(test_advance_get_reset),
      cmocka_unit_test(test_advance_stop),
      cmocka_unit_test(test_sampled),
      cmocka_unit_test(test_model_calls),
      cmocka_unit_test(test_run),
      cmocka_unit_test(test_set),
      cmocka_unit_test(test_set_errors),
      cmocka_unit_test(test_oppoint),
      cmocka_unit_test(test_trim_lin_first_order),
      cmocka_unit_test(test_trim_lin_beaver),
      cmocka_unit_test(test_threads),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
