/*
 * xdotcorr: the CYbdot correction of betadot against hand calculations
 * (python3, beaver-model.md "xdotcorr" formula typed in anew) and closed
 * forms, and the pass-through of every other element. cos beta enters
 * through yhlp, as Hlpfcn makes it from the same angle; a yhlp that does
 * not match x shows that the block takes it from yhlp, and x is not read at
 * all.
 */
#include <stdio.h>

#include "harness.h"

#include "beaver_data.h"

enum { IN_XDOT, IN_YATM, IN_X, IN_YHLP };
enum { H_COSB = 2 };

/* An AM of zeros but for the given coefficient at (row, col), 1-based. */
static const char *am_with(int row, int col, double value) {
  static char buf[2000];
  size_t n = 0;
  for (int i = 1; i <= 6; i++)
    for (int j = 1; j <= 19; j++)
      n += (size_t)snprintf(buf + n, sizeof buf - n, "%.17g%s",
                            (i == row && j == col) ? value : 0.0,
                            j < 19 ? " " : (i < 6 ? ";" : ""));
  return buf;
}

static fdc_test_block *start(const char *gm1, const char *am) {
  fdc_test_block *tb = tb_new("xdotcorr", (const char *[]){"GM1", gm1, "AM", am, NULL});
  tb_start(tb);
  return tb;
}

/* xdot, yatm with the given rho, x, and yhlp as Hlpfcn works it out from
   x's angles. */
static void set(fdc_test_block *tb, const double xdot[12], double rho,
                const double x[12]) {
  const double yatm[5] = {rho, 101325, 288.15, 1.789380278077583e-05, 9.80665};
  const double a = x[1], b = x[2], psi = x[6], th = x[7], ph = x[8];
  const double h[11] = {cos(a),   sin(a),  cos(b),  sin(b),  tan(b), sin(psi),
                        cos(psi), sin(th), cos(th), sin(ph), cos(ph)};
  memcpy(tb_in(tb, IN_XDOT), xdot, 12 * sizeof(double));
  memcpy(tb_in(tb, IN_YATM), yatm, sizeof yatm);
  memcpy(tb_in(tb, IN_X), x, 12 * sizeof(double));
  memcpy(tb_in(tb, IN_YHLP), h, sizeof h);
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = start(BEAVER_GM1, BEAVER_AM);
  assert_int_equal(tb->b.nin, 4);
  tb_assert_input(tb, IN_XDOT, "xdot", 12, NULL);
  tb_assert_input(tb, IN_YATM, "yatm", 5, NULL);
  tb_assert_input(tb, IN_X, "x", 12, NULL);
  tb_assert_input(
      tb, IN_YHLP, "yhlp", 11,
      "cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi");
  assert_int_equal(tb->b.direct[IN_XDOT], 1);
  assert_int_equal(tb->b.direct[IN_YATM], 1);
  assert_int_equal(tb->b.direct[IN_X], 0); /* beta comes through yhlp */
  assert_int_equal(tb->b.direct[IN_YHLP], 1);
  tb_free(tb);
}

static const double x_check[12] = {35, 0.21131, -0.020667, 0, 0, 0,
                                   0,  0.19190, 0,         0, 0, 0};

/*
 * The FDC 1.2 check case: xdot* of the whole Beaver model there (by hand,
 * with the uncorrected betadot* = 4.6688664154676186e-4), sea-level rho =
 * 101325 / (287.053 * 288.15). betadot = betadot* / (1 - rho S b CYbdot
 * cos(beta) / (4 m)) = 4.635140811389019e-4; FDC printed 4.6356e-4.
 */
static void test_fdc12_check_case(void **state) {
  (void)state;
  fdc_test_block *tb = start(BEAVER_GM1, BEAVER_AM);
  const double xdot[12] = {-0.00017068035453782682,
                           -1.2978813685467114e-05,
                           0.00046688664154676186,
                           -2.5568602337374324e-05,
                           -2.7482736856335875e-05,
                           -5.1712966293016416e-05,
                           0.0,
                           0.0,
                           0.0,
                           34.98593410367517,
                           -0.7232935079908828,
                           -0.6791622741267513};
  set(tb, xdot, 1.2249994633486807, x_check);
  tb_output(tb, 0.0);
  const double *y = tb_out(tb, 0);
  assert_rel(y[2], 0.0004635140811389019, 1e-13);
  assert_near(y[2], 4.6356e-4, 3e-5);
  for (int i = 0; i < 12; i++)
    if (i != 2) assert_near(y[i], xdot[i], 0.0);
  tb_free(tb);
}

