/*
 * The wind examples do what their comments say: the approach through the
 * microburst reaches the ground long before the still-air descent would
 * (300 m at 40 sin 3 deg = 2.0934 m/s: 143 s), and the climb in the
 * boundary layer's growing tailwind ends lower than the climb into it.
 */
#include "model_util.h"

static void test_microburst_approach(void **state) {
  (void)state;
  const char *rel = "diagrams/examples/microburst_approach.xml";
  fdc_model *m = mu_load(rel, NULL);
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"beaver.x.H", NULL});
  fdc_sink sink = {NULL, rt_record_row, &r};
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, &sink, NULL, &res), 0);
  assert_int_equal(res.stop_fired, 0); /* ground contact */
  assert_true(res.t_end < 120.0);
  rt_record_free(&r);
  fdc_model_free(m);
  /* still air: at 120 s about 300 - 120 * 2.0934 = 48.8 m up (the fixed
     controls hold the trimmed descent to within a few metres as the air
     thickens on the way down) */
  m = mu_load(rel, (const char *const[]){"burst.lambda", "0", NULL});
  rt_record_signals(&r, m, (const char *const[]){"beaver.x.H", NULL});
  mu_run(m, &r);
  assert_near(rt_at(&r, r.rows - 1, 0),
              300.0 - 120.0 * 40.0 * sin(3.0 * 3.14159265358979 / 180), 1.0);
  rt_record_free(&r);
  fdc_model_free(m);
}

static double final_height(const char *psi_w) {
  fdc_model *m = mu_load("diagrams/examples/boundary_layer_climb.xml",
                         (const char *const[]){"blwind.psi_w", psi_w, NULL});
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"beaver.x.H", NULL});
  mu_run(m, &r);
  double H = rt_at(&r, r.rows - 1, 0);
  rt_record_free(&r);
  fdc_model_free(m);
  return H;
}

static void test_boundary_layer_climb(void **state) {
  (void)state;
  double tail = final_height("3.141592653589793"), head = final_height("0");
  /* 2 m/s for 150 s from 10 m: about 310 m either way; the growing
     tailwind costs height, the growing headwind gives it */
  assert_true(tail > 250.0 && head > 250.0);
  if (!(head - tail > 5.0)) fail_msg("tailwind climb %g m, headwind %g m", tail, head);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_microburst_approach),
      cmocka_unit_test(test_boundary_layer_climb),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
