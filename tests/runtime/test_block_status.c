/*
 * What the runtime does with a block's status: a retry inside the
 * right-hand side makes ARKODE take a smaller step, a retry that never
 * ends fails the run naming the block, and a failure ends the run with
 * the message located at the block and every row before it kept. The
 * block types are this test's own, registered.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_common.h"

#include "fdc/registry.h"
#include "fdc/status.h"

enum { IN_U };
enum { OUT_Y };

static const fdc_port_spec one_in[] = {
    [IN_U] = {.name = "u", .width = 1, .direct = 1, .doc = "the input"},
};
static const fdc_port_spec one_out[] = {
    [OUT_Y] = {.name = "y", .width = 1, .doc = "the output"},
};

/* Decay: y = -u for u >= 0; a negative u is outside its domain (the
   exact solution of x' = -x from 1 never goes there). */
static long decay_retries;

static fdc_block_status decay_output(fdc_block *b, double t) {
  (void)t;
  double u = b->u[IN_U][0];
  if (u < 0) {
    decay_retries++;
    return fdc_block_retry(b, "u = %g is negative", u);
  }
  b->y[OUT_Y][0] = -u;
  return FDC_BLOCK_OK;
}

static const fdc_block_type decay = {
    .name = "TestDecay",
    .summary = "y = -u, u >= 0",
    .help = "TestDecay: y = -u for u >= 0, a retry for u < 0.",
    .inputs = one_in,
    .ninputs = 1,
    .outputs = one_out,
    .noutputs = 1,
    .output = decay_output,
};

/* Stuck: one state whose derivative is never in its domain. */
static fdc_block_status stuck_output(fdc_block *b, double t) {
  (void)t;
  b->y[OUT_Y][0] = b->x[0];
  return FDC_BLOCK_OK;
}

static fdc_block_status stuck_derivative(fdc_block *b, double t) {
  return fdc_block_retry(b, "no derivative at t = %g", t);
}

static const fdc_block_type stuck = {
    .name = "TestStuck",
    .summary = "a state whose derivative always retries",
    .help = "TestStuck: always FDC_BLOCK_RETRY from derivative().",
    .outputs = one_out,
    .noutputs = 1,
    .nstates = 1,
    .output = stuck_output,
    .derivative = stuck_derivative,
};

/* Breaks: y = u until t = 1.05, then a failure. */
static fdc_block_status breaks_output(fdc_block *b, double t) {
  if (t >= 1.05) return fdc_block_fail(b, "broke at t = %g", t);
  b->y[OUT_Y][0] = b->u[IN_U][0];
  return FDC_BLOCK_OK;
}

static const fdc_block_type breaks = {
    .name = "TestBreaks",
    .summary = "y = u until t = 1.05, then FDC_BLOCK_FAIL",
    .help = "TestBreaks: y = u, a failure from t = 1.05 on.",
    .inputs = one_in,
    .ninputs = 1,
    .outputs = one_out,
    .noutputs = 1,
    .output = breaks_output,
};

static int register_types(void **state) {
  (void)state;
  char err[300];
  const fdc_block_type *types[] = {&decay, &stuck, &breaks};
  for (int i = 0; i < 3; i++) {
    if (fdc_register_block_type(types[i], err, sizeof err) != 0) {
      fprintf(stderr, "%s\n", err);
      return -1;
    }
  }
  return 0;
}

/* Writes text as a diagram in a fresh scratch directory and loads it. */
static fdc_model *load_text(const char *text, char *dir, size_t dirlen, char *path,
                            size_t pathlen) {
  rt_tmpdir("status", dir, dirlen);
  snprintf(path, pathlen, "%s/d.xml", dir);
  rt_write_file(path, text);
  return rt_load(path, NULL);
}

/* x' = -x, x(0) = 1 with loose tolerances and rows far apart: once x is
   below atol the steps grow until a stage overshoots below zero; each
   such stage is a retry, and the run still ends well, near exp(-t) and
   never negative. */
