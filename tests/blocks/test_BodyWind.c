/* BodyWind: W_b = T_bE W_E and dW_b/dt = -omega x W_b + T_bE dW_E/dt, by hand. */
#include "harness.h"

#define HALF_PI 1.5707963267948966

typedef struct flight {
  double V, alpha, beta, p, q, r, psi, theta, phi, H;
} flight;

static fdc_test_block *body_wind(const flight *f, const double WE[3],
                                 const double grad[12]) {
  fdc_test_block *tb = tb_new("BodyWind", NULL);
  tb_start(tb);
  double x[12] = {f->V,   f->alpha, f->beta, f->p, f->q, f->r,
                  f->psi, f->theta, f->phi,  0.0,  0.0,  f->H};
  for (int i = 0; i < 12; i++)
    tb_in(tb, 0)[i] = x[i];
  for (int i = 0; i < 3; i++)
    tb_in(tb, 1)[i] = WE[i];
  for (int i = 0; i < 12; i++)
    tb_in(tb, 2)[i] = grad ? grad[i] : 0.0;
  tb_output(tb, 0.0);
  return tb;
}

static void expect6(fdc_test_block *tb, const double want[6], double tol) {
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], want[i], tol);
}

static const double from_north_5[3] = {-5.0, 0.0, 0.0}; /* Cwind Vw 5, psi_w 0 */

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("BodyWind", NULL);
  tb_start(tb);
  tb_assert_output(tb, 0, "uwind", 6, "uw vw ww uwdot vwdot wwdot");
  tb_free(tb);
}

/* Heading North, pitched up theta = 0.218893146 (the constant_wind
   example): uw = -5 cos theta = -4.880691999, ww = -5 sin theta =
   -1.085746568 (T_bE's first column is [cos theta, 0, sin theta]). */
static void test_pitch(void **state) {
  (void)state;
  flight f = {.V = 35, .alpha = 0.218893146, .theta = 0.218893146, .H = 600};
  fdc_test_block *tb = body_wind(&f, from_north_5, NULL);
  expect6(tb, (const double[6]){-4.880691999, 0, -1.085746568, 0, 0, 0}, 1e-9);
  tb_free(tb);
}

/* Heading East (psi = pi/2): the wind from the North blows from the left,
   vw = +5. Banked phi = 0.5: T_bE's row 2 at psi = pi/2, theta = 0 is
   [-cos phi, 0, sin phi], vw = 5 cos 0.5 = 4.387913; row 3 is [sin phi, 0,
   cos phi], ww = -5 sin 0.5 = -2.397128. */
static void test_heading_and_bank(void **state) {
  (void)state;
  flight f = {.V = 40, .psi = HALF_PI};
  fdc_test_block *tb = body_wind(&f, from_north_5, NULL);
  expect6(tb, (const double[6]){0, 5, 0, 0, 0, 0}, 1e-12);
  tb_free(tb);
  f.phi = 0.5;
  tb = body_wind(&f, from_north_5, NULL);
  expect6(tb, (const double[6]){0, 4.387912809, -2.397127693, 0, 0, 0}, 1e-9);
  tb_free(tb);
}

/* Turning right at r = 0.1 rad/s while heading East in the wind from the
   North: uw = -5 cos(psi) with psi = pi/2 + r t grows at 5 r = 0.5 m/s^2
   (the wind comes round to the tail): -omega x W_b = -(q ww - r vw, r uw -
   p ww, p vw - q uw) = (0.1 * 5, 0, 0). */
static void test_rotation_through_the_wind(void **state) {
  (void)state;
  flight f = {.V = 40, .psi = HALF_PI, .r = 0.1};
  fdc_test_block *tb = body_wind(&f, from_north_5, NULL);
  expect6(tb, (const double[6]){0, 5, 0, 0.5, 0, 0}, 1e-12);
  tb_free(tb);
}

/* Climbing through a shear dwx/dH = 0.01 1/s heading North, theta = 0.2,
   alpha = 0.1: the air-relative path climbs at 0.1 rad, Hdot = 40 sin 0.1
   = 3.993347 m/s (the horizontal wind does not change Hdot), so dW_E/dt =
   [0.03993337, 0, 0] and, in the body, uwdot = cos 0.2 * that = 0.03913736,
   wwdot = sin 0.2 * that = 0.00793354. A time derivative adds as it is. */
static void test_change_along_the_path(void **state) {
  (void)state;
  flight f = {.V = 40, .alpha = 0.1, .theta = 0.2, .H = 100};
  double grad[12] = {0};
  grad[6] = 0.01;
  fdc_test_block *tb = body_wind(&f, from_north_5, grad);
  assert_near(tb_out(tb, 0)[3], 0.03913736, 1e-8);
  assert_near(tb_out(tb, 0)[4], 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[5], 0.00793354, 1e-8);
  tb_free(tb);
  /* a northward gradient dwz/dxe = 0.002 1/s with ground speed xedot =
     40 cos 0.1 - 5 = 34.800167 (the headwind slows it): dwz/dt =
     0.069600334; in the body: uwdot = -sin 0.2 * that = -0.01382745,
     wwdot = cos 0.2 * that = 0.06821296. Plus dwx/dt = 1 m/s^2 along
     the body: cos 0.2 = 0.98006658 and sin 0.2 = 0.19866933. */
  double grad2[12] = {0};
  grad2[2] = 0.002;
  grad2[9] = 1.0;
  tb = body_wind(&f, from_north_5, grad2);
  assert_near(tb_out(tb, 0)[3], -0.01382745 + 0.98006658, 1e-8);
  assert_near(tb_out(tb, 0)[5], 0.06821296 + 0.19866933, 1e-8);
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_pitch),
      cmocka_unit_test(test_heading_and_bank),
      cmocka_unit_test(test_rotation_through_the_wind),
      cmocka_unit_test(test_change_along_the_path),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
