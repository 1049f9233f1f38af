/* diag.c: located one-line diagnostics, and the status table. */
#include "diag.h"

#include <stdarg.h>
#include <string.h>

#include "fdc/status.h"

void fdc_diag_init(fdc_diag *d, FILE *stream) {
  memset(d, 0, sizeof *d);
  d->stream = stream;
}

static void emit(fdc_diag *d, const char *kind, const char *file, long line,
                 const char *fmt, va_list ap) {
  char msg[900];
  vsnprintf(msg, sizeof msg, fmt, ap);
  /* One line per diagnostic: newlines in user text would break that, and
     control characters quoted from a file (a CSV cell holding an escape
     sequence, say) must not reach the terminal. */
  for (char *c = msg; *c; c++)
    if (*c == '\n' || *c == '\r' || *c == '\t')
      *c = ' ';
    else if ((unsigned char)*c < 0x20 || *c == 0x7f)
      *c = '?';
  if (file && line > 0)
    snprintf(d->last, sizeof d->last, "%s:%ld: %s: %s", file, line, kind, msg);
  else if (file)
    snprintf(d->last, sizeof d->last, "%s: %s: %s", file, kind, msg);
  else
    snprintf(d->last, sizeof d->last, "fdcrun: %s: %s", kind, msg);
  if (d->stream && d->errors <= FDC_DIAG_SHOWN) fprintf(d->stream, "%s\n", d->last);
}

void fdc_error_at(fdc_diag *d, const char *file, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  d->errors++;
  emit(d, "error", file, line, fmt, ap);
  va_end(ap);
  if (d->errors == 1) memcpy(d->first, d->last, sizeof d->first);
  if (d->errors == FDC_DIAG_SHOWN + 1 && d->stream)
    fprintf(d->stream, "fdcrun: too many errors; the rest are not shown\n");
}

void fdc_note_at(fdc_diag *d, const char *file, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  char keep[1024];
  memcpy(keep, d->last, sizeof keep);
  emit(d, "note", file, line, fmt, ap);
  memcpy(d->last, keep, sizeof keep);
  va_end(ap);
}

const char *fdc_status_text(int status) {
  switch (status) {
  case FDC_OK:
    return "success";
  case FDC_ERR_USAGE:
    return "bad command line";
  case FDC_ERR_DIAGRAM:
    return "invalid diagram";
  case FDC_ERR_SOLVER:
    return "simulation failed";
  case FDC_ERR_IO:
    return "input/output error";
  case FDC_ERR_NO_TRIM:
    return "no steady state found";
  case FDC_ERR_INTERRUPT:
    return "interrupted";
  case FDC_ERR_MEMORY:
    return "out of memory";
  default:
    return "unknown status";
  }
}
