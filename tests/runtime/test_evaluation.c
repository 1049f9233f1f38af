/*
 * What the runtime does in place of calling a block, checked by what the
 * model then computes: an integrator's states and derivatives copied by
 * the runtime itself (or its input's one writer writing into dx), and an
 * xfix that fixes nothing passed through (its output reads its input's
 * values, and it is not called). The diagrams are
 * tests/runtime/diagrams/pass_through.xml and xfix_fixed.xml: a constant
 * rate c = [1 -2 3] through xfix into an integrator, and a gain of 2 on the
 * states, so that xdot = c (less the fixed states) and twice.y = 2 x at
 * any x; rate_read_twice.xml; and sole_writer_statespace.xml.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_support.h"

#include "oppoint.h"

#define DIAGRAMS "tests/runtime/diagrams/"

static const fdc_signal *output_of(const fdc_model *m, const char *block) {
  const fdc_model_block *mb = fdc_model_find_block(m, block);
  assert_non_null(mb);
  return &m->signals[mb->signal0];
}

/* Whether either call list calls a function of this block. */
static int called(const fdc_model *m, const char *block) {
  const fdc_model_block *mb = fdc_model_find_block(m, block);
  assert_non_null(mb);
  for (int k = 0; k < m->plan.nrhs_calls; k++)
    if (m->plan.rhs_calls[k].b == &mb->b) return 1;
  for (int k = 0; k < m->plan.nout_calls; k++)
    if (m->plan.out_calls[k].b == &mb->b) return 1;
  return 0;
}

static void assert_values(const double *got, const double *want, int n) {
  for (int i = 0; i < n; i++)
    assert_true(got[i] == want[i]);
}

/* Every state free: xfix passes c through; xdot = c at any state. */
static void test_free_xfix_passes_through(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "pass_through.xml", NULL);
  assert_false(called(m, "fix"));
  assert_true(output_of(m, "fix")->data == output_of(m, "c")->data);

  const double x[3] = {5, -6, 7.25}, c[3] = {1, -2, 3};
  double dx[3] = {0, 0, 0};
  fdc_model_derivatives(m, 0.0, x, dx);
  assert_values(dx, c, 3);
  fdc_model_outputs(m, 0.0, x);
  assert_values(output_of(m, "fix")->data, c, 3);
  fdc_model_free(m);
}

/* The pass-through keeps following its input: an operating point that
   changes the constant changes the derivative. */
static void test_pass_through_follows_its_input(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "pass_through.xml", NULL);
  double *slot;
  char err[300];
  assert_int_equal(fdc_input_slot(m, "c.y[2]", &slot, err, sizeof err), 0);
  *slot = 4.5;
  const double x[3] = {0, 0, 0}, want[3] = {1, 4.5, 3};
  double dx[3];
  fdc_model_derivatives(m, 0.0, x, dx);
  assert_values(dx, want, 3);
  fdc_model_free(m);
}

/* The second state fixed: xfix is called, and its rate is exactly 0 (not
   -0 from -2 * 0). */
static void test_fixed_state_zeroed(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "xfix_fixed.xml", NULL);
  assert_true(called(m, "fix"));
  const double x[3] = {1, 2, 3}, want[3] = {1, 0, 3};
  double dx[3] = {9, 9, 9};
  fdc_model_derivatives(m, 0.0, x, dx);
  assert_values(dx, want, 3);
  assert_false(signbit(dx[1]));
  fdc_model_outputs(m, 0.0, x);
  assert_values(output_of(m, "fix")->data, want, 3);
  fdc_model_free(m);
}

/* The integrator is not called: its output is the state vector handed in,
   copied by the runtime for both evaluations, and its derivative is its
   input, written straight into dx at the integrator's offset. */
static void test_integrator_copies(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "pass_through.xml", NULL);
  assert_false(called(m, "i"));
  const double a[3] = {10, 20, 30}, b[3] = {-1.5, 0.25, 1e6};
  const double twice_a[3] = {20, 40, 60}, twice_b[3] = {-3, 0.5, 2e6};
  double dx[3];
  fdc_model_derivatives(m, 0.0, a, dx);
  assert_values(output_of(m, "i")->data, a, 3);
  fdc_model_outputs(m, 0.0, b);
  assert_values(output_of(m, "i")->data, b, 3);
  assert_values(output_of(m, "twice")->data, twice_b, 3);
  fdc_model_outputs(m, 0.0, a);
  assert_values(output_of(m, "twice")->data, twice_a, 3);
  fdc_model_free(m);
}

/* Through the solver: x(t) = x0 + c t (an exact ramp, so the adaptive
   method has no error to make beyond rounding), and the fixed state stays
   at its initial value exactly. */
