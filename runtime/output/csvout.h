/*
 * csvout.h: the CSV sink: a header row (`time`, then one column per
 * logged signal element, e.g. `ac.x.V`, `y[3]`), then one row per output
 * time. Every write is checked. Rows are gathered whole and written
 * together, at least every 0.1 s of wall time and at the end, so that the
 * file holds complete rows only whatever ends a run, a reader following
 * it sees rows as they come, and a long run does not make a system call
 * per row.
 */
#ifndef FDC_CSVOUT_H
#define FDC_CSVOUT_H

#include <stdio.h>

#include "model.h"

typedef struct fdc_csv {
  FILE *out;
  int err;            /* errno of the first failed write; 0 while all is well */
  long rows;          /* rows written and flushed whole */
  long long complete; /* file offset after the last whole row; -1 if not a file */
  char *pending;      /* whole rows not yet written */
  size_t npending, cap;
  size_t row_max; /* the most one row can take (fdc_csv_begin) */
  long pending_rows;
  double last_write; /* monotonic clock, s */
} fdc_csv;

void fdc_csv_init(fdc_csv *c, FILE *out);
int fdc_csv_begin(void *ctx, const fdc_model *m);
int fdc_csv_row(void *ctx, const fdc_model *m, double t);
/* Writes what is pending, flushes and frees; nonzero if any write failed. */
int fdc_csv_finish(fdc_csv *c);

#endif
