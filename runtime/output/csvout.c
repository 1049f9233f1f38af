/* csvout.c: logged signals as CSV (see csvout.h). */
#define _POSIX_C_SOURCE 200809L /* ftello, clock_gettime */
#include "csvout.h"

#include "numfmt.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Rows are written when this much is pending, or this long after the last
   write. */
enum { PENDING_BYTES = 1 << 17 };
static const double WRITE_INTERVAL = 0.1; /* s */
/* The most a column takes: a comma and %.15g of any double, with its NUL
   (overwritten by the next column). */
enum { COLUMN_BYTES = 1 + FDC_G15_MAX };

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void fdc_csv_init(fdc_csv *c, FILE *out) {
  memset(c, 0, sizeof *c);
  c->out = out;
  c->complete = -1;
  c->last_write = now_s();
}

static void fail(fdc_csv *c) {
  if (!c->err) c->err = errno ? errno : EIO;
}

int fdc_csv_begin(void *ctx, const fdc_model *m) {
  fdc_csv *c = ctx;
  char name[400];
  /* Room for the widest row (time and the columns, a newline and a NUL),
     and for rows to gather in. */
  long columns = 1;
  for (int i = 0; i < m->nlog; i++)
    columns += m->log[i].element < 0 ? m->signals[m->log[i].signal].width : 1;
  c->row_max = (size_t)columns * COLUMN_BYTES + 2;
  c->cap = c->row_max > PENDING_BYTES ? c->row_max : PENDING_BYTES;
  c->pending = malloc(c->cap);
  if (!c->pending) {
    errno = ENOMEM;
    fail(c);
    return c->err != 0;
  }
  if (fputs("time", c->out) < 0) fail(c);
  for (int i = 0; i < m->nlog; i++) {
    const fdc_signal *s = &m->signals[m->log[i].signal];
    int first = m->log[i].element < 0 ? 0 : m->log[i].element;
    int last = m->log[i].element < 0 ? s->width : m->log[i].element + 1;
    for (int k = first; k < last; k++) {
      fdc_element_name_as(s, m->log[i].name, k, name, sizeof name);
      if (fprintf(c->out, ",%s", name) < 0) fail(c);
    }
  }
  if (fputc('\n', c->out) == EOF) fail(c);
  if (fflush(c->out) != 0) fail(c);
  if (!c->err) c->complete = (long long)ftello(c->out);
  c->last_write = now_s();
  return c->err != 0;
}

/*
 * Writes the pending rows with write(2), past stdio (flushed before), so
 * that what reached the file is known to the byte: if the write stops part
 * way (a full disk), the whole rows in what was written count, and
 * `complete` is the offset after the last of them, where fdcrun cuts the
 * file back.
 */
static void write_pending(fdc_csv *c) {
  size_t n = c->npending, done = 0;
  c->npending = 0;
  c->last_write = now_s();
  if (n == 0 || c->err) {
    c->pending_rows = 0;
    return;
  }
  if (fflush(c->out) != 0) fail(c);
  int fd = fileno(c->out);
  while (!c->err && done < n) {
    ssize_t w = write(fd, c->pending + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = EIO;
      fail(c);
    } else
      done += (size_t)w;
  }
  size_t whole = done;
  long rows = c->pending_rows;
  if (done < n) {
    whole = 0;
    rows = 0;
    for (size_t i = 0; i < done; i++)
      if (c->pending[i] == '\n') whole = i + 1, rows++;
  }
  c->rows += rows;
  if (c->complete >= 0) c->complete += (long long)whole;
  c->pending_rows = 0;
}

int fdc_csv_row(void *ctx, const fdc_model *m, double t) {
  fdc_csv *c = ctx;
  if (c->err) return 1; /* the sink failed before: no more rows */
  /* A row is built whole in the pending buffer (fdc_csv_begin made room
     for the widest), so a failed write never leaves half a row that a
     reader would take as data. */
  if (c->cap - c->npending < c->row_max) write_pending(c);
  char *line = c->pending + c->npending, *p = line;
  p += fdc_format_g15(t, p);
  for (int i = 0; i < m->nlog; i++) {
    const fdc_signal *s = &m->signals[m->log[i].signal];
    int first = m->log[i].element < 0 ? 0 : m->log[i].element;
    int last = m->log[i].element < 0 ? s->width : m->log[i].element + 1;
    for (int k = first; k < last; k++) {
      *p++ = ',';
      p += fdc_format_g15(s->data[k], p);
    }
  }
  *p++ = '\n';
  size_t n = (size_t)(p - line);
  c->npending += n;
  c->pending_rows++;
  if (now_s() - c->last_write >= WRITE_INTERVAL) write_pending(c);
  return c->err != 0;
}

int fdc_csv_finish(fdc_csv *c) {
  write_pending(c);
  free(c->pending);
  c->pending = NULL;
  if (fflush(c->out) != 0) fail(c);
  if (ferror(c->out)) fail(c);
  return c->err != 0;
}
