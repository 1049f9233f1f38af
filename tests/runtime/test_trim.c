/*
 * fdcrun trim: steady states of the Beaver (FDC's ACTRIM) and of generic
 * diagrams.
 *
 * Expected values: FDC 1.4's published level trim (../shared/beaver-model.md,
 * "Published results" 2), the kinematic relations of the trim definitions
 * worked out independently here, closed-form steady states of linear
 * systems, and 60 s runs from the trimmed points that must stay put.
 */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define SCRATCH_NAME "trim"
#include "analysis_support.h"

#include "build.h"
#include "fdc/status.h"
#include "oppoint.h"
#include "solver.h"
#include "trim.h"

#define DEG    (3.14159265358979323846 / 180.0)
#define BEAVER FDC_SOURCE_DIR "/diagrams/beaver.xml"

static double *input(fdc_model *m, const char *name) {
  double *slot;
  char err[600];
  if (fdc_input_slot(m, name, &slot, err, sizeof err) != 0) fail_msg("%s", err);
  return slot;
}

static int state(const fdc_model *m, const char *name) {
  int k = fdc_model_find_state(m, name);
  if (k < 0) fail_msg("no state %s", name);
  return k;
}

static double x0(const fdc_model *m, const char *element) {
  char name[64];
  snprintf(name, sizeof name, "beaver.x.%s", element);
  return m->x0[state(m, name)];
}

/* Hdot of the trimmed point, from the model itself. */
static double hdot(fdc_model *m) {
  double *dx = calloc((size_t)m->nx, sizeof(double));
  fdc_model_derivatives(m, 0.0, m->x0, dx);
  double h = dx[state(m, "beaver.x.H")];
  free(dx);
  return h;
}

/* The rate of climb the attitude of the trimmed point flies, from the
   states alone: Hdot = V (cos a cos b sin theta - (sin phi sin b + cos phi
   sin a cos b) cos theta) (Stevens and Lewis). */
static double climb_rate_of_state(const fdc_model *m) {
  double a = x0(m, "alpha"), b = x0(m, "beta"), th = x0(m, "theta"), ph = x0(m, "phi");
  return x0(m, "V") * (cos(a) * cos(b) * sin(th) -
                       (sin(ph) * sin(b) + cos(ph) * sin(a) * cos(b)) * cos(th));
}

/* The model holds the point the result reports: each trim variable, a
   state or an input, has exactly the reported value. */
static void assert_model_holds(fdc_model *m, const fdc_trim_result *r) {
  for (int k = 0; k < r->nvar; k++) {
    const fdc_trim_var *v = &r->var[k];
    int i = fdc_model_find_state(m, v->name);
    double held = i >= 0 ? m->x0[i] : *input(m, v->name);
    if (!(held == v->value))
      fail_msg("%s: the model holds %.17g, the result says %.17g", v->name, held,
               v->value);
  }
}

static char *beaver_free[] = {"de", "da", "dr", "pz"};

static void beaver_spec(fdc_trim_spec *s, double V, double H) {
  fdc_trim_spec_init(s);
  s->V = V, s->has_V = 1;
  s->H = H, s->has_H = 1;
  s->free_names = beaver_free;
  s->nfree = 4;
}

/* Far from the answer: wings level, alpha = 0, controls centred, FDC's
   default manifold pressure. */
static void cold_start(fdc_model *m) {
  for (int i = 0; i < m->nx; i++)
    m->x0[i] = 0;
  m->x0[state(m, "beaver.x.V")] = 45;
  *input(m, "uaero.y.de") = 0;
  *input(m, "uaero.y.da") = 0;
  *input(m, "uaero.y.dr") = 0;
  *input(m, "uprop.y.pz") = 20;
}

static void assert_steady(const fdc_trim_result *r) {
  assert_int_equal(r->neq, 6);
  for (int i = 0; i < r->neq; i++) {
    if (!(fabs(r->residual[i]) < 1e-10))
      fail_msg("d/dt %s = %g is not below 1e-10", r->eq_name[i], r->residual[i]);
  }
}

