/*
 * The Stevens and Lewis F-16 (diagrams/f16.xml: lib/f16.xml over generic
 * blocks, data lib/aircraft/f16.xml) against the book's published check
 * case, Table 3.5-2, and the intermediate values at that point
 * (f16-model.md section 3.1); the engine's power lag against its
 * closed-form step response.
 */
#include "model_util.h"

#include "fdc/status.h"
#include "trim.h"

enum { NX = 13 };

/* Model state names in the published order VT alpha beta phi theta psi P Q
   R north east h POW. */
static const char *const state_names[NX] = {
    "f16.x.V",   "f16.x.alpha", "f16.x.beta", "f16.x.phi", "f16.x.theta",
    "f16.x.psi", "f16.x.p",     "f16.x.q",    "f16.x.r",   "f16.x.xe",
    "f16.x.ye",  "f16.x.H",     "f16.POW"};

/* The check case: XCG = 0.4, THTL 0.9, EL 20, AIL -15, RDR -20 deg. */
static const double check_x[NX] = {500,  0.5, -0.2, -1,  1,     -1, 0.7,
                                   -0.8, 0.9, 1000, 900, 10000, 90};
/* Table 3.5-2's xdot, the same order. */
static const double published[NX] = {
    -75.23724, -0.8813491, -0.4759990, 2.505734,  0.3250820, 2.145926, 12.62679,
    0.9649671, 0.5809759,  342.4439,   -266.7707, 248.1241,  -58.68999};

/* The physical mass and inertia set: W = 20500 lbf, g = 32.17, Jx .. Jxz. */
static const char *const physical[] = {
    "f16.xcg", "0.4",
    "f16.GM1", "11.32 30 300 9496 55814 63100 0 982 0 637.23966428349394",
    "f16.GM2", "0",
    NULL};
static const char *const rounded[] = {"f16.xcg", "0.4", NULL};

static fdc_model *at_check_case(const char *const *sets, double *dx) {
  fdc_model *m = mu_load("diagrams/f16.xml", sets);
  assert_int_equal(m->nx, NX);
  mu_set_input(m, "u.y.thtl", 0.9);
  mu_set_input(m, "u.y.el", 20);
  mu_set_input(m, "u.y.ail", -15);
  mu_set_input(m, "u.y.rdr", -20);
  for (int i = 0; i < NX; i++) {
    int k = fdc_model_find_state(m, state_names[i]);
    if (k < 0) fail_msg("no state %s", state_names[i]);
    m->x0[k] = check_x[i];
  }
  double all[NX];
  fdc_model_derivatives(m, 0.0, m->x0, all);
  for (int i = 0; i < NX; i++)
    dx[i] = all[fdc_model_find_state(m, state_names[i])];
  /* The outputs too, for the intermediate values. */
  fdc_model_outputs(m, 0.0, m->x0);
  return m;
}

static double signal_at(const fdc_model *m, const char *ref) {
  int s, e;
  char err[600];
  if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) fail_msg("%s", err);
  return m->signals[s].data[e < 0 ? 0 : e];
}

/* With the book's rounded constants (RM = 1.57e-3, c1 .. c9) every
   derivative agrees with the published digits to 1e-6 relative (the data
   sheet reproduces them to 3.9e-7). */
static void test_check_case_rounded_constants(void **state) {
  (void)state;
  double dx[NX];
  fdc_model *m = at_check_case(rounded, dx);
  double worst = 0;
  for (int i = 0; i < NX; i++) {
    double rel = fabs(dx[i] - published[i]) / fabs(published[i]);
    print_message("  %-12s %14.8g  published %14.8g  rel %.2e\n", state_names[i], dx[i],
                  published[i], rel);
    worst = fmax(worst, rel);
    assert_rel(dx[i], published[i], 1e-6);
  }
  print_message("  worst %.2e\n", worst);
  fdc_model_free(m);
}

/* The physical set (exact inertia equations, m = 20500/32.17): within
   1e-3 (the data sheet expects 3.7e-4 on VTdot, 2.0e-4 on Pdot). */
