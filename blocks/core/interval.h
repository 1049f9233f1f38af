/*
 * interval.h: which interval of a table's breakpoints holds a value, by
 * bisection; the one search of Lookup1D (its breakpoints) and FromFile
 * (the time column of its rows).
 */
#ifndef FDC_BLOCKS_INTERVAL_H
#define FDC_BLOCKS_INTERVAL_H

#include <stddef.h>

/*
 * The breakpoints are x[0], x[stride], ..., x[(n - 1) stride], n >= 2,
 * strictly increasing. Returns the i with x[i] <= u < x[i + 1] (in
 * breakpoints, not in doubles), the end intervals extended outward: 0 for
 * u below the first breakpoint (or NaN), n - 2 from the last one up.
 */
static inline int interval_find(const double *x, size_t stride, int n, double u) {
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = lo + (hi - lo) / 2;
    if (x[(size_t)mid * stride] <= u)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

#endif