/* FDC 1.4: 35 m/s, 609.6 m, level, n = 1800, df = 0, pz free. */
static void test_published_level_trim(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  cold_start(m);
  fdc_trim_spec spec;
  beaver_spec(&spec, 35, 609.6);
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  assert_near(x0(m, "alpha"), 0.218893146, 1e-6);
  assert_near(x0(m, "beta"), -0.0225956102, 1e-6);
  assert_near(x0(m, "theta"), 0.218893146, 1e-6);
  assert_near(*input(m, "uaero.y.de"), -0.108711003, 1e-6);
  assert_near(*input(m, "uaero.y.da"), 0.00809466546, 1e-6);
  assert_near(*input(m, "uaero.y.dr"), -0.0645833321, 1e-6);
  assert_near(*input(m, "uprop.y.pz"), 21.3996401, 1e-4);
  /* The fixed inputs are untouched. */
  assert_near(*input(m, "uprop.y.n"), 1800, 0.0);
  assert_near(*input(m, "uaero.y.df"), 0, 0.0);
  /* Level, wings level: theta = atan(sin a cos b / (cos a cos b)) = alpha,
     and no rotation. */
  assert_near(x0(m, "theta"), x0(m, "alpha"), 1e-15);
  assert_near(x0(m, "p"), 0, 0.0);
  assert_near(x0(m, "q"), 0, 0.0);
  assert_near(x0(m, "r"), 0, 0.0);
  assert_near(x0(m, "phi"), 0, 0.0);
  assert_near(x0(m, "V"), 35, 0.0);
  assert_near(x0(m, "H"), 609.6, 0.0);
  /* Level: the model's own height equation says so too. */
  assert_near(hdot(m), 0, 1e-12);
  fdc_trim_result_free(&r);
  fdc_model_free(m);
}

typedef struct track {
  int sx; /* signal beaver.x */
  double t_last;
  double V_dev, H_dev, psi_dev, psidot_dev;
  double V0, H0, psidot; /* expected */
  long rows;
} track;

static int track_begin(void *ctx, const fdc_model *m) {
  track *k = ctx;
  int e;
  char err[600];
  if (fdc_model_find_signal(m, "beaver.x", &k->sx, &e, err, sizeof err) != 0)
    fail_msg("%s", err);
  return 0;
}

static int track_row(void *ctx, const fdc_model *m, double t) {
  track *k = ctx;
  const double *x = m->signals[k->sx].data; /* V alpha beta p q r psi theta phi xe ye H */
  k->V_dev = fmax(k->V_dev, fabs(x[0] - k->V0));
  k->H_dev = fmax(k->H_dev, fabs(x[11] - k->H0));
  k->psi_dev = fmax(k->psi_dev, fabs(x[6] - k->psidot * t));
  /* psidot = (q sin phi + r cos phi) / cos theta */
  double psidot = (x[4] * sin(x[8]) + x[5] * cos(x[8])) / cos(x[7]);
  k->psidot_dev = fmax(k->psidot_dev, fabs(psidot - k->psidot));
  k->t_last = t;
  k->rows++;
  return 0;
}

/* The diagram's own 60 s flight (diagrams/beaver.xml's <experiment>). */
static void fly(fdc_model *m, track *k) {
  assert_true(m->run.start == 0 && m->run.stop == 60);
  fdc_sink sink = {track_begin, track_row, k};
  fdc_run_result res;
  assert_int_equal(fdc_simulate(m, NULL, &sink, NULL, &res), FDC_OK);
  assert_near(k->t_last, 60.0, 1e-9);
}

/* Trim at 45 m/s, 1828.8 m (6000 ft); the file it writes, read back by
   --init's reader, flies a minute without drifting. */
