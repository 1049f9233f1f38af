/* instance.c: one block instance from its type and parameters. */
#include "instance.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "value.h"

int fdc_block_fail(fdc_block *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(b->message, sizeof b->message, fmt, ap);
  va_end(ap);
  return -1;
}

int fdc_block_retry(fdc_block *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(b->message, sizeof b->message, fmt, ap);
  va_end(ap);
  return FDC_BLOCK_RETRY;
}

void fdc_block_begin(fdc_block *b, const fdc_block_type *type, const char *path) {
  memset(b, 0, sizeof *b);
  b->type = type;
  b->path = path;
  b->nin = type->ninputs;
  b->nout = type->noutputs;
  b->nx = type->nstates;
  b->nz = type->ndiscrete;
  for (int i = 0; i < type->ninputs && i < FDC_MAX_PORTS; i++) {
    b->in_width[i] = type->inputs[i].width;
    b->direct[i] = (unsigned char)(type->inputs[i].direct != 0);
  }
  for (int i = 0; i < type->noutputs && i < FDC_MAX_PORTS; i++)
    b->out_width[i] = type->outputs[i].width;
}

int fdc_param_index(const fdc_block_type *type, const char *name) {
  for (int i = 0; i < type->nparams; i++)
    if (strcmp(type->params[i].name, name) == 0) return i;
  return -1;
}

int fdc_params_complete(const fdc_block_type *type, fdc_value *values,
                        const unsigned char *given, char *err, size_t errlen) {
  for (int i = 0; i < type->nparams; i++) {
    const fdc_param_spec *spec = &type->params[i];
    if (!given[i]) {
      if (!spec->default_value) {
        snprintf(err, errlen, "required parameter '%s' is missing", spec->name);
        return i;
      }
      char sub[200];
      if (fdc_value_parse(spec->default_value, spec->kind, &values[i], sub, sizeof sub) !=
          0) {
        snprintf(err, errlen, "default of parameter '%s': %s", spec->name, sub);
        return i;
      }
    }
    if (fdc_value_check_shape(spec, &values[i], err, errlen) != 0) return i;
  }
  return -1;
}

int fdc_block_setup(fdc_block *b) {
  const fdc_block_type *t = b->type;
  if (t->ninputs > FDC_MAX_PORTS || t->noutputs > FDC_MAX_PORTS)
    return fdc_block_fail(b, "type declares more than %d ports", FDC_MAX_PORTS);
  if ((t->flags & FDC_VARIADIC_INPUTS) && b->nin > 0) {
    /* Variadic: every port is a copy of the one pattern. */
    for (int i = 0; i < FDC_MAX_PORTS; i++) {
      b->in_width[i] = t->inputs[0].width;
      b->direct[i] = (unsigned char)(t->inputs[0].direct != 0);
    }
  }
  if ((t->flags & FDC_VARIADIC_OUTPUTS) && b->nout > 0)
    for (int i = 0; i < FDC_MAX_PORTS; i++)
      b->out_width[i] = t->outputs[0].width;
  if (t->setup && t->setup(b) != 0) {
    if (!b->message[0]) fdc_block_fail(b, "parameters refused");
    return -1;
  }
  if (b->nin < 0 || b->nin > FDC_MAX_PORTS)
    return fdc_block_fail(b, "%d inputs asked for; between 0 and %d allowed", b->nin,
                          FDC_MAX_PORTS);
  if (b->nout < 0 || b->nout > FDC_MAX_PORTS)
    return fdc_block_fail(b, "%d outputs asked for; between 0 and %d allowed", b->nout,
                          FDC_MAX_PORTS);
  if (b->nx < 0 || b->nx > FDC_MAX_BLOCK_STATES)
    return fdc_block_fail(b, "%d states asked for; at most %d allowed", b->nx,
                          FDC_MAX_BLOCK_STATES);
  if (b->nx > 0 && !t->derivative)
    return fdc_block_fail(b, "block has states but no derivative function");
  int nz_follows = FDC_IS_SAME_AS_INPUT(b->nz) && FDC_SAME_AS_INPUT_INDEX(b->nz) < b->nin;
  if (!nz_follows && (b->nz < 0 || b->nz > FDC_MAX_BLOCK_STATES))
    return fdc_block_fail(b, "%d sampled states asked for; at most %d allowed", b->nz,
                          FDC_MAX_BLOCK_STATES);
  if (!(b->sample_period >= 0 && b->sample_period < INFINITY) ||
      !(b->sample_offset >= 0 && b->sample_offset < INFINITY))
    return fdc_block_fail(b,
                          "sample period %g and offset %g: both must be finite and >= 0",
                          b->sample_period, b->sample_offset);
  if (b->sample_period > 0 && !t->update)
    return fdc_block_fail(b, "block is sampled but has no update function");
  if (b->nz != 0 && !(b->sample_period > 0))
    return fdc_block_fail(b, "block has sampled states but no sample period");
  char name[64];
  for (int i = 0; i < b->nin; i++) {
    int w = b->in_width[i];
    if (w == 0 || w > FDC_MAX_WIDTH || (w < 0 && w != FDC_WIDTH_ANY))
      return fdc_block_fail(b, "input '%s' has width %d; 1 to %d allowed",
                            fdc_input_name(b, i, name, sizeof name), w, FDC_MAX_WIDTH);
  }
  for (int i = 0; i < b->nout; i++) {
    int w = b->out_width[i];
    int ok = (w > 0 && w <= FDC_MAX_WIDTH) ||
             (FDC_IS_SAME_AS_INPUT(w) && FDC_SAME_AS_INPUT_INDEX(w) < b->nin);
    if (!ok)
      return fdc_block_fail(b, "output '%s' has width %d; 1 to %d allowed",
                            fdc_output_name(b, i, name, sizeof name), w, FDC_MAX_WIDTH);
  }
  return 0;
}

static const char *port_name(const fdc_port_spec *specs, int n, int variadic, int i,
                             char *buf, size_t len) {
  if (variadic && n > 0) {
    snprintf(buf, len, "%s%d", specs[0].name, i + 1);
    return buf;
  }
  if (i < n) return specs[i].name;
  snprintf(buf, len, "port%d", i + 1);
  return buf;
}

const char *fdc_input_name(const fdc_block *b, int i, char *buf, size_t len) {
  return port_name(b->type->inputs, b->type->ninputs,
                   (b->type->flags & FDC_VARIADIC_INPUTS) != 0, i, buf, len);
}

const char *fdc_output_name(const fdc_block *b, int i, char *buf, size_t len) {
  return port_name(b->type->outputs, b->type->noutputs,
                   (b->type->flags & FDC_VARIADIC_OUTPUTS) != 0, i, buf, len);
}

const char *fdc_output_elements(const fdc_block *b, int i) {
  if (b->type->flags & FDC_VARIADIC_OUTPUTS) return NULL;
  if (i < b->type->noutputs) return b->type->outputs[i].elements;
  return NULL;
}
