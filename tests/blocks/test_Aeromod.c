/*
 * Aeromod: Caero = AM r, r = [1, a, a^2, a^3, b, b^2, b^3, p^, q^, r^, de, df,
 * da, dr, a df, a dr, a da, de b^2, bdot^] with bdot^ = 0.
 *
 * The Beaver cases are worked out by hand (python3) from the spec's named
 * model (CX = CX0 + CXa a + ..., without the CYbdot term) and its coefficient
 * table, not from the AM matrix, so they also check that beaver_data.h puts
 * every coefficient in the right column.
 */
#include "harness.h"

#include "beaver_data.h"

static const char *const beaver[] = {"AM", BEAVER_AM, NULL};

static fdc_test_block *aero(const char *const *params, const double x[12],
                            const double ydl[3], const double uaero[4]) {
  fdc_test_block *tb = tb_new("Aeromod", params);
  tb_start(tb);
  memcpy(tb_in(tb, 0), x, 12 * sizeof(double));
  memcpy(tb_in(tb, 1), ydl, 3 * sizeof(double));
  memcpy(tb_in(tb, 2), uaero, 4 * sizeof(double));
  tb_output(tb, 0.0);
  return tb;
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Aeromod", beaver);
  assert_int_equal(tb->b.nin, 3);
  tb_assert_input(tb, 0, "x", 12, "V alpha beta p q r psi theta phi xe ye H");
  tb_assert_input(tb, 1, "ydl", 3, "pb2V qcV rb2V");
  tb_assert_input(tb, 2, "uaero", 4, "de da dr df");
  tb_assert_output(tb, 0, "Caero", 6, "CX CY CZ Cl Cm Cn");
  for (int i = 0; i < 3; i++)
    assert_int_equal(tb->b.direct[i], 1);
  tb_free(tb);
}

static void test_beaver_check_case(void **state) {
  (void)state;
  /* FDC 1.2 check case: alpha 0.21131, beta -0.020667, p = q = r = 0;
     de -0.093083, da 0.0096242, dr -0.049506, df 0 */
  const double x[12] = {35, 0.21131, -0.020667, 0, 0, 0, 0, 0.19190, 0, 0, 0, 0};
  const double ydl[3] = {0, 0, 0};
  const double u[4] = {-0.093083, 0.0096242, -0.049506, 0};
  fdc_test_block *tb = aero(beaver, x, ydl, u);
  const double want[6] = {0.15843717429908824,  0.0021453055319320012,
                          -1.1635701656298032,  0.00040234828054162017,
                          0.050655287681676917, 0.00079733242394188376};
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], want[i], 1e-15);
  tb_free(tb);
}

static void test_beaver_manoeuvre(void **state) {
  (void)state;
  /* alpha 0.1, beta 0.05, ydl from p 0.2, q -0.1, r 0.15 at V 45 (Beaver b,
     cbar); de -0.05, da 0.02, dr -0.03, df 0.3: every term of the model is on */
  const double x[12] = {45, 0.1, 0.05, 0.2, -0.1, 0.15, 0.5, 0.1, 0.3, 100, 200, 1500};
  const double ydl[3] = {0.032511111111111116, -0.0035277777777777777,
                         0.024383333333333333};
  const double u[4] = {-0.05, 0.02, -0.03, 0.3};
  fdc_test_block *tb = aero(beaver, x, ydl, u);
  const double want[6] = {0.020375944444444453, -0.041345047777777783,
                          -1.0278957499999999,  -0.017124680555555556,
                          0.28002974888888887,  -0.0087889458333333323};
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], want[i], 1e-15);
  tb_free(tb);
}

