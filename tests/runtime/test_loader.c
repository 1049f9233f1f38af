/*
 * Loading and building diagrams, and fdcrun's own commands:
 *   - a hierarchy three subsystems deep with a parameter handed down by
 *     ref= through every level, data files read with and without as=,
 *     a library found on the library path (-I);
 *   - --set on a primitive and on subsystem parameters (at the top of a
 *     hierarchy and in its middle), and --set mistakes;
 *   - element names declared on subsystem ports in signal and state
 *     names (ac.x.V), the CSV header (time first, ac.x.V, c3.y[3]), --log;
 *   - fdcrun check (the evaluation order), blocks, help, --version, and
 *     the exit code 2 for every kind of command-line mistake;
 *   - --start, --stop, --dt-out held to the diagram's rules, and a
 *     diagram's dt-out kept when --stop moves the stop;
 *   - signal, state and --set names some 700 characters long, ten
 *     subsystems deep, kept whole;
 *   - --init applied by fdc_cli_load (so by every command), and a
 *     linearisation without outputs evaluating the derivatives alone.
 *
 * The diagrams are in tests/runtime/diagrams/ (hierarchy.xml states the
 * closed form it is checked against).
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_support.h"

#include "fdc/registry.h"
#include "fdc/status.h"
#include "cli.h"
#include "instance.h"
#include "lin.h"

#define DIAGRAMS  "tests/runtime/diagrams/"
#define HIERARCHY DIAGRAMS "hierarchy.xml"

/* The numbers of the block at path: its parameter `name`. */
static const fdc_value *param_of(const fdc_model *m, const char *path, const char *name) {
  fdc_model_block *mb = fdc_model_find_block(m, path);
  if (!mb) fprintf(stderr, "no block '%s'\n", path);
  assert_non_null(mb);
  int k = fdc_param_index(mb->b.type, name);
  assert_true(k >= 0);
  return &mb->values[k];
}

/* ---- hierarchy, refs, data files ---------------------------------------- */

static void test_hierarchy_refs_and_data(void **state) {
  (void)state;
  fdc_model *m = rt_load(HIERARCHY, NULL);
  assert_non_null(m);
  /* Flattened: the subsystems leave only their primitive blocks. */
  assert_int_equal(m->nblocks, 5);
  assert_non_null(fdc_model_find_block(m, "ac.mid.inner.g"));
  assert_non_null(fdc_model_find_block(m, "ac.int"));
  assert_null(fdc_model_find_block(m, "ac.mid"));
  /* gains.k = 3 (data/gains.xml, as="gains"), through ac.k, ac.mid.k and
     ac.mid.inner.k to the Gain three levels down. */
  const fdc_value *K = param_of(m, "ac.mid.inner.g", "K");
  assert_int_equal(K->count, 1);
  assert_near(K->v[0], 3.0, 0.0);
  /* The same data entry used directly at the top. */
  assert_near(param_of(m, "direct", "K")->v[0], 3.0, 0.0);
  /* x_init from data/initial.xml, read without as=: a plain name. */
  const fdc_value *x0 = param_of(m, "ac.int", "x0");
  assert_int_equal(x0->count, 2);
  assert_near(x0->v[0], 0.5, 0.0);
  assert_near(x0->v[1], -0.5, 0.0);
  const fdc_value *u = param_of(m, "u", "value");
  assert_int_equal(u->count, 2);
  assert_near(u->v[1], 2.0, 0.0);
  /* The right-hand side at t = 0: d(ac.x)/dt = k u = [3 6]. */
  assert_int_equal(m->nx, 2);
  double dx[2];
  fdc_model_derivatives(m, 0.0, m->x0, dx);
  int iV = fdc_model_find_state(m, "ac.x.V"), ia = fdc_model_find_state(m, "ac.x.alpha");
  assert_true(iV >= 0 && ia >= 0);
  assert_near(m->x0[iV], 0.5, 0.0);
  assert_near(m->x0[ia], -0.5, 0.0);
  assert_near(dx[iV], 3.0, 0.0);
  assert_near(dx[ia], 6.0, 0.0);
  fdc_model_free(m);
}

/* lib= finds a library on the library path (-I), and only there; a
   subsystem parameter the block leaves out takes the definition's
   default (Outer's x0 = "0 0"). */
static void test_library_path_and_default(void **state) {
  (void)state;
  fdc_diag d;
  fdc_diag_init(&d, NULL);
  assert_null(fdc_model_load(DIAGRAMS "lib_include.xml", NULL, 0, NULL, &d));
  assert_non_null(strstr(d.first,
                         "lib_include.xml:5: error: include lib='hierarchy_lib.xml': "
                         "not found on the library path"));
  const char *dirs[] = {DIAGRAMS "lib"};
  fdc_diag_init(&d, stderr);
  fdc_model *m = fdc_model_load(DIAGRAMS "lib_include.xml", dirs, 1, NULL, &d);
  assert_non_null(m);
  assert_near(param_of(m, "amp.g", "K")->v[0], 4.0, 0.0);
  const fdc_value *x0 = param_of(m, "ac.int", "x0");
  assert_int_equal(x0->count, 2);
  assert_near(x0->v[0], 0.0, 0.0);
  assert_near(x0->v[1], 0.0, 0.0);
  fdc_model_free(m);
}

/* ---- --set -------------------------------------------------------------- */

