/*
 * fdc_format_g15 against the C library's own "%.15g": the same text for
 * every value tried. The values: random bit patterns (every exponent,
 * subnormals, infinities, NaNs), random bits over the exponents the
 * integer path takes and just beyond, random 53-bit fractions over thirty
 * decades either side of 1, integers and halves (exact ties at the 16th
 * digit, which printf rounds to even), values next to each power of ten
 * and to the rounding boundaries 9.999999999999995 10^k, and a few by hand.
 */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "harness.h"
#include "numfmt.h"

static uint64_t state = 88172645463325252ull;

static uint64_t next(void) { /* xorshift64: the same values every run */
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return state;
}

static long differ;

static void check(double v) {
  char want[64], got[FDC_G15_MAX + 8];
  int wn = snprintf(want, sizeof want, "%.15g", v);
  memset(got, 'x', sizeof got);
  int gn = fdc_format_g15(v, got);
  if (gn != wn || strcmp(got, want) != 0) {
    if (differ < 5)
      print_error("%a: printf \"%s\", fdc_format_g15 \"%s\"\n", v, want, got);
    differ++;
  }
  assert_true(gn < FDC_G15_MAX);
  assert_true(got[gn] == '\0');
}

/* Any bit pattern: nearly all fall outside the integer path (1e-18 to
   1e15), so these check the hand-over to snprintf. */
static void test_random_bit_patterns(void **st) {
  (void)st;
  differ = 0;
  for (long i = 0; i < 200000; i++) {
    uint64_t bits = next();
    double v;
    memcpy(&v, &bits, sizeof v);
    check(v);
  }
  assert_int_equal(differ, 0);
}

/* Random mantissas with binary exponents from 2^-62 to 2^52: every value
   the integer path takes, and its edges either side. */
static void test_random_bits_in_range(void **st) {
  (void)st;
  differ = 0;
  for (long i = 0; i < 1000000; i++) {
    uint64_t r = next();
    uint64_t exponent = 1023 - 62 + (r >> 52) % 115; /* biased: 2^-62 .. 2^52 */
    uint64_t bits = (r & (1ull << 63)) | exponent << 52 | (next() & ((1ull << 52) - 1));
    double v;
    memcpy(&v, &bits, sizeof v);
    check(v);
  }
  assert_int_equal(differ, 0);
}

static void test_fractions_over_sixty_decades(void **st) {
  (void)st;
  differ = 0;
  for (long i = 0; i < 1000000; i++) {
    double m = (double)(next() >> 11) / 9007199254740992.0;
    int decade = (int)(next() % 61) - 30;
    check((next() & 1 ? -m : m) * pow(10, decade));
  }
  assert_int_equal(differ, 0);
}

static void test_integers_and_ties(void **st) {
  (void)st;
  differ = 0;
  for (long i = 0; i < 300000; i++) {
    int64_t k = (int64_t)(next() % 2000000000000000ull);
    check((double)k);
    check((double)k + 0.5);
    check((double)k / 1024.0);
    check((double)k * 1e-15);
  }
  /* 16-digit integers ending in 5: exact ties, to even either way. */
  check(1234567890123455.0);
  check(1234567890123445.0);
  check(-1000000000000005.0);
  assert_int_equal(differ, 0);
}

static void test_near_powers_of_ten(void **st) {
  (void)st;
  differ = 0;
  for (int decade = -320; decade <= 308; decade++) {
    double p = pow(10, decade);
    check(p);
    check(nextafter(p, 0));
    check(nextafter(p, INFINITY));
    check(9.999999999999995 * p);
    check(9.9999999999999949 * p);
    check(0.5 * p);
    check(-1.5 * p);
  }
  const double by_hand[] = {0.0,       -0.0,  1.0,     -1.0,       0.1,
                            1e15,      1e16,  1e-4,    9.99999e-5, 1e-5,
                            2.5,       1e-13, 1e-14,   4.9e-324,   INFINITY,
                            -INFINITY, NAN,   DBL_MAX, DBL_MIN,    123456789012345.0};
  for (size_t i = 0; i < sizeof by_hand / sizeof by_hand[0]; i++)
    check(by_hand[i]);
  assert_int_equal(differ, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_random_bit_patterns),
      cmocka_unit_test(test_random_bits_in_range),
      cmocka_unit_test(test_fractions_over_sixty_decades),
      cmocka_unit_test(test_integers_and_ties),
      cmocka_unit_test(test_near_powers_of_ten),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
