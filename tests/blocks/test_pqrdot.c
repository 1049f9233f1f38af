/*
 * pqrdot: the inertia coefficients computed from GM1 against FDC's Beaver
 * GM2 (beaver-model.md, 7 printed digits), and the body-rate equations
 * against hand calculations (python3: the spec's general GM2 formulas, cross-
 * checked against I wdot = M - w x (I w) solved by Cramer's rule).
 */
#include "harness.h"

#include "beaver_data.h"

static fdc_test_block *start(const char *gm1) {
  fdc_test_block *tb = tb_new("pqrdot", (const char *[]){"GM1", gm1, NULL});
  tb_start(tb);
  return tb;
}

/* pqrdot at body rates (p, q, r) and moments (L, M, N); x's other elements
   are set to something nonzero, which must not matter. */
static void eval(fdc_test_block *tb, double p, double q, double r, double L, double M,
                 double N, double out[3]) {
  double *x = tb_in(tb, 0), *m = tb_in(tb, 1);
  for (int i = 0; i < 12; i++)
    x[i] = 0.1 * (i + 1);
  x[0] = 40;
  x[3] = p;
  x[4] = q;
  x[5] = r;
  m[0] = L;
  m[1] = M;
  m[2] = N;
  tb_output(tb, 0.0);
  for (int i = 0; i < 3; i++)
    out[i] = tb_out(tb, 0)[i];
}

/* A coefficient printed with 7 digits; the spec's "all others zero" are
   zero to rounding. */
static void check_coef(double actual, double printed) {
  if (printed == 0.0)
    assert_near(actual, 0.0, 1e-15);
  else
    assert_rel(actual, printed, 1e-6);
}

/*
 * Each coefficient shows up in an output: a unit moment gives Kl, Km, Kn;
 * a unit rate gives Kpp, Kqq, Krr; two unit rates minus each alone give the
 * cross terms Kpq, Kpr, Kqr.
 */
static void test_gm2_matches_fdc_beaver(void **state) {
  (void)state;
  /* Rows P, Q, R; columns l m n pp pq pr qq qr rr (beaver-model.md GM2). */
  const double fdc[3][9] = {
      {1.863186e-4, 0, 1.964245e-6, 0, 1.885324e-2, 0, 0, -7.883253e-1, 0},
      {0, 1.443224e-4, 0, -1.697809e-2, 0, 8.356788e-1, 0, 0, 1.697809e-2},
      {1.964245e-6, 0, 8.963648e-5, 0, -1.396502e-1, 0, 0, -1.885324e-2, 0},
  };
  fdc_test_block *tb = start(BEAVER_GM1);
  double l[3], m[3], n[3], pp[3], qq[3], rr[3], pq[3], pr[3], qr[3];
  eval(tb, 0, 0, 0, 1, 0, 0, l);
  eval(tb, 0, 0, 0, 0, 1, 0, m);
  eval(tb, 0, 0, 0, 0, 0, 1, n);
  eval(tb, 1, 0, 0, 0, 0, 0, pp);
  eval(tb, 0, 1, 0, 0, 0, 0, qq);
  eval(tb, 0, 0, 1, 0, 0, 0, rr);
  eval(tb, 1, 1, 0, 0, 0, 0, pq);
  eval(tb, 1, 0, 1, 0, 0, 0, pr);
  eval(tb, 0, 1, 1, 0, 0, 0, qr);
  for (int i = 0; i < 3; i++) {
    check_coef(l[i], fdc[i][0]);
    check_coef(m[i], fdc[i][1]);
    check_coef(n[i], fdc[i][2]);
    check_coef(pp[i], fdc[i][3]);
    check_coef(pq[i] - pp[i] - qq[i], fdc[i][4]);
    check_coef(pr[i] - pp[i] - rr[i], fdc[i][5]);
    check_coef(qq[i], fdc[i][6]);
    check_coef(qr[i] - qq[i] - rr[i], fdc[i][7]);
    check_coef(rr[i], fdc[i][8]);
  }
  tb_free(tb);
}

/* p = q = r = 0: pdot = Pl L + Pn N, qdot = Qm M, rdot = Rl L + Rn N
   (FDC's printed coefficients, hence the 1e-6). */
static void test_no_rotation_closed_form(void **state) {
  (void)state;
  fdc_test_block *tb = start(BEAVER_GM1);
  double y[3];
  eval(tb, 0, 0, 0, 1000, 250, -300, y);
  assert_rel(y[0], 1.863186e-4 * 1000 + 1.964245e-6 * -300, 1e-6);
  assert_rel(y[1], 1.443224e-4 * 250, 1e-6);
  assert_rel(y[2], 1.964245e-6 * 1000 + 8.963648e-5 * -300, 1e-6);
  tb_free(tb);
}

/*
 * The FDC 1.2 trim check case (p = q = r = 0) with Mtot = aero + prop moments
 * of the whole Beaver model there, by hand; FDC printed pdot -2.5027e-5,
 * qdot -2.0660e-5, rdot -5.2604e-5 (within the 3e-5 its 5-digit state allows).
 */
