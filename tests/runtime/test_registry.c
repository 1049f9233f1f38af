/*
 * The open registry: the self-test of what a type promises, run over every
 * built-in type and shown to reject a type that breaks each rule; and a
 * type defined here, outside blocks/, registered and run in a diagram.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_common.h"

#include "fdc/registry.h"
#include "fdc/status.h"

/* ---- a type of this test's own: y = u^2 ---------------------------------- */

enum { IN_U };
enum { OUT_Y };
enum { P_K };

static const fdc_port_spec sq_inputs[] = {
    [IN_U] = {.name = "u", .width = 1, .direct = 1, .doc = "the input"},
};
static const fdc_port_spec sq_outputs[] = {
    [OUT_Y] = {.name = "y", .width = 1, .doc = "k u^2"},
};
static const fdc_param_spec sq_params[] = {
    [P_K] = {.name = "k", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "1"},
};

static fdc_block_status sq_output(fdc_block *b, double t) {
  (void)t;
  b->y[OUT_Y][0] = b->p[P_K].v[0] * b->u[IN_U][0] * b->u[IN_U][0];
  return FDC_BLOCK_OK;
}

static const fdc_block_type square = {
    .name = "TestSquare",
    .summary = "y = k u^2 (a test's own block type)",
    .help = "TestSquare: y = k u^2, defined by tests/runtime/test_registry.c.",
    .inputs = sq_inputs,
    .ninputs = FDC_COUNT(sq_inputs),
    .outputs = sq_outputs,
    .noutputs = FDC_COUNT(sq_outputs),
    .params = sq_params,
    .nparams = FDC_COUNT(sq_params),
    .output = sq_output,
};

static void test_every_builtin_type_keeps_its_promises(void **state) {
  (void)state;
  int n = 0;
  const fdc_block_type *const *types = fdc_block_types(&n);
  assert_non_null(types);
  assert_true(n >= 43); /* 40 before the sampled blocks, and those 3 */
  int bad = 0;
  for (int i = 0; i < n; i++) {
    char msg[300];
    if (fdc_check_block_type(types[i], msg, sizeof msg) != 0) {
      fprintf(stderr, "%s: %s\n", types[i]->name, msg);
      bad++;
    }
  }
  assert_int_equal(bad, 0);
}

static void expect_broken(const fdc_block_type *t, const char *text) {
  char msg[300];
  assert_int_equal(fdc_check_block_type(t, msg, sizeof msg), -1);
  if (!strstr(msg, text)) fail_msg("message '%s' lacks '%s'", msg, text);
}

static fdc_block_status dummy_status(fdc_block *b, double t) {
  (void)b, (void)t;
  return FDC_BLOCK_OK;
}

static void test_each_rule_rejects_a_broken_type(void **state) {
  (void)state;
  char msg[300];
  assert_int_equal(fdc_check_block_type(&square, msg, sizeof msg), 0);
  fdc_block_type t;

  t = square, t.name = "1bad";
  expect_broken(&t, "not a legal name");
  t = square, t.summary = "";
  expect_broken(&t, "no summary");
  t = square, t.help = NULL; /* and no built-in file to take it from */
  expect_broken(&t, "no help text");

  t = square, t.ninputs = 2; /* the table has one entry: its count is wrong */
  static const fdc_port_spec two_u[] = {{.name = "u", .width = 1},
                                        {.name = "u", .width = 1}};
  t.inputs = two_u;
  expect_broken(&t, "input name 'u' used twice");
  static const fdc_port_spec bad_name[] = {{.name = "u v", .width = 1}};
  t = square, t.inputs = bad_name;
  expect_broken(&t, "input 1: name 'u v' is not a legal name");
  static const fdc_port_spec negative[] = {{.name = "u", .width = -7}};
  t = square, t.inputs = negative;
  expect_broken(&t, "illegal width -7");
  static const fdc_port_spec same_as_1[] = {{.name = "y", .width = FDC_SAME_AS_INPUT(1)}};
  t = square, t.outputs = same_as_1;
  expect_broken(&t, "output 'y' has an illegal width");
  static const fdc_port_spec any_out[] = {{.name = "y", .width = FDC_WIDTH_ANY}};
  t = square, t.outputs = any_out;
  expect_broken(&t, "output 'y' has an illegal width");
  static const fdc_port_spec elements[] = {{.name = "y", .width = 3, .elements = "a b"}};
  t = square, t.outputs = elements;
  expect_broken(&t, "width 3 but 2 element names");
  t = square, t.noutputs = 0, t.outputs = NULL;
  t.ninputs = 40;
  expect_broken(&t, "40 inputs declared");

  static const fdc_param_spec twice[] = {{.name = "k", .rows = 1, .cols = 1},
                                         {.name = "k", .rows = 1, .cols = 1}};
  t = square, t.params = twice, t.nparams = 2;
  expect_broken(&t, "parameter name 'k' used twice");
  static const fdc_param_spec shape[] = {{.name = "k", .rows = 0, .cols = 1}};
  t = square, t.params = shape;
  expect_broken(&t, "illegal shape 0 x 1");
  static const fdc_param_spec bad_default[] = {
      {.name = "k", .rows = 1, .cols = 1, .default_value = "1 2"}};
  t = square, t.params = bad_default;
  expect_broken(&t, "parameter 'k': default '1 2'");

  t = square, t.output = NULL;
  expect_broken(&t, "no output function");
  t = square, t.nstates = 2;
  expect_broken(&t, "no derivative function");
  t = square, t.flags = FDC_MAY_HAVE_STATES;
  expect_broken(&t, "no derivative function");
  t = square, t.derivative = dummy_status;
  expect_broken(&t, "a derivative function but no states");
  t = square, t.ndiscrete = 1;
  expect_broken(&t, "no update function");
  t = square, t.flags = FDC_MAY_SAMPLE;
  expect_broken(&t, "no update function");
  t = square, t.update = dummy_status;
  expect_broken(&t, "an update function but no sampled states");
  t = square, t.flags = FDC_STATES_ARE_OUTPUT;
  expect_broken(&t, "FDC_STATES_ARE_OUTPUT needs an output 0 and states");
  t = square, t.flags = FDC_DERIVATIVE_IS_INPUT;
  expect_broken(&t, "FDC_DERIVATIVE_IS_INPUT needs an input 0 and states");
  t = square, t.flags = FDC_OUTPUT_IS_PARAMETER, t.nparams = 0;
  expect_broken(&t, "FDC_OUTPUT_IS_PARAMETER needs");
  t = square, t.flags = FDC_OUTPUT_IS_INPUTS, t.ninputs = 0;
  expect_broken(&t, "FDC_OUTPUT_IS_INPUTS needs");
  t = square, t.flags = FDC_VARIADIC_OUTPUTS, t.noutputs = 0, t.outputs = NULL;
  expect_broken(&t, "FDC_VARIADIC_OUTPUTS needs exactly one");
  t = square, t.flags = 1u << 20;
  expect_broken(&t, "unknown flags");
}

