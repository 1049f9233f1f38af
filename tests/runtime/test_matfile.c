/*
 * MAT files: what fdc writes, read back with libmatio, must give every
 * value exactly (doubles are stored as they are) and every name: a run's
 * log (time, one variable per logged signal, its columns' names) and a
 * linear model (A B C D, the operating point, names, modes). A MAT file
 * that cannot be written leaves nothing behind.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <matio.h>

#include "harness.h"
#include "results_support.h"

#include "fdc/status.h"
#include "matfile.h"
#include "plot.h"
#include "solver.h"

/* Gives every row to the MAT sink and keeps a copy to compare with. */
typedef struct tee {
  fdc_mat mat;
  fdc_table copy;
  int copying;
} tee;

static int tee_begin(void *ctx, const fdc_model *m) {
  tee *t = ctx;
  char *names[256];
  int n = 1;
  names[0] = "time";
  for (int i = 0; i < m->nlog; i++) {
    const fdc_signal *s = &m->signals[m->log[i].signal];
    int e0 = m->log[i].element < 0 ? 0 : m->log[i].element;
    int e1 = m->log[i].element < 0 ? s->width : e0 + 1;
    for (int e = e0; e < e1; e++) {
      assert_true(n < 256);
      /* As the CSV header names it: by the name the log gives the signal. */
      char buf[400];
      fdc_element_name_as(s, m->log[i].name, e, buf, sizeof buf);
      names[n++] = strdup(buf);
    }
  }
  assert_int_equal(fdc_table_init(&t->copy, "run", n, names), 0);
  for (int i = 1; i < n; i++)
    free(names[i]);
  return fdc_mat_begin(&t->mat, m);
}

static int tee_row(void *ctx, const fdc_model *m, double tm) {
  tee *t = ctx;
  double row[256];
  int n = 0;
  row[n++] = tm;
  for (int i = 0; i < m->nlog; i++) {
    const fdc_signal *s = &m->signals[m->log[i].signal];
    int e0 = m->log[i].element < 0 ? 0 : m->log[i].element;
    int e1 = m->log[i].element < 0 ? s->width : e0 + 1;
    for (int e = e0; e < e1; e++)
      row[n++] = s->data[e];
  }
  assert_int_equal(fdc_table_add_row(&t->copy, row), 0);
  return fdc_mat_row(&t->mat, m, tm);
}

static matvar_t *read_var(mat_t *f, const char *name) {
  matvar_t *v = Mat_VarRead(f, name);
  if (!v) fail_msg("no variable %s", name);
  return v;
}

static void check_string(matvar_t *cell, int i, const char *want) {
  matvar_t *s = Mat_VarGetCell(cell, i);
  assert_non_null(s);
  assert_int_equal(s->class_type, MAT_C_CHAR);
  size_t n = s->dims[0] * s->dims[1];
  assert_int_equal(n, strlen(want));
  /* MAT 5 keeps the characters as bytes, MAT 7.3 as UTF-16 code units. */
  for (size_t k = 0; k < n; k++) {
    unsigned c = s->data_size == 2 ? ((const unsigned short *)s->data)[k]
                                   : ((const unsigned char *)s->data)[k];
    assert_int_equal(c, (unsigned char)want[k]);
  }
}

/* The elevator step for stop seconds (a row each 0.1 s) through the MAT
   writer, read back. */