/* The decay diagram with the given method, run: the retries it took. */
static long run_decay(const char *method) {
  char dir[256], path[300], text[1200];
  snprintf(
      text, sizeof text,
      "<diagram name=\"decay\">\n"
      "  <experiment stop=\"100\" rtol=\"1e-3\" atol=\"1e-3\" dt-out=\"25\" "
      "method=\"%s\"/>\n"
      "  <block type=\"TestDecay\" name=\"d\"/>\n"
      "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">1</param></block>\n"
      "  <connect from=\"x.y\" to=\"d.u\"/>\n"
      "  <connect from=\"d.y\" to=\"x.u\"/>\n"
      "  <log><signal ref=\"x.y\"/></log>\n"
      "</diagram>\n",
      method);
  fdc_model *m = load_text(text, dir, sizeof dir, path, sizeof path);
  rt_record r;
  rt_record_signals(&r, m, (const char *[]){"x.y", NULL});
  fdc_sink sink = {NULL, rt_record_row, &r};
  fdc_run_result res;
  decay_retries = 0;
  int st = fdc_simulate(m, NULL, &sink, NULL, &res);
  if (st != FDC_OK) fail_msg("%s: %s", method, res.message);
  assert_int_equal(r.rows, 5);
  for (int k = 0; k < r.rows; k++) {
    assert_true(rt_at(&r, k, 0) >= 0);
    assert_near(rt_at(&r, k, 0), exp(-r.t[k]), 1e-2);
  }
  rt_record_free(&r);
  fdc_model_free(m);
  rt_rm_rf(dir);
  return decay_retries;
}

/* x' = -x, x(0) = 1 with loose tolerances and rows far apart: once x is
   below atol the steps grow until a stage overshoots below zero; each
   such stage is a retry, and the run still ends well, near exp(-t) and
   never negative. */
static void test_retry_takes_a_smaller_step(void **state) {
  (void)state;
  assert_true(run_decay("erk") > 0);
}

/* The same with the implicit method (ARKStep), whose larger steps meet
   the boundary too (9 retries when this was written): the run ends
   well. */
static void test_retry_with_the_implicit_method(void **state) {
  (void)state;
  assert_true(run_decay("implicit") > 0);
}

static void test_endless_retry_names_the_block(void **state) {
  (void)state;
  char dir[256], path[300];
  fdc_model *m = load_text("<diagram name=\"stuck\">\n"
                           "  <experiment stop=\"1\"/>\n"
                           "  <block type=\"TestStuck\" name=\"s\"/>\n"
                           "  <log><signal ref=\"s.y\"/></log>\n"
                           "</diagram>\n",
                           dir, sizeof dir, path, sizeof path);
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, NULL, NULL, &res), FDC_ERR_SOLVER);
  assert_int_equal(res.exit_code, FDC_ERR_SOLVER);
  if (!strstr(res.message, "block 's' (TestStuck): no derivative at t = 0"))
    fail_msg("message: %s", res.message);
  fdc_model_free(m);
  rt_rm_rf(dir);
}

static void test_failure_is_located_and_rows_kept(void **state) {
  (void)state;
  char dir[256], path[300];
  fdc_model *m = load_text("<diagram name=\"breaks\">\n"
                           "  <experiment stop=\"3\" dt-out=\"0.1\"/>\n"
                           "  <block type=\"Clock\" name=\"clock\"/>\n"
                           "  <block type=\"TestBreaks\" name=\"b\"/>\n"
                           "  <block type=\"Integrator\" name=\"i\"/>\n"
                           "  <connect from=\"clock.y\" to=\"b.u\"/>\n"
                           "  <connect from=\"b.y\" to=\"i.u\"/>\n"
                           "</diagram>\n",
                           dir, sizeof dir, path, sizeof path);
  rt_record r;
  rt_record_signals(&r, m, (const char *[]){"i.y", NULL});
  fdc_sink sink = {NULL, rt_record_row, &r};
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, &sink, NULL, &res), FDC_ERR_SOLVER);
  assert_int_equal(res.exit_code, 4); /* the README's "simulation failed" */
  /* The rows at 0, 0.1, ..., 1.0 are kept: 11 of them, the last t^2/2. */
  assert_int_equal(r.rows, 11);
  assert_int_equal(res.rows, 11);
  assert_near(res.t_end, 1.0, 1e-12);
  assert_near(rt_at(&r, 10, 0), 0.5, 1e-6);
  char where[400];
  snprintf(where, sizeof where, "%s:4: error: simulation failed at t = ", path);
  if (strncmp(res.message, where, strlen(where)) != 0 ||
      !strstr(res.message, "block 'b' (TestBreaks): broke at t = ") ||
      !strstr(res.message, "output kept up to t = 1"))
    fail_msg("message: %s", res.message);
  assert_true(res.located);
  rt_record_free(&r);
  fdc_model_free(m);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_retry_takes_a_smaller_step),
      cmocka_unit_test(test_retry_with_the_implicit_method),
      cmocka_unit_test(test_endless_retry_names_the_block),
      cmocka_unit_test(test_failure_is_located_and_rows_kept),
  };
  return cmocka_run_group_tests(tests, register_types, NULL);
}
