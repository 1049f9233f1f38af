/* seed.c: parsing the experiment's random seed. */
#include "seed.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>

int fdc_seed_parse(const char *text, unsigned long long *out) {
  /* strtoull takes a sign and wraps "-1" to 2^64 - 1: digits only. */
  if (!text || !isdigit((unsigned char)text[0])) return -1;
  for (const char *c = text; *c; c++)
    if (!isdigit((unsigned char)*c)) return -1;
  errno = 0;
  unsigned long long v = strtoull(text, NULL, 10);
  if (errno == ERANGE) return -1;
  *out = v;
  return 0;
}
