/*
 * typecheck.c: fdc_check_block_type, the registry's self-test of what a
 * block type promises (see fdc/registry.h). Run on every registration and,
 * by a test, on every built-in type.
 */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fdc/registry.h"
#include "registry_table.h"
#include "value.h"

/* Every flag fdc knows. */
#define KNOWN_FLAGS                                                                      \
  (FDC_VARIADIC_INPUTS | FDC_VARIADIC_OUTPUTS | FDC_STATES_ARE_OUTPUT |                  \
   FDC_OUTPUT_IS_PARAMETER | FDC_OUTPUT_IS_INPUTS | FDC_DERIVATIVE_IS_INPUT |            \
   FDC_MAY_SAMPLE | FDC_MAY_HAVE_STATES)

static int broken(char *msg, size_t len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int broken(char *msg, size_t len, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, len, fmt, ap);
  va_end(ap);
  return -1;
}

/* A name as a diagram writes it: a letter or '_', then letters, digits
   and '_'. */
static int legal_name(const char *s) {
  if (!s || !(isalpha((unsigned char)*s) || *s == '_')) return 0;
  for (; *s; s++)
    if (!(isalnum((unsigned char)*s) || *s == '_')) return 0;
  return 1;
}

static int count_words(const char *s) {
  int n = 0;
  for (;;) {
    while (*s == ' ')
      s++;
    if (!*s) return n;
    n++;
    while (*s && *s != ' ')
      s++;
  }
}

static int check_ports(const fdc_block_type *t, int inputs, char *msg, size_t len) {
  const fdc_port_spec *ports = inputs ? t->inputs : t->outputs;
  int n = inputs ? t->ninputs : t->noutputs;
  const char *side = inputs ? "input" : "output";
  if (n < 0 || n > FDC_MAX_PORTS)
    return broken(msg, len, "%d %ss declared; 0 to %d allowed", n, side, FDC_MAX_PORTS);
  if (n > 0 && !ports) return broken(msg, len, "%d %ss but no %s table", n, side, side);
  for (int i = 0; i < n; i++) {
    const fdc_port_spec *p = &ports[i];
    if (!legal_name(p->name))
      return broken(msg, len, "%s %d: name '%s' is not a legal name", side, i + 1,
                    p->name ? p->name : "(none)");
    for (int j = 0; j < i; j++)
      if (strcmp(ports[j].name, p->name) == 0)
        return broken(msg, len, "%s name '%s' used twice", side, p->name);
    int w = p->width;
    int ok =
        (w >= 0 && w <= FDC_MAX_WIDTH) || (inputs && w == FDC_WIDTH_ANY) ||
        (!inputs && FDC_IS_SAME_AS_INPUT(w) && FDC_SAME_AS_INPUT_INDEX(w) < t->ninputs);
    if (!ok) return broken(msg, len, "%s '%s' has an illegal width %d", side, p->name, w);
    if (p->elements && !(w > 0))
      return broken(msg, len, "%s '%s' names elements but has no fixed width", side,
                    p->name);
    if (p->elements && count_words(p->elements) != w)
      return broken(msg, len, "%s '%s' has width %d but %d element names", side, p->name,
                    w, count_words(p->elements));
    if (!inputs && p->direct)
      return broken(msg, len, "output '%s' declares direct feedthrough (inputs do)",
                    p->name);
  }
  return 0;
}