static void test_round_trip(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  cold_start(m);
  fdc_trim_spec spec;
  beaver_spec(&spec, 45, 1828.8);
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  fdc_trim_result_free(&r);
  char op[TMP_PATH_MAX];
  tmp_path(op, "op45.xml");
  assert_int_equal(fdc_oppoint_write(m, op, BEAVER, NULL, NULL), 0);

  fdc_model *m2 = rt_load(BEAVER, NULL);
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  assert_int_equal(fdc_oppoint_apply(m2, op, &d), 0);
  /* 17 significant digits: the values come back exactly. */
  for (int i = 0; i < m->nx; i++)
    assert_true(m2->x0[i] == m->x0[i]);
  const char *in[] = {"uaero.y.de", "uaero.y.da", "uaero.y.dr", "uaero.y.df", "uprop.y.n",
                      "uprop.y.pz", "uwind.y[1]", "uwind.y[6]", NULL};
  for (int i = 0; in[i]; i++)
    assert_true(*input(m2, in[i]) == *input(m, in[i]));
  track k = {.V0 = 45, .H0 = 1828.8};
  fly(m2, &k);
  assert_true(k.rows > 100);
  if (!(k.V_dev < 1e-3)) fail_msg("V drifted by %g m/s", k.V_dev);
  if (!(k.H_dev < 0.05)) fail_msg("H drifted by %g m", k.H_dev);
  fdc_model_free(m2);
  fdc_model_free(m);
}

/* The same through the command line: trim -o, then a run with --init. */
static void test_round_trip_command(void **st) {
  (void)st;
  char cmd[4096], op[TMP_PATH_MAX], csv[TMP_PATH_MAX], out[TMP_PATH_MAX];
  tmp_path(op, "op.xml");
  tmp_path(csv, "run.csv");
  tmp_path(out, "trim.out");
  snprintf(
      cmd, sizeof cmd,
      "cd %s && %s trim diagrams/beaver.xml --V 45 --H 1828.8 --free de,da,dr,pz -o %s "
      "> %s && %s diagrams/beaver.xml --init %s --log beaver.x.V --log beaver.x.H -o %s",
      FDC_SOURCE_DIR, FDCRUN, op, out, FDCRUN, op, csv);
  assert_int_equal(system(cmd), 0);
  FILE *f = fopen(csv, "r");
  assert_non_null(f);
  char line[512];
  double t = -1, V = 0, H = 0, dV = 0, dH = 0;
  assert_non_null(fgets(line, sizeof line, f)); /* header: time,V,H */
  assert_non_null(strstr(line, "beaver.x.V"));
  while (fgets(line, sizeof line, f)) {
    assert_int_equal(sscanf(line, "%lf,%lf,%lf", &t, &V, &H), 3);
    dV = fmax(dV, fabs(V - 45));
    dH = fmax(dH, fabs(H - 1828.8));
  }
  fclose(f);
  assert_near(t, 60, 1e-9);
  assert_true(dV < 1e-3);
  assert_true(dH < 0.05);
  /* The file is an operating point with 17-digit values. */
  char *text = rt_read_file(op);
  assert_non_null(text);
  assert_non_null(strstr(text, "<operating-point"));
  assert_non_null(strstr(text, "<state name=\"beaver.x.alpha\" value=\""));
  assert_non_null(strstr(text, "<input name=\"uprop.y.pz\" value=\""));
  assert_non_null(strstr(text, "<input name=\"uwind.y.uw\" value=\"0\"/>"));
  free(text);
}

