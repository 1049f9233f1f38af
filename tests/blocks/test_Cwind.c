/* Cwind: FDC's convention, W_E = -Vw [cos g cos psi, cos g sin psi, sin g]. */
#include "harness.h"

static void test_directions(void **state) {
  (void)state;
  /* from the North (psi_w = 0), level: blows South, W_E = [-10 0 0] */
  fdc_test_block *tb = tb_new("Cwind", (const char *[]){"Vw", "10", NULL});
  tb_start(tb);
  tb_assert_output(tb, 0, "wind", 3, "wx wy wz");
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], -10.0, 1e-15);
  assert_near(tb_out(tb, 0)[1], 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[2], 0.0, 1e-15);
  for (int i = 0; i < 12; i++)
    assert_near(tb_out(tb, 1)[i], 0.0, 0.0);
  tb_free(tb);
  /* from the East (pi/2), 0.1 rad upward: W_E = [0, -10 cos 0.1, -10 sin 0.1]
     = [0, -9.950041653, -0.998334166] (z down: the wind rises) */
  tb = tb_new("Cwind", (const char *[]){"Vw", "10", "psi_w", "1.5707963267948966",
                                        "gamma_w", "0.1", NULL});
  tb_start(tb);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 0.0, 1e-14);
  assert_near(tb_out(tb, 0)[1], -9.950041653, 1e-9);
  assert_near(tb_out(tb, 0)[2], -0.998334166, 1e-9);
  tb_free(tb);
}

static void test_refusals(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("Cwind", (const char *[]){"Vw", "-1", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "parameter 'Vw' is -1; Vw must not be negative"));
  assert_null(tb_try_new("Cwind", NULL, err, sizeof err));
  assert_non_null(strstr(err, "'Vw' is missing"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_directions),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
