/* Polynomial: sums of coefficients times products of powers of named inputs. */
#include "harness.h"

/* A build-up of the usual shape, worked out by hand. */
static void test_buildup(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new(
      "Polynomial",
      (const char *[]){"inputs", "CZ0 bd el; qcV CZq; cbar b", "params", "xcg xcgr", "p1",
                       "0.30", "p2", "0.35", "outputs", "CZ Cm; Cn", "terms",
                       "CZ: CZ0, -1/3283.29 CZ0 bd^2, -0.19/25 el, 0.5 qcV CZq;"
                       " Cm: 0.01, xcgr CZ, -xcg CZ;"
                       " Cn: -2 cbar b^-1 CZ^2, qcV^-2",
                       NULL});
  assert_int_equal(tb->b.nin, 3);
  assert_int_equal(tb->b.in_width[0], 3);
  assert_int_equal(tb->b.in_width[1], 2);
  assert_int_equal(tb->b.in_width[2], 2);
  assert_int_equal(tb->b.nout, 2);
  assert_int_equal(tb->b.out_width[0], 2);
  assert_int_equal(tb->b.out_width[1], 1);
  tb_start(tb);
  double *a = tb_in(tb, 0), *q = tb_in(tb, 1), *g = tb_in(tb, 2);
  a[0] = -0.5, a[1] = 5.73, a[2] = 2.5; /* bd/57.3 = 0.1 */
  q[0] = 0.2, q[1] = -30;
  g[0] = 11.32, g[1] = 30;
  assert_int_equal(tb_output(tb, 0.0), FDC_BLOCK_OK);
  /* CZ = -0.5 (1 - 0.01) - 0.19 (2.5/25) + 0.5 0.2 (-30) = -0.495 - 0.019 - 3 */
  double CZ = -3.514;
  assert_near(tb_out(tb, 0)[0], CZ, 1e-14);
  /* Cm = 0.01 + (0.35 - 0.30) CZ */
  assert_near(tb_out(tb, 0)[1], 0.01 + 0.05 * CZ, 1e-14);
  /* Cn = -2 (11.32/30) CZ^2 + 1/0.2^2 */
  assert_near(tb_out(tb, 1)[0], -2 * 11.32 / 30 * CZ * CZ + 25, 1e-12);
  tb_free(tb);
}

/* Without outputs one output holds the results; inputs pass through by
   name; a moved input is followed. */
static void test_default_output_and_moved_input(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Polynomial", (const char *[]){"inputs", "x y", "terms",
                                                             "s: x, y; d: x, -y", NULL});
  tb_start(tb);
  assert_int_equal(tb->b.nout, 1);
  assert_int_equal(tb->b.out_width[0], 2);
  tb_in(tb, 0)[0] = 3, tb_in(tb, 0)[1] = 1;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 4.0, 0.0);
  assert_near(tb_out(tb, 0)[1], 2.0, 0.0);
  double elsewhere[2] = {10, 4};
  tb->b.u[0] = elsewhere;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 14.0, 0.0);
  assert_near(tb_out(tb, 0)[1], 6.0, 0.0);
  tb_free(tb);
  tb = tb_new("Polynomial", (const char *[]){"inputs", "x y", "outputs", "y r", "terms",
                                             "r: 2 x", NULL});
  tb_start(tb);
  tb_in(tb, 0)[0] = 3, tb_in(tb, 0)[1] = 7;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 7.0, 0.0);
  assert_near(tb_out(tb, 0)[1], 6.0, 0.0);
  assert_int_equal(tb->b.direct[0], 1);
  tb_free(tb);
}

static void test_not_finite(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("Polynomial", (const char *[]){"inputs", "x", "terms", "r: x^-1", NULL});
  tb_start(tb);
  tb_in(tb, 0)[0] = 0.0;
  assert_int_equal(tb_output(tb, 2.5), FDC_BLOCK_RETRY);
  if (!strstr(tb->b.message, "result 'r' is inf at t = 2.5"))
    fail_msg("message '%s'", tb->b.message);
  tb_free(tb);
}

static void test_refused(void **state) {
  (void)state;
  tb_assert_refused("Polynomial",
                    (const char *[]){"inputs", "x", "terms", "a: x z", NULL}, 1,
                    "terms, result 'a', term 1: 'z' is neither an input, a parameter nor "
                    "a result before this one");
  /* A result is known only to the results after it. */
  tb_assert_refused("Polynomial",
                    (const char *[]){"inputs", "x", "terms", "a: b; b: x", NULL}, 1,
                    "'b' is neither an input");
  tb_assert_refused("Polynomial",
                    (const char *[]){"inputs", "x", "terms", "a: x^0", NULL}, 1,
                    "'x^0' has no whole power from -4 to 4");
  tb_assert_refused("Polynomial", (const char *[]){"inputs", "x", "terms", "x: 2", NULL},
                    1, "the name 'x' is taken");
  tb_assert_refused("Polynomial", (const char *[]){"inputs", "x", "terms", "2 x", NULL},
                    1, "does not start `name:`");
  tb_assert_refused("Polynomial", (const char *[]){"inputs", "x", "terms", "a: x,", NULL},
                    1, "term 2 is empty");
  tb_assert_refused(
      "Polynomial",
      (const char *[]){"inputs", "x", "outputs", "q", "terms", "a: x", NULL}, 1,
      "outputs names 'q', which is neither a result nor an input");
  tb_assert_refused("Polynomial", (const char *[]){"terms", "a: 1", NULL}, 1,
                    "inputs names no input element");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_buildup),
      cmocka_unit_test(test_default_output_and_moved_input),
      cmocka_unit_test(test_not_finite),
      cmocka_unit_test(test_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
