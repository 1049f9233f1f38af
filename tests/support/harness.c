/* harness.c: one block on its own, for the per-block tests. */
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"
#include "instance.h"
#include "shared.h"
#include "value.h"

fdc_test_block *tb_try_new(const char *type_name, const char *const *params, char *err,
                           size_t errlen) {
  const fdc_block_type *type = fdc_find_block_type(type_name);
  if (!type) {
    snprintf(err, errlen, "unknown block type '%s'", type_name);
    return NULL;
  }
  fdc_test_block *tb = calloc(1, sizeof *tb);
  tb->shared = fdc_shared_store_new();
  tb->values = calloc((size_t)type->nparams + 1, sizeof *tb->values);
  tb->nvalues = type->nparams;
  unsigned char *given = calloc((size_t)type->nparams + 1, 1);
  for (int i = 0; params && params[i]; i += 2) {
    int k = fdc_param_index(type, params[i]);
    if (k < 0) {
      snprintf(err, errlen, "unknown parameter '%s'", params[i]);
      free(given);
      tb_free(tb);
      return NULL;
    }
    /* A test that names a parameter twice means one of the two values and
       would silently get the other: it is the test that is wrong. */
    if (given[k]) {
      free(given);
      tb_free(tb);
      fail_msg("%s: parameter '%s' given twice", type_name, params[i]);
    }
    char sub[200];
    if (fdc_value_parse(params[i + 1], type->params[k].kind, &tb->values[k], sub,
                        sizeof sub) != 0) {
      snprintf(err, errlen, "parameter '%s': %s", params[i], sub);
      free(given);
      tb_free(tb);
      return NULL;
    }
    given[k] = 1;
  }
  int bad = fdc_params_complete(type, tb->values, given, err, errlen);
  free(given);
  if (bad >= 0) {
    tb_free(tb);
    return NULL;
  }
  fdc_block_begin(&tb->b, type, "test");
  tb->b.p = tb->values;
  tb->b.t_segment = &tb->t_segment;
  tb->b.seed = &tb->seed;
  tb->b.shared = tb->shared;
  if (fdc_block_setup(&tb->b) != 0) {
    snprintf(err, errlen, "%s", tb->b.message);
    tb_free(tb);
    return NULL;
  }
  tb->set_up = 1;
  return tb;
}

fdc_test_block *tb_new(const char *type, const char *const *params) {
  char err[300];
  fdc_test_block *tb = tb_try_new(type, params, err, sizeof err);
  if (!tb) fail_msg("cannot make %s: %s", type, err);
  return tb;
}

void tb_input_width(fdc_test_block *tb, int input, int width) {
  if (input >= tb->b.nin) fail_msg("input %d out of range", input);
  tb->b.in_width[input] = width;
}

int tb_try_start(fdc_test_block *tb, char *err, size_t errlen) {
  fdc_block *b = &tb->b;
  for (int i = 0; i < b->nin; i++) {
    if (b->in_width[i] == FDC_WIDTH_ANY) {
      snprintf(err, errlen, "input %d width not set (call tb_input_width)", i);
      return -1;
    }
  }
  for (int i = 0; i < b->nout; i++) {
    int w = b->out_width[i];
    if (FDC_IS_SAME_AS_INPUT(w))
      b->out_width[i] = b->in_width[FDC_SAME_AS_INPUT_INDEX(w)];
  }
  for (int i = 0; i < b->nin; i++) {
    tb->in[i] = calloc((size_t)b->in_width[i], sizeof(double));
    b->u[i] = tb->in[i];
  }
  for (int i = 0; i < b->nout; i++) {
    tb->out[i] = calloc((size_t)b->out_width[i], sizeof(double));
    b->y[i] = tb->out[i];
  }
  if (FDC_IS_SAME_AS_INPUT(b->nz)) b->nz = b->in_width[FDC_SAME_AS_INPUT_INDEX(b->nz)];
  tb->z = calloc((size_t)b->nz + 1, sizeof(double));
  b->z = tb->z;
  tb->x = calloc((size_t)b->nx + 1, sizeof(double));
  tb->dx = calloc((size_t)b->nx + 1, sizeof(double));
  b->x = tb->x;
  b->dx = tb->dx;
  tb->started = 1;
  if (b->type->init && b->type->init(b, tb->x) != 0) {
    snprintf(err, errlen, "%s", b->message[0] ? b->message : "init refused");
    return -1;
  }
  return 0;
}

void tb_start(fdc_test_block *tb) {
  char err[300];
  if (tb_try_start(tb, err, sizeof err) != 0) fail_msg("cannot start block: %s", err);
}

double *tb_in(fdc_test_block *tb, int input) {
  if (!tb->started || input >= tb->b.nin) fail_msg("input %d not available", input);
  return tb->in[input];
}

const double *tb_out(fdc_test_block *tb, int output) {
  if (!tb->started || output >= tb->b.nout) fail_msg("output %d not available", output);
  return tb->out[output];
}

double *tb_x(fdc_test_block *tb) { return tb->x; }
double *tb_z(fdc_test_block *tb) { return tb->z; }
const double *tb_dx(fdc_test_block *tb) { return tb->dx; }