/* Registered once for the whole program (a registration cannot be
   undone), before the tests that use it. */
static int register_square(void **state) {
  (void)state;
  char err[300];
  if (fdc_register_block_type(&square, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
    return -1;
  }
  return 0;
}

static void test_registration_refused(void **state) {
  (void)state;
  char err[300];
  fdc_block_type t = square;
  assert_int_equal(fdc_register_block_type(&t, err, sizeof err), -1);
  assert_non_null(strstr(err, "taken by an earlier registered type"));
  t.name = "Gain";
  assert_int_equal(fdc_register_block_type(&t, err, sizeof err), -1);
  assert_non_null(strstr(err, "taken by a built-in type"));
  t.name = "TestBroken";
  t.output = NULL;
  assert_int_equal(fdc_register_block_type(&t, err, sizeof err), -1);
  assert_non_null(strstr(err, "'TestBroken' refused: no output function"));
  assert_null(fdc_find_block_type("TestBroken"));
}

static void test_lookups_see_registered_types(void **state) {
  (void)state;
  assert_ptr_equal(fdc_find_block_type("TestSquare"), &square);
  assert_non_null(fdc_find_block_type("Gain")); /* built-ins still found */
  int n = 0, found = 0;
  const fdc_block_type *const *types = fdc_block_types(&n);
  for (int i = 0; i < n; i++) {
    if (types[i] == &square) found = 1;
    if (i > 0) assert_true(strcmp(types[i - 1]->name, types[i]->name) < 0);
  }
  assert_true(found);
  assert_string_equal(fdc_nearest_block_type("TestSquar"), "TestSquare");
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  fdc_print_block_help(&square, f);
  fclose(f);
  assert_non_null(strstr(text, "defined by tests/runtime/test_registry.c"));
  assert_non_null(strstr(text, "k u^2"));
  free(text);
}

/* A diagram with the registered type: the integral of 3 t^2 is t^3. */
static void test_diagram_uses_registered_type(void **state) {
  (void)state;
  char dir[256], path[300];
  rt_tmpdir("registry", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/square.xml", dir);
  rt_write_file(
      path,
      "<diagram name=\"cube\">\n"
      "  <experiment stop=\"2\" rtol=\"1e-10\" atol=\"1e-12\" dt-out=\"0.5\"/>\n"
      "  <block type=\"Clock\" name=\"clock\"/>\n"
      "  <block type=\"TestSquare\" name=\"sq\"><param name=\"k\">3</param></block>\n"
      "  <block type=\"Integrator\" name=\"int\"/>\n"
      "  <connect from=\"clock.y\" to=\"sq.u\"/>\n"
      "  <connect from=\"sq.y\" to=\"int.u\"/>\n"
      "  <log><signal ref=\"sq.y\"/><signal ref=\"int.y\"/></log>\n"
      "</diagram>\n");
  fdc_model *m = rt_load(path, NULL);
  rt_record r;
  rt_record_signals(&r, m, (const char *[]){"sq.y", "int.y", NULL});
  fdc_sink sink = {NULL, rt_record_row, &r};
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, &sink, NULL, &res), FDC_OK);
  assert_int_equal(r.rows, 5);
  for (int k = 0; k < r.rows; k++) {
    double t = 0.5 * k;
    assert_near(r.t[k], t, 1e-12);
    assert_near(rt_at(&r, k, 0), 3 * t * t, 1e-12);
    assert_near(rt_at(&r, k, 1), t * t * t, 1e-8);
  }
  rt_record_free(&r);
  fdc_model_free(m);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_builtin_type_keeps_its_promises),
      cmocka_unit_test(test_each_rule_rejects_a_broken_type),
      cmocka_unit_test(test_registration_refused),
      cmocka_unit_test(test_lookups_see_registered_types),
      cmocka_unit_test(test_diagram_uses_registered_type),
  };
  return cmocka_run_group_tests(tests, register_square, NULL);
}
