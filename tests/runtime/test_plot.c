/*
 * Plots: the standard panels, chosen signals, several runs and the
 * s-plane, looked at as pictures. Data with known values are plotted to
 * PNG and the decoded picture must have a curve's colour exactly where
 * each value belongs inside each panel's axes (from the axes' window the
 * plot reports); every format must be a valid file (PNG decoded, SVG
 * parsed, PDF header, pages and end marker); bad input must fail clearly
 * and leave no file behind.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "results_support.h"

#include "fdc/status.h"
#include "lin.h"
#include "plot.h"

static const double DEG = 57.29577951308232; /* 180 / pi */

/* Every standard series as a + b t (SI units, angles in rad). */
typedef struct ramp {
  const char *column;
  double a, b;
  int angle; /* plotted in degrees */
} ramp;

static const ramp ramps[] = {
    {"ac.x.V", 30, 0.5, 0},          {"ac.x.alpha", 0.1, 0.01, 1},
    {"ac.x.beta", -0.05, -0.005, 1}, {"ac.x.p", 0.05, -0.01, 1},
    {"ac.x.q", 0, 0.01, 1},          {"ac.x.r", -0.03, 0, 1},
    {"ac.x.psi", 0, 0.03, 1},        {"ac.x.theta", 0.2, -0.01, 1},
    {"ac.x.phi", -0.2, 0.02, 1},     {"ac.x.xe", 0, 100, 0},
    {"ac.x.ye", 0, 30, 0},           {"ac.x.H", 600, 2, 0},
    {"u.y.de", -0.1, 0.001, 1},      {"u.y.da", 0.01, 0, 1},
    {"u.y.dr", -0.05, 0, 1},         {"u.y.df", 0, 0.004, 1},
    {"e.y.n", 1800, 10, 0},          {"e.y.pz", 20, 0.1, 0},
    {"acc.Ax", 0.1, 0, 0},           {"acc.Ay", 0, 0.02, 0},
    {"acc.Az", -1, 0.01, 0},
};
enum { NRAMPS = sizeof ramps / sizeof ramps[0] };

static double ramp_at(const ramp *r, double t, double shift) {
  return (r->a + shift + r->b * t) * (r->angle ? DEG : 1.0);
}

/* A run of 10 s at 0.1 s, every series shifted by shift. */
static void make_run(fdc_table *t, const char *label, double shift) {
  char *names[NRAMPS + 1];
  names[0] = "time";
  for (int i = 0; i < NRAMPS; i++)
    names[i + 1] = (char *)ramps[i].column;
  assert_int_equal(fdc_table_init(t, label, NRAMPS + 1, names), 0);
  for (int k = 0; k <= 100; k++) {
    double row[NRAMPS + 1], tt = 0.1 * k;
    row[0] = tt;
    for (int i = 0; i < NRAMPS; i++)
      row[i + 1] = ramps[i].a + shift + ramps[i].b * tt;
    assert_int_equal(fdc_table_add_row(t, row), 0);
  }
}

/* Pixel of data point (x, y) in panel b of a w x h picture. */
static void to_pixel(const fdc_plot_box *b, int w, int h, double x, double y, double *px,
                     double *py) {
  double fx = b->vx0 + (x - b->wx0) / (b->wx1 - b->wx0) * (b->vx1 - b->vx0);
  double fy = b->vy0 + (y - b->wy0) / (b->wy1 - b->wy0) * (b->vy1 - b->vy0);
  *px = fx * w;
  *py = (1.0 - fy) * h;
}

/* The columns each standard panel plots, in the order the panels come. */
static const char *const panel_columns[][4] = {
    {"ac.x.V"},
    {"ac.x.alpha", "ac.x.beta"},
    {"ac.x.p", "ac.x.q", "ac.x.r"},
    {"ac.x.psi", "ac.x.theta", "ac.x.phi"},
    {"ac.x.H"},
    {"ac.x.xe"}, /* against ye */
    {"u.y.de", "u.y.da", "u.y.dr", "u.y.df"},
    {"e.y.n"},
    {"e.y.pz"},
    {"acc.Ax", "acc.Ay", "acc.Az"},
};
enum { NPANELS = sizeof panel_columns / sizeof panel_columns[0] };

