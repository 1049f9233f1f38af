/*
 * value.c: parameter text to numbers, with shape checks.
 */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include "value.h"

#include "number.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int is_separator(char c) { return isspace((unsigned char)c) || c == ','; }

int fdc_value_parse(const char *text, fdc_param_kind kind, fdc_value *out, char *err,
                    size_t errlen) {
  memset(out, 0, sizeof *out);
  if (!text) text = "";
  if (kind != FDC_NUMBER) {
    out->text = strdup(text);
    out->rows = out->cols = out->count = 1;
    if (out->text) return 0;
    snprintf(err, errlen, "out of memory");
    return -1;
  }

  /* First pass: count numbers and rows, and check that rows agree. */
  size_t capacity = 16, count = 0;
  double *values = malloc(capacity * sizeof *values);
  int rows = 0, cols = -1, in_row = 0;
  const char *s = text;
  if (!values) {
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  for (;;) {
    /* A comma separates two numbers: one with no number on a side ("1,,2",
       "1,;2", ",1") is an empty field, an error rather than nothing. */
    int commas = 0;
    while (*s && is_separator(*s))
      commas += *s++ == ',';
    if (commas > 1 || (commas == 1 && (in_row == 0 || *s == ';' || *s == '\0'))) {
      snprintf(err, errlen, "an empty field between commas (row %d, after value %d)",
               rows + 1, in_row);
      free(values);
      return -1;
    }
    if (*s == ';' || *s == '\0') {
      if (in_row > 0) {
        if (cols >= 0 && in_row != cols) {
          snprintf(err, errlen, "row %d has %d values but row 1 has %d", rows + 1, in_row,
                   cols);
          free(values);
          return -1;
        }
        cols = in_row;
        rows++;
        in_row = 0;
      } else if (*s == ';') {
        /* An empty row between two ';' is an error; one trailing ';' is not. */
        const char *t = s + 1;
        while (*t && is_separator(*t))
          t++;
        if (*t != '\0' || rows == 0) {
          snprintf(err, errlen, "empty row %d", rows + 1);
          free(values);
          return -1;
        }
      }
      if (*s == '\0') break;
      s++;
      continue;
    }
    const char *end;
    double d = 0;
    fdc_number_status st = fdc_number_scan(s, &end, &d);
    if (st == FDC_NUMBER_OK && *end && !is_separator(*end) && *end != ';')
      st = FDC_NUMBER_SYNTAX;
    if (st != FDC_NUMBER_OK) {
      const char *stop = s;
      while (*stop && !is_separator(*stop) && *stop != ';')
        stop++;
      fdc_number_explain(st, s, (size_t)(stop - s), err, errlen);
      free(values);
      return -1;
    }
    if (count >= FDC_MAX_VALUE_COUNT) {
      snprintf(err, errlen, "more than %d numbers", FDC_MAX_VALUE_COUNT);
      free(values);
      return -1;
    }
    if (count == capacity) {
      capacity *= 2;
      double *grown = realloc(values, capacity * sizeof *values);
      if (!grown) {
        free(values);
        snprintf(err, errlen, "out of memory");
        return -1;
      }
      values = grown;
    }
    values[count++] = d;
    in_row++;
    s = end;
  }
  if (count == 0) {
    snprintf(err, errlen, "no value given");
    free(values);
    return -1;
  }
  char *copy = strdup(text);
  if (!copy) {
    free(values);
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  out->rows = rows;
  out->cols = cols;
  out->count = (int)count;
  out->v = values;
  out->text = copy;
  return 0;
}

int fdc_value_copy(const fdc_value *v, fdc_value *out) {
  *out = *v;
  out->v = NULL;
  out->text = v->text ? strdup(v->text) : NULL;
  double *d = v->v ? malloc((size_t)v->count * sizeof *d) : NULL;
  if ((v->text && !out->text) || (v->v && !d)) {
    free(d);
    fdc_value_free(out);
    return -1;
  }
  if (d) memcpy(d, v->v, (size_t)v->count * sizeof *d);
  out->v = d;
  return 0;
}

void fdc_value_free(fdc_value *v) {
  free((void *)v->v);
  free((void *)v->text);
  memset(v, 0, sizeof *v);
}

void fdc_shape_text(int rows, int cols, char *buf, size_t len) {
  char r[16], c[16];
  if (rows == FDC_ANY_SIZE)
    snprintf(r, sizeof r, "n");
  else
    snprintf(r, sizeof r, "%d", rows);
  if (cols == FDC_ANY_SIZE)
    snprintf(c, sizeof c, "m");
  else
    snprintf(c, sizeof c, "%d", cols);
  snprintf(buf, len, "%sx%s", r, c);
}

int fdc_value_check_shape(const fdc_param_spec *spec, const fdc_value *v, char *err,
                          size_t errlen) {
  if (spec->kind != FDC_NUMBER) return 0;
  int rows = v->rows, cols = v->cols;
  /* A fixed-length vector spec accepts a row or a column. */
  if (spec->rows == 1 && spec->cols != FDC_ANY_SIZE && cols == 1 && rows == spec->cols)
    return 0;
  if (spec->rows == 1 && spec->cols == FDC_ANY_SIZE && cols == 1) return 0;
  if ((spec->rows == FDC_ANY_SIZE || spec->rows == rows) &&
      (spec->cols == FDC_ANY_SIZE || spec->cols == cols))
    return 0;
  char want[32];
  fdc_shape_text(spec->rows, spec->cols, want, sizeof want);
  if (spec->rows == 1 && spec->cols == 1)
    snprintf(err, errlen, "parameter '%s' must be a scalar, got %dx%d", spec->name, rows,
             cols);
  else if (spec->rows == 1 && spec->cols != FDC_ANY_SIZE)
    snprintf(err, errlen, "parameter '%s' must be a vector of %d values, got %dx%d",
             spec->name, spec->cols, rows, cols);
  else if (spec->rows == 1)
    snprintf(err, errlen, "parameter '%s' must be a vector, got %dx%d", spec->name, rows,
             cols);
  else
    snprintf(err, errlen, "parameter '%s' must be %s, got %dx%d", spec->name, want, rows,
             cols);
  return -1;
}
