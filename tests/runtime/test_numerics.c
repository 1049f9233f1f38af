/*
 * Numerics of the runtime: generic-block diagrams against closed-form
 * solutions (adaptive explicit, implicit, fixed step), exact step events,
 * stop conditions, an algebraic loop through subsystems, and a run that
 * fails part-way (through fdcrun: exit 4 and the rows so far kept).
 *
 * The diagrams are the files in tests/runtime/diagrams/; each states its closed
 * form in its leading comment.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_support.h"

#include "fdc/status.h"
#include "solver.h"

#define DIAGRAMS "tests/runtime/diagrams/"

/* Runs m with every logged column recorded into r (rt_common.h). */
static int run(fdc_model *m, rt_record *r, fdc_run_result *res) {
  rt_record_log(r, m);
  fdc_sink sink = {NULL, rt_record_row, r};
  return fdc_simulate(m, NULL, &sink, NULL, res);
}

/* ---- damped oscillator ------------------------------------------------ */

/* x'' = -w^2 x - 2 zeta w x', w = 2, zeta = 0.1, x(0) = 1, x'(0) = 0. */
static void oscillator_exact(double t, double *x, double *v) {
  const double w = 2.0, a = 0.2;     /* a = zeta w */
  const double b = 2.0 * sqrt(0.99); /* b = w sqrt(1 - zeta^2) */
  *x = exp(-a * t) * (cos(b * t) + a / b * sin(b * t));
  *v = -exp(-a * t) * (w * w / b) * sin(b * t);
}

/* Every row of a 0..20 s run at dt-out 0.1 agrees with the closed form. */
static void check_oscillator(fdc_model *m, double tol, fdc_run_result *res) {
  rt_record r;
  assert_int_equal(run(m, &r, res), FDC_OK);
  assert_int_equal(res->exit_code, 0);
  assert_int_equal(r.nvars, 2); /* pos.y, vel.y */
  assert_int_equal(r.rows, 201);
  double worst = 0.0;
  for (int i = 0; i < r.rows; i++) {
    /* Output times are start + k dt-out, by product. */
    assert_near(r.t[i], i == 200 ? 20.0 : 0.1 * i, 0.0);
    double x, v;
    oscillator_exact(r.t[i], &x, &v);
    assert_near(rt_at(&r, i, 0), x, tol);
    assert_near(rt_at(&r, i, 1), v, tol);
    if (fabs(rt_at(&r, i, 0) - x) > worst) worst = fabs(rt_at(&r, i, 0) - x);
  }
  fprintf(stderr, "largest position error %.3g (allowed %.3g), %ld steps\n", worst, tol,
          res->steps);
  rt_record_free(&r);
}

/* Spot values of the closed form itself (python3, math module):
   x(1) = exp(-0.2)(cos b + 0.2/b sin b), b = 2 sqrt(0.99). */
static void test_oscillator_closed_form(void **state) {
  (void)state;
  double x, v;
  oscillator_exact(1.0, &x, &v);
  assert_near(x, -0.2580702634395464, 1e-15);
  assert_near(v, -1.5032310042519774, 1e-15);
  oscillator_exact(20.0, &x, &v);
  assert_near(x, -0.007664045828702516, 1e-15);
  assert_near(v, -0.03177259012162453, 1e-15);
}

static void test_oscillator_adaptive(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "damped_oscillator.xml", NULL);
  assert_int_equal(m->run.method, FDC_METHOD_ERK);
  assert_near(m->run.rtol, 1e-11, 0.0);
  fdc_run_result res;
  check_oscillator(m, 1e-8, &res);
  fdc_model_free(m);
}

static void test_oscillator_implicit(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "damped_oscillator.xml", NULL);
  /* What --method implicit --rtol 1e-8 --atol 1e-10 does. The error then
     is about 1e-9; 1e-6 is the looser bound the implicit method is held
     to (with the Newton matrix reused over 20 steps, as ARKODE does by
     default, it was 5e-4). */
  m->run.method = FDC_METHOD_IMPLICIT;
  m->run.rtol = 1e-8;
  m->run.atol = 1e-10;
  fdc_run_result res;
  check_oscillator(m, 1e-6, &res);
  fdc_model_free(m);
}

