/*
 * test_run_endings.c: however a run ends, nothing computed is lost and the
 * reason is given (docs/untrusted-diagrams.md). Through the real fdcrun:
 *   a solver failure (x' = x^2 leaves every number at t = 1)   exit 4
 *   stop conditions, found exactly by root finding              exit 0 or exit=
 *   Ctrl-C (SIGINT) during a long run, or SIGTERM, SIGHUP,
 *   SIGALRM, SIGUSR1, SIGUSR2                                   exit 7
 *   a file size limit (ulimit -f) with SIGXFSZ at its default   exit 5
 *   a full disk at the first write (/dev/full), or part way     exit 5
 * and in every case the CSV holds complete, parseable rows only.
 */
#include "hard_support.h"

#include <dirent.h>

/* The number after "at t = " in fdcrun's last message. */
static double time_in(const char *err, const char *after) {
  const char *s = strstr(err, after);
  assert_non_null(s);
  return strtod(s + strlen(after), NULL);
}

static void test_solver_failure_keeps_the_rows(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("blowup", dir, diagram, csv);
  hs_write(
      dir, "d.xml",
      "<diagram name=\"x' = x^2 from x = 1: x = 1/(1 - t)\">\n"
      "  <experiment stop=\"2\" dt-out=\"0.05\" rtol=\"1e-10\" atol=\"1e-12\"/>\n"
      "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">1</param></block>\n"
      "  <block type=\"Product\" name=\"sq\"/>\n"
      "  <connect from=\"x.y\" to=\"sq.u1\"/>\n"
      "  <connect from=\"x.y\" to=\"sq.u2\"/>\n"
      "  <connect from=\"sq.y\" to=\"x.u\"/>\n"
      "</diagram>\n");
  hs_run r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
  assert_int_equal(r.status, 4);
  assert_non_null(strstr(r.err, "fdcrun: simulation failed at t = "));
  double kept = time_in(r.err, "output kept up to t = ");
  double t_last = NAN, x_last = NAN;
  long rows = hs_check_csv(csv, 1, &t_last, &x_last);
  /* Every row up to the failure: t = 0, 0.05, ... up to the one kept. */
  assert_true(t_last == kept);
  assert_true(kept < 1.0 + 1e-12 && kept > 0.9);
  assert_int_equal(rows, (long)(kept / 0.05 + 0.5) + 1);
  /* And they are the solution: x = 1/(1 - t) (at t = 0.9, x = 10). */
  FILE *f = fopen(csv, "r");
  char line[200];
  assert_non_null(fgets(line, sizeof line, f));
  while (fgets(line, sizeof line, f)) {
    double t = strtod(line, NULL), x = strtod(strchr(line, ',') + 1, NULL);
    if (t <= 0.9 + 1e-12) assert_true(fabs(x - 1.0 / (1.0 - t)) <= 1e-6 * x);
  }
  fclose(f);
  rt_rm_rf(dir);
}

/*
 * An expression that leaves its domain: sqrt(x) of x = 1 - t is NaN from
 * t = 1 on. The Fcn asks for a retry; no step gets past t = 1, so the run
 * fails there, exit 4, its message located at the Fcn's element and naming
 * the result and the expression, every row before kept.
 */
