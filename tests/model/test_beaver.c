/*
 * The whole Beaver (diagrams/beaver.xml: lib/beaver.xml over the FDC
 * blocks, data from lib/aircraft/beaver.xml) against FDC's published
 * figures, and against the spec's equations written out independently in
 * tests/model/beaver_reference.py (run it to see where each literal below
 * comes from).
 */
#include "model_util.h"

enum { V, ALPHA, BETA, P, Q, R, PSI, THETA, PHI, XE, YE, H, NX };

/* FDC 1.2 manual's trim check case (sea level). */
static const double check_x[NX] = {35, 0.21131, -0.020667, 0, 0, 0,
                                   0,  0.19190, 0,         0, 0, 0};
static const double check_uaero[4] = {-0.093083, 0.0096242, -0.049506, 0};
static const double check_uprop[2] = {1800, 20};

/* FDC 1.4's published level trim: 35 m/s, H = 609.6 m, gamma = 0. */
static const double trim_x[NX] = {
    35, 0.218893146, -0.0225956102, 0, 0, 0, 0, 0.218893146, 0, 0, 0, 609.6};
static const double trim_uaero[4] = {-0.108711003, 0.00809466546, -0.0645833321, 0};
static const double trim_uprop[2] = {1800, 21.3996401};

/* The masses of the two data files (GM1(10)). */
static const double m_light = 2288.231, m_heavy = 2600;

static void set_inputs(fdc_model *m, const double *uaero, const double *uprop) {
  static const char *const names[] = {"uaero.y.de", "uaero.y.da", "uaero.y.dr",
                                      "uaero.y.df"};
  for (int i = 0; i < 4; i++)
    mu_set_input(m, names[i], uaero[i]);
  mu_set_input(m, "uprop.y.n", uprop[0]);
  mu_set_input(m, "uprop.y.pz", uprop[1]);
}

/* xdot of the model at state x (inputs already set). */
static void derivatives_at(fdc_model *m, const double *x, double *dx) {
  assert_int_equal(m->nx, NX);
  memcpy(m->x0, x, sizeof(double) * NX);
  fdc_model_derivatives(m, 0.0, m->x0, dx);
}

static void test_state_and_inputs_are_named_as_in_fdc(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/beaver.xml", NULL);
  static const char *const names[NX] = {"V",   "alpha", "beta", "p",  "q",  "r",
                                        "psi", "theta", "phi",  "xe", "ye", "H"};
  for (int i = 0; i < NX; i++) {
    char name[64];
    snprintf(name, sizeof name, "beaver.x.%s", names[i]);
    assert_int_equal(fdc_model_find_state(m, name), i);
  }
  /* The diagram starts at a trim made by fdcrun trim: FDC 1.4's published
     trim to the tolerances of issue 4 (1e-6 rad, 1e-4 inches Hg). */
  for (int i = 0; i < NX; i++)
    assert_near(m->x0[i], trim_x[i], 1e-6);
  double *slot;
  char err[600];
  assert_int_equal(fdc_input_slot(m, "uprop.y.pz", &slot, err, sizeof err), 0);
  assert_near(*slot, 21.3996401, 1e-4);
  assert_int_equal(fdc_input_slot(m, "uaero.y.de", &slot, err, sizeof err), 0);
  assert_near(*slot, -0.108711003, 1e-6);
  fdc_model_free(m);
}

/*
 * FDC 1.2's printed xdot at its check case. The printed state has five
 * significant digits, so the data sheet's tolerances are 3e-5 on the first
 * six derivatives and 1e-3 on xedot, yedot, Hdot.
 */
static void test_fdc12_check_case_printed_xdot(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/beaver.xml", NULL);
  set_inputs(m, check_uaero, check_uprop);
  double dx[NX];
  derivatives_at(m, check_x, dx);
  static const double printed[NX] = {-1.8871e-4, -1.2348e-5, 4.6356e-4, -2.5027e-5,
                                     -2.0660e-5, -5.2604e-5, 0,         0,
                                     0,          34.986,     -0.72330,  -0.67909};
  for (int i = 0; i < 6; i++)
    assert_near(dx[i], printed[i], 3e-5);
  for (int i = XE; i <= H; i++)
    assert_near(dx[i], printed[i], 1e-3);
  /* p = q = r = 0: the Euler angles do not move. */
  for (int i = PSI; i <= PHI; i++)
    assert_near(dx[i], 0.0, 0.0);
  fdc_model_free(m);
}

/*
 * The same state against the spec's equations evaluated independently
 * (beaver_reference.py, "FDC 1.2 check case"). The first six are small
 * differences of forces of order 1e4 N and moments of order 1e3 N m, so
 * they agree to rounding (1e-12 absolute), the rest to 1e-12 relative.
 */
