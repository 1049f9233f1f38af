/*
 * fdcrun lin: linear models by central differences and their modes.
 *
 * A StateSpace diagram is linear, so the linearisation must return the
 * block's own A, B, C, D (to rounding); a second-order system has modes
 * known in closed form; the Beaver's modes at FDC 1.4's trim have the
 * pattern every FDC user knows (short period well damped, phugoid lightly
 * damped, Dutch roll, fast roll subsidence, slow spiral).
 */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define SCRATCH_NAME "lin"
#include "analysis_support.h"

#include "analysis.h"
#include "build.h"
#include "fdc/status.h"
#include "lin.h"
#include "oppoint.h"
#include "trim.h"

/* A 3-state, 2-input, 2-output system with feedthrough; x0 and u are off
   zero so that nothing depends on linearising at the origin. */
static const double Ass[3][3] = {{-1, 0.5, 0}, {0.25, -2, 1}, {0, -0.75, -0.3}};
static const double Bss[3][2] = {{1, 2}, {0, -1}, {0.5, 0}};
static const double Css[2][3] = {{1, 0, 2}, {0, 3, -1}};
static const double Dss[2][2] = {{0, 0.25}, {-0.5, 0}};

static const char ss_diagram[] =
    "<diagram name=\"state space\">\n"
    "  <block type=\"Constant\" name=\"u\"><param name=\"value\">1.5 "
    "-0.5</param></block>\n"
    "  <block type=\"StateSpace\" name=\"ss\">\n"
    "    <param name=\"A\">-1 0.5 0; 0.25 -2 1; 0 -0.75 -0.3</param>\n"
    "    <param name=\"B\">1 2; 0 -1; 0.5 0</param>\n"
    "    <param name=\"C\">1 0 2; 0 3 -1</param>\n"
    "    <param name=\"D\">0 0.25; -0.5 0</param>\n"
    "    <param name=\"x0\">0.2 -0.4 3</param>\n"
    "  </block>\n"
    "  <connect from=\"u.y\" to=\"ss.u\"/>\n"
    "</diagram>\n";

static void check_ss(const fdc_linear *lin, double tol) {
  assert_int_equal(lin->nx, 3);
  assert_int_equal(lin->nu, 2);
  assert_int_equal(lin->ny, 2);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      assert_near(lin->A[i * 3 + j], Ass[i][j], tol);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++)
      assert_near(lin->B[i * 2 + j], Bss[i][j], tol);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 3; j++)
      assert_near(lin->C[i * 3 + j], Css[i][j], tol);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      assert_near(lin->D[i * 2 + j], Dss[i][j], tol);
}

/* A model that is nonlinear where it is linearised, with its Jacobian in
   closed form: a' = a b, b' = -a^3 + u^2, at a = 1.5, b = -0.7, u = 0.8:
     A = [b a; -3 a^2 0] = [-0.7 1.5; -6.75 0],  B = [0; 2 u] = [0; 1.6].
   docs/trim-lin.md claims about 1e-10 relative error for a smooth model;
   a forward difference would be off by h f''/2 (h = 6.06e-6 max(|v|, 1)):
   4e-5 in A[2][1] and 6e-6 in B[2], far outside 1e-9. */