/*
 * Fixed step h = 0.01 (what --step 0.01 does) with ARKODE's default
 * 4th-order explicit table: the local error per step is about
 * (w h)^5 / 120 = 0.02^5 / 120 = 2.7e-11 of the amplitude, so after 2000
 * steps at most about 5e-8; 1e-6 leaves room. The step count shows the
 * step was fixed: 20 s / 0.01 s = 2000 (the output times are multiples of
 * h, so no step is cut short, give or take rounding of the last one).
 */
static void test_oscillator_fixed_step(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "damped_oscillator.xml", NULL);
  m->run.step = 0.01;
  fdc_run_result res;
  check_oscillator(m, 1e-6, &res);
  assert_true(res.steps >= 2000 && res.steps <= 2002);
  fdc_model_free(m);
}

/* ---- a step lands exactly on its time ----------------------------------- */

/*
 * y = integral of a unit step at T = 1.234567: 0 before T, t - T after.
 * The integrand is constant on each side of the event, which every
 * Runge-Kutta method integrates exactly, so anything beyond rounding
 * would be the step smeared across a solver step.
 */
static void check_step(fdc_model *m, const char *what) {
  const double T = 1.234567;
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_OK);
  int at_step = -1;
  for (int i = 0; i < r.rows; i++) {
    double t = r.t[i];
    double s = rt_at(&r, i, 0), y = rt_at(&r, i, 1);
    if (t < T) {
      assert_near(s, 0.0, 0.0);
      assert_near(y, 0.0, 1e-12);
    } else {
      assert_near(s, 1.0, 0.0);
      if (fabs(y - (t - T)) > 1e-12)
        fprintf(stderr, "%s: at t = %.17g, y = %.17g, expected %.17g\n", what, t, y,
                t - T);
      assert_near(y, t - T, 1e-12);
    }
    if (t == T) at_step = i;
  }
  rt_record_free(&r);
  /* The row at the step time, when it is an output time, shows the step
     already taken (the block switches at t >= time). */
  if (m->run.dt_out == 0.1234567) {
    assert_true(at_step == 10);
  }
}

static void test_step_exact(void **state) {
  (void)state;
  /* Outputs on multiples of 0.1234567, and on a fine grid of 0.01
     (rows at 1.23 and 1.24 straddle the step). */
  static const double dts[] = {0.1234567, 0.01};
  for (int k = 0; k < 2; k++) {
    for (int mode = 0; mode < 3; mode++) {
      fdc_model *m = rt_load(DIAGRAMS "step_ramp.xml", NULL);
      m->run.dt_out = dts[k];
      if (mode == 1) m->run.method = FDC_METHOD_IMPLICIT;
      if (mode == 2) m->run.step = 0.05;
      check_step(m, mode == 0 ? "erk" : mode == 1 ? "implicit" : "fixed step");
      fdc_model_free(m);
    }
  }
}

/* The step row itself: t = 1.234567 is 10 x 0.1234567 in floating point
   too (python3: 10 * 0.1234567 == 1.234567). */
static void test_step_row(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "step_ramp.xml", NULL);
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_OK);
  assert_near(r.t[10], 1.234567, 0.0);
  assert_near(rt_at(&r, 10, 0), 1.0, 0.0);   /* s.y: after the step */
  assert_near(rt_at(&r, 10, 1), 0.0, 1e-12); /* i.y: nothing integrated yet */
  assert_near(rt_at(&r, 9, 0), 0.0, 0.0);    /* the row before */
  /* 11 x 0.1234567 - 1.234567 = 0.1234567 */
  assert_near(rt_at(&r, 11, 1), 0.1234567, 1e-12);
  rt_record_free(&r);
  fdc_model_free(m);
}

/* ---- no states ----------------------------------------------------------- */

