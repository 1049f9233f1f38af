/* BLwind: FDC's profile Vw(H) = (H^0.2545 - 0.4097)/1.3470, 2.8658 above 300 m. */
#include "wind_support.h"

static fdc_test_block *blwind_at(double H) {
  fdc_test_block *tb = tb_new("BLwind", NULL);
  tb_start(tb);
  wind_state(tb, 100.0, -50.0, H);
  tb_output(tb, 0.0);
  return tb;
}

/* 10 m: 10^0.2545 = 1.796801, Vw = (1.796801 - 0.4097)/1.3470 = 1.029771 m/s;
   slope 0.2545 * 10^-0.7455 / 1.3470 = 0.033948 1/s. The default psi_w = pi
   blows to the North: W_E = [Vw 0 0]. */
static void test_profile(void **state) {
  (void)state;
  fdc_test_block *tb = blwind_at(10.0);
  assert_near(tb_out(tb, 0)[0], 1.029771, 1e-6);
  assert_near(tb_out(tb, 0)[1], 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[2], 0.0, 1e-15);
  assert_near(tb_out(tb, 1)[6], 0.033948, 1e-6); /* dwx/dH */
  tb_free(tb);
  /* 300 m: 300^0.2545 = 4.269995, (4.269995 - 0.4097)/1.3470 = 2.865846,
     FDC's 2.8658 above: continuous to 5e-5 */
  tb = blwind_at(300.0);
  assert_near(tb_out(tb, 0)[0], 2.8658, 5e-5);
  tb_free(tb);
  tb = blwind_at(1500.0);
  assert_near(tb_out(tb, 0)[0], 2.8658, 0.0);
  assert_near(tb_out(tb, 1)[6], 0.0, 0.0);
  tb_free(tb);
  /* at and below the ground, where FDC's formula is negative: no wind */
  tb = blwind_at(0.01);
  assert_near(tb_out(tb, 0)[0], 0.0, 0.0);
  tb_free(tb);
  tb = blwind_at(-3.0);
  assert_near(tb_out(tb, 0)[0], 0.0, 0.0);
  tb_free(tb);
}

static void test_direction_and_grad(void **state) {
  (void)state;
  /* from the West (psi_w = -pi/2): blows East, W_E = [0 Vw 0] */
  fdc_test_block *tb =
      tb_new("BLwind", (const char *[]){"psi_w", "-1.5707963267948966", NULL});
  tb_start(tb);
  wind_state(tb, 0.0, 0.0, 10.0);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[1], 1.029771, 1e-6);
  wind_check_grad(tb, 0.0, 0.0, 50.0, 1e-3, 1e-8);
  wind_check_grad(tb, 0.0, 0.0, 250.0, 1e-3, 1e-8);
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_profile),
      cmocka_unit_test(test_direction_and_grad),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