static void test_fdc12_check_case(void **state) {
  (void)state;
  fdc_test_block *tb = start(BEAVER_GM1);
  double y[3];
  eval(tb, 0, 0, 0, -0.1311787157472265, -0.19042595988597136, -0.5740441722432282, y);
  assert_rel(y[0], -2.5568602337374324e-05, 1e-12);
  assert_rel(y[1], -2.7482736856335875e-05, 1e-12);
  assert_rel(y[2], -5.1712966293016416e-05, 1e-12);
  assert_near(y[0], -2.5027e-5, 3e-5);
  assert_near(y[1], -2.0660e-5, 3e-5);
  assert_near(y[2], -5.2604e-5, 3e-5);
  tb_free(tb);
}

/*
 * The general form: all three products of inertia nonzero (Jxy = 210.5,
 * Jxz = 117.64, Jyz = -95.3), w = (0.3, -0.2, 0.1), Mtot = (1500, -800, 400).
 * Hand value from the GM2 formulas; Cramer's rule on Euler's equations gives
 * the same to 1e-16.
 */
static void test_general_inertia(void **state) {
  (void)state;
  fdc_test_block *tb =
      start("1.5875 14.63 23.23 5368.39 6928.93 11158.75 210.5 117.64 -95.3 2288.231");
  double y[3];
  eval(tb, 0.3, -0.2, 0.1, 1500, -800, 400, y);
  assert_rel(y[0], 0.2898851844168525, 1e-12);
  assert_rel(y[1], -0.08504479128082992, 1e-12);
  assert_rel(y[2], 0.048917491807224066, 1e-12);
  tb_free(tb);
}

static void test_bad_gm1_refused(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("pqrdot", NULL, err, sizeof err));
  assert_non_null(strstr(err, "GM1"));
  assert_null(
      tb_try_new("pqrdot", (const char *[]){"GM1", "1 2 3", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "vector of 10 values"));
  /* Jxz^2 > Ix Iz: indefinite. */
  assert_null(tb_try_new("pqrdot",
                         (const char *[]){"GM1", "1 1 1 100 100 100 0 200 0 1000", NULL},
                         err, sizeof err));
  assert_non_null(strstr(err, "positive definite"));
  /* All zero inertias. */
  assert_null(tb_try_new("pqrdot",
                         (const char *[]){"GM1", "1 1 1 0 0 0 0 0 0 1000", NULL}, err,
                         sizeof err));
  assert_non_null(strstr(err, "positive definite"));
}

/*
 * GM2 given directly: Stevens and Lewis's rounded c1 .. c9 (f16-model.md
 * sections 1 and 2.2) placed as pdot = c2 pq + c1 qr + c3 L + c4 N,
 * qdot = c5 pr - c6 p^2 + c6 r^2 + c7 M, rdot = c8 pq - c2 qr + c4 L + c9 N.
 * GM1's inertias are then not used: zeros there are accepted.
 * At p, q, r = 1, 2, 3 and L, M, N = 1000, 2000, 3000, by hand:
 *   pdot = 0.02755*2 - 0.770*6 + 1.055e-4*1000 + 1.642e-6*3000 = -4.454474
 *   qdot = 0.9604*3 + 0.01759*(9 - 1) + 1.792e-5*2000      = 3.05776
 *   rdot = -0.7336*2 - 0.02755*6 + 1.642e-6*1000 + 1.587e-5*3000 = -1.583248
 */
static void test_gm2_given(void **state) {
  (void)state;
  const char *gm2 = "1.055e-4 0 1.642e-6  0 0.02755 0  0 -0.770 0;"
                    "0 1.792e-5 0  -1.759e-2 0 0.9604  0 0 1.759e-2;"
                    "1.642e-6 0 1.587e-5  0 -0.7336 0  0 -0.02755 0";
  fdc_test_block *tb =
      tb_new("pqrdot",
             (const char *[]){"GM1", "11.32 30 300 0 0 0 0 0 0 636.9", "GM2", gm2, NULL});
  tb_start(tb);
  double out[3];
  eval(tb, 1, 2, 3, 1000, 2000, 3000, out);
  assert_near(out[0], -4.454474, 1e-12);
  assert_near(out[1], 3.05776, 1e-12);
  assert_near(out[2], -1.583248, 1e-12);
  tb_free(tb);
  char err[300];
  assert_null(tb_try_new(
      "pqrdot", (const char *[]){"GM1", "1 1 1 1 1 1 0 0 0 1", "GM2", "1 2 3", NULL}, err,
      sizeof err));
  assert_non_null(strstr(err, "GM2 is 1x3; give the 3x9 coefficients"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_gm2_matches_fdc_beaver),
      cmocka_unit_test(test_no_rotation_closed_form),
      cmocka_unit_test(test_fdc12_check_case),
      cmocka_unit_test(test_general_inertia),
      cmocka_unit_test(test_bad_gm1_refused),
      cmocka_unit_test(test_gm2_given),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
