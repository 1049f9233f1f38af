/*
 * Sampled blocks through the runtime and the solver: outputs held between
 * hits and new exactly at them, a continuous integrator of a zero-order
 * hold integrating the staircase exactly, and a discrete loop closed
 * through a UnitDelay (no continuous state). Values from the closed forms
 * in the diagrams' comments.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_common.h"

#include "fdc/status.h"

#define DIAGRAMS "tests/runtime/diagrams/"

static void run(fdc_model *m, rt_record *r, const char *const *refs) {
  rt_record_signals(r, m, refs);
  fdc_sink sink = {NULL, rt_record_row, r};
  fdc_run_result res;
  if (fdc_simulate(m, NULL, &sink, NULL, &res) != FDC_OK) fail_msg("%s", res.message);
}

/* The integral of the staircase t_k = 0.25 k held on [t_k, t_k+1). */
static double staircase_integral(double t) {
  int n = (int)floor(t / 0.25 + 1e-9);
  double s = 0;
  for (int k = 0; k < n; k++)
    s += 0.25 * (0.25 * k);
  return s + (t - 0.25 * n) * (0.25 * n);
}

static void test_zero_order_hold_staircase(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "sampled_staircase.xml", NULL);
  rt_record r;
  run(m, &r, (const char *[]){"zoh.y", "int.y", "acc.y", NULL});
  assert_int_equal(r.rows, 17); /* 0, 0.125, ..., 2 */
  for (int k = 0; k < r.rows; k++) {
    double t = 0.125 * k;
    assert_near(r.t[k], t, 1e-15);
    /* Held between hits, the new sample exactly at one (even rows). */
    double held = 0.25 * floor(k / 2.0);
    assert_near(rt_at(&r, k, 0), held, 1e-15);
    /* Between hits the integrand is constant: any Runge-Kutta step is
       exact, so only rounding is left. */
    assert_near(rt_at(&r, k, 1), staircase_integral(t), 1e-13);
    /* The accumulator at t_j = sum of 0.25 t_i, i < j: the integral at
       t_j, held to the next hit. */
    assert_near(rt_at(&r, k, 2), staircase_integral(0.25 * floor(k / 2.0)), 1e-15);
  }
  /* By hand: at t = 1, 0.25 (0 + 0.25 + 0.5 + 0.75) = 0.375. */
  assert_near(rt_at(&r, 8, 1), 0.375, 1e-13);
  rt_record_free(&r);
  fdc_model_free(m);
}

static void test_discrete_loop_through_unit_delay(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "sampled_loop.xml", NULL);
  assert_int_equal(m->nx, 0);
  rt_record r;
  run(m, &r, (const char *[]){"delay.y", "sum.y", NULL});
  assert_int_equal(r.rows, 11); /* 0, 0.5, ..., 5 */
  for (int k = 0; k < r.rows; k++) {
    int hit = k / 2; /* the last hit at or before this row */
    double y = 2 - 2 * pow(0.5, hit);
    assert_near(rt_at(&r, k, 0), y, 1e-15);
    /* sum = 1 + 0.5 y follows the delay at once: it is continuous. */
    assert_near(rt_at(&r, k, 1), 1 + 0.5 * y, 1e-15);
  }
  /* A second run starts again from x0. */
  rt_record_free(&r);
  run(m, &r, (const char *[]){"delay.y", NULL});
  assert_near(rt_at(&r, 0, 0), 0.0, 0.0);
  assert_near(rt_at(&r, 2, 0), 1.0, 0.0);
  rt_record_free(&r);
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_zero_order_hold_staircase),
      cmocka_unit_test(test_discrete_loop_through_unit_delay),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