static void test_fdc12_check_case_equations(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/beaver.xml", NULL);
  set_inputs(m, check_uaero, check_uprop);
  double dx[NX];
  derivatives_at(m, check_x, dx);
  static const double expected[NX] = {-0.00017068035453782682,
                                      -1.2978813685467114e-05,
                                      0.00046351408113890191,
                                      -2.5568602337374324e-05,
                                      -2.7482736856280459e-05,
                                      -5.1712966293016409e-05,
                                      0,
                                      0,
                                      0,
                                      34.98593410367517,
                                      -0.72329350799088277,
                                      -0.67916227412675134};
  for (int i = 0; i < 6; i++)
    assert_near(dx[i], expected[i], 1e-12);
  for (int i = PSI; i < NX; i++)
    assert_near(dx[i], expected[i], 1e-12 * fabs(expected[i]));
  fdc_model_free(m);
}

/*
 * FDC 1.4's published trim is a steady state: every rate of the motion
 * below 1e-6 (the bound). Measured with the published digits:
 * the largest is |Vdot| = 3.5e-7 m/s^2, then qdot 1.1e-7 rad/s^2.
 */
static void test_fdc14_trim_is_steady(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/beaver.xml", NULL);
  set_inputs(m, trim_uaero, trim_uprop);
  double dx[NX];
  derivatives_at(m, trim_x, dx);
  for (int i = V; i <= R; i++) {
    if (fabs(dx[i]) >= 1e-6) fail_msg("xdot[%d] = %.3g at FDC 1.4's trim", i, dx[i]);
  }
  /* gamma = 0 and wings level: no climb, no turn. Hdot = u sin(theta) -
     w cos(theta) = V cos(beta) sin(theta - alpha) = 0 for alpha = theta. */
  assert_near(dx[H], 0.0, 1e-12);
  for (int i = PSI; i <= PHI; i++)
    assert_near(dx[i], 0.0, 0.0);
  /* beaver_reference.py, "FDC 1.4 level trim" */
  static const double expected[NX] = {-3.4631367136495379e-07,
                                      -3.4903152179023418e-08,
                                      -2.2778923463726703e-10,
                                      1.2077442981460926e-08,
                                      1.0938179054483634e-07,
                                      5.4471255405829033e-08,
                                      0,
                                      0,
                                      0,
                                      34.99106555213644,
                                      -0.79077906275431098,
                                      0};
  for (int i = 0; i < 6; i++)
    assert_near(dx[i], expected[i], 1e-12);
  assert_near(dx[XE], expected[XE], 1e-12 * fabs(expected[XE]));
  assert_near(dx[YE], expected[YE], 1e-12 * fabs(expected[YE]));
  fdc_model_free(m);
}

/* A minute from the diagram's trimmed point: V within 0.01 m/s, H within
   0.5 m at every output time (issue 3's bound; the trim is good to 1e-13, so
   the motion stays far inside it). */
static void test_trim_holds_for_60_s(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/beaver.xml", NULL);
  assert_near(m->run.stop, 60.0, 0.0);
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"beaver.x.V", "beaver.x.H", NULL});
  mu_run(m, &r);
  assert_int_equal(r.rows, 601);
  double dv = 0, dh = 0;
  for (int k = 0; k < r.rows; k++) {
    dv = fmax(dv, fabs(r.v[2 * k] - 35.0));
    dh = fmax(dh, fabs(r.v[2 * k + 1] - 609.6));
  }
  if (dv > 0.01 || dh > 0.5)
    fail_msg("max |V - 35| = %g m/s, max |H - 609.6| = %g m", dv, dh);
  rt_record_free(&r);
  fdc_model_free(m);
}

/*
 * xfix = 0 for V (FDC's FIXSTATE): through an elevator step that otherwise
 * costs the aircraft about a metre per second, V stays exactly at 35 while
 * the rest of the motion goes on.
 */
static void test_xfix_holds_V_through_an_elevator_step(void **state) {
  (void)state;
  const char *const refs[] = {"beaver.x.V", "beaver.x.theta", "beaver.xdot.Vdot", NULL};
  fdc_run_overrides ten = {.stop = 10, .has_stop = 1};
  fdc_model *m = mu_load_run(
      "diagrams/examples/elevator_step.xml",
      (const char *const[]){"beaver.xfix", "0 1 1 1 1 1 1 1 1 1 1 1", NULL}, &ten);
  rt_record r;
  rt_record_signals(&r, m, refs);
  mu_run(m, &r);
  for (int k = 0; k < r.rows; k++) {
    if (r.v[3 * k] != 35.0)
      fail_msg("V = %.17g at t = %g, fixed at 35", r.v[3 * k], r.t[k]);
    if (r.v[3 * k + 2] != 0.0) fail_msg("Vdot = %g at t = %g", r.v[3 * k + 2], r.t[k]);
  }
  /* The step pitched the nose up by more than a degree. */
  assert_true(rt_at_time(&r, 10.0, 1) - 0.218893146 > 0.0175);
  rt_record_free(&r);
  fdc_model_free(m);

  /* The same run with every state free loses speed. */
  m = mu_load_run("diagrams/examples/elevator_step.xml", NULL, &ten);
  rt_record_signals(&r, m, refs);
  mu_run(m, &r);
  assert_true(35.0 - rt_at_time(&r, 5.0, 0) > 0.5);
  rt_record_free(&r);
  fdc_model_free(m);
}