static void test_expression_out_of_domain(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("fcn_nan", dir, diagram, csv);
  hs_write(
      dir, "d.xml",
      "<diagram name=\"sqrt of a falling state\">\n"
      "  <experiment stop=\"3\" dt-out=\"0.05\"/>\n"
      "  <block type=\"Constant\" name=\"rate\"><param "
      "name=\"value\">-1</param></block>\n"
      "  <block type=\"Integrator\" name=\"i\"><param name=\"x0\">1</param></block>\n"
      "  <block type=\"Fcn\" name=\"f\"><param name=\"inputs\">x</param>"
      "<param name=\"y\">s = sqrt(x)</param></block>\n"
      "  <block type=\"Integrator\" name=\"j\"/>\n"
      "  <connect from=\"rate.y\" to=\"i.u\"/>\n"
      "  <connect from=\"i.y\" to=\"f.u1\"/>\n"
      "  <connect from=\"f.y1\" to=\"j.u\"/>\n"
      "</diagram>\n");
  hs_run r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
  assert_int_equal(r.status, 4);
  assert_non_null(strstr(r.err, "d.xml:5: error: simulation failed at t = "));
  assert_non_null(
      strstr(r.err, "block 'f' (Fcn): result 's' (expression 1, 'sqrt(x)') is"));
  double kept = time_in(r.err, "output kept up to t = ");
  assert_true(kept <= 1.0 + 1e-12 && kept > 0.9);
  double t_last = NAN, x_last = NAN;
  long rows = hs_check_csv(csv, 1, &t_last, &x_last);
  assert_int_equal(rows, (long)(kept / 0.05 + 0.5) + 1);
  rt_rm_rf(dir);
}

/*
 * H' = -2 from H = 10: H crosses 0 at t = 5 exactly. alpha'' = 0.2 from
 * rest: alpha = 0.1 t^2 reaches 0.4 at t = 2 exactly. Neither time is an
 * output time (dt-out 0.3), so only root finding lands on it.
 */
static const char *const falling =
    "<diagram name=\"H = 10 - 2 t\">\n"
    "  <experiment stop=\"60\" dt-out=\"0.3\" rtol=\"1e-10\" atol=\"1e-12\"/>\n"
    "  <block type=\"Constant\" name=\"sink\"><param name=\"value\">-2</param></block>\n"
    "  <block type=\"Integrator\" name=\"H\"><param name=\"x0\">10</param></block>\n"
    "  <connect from=\"sink.y\" to=\"H.u\"/>\n"
    "  <stop signal=\"H.y\" below=\"0\" doc=\"ground contact\"/>\n"
    "</diagram>\n";

static const char *const pitching =
    "<diagram name=\"alpha = 0.1 t^2\">\n"
    "  <experiment stop=\"60\" dt-out=\"0.3\" rtol=\"1e-10\" atol=\"1e-12\"/>\n"
    "  <block type=\"Constant\" name=\"acc\"><param name=\"value\">0.2</param></block>\n"
    "  <block type=\"Integrator\" name=\"rate\"/>\n"
    "  <block type=\"Integrator\" name=\"alpha\"/>\n"
    "  <connect from=\"acc.y\" to=\"rate.u\"/>\n"
    "  <connect from=\"rate.y\" to=\"alpha.u\"/>\n"
    "  <log><signal ref=\"alpha.y\"/></log>\n"
    "  <stop signal=\"alpha.y\" above=\"0.4\" exit=\"42\" doc=\"stall\"/>\n"
    "</diagram>\n";

static void check_stop(const char *name, const char *text, int status, const char *what,
                       double t_exact, double value_exact) {
  char dir[256], diagram[512], csv[512];
  hs_scratch(name, dir, diagram, csv);
  hs_write(dir, "d.xml", text);
  hs_run r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
  if (r.status != status) fprintf(stderr, "%s", r.err);
  assert_int_equal(r.status, status);
  char want[300];
  snprintf(want, sizeof want, "fdcrun: stop condition '%s' reached at t = ", what);
  assert_non_null(strstr(r.err, want));
  double t = time_in(r.err, want);
  assert_true(fabs(t - t_exact) < 1e-8);
  double t_last = NAN, v_last = NAN;
  long rows = hs_check_csv(csv, 1, &t_last, &v_last);
  /* The output times before the crossing, then the crossing itself. */
  assert_int_equal(rows, (long)(t_exact / 0.3) + 2);
  assert_true(fabs(t_last - t_exact) < 1e-8);
  assert_true(fabs(v_last - value_exact) < 1e-8);
  rt_rm_rf(dir);
}

static void test_stop_below_found_exactly(void **state) {
  (void)state;
  check_stop("stop-below", falling, 0, "H.y below 0", 5.0, 0.0);
}

