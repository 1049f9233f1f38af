/*
 * Flpath: FDC's flight-path variables and the ground-referenced ones against
 * hand calculations (python3, the beaver-model.md "Flpath" definitions typed
 * in anew) and closed forms.
 */
#include "harness.h"

#define HALF_PI 1.5707963267948966 /* 90 deg */

static fdc_test_block *start(const char *alpha0) {
  fdc_test_block *tb = tb_new("Flpath", (const char *[]){"alpha0", alpha0, NULL});
  tb_start(tb);
  return tb;
}

static void set(fdc_test_block *tb, const double x[12], const double xdot[12]) {
  for (int i = 0; i < 12; i++) {
    tb_in(tb, 0)[i] = x[i];
    tb_in(tb, 1)[i] = xdot[i];
  }
}

/* x with V, beta, psi, theta, phi; xdot with Vdot, xedot, yedot, Hdot. */
static void set_few(fdc_test_block *tb, double V, double beta, double psi, double theta,
                    double phi, double vdot, double xedot, double yedot, double hdot) {
  const double x[12] = {V, 0.2, beta, 0.01, 0.02, 0.03, psi, theta, phi, 100, 200, 300};
  const double xd[12] = {vdot, 0.1, 0.2, 0.3,   0.4,   0.5,
                         0.6,  0.7, 0.8, xedot, yedot, hdot};
  set(tb, x, xd);
}

/*
 * The FDC 1.2 check case with alpha0 = the trimmed alpha 0.21131 and xdot of
 * the whole model there, by hand. Still air: Vg = V = 35 and gammag = gamma =
 * asin(-0.6791622741267513 / 35); chig = atan2(-0.72329.., 34.98593..) is
 * close to FDC's chi = psi + beta = -0.020667.
 */
static void test_fdc12_check_case(void **state) {
  (void)state;
  fdc_test_block *tb = start("0.21131");
  const double x[12] = {35, 0.21131, -0.020667, 0, 0, 0, 0, 0.19190, 0, 0, 0, 0};
  const double xdot[12] = {-0.00017068035453782682,
                           -1.2978813685467114e-05,
                           0.0004635140811389019,
                           -2.5568602337374324e-05,
                           -2.7482736856335875e-05,
                           -5.1712966293016416e-05,
                           0.0,
                           0.0,
                           0.0,
                           34.98593410367517,
                           -0.7232935079908828,
                           -0.6791622741267513};
  set(tb, x, xdot);
  tb_output(tb, 0.0);
  const double *fp = tb_out(tb, 0), *gnd = tb_out(tb, 1);
  assert_rel(fp[0], -0.01940585438003058, 1e-14);
  assert_rel(fp[1], -1.740455247590429e-05, 1e-14);
  assert_rel(fp[2], -0.020667, 1e-15);
  assert_near(fp[3], 0.0, 0.0);
  assert_rel(gnd[0], -0.01940585438003058, 1e-13);
  assert_rel(gnd[1], -0.02067089262876163, 1e-14);
  assert_rel(gnd[2], 35.0, 1e-14);
  tb_free(tb);
}

/* Banked, off north, with wind (ground velocity differs from the air one):
   V 45, beta 0.01, psi 2, theta 0.25, phi 0.3, alpha0 0.21131, Vdot 0.5,
   (xedot, yedot, Hdot) = (-20, 30, 5); hand calculation. */
static void test_general_case(void **state) {
  (void)state;
  fdc_test_block *tb = start("0.21131");
  set_few(tb, 45, 0.01, 2.0, 0.25, 0.3, 0.5, -20, 30, 5);
  tb_output(tb, 0.0);
  const double *fp = tb_out(tb, 0), *gnd = tb_out(tb, 1);
  assert_rel(fp[0], 0.11134101434096388, 1e-14);
  assert_rel(fp[1], 0.050985810648896415, 1e-14);
  assert_rel(fp[2], 2.01, 1e-15);
  assert_rel(fp[3], 0.29977549059307507, 1e-14);
  assert_rel(gnd[0], 0.13779622464588503, 1e-14);
  assert_rel(gnd[1], 2.158798930342464, 1e-14);
  assert_rel(gnd[2], 36.40054944640259, 1e-14);
  tb_free(tb);
}

