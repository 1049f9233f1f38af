/*
 * test_untrusted_numbers.c: bad numbers and absurd sizes in diagrams,
 * data and operating-point files (docs/untrusted-diagrams.md). Each must
 * end in a located message, never in an allocation of what the file asks
 * for, a crash, or a build that runs for minutes. The cases one fixed
 * file shows (NaN, inf, empty values, negative and 10^9 widths, absurd
 * experiment settings, subsystems that multiply to 4^40 instances) are
 * tests/bad/hostile_*.xml; here are the ones that need a generated file or
 * the command line.
 */
#include "hard_support.h"

#include "value.h"

static void test_huge_vectors(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("vectors", dir, sizeof dir);
  /* One number more than a parameter may hold (FDC_MAX_VALUE_COUNT). */
  hs_text t = {0};
  hs_put(&t,
         "<diagram>\n  <block type=\"Constant\" name=\"c\">\n    <param name=\"value\">");
  hs_repeat(&t, "0 ", FDC_MAX_VALUE_COUNT + 1L);
  hs_put(&t, "</param>\n  </block>\n</diagram>\n");
  hs_write(dir, "count.xml", t.s);
  hs_refused_at(dir, "count.xml", "count.xml", 3,
                "block 'c': parameter 'value': more than 1000000 numbers");
  /* Fewer numbers, but a port wider than any block may have. */
  t.n = 0;
  hs_put(&t,
         "<diagram>\n  <block type=\"Constant\" name=\"c\">\n    <param name=\"value\">");
  hs_repeat(&t, "1 ", 200000);
  hs_put(&t, "</param>\n  </block>\n</diagram>\n");
  hs_write(dir, "wide.xml", t.s);
  hs_refused_at(dir, "wide.xml", "wide.xml", 2,
                "block 'c' (Constant): output 'y' has width 200000; 1 to 100000 allowed");
  /* An 8 MB data entry used by 20 blocks would be 160 MB of text. */
  t.n = 0;
  hs_put(&t, "<parameters>\n  <param name=\"big\">");
  for (int i = 0; i < 900000; i++)
    hs_put(&t, i % 1000 == 999 ? "1.00001;" : "1.000001 ");
  hs_put(&t, "</param>\n</parameters>\n");
  hs_write(dir, "big.xml", t.s);
  t.n = 0;
  hs_put(&t, "<diagram>\n  <data href=\"big.xml\" as=\"d\"/>\n");
  for (int i = 0; i < 20; i++)
    hs_put(
        &t,
        "  <block type=\"Gain\" name=\"g%d\"><param name=\"K\" ref=\"d.big\"/></block>\n",
        i);
  hs_put(&t, "</diagram>\n");
  hs_write(dir, "reuse.xml", t.s);
  fdc_diag d;
  assert_null(hs_load(dir, "reuse.xml", NULL, 0, &d));
  /* 9 x 8.1 MB is the first total above 64 MiB: block g8, line 11. */
  assert_non_null(strstr(d.first,
                         "reuse.xml:11: error: the parameter values of all block "
                         "instances add up to more than 64 MiB of text"));
  /* 100000 values fanned out to 8^3 = 512 Gains: 512 x 10^5 + 10^5 =
     51.3 million signal values, above the 50 million a model holds. The
     refusal is located at the first block holding the most (the
     Constant, line 2, 10^5 values, as many as each Gain). */
  t.n = 0;
  hs_put(&t, "<diagram>\n");
  hs_constant(&t, "c", "1 ", 100000);
  hs_put(&t, "  <subsystem type=\"W1\"><inport name=\"u\"/>"
             "<block type=\"Gain\" name=\"g\"><param name=\"K\">2</param></block>"
             "<connect from=\"u\" to=\"g.u\"/></subsystem>\n");
  for (int level = 8; level <= 512; level *= 8) {
    hs_put(&t, "  <subsystem type=\"W%d\"><inport name=\"u\"/>", level);
    for (int k = 0; k < 8; k++)
      hs_put(&t, "<block type=\"W%d\" name=\"b%d\"/><connect from=\"u\" to=\"b%d.u\"/>",
             level / 8, k, k);
    hs_put(&t, "</subsystem>\n");
  }
  hs_put(&t, "  <block type=\"W512\" name=\"w\"/>\n  <connect from=\"c.y\" to=\"w.u\"/>\n"
             "</diagram>\n");
  hs_write(dir, "values.xml", t.s);
  hs_refused_at(
      dir, "values.xml", "values.xml", 2,
      "the diagram is too large: 51300000 signal values, more than the 50000000 "
      "fdcrun allows (block 'c' alone has 100000)");
  free(t.s);
  rt_rm_rf(dir);
}