static void test_stop_above_with_exit_code(void **state) {
  (void)state;
  check_stop("stop-above", pitching, 42, "alpha.y above 0.4", 2.0, 0.4);
}

/* A run of 10^7 rows, written as they come (at least every 0.1 s), ended
   by sig once rows arrive: exit 7, the signal named, every row whole and
   none missing. */
static void signal_keeps_the_rows(int sig, const char *name) {
  char dir[256], diagram[512], csv[512];
  hs_scratch("signal", dir, diagram, csv);
  hs_write(dir, "d.xml",
           hs_oscillator("<experiment stop=\"100000\" dt-out=\"0.01\" rtol=\"1e-10\" "
                         "atol=\"1e-12\"/>"));
  hs_child c = hs_fdcrun_start((const char *[]){diagram, "-o", csv, NULL}, NULL, 0, sig);
  /* Wait until rows arrive (at most 20 s); a failure here or below
     leaves no 10^5 s run behind. */
  struct stat st;
  for (int i = 0; i < 2000; i++) {
    if (stat(csv, &st) == 0 && st.st_size > 2000) break;
    usleep(10000);
  }
  if (!(stat(csv, &st) == 0 && st.st_size > 2000)) {
    kill(c.pid, SIGKILL);
    hs_fdcrun_finish(&c, 0);
    fail_msg("no rows from fdcrun within 20 s");
  }
  assert_int_equal(kill(c.pid, sig), 0);
  hs_run r = hs_fdcrun_finish(&c, 20);
  if (r.status < 0) fail_msg("fdcrun did not stop within 20 s of %s", name);
  if (r.status > 128) fail_msg("%s killed fdcrun instead of stopping it", name);
  assert_int_equal(r.status, 7);
  char said[64];
  snprintf(said, sizeof said, " (%s)", name);
  assert_non_null(strstr(r.err, "fdcrun: interrupted at t = "));
  if (!strstr(r.err, said)) fail_msg("%s not named: %s", name, r.err);
  double t_last = NAN;
  long rows = hs_check_csv(csv, 0, &t_last, NULL);
  assert_true(rows > 10);
  /* Rows every 0.01 s from 0, none missing. */
  assert_true(fabs(t_last - 0.01 * (double)(rows - 1)) < 1e-9);
  rt_rm_rf(dir);
}

/* Without any state a stop condition is found as exactly as with states:
   t above 0.3 with dt-out 0.5 at t = 0.3 (not at the output time 0.5);
   1 - 2 t below 0.2 at t = 0.4, with exit=42. The stop row is the last. */
static void test_stop_without_states_exact(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("stop-nostate", dir, diagram, csv);
  static const struct {
    const char *stop;
    double t;
    int code;
  } cases[] = {
      {"<stop signal=\"c.y\" above=\"0.3\"/>", 0.3, 0},
      {"<stop signal=\"s.y\" below=\"0.2\" exit=\"42\"/>", 0.4, 42},
  };
  for (int i = 0; i < 2; i++) {
    char text[2048];
    snprintf(text, sizeof text,
             "<diagram>\n"
             "  <experiment stop=\"2\" dt-out=\"0.5\"/>\n"
             "  <block type=\"Clock\" name=\"c\"/>\n"
             "  <block type=\"Gain\" name=\"k\"><param name=\"K\">-2</param></block>\n"
             "  <block type=\"Constant\" name=\"one\"><param name=\"value\">1</param>"
             "</block>\n"
             "  <block type=\"Sum\" name=\"s\"/>\n"
             "  <connect from=\"c.y\" to=\"k.u\"/>\n"
             "  <connect from=\"one.y\" to=\"s.u1\"/>\n"
             "  <connect from=\"k.y\" to=\"s.u2\"/>\n"
             "  %s\n"
             "  <log><signal ref=\"s.y\"/></log>\n"
             "</diagram>\n",
             cases[i].stop);
    hs_write(dir, "d.xml", text);
    hs_run r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
    assert_int_equal(r.status, cases[i].code);
    double said = time_in(r.err, "reached at t = ");
    assert_true(fabs(said - cases[i].t) < 1e-9);
    double t_last = NAN, v_last = NAN;
    assert_int_equal(hs_check_csv(csv, 1, &t_last, &v_last), 2); /* t = 0, the stop */
    assert_true(fabs(t_last - cases[i].t) < 1e-12);
    assert_true(fabs(v_last - (1 - 2 * cases[i].t)) < 1e-12);
  }
  rt_rm_rf(dir);
}

