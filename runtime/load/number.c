/* number.c: decimal numbers, read strictly (see number.h). */
#include "number.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

fdc_number_status fdc_number_scan(const char *s, const char **end, double *out) {
  *end = s;
  const char *p = s;
  if (*p == '+' || *p == '-') p++;
  if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) return FDC_NUMBER_NOT_DECIMAL;
  if (strncasecmp(p, "inf", 3) == 0 || strncasecmp(p, "nan", 3) == 0)
    return FDC_NUMBER_NOT_FINITE;
  if (!isdigit((unsigned char)p[0]) && !(p[0] == '.' && isdigit((unsigned char)p[1])))
    return FDC_NUMBER_SYNTAX;
  /* With hexadecimal, inf and nan ruled out, strtod reads exactly the
     decimal syntax above. */
  char *stop;
  double v = strtod(s, &stop);
  if (!isfinite(v)) return FDC_NUMBER_OVERFLOW;
  if (v == 0) {
    /* Zero is fine if every digit before the exponent is a zero. */
    for (const char *q = p; q < stop && *q != 'e' && *q != 'E'; q++)
      if (*q >= '1' && *q <= '9') return FDC_NUMBER_UNDERFLOW;
  }
  *out = v;
  *end = stop;
  return FDC_NUMBER_OK;
}

void fdc_number_explain(fdc_number_status st, const char *text, size_t n, char *err,
                        size_t len) {
  int shown = (int)(n > 40 ? 40 : n);
  switch (st) {
  case FDC_NUMBER_NOT_DECIMAL:
    snprintf(err, len, "'%.*s' is not a decimal number (write numbers in decimal)", shown,
             text);
    break;
  case FDC_NUMBER_NOT_FINITE:
    snprintf(err, len, "'%.*s' is not a finite number", shown, text);
    break;
  case FDC_NUMBER_OVERFLOW:
    snprintf(err, len,
             "'%.*s' is not a finite number: it is beyond the largest a double holds "
             "(about 1.8e308)",
             shown, text);
    break;
  case FDC_NUMBER_UNDERFLOW:
    snprintf(err, len,
             "'%.*s' is too small for a double (below about 4.9e-324) and would read as "
             "0; write 0 if 0 is meant",
             shown, text);
    break;
  default:
    snprintf(err, len, "'%.*s' is not a number", shown, text);
    break;
  }
}

int fdc_number_parse(const char *text, double *out, char *err, size_t len) {
  const char *s = text;
  while (isspace((unsigned char)*s))
    s++;
  const char *end;
  fdc_number_status st = fdc_number_scan(s, &end, out);
  const char *rest = end;
  while (isspace((unsigned char)*rest))
    rest++;
  if (st == FDC_NUMBER_OK && *rest == '\0') return 0;
  if (st == FDC_NUMBER_OK) st = FDC_NUMBER_SYNTAX;
  fdc_number_explain(st, text, strlen(text), err, len);
  return -1;
}
