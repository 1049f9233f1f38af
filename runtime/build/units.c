/* units.c: the units of a model's signals from their declarations (see units.h). */
#define _POSIX_C_SOURCE 200809L
#include "units.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"

enum { MAX_ENTRIES = 64 };

static void trim_copy(char *dst, size_t len, const char *s, size_t n) {
  while (n && isspace((unsigned char)*s))
    s++, n--;
  while (n && isspace((unsigned char)s[n - 1]))
    n--;
  snprintf(dst, len, "%.*s", (int)n, s);
}

/* The units of the list s[0 .. n-1]. */
static int parse_span(const char *s, size_t n, int width, char (*units)[FDC_UNIT_LEN]) {
  if (!s || width <= 0) return 0;
  char list[MAX_ENTRIES][FDC_UNIT_LEN];
  int count = 0;
  const char *p = s, *end = s + n;
  while (p < end && count < MAX_ENTRIES) {
    /* Entries are separated by commas outside parentheses ("kg/(m s)"). */
    const char *q = p;
    int depth = 0;
    while (q < end && (depth > 0 || *q != ',')) {
      depth += *q == '(' ? 1 : *q == ')' ? -1 : 0;
      q++;
    }
    char raw[64], entry[64];
    trim_copy(raw, sizeof raw, p, (size_t)(q - p));
    int repeat = 1;
    char *x = strstr(raw, "(x");
    if (!x || sscanf(x, "(x%d)", &repeat) != 1 || repeat <= 0) {
      repeat = 1;
      x = NULL;
    }
    /* "rad/s (x3)": the unit before the count. */
    trim_copy(entry, sizeof entry, raw, x ? (size_t)(x - raw) : strlen(raw));
    for (int k = 0; k < repeat && count < MAX_ENTRIES; k++)
      snprintf(list[count++], sizeof list[0], "%.31s", entry);
    p = q + 1;
  }
  if (count != 1 && count != width) return 0;
  for (int i = 0; i < width; i++)
    memcpy(units[i], list[count == 1 ? 0 : i], FDC_UNIT_LEN);
  return 1;
}

int fdc_units_parse(const char *list, int width, char (*units)[FDC_UNIT_LEN]) {
  return list ? parse_span(list, strlen(list), width, units) : 0;
}

int fdc_port_units(const char *doc, int width, char (*units)[FDC_UNIT_LEN]) {
  if (!doc) return 0;
  const char *open = strrchr(doc, '['), *close = open ? strchr(open, ']') : NULL;
  if (!close) return 0;
  /* "speed [RPM], pressure [inches Hg]": one unit for all from the last of
     several lists would be wrong for the elements before it. */
  size_t n = (size_t)(close - open - 1);
  if (width > 1 && open != strchr(doc, '[') && !memchr(open + 1, ',', n)) return 0;
  return parse_span(open + 1, n, width, units);
}

static int count_dots(const char *s) {
  int n = 0;
  for (; *s; s++)
    n += *s == '.';
  return n;
}

/* How strongly alias a declares the units of its signal: 2 units=, 1 its
   doc's list, 0 none (ties go to the outermost port). */
static int declares(const fdc_net_alias *a, int width, char (*units)[FDC_UNIT_LEN]) {
  if (a->units && fdc_units_parse(a->units, width, units)) return 2;
  return fdc_port_units(a->doc, width, units) ? 1 : 0;
}

int fdc_model_units(fdc_model *m, const fdc_netlist *nl, fdc_diag *diag) {
  int rc = 0;
  char(*scratch)[FDC_UNIT_LEN] = NULL;
  /* The best declaration of each signal so far: its strength and depth. */
  int *best = calloc((size_t)m->nsignals + 1, sizeof *best);
  int *depth = calloc((size_t)m->nsignals + 1, sizeof *depth);
  if (!best || !depth) goto oom;
  for (int k = 0; k < nl->naliases; k++) {
    const fdc_net_alias *a = &nl->aliases[k];
    int s = m->blocks[a->block].signal0 + a->port;
    fdc_signal *sg = &m->signals[s];
    free(scratch);
    scratch = malloc((size_t)sg->width * sizeof *scratch);
    if (!scratch) goto oom;
    int strength = declares(a, sg->width, scratch);
    if (a->units && strength < 2) {
      fdc_error_at(diag, a->decl.file, a->decl.line,
                   "port '%s': units=\"%s\" does not fit its width %d (give one unit "
                   "for all, or one per element; \"X (xN)\" counts N)",
                   a->name, a->units, sg->width);
      rc = -1;
      continue;
    }
    int d = count_dots(a->name);
    if (strength == 0 || strength < best[s] || (strength == best[s] && d >= depth[s]))
      continue;
    if (!sg->units && !(sg->units = malloc((size_t)sg->width * sizeof *sg->units)))
      goto oom;
    memcpy(sg->units, scratch, (size_t)sg->width * sizeof *scratch);
    best[s] = strength, depth[s] = d;
  }
  /* What no port declares, the block type's output may. */
  for (int s = 0; s < m->nsignals; s++) {
    fdc_signal *sg = &m->signals[s];
    const fdc_block_type *t = m->blocks[sg->block].b.type;
    if (sg->units || sg->port >= t->noutputs || !t->outputs[sg->port].doc) continue;
    free(scratch);
    scratch = malloc((size_t)sg->width * sizeof *scratch);
    if (!scratch) goto oom;
    if (fdc_port_units(t->outputs[sg->port].doc, sg->width, scratch)) {
      sg->units = scratch;
      scratch = NULL;
    }
  }
  free(scratch);
  free(best);
  free(depth);
  return rc;
oom:
  fdc_error_at(diag, nl->path, 0, "out of memory");
  free(scratch);
  free(best);
  free(depth);
  return -1;
}