static void test_nonlinear_jacobian_closed_form(void **state) {
  (void)state;
  char path[TMP_PATH_MAX];
  tmp_path(path, "cubic.xml");
  rt_write_file(
      path,
      "<diagram name=\"a' = a b, b' = -a^3 + u^2\">\n"
      "  <block type=\"Integrator\" name=\"a\"><param name=\"x0\">1.5</param></block>\n"
      "  <block type=\"Integrator\" name=\"b\"><param name=\"x0\">-0.7</param></block>\n"
      "  <block type=\"Constant\" name=\"u\"><param name=\"value\">0.8</param></block>\n"
      "  <block type=\"Product\" name=\"ab\"/>\n"
      "  <block type=\"Product\" name=\"aa\"/>\n"
      "  <block type=\"Product\" name=\"aaa\"/>\n"
      "  <block type=\"Gain\" name=\"neg\"><param name=\"K\">-1</param></block>\n"
      "  <block type=\"Product\" name=\"uu\"/>\n"
      "  <block type=\"Sum\" name=\"s\"/>\n"
      "  <connect from=\"a.y\" to=\"ab.u1\"/><connect from=\"b.y\" to=\"ab.u2\"/>\n"
      "  <connect from=\"ab.y\" to=\"a.u\"/>\n"
      "  <connect from=\"a.y\" to=\"aa.u1\"/><connect from=\"a.y\" to=\"aa.u2\"/>\n"
      "  <connect from=\"aa.y\" to=\"aaa.u1\"/><connect from=\"a.y\" to=\"aaa.u2\"/>\n"
      "  <connect from=\"aaa.y\" to=\"neg.u\"/>\n"
      "  <connect from=\"u.y\" to=\"uu.u1\"/><connect from=\"u.y\" to=\"uu.u2\"/>\n"
      "  <connect from=\"neg.y\" to=\"s.u1\"/><connect from=\"uu.y\" to=\"s.u2\"/>\n"
      "  <connect from=\"s.y\" to=\"b.u\"/>\n"
      "</diagram>\n");
  fdc_model *m = rt_load(path, NULL);
  int states[2] = {0, 1};
  assert_string_equal(m->state_names[0], "a.y");
  assert_string_equal(m->state_names[1], "b.y");
  fdc_input_list in = {0};
  assert_int_equal(fdc_top_inputs(m, &in), 0);
  assert_int_equal(in.n, 1);
  fdc_linear lin;
  char err[600];
  assert_int_equal(fdc_linearise(m, states, 2, &in, NULL, 0, fdc_lin_default_step(), &lin,
                                 err, sizeof err),
                   0);
  const double a = 1.5, b = -0.7, u = 0.8;
  const double A[2][2] = {{b, a}, {-3 * a * a, 0}}, B[2] = {0, 2 * u};
  for (int i = 0; i < 2; i++) {
    for (int j = 0; j < 2; j++)
      assert_near(lin.A[i * 2 + j], A[i][j], 1e-9 * fmax(fabs(A[i][j]), 1));
    assert_near(lin.B[i], B[i], 1e-9 * fmax(fabs(B[i]), 1));
  }
  fdc_linear_free(&lin);
  fdc_input_list_free(&in);
  fdc_model_free(m);
}

static void test_state_space_matrices(void **state) {
  (void)state;
  char path[TMP_PATH_MAX];
  fdc_model *m = tmp_load(path, "ss.xml", ss_diagram);
  fdc_flight fl;
  char err[600];
  assert_int_equal(fdc_flight_find(m, NULL, &fl, err, sizeof err), 0);
  assert_int_equal(fl.found, 0);
  int states[3] = {0, 1, 2};
  fdc_input_list in = {0};
  assert_int_equal(fdc_top_inputs(m, &in), 0);
  assert_int_equal(in.n, 2);
  assert_string_equal(in.name[0], "u.y[1]");
  fdc_lin_output *out = NULL;
  int nout = 0;
  assert_int_equal(fdc_lin_resolve_output(m, &fl, "ss.y", &out, &nout, err, sizeof err),
                   0);
  assert_int_equal(nout, 2);
  fdc_linear lin;
  assert_int_equal(fdc_linearise(m, states, 3, &in, out, nout, fdc_lin_default_step(),
                                 &lin, err, sizeof err),
                   0);
  check_ss(&lin, 1e-8);
  assert_string_equal(lin.xname[0], "ss.x[1]");
  assert_string_equal(lin.yname[1], "ss.y[2]");
  /* The operating point is the diagram's and the rates there are A x0 + B u:
     -1*0.2 + 0.5*-0.4 + 1*1.5 + 2*-0.5 = 0.1. */
  assert_near(lin.x0[2], 3.0, 0.0);
  assert_near(lin.u0[1], -0.5, 0.0);
  assert_near(lin.f0[0], 0.1, 1e-15);
  /* The inputs are back at their values afterwards. */
  assert_near(*in.slot[0], 1.5, 0.0);
  fdc_linear_free(&lin);

  /* A subset: states 1 and 3, the middle one held at -0.4; the outputs
     default to the states themselves (C = I, D = 0). */
  int sub[2] = {0, 2};
  fdc_lin_output *xo = NULL;
  int nxo = 0;
  for (int k = 0; k < 2; k++)
    assert_int_equal(fdc_lin_resolve_output(m, &fl, m->state_names[sub[k]], &xo, &nxo,
                                            err, sizeof err),
                     0);
  assert_int_equal(fdc_linearise(m, sub, 2, &in, xo, nxo, fdc_lin_default_step(), &lin,
                                 err, sizeof err),
                   0);
  assert_near(lin.A[0 * 2 + 0], -1.0, 1e-8);
  assert_near(lin.A[0 * 2 + 1], 0.0, 1e-8);
  assert_near(lin.A[1 * 2 + 0], 0.0, 1e-8);
  assert_near(lin.A[1 * 2 + 1], -0.3, 1e-8);
  assert_near(lin.B[1 * 2 + 0], 0.5, 1e-8);
  assert_near(lin.C[0], 1.0, 0.0);
  assert_near(lin.C[1], 0.0, 0.0);
  assert_near(lin.D[0], 0.0, 0.0);
  fdc_linear_free(&lin);
  free(xo);
  free(out);
  fdc_input_list_free(&in);
  fdc_model_free(m);
}

