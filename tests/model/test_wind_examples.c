/*
 * The wind examples do what their comments say: the approach through the
 * microburst comes down much faster than the still-air descent (40 sin 3
 * deg = 2.0934 m/s), and the climb in the
 * boundary layer's growing tailwind ends lower than the climb into it.
 */
#include "model_util.h"

static double height_at_100s(const char *lambda) {
  fdc_model *m = mu_load("diagrams/examples/microburst_approach.xml",
                         (const char *const[]){"burst.lambda", lambda, NULL});
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"beaver.x.H", NULL});
  mu_run(m, &r);
  double H = rt_at(&r, r.rows - 1, 0);
  rt_record_free(&r);
  fdc_model_free(m);
  return H;
}

static void test_microburst_approach(void **state) {
  (void)state;
  /* still air: at 100 s about 300 - 100 * 40 sin 3 deg = 90.7 m up (the
     fixed controls hold the trimmed descent to within a few metres as the
     air thickens on the way down) */
  double still = height_at_100s("0"), burst = height_at_100s("0.02");
  assert_near(still, 300.0 - 100.0 * 40.0 * sin(3.0 * 3.14159265358979 / 180), 3.0);
  /* the downdraft and the shear take most of what is left */
  if (!(burst < still - 50.0))
    fail_msg("%g m up through the microburst, %g in still air", burst, still);
  assert_true(burst > 0.0);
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
