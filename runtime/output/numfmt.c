/* numfmt.c: "%.15g" without printf (see numfmt.h). */
#include "numfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

enum { DIGITS = 15 };
static const uint64_t TEN14 = 100000000000000ull, TEN15 = 1000000000000000ull;

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 u128;

/* 5^s for s = 0 .. 32: with f < 2^53, f 5^32 < 2^128. */
#define P27 ((u128)7450580596923828125ull)
static const u128 POW5[33] = {1u,
                              5u,
                              25u,
                              125u,
                              625u,
                              3125u,
                              15625u,
                              78125u,
                              390625u,
                              1953125u,
                              9765625u,
                              48828125u,
                              244140625u,
                              1220703125u,
                              6103515625ull,
                              30517578125ull,
                              152587890625ull,
                              762939453125ull,
                              3814697265625ull,
                              19073486328125ull,
                              95367431640625ull,
                              476837158203125ull,
                              2384185791015625ull,
                              11920928955078125ull,
                              59604644775390625ull,
                              298023223876953125ull,
                              1490116119384765625ull,
                              7450580596923828125ull,
                              P27 * 5u,
                              P27 * 25u,
                              P27 * 125u,
                              P27 * 625u,
                              P27 * 3125u};
#undef P27

/*
 * v 10^s for v = f 2^e: its integer part in *whole and, returned, rounded
 * to an integer with ties to even (printf's rounding). 0 if the product
 * does not fit the arithmetic here.
 */
static uint64_t scaled(uint64_t f, int e, int s, uint64_t *whole) {
  if (s < 0 || s > 32) return 0;
  u128 p = (u128)f * POW5[s]; /* < 2^128 */
  /* v 10^s = p 2^t, an integer of 15 or 16 digits: with 2^52 <= f and
     v < 1e15 < 2^50, t lies in [-80, -3]; outside it, not this path. */
  int t = e + s;
  if (t >= 0 || t < -126) return 0;
  int r = -t;
  u128 n = p >> r, rem = p - (n << r), half = (u128)1 << (r - 1);
  *whole = (uint64_t)n;
  if (rem > half || (rem == half && (n & 1))) n++;
  return (uint64_t)n;
}
#else
/* Without 128-bit integers every value goes to snprintf. */
static uint64_t scaled(uint64_t f, int e, int s, uint64_t *whole) {
  (void)f, (void)e, (void)s, (void)whole;
  return 0;
}
#endif

int fdc_format_g15(double v, char *out) {
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  int negative = (int)(bits >> 63), biased = (int)((bits >> 52) & 0x7ff);
  uint64_t mantissa = bits & ((1ull << 52) - 1);
  if (biased == 0x7ff) return snprintf(out, FDC_G15_MAX, "%.15g", v);
  if (biased == 0 && mantissa == 0)
    return (int)strlen(strcpy(out, negative ? "-0" : "0"));
  uint64_t f = biased ? mantissa | (1ull << 52) : mantissa;
  int e = (biased ? biased : 1) - 1075;

  /* The decimal exponent k of v's first digit, from the integer part of
     v 10^(14 - k): it has 15 digits. The estimate from log10 is at most one
     off either way. */
  int k = (int)floor(log10(fabs(v)));
  uint64_t N = 0, whole = 0;
  for (int tries = 0;; tries++) {
    N = scaled(f, e, DIGITS - 1 - k, &whole);
    /* One correction is all log10's estimate ever needs; the bound only
       makes the loop end whatever happens. */
    if (N == 0 || tries == 3) return snprintf(out, FDC_G15_MAX, "%.15g", v);
    if (whole >= TEN15)
      k++;
    else if (whole < TEN14)
      k--;
    else
      break;
  }
  /* Rounded up to 10^15 (9.999999999999995 and the like): one digit more
     in front, as printf's exponent is that of the rounded value. */
  if (N == TEN15) {
    N = TEN14;
    k++;
  }

  char digits[DIGITS];
  for (int i = DIGITS - 1; i >= 0; i--, N /= 10)
    digits[i] = (char)('0' + N % 10);
  int ndigits = DIGITS;
  while (ndigits > 1 && digits[ndigits - 1] == '0')
    ndigits--;

  char *c = out;
  if (negative) *c++ = '-';
  if (k < -4 || k >= DIGITS) {
    *c++ = digits[0];
    if (ndigits > 1) {
      *c++ = '.';
      memcpy(c, digits + 1, (size_t)ndigits - 1);
      c += ndigits - 1;
    }
    *c++ = 'e';
    *c++ = k < 0 ? '-' : '+';
    int x = k < 0 ? -k : k; /* at most 18 here */
    *c++ = (char)('0' + x / 10);
    *c++ = (char)('0' + x % 10);
  } else if (k >= 0) {
    int before = k + 1; /* digits before the point */
    for (int i = 0; i < before; i++)
      *c++ = i < ndigits ? digits[i] : '0';
    if (ndigits > before) {
      *c++ = '.';
      memcpy(c, digits + before, (size_t)(ndigits - before));
      c += ndigits - before;
    }
  } else {
    *c++ = '0';
    *c++ = '.';
    for (int i = 0; i < -k - 1; i++)
      *c++ = '0';
    memcpy(c, digits, (size_t)ndigits);
    c += ndigits;
  }
  *c = '\0';
  return (int)(c - out);
}