/* Reads the numbers of a --txt matrix file (comment lines skipped). */
static int read_txt(const char *path, double *v, int max) {
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  char line[4096];
  int n = 0;
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    char *p = line, *end;
    for (;;) {
      double d = strtod(p, &end);
      if (end == p) break;
      if (n < max) v[n] = d;
      n++;
      p = end;
    }
  }
  fclose(f);
  return n;
}

static void test_state_space_command(void **state) {
  (void)state;
  char path[TMP_PATH_MAX], script[TMP_PATH_MAX], prefix[TMP_PATH_MAX], out[TMP_PATH_MAX];
  char txt[TMP_PATH_MAX];
  tmp_path(path, "ss.xml");
  tmp_path(script, "lin.m");
  tmp_path(prefix, "ss");
  tmp_path(out, "lin.out");
  rt_write_file(path, ss_diagram);
  char cmd[4096];
  snprintf(cmd, sizeof cmd, "%s lin %s --outputs ss.y -o %s --txt %s > %s", FDCRUN, path,
           script, prefix, out);
  assert_int_equal(system(cmd), 0);
  double v[16];
  assert_int_equal(read_txt(tmp_path(txt, "ss_A.txt"), v, 16), 9);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      assert_near(v[i * 3 + j], Ass[i][j], 1e-8);
  assert_int_equal(read_txt(tmp_path(txt, "ss_B.txt"), v, 16), 6);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++)
      assert_near(v[i * 2 + j], Bss[i][j], 1e-8);
  assert_int_equal(read_txt(tmp_path(txt, "ss_C.txt"), v, 16), 6);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 3; j++)
      assert_near(v[i * 3 + j], Css[i][j], 1e-8);
  assert_int_equal(read_txt(tmp_path(txt, "ss_D.txt"), v, 16), 4);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      assert_near(v[i * 2 + j], Dss[i][j], 1e-8);
  /* The Octave script names everything. */
  char *text = rt_read_file(script);
  assert_non_null(text);
  assert_non_null(strstr(text, "state_names = {'ss.x[1]'; 'ss.x[2]'; 'ss.x[3]'};"));
  assert_non_null(strstr(text, "input_names = {'u.y[1]'; 'u.y[2]'};"));
  assert_non_null(strstr(text, "output_names = {'ss.y[1]'; 'ss.y[2]'};"));
  assert_non_null(strstr(text, "A = [\n"));
  assert_non_null(strstr(text, "D = [\n"));
  free(text);
  /* -o must be an Octave script; the diagram is the one that just worked. */
  char err[TMP_PATH_MAX];
  tmp_path(err, "lin.err");
  snprintf(cmd, sizeof cmd, "%s lin %s -o %s 2>%s >/dev/null", FDCRUN, path,
           tmp_path(txt, "lin.txt"), err);
  int rc = system(cmd);
  assert_true(WIFEXITED(rc) && WEXITSTATUS(rc) == FDC_ERR_USAGE);
  text = rt_read_file(err);
  assert_non_null(text);
  assert_non_null(strstr(text, "needs a name ending in .m"));
  free(text);
  assert_int_equal(access(txt, F_OK), -1);
}

/* An output name that ends two states' names is refused as ambiguous (not
   as a missing signal); a name that is nothing gets the signal lookup's
   message. */