static void round_trip(int v73, double stop, long want_rows) {
  char dir[64], path[128];
  rt_tmpdir("mat", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/run.mat", dir);
  fdc_run_overrides run = {.stop = stop, .has_stop = 1};
  fdc_build_options opt = {.run = &run};
  fdc_model *m = rt_load("diagrams/examples/elevator_step.xml", &opt);
  tee t;
  memset(&t, 0, sizeof t);
  assert_int_equal(fdc_mat_init(&t.mat, path, v73), 0);
  fdc_sink sink = {tee_begin, tee_row, &t};
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, &sink, NULL, &res), FDC_OK);
  assert_int_equal(fdc_mat_finish(&t.mat, m), 0);
  long rows = t.copy.rows;
  assert_int_equal(rows, want_rows);

  mat_t *f = Mat_Open(path, MAT_ACC_RDONLY);
  assert_non_null(f);
  assert_int_equal(Mat_GetVersion(f), v73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
  matvar_t *time = read_var(f, "time");
  assert_int_equal(time->dims[0], (size_t)rows);
  assert_int_equal(time->dims[1], 1);
  for (long r = 0; r < rows; r++)
    assert_true(((double *)time->data)[r] == t.copy.v[r * t.copy.ncols]);
  Mat_VarFree(time);
  /* The elevator step logs uaero_total.y, beaver.x, beaver.yfp, beaver.yacc. */
  const char *vars[] = {"uaero_total_y", "beaver_x", "beaver_yfp", "beaver_yacc"};
  int col = 1;
  for (int i = 0; i < 4; i++) {
    matvar_t *v = read_var(f, vars[i]);
    assert_int_equal(v->class_type, MAT_C_DOUBLE);
    assert_int_equal(v->dims[0], (size_t)rows);
    size_t w = v->dims[1];
    char cname[80];
    snprintf(cname, sizeof cname, "%s_names", vars[i]);
    matvar_t *names = read_var(f, cname);
    assert_int_equal(names->class_type, MAT_C_CELL);
    assert_int_equal(names->dims[0] * names->dims[1], w);
    for (size_t j = 0; j < w; j++) {
      check_string(names, (int)j, t.copy.names[col + (int)j]);
      for (long r = 0; r < rows; r++) {
        double got = ((double *)v->data)[j * (size_t)rows + (size_t)r];
        double want = t.copy.v[r * t.copy.ncols + col + (int)j];
        if (got != want)
          fail_msg("%s(%ld, %zu) = %.17g, not %.17g", vars[i], r + 1, j + 1, got, want);
      }
    }
    col += (int)w;
    Mat_VarFree(v);
    Mat_VarFree(names);
  }
  /* Every logged column is in some variable. */
  assert_int_equal(col, t.copy.ncols);
  Mat_Close(f);
  fdc_table_free(&t.copy);
  fdc_model_free(m);
  /* Only run.mat: no temporary file is left. */
  assert_int_equal(rs_dir_entries(dir), 1);
  rt_rm_rf(dir);
}

static void run_log_round_trips(void **state) {
  (void)state;
  round_trip(0, 5, 51);
}

/* MAT 7.3, appended in chunks of 1024 rows: 1501 rows are two appends. */
static void run_log_round_trips_as_mat73(void **state) {
  (void)state;
  round_trip(1, 5, 51);
  round_trip(1, 150, 1501);
}