/* A coordinated turn at 3 deg/s: psi grows at exactly that rate. */
static void test_coordinated_turn(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  cold_start(m);
  fdc_trim_spec spec;
  beaver_spec(&spec, 45, 1828.8);
  spec.kind = FDC_TRIM_TURN;
  spec.rate = 3 * DEG;
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  fdc_trim_result_free(&r);
  /* The coordination constraint with gamma = 0 (b = 0):
     phi = atan(G cos(beta) / (cos(alpha) (1 - G tan(alpha) sin(beta)))),
     G = psidot V / g0. */
  double a = x0(m, "alpha"), b = x0(m, "beta");
  double G = 3 * DEG * 45 / 9.80665;
  assert_near(x0(m, "phi"), atan(G * cos(b) / (cos(a) * (1 - G * tan(a) * sin(b)))),
              1e-12);
  /* Body rates of a pure yaw rate: p = -sin(theta) psidot, q = sin(phi)
     cos(theta) psidot, r = cos(phi) cos(theta) psidot. */
  double th = x0(m, "theta"), ph = x0(m, "phi");
  assert_near(x0(m, "p"), -sin(th) * 3 * DEG, 1e-15);
  assert_near(x0(m, "q"), sin(ph) * cos(th) * 3 * DEG, 1e-15);
  assert_near(x0(m, "r"), cos(ph) * cos(th) * 3 * DEG, 1e-15);
  track k = {.V0 = 45, .H0 = 1828.8, .psidot = 3 * DEG};
  fly(m, &k);
  if (!(k.psidot_dev < 1e-8)) fail_msg("psidot wandered by %g rad/s", k.psidot_dev);
  if (!(k.psi_dev < 1e-6)) fail_msg("psi is off 3 deg/s * t by %g rad", k.psi_dev);
  assert_true(k.V_dev < 1e-3);
  assert_true(k.H_dev < 0.05);
  fdc_model_free(m);
}

/* A climb at a given rate, a descent at a given flight-path angle, and a
   free flight-path angle at fixed manifold pressure. */
static void test_climb_and_descent(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  fdc_trim_spec spec;
  beaver_spec(&spec, 40, 1000);
  spec.climb_rate = 2, spec.has_climb_rate = 1;
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  assert_near(climb_rate_of_state(m), 2.0, 1e-12);
  assert_near(hdot(m), 2.0, 1e-9);
  fdc_trim_result_free(&r);

  beaver_spec(&spec, 40, 1000);
  spec.gamma = -3 * DEG, spec.has_gamma = 1;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  assert_near(hdot(m), 40 * sin(-3 * DEG), 1e-9);
  double pz_descent = *input(m, "uprop.y.pz");
  fdc_trim_result_free(&r);

  /* pz fixed at the level-flight value plus 3 inches: gamma free, and the
     aircraft climbs. */
  beaver_spec(&spec, 40, 1000);
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  double pz_level = *input(m, "uprop.y.pz");
  assert_true(pz_descent < pz_level);
  fdc_trim_result_free(&r);
  *input(m, "uprop.y.pz") = pz_level + 3;
  char *free_gamma[] = {"de", "da", "dr", "gamma"};
  beaver_spec(&spec, 40, 1000);
  spec.free_names = free_gamma;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  assert_near(*input(m, "uprop.y.pz"), pz_level + 3, 0.0);
  assert_true(r.gamma > 1 * DEG);
  assert_near(hdot(m), 40 * sin(r.gamma), 1e-9);
  fdc_trim_result_free(&r);
  fdc_model_free(m);
}

/* Pull-up and rolls: the body rates follow the Euler rates. */
static void test_pullup_and_roll(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  fdc_trim_spec spec;
  fdc_trim_result r;
  beaver_spec(&spec, 45, 1000);
  spec.kind = FDC_TRIM_PULLUP;
  spec.rate = 4 * DEG;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  assert_near(x0(m, "q"), 4 * DEG, 1e-15);
  assert_near(x0(m, "p"), 0, 0.0);
  assert_near(x0(m, "r"), 0, 0.0);
  fdc_trim_result_free(&r);

  beaver_spec(&spec, 45, 1000);
  spec.kind = FDC_TRIM_ROLL;
  spec.rate = 10 * DEG;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  /* About the stability x-axis: p = phidot cos(alpha), r = phidot sin(alpha). */
  assert_near(x0(m, "p"), 10 * DEG * cos(x0(m, "alpha")), 1e-15);
  assert_near(x0(m, "r"), 10 * DEG * sin(x0(m, "alpha")), 1e-15);
  assert_near(x0(m, "q"), 0, 0.0);
  fdc_trim_result_free(&r);

  beaver_spec(&spec, 45, 1000);
  spec.kind = FDC_TRIM_ROLL;
  spec.rate = 10 * DEG;
  spec.body_axis_roll = 1;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_steady(&r);
  assert_near(x0(m, "p"), 10 * DEG, 1e-15);
  assert_near(x0(m, "r"), 0, 0.0);
  fdc_trim_result_free(&r);
  fdc_model_free(m);
}