static void test_interrupt_keeps_the_rows(void **state) {
  (void)state;
  signal_keeps_the_rows(SIGINT, "SIGINT");
}

/* A closed terminal, a timer, a user signal: like Ctrl-C, not a kill. */
static void test_other_signals_keep_the_rows(void **state) {
  (void)state;
  signal_keeps_the_rows(SIGTERM, "SIGTERM");
  signal_keeps_the_rows(SIGHUP, "SIGHUP");
  signal_keeps_the_rows(SIGALRM, "SIGALRM");
  signal_keeps_the_rows(SIGUSR1, "SIGUSR1");
  signal_keeps_the_rows(SIGUSR2, "SIGUSR2");
}

/* ulimit -f with SIGXFSZ at its default (which kills): fdcrun says so and
   exits 5, its file cut back to whole rows. */
static void test_file_size_limit(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("xfsz", dir, diagram, csv);
  hs_write(dir, "d.xml", falling);
  hs_child c =
      hs_fdcrun_start((const char *[]){diagram, "-o", csv, "--dt-out", "0.001", NULL},
                      NULL, 3000, SIGXFSZ);
  hs_run r = hs_fdcrun_finish(&c, 0);
  if (r.status > 128) fail_msg("fdcrun died of signal %d", r.status - 128);
  assert_int_equal(r.status, 5);
  const char *s = strstr(r.err, "out.csv: write failed: File too large; ");
  if (!s) fail_msg("got: %s", r.err);
  long said = strtol(s + strlen("out.csv: write failed: File too large; "), NULL, 10);
  /* 3000 bytes hold more than 10 rows of "t,H" and not all 5001. */
  assert_true(said > 10 && said < 5001);
  assert_int_equal(hs_check_csv(csv, 0, NULL, NULL), said);
  rt_rm_rf(dir);
}

/* x' = -1e305 from 0: x = -1e305 t is finite (-5e304 at t = 0.5), but no
   first step a double can hold meets the tolerances. ARKODE returns
   success at t = 0.5 without having moved; no row may come from that. */
static void test_no_row_from_a_state_not_reached(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("huge-rate", dir, diagram, csv);
  hs_write(
      dir, "d.xml",
      "<diagram>\n"
      "  <experiment stop=\"1\" dt-out=\"0.5\"/>\n"
      "  <block type=\"Constant\" name=\"c\"><param name=\"value\">-1e305</param>"
      "</block>\n"
      "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">0</param></block>\n"
      "  <connect from=\"c.y\" to=\"x.u\"/>\n"
      "</diagram>\n");
  hs_run r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
  assert_int_equal(r.status, 4);
  if (!strstr(r.err, "simulation failed at t = 0: the derivatives are too large for the "
                     "tolerances: state 'x.y' changes at -1e+305 per unit time"))
    fail_msg("got: %s", r.err);
  assert_non_null(strstr(r.err, "output kept up to t = 0\n"));
  assert_null(strstr(r.err, "ARKODE flag"));
  double t_last = NAN, x_last = NAN;
  assert_int_equal(hs_check_csv(csv, 1, &t_last, &x_last), 1);
  assert_true(t_last == 0 && x_last == 0);
  rt_rm_rf(dir);
}

/* x' = 1e10 x from 1e290 overflows within the first step, in a stage of
   the method: the message names the block whose output overflowed, the
   Gain, not '?'. */