static void test_check_case_physical_constants(void **state) {
  (void)state;
  double dx[NX];
  fdc_model *m = at_check_case(physical, dx);
  double worst = 0;
  for (int i = 0; i < NX; i++) {
    double rel = fabs(dx[i] - published[i]) / fabs(published[i]);
    worst = fmax(worst, rel);
    assert_rel(dx[i], published[i], 1e-3);
  }
  print_message("  worst %.2e\n", worst);
  /* And the data sheet's own figures for this set, to 1e-7 (its evaluation
     takes alpha in degrees as 57.29578 alpha, this one as 180/pi alpha). */
  assert_rel(dx[0], -75.2096074, 1e-7);
  assert_rel(dx[6], 12.6242658, 1e-7);
  assert_rel(dx[8], 0.580915711, 1e-7);
  fdc_model_free(m);
}

/* One option away: GM2 = 0 works the coefficients out from the exact
   inertias, the rounded mass kept. The data sheet's figures for that
   choice: VTdot, alphadot, betadot within 1e-7, Pdot, Qdot, Rdot 2e-4. */
static void test_check_case_exact_inertia_one_option(void **state) {
  (void)state;
  double dx[NX];
  const char *const sets[] = {"f16.xcg", "0.4", "f16.GM2", "0", NULL};
  fdc_model *m = at_check_case(sets, dx);
  for (int i = 0; i < 3; i++)
    assert_rel(dx[i], published[i], 1e-6);
  for (int i = 6; i < 9; i++)
    assert_rel(dx[i], published[i], 3e-4);
  fdc_model_free(m);
}

/* The subsystems' intermediate values at the check case (f16-model.md 3.1). */
static void test_check_case_intermediate_values(void **state) {
  (void)state;
  double dx[NX];
  fdc_model *m = at_check_case(rounded, dx);
  /* Air data (F16Airdata). */
  assert_near(signal_at(m, "f16.yad1.M"), 0.4643595, 1e-7);
  assert_near(signal_at(m, "f16.yad1.qdyn"), 219.72452, 1e-5);
  /* Engine (F16Engine): TGEAR(0.9) = 217.38*0.9 - 117.38, thrust. */
  assert_near(signal_at(m, "f16.ypow.cpow"), 78.262, 1e-12);
  assert_near(signal_at(m, "f16.ypow.T"), 15912.065, 1e-3);
  assert_near(signal_at(m, "f16.ypow.powdot"), -58.69, 1e-12); /* 5 (78.262 - 90) */
  /* The table angles. */
  assert_near(signal_at(m, "f16.yang.alpha"), 28.64789, 1e-5);
  assert_near(signal_at(m, "f16.yang.beta"), -11.459156, 1e-6);
  /* Each look-up function before damping (F16Aerodynamics), 8 decimals. */
  static const char *const c0[] = {"CX", "CY",   "CZ",   "Cl",   "Cm",
                                   "Cn", "DLDA", "DLDR", "DNDA", "DNDR"};
  static const double c0_published[] = {0.05740283,  0.15609979,  -1.92197787, 0.02411627,
                                        -0.11203471, -0.00669507, -0.03002695, 0.00010587,
                                        0.00546563,  -0.02899873};
  for (int i = 0; i < 10; i++) {
    char ref[64];
    snprintf(ref, sizeof ref, "f16.C0.%s", c0[i]);
    assert_near(signal_at(m, ref), c0_published[i], 1e-8);
  }
  /* DAMP(alpha), 7 decimals. */
  static const char *const damp[] = {"CXq", "CYr", "CYp", "CZq", "Clr",
                                     "Clp", "Cmq", "Cnr", "Cnp"};
  static const double damp_published[] = {1.6487321,   0.5610648,  0.5436649,
                                          -28.7836624, 0.6142875,  -0.2473070,
                                          -6.1459156,  -0.5914845, 0.1354084};
  for (int i = 0; i < 9; i++) {
    char ref[64];
    snprintf(ref, sizeof ref, "f16.DAMP.%s", damp[i]);
    assert_near(signal_at(m, ref), damp_published[i], 1e-7);
  }
  fdc_model_free(m);
}