/* The whole file, failing the test if there is none; valid until the next
   call, so that a check can read a file in one expression. */
static const char *read_all(const char *path) {
  static char *text;
  free(text);
  text = rt_read_file(path);
  if (!text) fail_msg("cannot read %s", path);
  return text;
}

static int run(const char *cmd) {
  int rc = system(cmd);
  assert_true(WIFEXITED(rc));
  return WEXITSTATUS(rc);
}

/* Well below the stall there is no steady state: exit 6, a message, the
   closest point and no file. */
static void test_no_trim_below_stall(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  fdc_trim_spec spec;
  beaver_spec(&spec, 15, 609.6);
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_NO_TRIM);
  assert_non_null(strstr(r.message, "no steady state"));
  assert_true(r.max_residual > 1e-3);
  /* The closest point is in the model, inside the accepted alpha range. */
  assert_near(x0(m, "V"), 15, 0.0);
  assert_true(x0(m, "alpha") <= 30 * DEG && x0(m, "alpha") >= -15 * DEG);
  fdc_trim_result_free(&r);
  fdc_model_free(m);

  char cmd[4096], op[TMP_PATH_MAX], out[TMP_PATH_MAX], err[TMP_PATH_MAX];
  tmp_path(op, "none.xml");
  tmp_path(out, "none.out");
  tmp_path(err, "none.err");
  snprintf(
      cmd, sizeof cmd,
      "cd %s && %s trim diagrams/beaver.xml --V 15 --H 609.6 --free de,da,dr,pz -o %s > "
      "%s 2> %s",
      FDC_SOURCE_DIR, FDCRUN, op, out, err);
  assert_int_equal(run(cmd), FDC_ERR_NO_TRIM);
  assert_non_null(strstr(read_all(err), "no steady state found"));
  assert_non_null(strstr(read_all(out), "closest point"));
  assert_int_equal(access(op, F_OK), -1);
}

/* A steady state that exists only outside the accepted range of alpha. */
static void test_no_trim_in_range(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  fdc_trim_spec spec;
  beaver_spec(&spec, 35, 609.6);
  fdc_trim_range range = {"alpha", -5 * DEG, 10 * DEG, 0};
  spec.ranges = &range;
  spec.nranges = 1;
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_NO_TRIM);
  assert_non_null(strstr(r.message, "upper limit 10 deg"));
  assert_non_null(strstr(r.message, "outside the accepted ranges"));
  assert_near(x0(m, "alpha"), 10 * DEG, 1e-12);
  assert_model_holds(m, &r);
  fdc_trim_result_free(&r);
  /* An engine that cannot give the power: pz limited to 15 inches. */
  beaver_spec(&spec, 35, 609.6);
  fdc_trim_range pz = {"pz", 10, 15, 0};
  spec.ranges = &pz;
  spec.nranges = 1;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_NO_TRIM);
  assert_non_null(strstr(r.message, "uprop.y.pz is at its upper limit 15"));
  /* The closest point is what the model is left with, pz at its limit
     exactly (explaining the failure perturbs the inputs on the way). */
  assert_model_holds(m, &r);
  assert_near(*input(m, "uprop.y.pz"), 15, 0.0);
  fdc_trim_result_free(&r);
  fdc_model_free(m);
}

