/* UDRYD2: the Dryden filter against its transfer function (dryden_support.h). */
#include "dryden_support.h"

/* L/V = 1 s for the statistics (a short correlation time, so 10^4 s is
   long); 3 s and another airspeed for the staircase. */
static const dryden_case fast = {"UDRYD2", 1, 1, 50.0, 50.0, 1.5};
static const dryden_case slow = {"UDRYD2", 1, 1, 35.0, 105.0, 2.0};

static void test_staircase(void **state) {
  (void)state;
  dryden_check_staircase(&fast);
  dryden_check_staircase(&slow);
}

static void test_variance_and_spectrum(void **state) {
  (void)state;
  dryden_check_statistics(&fast, 20261216);
}

static void test_refusals(void **state) {
  (void)state;
  dryden_check_refusals("UDRYD2", 1);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_staircase),
      cmocka_unit_test(test_variance_and_spectrum),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
