/*
 * A netlist made by calls, without any XML: built into a model, run, and
 * checked against the closed-form solution of what it wires up.
 *
 * The diagram: a Constant c = 3 and a Gain of -a = -0.5 on the state y,
 * summed into an Integrator with y(0) = 1:
 *
 *   y' = c - a y,   y(t) = c/a + (y(0) - c/a) exp(-a t) = 6 - 5 exp(-t/2).
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_support.h"

#include "build.h"
#include "fdc/status.h"
#include "netlist.h"
#include "solver.h"

static fdc_model *first_order_lag(fdc_diag *d) {
  fdc_netlist nl;
  assert_int_equal(fdc_netlist_init(&nl, "by calls"), 0);
  int c = fdc_netlist_add_block(&nl, "Constant", "c", (const char *[]){"value"},
                                (const char *[]){"3"}, 1, d);
  int g = fdc_netlist_add_block(&nl, "Gain", "g", (const char *[]){"K"},
                                (const char *[]){"-0.5"}, 1, d);
  int s = fdc_netlist_add_block(&nl, "Sum", "s", (const char *[]){"signs"},
                                (const char *[]){"++"}, 1, d);
  int y = fdc_netlist_add_block(&nl, "Integrator", "y", (const char *[]){"x0"},
                                (const char *[]){"1"}, 1, d);
  assert_true(c >= 0 && g >= 0 && s >= 0 && y >= 0);
  assert_int_equal(fdc_netlist_connect(&nl, c, "y", s, "u1", d), 0);
  assert_int_equal(fdc_netlist_connect(&nl, y, "y", g, "u", d), 0);
  assert_int_equal(fdc_netlist_connect(&nl, g, "y", s, "u2", d), 0);
  assert_int_equal(fdc_netlist_connect(&nl, s, "y", y, "u", d), 0);
  assert_int_equal(fdc_netlist_set(&nl, "stop", "4"), 0);
  assert_int_equal(fdc_netlist_set(&nl, "dt-out", "0.5"), 0);
  assert_int_equal(fdc_netlist_set(&nl, "rtol", "1e-10"), 0);
  assert_int_equal(fdc_netlist_set(&nl, "atol", "1e-12"), 0);
  assert_int_equal(fdc_netlist_log(&nl, "y.y"), 0);
  fdc_model *m = fdc_build(&nl, NULL, d);
  fdc_netlist_free(&nl);
  return m;
}

static void test_netlist_by_calls_runs(void **state) {
  (void)state;
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  fdc_model *m = first_order_lag(&d);
  assert_non_null(m);
  assert_int_equal(m->nx, 1);
  assert_int_equal(m->nlog, 1);
  assert_true(m->run.stop == 4.0 && m->run.dt_out == 0.5);
  rt_record r;
  rt_record_log(&r, m);
  fdc_sink sink = {NULL, rt_record_row, &r};
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, &sink, NULL, &res), FDC_OK);
  assert_int_equal(r.rows, 9); /* t = 0, 0.5, ..., 4 */
  for (int k = 0; k < r.rows; k++) {
    double t = r.t[k];
    assert_near(t, 0.5 * k, 1e-12);
    assert_near(rt_at(&r, k, 0), 6.0 - 5.0 * exp(-t / 2.0), 1e-7);
  }
  rt_record_free(&r);
  fdc_model_free(m);
}

static void test_netlist_by_calls_errors(void **state) {
  (void)state;
  fdc_diag d;
  fdc_diag_init(&d, NULL);
  fdc_netlist nl;
  assert_int_equal(fdc_netlist_init(&nl, "by calls"), 0);
  assert_int_equal(fdc_netlist_add_block(&nl, "NoSuchType", "a", NULL, NULL, 0, &d), -1);
  assert_non_null(strstr(d.first, "unknown block type 'NoSuchType'"));
  int g = fdc_netlist_add_block(&nl, "Gain", "g", (const char *[]){"K"},
                                (const char *[]){"2"}, 1, &d);
  int c = fdc_netlist_add_block(&nl, "Constant", "c", (const char *[]){"value"},
                                (const char *[]){"1"}, 1, &d);
  assert_true(g >= 0 && c >= 0);
  assert_int_equal(fdc_netlist_connect(&nl, c, "nope", g, "u", &d), -1);
  /* The gain's input is left open: the model refuses it, naming it. */
  fdc_diag_init(&d, NULL);
  assert_null(fdc_build(&nl, NULL, &d));
  assert_non_null(strstr(d.first, "input 'g.u' has no driver"));
  fdc_netlist_free(&nl);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_netlist_by_calls_runs),
      cmocka_unit_test(test_netlist_by_calls_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