static void test_set_overrides(void **state) {
  (void)state;
  fdc_override ov[] = {
      {"direct.K", "4", 0}, /* a primitive's parameter */
      {"ac.k", "6", 0},     /* a subsystem parameter: reaches ac.mid.inner.g */
  };
  fdc_build_options opt = {.overrides = ov, .noverrides = 2};
  fdc_model *m = rt_load(HIERARCHY, &opt);
  assert_non_null(m);
  assert_true(ov[0].used && ov[1].used);
  assert_near(param_of(m, "direct", "K")->v[0], 4.0, 0.0);
  assert_near(param_of(m, "ac.mid.inner.g", "K")->v[0], 6.0, 0.0);
  /* Not overridden: still from the data files. */
  assert_near(param_of(m, "ac.int", "x0")->v[0], 0.5, 0.0);
  fdc_model_free(m);

  /* A parameter in the middle of the hierarchy (ac.mid.k), and a
     subsystem parameter the diagram gives by ref (ac.x0). */
  fdc_override mid[] = {{"ac.mid.k", "-2", 0}, {"ac.x0", "1 1", 0}};
  fdc_build_options opt2 = {.overrides = mid, .noverrides = 2};
  m = rt_load(HIERARCHY, &opt2);
  assert_non_null(m);
  assert_near(param_of(m, "ac.mid.inner.g", "K")->v[0], -2.0, 0.0);
  assert_near(param_of(m, "ac.int", "x0")->v[1], 1.0, 0.0);
  fdc_model_free(m);
}

static void test_set_mistakes(void **state) {
  (void)state;
  fdc_diag d;
  fdc_override unknown[] = {{"ac.gain", "1", 0}};
  fdc_build_options opt = {.overrides = unknown, .noverrides = 1};
  fdc_diag_init(&d, NULL);
  assert_null(fdc_model_load(HIERARCHY, NULL, 0, &opt, &d));
  assert_string_equal(d.first, "fdcrun: error: --set ac.gain: no block or subsystem "
                               "parameter of that name, nor a data entry");

  fdc_override bad[] = {{"direct.K", "four", 0}};
  fdc_build_options opt2 = {.overrides = bad, .noverrides = 1};
  fdc_diag_init(&d, NULL);
  assert_null(fdc_model_load(HIERARCHY, NULL, 0, &opt2, &d));
  assert_non_null(strstr(d.first, "hierarchy.xml:"));
  assert_non_null(
      strstr(d.first, "block 'direct': --set direct.K: 'four' is not a number"));
}

/*
 * --set reaches data entries and single elements, counting from 1 as
 * fdc_sim_set does: the Beaver's mass is GM1's 10th number, 2288.231 kg
 * (shared/beaver-model.md); doubled to 4576.462 through the data entry,
 * through the Beaver's parameter, and as row 1, column 10. Every block
 * that reads GM1 sees it; the other nine numbers stay.
 */
static void test_set_elements_and_data(void **state) {
  (void)state;
  static const char *const keys[] = {"aircraft.GM1[10]", "beaver.GM1[10]",
                                     "beaver.GM1[1,10]"};
  for (int i = 0; i < 3; i++) {
    fdc_override ov[] = {{keys[i], "4576.462", 0}};
    fdc_build_options opt = {.overrides = ov, .noverrides = 1};
    fdc_model *m = rt_load("diagrams/beaver.xml", &opt);
    assert_non_null(m);
    assert_true(ov[0].used);
    const char *readers[] = {"beaver.eom.odes.vabdot", "beaver.addout.accel",
                             "beaver.aero.dimless"};
    for (int k = 0; k < 3; k++) {
      const fdc_value *v = param_of(m, readers[k], "GM1");
      assert_int_equal(v->count, 10);
      assert_near(v->v[9], 4576.462, 0.0);
      assert_near(v->v[0], 1.5875, 0.0);  /* cbar [m] */
      assert_near(v->v[3], 5368.39, 0.0); /* Ix [kg m^2] */
    }
    fdc_model_free(m);
  }
  /* Two elements of one entry, and a whole entry: applied in order. */
  fdc_override two[] = {{"aircraft.GM1[1]", "2", 0}, {"aircraft.GM1[2]", "15", 0}};
  fdc_build_options opt2 = {.overrides = two, .noverrides = 2};
  fdc_model *m = rt_load("diagrams/beaver.xml", &opt2);
  assert_non_null(m);
  assert_near(param_of(m, "beaver.aero.dimless", "GM1")->v[0], 2.0, 0.0);
  assert_near(param_of(m, "beaver.aero.dimless", "GM1")->v[1], 15.0, 0.0);
  fdc_model_free(m);

  /* Mistakes: the command line's (exit 2), the nearest name suggested. */
  static const char *const wrong[][2] = {
      {"beaver.GM[10]", "(did you mean 'beaver.GM1'?)"},
      {"aircraft.GM2", "(did you mean 'aircraft.GM1'?)"},
      {"aircraft.GM1[11]", "no such element: the value is 1x10"},
      {"beaver.GM1[0]", "counting from 1"},
      {"aircraft.GM1[3]", "an element takes one number"},
  };
  for (int i = 0; i < 5; i++) {
    fdc_override ov[] = {{wrong[i][0], i == 4 ? "1 2" : "1", 0}};
    fdc_build_options opt = {.overrides = ov, .noverrides = 1};
    fdc_diag d;
    fdc_diag_init(&d, NULL);
    assert_null(fdc_model_load("diagrams/beaver.xml", NULL, 0, &opt, &d));
    if (!strstr(d.first, wrong[i][1])) fprintf(stderr, "%s: %s\n", wrong[i][0], d.first);
    assert_non_null(strstr(d.first, wrong[i][1]));
    assert_int_equal(fdc_diag_status(&d), FDC_ERR_USAGE);
  }
}

/*
 * The same through fdcrun, with physics: from the trim (q = p = r = 0,
 * theta = alpha, phi = 0, lift and thrust balancing the weight m g), a
 * doubled mass leaves the aerodynamic and engine forces as they were and
 * doubles gravity, so the normal-force balance is short by m g:
 *   alphadot = (-Fx sin a + Fz cos a) / (2 m V cos b)
 *            = m g cos(theta - alpha) / (2 m V cos b) = g / (2 V cos b),
 * V = 35 m/s, b = beta of the trim, g the atmosphere's at 609.6 m.
 */