/*
 * Large diagrams of the shapes that once took time quadratic in their
 * size (one lookup scan per name, one sweep per link of a chain): each
 * builds, or is refused, with the right result. How long they take is
 * measured by tests/bench/bench_build (ten times these sizes), not here;
 * ctest's timeout catches a build that no longer ends.
 */
static void test_large_diagrams_build(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("large", dir, sizeof dir);
  hs_text t = {0};
  fdc_diag d;
  fdc_model *m;

  /* 4000 pass-through subsystems in a row, each stage also read. */
  enum { NCHAIN = 4000 };
  hs_put(
      &t,
      "<diagram>\n<subsystem type=\"P\"><inport name=\"u\"/><outport name=\"y\"/>"
      "<connect from=\"u\" to=\"y\"/></subsystem>\n"
      "<block type=\"Constant\" name=\"c\"><param name=\"value\">1 2</param></block>\n");
  for (int i = 0; i < NCHAIN; i++)
    hs_put(&t,
           "<block type=\"P\" name=\"p%d\"/><block type=\"Gain\" name=\"g%d\">"
           "<param name=\"K\">2</param></block>\n",
           i, i);
  hs_put(&t, "<connect from=\"c.y\" to=\"p0.u\"/>\n");
  for (int i = 1; i < NCHAIN; i++)
    hs_put(&t, "<connect from=\"p%d.y\" to=\"p%d.u\"/>\n", i - 1, i);
  for (int i = 0; i < NCHAIN; i++)
    hs_put(&t, "<connect from=\"p%d.y\" to=\"g%d.u\"/>\n", i, i);
  hs_put(&t, "</diagram>\n");
  hs_write(dir, "chain.xml", t.s);
  m = hs_load(dir, "chain.xml", NULL, 0, &d);
  if (!m) fprintf(stderr, "%s\n%s\n", d.first, d.last);
  assert_non_null(m);
  assert_int_equal(m->nblocks, NCHAIN + 1);
  fdc_model_free(m);

  /* 6000 blocks whose widths follow their input, written last first. */
  enum { NWIDTH = 6000 };
  t.n = 0;
  hs_put(&t, "<diagram>\n");
  for (int i = NWIDTH - 1; i >= 0; i--)
    hs_put(&t, "<block type=\"Gain\" name=\"g%d\"><param name=\"K\">2</param></block>\n",
           i);
  hs_put(
      &t,
      "<block type=\"Constant\" name=\"c\"><param name=\"value\">1 2 3</param></block>\n"
      "<connect from=\"c.y\" to=\"g0.u\"/>\n");
  for (int i = 1; i < NWIDTH; i++)
    hs_put(&t, "<connect from=\"g%d.y\" to=\"g%d.u\"/>\n", i - 1, i);
  hs_put(&t, "</diagram>\n");
  hs_write(dir, "widths.xml", t.s);
  m = hs_load(dir, "widths.xml", NULL, 0, &d);
  if (!m) fprintf(stderr, "%s\n", d.first);
  assert_non_null(m);
  assert_int_equal(m->signals[0].width, 3);
  fdc_model_free(m);

  /* 10000 ports on one subsystem, 10000 data entries, 5000 blocks. */
  t.n = 0;
  hs_put(&t, "<parameters>\n");
  for (int i = 0; i < 10000; i++)
    hs_put(&t, "<param name=\"p%d\">%d</param>\n", i, i);
  hs_put(&t, "</parameters>\n");
  hs_write(dir, "data.xml", t.s);
  t.n = 0;
  hs_put(&t,
         "<diagram>\n<data href=\"data.xml\" as=\"d\"/>\n<subsystem type=\"Wide\">\n");
  for (int i = 0; i < 10000; i++)
    hs_put(&t, "<inport name=\"u%d\"/>\n", i);
  hs_put(&t, "<outport name=\"y\"/><connect from=\"u9999\" to=\"y\"/></subsystem>\n");
  for (int i = 0; i < 5000; i++)
    hs_put(&t,
           "<block type=\"Constant\" name=\"c%d\"><param name=\"value\" "
           "ref=\"d.p%d\"/></block>\n",
           i, 2 * i);
  hs_put(&t,
         "<block type=\"Wide\" name=\"w\"/>\n<connect from=\"c7.y\" to=\"w.u9999\"/>\n"
         "<log><signal ref=\"w.y\"/></log>\n</diagram>\n");
  hs_write(dir, "wide.xml", t.s);
  m = hs_load(dir, "wide.xml", NULL, 0, &d);
  if (!m) fprintf(stderr, "%s\n", d.first);
  assert_non_null(m); /* unread inports may stay open */
  assert_int_equal(m->nlog, 1);
  assert_true(m->blocks[m->signals[m->log[0].signal].block].values[0].v[0] == 14.0);
  fdc_model_free(m);

  /* 6000 subsystem types of 64 characters (more than the suggestion search
     looks through), and misspelt uses: each error would search them all. */
  t.n = 0;
  hs_put(&t, "<library>\n");
  for (int i = 0; i < 6000; i++)
    hs_put(&t, "<subsystem type=\"S%063d\"/>\n", i);
  hs_put(&t, "</library>\n");
  hs_write(dir, "types.xml", t.s);
  t.n = 0;
  hs_put(&t, "<diagram>\n<include href=\"types.xml\"/>\n");
  for (int i = 0; i < 100; i++)
    hs_put(&t, "<block type=\"T%063d\" name=\"b%d\"/>\n", i, i);
  hs_put(&t, "</diagram>\n");
  hs_write(dir, "typos.xml", t.s);
  hs_refused_at(dir, "typos.xml", "typos.xml", 3,
                "block 'b0': unknown block type 'T0000");
  free(t.s);
  rt_rm_rf(dir);
}

