/* signals_list.c: the catalogue of loggable signals (see signals_list.h). */
#define _POSIX_C_SOURCE 200809L
#include "signals_list.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "build.h"
#include "cli.h"
#include "fdc/status.h"

enum { MAX_UNITS = 64 };

static void trim_copy(char *dst, size_t len, const char *s, size_t n) {
  while (n && isspace((unsigned char)*s))
    s++, n--;
  while (n && isspace((unsigned char)s[n - 1]))
    n--;
  snprintf(dst, len, "%.*s", (int)n, s);
}

int fdc_port_units(const char *doc, int width, char (*units)[32]) {
  if (!doc || width <= 0) return 0;
  const char *open = strrchr(doc, '['), *close = open ? strchr(open, ']') : NULL;
  if (!close) return 0;
  char list[MAX_UNITS][32];
  int n = 0;
  const char *p = open + 1;
  while (p < close && n < MAX_UNITS) {
    /* Entries are separated by commas outside parentheses ("kg/(m s)"). */
    const char *q = p;
    int depth = 0;
    while (q < close && (depth > 0 || *q != ',')) {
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
    for (int k = 0; k < repeat && n < MAX_UNITS; k++)
      snprintf(list[n++], sizeof list[0], "%.31s", entry);
    p = q + 1;
  }
  if (n != 1 && n != width) return 0;
  for (int i = 0; i < width; i++)
    memcpy(units[i], list[n == 1 ? 0 : i], 32);
  return 1;
}

static int is_element(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

/* The doc of the subsystem port that name ("a.b.port") is, walking the subsystem
   definitions from the top; NULL if it is not a subsystem port. */
static char *subsystem_port_doc(const fdc_loader *l, const char *name) {
  const xmlNode *scope = l->top;
  const char *p = name;
  for (;;) {
    size_t k = strcspn(p, ".");
    char part[256];
    snprintf(part, sizeof part, "%.*s", (int)k, p);
    if (!p[k]) {
      /* The last part is the port of the scope reached. */
      if (scope == l->top) return NULL;
      for (xmlNode *c = scope->children; c; c = c->next) {
        if (!is_element(c, "outport") && !is_element(c, "inport")) continue;
        char *pn = fdc_attr(c, "name");
        int same = pn && strcmp(pn, part) == 0;
        xmlFree(pn);
        if (same) return fdc_attr(c, "doc");
      }
      return NULL;
    }
    const xmlNode *next = NULL;
    for (xmlNode *c = scope->children; c && !next; c = c->next) {
      if (!is_element(c, "block")) continue;
      char *bn = fdc_attr(c, "name");
      if (bn && strcmp(bn, part) == 0) {
        char *type = fdc_attr(c, "type");
        next = type ? fdc_loader_find_def(l, type) : NULL;
        xmlFree(type);
      }
      xmlFree(bn);
    }
    if (!next) return NULL;
    scope = next;
    p += k + 1;
  }
}

static int units_for(const fdc_loader *l, const fdc_model *m, int si, char (*units)[32]) {
  const fdc_signal *s = &m->signals[si];
  /* The signal's own name, then its other names, then its block's port. */
  char *doc = subsystem_port_doc(l, s->name);
  int found = fdc_port_units(doc, s->width, units);
  xmlFree(doc);
  for (int a = 0; !found && a < m->naliases; a++) {
    if (m->aliases[a].signal != si) continue;
    doc = subsystem_port_doc(l, m->aliases[a].name);
    found = fdc_port_units(doc, s->width, units);
    xmlFree(doc);
  }
  const fdc_block_type *t = m->blocks[s->block].b.type;
  if (!found && s->port < t->noutputs)
    found = fdc_port_units(t->outputs[s->port].doc, s->width, units);
  return found;
}

void fdc_print_signals(const fdc_loader *l, const fdc_model *m, FILE *out) {
  fprintf(out, "%d signals (log one with --log NAME, an element with NAME.ELEMENT):\n",
          m->nsignals);
  char(*units)[32] = malloc(sizeof *units * (FDC_MAX_WIDTH + 1));
  for (int i = 0; i < m->nsignals; i++) {
    const fdc_signal *s = &m->signals[i];
    const fdc_model_block *mb = &m->blocks[s->block];
    fprintf(out, "\n%s  width %d  from %s (%s)\n", s->name, s->width, mb->path,
            mb->b.type->name);
    int shown = 0;
    for (int a = 0; a < m->naliases; a++)
      if (m->aliases[a].signal == i && strcmp(m->aliases[a].name, s->name) != 0)
        fprintf(out, "%s%s", shown++ ? ", " : "  also: ", m->aliases[a].name);
    if (shown) fputc('\n', out);
    int have_units = units && units_for(l, m, i, units);
    int named = 0;
    for (int k = 0; k < s->width; k++)
      named |= s->elements && s->elements[k] != NULL;
    if (!named && !have_units) continue;
    fprintf(out, "  elements:");
    for (int k = 0; k < s->width; k++) {
      const char *el = s->elements && s->elements[k] ? s->elements[k] : NULL;
      if (el)
        fprintf(out, " %s", el);
      else
        fprintf(out, " [%d]", k + 1);
      if (have_units && units[k][0]) fprintf(out, " (%s)", units[k]);
      if (k + 1 < s->width) fputc(',', out);
    }
    fputc('\n', out);
  }
  free(units);
}

static const char signals_help[] =
    "usage: fdcrun signals DIAGRAM.xml [-I DIR] [--set PATH.PARAM=VALUE]\n"
    "\n"
    "Lists every signal the diagram can log: its name (and the other names it\n"
    "has through subsystem ports), width, element names with their units where\n"
    "the ports declare them, and the block that drives it.\n";

int fdc_cmd_signals(int argc, char **argv) {
  fdc_cli cli;
  int rc = fdc_cli_parse(&cli, argc, argv);
  if (rc != 0) {
    if (rc > 0) fputs(signals_help, stdout);
    fdc_cli_free(&cli);
    return rc > 0 ? FDC_OK : FDC_ERR_USAGE;
  }
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_loader l;
  int status = FDC_ERR_DIAGRAM;
  if (fdc_loader_load(&l, cli.diagram, cli.lib_dirs, cli.nlib_dirs, &diag) == 0) {
    fdc_build_options bo = {.overrides = cli.sets, .noverrides = cli.nsets};
    fdc_netlist nl;
    memset(&nl, 0, sizeof nl);
    fdc_model *m = NULL;
    if (fdc_netlist_from_xml(&nl, &l, cli.sets, cli.nsets, &diag) == 0)
      m = fdc_build(&nl, &bo, &diag);
    fdc_netlist_free(&nl);
    if (m) {
      fdc_print_signals(&l, m, stdout);
      status = fflush(stdout) == 0 ? FDC_OK : FDC_ERR_IO;
      fdc_model_free(m);
    }
  }
  fdc_loader_free(&l);
  fdc_cli_free(&cli);
  return status;
}