static const ramp *find_ramp(const char *column) {
  for (int i = 0; i < NRAMPS; i++)
    if (strcmp(ramps[i].column, column) == 0) return &ramps[i];
  fail_msg("no ramp %s", column);
  return NULL;
}

/* Every series of every panel is drawn where its values are: at each of
   21 times in 1 .. 9 s, or at least at half of them for a dashed line
   (a later run's), whose gaps may fall on a time looked at. */
static void check_panels(const rs_image *im, const fdc_plot_box *boxes, double shift,
                         int dashed) {
  for (int p = 0; p < NPANELS; p++) {
    const fdc_plot_box *b = &boxes[p];
    for (int s = 0; s < 4 && panel_columns[p][s]; s++) {
      const ramp *r = find_ramp(panel_columns[p][s]);
      int hits = 0;
      for (int k = 0; k <= 20; k++) {
        double t = 1 + 0.4 * k, x = t, y = ramp_at(r, t, shift), px, py;
        if (p == 5) x = ramp_at(find_ramp("ac.x.ye"), t, shift);
        to_pixel(b, im->w, im->h, x, y, &px, &py);
        hits += rs_coloured_near(im, px, py, 2);
      }
      if (hits < (dashed ? 10 : 21))
        fail_msg("panel %d: %s (shift %g) drawn at %d of 21 times", p,
                 panel_columns[p][s], shift, hits);
    }
    /* The curves lie inside the axes: none is drawn in the margin left of
       the axes (tick labels and the axis title are black). */
    int x0 = (int)(b->vx0 * im->w), y0 = (int)((1 - b->vy1) * im->h);
    int y1 = (int)((1 - b->vy0) * im->h);
    assert_int_equal(rs_count_coloured(im, x0 - 40, y0, x0 - 3, y1), 0);
  }
}

static void standard_panels_drawn_where_the_data_are(void **state) {
  (void)state;
  char dir[64], png[128], err[600];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(png, sizeof png, "%s/std.png", dir);
  fdc_table run;
  make_run(&run, "ramps", 0);
  fdc_plot_box boxes[16];
  fdc_plot_opts o;
  memset(&o, 0, sizeof o);
  o.title = "ramps";
  o.boxes = boxes;
  o.max_boxes = 16;
  assert_int_equal(fdc_plot_runs(&run, 1, &o, png, err, sizeof err), 0);
  assert_int_equal(o.nboxes, NPANELS);
  rs_image im = rs_read_png(png);
  check_panels(&im, boxes, 0, 0);
  /* Angles in degrees: alpha's axis spans its values in degrees. */
  assert_true(boxes[1].wy1 > 0.15 * DEG && boxes[1].wy1 < 0.15 * DEG + 5);
  free(im.rgb);
  fdc_table_free(&run);
  rt_rm_rf(dir);
}

static void two_runs_overlaid(void **state) {
  (void)state;
  char dir[64], png[128], err[600];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(png, sizeof png, "%s/two.png", dir);
  fdc_table runs[2];
  make_run(&runs[0], "before.csv", 0);
  make_run(&runs[1], "after.csv", 0.02);
  fdc_plot_box boxes[16];
  fdc_plot_opts o;
  memset(&o, 0, sizeof o);
  o.boxes = boxes;
  o.max_boxes = 16;
  assert_int_equal(fdc_plot_runs(runs, 2, &o, png, err, sizeof err), 0);
  rs_image im = rs_read_png(png);
  if (getenv("FDC_TEST_KEEP")) rename(png, getenv("FDC_TEST_KEEP"));
  check_panels(&im, boxes, 0, 0);
  check_panels(&im, boxes, 0.02, 1);
  free(im.rgb);
  fdc_table_free(&runs[0]);
  fdc_table_free(&runs[1]);
  rt_rm_rf(dir);
}

