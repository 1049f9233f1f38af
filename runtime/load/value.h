/*
 * value.h: parsing parameter text into fdc_value.
 *
 * Numbers are separated by white space or commas; rows of a matrix by ';'.
 * "1 2 3" is a 1x3 row, "1; 2; 3" a 3x1 column, "1 2; 3 4" a 2x2 matrix.
 * Every number must be finite: NaN and infinities are refused.
 */
#ifndef FDC_VALUE_H
#define FDC_VALUE_H

#include <stddef.h>

#include "fdc/block.h"

/* Most numbers one parameter may hold (a guard against absurd input). */
#define FDC_MAX_VALUE_COUNT 1000000

/*
 * Parses text as kind. On success *out owns fresh storage (free with
 * fdc_value_free) and 0 is returned; on failure a message goes to err.
 */
int fdc_value_parse(const char *text, fdc_param_kind kind, fdc_value *out, char *err,
                    size_t errlen);

/* A deep copy of v. */
int fdc_value_copy(const fdc_value *v, fdc_value *out);

void fdc_value_free(fdc_value *v);

/* 0 if v fits spec's shape, else -1 with a message. */
int fdc_value_check_shape(const fdc_param_spec *spec, const fdc_value *v, char *err,
                          size_t errlen);

/* "1x10", "6x19", "any x 3" ... for messages. */
void fdc_shape_text(int rows, int cols, char *buf, size_t len);

#endif
