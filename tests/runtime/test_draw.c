/*
 * fdcrun draw: the picture of the Beaver has one box per block at the
 * depth drawn, one arrow per <connect> of every level opened and one frame
 * per subsystem opened. The expected counts are taken from the library
 * files themselves with XPath (the <block> and <connect> elements of each
 * subsystem definition), and the flattened model's block count for the
 * full depth: the picture is read back from its SVG.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "results_support.h"

#include "fdc/status.h"

static const char *const BLOCK = "//s:g[contains(concat(' ', @class, ' '), ' block ')]";
static const char *const EDGE =
    "//s:g[contains(concat(' ', @class, ' '), ' connection ')]";
static const char *const FRAME =
    "//s:g[contains(concat(' ', @class, ' '), ' subsystem ')]";

/* Counts nodes an XPath expression selects in an XML file. */
static int count_in(const char *file, const char *expr) {
  xmlDoc *doc = xmlReadFile(file, NULL, XML_PARSE_NONET);
  assert_non_null(doc);
  int n = rs_xpath_count(doc, expr);
  xmlFreeDoc(doc);
  return n;
}

/* The Level 2 groups of the Beaver: the subsystem blocks in Level 1. */
static const char *const level2[] = {"AtmosphereAirdata", "AerodynamicsBeaver",
                                     "EngineBeaver",      "EquationsOfMotionBeaver",
                                     "AdditionalOutputs", NULL};

static void draw_beaver(const char *dir, const char *opts, int *blocks, int *edges,
                        int *frames) {
  char args[1024], path[160];
  snprintf(path, sizeof path, "%s/d.svg", dir);
  snprintf(args, sizeof args, "draw diagrams/beaver.xml -o %s %s", path, opts);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  xmlDoc *doc = rs_read_svg(path);
  *blocks = rs_xpath_count(doc, BLOCK);
  *edges = rs_xpath_count(doc, EDGE);
  *frames = rs_xpath_count(doc, FRAME);
  xmlFreeDoc(doc);
}

static void beaver_at_each_depth(void **state) {
  (void)state;
  char dir[64];
  rt_tmpdir("draw", dir, sizeof dir);
  const char *top = "diagrams/beaver.xml", *l1 = "lib/beaver.xml",
             *l2 = "lib/beaver_level2.xml";
  int top_blocks = count_in(top, "/diagram/block");
  int top_edges = count_in(top, "/diagram/connect");
  int l1_blocks = count_in(l1, "//subsystem[@type='Beaver']/block");
  int l1_edges = count_in(l1, "//subsystem[@type='Beaver']/connect");
  /* The diagram as FDC users know it: the inputs and the Beaver; inside,
     Hlpfcn, FMsort, Gravity, Fwind and the five Level 2 groups. */
  assert_int_equal(top_blocks, 4);
  assert_int_equal(l1_blocks, 9);
  int blocks, edges, frames;
  draw_beaver(dir, "--depth 0", &blocks, &edges, &frames);
  assert_int_equal(blocks, top_blocks);
  assert_int_equal(edges, top_edges);
  assert_int_equal(frames, 0);
  /* Level 1 opened: its blocks instead of the Beaver's box. */
  draw_beaver(dir, "--depth 1", &blocks, &edges, &frames);
  assert_int_equal(blocks, top_blocks - 1 + l1_blocks);
  assert_int_equal(edges, top_edges + l1_edges);
  assert_int_equal(frames, 1);
  /* Level 2 opened too: each group's blocks instead of its box. */
  int l2_blocks = 0, l2_edges = 0;
  for (int i = 0; level2[i]; i++) {
    char expr[200];
    snprintf(expr, sizeof expr, "//subsystem[@type='%s']/block", level2[i]);
    l2_blocks += count_in(l2, expr);
    snprintf(expr, sizeof expr, "//subsystem[@type='%s']/connect", level2[i]);
    l2_edges += count_in(l2, expr);
  }
  draw_beaver(dir, "--depth 2", &blocks, &edges, &frames);
  assert_int_equal(blocks, top_blocks - 1 + l1_blocks - 5 + l2_blocks);
  assert_int_equal(edges, top_edges + l1_edges + l2_edges);
  assert_int_equal(frames, 1 + 5);
  /* Every level: one box per block of the flattened model. */
  fdc_model *m = rt_load(top, NULL);
  draw_beaver(dir, "", &blocks, &edges, &frames);
  assert_int_equal(blocks, m->nblocks);
  assert_true(frames >= 6);
  fdc_model_free(m);
  rt_rm_rf(dir);
}

static void focus_on_one_subsystem(void **state) {
  (void)state;
  char dir[64];
  rt_tmpdir("draw", dir, sizeof dir);
  int blocks, edges, frames;
  draw_beaver(dir, "--focus beaver.aero", &blocks, &edges, &frames);
  const char *l2 = "lib/beaver_level2.xml";
  assert_int_equal(blocks, count_in(l2, "//subsystem[@type='AerodynamicsBeaver']/block"));
  assert_int_equal(edges,
                   count_in(l2, "//subsystem[@type='AerodynamicsBeaver']/connect"));
  assert_int_equal(frames, 0);
  rt_rm_rf(dir);
}

static void formats_and_bad_input(void **state) {
  (void)state;
  char dir[64], args[1024], path[160];
  rt_tmpdir("draw", dir, sizeof dir);
  snprintf(args, sizeof args, "draw diagrams/beaver.xml --depth 1 -o %s/d.png", dir);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  snprintf(path, sizeof path, "%s/d.png", dir);
  rs_image im = rs_read_png(path);
  assert_true(im.w > 500 && im.h > 200);
  free(im.rgb);
  snprintf(args, sizeof args, "draw diagrams/beaver.xml --depth 1 -o %s/d.pdf", dir);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  snprintf(path, sizeof path, "%s/d.pdf", dir);
  assert_int_equal(rs_pdf_pages(path), 1);
  remove(path);
  snprintf(path, sizeof path, "%s/d.png", dir);
  remove(path);
  struct {
    const char *args;
    int code;
    const char *want;
  } bad[] = {
      {"draw diagrams/beaver.xml -o %s/d.bmp", FDC_ERR_USAGE, "cannot tell the format"},
      {"draw diagrams/beaver.xml -o %s/none/d.svg", FDC_ERR_IO, "cannot write"},
      {"draw diagrams/beaver.xml -o %s/d.svg --focus beaver.nothing", FDC_ERR_USAGE,
       "--focus beaver.nothing: no such subsystem"},
      {"draw diagrams/beaver.xml -o %s/d.svg --depth -1", FDC_ERR_USAGE,
       "--depth must be a whole number"},
      {"draw tests/bad/connect_unknown_block.xml -o %s/d.svg", FDC_ERR_DIAGRAM, "error:"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    snprintf(args, sizeof args, bad[i].args, dir);
    r = rt_fdcrun(dir, args);
    if (r.status != bad[i].code || !strstr(r.err, bad[i].want))
      fail_msg("%s: exit %d, '%s'", args, r.status, r.err);
    rt_run_free(&r);
    assert_int_equal(rs_dir_entries(dir), 0);
  }
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(beaver_at_each_depth),
      cmocka_unit_test(focus_on_one_subsystem),
      cmocka_unit_test(formats_and_bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