static const char *const op_diagram =
    "<diagram>\n"
    "  <block type=\"Constant\" name=\"u\"><param name=\"value\">1 2</param></block>\n"
    "  <block type=\"Integrator\" name=\"H\"><param name=\"x0\">600</param></block>\n"
    "  <block type=\"Gain\" name=\"g\"><param name=\"K\">0</param></block>\n"
    "  <connect from=\"u.y\" to=\"g.u\"/>\n"
    "</diagram>\n";

static void test_operating_point_numbers(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("oppoint", dir, sizeof dir);
  hs_write(
      dir, "d.xml",
      "<diagram>\n"
      "  <block type=\"Constant\" name=\"u\"><param name=\"value\">1 2</param></block>\n"
      "  <block type=\"Constant\" name=\"k\"><param name=\"value\">0</param></block>\n"
      "  <block type=\"Integrator\" name=\"H\"><param name=\"x0\">600</param></block>\n"
      "  <connect from=\"k.y\" to=\"H.u\"/>\n"
      "</diagram>\n");
  fdc_diag d;
  fdc_model *m = hs_load(dir, "d.xml", NULL, 0, &d);
  assert_non_null(m);
  static const struct {
    const char *line, *fragment;
  } cases[] = {
      {"<state name=\"H.y\" value=\"NaN\"/>",
       "'H.y': value 'NaN' is not a finite number"},
      {"<state name=\"H.y\" value=\"-INF\"/>",
       "'H.y': value '-INF' is not a finite number"},
      {"<input name=\"u.y[2]\" value=\"1e400\"/>",
       "'u.y[2]': value '1e400' is not a finite"},
      {"<state name=\"H.y\" value=\"\"/>", "'' is not a valid value of the atomic type"},
      {"<state name=\"H.y\"/>", "The attribute 'value' is required but missing"},
      {"<input name=\"u.y[3]\" value=\"1\"/>", "'u.y[3]': signal has 2 elements"},
      {"<input name=\"u.y[99999999999999999999]\" value=\"1\"/>",
       "signal has 2 elements"},
      {"<state name=\"Hy\" value=\"1\"/>", "the diagram has no state 'Hy'"},
      {"<state name=\"H.y\" value=\"1e-400\"/>",
       "'H.y': value '1e-400' is too small for a double"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char text[600], want[700];
    snprintf(text, sizeof text, "<operating-point>\n  %s\n</operating-point>\n",
             cases[i].line);
    const char *path = hs_write(dir, "op.xml", text);
    fdc_diag_init(&d, NULL);
    m->x0[0] = 600;
    assert_int_equal(fdc_oppoint_apply(m, path, &d), -1);
    snprintf(want, sizeof want, "%s/op.xml:2: error: ", dir);
    if (strncmp(d.first, want, strlen(want)) != 0 ||
        !strstr(d.first, cases[i].fragment)) {
      fprintf(stderr, "case %zu: expected '%s...%s', got %s\n", i, want,
              cases[i].fragment, d.first);
      fail();
    }
    assert_true(m->x0[0] == 600); /* nothing bad was applied */
  }
  fdc_model_free(m);
  rt_rm_rf(dir);
}

static void test_command_line_numbers(void **state) {
  (void)state;
  char dir[256], path[512];
  rt_tmpdir("cli", dir, sizeof dir);
  hs_write(dir, "d.xml", op_diagram);
  snprintf(path, sizeof path, "%s/d.xml", dir);
  /* A --set value is the command line's: exit 2, as for any mistake there. */
  hs_run r = hs_fdcrun((const char *[]){path, "--set", "g.K=nan", NULL}, 0);
  assert_int_equal(r.status, 2);
  assert_non_null(strstr(r.err, "block 'g': --set g.K: 'nan' is not a finite number"));
  r = hs_fdcrun((const char *[]){path, "--set", "g.K=", NULL}, 0);
  assert_int_equal(r.status, 2);
  assert_non_null(strstr(r.err, "--set g.K: no value given"));
  r = hs_fdcrun((const char *[]){path, "--stop", "inf", NULL}, 0);
  assert_int_equal(r.status, 2);
  assert_non_null(strstr(r.err, "--stop: 'inf' is not a finite number"));
  r = hs_fdcrun((const char *[]){path, "--dt-out", "-1", NULL}, 0);
  assert_int_equal(r.status, 2);
  assert_non_null(strstr(r.err, "--dt-out must be positive"));
  rt_rm_rf(dir);
}

/* Every mistake on the command line exits 2 (README), also those found
   only once the diagram is read; a mistake in the diagram itself exits 3. */
static void test_command_line_mistakes_exit_2(void **state) {
  (void)state;
  char dir[256], path[512];
  rt_tmpdir("cli2", dir, sizeof dir);
  hs_write(
      dir, "d.xml",
      "<diagram>\n"
      "  <block type=\"Constant\" name=\"u\"><param name=\"value\">1</param></block>\n"
      "  <block type=\"Gain\" name=\"g\"><param name=\"K\">0</param></block>\n"
      "  <block type=\"Integrator\" name=\"H\"><param name=\"x0\">600</param></block>\n"
      "  <connect from=\"u.y\" to=\"g.u\"/>\n"
      "  <connect from=\"g.y\" to=\"H.u\"/>\n"
      "</diagram>\n");
  snprintf(path, sizeof path, "%s/d.xml", dir);
  static const struct {
    const char *args[5], *said;
  } cases[] = {
      {{"--log", "nosuch.y", NULL}, "--log nosuch.y: no signal 'nosuch.y'"},
      {{"--set", "nosuch.K=1", NULL}, "--set nosuch.K: no block or subsystem parameter"},
      {{"--set", "g.K=1,,2", NULL}, "--set g.K: an empty field between commas"},
      {{"-I", "/nonexistent", NULL}, "-I /nonexistent: not a directory that can be read"},
      {{"--start", "5", "--stop", "1", NULL}, "stop (1) must be after start (5)"},
      {{"--dt-out", "1e-300", NULL}, "dt-out='1e-300' asks for 1e+301 output rows"},
      {{"--rtol", "1e-300", NULL}, "rtol=1e-300 is below 1e-14"},
      {{"--start", "1e16", "--stop", "10000000000000004", NULL},
       "the span from start to stop, 4 is too fine for times near 1e+16"},
      {{"--method", "implicit", "--start", "0", NULL}, NULL}, /* fine: runs */
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *argv[8] = {path};
    for (int k = 0; cases[i].args[k]; k++)
      argv[k + 1] = cases[i].args[k];
    hs_run r = hs_fdcrun(argv, 0);
    if (!cases[i].said) {
      assert_int_equal(r.status, 0);
      continue;
    }
    if (r.status != 2 || !strstr(r.err, cases[i].said))
      fail_msg("%s: exit %d, expected 2 and '%s'; got: %s", cases[i].args[0], r.status,
               cases[i].said, r.err);
  }
  /* The same run with a mistake in the diagram: exit 3. */
  hs_write(dir, "bad.xml",
           "<diagram>\n  <block type=\"Gain\" name=\"g\"/>\n</diagram>\n");
  snprintf(path, sizeof path, "%s/bad.xml", dir);
  hs_run r = hs_fdcrun((const char *[]){path, "--log", "nosuch.y", NULL}, 0);
  assert_int_equal(r.status, 3);
  rt_rm_rf(dir);
}

/* The number reader: decimal only, no empty fields, no silent zeros. */
static void test_numbers_read_strictly(void **state) {
  (void)state;
  static const struct {
    const char *text, *message;
  } refused[] = {
      {"1,,2", "an empty field between commas (row 1, after value 1)"},
      {"1, ,2", "an empty field between commas"},
      {",1", "an empty field between commas (row 1, after value 0)"},
      {"1 2,", "an empty field between commas (row 1, after value 2)"},
      {"1,;2", "an empty field between commas"},
      {"1e-999",
       "'1e-999' is too small for a double (below about 4.9e-324) and would read "
       "as 0; write 0 if 0 is meant"},
      {"-0.0001e-320", "is too small for a double"},
      {"0x1p3", "'0x1p3' is not a decimal number"},
      {"-0X10", "'-0X10' is not a decimal number"},
      {"1 0x8", "'0x8' is not a decimal number"},
      {"infinity", "'infinity' is not a finite number"},
      {"1e999", "'1e999' is not a finite number: it is beyond the largest"},
      {"1e", "'1e' is not a number"},
      {".", "'.' is not a number"},
      {"e5", "'e5' is not a number"},
  };
  for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
    fdc_value v;
    char err[300] = "";
    if (fdc_value_parse(refused[i].text, FDC_NUMBER, &v, err, sizeof err) == 0 ||
        !strstr(err, refused[i].message))
      fail_msg("'%s': expected '%s', got '%s'", refused[i].text, refused[i].message, err);
  }
  /* Zeros written in any decimal form are zeros; 4.9e-324 is the smallest
     double above 0 (2^-1074) and is kept; 1,2 ; 3,4 is a 2x2 matrix. */
  static const struct {
    const char *text;
    int rows, cols;
    double first, last;
  } accepted[] = {
      {"0 -0 0.000 0e-999 .0", 1, 5, 0, 0},
      {"4.9e-324", 1, 1, 4.9406564584124654e-324, 4.9406564584124654e-324},
      {"1,2 ; 3,4", 2, 2, 1, 4},
      {"+.5, 3.", 1, 2, 0.5, 3},
  };
  for (size_t i = 0; i < sizeof accepted / sizeof accepted[0]; i++) {
    fdc_value v;
    char err[300] = "";
    if (fdc_value_parse(accepted[i].text, FDC_NUMBER, &v, err, sizeof err) != 0)
      fail_msg("'%s' refused: %s", accepted[i].text, err);
    assert_int_equal(v.rows, accepted[i].rows);
    assert_int_equal(v.cols, accepted[i].cols);
    assert_true(v.v[0] == accepted[i].first);
    assert_true(v.v[v.count - 1] == accepted[i].last);
    fdc_value_free(&v);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_huge_vectors),
      cmocka_unit_test(test_large_diagrams_build),
      cmocka_unit_test(test_operating_point_numbers),
      cmocka_unit_test(test_command_line_numbers),
      cmocka_unit_test(test_numbers_read_strictly),
      cmocka_unit_test(test_command_line_mistakes_exit_2),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