/*
 * The power lag against its closed form. Above 50 % with the command above
 * 50 % (THTL 0.9: CPOW = 78.262), PDOT = 5 (CPOW - POW), so from POW = 60
 *   POW(t) = 78.262 - 18.262 exp(-5 t).
 * Below 50 % with the command below (THTL 0.3: CPOW = 64.94*0.3 = 19.482)
 * and CPOW - POW <= 25, 1/tau = RTAU = 1, so from POW = 10
 *   POW(t) = 19.482 - 9.482 exp(-t).
 * The power does not depend on the rest of the aircraft, which flies on.
 */
static void step_response(const char *pow0, double thtl, double cpow, double rate,
                          double stop) {
  const char *const sets[] = {"f16.POW0", pow0, NULL};
  fdc_run_overrides run = {
      .stop = stop, .has_stop = 1, .dt_out = stop / 20, .has_dt_out = 1};
  fdc_model *m = mu_load_run("diagrams/f16.xml", sets, &run);
  mu_set_input(m, "u.y.thtl", thtl);
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"f16.POW", NULL});
  mu_run(m, &r);
  double p0 = atof(pow0), worst = 0;
  for (int k = 0; k < r.rows; k++) {
    double want = cpow + (p0 - cpow) * exp(-rate * r.t[k]);
    worst = fmax(worst, fabs(r.v[k] - want));
  }
  if (worst > 1e-6) fail_msg("max |POW - closed form| = %g", worst);
  rt_record_free(&r);
  fdc_model_free(m);
}

static void test_engine_lag_step_response(void **state) {
  (void)state;
  step_response("60", 0.9, 78.262, 5.0, 1.0);
  step_response("10", 0.3, 19.482, 1.0, 3.0);
}

/*
 * A gap d = CPOW - POW above 25 % closes at 1/tau = RTAU(d) = 1.9 - 0.036 d:
 * d' = -1.9 d + 0.036 d^2, whose solution is
 *   d(t) = 1.9 d0 / (0.036 d0 + (1.9 - 0.036 d0) exp(1.9 t)),
 * down to d = 25 at t25, exp(1.9 t25) = (1.9 d0/25 - 0.036 d0)/(1.9 - 0.036 d0);
 * after that d = 25 exp(-(t - t25)). The throttle step example's command:
 * thtl 0.6385 (CPOW = 64.94 thtl) from the trim's POW = 8.99646.
 */
static void test_engine_lag_large_gap(void **state) {
  (void)state;
  fdc_run_overrides run = {.stop = 6, .has_stop = 1, .dt_out = 0.05, .has_dt_out = 1};
  fdc_model *m = mu_load_run("diagrams/f16.xml", NULL, &run);
  double thtl = 0.638534964198993, cpow = 64.94 * thtl;
  mu_set_input(m, "u.y.thtl", thtl);
  double p0 = m->x0[fdc_model_find_state(m, "f16.POW")], d0 = cpow - p0;
  assert_true(d0 > 25 && d0 < 50);
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"f16.POW", NULL});
  mu_run(m, &r);
  double t25 = log((1.9 * d0 / 25 - 0.036 * d0) / (1.9 - 0.036 * d0)) / 1.9, worst = 0;
  for (int k = 0; k < r.rows; k++) {
    double t = r.t[k];
    double d = t <= t25 ? 1.9 * d0 / (0.036 * d0 + (1.9 - 0.036 * d0) * exp(1.9 * t))
                        : 25 * exp(-(t - t25));
    worst = fmax(worst, fabs(r.v[k] - (cpow - d)));
  }
  if (worst > 1e-5) fail_msg("max |POW - closed form| = %g", worst);
  rt_record_free(&r);
  fdc_model_free(m);
}