/* Without states each output time is one row: 0, 0.25, ..., 1 (y = 3 t). */
static void test_stateless_rows(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "stateless.xml", NULL);
  assert_int_equal(m->nx, 0);
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_OK);
  assert_int_equal(r.rows, 5);
  for (int i = 0; i < 5; i++) {
    assert_near(r.t[i], 0.25 * i, 0.0);
    assert_near(rt_at(&r, i, 0), 0.75 * i, 0.0);
  }
  rt_record_free(&r);
  fdc_model_free(m);
}

/* ---- algebraic loop -------------------------------------------------------- */

static void test_algebraic_loop_paths(void **state) {
  (void)state;
  rt_diag rd;
  rt_load_fails(DIAGRAMS "loop_two_subsystems.xml", &rd);
  const char *first = rd.d.first;
  assert_non_null(strstr(first, DIAGRAMS "loop_two_subsystems.xml:"));
  const char *loop = strstr(first, "algebraic loop");
  assert_non_null(loop);
  /* The loop as written: "A -> B -> C -> A", every block by its full path
     (which block it starts from is the runtime's choice). */
  const char *list = strstr(loop, "): ");
  assert_non_null(list);
  list += 3;
  char text[600];
  snprintf(text, sizeof text, "%s", list);
  char *names[8];
  int n = 0;
  for (char *tok = strtok(text, " ->"); tok && n < 8; tok = strtok(NULL, " ->"))
    names[n++] = tok;
  assert_int_equal(n, 4);
  assert_string_equal(names[0], names[3]);
  static const char *const on_loop[] = {"ctrl.k", "plant.act.g", "err"};
  for (int k = 0; k < 3; k++) {
    int found = 0;
    for (int i = 0; i < 3; i++)
      found += strcmp(names[i], on_loop[k]) == 0;
    assert_int_equal(found, 1);
  }
  /* Signals flow ctrl.k -> plant.act.g -> err -> ctrl.k; whatever the
     start, each name is followed by the next one around. */
  for (int i = 0; i < 3; i++) {
    int k = 0;
    while (strcmp(names[i], on_loop[k]) != 0)
      k++;
    assert_string_equal(names[i + 1], on_loop[(k + 1) % 3]);
  }
  /* A note per block, located at its element, with its type. */
  const char *all = rt_diag_text(&rd);
  assert_non_null(
      strstr(all, "loop_two_subsystems.xml:12: note: 'ctrl.k' (Gain) is on the loop"));
  assert_non_null(strstr(
      all, "loop_two_subsystems.xml:19: note: 'plant.act.g' (Gain) is on the loop"));
  assert_non_null(
      strstr(all, "loop_two_subsystems.xml:31: note: 'err' (Sum) is on the loop"));
  /* The integrator reads the loop but is not on it; neither is ref. */
  assert_null(strstr(all, "'i' (Integrator)"));
  assert_null(strstr(all, "'ref'"));
  rt_diag_close(&rd);
}

/* ---- a run that fails part-way ---------------------------------------------- */

/*
 * overflow.xml: from t = 2.5 the square of 1e200 (t - 2.5) is inf. The
 * run ends with status 4, naming the time and the block, and keeps the
 * rows 0, 0.5, ..., 2.5, in which area = t^2/2 and acc = 0.
 */
static void test_failure_in_process(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "overflow.xml", NULL);
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_ERR_SOLVER);
  assert_int_equal(res.exit_code, FDC_ERR_SOLVER);
  assert_int_equal(r.rows, 6);
  assert_int_equal(res.rows, 6);
  assert_near(res.t_end, 2.5, 0.0);
  for (int i = 0; i < 6; i++) {
    assert_near(r.t[i], 0.5 * i, 0.0);
    assert_near(rt_at(&r, i, 0), r.t[i] * r.t[i] / 2, 1e-9);
    assert_near(rt_at(&r, i, 1), 0.0, 0.0);
  }
  assert_non_null(strstr(res.message, "block 'sq'"));
  assert_non_null(strstr(res.message, "output kept up to t = 2.5"));
  rt_record_free(&r);
  fdc_model_free(m);
}