static void test_output_names(void **state) {
  (void)state;
  char path[TMP_PATH_MAX];
  tmp_path(path, "two.xml");
  rt_write_file(path,
                "<diagram name=\"two\">\n"
                "  <block type=\"Constant\" name=\"u\"><param "
                "name=\"value\">1</param></block>\n"
                "  <block type=\"StateSpace\" name=\"a\"><param name=\"A\">-1</param>"
                "<param name=\"B\">1</param><param name=\"C\">1</param></block>\n"
                "  <block type=\"StateSpace\" name=\"b\"><param name=\"A\">-2</param>"
                "<param name=\"B\">1</param><param name=\"C\">1</param></block>\n"
                "  <connect from=\"u.y\" to=\"a.u\"/>\n"
                "  <connect from=\"u.y\" to=\"b.u\"/>\n"
                "</diagram>\n");
  fdc_model *m = rt_load(path, NULL);
  fdc_flight fl;
  char err[600];
  assert_int_equal(fdc_flight_find(m, NULL, &fl, err, sizeof err), 0);
  fdc_lin_output *out = NULL;
  int nout = 0;
  assert_int_equal(fdc_lin_resolve_output(m, &fl, "x[1]", &out, &nout, err, sizeof err),
                   -1);
  assert_non_null(strstr(err, "output 'x[1]': 'x[1]' could be any of 2 states"));
  assert_int_equal(fdc_lin_resolve_output(m, &fl, "zz", &out, &nout, err, sizeof err),
                   -1);
  assert_non_null(strstr(err, "output 'zz': no signal 'zz'"));
  assert_int_equal(nout, 0);
  /* The full name is fine. */
  assert_int_equal(fdc_lin_resolve_output(m, &fl, "b.x[1]", &out, &nout, err, sizeof err),
                   0);
  assert_int_equal(nout, 1);
  assert_int_equal(out[0].state, fdc_model_find_state(m, "b.x[1]"));
  free(out);
  fdc_model_free(m);
}

/* x'' + 0.4 x' + 4 x = u: wn = 2, zeta = 0.1; and a separate unstable
   first-order root at +0.5. */
static void test_modes_closed_form(void **state) {
  (void)state;
  char path[TMP_PATH_MAX];
  tmp_path(path, "osc.xml");
  rt_write_file(
      path,
      "<diagram name=\"oscillator\">\n"
      "  <block type=\"Constant\" name=\"u\"><param name=\"value\">0</param></block>\n"
      "  <block type=\"StateSpace\" name=\"ss\">\n"
      "    <param name=\"A\">0 1 0; -4 -0.4 0; 0 0 0.5</param>\n"
      "    <param name=\"B\">0; 1; 1</param>\n"
      "    <param name=\"C\">1 0 0</param>\n"
      "  </block>\n"
      "  <connect from=\"u.y\" to=\"ss.u\"/>\n"
      "</diagram>\n");
  fdc_model *m = rt_load(path, NULL);
  int states[3] = {0, 1, 2};
  fdc_input_list in = {0};
  assert_int_equal(fdc_top_inputs(m, &in), 0);
  fdc_linear lin;
  char err[600];
  assert_int_equal(fdc_linearise(m, states, 3, &in, NULL, 0, fdc_lin_default_step(), &lin,
                                 err, sizeof err),
                   0);
  fdc_mode *md = NULL;
  int n = fdc_lin_modes(&lin, NULL, 0.0, &md, err, sizeof err);
  assert_int_equal(n, 2); /* the pair once, the real root */
  /* Sorted by natural frequency: the real root 0.5, then the pair. */
  assert_near(md[0].re, 0.5, 1e-8);
  assert_near(md[0].im, 0.0, 0.0);
  assert_near(md[0].wn, 0.5, 1e-8);
  assert_near(md[0].zeta, -1.0, 1e-8);
  assert_near(md[0].t_half, -1.3862943611198906, 1e-7); /* -(ln 2 / 0.5): doubles */
  assert_near(md[1].re, -0.2, 1e-8);
  assert_near(md[1].im, 1.98997487421324, 1e-8); /* sqrt(4 - 0.2^2) */
  assert_near(md[1].wn, 2.0, 1e-8);
  assert_near(md[1].zeta, 0.1, 1e-8);
  assert_near(md[1].period, 3.1574194169982763, 1e-7); /* 2 pi / sqrt(3.96) */
  assert_near(md[1].t_half, 3.465735902799726, 1e-7);  /* ln 2 / 0.2 */
  assert_string_equal(md[0].name, "");
  free(md);
  fdc_linear_free(&lin);
  fdc_input_list_free(&in);
  fdc_model_free(m);
}