static void chosen_signals_and_time_range(void **state) {
  (void)state;
  char dir[64], png[128], err[600];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(png, sizeof png, "%s/sig.png", dir);
  fdc_table run;
  make_run(&run, "ramps", 0);
  char *signals[] = {"ac.x.H", "acc"};
  fdc_plot_box boxes[8];
  fdc_plot_opts o;
  memset(&o, 0, sizeof o);
  o.signals = signals;
  o.nsignals = 2;
  o.from = 2, o.to = 6, o.has_from = o.has_to = 1;
  o.boxes = boxes;
  o.max_boxes = 8;
  o.radians = 1;
  assert_int_equal(fdc_plot_runs(&run, 1, &o, png, err, sizeof err), 0);
  /* One panel per signal; "acc" is a signal whose elements are Ax Ay Az. */
  assert_int_equal(o.nboxes, 2);
  assert_near(boxes[0].wx0, 2.0, 0);
  assert_near(boxes[0].wx1, 6.0, 0);
  rs_image im = rs_read_png(png);
  double px, py;
  to_pixel(&boxes[0], im.w, im.h, 4.0, 600 + 2 * 4.0, &px, &py);
  assert_true(rs_coloured_near(&im, px, py, 3));
  to_pixel(&boxes[1], im.w, im.h, 4.0, -1 + 0.01 * 4.0, &px, &py);
  assert_true(rs_coloured_near(&im, px, py, 3));
  free(im.rgb);
  /* --overlay: one panel for both. */
  o.overlay = 1;
  assert_int_equal(fdc_plot_runs(&run, 1, &o, png, err, sizeof err), 0);
  assert_int_equal(o.nboxes, 1);
  fdc_table_free(&run);
  rt_rm_rf(dir);
}

static void poles_drawn_where_they_are(void **state) {
  (void)state;
  char dir[64], png[128], err[600];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(png, sizeof png, "%s/poles.png", dir);
  fdc_mode md[3];
  memset(md, 0, sizeof md);
  md[0].re = -2, md[0].im = 3, md[0].wn = sqrt(13), md[0].zeta = 2 / sqrt(13);
  snprintf(md[0].name, sizeof md[0].name, "short period");
  md[1].re = -0.02, md[1].im = 0.3, md[1].wn = hypot(0.02, 0.3),
  md[1].zeta = 0.02 / md[1].wn;
  snprintf(md[1].name, sizeof md[1].name, "phugoid");
  md[2].re = -4, md[2].wn = 4, md[2].zeta = 1;
  snprintf(md[2].name, sizeof md[2].name, "roll");
  fdc_plot_box boxes[4];
  fdc_plot_opts o;
  memset(&o, 0, sizeof o);
  o.boxes = boxes;
  o.max_boxes = 4;
  assert_int_equal(fdc_plot_poles(md, 3, "poles", png, &o, err, sizeof err), 0);
  /* The phugoid is within 12% of the largest pole's magnitude: a second,
     enlarged panel. */
  assert_int_equal(o.nboxes, 2);
  rs_image im = rs_read_png(png);
  /* One scale on both axes: circles are round. */
  for (int p = 0; p < 2; p++) {
    double sx = (boxes[p].vx1 - boxes[p].vx0) * im.w / (boxes[p].wx1 - boxes[p].wx0);
    double sy = (boxes[p].vy1 - boxes[p].vy0) * im.h / (boxes[p].wy1 - boxes[p].wy0);
    assert_rel(sx, sy, 1e-9);
  }
  double pts[][3] = {
      {0, -2, 3}, {0, -2, -3}, {0, -4, 0}, {1, -0.02, 0.3}, {1, -0.02, -0.3}};
  for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
    double px, py;
    to_pixel(&boxes[(int)pts[k][0]], im.w, im.h, pts[k][1], pts[k][2], &px, &py);
    if (!rs_coloured_near(&im, px, py, 2))
      fail_msg("pole %g%+gi not marked at (%.0f, %.0f)", pts[k][1], pts[k][2], px, py);
  }
  free(im.rgb);
  rt_rm_rf(dir);
}

/* Runs `fdcrun ARGS --plot`/`-o` DIR/NAME.pdf, .svg and .png (plot takes -o,
   lin --plot) and checks each file; returns the PNG decoded. */
static rs_image every_format(const char *dir, const char *args, const char *name) {
  const char *ext[] = {"pdf", "svg", "png"};
  const char *opt = strncmp(args, "plot ", 5) == 0 ? "-o" : "--plot";
  char cmd[2048], path[160];
  for (int i = 0; i < 3; i++) {
    snprintf(cmd, sizeof cmd, "%s %s %s/%s.%s", args, opt, dir, name, ext[i]);
    rt_run_result r = rt_fdcrun(dir, cmd);
    if (r.status != 0) fail_msg("fdcrun %s: exit %d: %s", cmd, r.status, r.err);
    rt_run_free(&r);
  }
  snprintf(path, sizeof path, "%s/%s.pdf", dir, name);
  assert_int_equal(rs_pdf_pages(path), 1);
  snprintf(path, sizeof path, "%s/%s.svg", dir, name);
  xmlFreeDoc(rs_read_svg(path));
  snprintf(path, sizeof path, "%s/%s.png", dir, name);
  return rs_read_png(path);
}