void tb_segment(fdc_test_block *tb, double t_segment) { tb->t_segment = t_segment; }

fdc_block_status tb_output(fdc_test_block *tb, double t) {
  return tb->b.type->output(&tb->b, t);
}

fdc_block_status tb_derivative(fdc_test_block *tb, double t) {
  if (!tb->b.type->derivative) fail_msg("block has no derivative function");
  return tb->b.type->derivative(&tb->b, t);
}

fdc_block_status tb_update(fdc_test_block *tb, double t) {
  if (!tb->b.type->update) fail_msg("block has no update function");
  return tb->b.type->update(&tb->b, t);
}

double tb_next_event(fdc_test_block *tb, double t) {
  if (!tb->b.type->next_event) return INFINITY;
  return tb->b.type->next_event(&tb->b, t);
}

void tb_free(fdc_test_block *tb) {
  if (!tb) return;
  /* A block may hold data from setup on (FromFile reads its table there). */
  if (tb->set_up && tb->b.type->release) tb->b.type->release(&tb->b);
  for (int i = 0; i < tb->nvalues; i++)
    fdc_value_free(&tb->values[i]);
  free(tb->values);
  for (int i = 0; i < FDC_MAX_PORTS; i++) {
    free(tb->in[i]);
    free(tb->out[i]);
  }
  free(tb->x);
  free(tb->dx);
  free(tb->z);
  fdc_shared_store_free(tb->shared);
  free(tb);
}

void tb_assert_near(double actual, double expected, double tol, const char *what,
                    const char *file, int line) {
  if (!(fabs(actual - expected) <= tol)) {
    print_error("%s = %.17g, expected %.17g (tolerance %.3g, off by %.3g)\n", what,
                actual, expected, tol, actual - expected);
    _fail(file, line);
  }
}

/* Most output elements tb_assert_no_feedthrough compares. */
enum { NO_FEEDTHROUGH_MAX_WIDTH = 64 };

void tb_assert_no_feedthrough(fdc_test_block *tb, int input, double t) {
  fdc_block *b = &tb->b;
  /* Checking only a part of a wider output would pass a block that leaks
     the input into the rest. */
  for (int o = 0; o < b->nout; o++)
    if (b->out_width[o] > NO_FEEDTHROUGH_MAX_WIDTH)
      fail_msg("tb_assert_no_feedthrough: output %d has width %d, more than the %d it "
               "compares",
               o, b->out_width[o], NO_FEEDTHROUGH_MAX_WIDTH);
  for (int i = 0; i < b->nin; i++)
    for (int k = 0; k < b->in_width[i]; k++)
      tb->in[i][k] = 0.3 + 0.1 * k + 0.05 * i;
  tb_output(tb, t);
  double before[FDC_MAX_PORTS][NO_FEEDTHROUGH_MAX_WIDTH];
  for (int o = 0; o < b->nout; o++)
    for (int k = 0; k < b->out_width[o]; k++)
      before[o][k] = tb->out[o][k];
  for (int k = 0; k < b->in_width[input]; k++)
    tb->in[input][k] = 7.0 - 2.0 * k;
  tb_output(tb, t);
  for (int o = 0; o < b->nout; o++)
    for (int k = 0; k < b->out_width[o]; k++)
      if (before[o][k] != tb->out[o][k])
        fail_msg("output %d[%d] changed with input %d, declared without feedthrough", o,
                 k, input);
}

void tb_assert_port(fdc_test_block *tb, int input, int index, const char *name, int width,
                    const char *elements, const char *file, int line) {
  const fdc_block_type *t = tb->b.type;
  const fdc_port_spec *spec = input ? t->inputs : t->outputs;
  int count = input ? t->ninputs : t->noutputs;
  const char *side = input ? "input" : "output";
  if (index >= count) {
    print_error("%s %d: the type declares %d %ss\n", side, index, count, side);
    _fail(file, line);
  }
  if (strcmp(spec[index].name, name) != 0) {
    print_error("%s %d is named '%s', expected '%s'\n", side, index, spec[index].name,
                name);
    _fail(file, line);
  }
  int have = input ? tb->b.in_width[index] : tb->b.out_width[index];
  if (have != width) {
    print_error("%s '%s' has width %d, expected %d\n", side, name, have, width);
    _fail(file, line);
  }
  if (elements &&
      (!spec[index].elements || strcmp(spec[index].elements, elements) != 0)) {
    print_error("%s '%s' has elements '%s', expected '%s'\n", side, name,
                spec[index].elements ? spec[index].elements : "(none)", elements);
    _fail(file, line);
  }
}

void tb_assert_refused(const char *type, const char *const *params, int width,
                       const char *text) {
  char err[300] = "";
  fdc_test_block *tb = tb_try_new(type, params, err, sizeof err);
  if (tb) {
    for (int i = 0; i < tb->b.nin; i++)
      if (tb->b.in_width[i] == FDC_WIDTH_ANY) tb_input_width(tb, i, width);
    int rc = tb_try_start(tb, err, sizeof err);
    tb_free(tb);
    if (rc == 0) fail_msg("%s accepted; expected a refusal saying '%s'", type, text);
  }
  if (!strstr(err, text)) fail_msg("message '%s' lacks '%s'", err, text);
}