static const fdc_mode *named(const fdc_mode *md, int n, const char *name) {
  const fdc_mode *hit = NULL;
  for (int k = 0; k < n; k++)
    if (strcmp(md[k].name, name) == 0) {
      if (hit) fail_msg("two modes named %s", name);
      hit = &md[k];
    }
  if (!hit) fail_msg("no mode named %s", name);
  return hit;
}

/* The Beaver at FDC 1.4's published trim (35 m/s, 609.6 m). */
static void test_beaver_modes(void **state) {
  (void)state;
  fdc_model *m = rt_load(FDC_SOURCE_DIR "/diagrams/beaver.xml", NULL);
  fdc_trim_spec spec;
  fdc_trim_spec_init(&spec);
  spec.V = 35, spec.has_V = 1;
  spec.H = 609.6, spec.has_H = 1;
  char *free_names[] = {"de", "da", "dr", "pz"};
  spec.free_names = free_names;
  spec.nfree = 4;
  fdc_trim_result res;
  assert_int_equal(fdc_trim(m, &spec, &res), FDC_OK);
  fdc_trim_result_free(&res);
  fdc_flight fl;
  char err[600];
  assert_int_equal(fdc_flight_find(m, NULL, &fl, err, sizeof err), 0);
  assert_int_equal(fl.found, 1);
  fdc_input_list in = {0};
  assert_int_equal(fdc_resolve_inputs(m, "uaero.y", &in, err, sizeof err), 0);
  assert_int_equal(in.n, 4);

  /* Longitudinal: V alpha q theta. */
  int lng[4] = {fl.idx[FDC_FL_V], fl.idx[FDC_FL_ALPHA], fl.idx[FDC_FL_Q],
                fl.idx[FDC_FL_THETA]};
  fdc_lin_output *gam = NULL;
  int ngam = 0;
  assert_int_equal(
      fdc_lin_resolve_output(m, &fl, "beaver.yfp.gamma", &gam, &ngam, err, sizeof err),
      0);
  fdc_linear lin;
  assert_int_equal(fdc_linearise(m, lng, 4, &in, gam, ngam, fdc_lin_default_step(), &lin,
                                 err, sizeof err),
                   0);
  /* gamma = asin(Hdot / V) with, at phi = 0, Hdot = V cos(beta) sin(theta - alpha):
     at theta = alpha, dgamma/dtheta = cos(beta) = -dgamma/dalpha, and V and q
     do not enter. */
  double cb = cos(m->x0[fl.idx[FDC_FL_BETA]]);
  assert_near(lin.C[0], 0.0, 1e-8);
  assert_near(lin.C[1], -cb, 1e-8);
  assert_near(lin.C[2], 0.0, 1e-8);
  assert_near(lin.C[3], cb, 1e-8);
  free(gam);
  /* A steady state: every rate vanishes at the point. */
  for (int i = 0; i < 4; i++)
    assert_near(lin.f0[i], 0.0, 1e-10);
  /* Kinematics: d(theta)/dt = q exactly (phi = 0). */
  assert_near(lin.A[3 * 4 + 2], 1.0, 1e-8);
  assert_near(lin.A[3 * 4 + 0], 0.0, 1e-8);
  /* Only gravity depends on theta: with phi = 0, Vdot's gravity part is
     g cos(beta) (-sin(theta) cos(alpha) + cos(theta) sin(alpha)), so
     dVdot/dtheta = -g cos(beta) cos(theta - alpha) = -g cos(beta) in level
     flight, g at 609.6 m being 9.80665 (6371020 / (6371020 + 609.6))^2. */
  double g = 9.80665 * pow(6371020.0 / (6371020.0 + 609.6), 2);
  assert_near(lin.A[0 * 4 + 3], -g * cos(m->x0[fl.idx[FDC_FL_BETA]]), 1e-7);
  fdc_mode *md = NULL;
  int n = fdc_lin_modes(&lin, &fl, 35.0, &md, err, sizeof err);
  assert_int_equal(n, 2);
  const fdc_mode *sp = named(md, n, "short period"), *ph = named(md, n, "phugoid");
  assert_true(sp->im > 0 && ph->im > 0);
  assert_true(sp->zeta > 0.4 && sp->zeta < 1.0); /* well damped */
  assert_true(ph->zeta > 0.0 && ph->zeta < 0.2); /* lightly damped, stable */
  assert_true(sp->wn > 5 * ph->wn);
  /* The phugoid's period is close to Lanchester's pi sqrt(2) V / g. */
  double lanchester = 3.14159265358979 * sqrt(2.0) * 35.0 / 9.80665;
  assert_true(fabs(ph->period - lanchester) < 0.25 * lanchester);
  free(md);
  fdc_linear_free(&lin);

  /* Lateral: beta p r phi. */
  fdc_input_list_free(&in);
  assert_int_equal(fdc_resolve_inputs(m, "da", &in, err, sizeof err), 0);
  assert_int_equal(fdc_resolve_inputs(m, "dr", &in, err, sizeof err), 0);
  int lat[4] = {fl.idx[FDC_FL_BETA], fl.idx[FDC_FL_P], fl.idx[FDC_FL_R],
                fl.idx[FDC_FL_PHI]};
  assert_int_equal(fdc_linearise(m, lat, 4, &in, NULL, 0, fdc_lin_default_step(), &lin,
                                 err, sizeof err),
                   0);
  n = fdc_lin_modes(&lin, &fl, 35.0, &md, err, sizeof err);
  assert_int_equal(n, 3);
  const fdc_mode *dr = named(md, n, "Dutch roll"), *roll = named(md, n, "roll"),
                 *spiral = named(md, n, "spiral");
  assert_true(dr->im > 0 && dr->zeta > 0);
  assert_true(roll->im == 0 && roll->re < -1.0);          /* fast subsidence */
  assert_true(spiral->im == 0 && fabs(spiral->re) < 0.1); /* slow */
  free(md);
  fdc_linear_free(&lin);

  /* All twelve states: the three neutral roots (heading and position), and
     the named ones again. */
  int all[12];
  for (int i = 0; i < 12; i++)
    all[i] = i;
  assert_int_equal(fdc_linearise(m, all, 12, &in, NULL, 0, fdc_lin_default_step(), &lin,
                                 err, sizeof err),
                   0);
  n = fdc_lin_modes(&lin, &fl, 35.0, &md, err, sizeof err);
  int neutral = 0;
  for (int k = 0; k < n; k++)
    neutral += strcmp(md[k].name, "neutral") == 0;
  assert_int_equal(neutral, 3);
  named(md, n, "short period");
  named(md, n, "phugoid");
  named(md, n, "Dutch roll");
  named(md, n, "roll");
  named(md, n, "spiral");
  free(md);
  fdc_linear_free(&lin);
  fdc_input_list_free(&in);
  fdc_model_free(m);
}