static void test_run_ramps(void **state) {
  (void)state;
  char dir[1024], args[3000];
  rt_tmpdir("evaluation", dir, sizeof dir);
  snprintf(args, sizeof args, DIAGRAMS "xfix_fixed.xml -o '%s/fixed.csv'", dir);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  char path[1100], line[400];
  snprintf(path, sizeof path, "%s/fixed.csv", dir);
  char *csv = rt_read_file(path);
  assert_non_null(csv);
  assert_int_equal(rt_count_lines(csv), 6); /* header, t = 0 0.5 1 1.5 2 */
  assert_int_equal(rt_line(csv, 5, line, sizeof line), 0);
  double t, f1, f2, f3, x1, x2, x3;
  assert_int_equal(
      sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &t, &f1, &f2, &f3, &x1, &x2, &x3), 7);
  assert_true(t == 2.0);
  assert_true(f2 == 0.0 && !signbit(f2));
  assert_near(x1, 10 + 1 * 2.0, 1e-12);
  assert_true(x2 == 20.0);
  assert_near(x3, 30 + 3 * 2.0, 1e-12);
  free(csv);
  rt_rm_rf(dir);
}

/* The xfix that fixes a state is the integrator input's one writer: it
   writes into dx during the evaluation, and its output points at its own
   values again after. */
static void test_sole_writer_writes_into_dx(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "xfix_fixed.xml", NULL);
  assert_int_equal(m->plan.nwriters, 1);
  assert_int_equal(m->plan.nderivative_ins, 0);
  fdc_model_block *fix = fdc_model_find_block(m, "fix");
  assert_true(m->plan.writers[0].slot == &fix->b.y[0]);
  const double x[3] = {0, 0, 0}, want[3] = {1, 0, 3};
  double dx[3] = {9, 9, 9};
  fdc_model_derivatives(m, 0.0, x, dx);
  assert_values(dx, want, 3);
  assert_true(fix->b.y[0] == output_of(m, "fix")->data);
  fdc_model_free(m);
}

/* A StateSpace's derivative() among the calls leaves the gain the
   integrator input's one writer: dx = [6, -x + 1] (see
   sole_writer_statespace.xml). */
static void test_sole_writer_beside_a_derivative_call(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "sole_writer_statespace.xml", NULL);
  fdc_model_block *g = fdc_model_find_block(m, "g");
  assert_int_equal(m->plan.nwriters, 1);
  assert_int_equal(m->plan.nderivative_ins, 0);
  assert_true(m->plan.writers[0].slot == &g->b.y[0]);
  int i = fdc_model_find_block(m, "i")->x_offset,
      ss = fdc_model_find_block(m, "ss")->x_offset;
  double x[2], dx[2] = {9, 9};
  x[i] = 4;
  x[ss] = 0.25;
  fdc_model_derivatives(m, 0.0, x, dx);
  assert_true(dx[i] == 6.0);
  assert_true(dx[ss] == -0.25 + 1);
  assert_true(g->b.y[0] == output_of(m, "g")->data);
  fdc_model_outputs(m, 0.0, x);
  assert_true(output_of(m, "g")->data[0] == 6.0);
  fdc_model_free(m);
}

/* A second reader of the rates among the blocks evaluated for the
   derivatives, and two integrators on one signal: all are copied, and
   every integrator gets its rates. */
static void test_rates_read_twice_are_copied(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "rate_read_twice.xml", NULL);
  assert_int_equal(m->plan.nderivative_ins, 3);
  assert_int_equal(m->plan.nwriters, 0);
  int i = fdc_model_find_block(m, "i")->x_offset,
      j = fdc_model_find_block(m, "j")->x_offset;
  int k = fdc_model_find_block(m, "k")->x_offset;
  const double x[9] = {0};
  double dx[9];
  fdc_model_derivatives(m, 0.0, x, dx);
  const double want_i[3] = {1, 0, 3}, want_jk[3] = {10, 0, 30};
  assert_values(dx + i, want_i, 3);
  assert_values(dx + j, want_jk, 3);
  assert_values(dx + k, want_jk, 3);
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_free_xfix_passes_through),
      cmocka_unit_test(test_pass_through_follows_its_input),
      cmocka_unit_test(test_fixed_state_zeroed),
      cmocka_unit_test(test_integrator_copies),
      cmocka_unit_test(test_run_ramps),
      cmocka_unit_test(test_sole_writer_writes_into_dx),
      cmocka_unit_test(test_rates_read_twice_are_copied),
      cmocka_unit_test(test_sole_writer_beside_a_derivative_call),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