/* fdcrun plot and --plot make a valid file of each format. */
static void every_format_valid(void **state) {
  (void)state;
  char dir[64], args[2048], path[160];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(
      args, sizeof args,
      "diagrams/examples/elevator_step.xml --stop 5 -o %s/run.csv --plot %s/after.svg",
      dir, dir);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  snprintf(path, sizeof path, "%s/after.svg", dir);
  xmlDoc *doc = rs_read_svg(path);
  /* Eight standard panels' curves, axes and text are paths. */
  assert_true(rs_xpath_count(doc, "//s:path") > 50);
  xmlFreeDoc(doc);
  /* Two runs overlaid: 8 panels on 2 columns, 4 rows of 250 px, 60 for the
     title and 30 for the runs' key. */
  snprintf(args, sizeof args, "plot %s/run.csv %s/run.csv", dir, dir);
  rs_image im = every_format(dir, args, "p");
  assert_int_equal(im.w, 1100);
  assert_int_equal(im.h, 60 + 4 * 250 + 30);
  assert_true(rs_count_coloured(&im, 0, 0, im.w - 1, im.h - 1) > 2000);
  free(im.rgb);
  /* The pole map of the Beaver's trim. */
  im = every_format(dir, "lin diagrams/beaver.xml", "poles");
  assert_true(rs_count_coloured(&im, 0, 0, im.w - 1, im.h - 1) > 500);
  free(im.rgb);
  rt_rm_rf(dir);
}

/* Runs fdcrun with args (%s: the scratch directory) that must fail with
   code and a message containing want, leaving only the files there were. */
static void fails_cleanly(const char *dir, const char *args, int code, const char *want) {
  int before = rs_dir_entries(dir);
  rt_run_result r = rt_fdcrun(dir, args);
  if (r.status != code || !strstr(r.err, want))
    fail_msg("fdcrun %s: exit %d, stderr '%s'; wanted %d and '%s'", args, r.status, r.err,
             code, want);
  rt_run_free(&r);
  assert_int_equal(rs_dir_entries(dir), before);
}

static void bad_input(void **state) {
  (void)state;
  char dir[64], args[2048], csv[128];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(csv, sizeof csv, "%s/notime.csv", dir);
  rt_write_file(csv, "a,b\n1,2\n");
  snprintf(args, sizeof args, "plot %s -o %s/x.png", csv, dir);
  fails_cleanly(dir, args, FDC_ERR_IO, "notime.csv:1: error: no 'time' column");
  snprintf(csv, sizeof csv, "%s/run.csv", dir);
  rt_write_file(csv, "time,ac.x.V\n0,35\n1,36\n");
  snprintf(args, sizeof args, "plot %s --signal ac.x.W -o %s/x.png", csv, dir);
  fails_cleanly(dir, args, FDC_ERR_USAGE, "no signal 'ac.x.W' (did you mean 'ac.x.V'?)");
  snprintf(args, sizeof args, "plot %s -o %s/x.jpg", csv, dir);
  fails_cleanly(dir, args, FDC_ERR_USAGE, "give a name ending in .pdf, .svg or .png");
  snprintf(args, sizeof args, "plot %s -o %s/no/such/dir/x.png", csv, dir);
  fails_cleanly(dir, args, FDC_ERR_IO, "cannot write");
  rt_write_file(csv, "time,ac.x.V\n0,35\n1,abc\n");
  snprintf(args, sizeof args, "plot %s -o %s/x.png", csv, dir);
  fails_cleanly(dir, args, FDC_ERR_IO, "run.csv:3: error: column 'ac.x.V': 'abc' is not");
  snprintf(args, sizeof args, "diagrams/beaver.xml --stop 1 --plot %s/x.bmp -o %s/r.csv",
           dir, dir);
  fails_cleanly(dir, args, FDC_ERR_USAGE, "give a name ending in .pdf, .svg or .png");
  snprintf(args, sizeof args, "lin diagrams/beaver.xml --plot %s/none/p.svg", dir);
  fails_cleanly(dir, args, FDC_ERR_IO, "cannot write");
  rt_rm_rf(dir);
}