static void test_regressor_order(void **state) {
  (void)state;
  /* a = 0.5, b = 0.3, (p^ q^ r^) = (0.01 0.02 0.03), de 0.7, da 0.11,
     dr 0.13, df 0.17, chosen so that no two regressors are equal and a swap
     of two columns shows. By hand:
       1, a = 0.5, a^2 = 0.25, a^3 = 0.125,
       b = 0.3, b^2 = 0.09, b^3 = 0.027,
       p^ = 0.01, q^ = 0.02, r^ = 0.03,
       de = 0.7, df = 0.17, da = 0.11, dr = 0.13,
       a df = 0.5 * 0.17 = 0.085, a dr = 0.5 * 0.13 = 0.065,
       a da = 0.5 * 0.11 = 0.055, de b^2 = 0.7 * 0.09 = 0.063,
       bdot^ = 0 (not picked here; see test_bdot_term_left_out).
     Three AMs with one 1 per row pick r(1..6), r(7..12), r(13..18). */
  const double x[12] = {40, 0.5, 0.3};
  const double ydl[3] = {0.01, 0.02, 0.03};
  const double u[4] = {0.7, 0.11, 0.13, 0.17}; /* de da dr df */
  const char *pick[3] = {
      "1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0; 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0;"
      "0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0; 0 0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0;"
      "0 0 0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0; 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0",
      "0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0 0 0; 0 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0 0;"
      "0 0 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0; 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0;"
      "0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0; 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0 0",
      "0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0; 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0;"
      "0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0; 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0;"
      "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0; 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0"};
  const double want[18] = {1,    0.5, 0.25, 0.125, 0.3,  0.09,  0.027, 0.01,  0.02,
                           0.03, 0.7, 0.17, 0.11,  0.13, 0.085, 0.065, 0.055, 0.063};
  for (int k = 0; k < 3; k++) {
    fdc_test_block *tb = aero((const char *[]){"AM", pick[k], NULL}, x, ydl, u);
    for (int i = 0; i < 6; i++)
      assert_near(tb_out(tb, 0)[i], want[6 * k + i], 1e-16);
    tb_free(tb);
  }
}

static void test_bdot_term_left_out(void **state) {
  (void)state;
  /* Only column 19 (bdot^) nonzero: Aeromod sets bdot^ = 0 (xdotcorr puts the
     CYbdot effect back), so every coefficient is 0 whatever the inputs. */
  const char *am =
      "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.16; 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1;"
      "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1; 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1;"
      "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1; 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1";
  const double x[12] = {45, 0.1, 0.05, 0.2, -0.1, 0.15, 0.5, 0.1, 0.3, 100, 200, 1500};
  const double ydl[3] = {0.1, 0.2, 0.3};
  const double u[4] = {-0.05, 0.02, -0.03, 0.3};
  fdc_test_block *tb = aero((const char *[]){"AM", am, NULL}, x, ydl, u);
  for (int i = 0; i < 6; i++)
    assert_near(tb_out(tb, 0)[i], 0.0, 0.0);
  tb_free(tb);
}

static void test_bad_parameters(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("Aeromod", NULL, err, sizeof err));
  assert_non_null(strstr(err, "AM"));
  /* 6x18: the Beaver AM without its bdot^ column */
  const char *am18 =
      "1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0; 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0;"
      "1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0; 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0;"
      "1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0; 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0";
  assert_null(tb_try_new("Aeromod", (const char *[]){"AM", am18, NULL}, err, sizeof err));
  assert_non_null(strstr(err, "'AM'"));
  assert_non_null(strstr(err, "6x19"));
  assert_non_null(strstr(err, "6x18"));
  /* five rows: one coefficient short */
  const char *am5 =
      BEAVER_AM_CX ";" BEAVER_AM_CY ";" BEAVER_AM_CZ ";" BEAVER_AM_CL ";" BEAVER_AM_CM;
  assert_null(tb_try_new("Aeromod", (const char *[]){"AM", am5, NULL}, err, sizeof err));
  assert_non_null(strstr(err, "5x19"));
  /* one row of 114 values is not a 6x19 matrix either */
  const char *flat = BEAVER_AM_CX " " BEAVER_AM_CY " " BEAVER_AM_CZ " " BEAVER_AM_CL
                                  " " BEAVER_AM_CM " " BEAVER_AM_CN;
  assert_null(tb_try_new("Aeromod", (const char *[]){"AM", flat, NULL}, err, sizeof err));
  assert_non_null(strstr(err, "6x19"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_beaver_check_case),
      cmocka_unit_test(test_beaver_manoeuvre),
      cmocka_unit_test(test_regressor_order),
      cmocka_unit_test(test_bdot_term_left_out),
      cmocka_unit_test(test_bad_parameters),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