/* The turn example flies its circle: psi = 0.3 t, V and H held. */
static void test_turn_example(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/examples/f16_coordinated_turn.xml", NULL);
  rt_record r;
  rt_record_signals(&r, m,
                    (const char *const[]){"f16.x.psi", "f16.x.V", "f16.x.H", NULL});
  mu_run(m, &r);
  for (int k = 0; k < r.rows; k++) {
    assert_near(rt_at(&r, k, 0), 0.3 * r.t[k], 1e-6);
    assert_near(rt_at(&r, k, 1), 502, 1e-6);
    assert_near(rt_at(&r, k, 2), 0, 1e-4);
  }
  rt_record_free(&r);
  fdc_model_free(m);
}

/* ---- trim ------------------------------------------------------------- */

static char *free_inputs[] = {"thtl", "el", "ail", "rdr"};

static void level_spec(fdc_trim_spec *s, double V, fdc_trim_range *alpha_range) {
  fdc_trim_spec_init(s);
  s->V = V, s->has_V = 1;
  s->H = 0, s->has_H = 1;
  s->free_names = free_inputs;
  s->nfree = 4;
  /* Slow flight needs angles of attack past the default 30 deg. */
  *alpha_range = (fdc_trim_range){"alpha", -10, 60, 1};
  s->ranges = alpha_range;
  s->nranges = 1;
}

static void assert_trimmed(const fdc_trim_result *r, double V, double xcg) {
  /* Six rigid-body rates and the engine's. */
  assert_int_equal(r->neq, 7);
  for (int i = 0; i < r->neq; i++)
    if (!(fabs(r->residual[i]) < 1e-10))
      fail_msg("V = %g, xcg = %g: d/dt %s = %g", V, xcg, r->eq_name[i], r->residual[i]);
}

static double state_value(fdc_model *m, const char *name) {
  int k = fdc_model_find_state(m, name);
  if (k < 0) fail_msg("no state %s", name);
  return m->x0[k];
}

static double input_value(fdc_model *m, const char *name) {
  double *slot;
  char err[600];
  if (fdc_input_slot(m, name, &slot, err, sizeof err) != 0) fail_msg("%s", err);
  return *slot;
}

/*
 * Level flight at sea level from 130 to 800 ft/s, c.g. at 0.30 and 0.35
 * cbar, and at 0.38 from 140 ft/s (below that the aft c.g. leaves no
 * pitch balance within the tables: the closest points keep a pitch
 * acceleration of 0.02 to 0.09 rad/s^2), each trim starting from the one
 * before (as a user sweeps a speed range). At 130 ft/s the start is above
 * military power (POW 60, thtl 0.82), where the solution is: the power
 * lag's law jumps at POW = 50, and a start on the other side stalls there. At each trim
 * the engine is at rest, POW = TGEAR(thtl) (the book's A.7: 64.94 thtl up to 0.77, 217.38
 * thtl - 117.38 above), and in level flight with beta = 0, theta = alpha.
 */
static void test_level_trims_130_to_800(void **state) {
  (void)state;
  /* c.g., lowest speed, and the start there: alpha, POW, thtl. */
  static const struct {
    const char *xcg;
    double V0, alpha, pow, thtl;
  } cases[] = {{"0.30", 130, 0.8, 60, 0.82},
               {"0.35", 130, 0.8, 60, 0.82},
               {"0.38", 140, 0.6, 40, 0.6}};
  for (int c = 0; c < 3; c++) {
    const char *const sets[] = {"f16.xcg", cases[c].xcg, NULL};
    const char *xcgs[] = {cases[c].xcg};
    fdc_model *m = mu_load("diagrams/f16.xml", sets);
    m->x0[fdc_model_find_state(m, "f16.x.alpha")] = cases[c].alpha;
    m->x0[fdc_model_find_state(m, "f16.POW")] = cases[c].pow;
    mu_set_input(m, "u.y.thtl", cases[c].thtl);
    for (double V = cases[c].V0; V <= 800; V += 10) {
      fdc_trim_spec spec;
      fdc_trim_range range;
      level_spec(&spec, V, &range);
      fdc_trim_result r;
      int rc = fdc_trim(m, &spec, &r);
      if (rc != FDC_OK) fail_msg("V = %g, xcg = %s: trim failed (%d)", V, xcgs[0], rc);
      assert_trimmed(&r, V, atof(xcgs[0]));
      fdc_trim_result_free(&r);
      double thtl = input_value(m, "u.y.thtl");
      double tgear = thtl <= 0.77 ? 64.94 * thtl : 217.38 * thtl - 117.38;
      assert_near(state_value(m, "f16.POW"), tgear, 1e-9);
      assert_near(state_value(m, "f16.x.theta"), state_value(m, "f16.x.alpha"), 1e-12);
      assert_near(state_value(m, "f16.x.V"), V, 0.0);
    }
    fdc_model_free(m);
  }
}