static void test_overflow_names_the_block(void **state) {
  (void)state;
  char dir[256], diagram[512];
  hs_scratch("overflow", dir, diagram, NULL);
  hs_write(dir, "d.xml",
           "<diagram>\n"
           "  <experiment stop=\"2\" dt-out=\"0.05\"/>\n"
           "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">1e290</param>"
           "</block>\n"
           "  <block type=\"Gain\" name=\"fast\"><param name=\"K\">1e10</param></block>\n"
           "  <connect from=\"x.y\" to=\"fast.u\"/>\n"
           "  <connect from=\"fast.y\" to=\"x.u\"/>\n"
           "</diagram>\n");
  hs_run r = hs_fdcrun((const char *[]){diagram, NULL}, 0);
  assert_int_equal(r.status, 4);
  if (!strstr(r.err, ": block 'fast' (Gain): output fast.y is inf (the model diverges"))
    fail_msg("got: %s", r.err);
  assert_null(strstr(r.err, "'?'"));
  rt_rm_rf(dir);
}

/* ARKODE's flags in words: 5 steps cannot cover an oscillation to t = 100
   at rtol 1e-10 (ARK_TOO_MUCH_WORK). */
static void test_solver_failure_in_words(void **state) {
  (void)state;
  char dir[256], diagram[512];
  hs_scratch("words", dir, diagram, NULL);
  hs_write(
      dir, "d.xml",
      hs_oscillator(
          "<experiment stop=\"100\" dt-out=\"50\" rtol=\"1e-10\" max-steps=\"5\"/>"));
  hs_run r = hs_fdcrun((const char *[]){diagram, NULL}, 0);
  assert_int_equal(r.status, 4);
  if (!strstr(r.err, "the solver took max-steps=5 steps without reaching the next output "
                     "time (raise max-steps"))
    fail_msg("got: %s", r.err);
  assert_null(strstr(r.err, "ARKODE flag"));
  rt_rm_rf(dir);
}

static void test_full_disk(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("full", dir, diagram, csv);
  hs_write(dir, "d.xml", falling);
  /* Nothing can be written at all: a message, never a silent success. */
  hs_run r = hs_fdcrun((const char *[]){diagram, "-o", "/dev/full", NULL}, 0);
  assert_int_equal(r.status, 5);
  assert_non_null(strstr(
      r.err,
      "fdcrun: /dev/full: write failed: No space left on device; 0 complete rows"));
  r = hs_fdcrun_to((const char *[]){diagram, NULL}, 0, "/dev/full");
  assert_int_equal(r.status, 5);
  assert_non_null(strstr(r.err, "fdcrun: standard output: write failed: No space left"));

  /* The disk fills part way (a file size limit stands in for it): the
     file keeps the rows that fitted, whole, and says how many. */
  r = hs_fdcrun((const char *[]){diagram, "-o", csv, "--dt-out", "0.001", NULL}, 3000);
  assert_int_equal(r.status, 5);
  const char *s = strstr(r.err, ": write failed: File too large; ");
  assert_non_null(s);
  long said = strtol(s + strlen(": write failed: File too large; "), NULL, 10);
  assert_true(said > 10);
  assert_null(strstr(r.err, "cut short"));
  long rows = hs_check_csv(csv, 0, NULL, NULL);
  assert_int_equal(rows, said);
  rt_rm_rf(dir);
}

/* 2001 states with the implicit method (its dense Newton matrix is for at
   most 2000): refused by check, and by a run before any output, exit 3;
   with --method erk the same diagram runs. */