/* The text of a PDF (poppler's pdftotext), or NULL when it is not installed. */
static char *pdf_text(const char *dir, const char *pdf) {
  char cmd[512], txt[200];
  snprintf(txt, sizeof txt, "%s/labels.txt", dir);
  snprintf(cmd, sizeof cmd, "pdftotext -q %s %s 2>/dev/null", pdf, txt);
  if (system(cmd) != 0) return NULL;
  FILE *f = fopen(txt, "r");
  if (!f) return NULL;
  static char buf[65536];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = '\0';
  fclose(f);
  remove(txt);
  return buf;
}

/* Axis labels in the model's units: the F-16 (lib/f16.xml: English units)
   in ft/s and ft, the Beaver in m/s and m, angles and rates in degrees (or
   radians with --rad); straight after a run and from a CSV with its
   diagram. Cairo's SVG draws text as glyph outlines, so the labels are
   read from the PDF's text. */
static void units_from_the_model(void **state) {
  (void)state;
  char dir[64], args[2048], pdf[160];
  rt_tmpdir("plot", dir, sizeof dir);
  snprintf(pdf, sizeof pdf, "%s/f16.pdf", dir);
  snprintf(args, sizeof args, "diagrams/f16.xml --stop 1 -o %s/f16.csv --plot %s", dir,
           pdf);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  const char *t = pdf_text(dir, pdf);
  if (!t) {
    printf("pdftotext not installed (Debian's poppler-utils): labels not checked\n");
    rt_rm_rf(dir);
    return;
  }
  const char *f16[] = {"V [ft/s]",       "H [ft]",        "xe (north) [ft]",
                       "ye (east) [ft]", "[deg]",         "[deg/s]",
                       "thtl [-]",       "POW [percent]", "[g]"};
  for (size_t i = 0; i < sizeof f16 / sizeof f16[0]; i++)
    if (!strstr(t, f16[i])) fail_msg("the F-16's panels lack '%s':\n%s", f16[i], t);
  assert_null(strstr(t, "m/s"));
  assert_null(strstr(t, "[m]"));
  /* The CSV alone carries no units; with its diagram it has the same. */
  snprintf(args, sizeof args, "plot %s/f16.csv --diagram diagrams/f16.xml --rad -o %s",
           dir, pdf);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  t = pdf_text(dir, pdf);
  assert_non_null(strstr(t, "V [ft/s]"));
  assert_non_null(strstr(t, "[rad/s]"));
  assert_null(strstr(t, "[deg/s]"));
  /* The diagram's name is the title. */
  assert_non_null(strstr(t, "Stevens"));
  snprintf(pdf, sizeof pdf, "%s/beaver.pdf", dir);
  snprintf(args, sizeof args,
           "diagrams/examples/elevator_step.xml --stop 1 -o %s/b.csv --plot %s", dir,
           pdf);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  t = pdf_text(dir, pdf);
  const char *beaver[] = {"V [m/s]", "H [m]", "xe (north) [m]", "[deg]", "[deg/s]"};
  for (size_t i = 0; i < sizeof beaver / sizeof beaver[0]; i++)
    if (!strstr(t, beaver[i]))
      fail_msg("the Beaver's panels lack '%s':\n%s", beaver[i], t);
  assert_null(strstr(t, "ft"));
  /* A diagram that cannot be read is an error, and no picture is left. */
  snprintf(args, sizeof args, "plot %s/b.csv --diagram %s/none.xml -o %s/x.pdf", dir, dir,
           dir);
  fails_cleanly(dir, args, FDC_ERR_IO, "none.xml");
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(standard_panels_drawn_where_the_data_are),
      cmocka_unit_test(two_runs_overlaid),
      cmocka_unit_test(chosen_signals_and_time_range),
      cmocka_unit_test(poles_drawn_where_they_are),
      cmocka_unit_test(every_format_valid),
      cmocka_unit_test(bad_input),
      cmocka_unit_test(units_from_the_model),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