static void linear_model_round_trips(void **state) {
  (void)state;
  char dir[64], path[128], err[600];
  rt_tmpdir("mat", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/lin.mat", dir);
  /* x' = A x + B u, y = C x + D u with 2 states, 1 input, 3 outputs. */
  double A[] = {-1.5, 0.25, 1.0 / 3.0, -2}, B[] = {0.5, -1e-300};
  double C[] = {1, 0, 0, 1, 2, 3}, D[] = {0, 0, 7.25};
  double x0[] = {35, 0.2}, u0[] = {-0.1}, y0[] = {35, 0.2, 1}, f0[] = {0, 1e-17};
  char *xn[] = {"ac.x.V", "ac.x.alpha"}, *un[] = {"u.y.de"}, *yn[] = {"V", "alpha", "z"};
  fdc_linear lin = {2, 1, 3, A, B, C, D, xn, un, yn, NULL, x0, u0, y0, f0};
  fdc_mode md[1];
  memset(md, 0, sizeof md);
  md[0].re = -1.75, md[0].im = 0.5, md[0].wn = 1.82, md[0].zeta = 0.96;
  md[0].period = 12.5, md[0].t_half = 0.39;
  snprintf(md[0].name, sizeof md[0].name, "short period");
  assert_int_equal(fdc_lin_write_mat(&lin, md, 1, path, err, sizeof err), 0);
  mat_t *f = Mat_Open(path, MAT_ACC_RDONLY);
  assert_non_null(f);
  struct {
    const char *name;
    const double *v;
    size_t rows, cols;
  } mats[] = {{"A", A, 2, 2},   {"B", B, 2, 1},   {"C", C, 3, 2},   {"D", D, 3, 1},
              {"x0", x0, 2, 1}, {"u0", u0, 1, 1}, {"y0", y0, 3, 1}, {"f0", f0, 2, 1}};
  for (size_t k = 0; k < sizeof mats / sizeof mats[0]; k++) {
    matvar_t *v = read_var(f, mats[k].name);
    assert_int_equal(v->dims[0], mats[k].rows);
    assert_int_equal(v->dims[1], mats[k].cols);
    /* Stored column by column; given row by row. */
    for (size_t i = 0; i < mats[k].rows; i++)
      for (size_t j = 0; j < mats[k].cols; j++)
        assert_true(((double *)v->data)[j * mats[k].rows + i] ==
                    mats[k].v[i * mats[k].cols + j]);
    Mat_VarFree(v);
  }
  const char *cells[] = {"state_names", "input_names", "output_names"};
  char **want[] = {xn, un, yn};
  int nwant[] = {2, 1, 3};
  for (int k = 0; k < 3; k++) {
    matvar_t *c = read_var(f, cells[k]);
    assert_int_equal(c->dims[0] * c->dims[1], (size_t)nwant[k]);
    for (int i = 0; i < nwant[k]; i++)
      check_string(c, i, want[k][i]);
    Mat_VarFree(c);
  }
  matvar_t *modes = read_var(f, "modes");
  assert_int_equal(modes->dims[0], 1);
  assert_int_equal(modes->dims[1], 6);
  double want_modes[] = {-1.75, 0.5, 1.82, 0.96, 12.5, 0.39};
  for (int j = 0; j < 6; j++)
    assert_true(((double *)modes->data)[j] == want_modes[j]);
  Mat_VarFree(modes);
  matvar_t *mn = read_var(f, "mode_names");
  check_string(mn, 0, "short period");
  Mat_VarFree(mn);
  matvar_t *mc = read_var(f, "modes_columns");
  check_string(mc, 0, "re");
  check_string(mc, 5, "t_half");
  Mat_VarFree(mc);
  Mat_Close(f);
  rt_rm_rf(dir);
}

static void unwritable_leaves_nothing(void **state) {
  (void)state;
  char dir[64], args[600];
  rt_tmpdir("mat", dir, sizeof dir);
  snprintf(args, sizeof args, "diagrams/beaver.xml --stop 1 -o %s/none/run.mat", dir);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, FDC_ERR_IO);
  assert_non_null(strstr(r.err, "cannot write"));
  rt_run_free(&r);
  snprintf(args, sizeof args, "lin diagrams/beaver.xml -o %s/none/lin.mat", dir);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, FDC_ERR_IO);
  assert_non_null(strstr(r.err, "cannot write"));
  rt_run_free(&r);
  assert_int_equal(rs_dir_entries(dir), 0);
  /* A run that ends early (a stop condition, an interruption) still gives
     whole variables: here the run is cut to 2 s by --stop and has 21 rows. */
  snprintf(args, sizeof args, "diagrams/beaver.xml --stop 2 -o %s/run.mat", dir);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  char path[128];
  snprintf(path, sizeof path, "%s/run.mat", dir);
  mat_t *f = Mat_Open(path, MAT_ACC_RDONLY);
  assert_non_null(f);
  matvar_t *time = read_var(f, "time");
  assert_int_equal(time->dims[0], 21);
  Mat_VarFree(time);
  Mat_Close(f);
  /* Only run.mat: no spool or temporary file is left. */
  assert_int_equal(rs_dir_entries(dir), 1);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(run_log_round_trips),
      cmocka_unit_test(run_log_round_trips_as_mat73),
      cmocka_unit_test(linear_model_round_trips),
      cmocka_unit_test(unwritable_leaves_nothing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