/*
 * A coordinated turn at psidot = 0.3 rad/s, 502 ft/s, sea level: the
 * coordination constraint uses the aircraft's own g0 (the signal f16.g0,
 * 32.17 ft/s^2 from the data), so with gamma = 0
 *   phi = atan(G cos(beta) / (cos(alpha) (1 - G tan(alpha) sin(beta)))),
 *   G = psidot V / g0 = 0.3 * 502 / 32.17.
 */
static void test_coordinated_turn(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/f16.xml", NULL);
  fdc_trim_spec spec;
  fdc_trim_range range;
  level_spec(&spec, 502, &range);
  spec.kind = FDC_TRIM_TURN;
  spec.rate = 0.3;
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_trimmed(&r, 502, 0.35);
  fdc_trim_result_free(&r);
  double a = state_value(m, "f16.x.alpha"), b = state_value(m, "f16.x.beta");
  double G = 0.3 * 502 / 32.17;
  assert_near(state_value(m, "f16.x.phi"),
              atan(G * cos(b) / (cos(a) * (1 - G * tan(a) * sin(b)))), 1e-12);
  /* r = cos(phi) cos(theta) psidot */
  double th = state_value(m, "f16.x.theta"), ph = state_value(m, "f16.x.phi");
  assert_near(state_value(m, "f16.x.r"), cos(ph) * cos(th) * 0.3, 1e-15);
  fdc_model_free(m);
}

/*
 * fdcrun lin at the diagram's trim names the modes: the rigid-body ones
 * from their eigenvectors, and the engine's root after its state. Below
 * military power with POW = CPOW, PDOT = RTAU(0) (CPOW - POW) = CPOW - POW,
 * so that root is exactly -1.
 */
static void test_lin_names_the_modes(void **state) {
  (void)state;
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "cd %s && %s lin diagrams/f16.xml", FDC_SOURCE_DIR, FDCRUN);
  FILE *f = popen(cmd, "r");
  assert_non_null(f);
  char line[512];
  int engine = 0, found[5] = {0};
  static const char *const names[5] = {"short period", "phugoid", "Dutch roll", " roll",
                                       "spiral"};
  while (fgets(line, sizeof line, f)) {
    if (strstr(line, "eigenvalue")) continue;
    if (strstr(line, "T1/2:")) break; /* the end of the modes table */
    double re;
    if (strstr(line, "f16.POW") && sscanf(line, "%lf", &re) == 1) {
      assert_near(re, -1.0, 1e-6);
      engine = 1;
    }
    for (int i = 0; i < 5; i++)
      if (strstr(line, names[i])) found[i] = 1;
  }
  while (fgets(line, sizeof line, f))
    ;
  assert_int_equal(pclose(f), 0);
  assert_true(engine);
  for (int i = 0; i < 5; i++)
    if (!found[i]) fail_msg("no mode named '%s'", names[i]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_check_case_rounded_constants),
      cmocka_unit_test(test_check_case_physical_constants),
      cmocka_unit_test(test_check_case_exact_inertia_one_option),
      cmocka_unit_test(test_check_case_intermediate_values),
      cmocka_unit_test(test_engine_lag_step_response),
      cmocka_unit_test(test_engine_lag_large_gap),
      cmocka_unit_test(test_turn_example),
      cmocka_unit_test(test_level_trims_130_to_800),
      cmocka_unit_test(test_coordinated_turn),
      cmocka_unit_test(test_lin_names_the_modes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