/* 3-4-5 triangles: level (3, 4, 0) gives Vg 5, chig atan2(4, 3), gammag 0;
   vertical plane (3, 0, 4) gives Vg 5, chig 0, gammag asin(4/5). */
static void test_345_triangles(void **state) {
  (void)state;
  fdc_test_block *tb = start("0");
  set_few(tb, 5, 0, 0, 0, 0, 0, 3, 4, 0);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 1)[0], 0.0, 0.0);
  assert_near(tb_out(tb, 1)[1], atan2(4.0, 3.0), 1e-15);
  assert_near(tb_out(tb, 1)[2], 5.0, 1e-15);
  set_few(tb, 5, 0, 0, 0, 0, 0, 3, 0, 4);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 1)[0], asin(0.8), 1e-15);
  assert_near(tb_out(tb, 1)[1], 0.0, 0.0);
  assert_near(tb_out(tb, 1)[2], 5.0, 1e-15);
  assert_near(tb_out(tb, 0)[0], asin(0.8), 1e-15); /* gamma, V = 5 too */
  tb_free(tb);
}

/* Phi = phi cos(theta - alpha0): exactly phi when theta = alpha0, and
   phi cos(theta) with the default alpha0 = 0. */
static void test_bank_approximation(void **state) {
  (void)state;
  fdc_test_block *tb = start("0.2");
  set_few(tb, 40, 0, 0, 0.2, 0.5, 0, 40, 0, 0);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[3], 0.5, 0.0);
  tb_free(tb);
  tb = tb_new("Flpath", NULL);
  tb_start(tb);
  set_few(tb, 40, 0, 0, 0.2, 0.5, 0, 40, 0, 0);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[3], 0.5 * cos(0.2), 1e-16);
  tb_free(tb);
}

/* Straight up, with Hdot a rounding error above V: gamma = +90 deg, not NaN;
   and at rest over the ground, gammag = chig = Vg = 0. */
static void test_guards(void **state) {
  (void)state;
  fdc_test_block *tb = start("0");
  set_few(tb, 40, 0, 0, HALF_PI, 0, 0, 0, 0, 40 * (1 + 4e-16));
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], HALF_PI, 0.0);
  assert_near(tb_out(tb, 1)[0], HALF_PI, 0.0);
  set_few(tb, 40, 0, 0, 0, 0, 0, 0, 0, -40 * (1 + 4e-16));
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], -HALF_PI, 0.0);
  set_few(tb, 10, 0, 0, 0, 0, 0, 0, 0, 0);
  tb_output(tb, 0.0);
  for (int i = 0; i < 3; i++)
    assert_near(tb_out(tb, 1)[i], 0.0, 0.0);
  tb_free(tb);
}

/* A NaN ground velocity (a broken wind input, say) gives a NaN Vg, and
   gammag must pass it on rather than report a level path (gammag = 0). */
static void test_nan_passed_on(void **state) {
  (void)state;
  fdc_test_block *tb = start("0");
  set_few(tb, 40, 0, 0, 0, 0, 0, NAN, 0, 0);
  tb_output(tb, 0.0);
  assert_true(isnan(tb_out(tb, 1)[2]));
  assert_true(isnan(tb_out(tb, 1)[0]));
  set_few(tb, 40, 0, 0, 0, 0, 0, 30, 0, NAN);
  tb_output(tb, 0.0);
  assert_true(isnan(tb_out(tb, 1)[0]));
  assert_true(isnan(tb_out(tb, 0)[0])); /* gamma too */
  tb_free(tb);
}

static void test_bad_parameters_refused(void **state) {
  (void)state;
  char err[300];
  assert_null(
      tb_try_new("Flpath", (const char *[]){"g0", "-9.8", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "g0 must be positive"));
  assert_null(
      tb_try_new("Flpath", (const char *[]){"alpha0", "0.1 0.2", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "scalar"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_fdc12_check_case),
      cmocka_unit_test(test_general_case),
      cmocka_unit_test(test_345_triangles),
      cmocka_unit_test(test_bank_approximation),
      cmocka_unit_test(test_guards),
      cmocka_unit_test(test_nan_passed_on),
      cmocka_unit_test(test_bad_parameters_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
