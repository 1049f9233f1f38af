/*
 * Trim and fly in wind: a steady coordinated turn in a constant wind fixed
 * in the Earth frame (diagrams/examples/turn_in_wind.xml: Cwind, BodyWind).
 * Relative to the air a steady wind changes nothing, so
 *  - the trim in the wind is the trim in still air (the same alpha, beta,
 *    controls and body rates);
 *  - flown for 60 s, V alpha beta p q r theta phi stay at their trimmed
 *    values (to 1e-8) and psi turns at the trimmed rate as in still air;
 *  - the ground track is the still-air track plus the wind times time
 *    (10 m/s from the West: ye gains 10 t).
 * Fed FDC's zero wind derivatives instead (the same body-axis wind, rates
 * zeroed), the turn feels the spurious force -m omega x W_b and does not
 * stay trimmed.
 */
#define _POSIX_C_SOURCE 200809L
#include "model_util.h"

#include "fdc/status.h"
#include "trim.h"

#define DEG     (3.14159265358979323846 / 180.0)
#define DIAGRAM "diagrams/examples/turn_in_wind.xml"
#define WIND    10.0 /* m/s, blowing East */

static char *beaver_free[] = {"de", "da", "dr", "pz"};

static const char *const x_names[] = {"beaver.x.V",
                                      "beaver.x.alpha",
                                      "beaver.x.beta",
                                      "beaver.x.p",
                                      "beaver.x.q",
                                      "beaver.x.r",
                                      "beaver.x.psi",
                                      "beaver.x.theta",
                                      "beaver.x.phi",
                                      "beaver.x.xe",
                                      "beaver.x.ye",
                                      "beaver.x.H",
                                      NULL};
enum { V, ALPHA, BETA, P, Q, R, PSI, THETA, PHI, XE, YE, H };

static void trim_turn(fdc_model *m) {
  fdc_trim_spec spec;
  fdc_trim_spec_init(&spec);
  spec.V = 45, spec.has_V = 1;
  spec.H = 1828.8, spec.has_H = 1;
  spec.kind = FDC_TRIM_TURN;
  spec.rate = 3 * DEG;
  spec.free_names = beaver_free;
  spec.nfree = 4;
  fdc_trim_result r;
  assert_int_equal(fdc_trim(m, &spec, &r), FDC_OK);
  for (int i = 0; i < r.neq; i++)
    if (!(fabs(r.residual[i]) < 1e-10)) fail_msg("%s = %g", r.eq_name[i], r.residual[i]);
  fdc_trim_result_free(&r);
}

static void trim_and_fly(const char *rel, const char *const *sets, rt_record *rec) {
  fdc_run_overrides sixty = {.stop = 60, .has_stop = 1};
  fdc_build_options opt = {.run = &sixty};
  fdc_model *m = rel[0] == '/' ? rt_load(rel, &opt) : mu_load_run(rel, sets, &sixty);
  trim_turn(m);
  rt_record_signals(rec, m, x_names);
  mu_run(m, rec);
  fdc_model_free(m);
}

static void test_turn_in_constant_wind(void **state) {
  (void)state;
  rt_record wind, still;
  trim_and_fly(DIAGRAM, NULL, &wind);
  trim_and_fly(DIAGRAM, (const char *const[]){"wind.Vw", "0", NULL}, &still);
  assert_int_equal(wind.rows, still.rows);
  assert_true(wind.rows >= 121);
  double dev = 0.0, dpsi = 0.0, dtrack = 0.0;
  for (int k = 0; k < wind.rows; k++) {
    double t = wind.t[k];
    static const int air[] = {V, ALPHA, BETA, P, Q, R, THETA, PHI};
    for (size_t i = 0; i < sizeof air / sizeof air[0]; i++) {
      /* at the trimmed value, and the same as in still air */
      dev = fmax(dev, fabs(rt_at(&wind, k, air[i]) - rt_at(&wind, 0, air[i])));
      dev = fmax(dev, fabs(rt_at(&wind, k, air[i]) - rt_at(&still, k, air[i])));
    }
    dpsi = fmax(dpsi, fabs(rt_at(&wind, k, PSI) - rt_at(&still, k, PSI)));
    dtrack = fmax(dtrack, fabs(rt_at(&wind, k, XE) - rt_at(&still, k, XE)));
    dtrack = fmax(dtrack, fabs(rt_at(&wind, k, YE) - rt_at(&still, k, YE) - WIND * t));
    dtrack = fmax(dtrack, fabs(rt_at(&wind, k, H) - rt_at(&still, k, H)));
  }
  if (!(dev < 1e-8)) fail_msg("the air-relative states moved by %g", dev);
  if (!(dpsi < 1e-8)) fail_msg("psi differs from the still-air turn by %g rad", dpsi);
  if (!(dtrack < 1e-6)) fail_msg("the track is off still air + wind t by %g m", dtrack);
  /* it is a turn: psi went round 3 deg/s * 60 s = 180 deg, and the wind
     carried the aircraft 600 m East of the still-air circle */
  assert_near(rt_at(&wind, wind.rows - 1, PSI), 180 * DEG, 1e-6);
  assert_near(rt_at(&wind, wind.rows - 1, YE) - rt_at(&still, still.rows - 1, YE), 600.0,
              1e-6);
  rt_record_free(&wind);
  rt_record_free(&still);
}

/* The same turn with uwind's rates cut to zero (FDC's Cwind): uwind =
   [1 1 1 0 0 0] .* BodyWind's output. */
static void test_zero_wind_derivatives_do_not_hold(void **state) {
  (void)state;
  char path[1024], dir[256];
  snprintf(path, sizeof path, "%s/%s", FDC_SOURCE_DIR, DIAGRAM);
  char *text = rt_read_file(path);
  const char *wire = "<connect from=\"bodywind.uwind\" to=\"beaver.uwind\"/>";
  char *at = strstr(text, wire);
  assert_non_null(at);
  *at = '\0';
  rt_tmpdir("wind_turn", dir, sizeof dir);
  char out[1024], *fdc = malloc(strlen(text) + 4096);
  snprintf(out, sizeof out, "%s/fdc_style.xml", dir);
  sprintf(fdc,
          "%s<block type=\"Gain\" name=\"no_rates\"><param name=\"K\">1 1 1 0 0 0</param>"
          "</block>\n<connect from=\"bodywind.uwind\" to=\"no_rates.u\"/>\n"
          "<connect from=\"no_rates.y\" to=\"beaver.uwind\"/>%s",
          text, at + strlen(wire));
  rt_write_file(out, fdc);
  rt_record rec;
  fdc_run_overrides sixty = {.stop = 60, .has_stop = 1};
  fdc_build_options opt = {.run = &sixty};
  fdc_model *m = rt_load(out, &opt);
  trim_turn(m);
  rt_record_signals(&rec, m, x_names);
  mu_run(m, &rec);
  double dV = 0.0;
  for (int k = 0; k < rec.rows; k++)
    dV = fmax(dV, fabs(rt_at(&rec, k, V) - rt_at(&rec, 0, V)));
  /* -m omega x W_b is about 0.5 m/s^2 here: V leaves 45 m/s at once */
  if (!(dV > 0.1)) fail_msg("V moved by only %g m/s with zero wind derivatives", dV);
  rt_record_free(&rec);
  fdc_model_free(m);
  free(fdc);
  free(text);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_turn_in_constant_wind),
      cmocka_unit_test(test_zero_wind_derivatives_do_not_hold),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