static int check_params(const fdc_block_type *t, char *msg, size_t len) {
  if (t->nparams < 0) return broken(msg, len, "%d parameters declared", t->nparams);
  if (t->nparams > 0 && !t->params)
    return broken(msg, len, "%d parameters but no parameter table", t->nparams);
  for (int i = 0; i < t->nparams; i++) {
    const fdc_param_spec *p = &t->params[i];
    if (!legal_name(p->name))
      return broken(msg, len, "parameter %d: name '%s' is not a legal name", i + 1,
                    p->name ? p->name : "(none)");
    for (int j = 0; j < i; j++)
      if (strcmp(t->params[j].name, p->name) == 0)
        return broken(msg, len, "parameter name '%s' used twice", p->name);
    if (p->kind != FDC_NUMBER && p->kind != FDC_TEXT && p->kind != FDC_FILE)
      return broken(msg, len, "parameter '%s' has an unknown kind %d", p->name,
                    (int)p->kind);
    if ((p->rows < 1 && p->rows != FDC_ANY_SIZE) ||
        (p->cols < 1 && p->cols != FDC_ANY_SIZE))
      return broken(msg, len, "parameter '%s' has an illegal shape %d x %d", p->name,
                    p->rows, p->cols);
    if (p->default_value) {
      fdc_value v;
      char why[200];
      int bad = fdc_value_parse(p->default_value, p->kind, &v, why, sizeof why) != 0;
      if (!bad) {
        bad = fdc_value_check_shape(p, &v, why, sizeof why) != 0;
        fdc_value_free(&v);
      }
      if (bad)
        return broken(msg, len, "parameter '%s': default '%s': %s", p->name,
                      p->default_value, why);
    }
  }
  return 0;
}

/* The functions a type must have and must not have, and its hints. */
static int check_functions(const fdc_block_type *t, char *msg, size_t len) {
  unsigned f = t->flags;
  if (f & ~(unsigned)KNOWN_FLAGS) return broken(msg, len, "unknown flags 0x%x", f);
  if (!t->output) return broken(msg, len, "no output function");
  if (t->nstates < 0 || t->ndiscrete < 0)
    return broken(msg, len, "negative state count (%d states, %d sampled states)",
                  t->nstates, t->ndiscrete);
  int states = t->nstates > 0 || (f & FDC_MAY_HAVE_STATES);
  if (states && !t->derivative)
    return broken(msg, len, "it may have states but has no derivative function");
  if (!states && t->derivative)
    return broken(msg, len,
                  "a derivative function but no states (nstates 0 and no "
                  "FDC_MAY_HAVE_STATES)");
  int sampled = t->ndiscrete > 0 || (f & FDC_MAY_SAMPLE);
  if (sampled && !t->update)
    return broken(msg, len, "it may be sampled but has no update function");
  if (!sampled && t->update)
    return broken(msg, len,
                  "an update function but no sampled states (ndiscrete 0 and no "
                  "FDC_MAY_SAMPLE)");
  if ((f & FDC_VARIADIC_INPUTS) && t->ninputs != 1)
    return broken(msg, len, "FDC_VARIADIC_INPUTS needs exactly one input pattern");
  if ((f & FDC_VARIADIC_OUTPUTS) && t->noutputs != 1)
    return broken(msg, len, "FDC_VARIADIC_OUTPUTS needs exactly one output pattern");
  if ((f & FDC_STATES_ARE_OUTPUT) && (t->noutputs < 1 || !states))
    return broken(msg, len, "FDC_STATES_ARE_OUTPUT needs an output 0 and states");
  if ((f & FDC_DERIVATIVE_IS_INPUT) && (t->ninputs < 1 || !states))
    return broken(msg, len, "FDC_DERIVATIVE_IS_INPUT needs an input 0 and states");
  if ((f & FDC_OUTPUT_IS_PARAMETER) &&
      (t->noutputs < 1 || t->nparams < 1 || t->params[0].kind != FDC_NUMBER))
    return broken(msg, len,
                  "FDC_OUTPUT_IS_PARAMETER needs an output 0 and a number "
                  "parameter 0");
  if ((f & FDC_OUTPUT_IS_INPUTS) && (t->noutputs < 1 || t->ninputs < 1))
    return broken(msg, len, "FDC_OUTPUT_IS_INPUTS needs an output 0 and inputs");
  return 0;
}

int fdc_check_block_type(const fdc_block_type *t, char *msg, size_t len) {
  if (!legal_name(t->name))
    return broken(msg, len, "type name '%s' is not a legal name", t->name ? t->name : "");
  if (!t->summary || !*t->summary) return broken(msg, len, "no summary");
  const char *help = fdc_block_type_help(t);
  if (!help || !*help) return broken(msg, len, "no help text");
  if (check_ports(t, 1, msg, len) != 0 || check_ports(t, 0, msg, len) != 0) return -1;
  if (check_params(t, msg, len) != 0) return -1;
  return check_functions(t, msg, len);
}