/*
 * Flying a second aircraft is a data file: diagrams/beaver_heavy.xml reads
 * aircraft/beaver_heavy.xml (m = 2600 kg, inertias scaled by the same
 * k = m_heavy / m_light), no C changes. At the same state and inputs the
 * aerodynamic and engine forces are the same, gravity scales with m, so
 *   Vdot = Gv + A/m,  Gv = g cos(beta) sin(alpha - theta)  (phi = 0)
 *   alphadot = Ga + B/m,  Ga = g cos(theta - alpha) / (V cos(beta))  (p = q = r = 0)
 * with A, B mass-independent: the light aircraft's Vdot - Gv scales by
 * m_light / m_heavy. With p = q = r = 0 the body-rate derivatives are
 * inertia^-1 times the (unchanged) moments, so they scale by 1/k; the
 * kinematics do not depend on mass at all.
 */
static void check_heavy_against_light(const double *x, const double *uaero,
                                      const double *uprop, const double *expected_heavy) {
  fdc_model *light = mu_load("diagrams/beaver.xml", NULL);
  fdc_model *heavy = mu_load("diagrams/beaver_heavy.xml", NULL);
  set_inputs(light, uaero, uprop);
  set_inputs(heavy, uaero, uprop);
  double dl[NX], dh[NX];
  derivatives_at(light, x, dl);
  derivatives_at(heavy, x, dh);

  /* Local gravity at H (Atmosph): g0 (Re / (Re + H))^2. */
  const double g = 9.80665 * pow(6371020.0 / (6371020.0 + x[H]), 2);
  const double ratio = m_light / m_heavy;
  const double gv = g * cos(x[BETA]) * sin(x[ALPHA] - x[THETA]);
  const double ga = g * cos(x[THETA] - x[ALPHA]) / (x[V] * cos(x[BETA]));
  assert_near(dh[V], gv + (dl[V] - gv) * ratio, 1e-12);
  assert_near(dh[ALPHA], ga + (dl[ALPHA] - ga) * ratio, 1e-12);
  /* The inertias are written to 10 digits: k holds to about 1e-10. */
  for (int i = P; i <= R; i++)
    assert_near(dh[i], dl[i] * ratio, 1e-9 * fabs(dl[i]));
  for (int i = PSI; i < NX; i++)
    assert_near(dh[i], dl[i], 0.0);

  for (int i = 0; i < 6; i++)
    assert_near(dh[i], expected_heavy[i], 1e-12);
  fdc_model_free(light);
  fdc_model_free(heavy);
}

static void test_heavy_variant_at_the_check_case(void **state) {
  (void)state;
  /* beaver_reference.py, "heavy variant at the check case": no longer
     near a steady state, alphadot and Vdot are clearly nonzero. */
  static const double expected[6] = {0.022668216501790538,    0.033587330088371142,
                                     0.00042167735381628077,  -2.2502641728524035e-05,
                                     -2.4187250168394478e-05, -4.5512004850511784e-05};
  check_heavy_against_light(check_x, check_uaero, check_uprop, expected);
}

static void test_heavy_variant_at_the_trim(void **state) {
  (void)state;
  const double *uaero = trim_uaero, *uprop = trim_uprop;
  /* beaver_reference.py, "heavy variant at the trim" */
  static const double expected[6] = {-3.0478679946099874e-07, 0.033600023970088856,
                                     -2.0063867164250983e-10, 1.0629222857969618e-08,
                                     9.6265693828461996e-08,  4.7939544333965091e-08};
  check_heavy_against_light(trim_x, uaero, uprop, expected);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_state_and_inputs_are_named_as_in_fdc),
      cmocka_unit_test(test_fdc12_check_case_printed_xdot),
      cmocka_unit_test(test_fdc12_check_case_equations),
      cmocka_unit_test(test_fdc14_trim_is_steady),
      cmocka_unit_test(test_trim_holds_for_60_s),
      cmocka_unit_test(test_xfix_holds_V_through_an_elevator_step),
      cmocka_unit_test(test_heavy_variant_at_the_check_case),
      cmocka_unit_test(test_heavy_variant_at_the_trim),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
