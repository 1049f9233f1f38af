/* Fcn: expressions of named inputs and parameters, compiled once. */
#include "harness.h"

static void test_named_inputs_and_params(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new(
      "Fcn",
      (const char *[]){"inputs", "V alpha beta; de", "params", "k", "p1", "0.5", "y",
                       "q = k*V^2; s = q*(1 - (beta/57.3)^2) - 0.19*(de/25); "
                       "alpha + u4",
                       NULL});
  /* Ports u1 (3 names) and u2 (1 name); one output of the three results. */
  assert_int_equal(tb->b.nin, 2);
  assert_int_equal(tb->b.in_width[0], 3);
  assert_int_equal(tb->b.in_width[1], 1);
  assert_int_equal(tb->b.nout, 1);
  assert_int_equal(tb->b.out_width[0], 3);
  tb_start(tb);
  double *x = tb_in(tb, 0);
  x[0] = 100, x[1] = 0.1, x[2] = 5.73;
  tb_in(tb, 1)[0] = 2.5;
  tb_output(tb, 0.0);
  const double *y = tb_out(tb, 0);
  assert_near(y[0], 5000.0, 1e-12);               /* 0.5 * 100^2 */
  assert_near(y[1], 5000.0 * 0.99 - 0.019, 1e-9); /* beta/57.3 = 0.1 */
  assert_near(y[2], 2.6, 1e-15);                  /* u4 is de */
  tb_free(tb);
}

static void test_functions_and_choices(void **state) {
  (void)state;
  /* TGEAR-like gearing and the engine's rate law, by hand. */
  fdc_test_block *tb = tb_new(
      "Fcn", (const char *[]){
                 "inputs", "t p", "outputs", "c; r; f", "y",
                 "c = t <= 0.77 ? 64.94*t : 217.38*t - 117.38;"
                 "r = p <= 25 ? 1 : (p >= 50 ? 0.1 : 1.9 - 0.036*p);"
                 "f = atan2(1, 1)*4 + sign(-t) + abs(-2) + min(t, 3) + max(p, 100) + "
                 "sqrt(16) + exp(0) + log(_e) + sin(0) + cos(0) + tan(0) + asin(1)*0 + "
                 "acos(1) + atan(0)",
                 NULL});
  tb_start(tb);
  assert_int_equal(tb->b.nout, 3);
  tb_in(tb, 0)[0] = 0.9, tb_in(tb, 0)[1] = 30;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 217.38 * 0.9 - 117.38, 1e-12); /* 78.262 */
  assert_near(tb_out(tb, 1)[0], 1.9 - 0.036 * 30, 1e-15);      /* 0.82 */
  /* pi - 1 + 2 + 0.9 + 100 + 4 + 1 + 1 + 0 + 1 + 0 + 0 + 0 + 0 */
  assert_near(tb_out(tb, 2)[0], 3.14159265358979323846 + 108.9, 1e-13);
  tb_in(tb, 0)[0] = 0.5, tb_in(tb, 0)[1] = 60;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 32.47, 1e-13);
  assert_near(tb_out(tb, 1)[0], 0.1, 0.0);
  tb_free(tb);
}

static void test_default_names(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Fcn", (const char *[]){"y", "u1*u3; y1 - u2", NULL});
  tb_input_width(tb, 0, 3);
  tb_start(tb);
  double *u = tb_in(tb, 0);
  u[0] = 2, u[1] = 7, u[2] = -4;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], -8.0, 0.0);
  assert_near(tb_out(tb, 0)[1], -15.0, 0.0);
  tb_free(tb);
  /* An input element passed through to an output, beside a result. */
  tb = tb_new("Fcn", (const char *[]){"inputs", "a b", "outputs", "b s; a", "y",
                                      "s = a + b", NULL});
  tb_start(tb);
  tb_in(tb, 0)[0] = 3, tb_in(tb, 0)[1] = 4;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 4.0, 0.0);
  assert_near(tb_out(tb, 0)[1], 7.0, 0.0);
  assert_near(tb_out(tb, 1)[0], 3.0, 0.0);
  tb_free(tb);
}