/* The command end to end: trim, then lin --long from the file. */
static void test_beaver_command(void **state) {
  (void)state;
  char cmd[4096], op[TMP_PATH_MAX], out[TMP_PATH_MAX], prefix[TMP_PATH_MAX];
  char c_txt[TMP_PATH_MAX], err[TMP_PATH_MAX];
  tmp_path(op, "op.xml");
  tmp_path(out, "lin.out");
  tmp_path(prefix, "bv");
  tmp_path(c_txt, "bv_C.txt");
  tmp_path(err, "err.out");
  snprintf(
      cmd, sizeof cmd,
      "cd %s && %s trim diagrams/beaver.xml --V 35 --H 609.6 --free de,da,dr,pz -o %s "
      ">/dev/null && %s lin diagrams/beaver.xml --init %s --long --inputs de,pz > %s",
      FDC_SOURCE_DIR, FDCRUN, op, FDCRUN, op, out);
  assert_int_equal(system(cmd), 0);
  char *text = rt_read_file(out);
  assert_non_null(text);
  assert_non_null(strstr(text, "short period"));
  assert_non_null(strstr(text, "phugoid"));
  assert_non_null(strstr(text, "inputs: uaero.y.de uprop.y.pz"));
  assert_null(strstr(text, "not a steady state"));
  free(text);
  /* The logged signals as outputs (--log replaces the diagram's log). */
  snprintf(
      cmd, sizeof cmd,
      "cd %s && %s lin diagrams/beaver.xml --init %s --long --inputs de --outputs log "
      "--log beaver.yfp.gamma --txt %s > /dev/null",
      FDC_SOURCE_DIR, FDCRUN, op, prefix);
  assert_int_equal(system(cmd), 0);
  double c[8];
  assert_int_equal(read_txt(c_txt, c, 8), 4);
  assert_true(c[1] < -0.99 &&
              c[3] > 0.99); /* dgamma/dalpha, dgamma/dtheta: -+cos(beta) */
  int named_row = 0;
  FILE *f = fopen(c_txt, "r");
  assert_non_null(f);
  char line[512];
  while (fgets(line, sizeof line, f))
    named_row |= strcmp(line, "# rows: beaver.yfp.gamma\n") == 0;
  fclose(f);
  assert_true(named_row);
  /* A bad state name is a usage error that says which. */
  snprintf(cmd, sizeof cmd,
           "cd %s && %s lin diagrams/beaver.xml --subset V,gamma > /dev/null 2> %s",
           FDC_SOURCE_DIR, FDCRUN, err);
  int rc = system(cmd);
  assert_true(WIFEXITED(rc) && WEXITSTATUS(rc) == FDC_ERR_USAGE);
  text = rt_read_file(err);
  assert_non_null(text);
  assert_non_null(strstr(text, "gamma"));
  free(text);
}