static void test_set_element_on_the_command_line(void **state) {
  (void)state;
  char dir[1024];
  rt_tmpdir("loader_set_element", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(
      dir, "diagrams/beaver.xml --stop 0.1 --dt-out 0.1 --log beaver.x "
           "--log beaver.xdot --log beaver.yatm --set 'aircraft.GM1[10]=4576.462'");
  assert_int_equal(r.status, 0);
  char row[4096];
  assert_int_equal(rt_line(r.out, 1, row, sizeof row), 0);
  /* time, x (12), xdot (12), yatm (rho ps T mu g) */
  double v[40];
  int n = 0;
  for (char *c = row; n < 40 && *c;) {
    v[n++] = strtod(c, &c);
    if (*c == ',') c++;
  }
  assert_int_equal(n, 1 + 12 + 12 + 5);
  double V = v[1], beta = v[3], alphadot = v[1 + 12 + 1], g = v[1 + 24 + 4];
  assert_near(V, 35.0, 0.0);
  assert_near(alphadot, g / (2 * V * cos(beta)), 1e-9);
  rt_run_free(&r);
  r = rt_fdcrun(dir, "diagrams/beaver.xml --stop 1 --set 'beaver.GM[10]=1'");
  assert_int_equal(r.status, 2);
  assert_non_null(strstr(r.err, "did you mean 'beaver.GM1'?"));
  rt_run_free(&r);
  rt_rm_rf(dir);
}

/*
 * Element names carry through blocks that keep a width: in
 * elevator_step.xml the trim value uaero and the step are summed into
 * beaver.uaero, so uaero.y is named de da dr df as beaver.uaero is. The
 * trim frees de by name and finds FDC 1.4's published elevator,
 * -0.108711003 rad (the diagram's own comment and shared/beaver-model.md),
 * and an operating point made from beaver.xml applies to elevator_step.xml.
 */
static void test_elements_carry_through_sum(void **state) {
  (void)state;
  char dir[1024], args[3000];
  rt_tmpdir("loader_carry", dir, sizeof dir);
  snprintf(args, sizeof args,
           "trim diagrams/examples/elevator_step.xml --V 35 --H 609.6 --free de,da,dr,pz "
           "-o '%s/step_op.xml'",
           dir);
  rt_run_result r = rt_fdcrun(dir, args);
  if (r.status != 0) fprintf(stderr, "%s\n", r.err);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  char path[1200];
  snprintf(path, sizeof path, "%s/step_op.xml", dir);
  char *op = rt_read_file(path);
  assert_non_null(op);
  const char *de = strstr(op, "<input name=\"uaero.y.de\" value=\"");
  assert_non_null(de);
  assert_near(strtod(de + strlen("<input name=\"uaero.y.de\" value=\""), NULL),
              -0.108711003, 1e-6);
  free(op);

  snprintf(args, sizeof args,
           "trim diagrams/beaver.xml --V 35 --H 609.6 --free de,da,dr,pz -o '%s/op.xml'",
           dir);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  snprintf(
      args, sizeof args,
      "diagrams/examples/elevator_step.xml --stop 0.5 --init '%s/op.xml' -o '%s/s.csv'",
      dir, dir);
  r = rt_fdcrun(dir, args);
  if (r.status != 0) fprintf(stderr, "%s\n", r.err);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  /* By name in the library too: uaero.y.de is an input of elevator_step. */
  fdc_model *m = rt_load("diagrams/examples/elevator_step.xml", NULL);
  assert_non_null(m);
  int sg, el;
  char err[600];
  assert_int_equal(fdc_model_find_signal(m, "uaero.y.de", &sg, &el, err, sizeof err), 0);
  assert_int_equal(el, 0);
  assert_int_equal(fdc_model_find_signal(m, "de_step.y.de", &sg, &el, err, sizeof err),
                   0);
  fdc_model_free(m);
  rt_rm_rf(dir);
}

/* ---- names ---------------------------------------------------------------- */

static void test_element_names(void **state) {
  (void)state;
  fdc_model *m = rt_load(HIERARCHY, NULL);
  assert_non_null(m);
  int s, e, s2, e2;
  char err[600];
  /* The outport declares elements="V alpha": the integrator's output is
     shown as ac.x, its elements ac.x.V and ac.x.alpha. */
  assert_int_equal(fdc_model_find_signal(m, "ac.x.V", &s, &e, err, sizeof err), 0);
  assert_int_equal(e, 0);
  assert_string_equal(m->signals[s].name, "ac.x");
  assert_int_equal(fdc_model_find_signal(m, "ac.x.alpha", &s2, &e2, err, sizeof err), 0);
  assert_int_equal(s2, s);
  assert_int_equal(e2, 1);
  /* The same signal by its block port, and as an element by index. */
  assert_int_equal(fdc_model_find_signal(m, "ac.int.y", &s2, &e2, err, sizeof err), 0);
  assert_int_equal(s2, s);
  assert_int_equal(e2, -1);
  assert_int_equal(fdc_model_find_signal(m, "ac.x[2]", &s2, &e2, err, sizeof err), 0);
  assert_int_equal(e2, 1);
  char name[300];
  fdc_element_name(&m->signals[s], 1, name, sizeof name);
  assert_string_equal(name, "ac.x.alpha");
  /* A signal without element names: y[k], from 1. */
  assert_int_equal(fdc_model_find_signal(m, "c3.y", &s2, &e2, err, sizeof err), 0);
  fdc_element_name(&m->signals[s2], 2, name, sizeof name);
  assert_string_equal(name, "c3.y[3]");
  /* A misspelt element. */
  assert_int_equal(fdc_model_find_signal(m, "ac.x.alfa", &s2, &e2, err, sizeof err), -1);
  assert_string_equal(err, "signal 'ac.x' has no element 'alfa'");
  fdc_model_free(m);
}

/* fdcrun -o: the header names every column; the rows follow the closed
   form ac.x = [0.5 + 3t, -0.5 + 6t] (see hierarchy.xml). */
static void test_csv_header_and_rows(void **state) {
  (void)state;
  char dir[1024], csv[1200], args[3000], line[1000];
  rt_scratch("loader_csv", dir, sizeof dir);
  snprintf(csv, sizeof csv, "%s/hierarchy.csv", dir);
  snprintf(args, sizeof args, "'%s' -o '%s'", HIERARCHY, csv);
  rt_run_result r = rt_fdcrun(dir, args);
  if (r.status != 0) fprintf(stderr, "%s", r.err);
  assert_int_equal(r.status, 0);
  assert_string_equal(r.out, "");
  rt_run_free(&r);
  char *text = rt_read_file(csv);
  assert_non_null(text);
  assert_int_equal(rt_line(text, 0, line, sizeof line), 0);
  assert_string_equal(line,
                      "time,ac.x.V,ac.x.alpha,c3.y[1],c3.y[2],c3.y[3],c3.y[3],ac.x.alpha,"
                      "direct.y[1],direct.y[2]");
  assert_int_equal(rt_count_lines(text), 4); /* t = 0, 0.5, 1 */
  for (int i = 0; i < 3; i++) {
    double v[10];
    assert_int_equal(rt_line(text, i + 1, line, sizeof line), 0);
    assert_int_equal(sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1],
                            &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]),
                     10);
    double t = 0.5 * i;
    assert_near(v[0], t, 0.0);
    assert_near(v[1], 0.5 + 3 * t, 1e-9);
    assert_near(v[2], -0.5 + 6 * t, 1e-9);
    assert_near(v[3], 7, 0.0);
    assert_near(v[5], 9, 0.0);
    assert_near(v[6], 9, 0.0);
    assert_near(v[7], v[2], 0.0);
    assert_near(v[8], 3, 0.0);
    assert_near(v[9], 6, 0.0);
  }
  free(text);

  /* A --log that names no signal: the command line's mistake, exit 2, and
     no file. */
  remove(csv);
  snprintf(args, sizeof args, "'%s' -o '%s' --log ac.x.alfa", HIERARCHY, csv);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, FDC_ERR_USAGE);
  assert_non_null(strstr(r.err, "--log ac.x.alfa: signal 'ac.x' has no element 'alfa'"));
  assert_false(rt_exists(csv));
  rt_run_free(&r);

  /* --set (k = 6 at the top of the hierarchy, K = 4 on the primitive)
     and --log, which replaces the diagram's log:
     ac.x.alpha(1) = -0.5 + 2 k = 11.5. */
  snprintf(args, sizeof args,
           "'%s' -o '%s' --set ac.k=6 --set direct.K=4 --log ac.x.alpha --log direct.y "
           "--stop 1 "
           "--dt-out 1",
           HIERARCHY, csv);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  text = rt_read_file(csv);
  assert_non_null(text);
  assert_int_equal(rt_line(text, 0, line, sizeof line), 0);
  assert_string_equal(line, "time,ac.x.alpha,direct.y[1],direct.y[2]");
  assert_int_equal(rt_count_lines(text), 3);
  assert_int_equal(rt_line(text, 2, line, sizeof line), 0);
  double t, alpha, d1, d2;
  assert_int_equal(sscanf(line, "%lf,%lf,%lf,%lf", &t, &alpha, &d1, &d2), 4);
  assert_near(t, 1.0, 0.0);
  assert_near(alpha, 11.5, 1e-9);
  assert_near(d1, 4.0, 0.0);
  assert_near(d2, 8.0, 0.0);
  free(text);
  remove(csv);
}

