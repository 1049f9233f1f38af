/*
 * number.h: the one reader of numbers written by users, in parameters,
 * experiment attributes, operating points and on the command line.
 *
 * Only decimal notation is a number: an optional sign, digits with an
 * optional decimal point (at least one digit), an optional exponent
 * ("-1.5e-3", ".5", "3."). Hexadecimal ("0x1p3"), "inf" and "nan" are
 * refused, and so are numbers a double cannot hold: too large (beyond
 * about 1.8e308) or so small that they would read as 0 ("1e-999").
 */
#ifndef FDC_NUMBER_H
#define FDC_NUMBER_H

#include <stddef.h>

typedef enum fdc_number_status {
  FDC_NUMBER_OK,
  FDC_NUMBER_SYNTAX,      /* not a number at all */
  FDC_NUMBER_NOT_DECIMAL, /* hexadecimal */
  FDC_NUMBER_NOT_FINITE,  /* inf, nan */
  FDC_NUMBER_OVERFLOW,    /* beyond the largest double */
  FDC_NUMBER_UNDERFLOW    /* nonzero, but a double would hold 0 */
} fdc_number_status;

/* Reads the number that starts at s (no leading space). On FDC_NUMBER_OK,
 *out holds it and *end points past it; otherwise *end is s. */
fdc_number_status fdc_number_scan(const char *s, const char **end, double *out);

/* "'TEXT' is not a number" and the like, for the first n bytes of text
   (at most 40 are quoted). */
void fdc_number_explain(fdc_number_status st, const char *text, size_t n, char *err,
                        size_t len);

/* The whole of text (spaces around it allowed) as one number; -1 with a
   message in err otherwise. */
int fdc_number_parse(const char *text, double *out, char *err, size_t len);

#endif