/*
 * Mode names from a hand-made A (states V alpha q theta H beta p r phi psi
 * xe ye and an engine state; V0 = 100), each motion a block with roots in
 * closed form, coupled only through the height: H' = V0 (theta - alpha)
 * and a density term V' = -1e-5 H, which gives a slow real root of its own
 * (about -3e-5 1/s: the height mode) and moves the others by less than
 * 1e-3. Conventional aircraft: short period (alpha, q) with
 * (s + 1)^2 = -4, s = -1 +- 2i; phugoid (V, theta) with s^2 + 0.02 s +
 * 0.032 = 0, s = -0.01 +- 0.1786i; Dutch roll (beta, r) -0.5 +- 2i; roll
 * p' = -3 p; spiral phi' = p - 0.01 phi; psi, xe, ye integrals (three
 * zero roots); the engine e' = -e. Statically unstable: the short period
 * (alpha' = -alpha + q, q' = 3 alpha - q) splits into -1 +- sqrt(3) =
 * 0.7321 and -2.7321, and the phugoid (V' = 0.05 V - 32 theta, theta' =
 * -1e-4 V) into the real roots of s^2 - 0.05 s - 0.0032 = 0, 0.0869 and
 * -0.0368, moving speed far more than alpha. None of the unstable roots
 * is the height's.
 */
enum { M_V, M_AL, M_Q, M_TH, M_H, M_B, M_P, M_R, M_PH, M_PS, M_XE, M_YE, M_E, M_N };

