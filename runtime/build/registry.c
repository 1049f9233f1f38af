/*
 * registry.c: lookup in the generated table of built-in block types and
 * in the types a program registered, and the help text that `fdcrun help
 * TYPE` prints.
 */
#include "fdc/registry.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "registry_table.h"
#include "suggest.h"
#include "value.h"

/* The registered types, in the order registered. */
static const fdc_block_type **registered;
static int nregistered;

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
  if (e) return e->type;
  for (int i = 0; i < nregistered; i++)
    if (strcmp(registered[i]->name, name) == 0) return registered[i];
  return NULL;
}

static int by_name(const void *a, const void *b) {
  const fdc_block_type *const *x = a, *const *y = b;
  return strcmp((*x)->name, (*y)->name);
}

/* The table pairs each type with its help text, so the list of types alone
   is made on the first call after a change, as large as the table and the
   registrations. NULL (and a count of 0) only when that allocation fails. */
static const fdc_block_type **list;
static int list_count = -1;

/* Threads building models at once (batch workers, API users) may ask
   together: the list is made under a lock. */
static pthread_mutex_t list_lock = PTHREAD_MUTEX_INITIALIZER;

const fdc_block_type *const *fdc_block_types(int *count) {
  pthread_mutex_lock(&list_lock);
  int n = fdc_registry_count + nregistered;
  if (list_count != n) {
    const fdc_block_type **l = malloc(((size_t)n + 1) * sizeof *l);
    if (!l) {
      pthread_mutex_unlock(&list_lock);
      *count = 0;
      return NULL;
    }
    for (int i = 0; i < fdc_registry_count; i++)
      l[i] = fdc_registry_table[i].type;
    for (int i = 0; i < nregistered; i++)
      l[fdc_registry_count + i] = registered[i];
    qsort(l, (size_t)n, sizeof *l, by_name);
    free(list);
    list = l;
    list_count = n;
  }
  const fdc_block_type *const *result = list;
  pthread_mutex_unlock(&list_lock);
  *count = n;
  return result;
}

int fdc_register_block_type(const fdc_block_type *type, char *err, size_t errlen) {
  char why[300];
  if (!type || fdc_check_block_type(type, why, sizeof why) != 0) {
    snprintf(err, errlen, "block type '%s' refused: %s",
             type && type->name ? type->name : "?", type ? why : "no type given");
    return -1;
  }
  if (fdc_find_block_type(type->name)) {
    snprintf(err, errlen, "block type '%s' refused: the name is taken by %s type",
             type->name, find_entry(type->name) ? "a built-in" : "an earlier registered");
    return -1;
  }
  const fdc_block_type **r = realloc(registered, ((size_t)nregistered + 1) * sizeof *r);
  if (!r) {
    snprintf(err, errlen, "block type '%s' refused: out of memory", type->name);
    return -1;
  }
  registered = r;
  registered[nregistered++] = type;
  return 0;
}

static const char *type_name_at(int i, const void *ctx) {
  (void)ctx;
  return i < fdc_registry_count ? fdc_registry_table[i].type->name
                                : registered[i - fdc_registry_count]->name;
}

const char *fdc_nearest_block_type(const char *name) {
  return fdc_nearest_name(name, fdc_registry_count + nregistered, type_name_at, NULL);
}

/* A type's help: its own text, else its built-in file's comment. */
const char *fdc_block_type_help(const fdc_block_type *type) {
  if (type->help) return type->help;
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
  fprintf(f, "%s\n\n", fdc_block_type_help(type));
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
    else if (p->rows == FDC_ANY_SIZE && p->cols == FDC_ANY_SIZE)
      snprintf(shape, sizeof shape, "scalar, vector or matrix");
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
  if (type->ndiscrete > 0)
    fprintf(f, "Sampled: %d sampled states, updated at each sample hit\n",
            type->ndiscrete);
  else if (type->update)
    fprintf(f, "Sampled: at each sample hit (sampled states set by parameters)\n");
}
