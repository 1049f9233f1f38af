/*
 * registry.c: lookup in the generated table of block types, and the help
 * text that `fdcrun help TYPE` prints.
 */
#include "fdc/registry.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "registry_table.h"
#include "suggest.h"
#include "value.h"

/* The table's entry for name (binary search: the generator sorts by name),
   or NULL. */
static const fdc_registry_entry *find_entry(const char *name) {
  int lo = 0, hi = fdc_registry_count - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    int c = strcmp(name, fdc_registry_table[mid].type->name);
    if (c == 0) return &fdc_registry_table[mid];
    if (c < 0)
      hi = mid - 1;
    else
      lo = mid + 1;
  }
  return NULL;
}

const fdc_block_type *fdc_find_block_type(const char *name) {
  const fdc_registry_entry *e = find_entry(name);
  return e ? e->type : NULL;
}

/* The table pairs each type with its help text, so the list of types alone
   is made once, on the first call, as large as the table. NULL (and a
   count of 0) only when that allocation fails. */
static const fdc_block_type **type_list;

static void make_type_list(void) {
  const fdc_block_type **l = malloc(((size_t)fdc_registry_count + 1) * sizeof *l);
  if (!l) return;
  for (int i = 0; i < fdc_registry_count; i++)
    l[i] = fdc_registry_table[i].type;
  type_list = l;
}

const fdc_block_type *const *fdc_block_types(int *count) {
  /* Once, whichever thread asks first (the builder asks, in batch workers too). */
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  pthread_once(&once, make_type_list);
  *count = type_list ? fdc_registry_count : 0;
  return type_list;
}

static const char *type_name_at(int i, const void *ctx) {
  (void)ctx;
  return fdc_registry_table[i].type->name;
}

const char *fdc_nearest_block_type(const char *name) {
  return fdc_nearest_name(name, fdc_registry_count, type_name_at, NULL);
}

static const char *help_of(const fdc_block_type *type) {
  const fdc_registry_entry *e = find_entry(type->name);
  return e && e->type == type ? e->help : "";
}

static void print_width(FILE *f, int w) {
  if (w == FDC_WIDTH_ANY)
    fprintf(f, "any");
  else if (FDC_IS_SAME_AS_INPUT(w))
    fprintf(f, "as input %d", FDC_SAME_AS_INPUT_INDEX(w) + 1);
  else if (w <= 0)
    fprintf(f, "set by parameters");
  else
    fprintf(f, "%d", w);
}

static void print_ports(FILE *f, const char *title, const fdc_port_spec *ports, int n,
                        int variadic, int inputs) {
  fprintf(f, "%s:\n", title);
  if (n == 0) fprintf(f, "  (none)\n");
  for (int i = 0; i < n; i++) {
    const fdc_port_spec *p = &ports[i];
    fprintf(f, "  %s%s  width ", p->name, variadic ? "1..N" : "");
    print_width(f, p->width);
    if (inputs)
      fprintf(f, "%s", p->direct ? ", direct feedthrough" : ", no direct feedthrough");
    fprintf(f, "\n");
    if (p->elements) fprintf(f, "      elements: %s\n", p->elements);
    if (p->doc) fprintf(f, "      %s\n", p->doc);
  }
}

void fdc_print_block_help(const fdc_block_type *type, void *stdio_file) {
  FILE *f = stdio_file;
  fprintf(f, "%s\n\n", help_of(type));
  print_ports(f, "Inputs", type->inputs, type->ninputs,
              (type->flags & FDC_VARIADIC_INPUTS) != 0, 1);
  print_ports(f, "Outputs", type->outputs, type->noutputs,
              (type->flags & FDC_VARIADIC_OUTPUTS) != 0, 0);
  fprintf(f, "Parameters:\n");
  if (type->nparams == 0) fprintf(f, "  (none)\n");
  for (int i = 0; i < type->nparams; i++) {
    const fdc_param_spec *p = &type->params[i];
    char shape[32];
    if (p->kind != FDC_NUMBER)
      snprintf(shape, sizeof shape, "%s", p->kind == FDC_FILE ? "file" : "text");
    else if (p->rows == 1 && p->cols == 1)
      snprintf(shape, sizeof shape, "scalar");
    else if (p->rows == 1 && p->cols == FDC_ANY_SIZE)
      snprintf(shape, sizeof shape, "vector");
    else if (p->rows == 1)
      snprintf(shape, sizeof shape, "vector of %d", p->cols);
    else
      fdc_shape_text(p->rows, p->cols, shape, sizeof shape);
    fprintf(f, "  %s  %s", p->name, shape);
    if (p->unit && *p->unit) fprintf(f, " [%s]", p->unit);
    if (p->default_value)
      fprintf(f, ", default %s", p->default_value);
    else
      fprintf(f, ", required");
    fprintf(f, "\n");
    if (p->doc) fprintf(f, "      %s\n", p->doc);
  }
  fprintf(f, "States: ");
  if (type->nstates > 0)
    fprintf(f, "%d\n", type->nstates);
  else if (type->derivative)
    fprintf(f, "set by parameters\n");
  else
    fprintf(f, "none\n");
}