static void hand_made_modes(int unstable, fdc_mode **modes, int *count) {
  static double A[M_N * M_N];
  memset(A, 0, sizeof A);
#define AT(i, j) A[(i)*M_N + (j)]
  if (unstable) {
    AT(M_V, M_V) = 0.05, AT(M_V, M_TH) = -32, AT(M_TH, M_V) = -1e-4;
    AT(M_AL, M_AL) = -1, AT(M_AL, M_Q) = 1, AT(M_Q, M_AL) = 3, AT(M_Q, M_Q) = -1;
  } else {
    AT(M_V, M_V) = -0.02, AT(M_V, M_TH) = -32, AT(M_TH, M_V) = 1e-3;
    AT(M_AL, M_AL) = -1, AT(M_AL, M_Q) = 1, AT(M_Q, M_AL) = -4, AT(M_Q, M_Q) = -1;
  }
  AT(M_V, M_H) = -1e-5, AT(M_H, M_TH) = 100, AT(M_H, M_AL) = -100;
  AT(M_B, M_B) = -0.5, AT(M_B, M_R) = -1, AT(M_R, M_B) = 4, AT(M_R, M_R) = -0.5;
  AT(M_P, M_P) = -3, AT(M_PH, M_P) = 1, AT(M_PH, M_PH) = -0.01;
  AT(M_PS, M_R) = 1, AT(M_YE, M_PS) = 100, AT(M_XE, M_V) = 1, AT(M_E, M_E) = -1;
#undef AT
  static const int role[M_N] = {
      FDC_FL_V, FDC_FL_ALPHA, FDC_FL_Q,   FDC_FL_THETA, FDC_FL_H,  FDC_FL_BETA, FDC_FL_P,
      FDC_FL_R, FDC_FL_PHI,   FDC_FL_PSI, FDC_FL_XE,    FDC_FL_YE, -1};
  static char *names[M_N] = {"V", "alpha", "q",   "theta", "H",  "beta",  "p",
                             "r", "phi",   "psi", "xe",    "ye", "engine"};
  int xstate[M_N];
  fdc_flight fl = {.found = 1};
  for (int k = 0; k < FDC_FL_COUNT; k++)
    fl.idx[k] = -1;
  for (int i = 0; i < M_N; i++) {
    xstate[i] = i;
    if (role[i] >= 0) fl.idx[role[i]] = i;
  }
  fdc_linear lin = {.nx = M_N, .A = A, .xname = names, .xstate = xstate};
  char err[200];
  *count = fdc_lin_modes(&lin, &fl, 100, modes, err, sizeof err);
  if (*count < 0) fail_msg("%s", err);
}

/* The name of the root at re + i im (within 1e-3), failing if none. */
static const char *name_at(const fdc_mode *md, int n, double re, double im) {
  for (int k = 0; k < n; k++)
    if (fabs(md[k].re - re) < 1e-3 && fabs(md[k].im - im) < 1e-3) return md[k].name;
  fail_msg("no root at %g + %gi", re, im);
  return "";
}

static int count_named(const fdc_mode *md, int n, const char *name) {
  int c = 0;
  for (int k = 0; k < n; k++)
    c += strcmp(md[k].name, name) == 0;
  return c;
}

static void test_mode_names_any_aircraft(void **state) {
  (void)state;
  fdc_mode *md;
  int n;
  hand_made_modes(0, &md, &n);
  assert_string_equal(name_at(md, n, -1, 2), "short period");
  assert_string_equal(name_at(md, n, -0.01, 0.1786), "phugoid");
  assert_string_equal(name_at(md, n, -0.5, 2), "Dutch roll");
  assert_string_equal(name_at(md, n, -3, 0), "roll");
  assert_string_equal(name_at(md, n, -0.01, 0), "spiral");
  assert_string_equal(name_at(md, n, -1, 0), "engine");
  assert_int_equal(count_named(md, n, "neutral"), 3);
  assert_int_equal(count_named(md, n, "height"), 1);
  for (int k = 0; k < n; k++)
    if (strcmp(md[k].name, "height") == 0) assert_true(md[k].re < 0 && md[k].re > -1e-4);
  free(md);

  hand_made_modes(1, &md, &n);
  assert_string_equal(name_at(md, n, 0.7321, 0), "short period (real)");
  assert_string_equal(name_at(md, n, -2.7321, 0), "short period (real)");
  assert_string_equal(name_at(md, n, 0.0869, 0), "phugoid (real)");
  assert_string_equal(name_at(md, n, -0.0368, 0), "phugoid (real)");
  assert_string_equal(name_at(md, n, -0.5, 2), "Dutch roll");
  assert_string_equal(name_at(md, n, -3, 0), "roll");
  assert_string_equal(name_at(md, n, -0.01, 0), "spiral");
  assert_int_equal(count_named(md, n, "height"), 1);
  for (int k = 0; k < n; k++)
    if (strcmp(md[k].name, "height") == 0) assert_true(fabs(md[k].re) < 1e-4);
  free(md);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_state_space_matrices),
      cmocka_unit_test(test_nonlinear_jacobian_closed_form),
      cmocka_unit_test(test_state_space_command),
      cmocka_unit_test(test_output_names),
      cmocka_unit_test(test_modes_closed_form),
      cmocka_unit_test(test_beaver_modes),
      cmocka_unit_test(test_beaver_command),
      cmocka_unit_test(test_mode_names_any_aircraft),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
