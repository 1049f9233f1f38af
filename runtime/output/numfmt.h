/*
 * numfmt.h: doubles as text for the CSV output, exactly as printf's "%.15g"
 * writes them, several times faster. The common range (1e-18 <= |v| <
 * 1e15) is converted exactly in 128-bit integer arithmetic; the rest
 * (zeros aside) goes to snprintf.
 */
#ifndef FDC_NUMFMT_H
#define FDC_NUMFMT_H

#include <stddef.h>

/* The most fdc_format_g15 writes, its terminating NUL included
   ("-1.23456789012345e-308"). */
enum { FDC_G15_MAX = 24 };

/* Writes v as "%.15g" does, NUL-terminated, into out (FDC_G15_MAX bytes);
   returns the length. */
int fdc_format_g15(double v, char *out);

#endif