/* --range takes alpha in degrees however it is spelled. */
static void test_range_spelling(void **st) {
  (void)st;
  const char *spelling[2] = {"alpha", "beaver.x.alpha"};
  char out[2][TMP_PATH_MAX], err[2][TMP_PATH_MAX], text[2][16384];
  for (int k = 0; k < 2; k++) {
    char name[64], cmd[2048];
    snprintf(name, sizeof name, "range%d.out", k);
    tmp_path(out[k], name);
    snprintf(name, sizeof name, "range%d.err", k);
    tmp_path(err[k], name);
    snprintf(cmd, sizeof cmd,
             "cd %s && %s trim diagrams/beaver.xml --V 35 --H 609.6 --free de,da,dr,pz "
             "--range %s=-5:10 > %s 2> %s",
             FDC_SOURCE_DIR, FDCRUN, spelling[k], out[k], err[k]);
    assert_int_equal(run(cmd), FDC_ERR_NO_TRIM);
    assert_non_null(
        strstr(read_all(err[k]), "beaver.x.alpha is at its upper limit 10 deg"));
    snprintf(text[k], sizeof text[k], "%s", read_all(out[k]));
  }
  assert_string_equal(text[0], text[1]);
  assert_non_null(strstr(text[0], "(10.000000 deg)"));
}

/* A start that is not a number (an input left at NaN): the model is left
   with the point reported, not with states of some earlier evaluation. */
static void test_no_trim_from_nan(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  *input(m, "uaero.y.de") = NAN;
  fdc_trim_spec spec;
  beaver_spec(&spec, 35, 609.6);
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_NO_TRIM);
  assert_model_holds(m, &r);
  assert_near(x0(m, "V"), 35, 0.0);
  assert_near(x0(m, "H"), 609.6, 0.0);
  fdc_trim_result_free(&r);
  fdc_model_free(m);
}

/* Asking for the wrong number of free inputs, and other bad requests. */
static void test_bad_requests(void **st) {
  (void)st;
  fdc_model *m = rt_load(BEAVER, NULL);
  fdc_trim_spec spec;
  beaver_spec(&spec, 35, 609.6);
  spec.nfree = 3;
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_USAGE);
  assert_non_null(strstr(r.message, "free 4 inputs with --free (you gave 3)"));
  assert_non_null(strstr(r.message, "uprop.y.pz"));
  fdc_trim_result_free(&r);
  char *bad[] = {"de", "da", "dr", "throttle"};
  beaver_spec(&spec, 35, 609.6);
  spec.free_names = bad;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_USAGE);
  assert_non_null(strstr(r.message, "throttle"));
  fdc_trim_result_free(&r);
  /* --states with a trailing dot, and one longer than any name kept: cut
     to fit, and refused with the name as given. */
  beaver_spec(&spec, 35, 609.6);
  spec.states_prefix = "beaver.x.";
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  fdc_trim_result_free(&r);
  char prefix[302];
  memset(prefix, 'a', 300);
  prefix[300] = '.';
  prefix[301] = '\0';
  beaver_spec(&spec, 35, 609.6);
  spec.states_prefix = prefix;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_ERR_USAGE);
  assert_non_null(strstr(r.message, "--states aaaa"));
  assert_non_null(strstr(r.message, "the diagram has no state"));
  fdc_trim_result_free(&r);
  fdc_model_free(m);

  char cmd[4096], err[TMP_PATH_MAX], help[TMP_PATH_MAX];
  tmp_path(err, "bad.err");
  tmp_path(help, "help.out");
  snprintf(cmd, sizeof cmd,
           "cd %s && %s trim diagrams/beaver.xml --kind turn 2> %s >/dev/null",
           FDC_SOURCE_DIR, FDCRUN, err);
  assert_int_equal(run(cmd), FDC_ERR_USAGE);
  assert_non_null(strstr(read_all(err), "--turn-rate"));
  snprintf(
      cmd, sizeof cmd,
      "cd %s && %s trim diagrams/beaver.xml --free de,da,dr,pz --fix beaver.x.V 2> %s "
      ">/dev/null",
      FDC_SOURCE_DIR, FDCRUN, err);
  assert_int_equal(run(cmd), FDC_ERR_USAGE);
  assert_non_null(strstr(read_all(err), "cannot be fixed"));
  snprintf(cmd, sizeof cmd, "cd %s && %s trim --help > %s", FDC_SOURCE_DIR, FDCRUN, help);
  assert_int_equal(run(cmd), 0);
  assert_non_null(strstr(read_all(help), "--turn-rate"));
}

