/*
 * Eulerdot: the Euler-angle kinematics against closed forms and a hand
 * calculation (python3, beaver-model.md "12 ODEs" formulas typed in anew).
 * The sines and cosines enter through yhlp, as Hlpfcn makes them from the
 * same angles; a yhlp that does not match x shows that the block takes them
 * from yhlp.
 */
#include "harness.h"

enum { IN_X, IN_YHLP };

#define HALF_PI 1.5707963267948966 /* 90 deg */

static fdc_test_block *start(void) {
  fdc_test_block *tb = tb_new("Eulerdot", NULL);
  tb_start(tb);
  return tb;
}

/* x, and yhlp as Hlpfcn works it out from x's angles. */
static void set_x(fdc_test_block *tb, const double x[12]) {
  const double a = x[1], b = x[2], psi = x[6], th = x[7], ph = x[8];
  const double h[11] = {cos(a),   sin(a),  cos(b),  sin(b),  tan(b), sin(psi),
                        cos(psi), sin(th), cos(th), sin(ph), cos(ph)};
  memcpy(tb_in(tb, IN_X), x, 12 * sizeof(double));
  memcpy(tb_in(tb, IN_YHLP), h, sizeof h);
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = start();
  const fdc_block_type *t = tb->b.type;
  assert_int_equal(tb->b.nin, 2);
  tb_assert_input(tb, IN_X, "x", 12, NULL);
  tb_assert_input(
      tb, IN_YHLP, "yhlp", 11,
      "cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi");
  assert_int_equal(tb->b.direct[IN_X], 1);
  assert_int_equal(tb->b.direct[IN_YHLP], 1);
  assert_string_equal(t->outputs[0].elements, "psidot thetadot phidot");
  tb_free(tb);
}

/* phi = theta = 0: the body rates are the Euler rates. */
static void test_level_attitude_closed_form(void **state) {
  (void)state;
  fdc_test_block *tb = start();
  const double x[12] = {45, 0.1, 0.02, 0.3, -0.2, 0.1, 1.2, 0, 0, 10, 20, 300};
  set_x(tb, x);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 0.1, 1e-16);  /* psidot = r */
  assert_near(tb_out(tb, 0)[1], -0.2, 1e-16); /* thetadot = q */
  assert_near(tb_out(tb, 0)[2], 0.3, 1e-16);  /* phidot = p */
  tb_free(tb);
}

/* theta = 0, phi = 90 deg: the pitch axis points down the yaw axis, so
   psidot = q, thetadot = -r, phidot = p. */
static void test_knife_edge_closed_form(void **state) {
  (void)state;
  fdc_test_block *tb = start();
  const double x[12] = {45, 0, 0, 0.3, -0.2, 0.1, 0, 0, HALF_PI, 0, 0, 0};
  set_x(tb, x);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], -0.2, 1e-15);
  assert_near(tb_out(tb, 0)[1], -0.1, 1e-15);
  assert_near(tb_out(tb, 0)[2], 0.3, 1e-15);
  tb_free(tb);
}

/* Every angle and rate nonzero: p = 0.1, q = -0.05, r = 0.2, psi = 0.3,
   theta = 0.15, phi = 0.2; hand calculation. */
static void test_general_state(void **state) {
  (void)state;
  fdc_test_block *tb = start();
  const double x[12] = {40, 0.1, 0.05, 0.1, -0.05, 0.2, 0.3, 0.15, 0.2, 0, 0, 100};
  set_x(tb, x);
  tb_output(tb, 0.0);
  assert_rel(tb_out(tb, 0)[0], 0.18819305416671148, 1e-14);
  assert_rel(tb_out(tb, 0)[1], -0.08873719505107433, 1e-14);
  assert_rel(tb_out(tb, 0)[2], 0.12812321855917627, 1e-14);
  tb_free(tb);
}

/*
 * The sines and cosines are yhlp's, not x's: theta = phi = 0 in x, but yhlp
 * says sin theta = 0.6, cos theta = 0.8, sin phi = 0.8, cos phi = 0.6. With
 * p = 0.3, q = -0.2, r = 0.1:
 *   psidot   = (-0.2 0.8 + 0.1 0.6) / 0.8 = -0.125
 *   thetadot = -0.2 0.6 - 0.1 0.8         = -0.2
 *   phidot   = 0.3 - 0.125 0.6            =  0.225
 */
static void test_sines_and_cosines_from_yhlp(void **state) {
  (void)state;
  fdc_test_block *tb = start();
  const double x[12] = {45, 0, 0, 0.3, -0.2, 0.1, 0, 0, 0, 0, 0, 0};
  set_x(tb, x);
  const double h[11] = {1, 0, 1, 0, 0, 0, 1, 0.6, 0.8, 0.8, 0.6};
  memcpy(tb_in(tb, IN_YHLP), h, sizeof h);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], -0.125, 1e-15);
  assert_near(tb_out(tb, 0)[1], -0.2, 1e-15);
  assert_near(tb_out(tb, 0)[2], 0.225, 1e-15);
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_level_attitude_closed_form),
      cmocka_unit_test(test_knife_edge_closed_form),
      cmocka_unit_test(test_general_state),
      cmocka_unit_test(test_sines_and_cosines_from_yhlp),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