/* Every input feeds through, so ordering and loop detection see it. */
static void test_feedthrough(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("Fcn", (const char *[]){"inputs", "a; b; c", "y", "a + b*c", NULL});
  for (int i = 0; i < 3; i++)
    assert_int_equal(tb->b.direct[i], 1);
  tb_free(tb);
}

/* A result that is not finite asks for a retry, with a message naming it. */
static void test_not_finite(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("Fcn", (const char *[]){"inputs", "x", "y", "r = 1/x; s = sqrt(x)", NULL});
  tb_start(tb);
  tb_in(tb, 0)[0] = 0.0;
  assert_int_equal(tb_output(tb, 1.5), FDC_BLOCK_RETRY);
  assert_true(isinf(tb_out(tb, 0)[0]));
  if (!strstr(tb->b.message, "result 'r' (expression 1, '1/x') is inf at t = 1.5"))
    fail_msg("message '%s'", tb->b.message);
  tb_free(tb);
}

static void test_refused(void **state) {
  (void)state;
  tb_assert_refused(
      "Fcn", (const char *[]){"inputs", "x", "y", "a = x; b = 2*x + foo", NULL}, 2,
      "expression 2 ('b'), in '2*x + foo': Unexpected token \"foo\" found at "
      "position 6");
  tb_assert_refused(
      "Fcn", (const char *[]){"inputs", "x", "y", "x +* 2", NULL}, 2,
      "expression 1 ('y1'), in 'x +* 2': Unexpected operator \"*\" found at "
      "position 3");
  /* A result is only known to the expressions after it. */
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x", "y", "a = b; b = x", NULL}, 2,
                    "expression 1 ('a'), in 'b': Unexpected token \"b\"");
  tb_assert_refused("Fcn",
                    (const char *[]){"inputs", "x", "outputs", "a c", "y", "a = x", NULL},
                    2, "outputs names 'c', which is neither a result of y nor an input");
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x", "y", " ; ", NULL}, 2,
                    "y has no expression");
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x 2y", "y", "x", NULL}, 2,
                    "inputs: '2y' is not a name");
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x", "params", "x", "y", "x", NULL},
                    2, "the name 'x' is given twice");
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x", "y", "a = x; a = 2", NULL}, 2,
                    "'a' is already the result of expression 1");
  /* The inputs are other blocks' signals: nothing may assign to them. */
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x", "y", "a = 2*(x = 3)", NULL}, 2,
                    "expression 1 ('a'), at position 5: '=' inside an expression");
  tb_assert_refused("Fcn", (const char *[]){"inputs", "x", "y", "a = x, 2", NULL}, 2,
                    "expression 1 ('a'), in 'x, 2': 2 values");
}

/* The expressions read the inputs where they are: when the runtime moves
   an input after init, the names follow it. */
static void test_inputs_moved(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("Fcn", (const char *[]){"inputs", "a; b c", "outputs", "s c", "y",
                                     "s = a + 10*b + 100*c", NULL});
  tb_start(tb);
  tb_in(tb, 0)[0] = 1, tb_in(tb, 1)[0] = 2, tb_in(tb, 1)[1] = 3;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 321.0, 0.0);
  assert_near(tb_out(tb, 0)[1], 3.0, 0.0);
  double elsewhere[2] = {4, 5};
  tb->b.u[1] = elsewhere;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 541.0, 0.0); /* 1 + 40 + 500 */
  assert_near(tb_out(tb, 0)[1], 5.0, 0.0);
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_named_inputs_and_params),
      cmocka_unit_test(test_functions_and_choices),
      cmocka_unit_test(test_default_names),
      cmocka_unit_test(test_feedthrough),
      cmocka_unit_test(test_not_finite),
      cmocka_unit_test(test_refused),
      cmocka_unit_test(test_inputs_moved),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