static const char ss_diagram[] = "<diagram name=\"state space\">\n"
                                 "  <block type=\"Constant\" name=\"u\"><param "
                                 "name=\"value\">1.5 -0.5</param></block>\n"
                                 "  <block type=\"StateSpace\" name=\"ss\">\n"
                                 "    <param name=\"A\">-1 0.5; 0.25 -2</param>\n"
                                 "    <param name=\"B\">1 2; 0 -1</param>\n"
                                 "    <param name=\"C\">1 0</param>\n"
                                 "    <param name=\"x0\">1 0</param>\n"
                                 "  </block>\n"
                                 "  <connect from=\"u.y\" to=\"ss.u\"/>\n"
                                 "</diagram>\n";

/* Any diagram without flight states is brought to rest: A x + B u = 0. */
static void test_steady_state_space(void **st) {
  (void)st;
  char path[TMP_PATH_MAX], op[TMP_PATH_MAX], csv[TMP_PATH_MAX];
  tmp_path(path, "ss.xml");
  tmp_path(op, "ss_op.xml");
  tmp_path(csv, "ss.csv");
  rt_write_file(path, ss_diagram);
  fdc_model *m = rt_load(path, NULL);
  fdc_trim_spec spec;
  fdc_trim_spec_init(&spec);
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_int_equal(r.kind, FDC_TRIM_STEADY);
  /* B u = (0.5, 0.5); x = -A^-1 B u with A^-1 = [-2 -0.5; -0.25 -1] / 1.875:
     x = (1.25, 0.625) / 1.875 = (2/3, 1/3). */
  assert_near(m->x0[0], 2.0 / 3.0, 1e-13);
  assert_near(m->x0[1], 1.0 / 3.0, 1e-13);
  assert_true(r.max_residual <= 1e-12);
  fdc_trim_result_free(&r);

  /* x1 held at 1, the second input free:
     -1 + 0.5 x2 + 1.5 + 2 u2 = 0 and 0.25 - 2 x2 - u2 = 0
     give u2 = 0.25 - 2 x2, 1 - 3.5 x2 = 0: x2 = 2/7, u2 = -9/28. */
  m->x0[0] = 1;
  m->x0[1] = 0;
  char *fix[] = {"ss.x[1]"}, *free_u[] = {"u.y[2]"};
  spec.fix_names = fix;
  spec.nfix = 1;
  spec.free_names = free_u;
  spec.nfree = 1;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  assert_near(m->x0[0], 1.0, 0.0);
  assert_near(m->x0[1], 2.0 / 7.0, 1e-13);
  assert_near(*input(m, "u.y[2]"), -9.0 / 28.0, 1e-13);
  assert_near(*input(m, "u.y[1]"), 1.5, 0.0);
  fdc_trim_result_free(&r);
  fdc_model_free(m);

  /* The command: flight options are refused here, and a written point runs. */
  char cmd[4096];
  snprintf(cmd, sizeof cmd, "%s trim %s --V 30 2>/dev/null >/dev/null", FDCRUN, path);
  assert_int_equal(run(cmd), FDC_ERR_USAGE);
  snprintf(cmd, sizeof cmd,
           "%s trim %s -o %s >/dev/null && %s %s --init %s --stop 5 --log ss.y -o %s",
           FDCRUN, path, op, FDCRUN, path, op, csv);
  assert_int_equal(run(cmd), 0);
  assert_non_null(strstr(read_all(csv), "\n5,0.66666666666666"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_published_level_trim),
      cmocka_unit_test(test_round_trip),
      cmocka_unit_test(test_round_trip_command),
      cmocka_unit_test(test_coordinated_turn),
      cmocka_unit_test(test_climb_and_descent),
      cmocka_unit_test(test_pullup_and_roll),
      cmocka_unit_test(test_no_trim_below_stall),
      cmocka_unit_test(test_no_trim_in_range),
      cmocka_unit_test(test_range_spelling),
      cmocka_unit_test(test_no_trim_from_nan),
      cmocka_unit_test(test_bad_requests),
      cmocka_unit_test(test_steady_state_space),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