static void test_failure_through_fdcrun(void **state) {
  (void)state;
  char dir[1024], csv[1200], args[3000];
  rt_tmpdir("numerics_failure", dir, sizeof dir);
  snprintf(csv, sizeof csv, "%s/overflow.csv", dir);
  snprintf(args, sizeof args, "'%s' -o '%s'", DIAGRAMS "overflow.xml", csv);
  rt_run_result r = rt_fdcrun(dir, args);
  if (r.status != 4) fprintf(stderr, "stderr: %s\n", r.err);
  assert_int_equal(r.status, 4);
  assert_string_equal(r.out, "");
  /* "fdcrun: simulation failed at t = T: block 'sq' (Product): output sq.y
     is inf (the model diverges here, ...); output kept up to t = 2.5", T
     the first time the derivative was not finite: after 2.5, within the
     step towards the next output at 3. */
  const char *msg = strstr(r.err, "simulation failed at t = ");
  assert_non_null(msg);
  double t_fail = strtod(msg + strlen("simulation failed at t = "), NULL);
  assert_true(t_fail > 2.5 && t_fail <= 3.0);
  assert_non_null(
      strstr(msg, ": block 'sq' (Product): output sq.y is inf (the model diverges here"));
  assert_non_null(strstr(msg, "output kept up to t = 2.5\n"));
  rt_run_free(&r);

  char *text = rt_read_file(csv);
  assert_non_null(text);
  assert_int_equal(rt_count_lines(text), 7); /* header + 6 rows */
  char line[300];
  assert_int_equal(rt_line(text, 0, line, sizeof line), 0);
  assert_string_equal(line, "time,area.y,acc.y");
  for (int i = 0; i < 6; i++) {
    assert_int_equal(rt_line(text, i + 1, line, sizeof line), 0);
    double t, area, acc;
    assert_int_equal(sscanf(line, "%lf,%lf,%lf", &t, &area, &acc), 3);
    assert_near(t, 0.5 * i, 0.0);
    assert_near(area, t * t / 2, 1e-9);
    assert_near(acc, 0.0, 0.0);
  }
  /* Complete rows only: the file ends with a newline. */
  assert_int_equal(text[strlen(text) - 1], '\n');
  free(text);
  rt_rm_rf(dir);
}

/* ---- stop conditions ------------------------------------------------------- */

/* ramp_stop.xml: x = 1 + 2 t rises above 4 at t = (4 - 1) / 2 = 1.5. */
static void test_stop_above(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "ramp_stop.xml", NULL);
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_OK);
  assert_int_equal(res.stop_fired, 0);
  assert_int_equal(res.exit_code, 19);
  assert_near(res.t_end, 1.5, 1e-9);
  /* Rows at 0, 0.4, 0.8, 1.2, then the stop row. */
  assert_int_equal(r.rows, 5);
  assert_near(r.t[4], 1.5, 1e-9);
  assert_near(rt_at(&r, 4, 0), 4.0, 1e-9);
  for (int i = 0; i < 4; i++)
    assert_true(rt_at(&r, i, 0) < 4.0);
  assert_non_null(strstr(res.message, "stop condition 'x.y above 4' reached at t = 1.5"));
  rt_record_free(&r);
  fdc_model_free(m);
}

static void test_stop_exit_code_through_fdcrun(void **state) {
  (void)state;
  char dir[1024], csv[1200], args[3000];
  rt_tmpdir("numerics_stop", dir, sizeof dir);
  snprintf(csv, sizeof csv, "%s/ramp.csv", dir);
  snprintf(args, sizeof args, "'%s' -o '%s'", DIAGRAMS "ramp_stop.xml", csv);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 19);
  assert_non_null(strstr(r.err, "stop condition 'x.y above 4' reached at t = 1.5"));
  rt_run_free(&r);
  char *text = rt_read_file(csv);
  assert_non_null(text);
  char line[300];
  int n = rt_count_lines(text);
  assert_int_equal(rt_line(text, n - 1, line, sizeof line), 0);
  double t, x;
  assert_int_equal(sscanf(line, "%lf,%lf", &t, &x), 2);
  assert_near(t, 1.5, 1e-9);
  assert_near(x, 4.0, 1e-9);
  free(text);
  remove(csv);

  /* cosine_stop.xml: no exit= means 0. */
  snprintf(args, sizeof args, "'%s' -o '%s'", DIAGRAMS "cosine_stop.xml", csv);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  assert_non_null(
      strstr(r.err, "stop condition 'pos.y below 0' reached at t = 0.785398163"));
  rt_run_free(&r);
  rt_rm_rf(dir);
}