/* rho = 1.1, beta = 0.05, betadot* = 0.02, Beaver GM1 and AM: k = rho S b /
   (4 m) = 0.040843821056527944, betadot = 0.02 / (1 + 0.16 k cos 0.05). */
static void test_other_density_and_sideslip(void **state) {
  (void)state;
  fdc_test_block *tb = start(BEAVER_GM1, BEAVER_AM);
  const double xdot[12] = {0.1, 0.2, 0.02, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 40, 5, -1};
  const double x[12] = {40, 0.1, 0.05, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  set(tb, xdot, 1.1, x);
  tb_output(tb, 0.0);
  assert_rel(tb_out(tb, 0)[2], 0.019870309583029273, 1e-14);
  tb_free(tb);
}

/* S = 1, b = 4, m = 1, rho = 1, CYbdot = -1, beta = 0: the denominator is
   1 - (1 * 1 * 4 / 4) * (-1) = 2, so betadot halves. */
static void test_closed_form_half(void **state) {
  (void)state;
  fdc_test_block *tb = start("1 4 1 1 1 1 0 0 0 1", am_with(2, 19, -1.0));
  const double xdot[12] = {0, 0, 0.3, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const double x[12] = {30, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  set(tb, xdot, 1.0, x);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[2], 0.15, 1e-16);
  tb_free(tb);
}

/* cos beta is yhlp's, not x's: with the numbers of the test above but
   cos beta = 0.5 in yhlp (beta = 0 in x), the denominator is
   1 + 1 * 0.5 = 1.5 and betadot = 0.3 / 1.5 = 0.2. x may then change
   freely. */
static void test_cos_beta_from_yhlp(void **state) {
  (void)state;
  fdc_test_block *tb = start("1 4 1 1 1 1 0 0 0 1", am_with(2, 19, -1.0));
  const double xdot[12] = {0, 0, 0.3, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const double x[12] = {30, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  set(tb, xdot, 1.0, x);
  tb_in(tb, IN_YHLP)[H_COSB] = 0.5;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[2], 0.2, 1e-16);
  tb_assert_no_feedthrough(tb, IN_X, 0.0);
  tb_free(tb);
}

/* CYbdot = 0 leaves betadot as it is. */
static void test_no_cybdot_passes_through(void **state) {
  (void)state;
  fdc_test_block *tb = start(BEAVER_GM1, am_with(2, 18, 5.0));
  const double xdot[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  set(tb, xdot, 1.225, x_check);
  tb_output(tb, 0.0);
  for (int i = 0; i < 12; i++)
    assert_near(tb_out(tb, 0)[i], xdot[i], 0.0);
  tb_free(tb);
}

static void test_bad_parameters_refused(void **state) {
  (void)state;
  char err[300];
  assert_null(
      tb_try_new("xdotcorr", (const char *[]){"GM1", BEAVER_GM1, NULL}, err, sizeof err));
  assert_non_null(strstr(err, "AM"));
  assert_null(tb_try_new("xdotcorr",
                         (const char *[]){"GM1", BEAVER_GM1, "AM", "1 2 3; 4 5 6", NULL},
                         err, sizeof err));
  assert_non_null(strstr(err, "must be 6x19"));
  /* A bdot^ term in Cn would be silently lost: refused. */
  assert_null(tb_try_new(
      "xdotcorr", (const char *[]){"GM1", BEAVER_GM1, "AM", am_with(6, 19, 0.1), NULL},
      err, sizeof err));
  assert_non_null(strstr(err, "Cn (row 6, column 19)"));
  assert_null(tb_try_new(
      "xdotcorr", (const char *[]){"GM1", "1 1 1 1 1 1 0 0 0 -5", "AM", BEAVER_AM, NULL},
      err, sizeof err));
  assert_non_null(strstr(err, "mass"));
  /* b and S enter k as m does: a zero span or a negative area is refused. */
  assert_null(tb_try_new(
      "xdotcorr", (const char *[]){"GM1", "1 0 1 1 1 1 0 0 0 1", "AM", BEAVER_AM, NULL},
      err, sizeof err));
  assert_non_null(strstr(err, "GM1: the wing span b (element 2) must be positive"));
  assert_null(tb_try_new(
      "xdotcorr", (const char *[]){"GM1", "1 1 -2 1 1 1 0 0 0 1", "AM", BEAVER_AM, NULL},
      err, sizeof err));
  assert_non_null(strstr(err, "GM1: the wing area S (element 3) must be positive"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_fdc12_check_case),
      cmocka_unit_test(test_other_density_and_sideslip),
      cmocka_unit_test(test_closed_form_half),
      cmocka_unit_test(test_cos_beta_from_yhlp),
      cmocka_unit_test(test_no_cybdot_passes_through),
      cmocka_unit_test(test_bad_parameters_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