/* ---- fdcrun check, blocks, help, --version ---------------------------- */

static void test_check_prints_order(void **state) {
  (void)state;
  char dir[1024], line[1000];
  rt_scratch("loader_check", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(dir, "check '" DIAGRAMS "order.xml'");
  assert_int_equal(r.status, 0);
  assert_string_equal(r.err, "");
  assert_int_equal(rt_line(r.out, 0, line, sizeof line), 0);
  assert_string_equal(line, DIAGRAMS
                      "order.xml: 4 blocks, 1 states, 4 signals; no algebraic loop");
  assert_int_equal(rt_line(r.out, 1, line, sizeof line), 0);
  assert_string_equal(line, "evaluation order:");
  /* Lines "  N  path  type"; the data flows c -> g1 -> g2 (the
     integrator's input has no feedthrough, so its place is free). */
  int pos_c = -1, pos_g1 = -1, pos_g2 = -1, pos_i = -1;
  for (int k = 0; k < 4; k++) {
    int n;
    char path[100], type[100];
    assert_int_equal(rt_line(r.out, 2 + k, line, sizeof line), 0);
    assert_int_equal(sscanf(line, "%d %99s %99s", &n, path, type), 3);
    assert_int_equal(n, k + 1);
    if (!strcmp(path, "c")) pos_c = k, assert_string_equal(type, "Constant");
    if (!strcmp(path, "g1")) pos_g1 = k, assert_string_equal(type, "Gain");
    if (!strcmp(path, "g2")) pos_g2 = k, assert_string_equal(type, "Gain");
    if (!strcmp(path, "i")) pos_i = k, assert_string_equal(type, "Integrator");
  }
  assert_true(pos_c >= 0 && pos_i >= 0);
  assert_true(pos_c < pos_g1 && pos_g1 < pos_g2);
  assert_int_equal(rt_line(r.out, 6, line, sizeof line), 0);
  assert_string_equal(line, "states:");
  assert_int_equal(rt_line(r.out, 7, line, sizeof line), 0);
  assert_non_null(strstr(line, "i.y"));
  rt_run_free(&r);

  /* In a hierarchy the paths are full and the states carry the port's
     element names. */
  r = rt_fdcrun(dir, "check '" HIERARCHY "'");
  assert_int_equal(r.status, 0);
  assert_non_null(strstr(r.out, "ac.mid.inner.g"));
  assert_non_null(strstr(r.out, "  1  ac.x.V\n"));
  assert_non_null(strstr(r.out, "  2  ac.x.alpha\n"));
  rt_run_free(&r);
}

static void test_blocks_lists_every_type(void **state) {
  (void)state;
  char dir[1024], line[1000];
  rt_scratch("loader_blocks", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(dir, "blocks");
  assert_int_equal(r.status, 0);
  int n;
  const fdc_block_type *const *types = fdc_block_types(&n);
  assert_true(n > 0);
  assert_int_equal(rt_count_lines(r.out), n);
  for (int i = 0; i < n; i++) {
    int found = 0;
    for (int k = 0; rt_line(r.out, k, line, sizeof line) == 0; k++) {
      size_t len = strlen(types[i]->name);
      if (strncmp(line, types[i]->name, len) == 0 && line[len] == ' ' &&
          strstr(line, types[i]->summary))
        found = 1;
    }
    if (!found) fprintf(stderr, "fdcrun blocks does not list %s\n", types[i]->name);
    assert_true(found);
    /* The lookup is a binary search: it needs the list in strcmp order,
       and it must find every type by its name. */
    if (i > 0) assert_true(strcmp(types[i - 1]->name, types[i]->name) < 0);
    assert_ptr_equal(fdc_find_block_type(types[i]->name), types[i]);
  }
  /* The generic ones by name, so an empty registry cannot pass. */
  static const char *const some[] = {"Gain", "Sum", "Integrator", "Step", "Constant"};
  for (int i = 0; i < 5; i++)
    assert_non_null(fdc_find_block_type(some[i]));
  rt_run_free(&r);
}

/*
 * The leading comment of blocks/core/<name>.c or blocks/fdc/<name>.c
 * without its comment markup:
 * "/" "*" and "*" "/" removed, and from every line the indentation, one
 * '*' and one space after it. Blank lines at either end are dropped.
 */
static char *leading_comment(const char *name) {
  char path[600];
  snprintf(path, sizeof path, "blocks/core/%s.c", name);
  char *src = rt_read_file(path);
  if (!src) {
    snprintf(path, sizeof path, "blocks/fdc/%s.c", name);
    src = rt_read_file(path);
  }
  assert_non_null(src);
  assert_int_equal(strncmp(src, "/*", 2), 0);
  char *end = strstr(src, "*/");
  assert_non_null(end);
  *end = '\0';
  size_t cap = strlen(src) + 1, n = 0;
  char *out = malloc(cap);
  const char *line = src + 2;
  while (line && *line) {
    const char *nl = strchr(line, '\n');
    const char *stop = nl ? nl : line + strlen(line);
    const char *c = line;
    if (line != src + 2) {
      while (c < stop && *c == ' ')
        c++;
      if (c < stop && *c == '*') {
        c++;
        if (c < stop && *c == ' ') c++;
      }
    }
    memcpy(out + n, c, (size_t)(stop - c));
    n += (size_t)(stop - c);
    out[n++] = '\n';
    line = nl ? nl + 1 : NULL;
  }
  out[n] = '\0';
  /* Trim blank space at both ends. */
  char *s = out;
  while (*s == ' ' || *s == '\n')
    s++;
  size_t len = strlen(s);
  while (len > 0 && (s[len - 1] == ' ' || s[len - 1] == '\n'))
    len--;
  memmove(out, s, len);
  out[len] = '\0';
  free(src);
  return out;
}

static void test_help_prints_comment(void **state) {
  (void)state;
  char dir[1024];
  rt_scratch("loader_help", dir, sizeof dir);
  static const char *const names[] = {"Gain", "Integrator", "Step"};
  for (int i = 0; i < 3; i++) {
    char args[200];
    snprintf(args, sizeof args, "help %s", names[i]);
    rt_run_result r = rt_fdcrun(dir, args);
    assert_int_equal(r.status, 0);
    char *comment = leading_comment(names[i]);
    /* Sanity of the extraction itself (Gain.c's first line). */
    static const char gain_first[] =
        "Gain: multiplication by a constant scalar, vector or matrix.\n";
    if (i == 0) assert_int_equal(strncmp(comment, gain_first, strlen(gain_first)), 0);
    /* The comment's own Ports and Parameters paragraphs (at its end in
       these three files) are not printed: the listing from the type's
       tables follows the prose instead. */
    char *lists = strstr(comment, "\n\nPorts\n");
    assert_non_null(lists);
    *lists = '\0';
    assert_null(strstr(r.out, "\nPorts\n"));
    assert_non_null(strstr(r.out, "\nInputs:\n"));
    size_t len = strlen(comment);
    if (strncmp(r.out, comment, len) != 0 || r.out[len] != '\n')
      fprintf(stderr, "fdcrun help %s printed:\n%s\nexpected it to begin with:\n%s\n",
              names[i], r.out, comment);
    assert_int_equal(strncmp(r.out, comment, len), 0);
    assert_int_equal(r.out[len], '\n');
    free(comment);
    rt_run_free(&r);
  }
  rt_run_result r = rt_fdcrun(dir, "help Gian");
  assert_int_equal(r.status, FDC_ERR_USAGE);
  assert_string_equal(r.out, "");
  assert_non_null(strstr(r.err, "no block type 'Gian' (did you mean 'Gain'?)"));
  rt_run_free(&r);
}

static void test_version(void **state) {
  (void)state;
  /* The version is the project's, from CMakeLists.txt. */
  char *cmake = rt_read_file("CMakeLists.txt");
  assert_non_null(cmake);
  const char *p = strstr(cmake, "project(fdc VERSION ");
  assert_non_null(p);
  p += strlen("project(fdc VERSION ");
  char version[40];
  size_t n = strspn(p, "0123456789.");
  assert_true(n > 0 && n < sizeof version);
  memcpy(version, p, n);
  version[n] = '\0';
  free(cmake);
  char dir[1024], want[100];
  rt_scratch("loader_version", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(dir, "--version");
  assert_int_equal(r.status, 0);
  snprintf(want, sizeof want, "fdcrun (fdc) %s\n", version);
  assert_string_equal(r.out, want);
  assert_string_equal(r.err, "");
  rt_run_free(&r);
  r = rt_fdcrun(dir, "--help");
  assert_int_equal(r.status, 0);
  assert_non_null(strstr(r.out, "usage: fdcrun DIAGRAM.xml"));
  assert_non_null(strstr(r.out, "exit codes:"));
  /* Every run option is in the help, -v among them. */
  const char *options[] = {"--stop", "--dt-out", "--method", "--seed",
                           "--set",  "--log",    "--init",   "--plan",
                           "-I",     "--plot",   "--quiet",  "-v, --verbose"};
  for (size_t i = 0; i < sizeof options / sizeof options[0]; i++)
    if (!strstr(r.out, options[i])) fail_msg("--help does not list %s", options[i]);
  rt_run_free(&r);
}

/* Every kind of command-line mistake: exit 2, a message on standard
   error starting "fdcrun: " (or the usage), nothing on standard output. */
static void test_usage_errors(void **state) {
  (void)state;
  char dir[1024];
  rt_scratch("loader_usage", dir, sizeof dir);
#define D "'" DIAGRAMS "order.xml'"
  static const struct {
    const char *args, *message;
  } cases[] = {
      {"", "usage: fdcrun"},
      {"--bogus " D, "unknown option '--bogus'"},
      {"check " D " --bogus", "unknown option '--bogus'"},
      {D " --stop", "--stop needs a value"},
      {D " --stop abc", "--stop: 'abc' is not a number"},
      {D " --stop 0x1p3", "--stop: '0x1p3' is not a decimal number"},
      {D " --stop 1e-999", "--stop: '1e-999' is too small for a double"},
      {D " --rtol -1", "--rtol must be positive"},
      {D " --dt-out 0", "--dt-out must be positive"},
      {D " --set noequals", "--set 'noequals': write --set BLOCKPATH.PARAM=VALUE"},
      {D " --set nodot=1", "--set 'nodot=1'"},
      {D " --method rk4", "--method 'rk4': use erk, implicit, or an ARKODE table name"},
      {D " " D, "more than one diagram given"},
      {"check", "no diagram given"},
      {"-o out.csv", "no diagram given"},
      {"help", "help needs a block type"},
      {"help Nonesuch", "no block type 'Nonesuch'"},
  };
#undef D
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    rt_run_result r = rt_fdcrun(dir, cases[i].args);
    if (r.status != FDC_ERR_USAGE || r.out[0] || !strstr(r.err, cases[i].message))
      fprintf(stderr, "fdcrun %s: exit %d\nstdout: %s\nstderr: %s\n", cases[i].args,
              r.status, r.out, r.err);
    assert_int_equal(r.status, FDC_ERR_USAGE);
    assert_string_equal(r.out, "");
    assert_non_null(strstr(r.err, cases[i].message));
    assert_true(strncmp(r.err, "fdcrun: ", 8) == 0 || strncmp(r.err, "usage: ", 7) == 0);
    rt_run_free(&r);
  }
  /* -o with a usage error leaves no file. */
  char out[1200], args[3000];
  snprintf(out, sizeof out, "%s/never.csv", dir);
  snprintf(args, sizeof args, "'%s' -o '%s' --stop abc", DIAGRAMS "order.xml", out);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, FDC_ERR_USAGE);
  assert_false(rt_exists(out));
  rt_run_free(&r);
}

/* ---- the experiment's times from the command line --------------------- */

/* fdc_cli_load of `fdcrun DIAGRAM ARGS...`; NULL with the error in d. */
static fdc_model *load_with(const char *diagram, const char *const *args, fdc_diag *d) {
  char *argv[16] = {"fdcrun", (char *)diagram};
  int argc = 2;
  for (; args[argc - 2]; argc++)
    argv[argc] = (char *)args[argc - 2];
  fdc_cli cli;
  assert_int_equal(fdc_cli_parse(&cli, argc, argv), 0);
  fdc_diag_init(d, NULL);
  fdc_model *m = fdc_cli_load(&cli, d);
  fdc_cli_free(&cli);
  return m;
}

/* A dt-out the diagram gives is kept when --stop moves the stop; without
   one, the default (a 100th of the span) follows the span given. */
static void test_cli_times_and_dt_out(void **state) {
  (void)state;
  fdc_diag d;
  fdc_model *m =
      load_with(DIAGRAMS "dt_out_given.xml", (const char *[]){"--stop", "20", NULL}, &d);
  assert_non_null(m);
  assert_true(m->run.stop == 20.0);
  assert_true(m->run.dt_out == 0.1);
  fdc_model_free(m);

  m = load_with(DIAGRAMS "dt_out_default.xml", (const char *[]){NULL}, &d);
  assert_non_null(m);
  assert_true(m->run.dt_out == 10.0 / 100);
  fdc_model_free(m);
  m = load_with(DIAGRAMS "dt_out_default.xml", (const char *[]){"--stop", "20", NULL},
                &d);
  assert_non_null(m);
  assert_true(m->run.dt_out == 20.0 / 100);
  fdc_model_free(m);
  m = load_with(DIAGRAMS "dt_out_default.xml", (const char *[]){"--start", "5", NULL},
                &d);
  assert_non_null(m);
  assert_true(m->run.dt_out == (10.0 - 5.0) / 100);
  fdc_model_free(m);
  m = load_with(DIAGRAMS "dt_out_default.xml",
                (const char *[]){"--stop", "20", "--dt-out", "0.5", NULL}, &d);
  assert_non_null(m);
  assert_true(m->run.dt_out == 0.5);
  fdc_model_free(m);
  /* The same written --option=VALUE. */
  m = load_with(DIAGRAMS "dt_out_default.xml",
                (const char *[]){"--stop=20", "--dt-out=0.5", NULL}, &d);
  assert_non_null(m);
  assert_true(m->run.stop == 20.0 && m->run.dt_out == 0.5);
  fdc_model_free(m);

  /* Through fdcrun: t = 0, 0.1, ..., 20 is 201 rows after the header. */
  char dir[1024], csv[1200], args[3000], line[200];
  rt_scratch("loader_dt_out", dir, sizeof dir);
  snprintf(csv, sizeof csv, "%s/clock.csv", dir);
  snprintf(args, sizeof args, "'%s' -o '%s' --stop 20", DIAGRAMS "dt_out_given.xml", csv);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  char *text = rt_read_file(csv);
  assert_non_null(text);
  assert_int_equal(rt_count_lines(text), 1 + 201);
  double t, y;
  assert_int_equal(rt_line(text, 2, line, sizeof line), 0);
  assert_int_equal(sscanf(line, "%lf,%lf", &t, &y), 2);
  assert_true(t == 0.1 && y == 0.1);
  assert_int_equal(rt_line(text, 201, line, sizeof line), 0);
  assert_int_equal(sscanf(line, "%lf,%lf", &t, &y), 2);
  assert_true(t == 20.0 && y == 20.0);
  free(text);
  remove(csv);
}

/* Times from the command line are held to the diagram's rules, in the
   same words: a stop after the start, a finite span, at most 1e8 rows. */
static void test_cli_times_checked(void **state) {
  (void)state;
  static const struct {
    const char *args[5];
    const char *first;
  } cases[] = {
      {{"--stop", "1e6", "--dt-out", "1e-6", NULL},
       "fdcrun: error: dt-out='1e-06' asks for 1e+12 output rows; at most 1e8"},
      {{"--dt-out", "1e-8", NULL},
       "fdcrun: error: dt-out='1e-08' asks for 1e+09 output rows; at most 1e8"},
      {{"--stop", "1e300", NULL}, NULL}, /* the default interval: 100 rows */
      {{"--start", "20", NULL}, "fdcrun: error: stop (10) must be after start (20)"},
      {{"--start", "-1e308", "--stop", "1e308", NULL},
       "fdcrun: error: the time span from start (-1e+308) to stop (1e+308) is not a "
       "finite number"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    fdc_diag d;
    fdc_model *m = load_with(DIAGRAMS "dt_out_default.xml", cases[i].args, &d);
    if (!cases[i].first) {
      assert_non_null(m);
      assert_true(m->run.dt_out == 1e300 / 100);
      fdc_model_free(m);
      continue;
    }
    assert_null(m);
    assert_int_equal(d.errors, 1);
    assert_string_equal(d.first, cases[i].first);
  }
  /* fdcrun refuses before running (the command line's times: exit 2,
     nothing written). */
  char dir[1024], args[3000];
  rt_scratch("loader_times", dir, sizeof dir);
  snprintf(args, sizeof args, "'%s' -o /dev/null --stop 1e6 --dt-out 1e-6",
           DIAGRAMS "dt_out_default.xml");
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, FDC_ERR_USAGE);
  assert_non_null(strstr(r.err, "asks for 1e+12 output rows; at most 1e8"));
  rt_run_free(&r);
}

/* ---- long names nested deep --------------------------------------------- */

/* A name of long_names.xml: prefix, '_', then x up to 64 characters. */
static void name64(char *out, const char *prefix) {
  size_t n = strlen(prefix);
  memcpy(out, prefix, n);
  out[n] = '_';
  memset(out + n + 1, 'x', 63 - n);
  out[64] = '\0';
}

/* Signal, state and --set names 700 characters long are kept whole: two
   ports that differ only at the end are two signals and two states, and a
   --set reaches a parameter that deep (see long_names.xml). */
static void test_long_names_nested_deep(void **state) {
  (void)state;
  char path[1000] = "", part[65], level[8], pa[1100], pb[1100], key[1100];
  for (int k = 1; k <= 10; k++) {
    snprintf(level, sizeof level, "n%02d", k);
    name64(part, level);
    if (k > 1) strcat(path, ".");
    strcat(path, part);
  }
  assert_int_equal(strlen(path), 10 * 65 - 1);
  name64(part, "pa");
  snprintf(pa, sizeof pa, "%s.%s", path, part);
  name64(part, "pb");
  snprintf(pb, sizeof pb, "%s.%s", path, part);
  name64(part, "ia");
  snprintf(key, sizeof key, "%s.%s.x0", path, part);

  fdc_override set = {key, "5", 0};
  fdc_build_options opt = {.overrides = &set, .noverrides = 1};
  fdc_model *m = rt_load(DIAGRAMS "long_names.xml", &opt);
  assert_non_null(m);
  assert_true(set.used);
  int sa, sb, ea, eb;
  char err[600];
  assert_int_equal(fdc_model_find_signal(m, pa, &sa, &ea, err, sizeof err), 0);
  assert_int_equal(fdc_model_find_signal(m, pb, &sb, &eb, err, sizeof err), 0);
  assert_true(sa != sb);
  assert_string_equal(m->signals[sa].name, pa);
  assert_string_equal(m->signals[sb].name, pb);
  assert_int_equal(m->nx, 2);
  int xa = fdc_model_find_state(m, pa), xb = fdc_model_find_state(m, pb);
  assert_true(xa >= 0 && xb >= 0 && xa != xb);
  assert_string_equal(m->state_names[xa], pa);
  assert_string_equal(m->state_names[xb], pb);
  /* ia.x0 = 5 from --set, ib.x0 = 0; rates 1 and 2. */
  assert_true(m->x0[xa] == 5.0 && m->x0[xb] == 0.0);
  double dx[2];
  fdc_model_derivatives(m, 0.0, m->x0, dx);
  assert_true(dx[xa] == 1.0 && dx[xb] == 2.0);
  fdc_model_free(m);
}

/* An error in a subsystem's definition is followed by a note naming the
   instance it is in (the definition is shared by both). */
static void test_error_names_the_instance(void **state) {
  (void)state;
  rt_diag rd;
  const char *text = rt_load_fails(DIAGRAMS "instance_notes.xml", &rd);
  const char *error =
      strstr(text, DIAGRAMS "instance_notes.xml:14: error: block 'bad.x' (xfix)");
  assert_non_null(error);
  assert_non_null(
      strstr(error, DIAGRAMS
             "instance_notes.xml:19: note: in 'bad', an instance of subsystem Hold"));
  assert_null(strstr(text, "'good'"));
  rt_diag_close(&rd);
}

/* A width set by a block's parameters: the mismatch is followed by a note
   with their shapes. */
static void test_width_note_names_the_parameter(void **state) {
  (void)state;
  rt_diag rd;
  const char *text = rt_load_fails(DIAGRAMS "gain_width.xml", &rd);
  const char *error = strstr(
      text, DIAGRAMS "gain_width.xml:12: error: width mismatch: 'c.y' has width 3 but "
                     "'g.u' takes width 2");
  assert_non_null(error);
  assert_non_null(strstr(error, DIAGRAMS "gain_width.xml:10: note: 'g' (Gain) takes its "
                                         "widths from its parameters: K is 2x2"));
  rt_diag_close(&rd);
}

/* ---- --init in every command's loading -------------------------------- */

/* fdc_cli_load applies --init, as run, trim and lin all do: the states are
   the file's, and a file with a wrong name is refused, located. */
static void test_cli_load_applies_init(void **state) {
  (void)state;
  fdc_diag d;
  fdc_model *m = load_with(
      DIAGRAMS "damped_oscillator.xml",
      (const char *[]){"--init", DIAGRAMS "damped_oscillator_op.xml", NULL}, &d);
  assert_non_null(m);
  int pos = fdc_model_find_state(m, "pos.y"), vel = fdc_model_find_state(m, "vel.y");
  assert_true(pos >= 0 && vel >= 0);
  assert_true(m->x0[pos] == 0.25 && m->x0[vel] == -2.0);
  fdc_model_free(m);

  char dir[1024], op[1200];
  rt_scratch("loader_init", dir, sizeof dir);
  snprintf(op, sizeof op, "%s/wrong.xml", dir);
  FILE *f = fopen(op, "w");
  assert_non_null(f);
  fputs("<operating-point>\n  <state name=\"nowhere.y\" value=\"1\"/>\n"
        "</operating-point>\n",
        f);
  fclose(f);
  m = load_with(DIAGRAMS "damped_oscillator.xml", (const char *[]){"--init", op, NULL},
                &d);
  assert_null(m);
  char want[1400];
  snprintf(want, sizeof want, "%s:2: error: the diagram has no state 'nowhere.y'", op);
  assert_string_equal(d.first, want);
  remove(op);
}

/* ---- linearising without outputs ---------------------------------------- */

/* The output calls of a model, counted; each still calls its block. */
static fdc_call hooked[8];
static int nhooked, output_calls;

static fdc_block_status counted_output(fdc_block *b, double t) {
  output_calls++;
  for (int k = 0; k < nhooked; k++)
    if (hooked[k].b == b) return hooked[k].fn(b, t);
  return FDC_BLOCK_OK;
}

/* With no outputs asked for, each evaluation of the linearisation runs the
   derivatives alone: the outputs' pass runs once, at the end, to leave the
   signals at the operating point (not 2 + 2 per state). A is the
   diagram's: vel' = -4 pos - 0.4 vel, pos' = vel. */
static void test_lin_without_outputs(void **state) {
  (void)state;
  fdc_diag d;
  fdc_model *m = load_with(DIAGRAMS "damped_oscillator.xml", (const char *[]){NULL}, &d);
  assert_non_null(m);
  assert_true(m->plan.nout_calls > 0 && m->plan.nout_calls <= 8);
  nhooked = m->plan.nout_calls;
  for (int k = 0; k < nhooked; k++) {
    hooked[k] = m->plan.out_calls[k];
    m->plan.out_calls[k].fn = counted_output;
  }
  output_calls = 0;
  int states[] = {fdc_model_find_state(m, "vel.y"), fdc_model_find_state(m, "pos.y")};
  assert_true(states[0] >= 0 && states[1] >= 0);
  fdc_linear lin;
  char err[600];
  assert_int_equal(fdc_linearise(m, states, 2, NULL, NULL, 0, fdc_lin_default_step(),
                                 &lin, err, sizeof err),
                   0);
  assert_int_equal(output_calls, m->plan.nout_calls);
  assert_near(lin.A[0 * 2 + 0], -0.4, 1e-8);
  assert_near(lin.A[0 * 2 + 1], -4.0, 1e-8);
  assert_near(lin.A[1 * 2 + 0], 1.0, 1e-8);
  assert_near(lin.A[1 * 2 + 1], 0.0, 1e-8);
  fdc_linear_free(&lin);
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_width_note_names_the_parameter),
      cmocka_unit_test(test_error_names_the_instance),
      cmocka_unit_test(test_hierarchy_refs_and_data),
      cmocka_unit_test(test_library_path_and_default),
      cmocka_unit_test(test_set_overrides),
      cmocka_unit_test(test_set_mistakes),
      cmocka_unit_test(test_element_names),
      cmocka_unit_test(test_csv_header_and_rows),
      cmocka_unit_test(test_check_prints_order),
      cmocka_unit_test(test_blocks_lists_every_type),
      cmocka_unit_test(test_help_prints_comment),
      cmocka_unit_test(test_version),
      cmocka_unit_test(test_usage_errors),
      cmocka_unit_test(test_cli_times_and_dt_out),
      cmocka_unit_test(test_cli_times_checked),
      cmocka_unit_test(test_long_names_nested_deep),
      cmocka_unit_test(test_cli_load_applies_init),
      cmocka_unit_test(test_lin_without_outputs),
      cmocka_unit_test(test_set_elements_and_data),
      cmocka_unit_test(test_set_element_on_the_command_line),
      cmocka_unit_test(test_elements_carry_through_sum),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