/* cosine_stop.xml: cos 2t falls below 0 first at pi/4 = 0.7853981633974483. */
static void test_stop_below(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "cosine_stop.xml", NULL);
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_OK);
  assert_int_equal(res.stop_fired, 0);
  assert_int_equal(res.exit_code, 0);
  assert_near(res.t_end, 0.7853981633974483, 1e-8);
  assert_near(r.t[r.rows - 1], 0.7853981633974483, 1e-8);
  assert_near(rt_at(&r, r.rows - 1, 0), 0.0, 1e-8);
  /* Rows at 0, 0.25, 0.5, 0.75 before it: cos 1.5 = 0.0707372016677029. */
  assert_int_equal(r.rows, 5);
  assert_near(rt_at(&r, 3, 0), 0.0707372016677029, 1e-8);
  rt_record_free(&r);
  fdc_model_free(m);
}

/* many_stops.xml: 65 conditions, only the last fires (x = 1 + 2 t above 4
   at t = 1.5, exit 17), with either method. */
static void test_last_of_many_stops(void **state) {
  (void)state;
  for (int implicit = 0; implicit < 2; implicit++) {
    fdc_model *m = rt_load(DIAGRAMS "many_stops.xml", NULL);
    assert_int_equal(m->nstops, 65);
    if (implicit) m->run.method = FDC_METHOD_IMPLICIT;
    rt_record r;
    fdc_run_result res;
    assert_int_equal(run(m, &r, &res), FDC_OK);
    assert_int_equal(res.stop_fired, 64);
    assert_int_equal(res.exit_code, 17);
    assert_near(res.t_end, 1.5, 1e-8);
    assert_non_null(
        strstr(res.message, "stop condition 'x.y above 4' reached at t = 1.5"));
    rt_record_free(&r);
    fdc_model_free(m);
  }
  char dir[1024], args[3000];
  rt_tmpdir("numerics_many_stops", dir, sizeof dir);
  snprintf(args, sizeof args, "'%s' -o /dev/null", DIAGRAMS "many_stops.xml");
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 17);
  assert_non_null(strstr(r.err, "stop condition 'x.y above 4' reached at t = 1.5"));
  rt_run_free(&r);
  rt_rm_rf(dir);
}

/* A condition that already holds at the start ends the run at once, with
   the start row only. */
static void test_stop_at_start(void **state) {
  (void)state;
  fdc_model *m = rt_load(DIAGRAMS "ramp_stop.xml", NULL);
  assert_int_equal(m->nstops, 1);
  m->stops[0].threshold = 0.5; /* x(0) = 1 is above already */
  rt_record r;
  fdc_run_result res;
  assert_int_equal(run(m, &r, &res), FDC_OK);
  assert_int_equal(res.exit_code, 19);
  assert_int_equal(r.rows, 1);
  assert_near(res.t_end, 0.0, 0.0);
  rt_record_free(&r);
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_oscillator_closed_form),
      cmocka_unit_test(test_oscillator_adaptive),
      cmocka_unit_test(test_oscillator_implicit),
      cmocka_unit_test(test_oscillator_fixed_step),
      cmocka_unit_test(test_step_exact),
      cmocka_unit_test(test_step_row),
      cmocka_unit_test(test_stateless_rows),
      cmocka_unit_test(test_algebraic_loop_paths),
      cmocka_unit_test(test_failure_in_process),
      cmocka_unit_test(test_failure_through_fdcrun),
      cmocka_unit_test(test_stop_above),
      cmocka_unit_test(test_stop_below),
      cmocka_unit_test(test_stop_at_start),
      cmocka_unit_test(test_last_of_many_stops),
      cmocka_unit_test(test_stop_exit_code_through_fdcrun),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