static void test_state_limit_found_by_check(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("dense", dir, diagram, csv);
  hs_text t = {0};
  hs_put(&t, "<diagram>\n  <experiment method=\"implicit\" stop=\"1\"/>\n");
  hs_constant(&t, "c", "0 ", 2001);
  hs_put(&t, "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">");
  hs_repeat(&t, "1 ", 2001);
  hs_put(&t, "</param></block>\n  <connect from=\"c.y\" to=\"x.u\"/>\n</diagram>\n");
  hs_write(dir, "d.xml", t.s);
  free(t.s);
  static const char *const said =
      "d.xml: error: the implicit method handles at most 2000 states (its Newton matrix "
      "is dense); this diagram has 2001: use method erk";
  hs_run r = hs_fdcrun((const char *[]){"check", diagram, NULL}, 0);
  assert_int_equal(r.status, 3);
  if (!strstr(r.err, said)) fail_msg("got: %s", r.err);
  r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
  assert_int_equal(r.status, 3);
  assert_non_null(strstr(r.err, said));
  assert_int_equal(access(csv, F_OK), -1); /* no header, no row */
  r = hs_fdcrun((const char *[]){diagram, "--method", "erk", "-o", csv, NULL}, 0);
  assert_int_equal(r.status, 0);
  assert_int_equal(hs_check_csv(csv, 0, NULL, NULL), 101);
  rt_rm_rf(dir);
}

/* Out of memory, injected: fdcrun with an allocator that refuses any
   request above 16 MB. 100000 values fanned out to 50 Gains are 5.1
   million signal values, one 41 MB array: the build says "out of memory"
   once and exits 8, for check and for a run (which writes nothing). */
static void test_out_of_memory_exits_8(void **state) {
  (void)state;
  char dir[256], diagram[512], csv[512];
  hs_scratch("oom", dir, diagram, csv);
  hs_text t = {0};
  hs_put(&t, "<diagram>\n");
  hs_constant(&t, "c", "1 ", 100000);
  for (int i = 0; i < 50; i++)
    hs_put(&t,
           "  <block type=\"Gain\" name=\"g%d\"><param name=\"K\">2</param>"
           "</block><connect from=\"c.y\" to=\"g%d.u\"/>\n",
           i, i);
  hs_put(&t, "</diagram>\n");
  hs_write(dir, "d.xml", t.s);
  free(t.s);
  /* Without the limit the diagram is fine. */
  hs_run r = hs_fdcrun((const char *[]){"check", diagram, NULL}, 0);
  assert_int_equal(r.status, 0);
  if (FDC_FAILMALLOC[0]) {
    setenv("LD_PRELOAD", FDC_FAILMALLOC, 1);
    setenv("FDC_FAIL_ABOVE", "16000000", 1);
  } else {
    setenv("ASAN_OPTIONS", "allocator_may_return_null=1:max_allocation_size_mb=16", 1);
  }
  hs_run c = hs_fdcrun((const char *[]){"check", diagram, NULL}, 0);
  r = hs_fdcrun((const char *[]){diagram, "-o", csv, NULL}, 0);
  unsetenv("LD_PRELOAD");
  unsetenv("FDC_FAIL_ABOVE");
  unsetenv("ASAN_OPTIONS");
  for (int k = 0; k < 2; k++) {
    const hs_run *x = k ? &r : &c;
    if (x->status != 8) fail_msg("exit %d: %s", x->status, x->err);
    const char *said = strstr(x->err, "d.xml: error: out of memory\n");
    assert_non_null(said);
    assert_null(strstr(said + strlen("d.xml: error: out of memory"), "out of memory"));
  }
  assert_int_equal(access(csv, F_OK), -1);
  rt_rm_rf(dir);
}

/* No file in dir whose name starts with prefix (a temporary left behind). */
static void assert_no_file_starting(const char *dir, const char *prefix) {
  DIR *d = opendir(dir);
  assert_non_null(d);
  struct dirent *e;
  while ((e = readdir(d)))
    if (strncmp(e->d_name, prefix, strlen(prefix)) == 0)
      fail_msg("%s/%s was left behind", dir, e->d_name);
  closedir(d);
}

/* trim -o and lin -o under a file size limit (a disk that fills): exit 5,
   and the file is whole or absent: not there if it was not, the old one
   untouched if it was; no temporary file stays. */
static void test_trim_and_lin_files_whole_or_absent(void **state) {
  (void)state;
  char dir[256], diagram[512], op[512], script[512];
  hs_scratch("whole", dir, diagram, NULL);
  /* x' = 1 - x: at rest at x = 1. */
  hs_write(
      dir, "d.xml",
      "<diagram>\n"
      "  <block type=\"Constant\" name=\"one\"><param name=\"value\">1</param>"
      "</block>\n"
      "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">0</param></block>\n"
      "  <block type=\"Gain\" name=\"k\"><param name=\"K\">-1</param></block>\n"
      "  <block type=\"Sum\" name=\"s\"/>\n"
      "  <connect from=\"one.y\" to=\"s.u1\"/>\n"
      "  <connect from=\"k.y\" to=\"s.u2\"/>\n"
      "  <connect from=\"s.y\" to=\"x.u\"/>\n"
      "  <connect from=\"x.y\" to=\"k.u\"/>\n"
      "</diagram>\n");
  snprintf(op, sizeof op, "%s/op.xml", dir);
  snprintf(script, sizeof script, "%s/lin.m", dir);
  for (int existed = 0; existed < 2; existed++) {
    if (existed) {
      hs_write(dir, "op.xml", "old\n");
      hs_write(dir, "lin.m", "old\n");
    }
    hs_run r = hs_fdcrun((const char *[]){"trim", diagram, "-o", op, NULL}, 200);
    if (r.status != 5) fail_msg("trim: exit %d: %s", r.status, r.err);
    if (!strstr(r.err, "op.xml: cannot write: File too large"))
      fail_msg("got: %s", r.err);
    r = hs_fdcrun((const char *[]){"lin", diagram, "-o", script, NULL}, 200);
    if (r.status != 5) fail_msg("lin: exit %d: %s", r.status, r.err);
    assert_non_null(strstr(r.err, "lin.m: cannot write: File too large"));
    for (int k = 0; k < 2; k++) {
      char *text = rt_read_file(k ? script : op);
      if (existed)
        assert_string_equal(text, "old\n");
      else
        assert_null(text);
      free(text);
    }
    assert_no_file_starting(dir, ".op.xml.");
    assert_no_file_starting(dir, ".lin.m.");
  }
  /* Without the limit both are written whole: the point is x = 1. */
  hs_run r = hs_fdcrun((const char *[]){"trim", diagram, "-o", op, NULL}, 0);
  assert_int_equal(r.status, 0);
  char *text = rt_read_file(op);
  assert_non_null(strstr(text, "<state name=\"x.y\" value=\"1\"/>"));
  assert_non_null(strstr(text, "</operating-point>\n"));
  free(text);
  r = hs_fdcrun((const char *[]){"lin", diagram, "--init", op, "-o", script, NULL}, 0);
  assert_int_equal(r.status, 0);
  text = rt_read_file(script);
  assert_non_null(strstr(text, "A = ["));
  free(text);
  struct stat st;
  assert_int_equal(stat(op, &st), 0);
  /* The mode fopen would have given (0666 less the umask), not mkstemp's
     0600. */
  mode_t mask = umask(0);
  umask(mask);
  assert_int_equal(st.st_mode & 0777, 0666 & ~mask);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_solver_failure_keeps_the_rows),
      cmocka_unit_test(test_expression_out_of_domain),
      cmocka_unit_test(test_stop_below_found_exactly),
      cmocka_unit_test(test_stop_above_with_exit_code),
      cmocka_unit_test(test_stop_without_states_exact),
      cmocka_unit_test(test_interrupt_keeps_the_rows),
      cmocka_unit_test(test_other_signals_keep_the_rows),
      cmocka_unit_test(test_file_size_limit),
      cmocka_unit_test(test_no_row_from_a_state_not_reached),
      cmocka_unit_test(test_overflow_names_the_block),
      cmocka_unit_test(test_solver_failure_in_words),
      cmocka_unit_test(test_state_limit_found_by_check),
      cmocka_unit_test(test_out_of_memory_exits_8),
      cmocka_unit_test(test_full_disk),
      cmocka_unit_test(test_trim_and_lin_files_whole_or_absent),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
