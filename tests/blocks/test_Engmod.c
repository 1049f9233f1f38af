/*
 * Engmod: Cprop = EM [dpt, dpt^3, a dpt^2, a^2 dpt]. The Beaver cases are
 * worked out by hand (python3) from the spec's named model:
 *   CXp = 0.1161 dpt + 0.1453 a dpt^2, CYp = 0, CZp = -0.1563 dpt,
 *   Clp = -0.01406 a^2 dpt, Cmp = -0.07895 dpt, Cnp = -0.003026 dpt^3
 * so they also check the layout of BEAVER_EM.
 */
#include "harness.h"

#include "beaver_data.h"

static const char *const beaver[] = {"EM", BEAVER_EM, NULL};

static fdc_test_block *engine(const char *const *params, double alpha, double dpt) {
  fdc_test_block *tb = tb_new("Engmod", params);
  tb_start(tb);
  tb_in(tb, 0)[0] = 35; /* V: must not matter */
  tb_in(tb, 0)[1] = alpha;
  tb_in(tb, 1)[0] = dpt;
  tb_in(tb, 1)[1] = 76.2; /* P: must not matter */
  tb_output(tb, 0.0);
  return tb;
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Engmod", beaver);
  assert_int_equal(tb->b.nin, 2);
  tb_assert_input(tb, 0, "x", 12, "V alpha beta p q r psi theta phi xe ye H");
  tb_assert_input(tb, 1, "ypow", 2, "dpt P");
  tb_assert_output(tb, 0, "Cprop", 6, "CXp CYp CZp Clp Cmp Cnp");
  assert_int_equal(tb->b.direct[0], 1);
  assert_int_equal(tb->b.direct[1], 1);
  tb_free(tb);
}

static void test_beaver_check_case(void **state) {
  (void)state;
  /* FDC 1.2 check case: alpha 0.21131, dpt 0.64169942730171003 (hand, test_Power) */
  fdc_test_block *tb = engine(beaver, 0.21131, 0.64169942730171003);
  const double want[6] = {0.08714426944258051,   0,
                          -0.10029762048725728,  -0.00040286271238947373,
                          -0.050662169785470008, -0.00079958360167749817};
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], want[i], 1e-16);
  tb_free(tb);
}

static void test_beaver_1500_m(void **state) {
  (void)state;
  /* alpha 0.1, dpt 0.78129860032825438 (hand, test_Power at 1500 m) */
  fdc_test_block *tb = engine(beaver, 0.1, 0.78129860032825438);
  const double want[6] = {0.09957827911488247,   0,
                          -0.12211697123130616,  -0.00010985058320615259,
                          -0.061683524495915687, -0.0014431785407876163};
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], want[i], 1e-16);
  tb_free(tb);
}

static void test_regressor_order(void **state) {
  (void)state;
  /* dpt = 2, a = 0.25, so that no two regressors are equal and a swap of two
     columns shows: [dpt, dpt^3, a dpt^2, a^2 dpt] = [2, 2^3 = 8,
     0.25 * 4 = 1, 0.0625 * 2 = 0.125]; the last row sums them, 11.125 */
  fdc_test_block *tb = engine(
      (const char *[]){"EM", "1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1; 0 0 0 0; 1 1 1 1",
                       NULL},
      0.25, 2.0);
  const double want[6] = {2, 8, 1, 0.125, 0, 11.125};
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], want[i], 1e-15);
  tb_free(tb);
}

static void test_bad_parameters(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("Engmod", NULL, err, sizeof err));
  assert_non_null(strstr(err, "EM"));
  assert_null(tb_try_new(
      "Engmod", (const char *[]){"EM", "1 0 0; 0 0 0; 0 0 0; 0 0 0; 0 0 0; 0 0 0", NULL},
      err, sizeof err));
  assert_non_null(strstr(err, "6x4"));
  assert_non_null(strstr(err, "6x3"));
  /* the transpose is refused, not silently read */
  assert_null(tb_try_new("Engmod",
                         (const char *[]){"EM",
                                          "1 0 0 0 0 0; 0 1 0 0 0 0; 0 0 1 0 0 0; "
                                          "0 0 0 1 0 0",
                                          NULL},
                         err, sizeof err));
  assert_non_null(strstr(err, "4x6"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),          cmocka_unit_test(test_beaver_check_case),
      cmocka_unit_test(test_beaver_1500_m),  cmocka_unit_test(test_regressor_order),
      cmocka_unit_test(test_bad_parameters),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
