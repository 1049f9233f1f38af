/* FromFile: a CSV time series, linear in time, held outside its range. */
#define _POSIX_C_SOURCE 200809L /* mkstemp */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "harness.h"

/* Writes text to a fresh file under /tmp; its path goes to path. */
static void write_csv(const char *text, char path[64]) {
  strcpy(path, "/tmp/fdc_fromfile_XXXXXX");
  int fd = mkstemp(path);
  if (fd < 0) fail_msg("mkstemp failed");
  FILE *f = fdopen(fd, "w");
  fputs(text, f);
  fclose(f);
}

static const char table[] = "time, a, b\n"
                            "0, 1, 10\n"
                            "1, 3, 0\n"
                            "3, 4, -10\n";

static void check_table(fdc_test_block *tb) {
  struct {
    double t, a, b;
  } cases[] = {
      {-1.0, 1.0, 10.0},                     /* before the first row: held */
      {0.0, 1.0, 10.0},  {0.5, 2.0, 5.0},    /* halfway 0..1: (1+3)/2, (10+0)/2 */
      {2.0, 3.5, -5.0},                      /* halfway 1..3: (3+4)/2, (0-10)/2 */
      {2.5, 3.75, -7.5},                     /* 3/4 of 1..3: 3 + 0.75*1, 0 - 0.75*10 */
      {3.0, 4.0, -10.0}, {10.0, 4.0, -10.0}, /* after the last row: held */
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    tb_output(tb, cases[i].t);
    assert_near(tb_out(tb, 0)[0], cases[i].a, 1e-15);
    assert_near(tb_out(tb, 0)[1], cases[i].b, 1e-15);
  }
}

static void test_interpolation(void **state) {
  (void)state;
  char path[64];
  write_csv(table, path);
  fdc_test_block *tb = tb_new("FromFile", (const char *[]){"file", path, NULL});
  assert_int_equal(tb->b.out_width[0], 2);
  tb_start(tb);
  check_table(tb);
  assert_true(isinf(tb_next_event(tb, 0.0))); /* rows are not events */
  tb_free(tb);
  unlink(path);
}

/* No header, comments, blank lines, CRLF endings, a single signal column. */
static void test_loose_format(void **state) {
  (void)state;
  char path[64];
  write_csv("# recorded elevator\r\n\r\n0,-0.5\r\n2, 0.5\r\n\n", path);
  fdc_test_block *tb = tb_new("FromFile", (const char *[]){"file", path, NULL});
  assert_int_equal(tb->b.out_width[0], 1);
  tb_start(tb);
  tb_output(tb, 0.5); /* -0.5 + 0.25*(0.5 - -0.5) */
  assert_near(tb_out(tb, 0)[0], -0.25, 1e-15);
  tb_free(tb);
  unlink(path);
}

static void test_single_row_is_constant(void **state) {
  (void)state;
  char path[64];
  write_csv("t,x\n5,42\n", path);
  fdc_test_block *tb = tb_new("FromFile", (const char *[]){"file", path, NULL});
  tb_start(tb);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 42.0, 0.0);
  tb_output(tb, 9.0);
  assert_near(tb_out(tb, 0)[0], 42.0, 0.0);
  tb_free(tb);
  unlink(path);
}

/* The file is refused with a message holding the path, the line and text. */
static void expect_refused(const char *csv, const char *line, const char *text) {
  char path[64], err[300], where[80];
  write_csv(csv, path);
  assert_null(
      tb_try_new("FromFile", (const char *[]){"file", path, NULL}, err, sizeof err));
  snprintf(where, sizeof where, "%s%s", path, line);
  if (!strstr(err, where)) fail_msg("message '%s' lacks '%s'", err, where);
  if (!strstr(err, text)) fail_msg("message '%s' lacks '%s'", err, text);
  unlink(path);
}

static void test_bad_files(void **state) {
  (void)state;
  expect_refused("t,a,b\n0,1,2\n1,2\n", ":3:", "2 columns, but line 1 has 3");
  expect_refused("0,1\n1,abc\n", ":2:", "column 2 is 'abc', not a number");
  expect_refused("0,1\n1,\n", ":2:", "column 2 is '', not a number");
  expect_refused("t,a\n0,1\nx,2\n", ":3:", "column 1 is 'x', not a number");
  expect_refused("0,1\n1,2\n1,3\n", ":3:", "time 1 is not after 1 on line 2");
  expect_refused("0,1\n2,2\n1,3\n", ":3:", "time 1 is not after 2 on line 2");
  expect_refused("0,1\n1,nan\n", ":2:", "column 2 is nan; only finite numbers");
  expect_refused("0,1\n1,-inf\n", ":2:", "only finite numbers");
  expect_refused("t\n0\n", ":1:", "one column only");
  expect_refused("time,a\n", "", "no data rows");
  expect_refused("", "", "no data rows");
}

static void test_missing_file(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("FromFile",
                         (const char *[]){"file", "/nonexistent/dir/no_such.csv", NULL},
                         err, sizeof err));
  assert_non_null(strstr(err, "cannot open data file '/nonexistent/dir/no_such.csv'"));
  assert_null(
      tb_try_new("FromFile", (const char *[]){"file", "", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "file is empty"));
  assert_null(tb_try_new("FromFile", NULL, err, sizeof err));
  assert_non_null(strstr(err, "'file' is missing"));
  /* There is no dir: a diagram's file arrives as a resolved real path. */
  assert_null(tb_try_new("FromFile",
                         (const char *[]){"file", "x.csv", "dir", "/tmp", NULL}, err,
                         sizeof err));
  assert_non_null(strstr(err, "unknown parameter 'dir'"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_interpolation),          cmocka_unit_test(test_loose_format),
      cmocka_unit_test(test_single_row_is_constant), cmocka_unit_test(test_bad_files),
      cmocka_unit_test(test_missing_file),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
