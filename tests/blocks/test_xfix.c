/* xfix: xdot .* xfix, with xfix checked against the input width and for 0/1;
   with every state free it tells the runtime its output is its input. */
#include "harness.h"

static const double xdot[12] = {-1.8871e-4, -1.2348e-5, 4.6356e-4, -2.5027e-5,
                                -2.0660e-5, -5.2604e-5, 0.01,      0.02,
                                0.03,       34.986,     -0.72330,  -0.67909};

static void set(fdc_test_block *tb) {
  for (int i = 0; i < 12; i++)
    tb_in(tb, 0)[i] = xdot[i];
}

static const char *const all_free[] = {"xfix", "1 1 1 1 1 1 1 1 1 1 1 1", NULL};

/* All twelve states free: xdot passes unchanged. */
static void test_all_free_passes_through(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("xfix", all_free);
  tb_input_width(tb, 0, 12);
  tb_start(tb);
  assert_int_equal(tb->b.out_width[0], 12);
  assert_int_equal(tb->b.output_is_input, 1); /* the runtime may pass it through */
  set(tb);
  tb_output(tb, 0.0);
  for (int i = 0; i < 12; i++)
    assert_near(tb_out(tb, 0)[i], xdot[i], 0.0);
  tb_free(tb);
}

/* psi (element 7) and H (element 12) fixed: their rates are zero, the
   rest unchanged. */
static void test_fixed_elements_zeroed(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("xfix", (const char *[]){"xfix", "1 1 1 1 1 1 0 1 1 1 1 0", NULL});
  tb_input_width(tb, 0, 12);
  tb_start(tb);
  assert_int_equal(tb->b.output_is_input, 0);
  set(tb);
  tb_output(tb, 0.0);
  for (int i = 0; i < 12; i++)
    assert_near(tb_out(tb, 0)[i], (i == 6 || i == 11) ? 0.0 : xdot[i], 0.0);
  tb_free(tb);
}

/* Every element on its own: each one fixed with the rest free, and each
   one free with the rest fixed, so an element that is ignored (read as
   free, or as fixed) is found whichever it is. */
static void test_every_element(void **state) {
  (void)state;
  for (int alone = 0; alone < 2; alone++) {
    for (int k = 0; k < 12; k++) {
      char text[64] = "";
      for (int i = 0; i < 12; i++)
        strcat(text, (i == k) == (alone == 0) ? "0 " : "1 ");
      fdc_test_block *tb = tb_new("xfix", (const char *[]){"xfix", text, NULL});
      tb_input_width(tb, 0, 12);
      tb_start(tb);
      set(tb);
      tb_output(tb, 0.0);
      for (int i = 0; i < 12; i++) {
        int fixed = (i == k) == (alone == 0);
        if (tb_out(tb, 0)[i] != (fixed ? 0.0 : xdot[i]))
          fail_msg("xfix '%s': element %d is %g", text, i + 1, tb_out(tb, 0)[i]);
      }
      tb_free(tb);
    }
  }
}

/* A fixed state's rate is exactly +0, whatever the rate was: not -0 from
   a negative rate, not NaN from one that is not finite. */
static void test_fixed_rate_is_plus_zero(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("xfix", (const char *[]){"xfix", "0 0 1", NULL});
  tb_input_width(tb, 0, 3);
  tb_start(tb);
  tb_in(tb, 0)[0] = -2.5;
  tb_in(tb, 0)[1] = NAN;
  tb_in(tb, 0)[2] = -1.0;
  tb_output(tb, 0.0);
  assert_true(tb_out(tb, 0)[0] == 0.0 && !signbit(tb_out(tb, 0)[0]));
  assert_true(tb_out(tb, 0)[1] == 0.0 && !signbit(tb_out(tb, 0)[1]));
  assert_true(tb_out(tb, 0)[2] == -1.0);
  tb_free(tb);
}

/* Any width, and xfix given as a column. */
static void test_generic_width(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("xfix", (const char *[]){"xfix", "0; 1; 1", NULL});
  tb_input_width(tb, 0, 3);
  tb_start(tb);
  assert_int_equal(tb->b.out_width[0], 3);
  tb_in(tb, 0)[0] = 5;
  tb_in(tb, 0)[1] = -6;
  tb_in(tb, 0)[2] = 7;
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 0, 0.0);
  assert_near(tb_out(tb, 0)[1], -6, 0.0);
  assert_near(tb_out(tb, 0)[2], 7, 0.0);
  tb_free(tb);
}

static void test_length_must_match_width(void **state) {
  (void)state;
  char err[300];
  fdc_test_block *tb = tb_new("xfix", all_free);
  tb_input_width(tb, 0, 9);
  assert_int_equal(tb_try_start(tb, err, sizeof err), -1);
  assert_non_null(strstr(err, "xfix has 12 elements but input 'xdot' has width 9"));
  tb_free(tb);
}

/* No default: a generic block cannot know how many states there are. */
static void test_xfix_required(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("xfix", NULL, err, sizeof err));
  assert_non_null(strstr(err, "required parameter 'xfix' is missing"));
}

static void test_only_zero_or_one(void **state) {
  (void)state;
  char err[300];
  assert_null(
      tb_try_new("xfix", (const char *[]){"xfix", "1 0.5 1", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "element 2 must be 0 (fixed) or 1 (free), got 0.5"));
  assert_null(
      tb_try_new("xfix", (const char *[]){"xfix", "1 1 -1", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "element 3"));
  assert_null(
      tb_try_new("xfix", (const char *[]){"xfix", "1 1; 1 1", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "must be a vector"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_all_free_passes_through),
      cmocka_unit_test(test_fixed_elements_zeroed),
      cmocka_unit_test(test_every_element),
      cmocka_unit_test(test_fixed_rate_is_plus_zero),
      cmocka_unit_test(test_generic_width),
      cmocka_unit_test(test_length_must_match_width),
      cmocka_unit_test(test_xfix_required),
      cmocka_unit_test(test_only_zero_or_one),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
