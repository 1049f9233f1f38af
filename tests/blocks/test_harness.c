/*
 * harness: the per-block test harness fails a test that misuses it rather
 * than checking less than the test says. Such a failure is the expected
 * outcome here, so each misuse runs as a probe in a child process (this
 * program again, with the probe's name as its argument) and the parent
 * checks that the child's test failed with the expected message.
 */
#define _POSIX_C_SOURCE 200809L /* fork, mkstemp */
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"

static const char *self; /* argv[0] */

/* A parameter named twice: the first value must not be silently dropped. */
static void probe_duplicate(void **state) {
  (void)state;
  char err[300];
  tb_try_new("Gain", (const char *[]){"K", "2", "K", "3", NULL}, err, sizeof err);
}

/* An output of 65 elements: comparing the first 64 only would pass a block
   whose 65th leaks the input. */
static void probe_wide_output(void **state) {
  (void)state;
  char x0[65 * 2 + 1] = "";
  for (int i = 0; i < 65; i++)
    strcat(x0, "0 ");
  fdc_test_block *tb = tb_new("Integrator", (const char *[]){"x0", x0, NULL});
  tb_start(tb);
  tb_assert_no_feedthrough(tb, 0, 0.0);
  tb_free(tb);
}

static int run_probe(const char *name) {
  const struct CMUnitTest dup[] = {cmocka_unit_test(probe_duplicate)};
  const struct CMUnitTest wide[] = {cmocka_unit_test(probe_wide_output)};
  if (strcmp(name, "duplicate") == 0) return cmocka_run_group_tests(dup, NULL, NULL);
  if (strcmp(name, "wide_output") == 0) return cmocka_run_group_tests(wide, NULL, NULL);
  fprintf(stderr, "unknown probe '%s'\n", name);
  return 2;
}

/* Runs the probe in a child; fails unless it failed with `message`. */
static void expect_probe_fails(const char *probe, const char *message) {
  char path[] = "/tmp/fdc_harness_XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) fail_msg("mkstemp failed");
  pid_t pid = fork();
  if (pid < 0) fail_msg("fork failed");
  if (pid == 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    execl(self, self, probe, (char *)NULL);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  static char out[8192];
  ssize_t n = pread(fd, out, sizeof out - 1, 0);
  out[n > 0 ? n : 0] = '\0';
  close(fd);
  unlink(path);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 1)
    fail_msg("probe %s: expected one failed test, got status %d; output:\n%s", probe,
             status, out);
  if (!strstr(out, message))
    fail_msg("probe %s: output lacks '%s':\n%s", probe, message, out);
}

static void test_duplicate_parameter_fails(void **state) {
  (void)state;
  expect_probe_fails("duplicate", "Gain: parameter 'K' given twice");
}

static void test_too_wide_output_fails(void **state) {
  (void)state;
  expect_probe_fails("wide_output",
                     "output 0 has width 65, more than the 64 it compares");
}

/* The harness itself on a correct use: 64 elements are compared whole. */
static void test_widest_output_checked(void **state) {
  (void)state;
  char x0[64 * 2 + 1] = "";
  for (int i = 0; i < 64; i++)
    strcat(x0, "0 ");
  fdc_test_block *tb = tb_new("Integrator", (const char *[]){"x0", x0, NULL});
  tb_start(tb);
  tb_assert_no_feedthrough(tb, 0, 0.0);
  tb_free(tb);
}

int main(int argc, char **argv) {
  self = argv[0];
  if (argc > 1) return run_probe(argv[1]);
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_duplicate_parameter_fails),
      cmocka_unit_test(test_too_wide_output_fails),
      cmocka_unit_test(test_widest_output_checked),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
