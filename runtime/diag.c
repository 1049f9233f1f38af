/* diag.c: located one-line diagnostics, and the status table. */
#include "diag.h"

#include <stdarg.h>
#include <string.h>

#include "fdc/status.h"

void fdc_diag_init(fdc_diag *d, FILE *stream) {
  memset(d, 0, sizeof *d);
  d->stream = stream;
}

/* Length of the well-formed UTF-8 sequence at s (2..4), or 0. */
static int utf8_length(const unsigned char *s) {
  int n = s[0] >= 0xf0 && s[0] <= 0xf4 ? 4 : s[0] >= 0xe0 ? 3 : s[0] >= 0xc2 ? 2 : 0;
  if (s[0] > 0xf4) return 0;
  for (int i = 1; i < n; i++)
    if ((s[i] & 0xc0) != 0x80) return 0;
  return n;
}

void fdc_diag_sanitize(char *text) {
  /* One line per diagnostic: newlines in user text would break that, and
     control characters quoted from a file (a CSV cell holding an escape
     sequence, say) must not reach the terminal: C0, DEL, and C1 (U+0080 to
     U+009F, which UTF-8 writes as C2 80..C2 9F and an 8-bit terminal reads
     as raw bytes 80..9F, so a byte that is not part of a well-formed UTF-8
     sequence goes too). Each becomes one '?'. */
  unsigned char *in = (unsigned char *)text, *out = in;
  while (*in) {
    if (*in == '\n' || *in == '\r' || *in == '\t') {
      *out++ = ' ';
      in++;
    } else if (*in < 0x20 || *in == 0x7f) {
      *out++ = '?';
      in++;
    } else if (*in < 0x80) {
      *out++ = *in++;
    } else {
      int n = utf8_length(in);
      if (n == 0 || (n == 2 && in[0] == 0xc2 && in[1] < 0xa0)) {
        *out++ = '?';
        in += n ? n : 1;
      } else {
        for (int i = 0; i < n; i++)
          *out++ = *in++;
      }
    }
  }
  *out = 0;
}

/* FNV-1a: identical lines hash alike, so a repeat is recognised. */
static unsigned long hash_line(const char *s) {
  unsigned long h = 2166136261ul;
  for (; *s; s++)
    h = (h ^ (unsigned char)*s) * 16777619ul;
  return h;
}

/* 1 if the line in d->last was reported before (and so is not shown). */
static int seen_before(fdc_diag *d) {
  unsigned long h = hash_line(d->last);
  int kept = d->distinct < FDC_DIAG_REMEMBERED ? d->distinct : FDC_DIAG_REMEMBERED;
  for (int i = 0; i < kept; i++)
    if (d->remembered[i] == h) return 1;
  if (d->distinct < FDC_DIAG_REMEMBERED) d->remembered[d->distinct] = h;
  d->distinct++;
  return 0;
}

static void format_line(fdc_diag *d, const char *kind, const char *file, long line,
                        const char *fmt, va_list ap) {
  char msg[900];
  vsnprintf(msg, sizeof msg, fmt, ap);
  if (file && line > 0)
    snprintf(d->last, sizeof d->last, "%s:%ld: %s: %s", file, line, kind, msg);
  else if (file)
    snprintf(d->last, sizeof d->last, "%s: %s: %s", file, kind, msg);
  else
    snprintf(d->last, sizeof d->last, "fdcrun: %s: %s", kind, msg);
  /* The file name is the user's, but it may have come from an include. */
  fdc_diag_sanitize(d->last);
}

void fdc_error_at(fdc_diag *d, const char *file, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  d->errors++;
  format_line(d, "error", file, line, fmt, ap);
  va_end(ap);
  d->repeating = seen_before(d);
  if (d->stream && !d->repeating && d->distinct <= FDC_DIAG_SHOWN)
    fprintf(d->stream, "%s\n", d->last);
  size_t n = strlen(d->last), oom = strlen(": out of memory");
  if (n >= oom && strcmp(d->last + n - oom, ": out of memory") == 0) d->out_of_memory = 1;
  if (d->errors == 1) {
    memcpy(d->first, d->last, sizeof d->first);
    d->first_is_command_line = file == NULL;
  }
  if (d->distinct == FDC_DIAG_SHOWN + 1 && !d->repeating && d->stream)
    fprintf(d->stream, "fdcrun: too many errors; the rest are not shown\n");
}

void fdc_note_at(fdc_diag *d, const char *file, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  char keep[1024];
  memcpy(keep, d->last, sizeof keep);
  format_line(d, "note", file, line, fmt, ap);
  if (d->stream && !d->repeating && d->distinct <= FDC_DIAG_SHOWN)
    fprintf(d->stream, "%s\n", d->last);
  memcpy(d->last, keep, sizeof keep);
  va_end(ap);
}

void fdc_diag_blame_command_line(fdc_diag *d) {
  if (d->errors == 1) d->first_is_command_line = 1;
}

void fdc_diag_blame_file(fdc_diag *d) {
  if (d->errors == 1) d->first_is_file = 1;
}

int fdc_diag_status(const fdc_diag *d) {
  if (d->out_of_memory) return FDC_ERR_MEMORY;
  if (d->first_is_file) return FDC_ERR_IO;
  return d->first_is_command_line ? FDC_ERR_USAGE : FDC_ERR_DIAGRAM;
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
