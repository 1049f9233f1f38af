/*
 * The progress line: shown on a terminal (a pseudo-terminal here, from
 * forkpty), never in a pipe, never with --quiet, and not for a run that
 * ends before the delay (1 s; FDC_PROGRESS_DELAY=0 shows it at once, so
 * that a short run can be watched).
 */
#define _DEFAULT_SOURCE /* forkpty */
#include <errno.h>
#include <pty.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"
#include "results_support.h"

/* Runs fdcrun with argv (NULL-terminated, without the program) with its
   standard error on a pseudo-terminal (tty) or a pipe; returns what it
   wrote there and its exit status in *status. */
static char *stderr_of(char *const *args, int tty, const char *delay, int *status) {
  char *argv[32];
  int n = 0;
  argv[n++] = (char *)FDCRUN;
  for (; args[n - 1] && n < 31; n++)
    argv[n] = args[n - 1];
  argv[n] = NULL;
  int fd = -1, pipefd[2];
  pid_t pid;
  if (tty) {
    pid = forkpty(&fd, NULL, NULL, NULL);
  } else {
    assert_int_equal(pipe(pipefd), 0);
    pid = fork();
    fd = pipefd[0];
  }
  assert_true(pid >= 0);
  if (pid == 0) {
    if (delay)
      setenv("FDC_PROGRESS_DELAY", delay, 1);
    else
      unsetenv("FDC_PROGRESS_DELAY");
    if (!tty) {
      dup2(pipefd[1], 2);
      close(pipefd[0]);
      freopen("/dev/null", "w", stdout);
    }
    execv(FDCRUN, argv);
    _exit(127);
  }
  if (!tty) close(pipefd[1]);
  size_t cap = 1 << 16, len = 0;
  char *buf = malloc(cap);
  for (;;) {
    ssize_t got = read(fd, buf + len, cap - len - 1);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break; /* EIO on a pty once the child has gone */
    len += (size_t)got;
    if (len + 1 >= cap) break;
  }
  buf[len] = '\0';
  close(fd);
  int st;
  assert_int_equal(waitpid(pid, &st, 0), pid);
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return buf;
}

static void shown_on_a_terminal_only(void **state) {
  (void)state;
  char dir[64], out[128];
  rt_tmpdir("progress", dir, sizeof dir);
  snprintf(out, sizeof out, "%s/run.csv", dir);
  char *run[] = {
      "diagrams/beaver.xml", "--stop", "3000", "--dt-out", "1", "-o", out, NULL};
  int status;
  char *text = stderr_of(run, 1, "0", &status);
  assert_int_equal(status, 0);
  /* "t = 12.5 s of 3000 s   0%  ...x real time  ... s left", erased at the end. */
  if (!strstr(text, " s of 3000 s") || !strstr(text, "% ") ||
      !strstr(text, "x real time") || !strstr(text, "left"))
    fail_msg("no progress line on the terminal: '%s'", text);
  size_t n = strlen(text);
  assert_true(n >= 4 && strcmp(text + n - 4, "\r\033[K") == 0);
  free(text);
  /* The same run into a pipe: nothing. */
  text = stderr_of(run, 0, "0", &status);
  assert_int_equal(status, 0);
  assert_string_equal(text, "");
  free(text);
  /* --quiet on a terminal: nothing. */
  char *quiet[] = {"diagrams/beaver.xml",
                   "--stop",
                   "3000",
                   "--dt-out",
                   "1",
                   "-o",
                   out,
                   "--quiet",
                   NULL};
  text = stderr_of(quiet, 1, "0", &status);
  assert_int_equal(status, 0);
  assert_string_equal(text, "");
  free(text);
  /* A run of a few milliseconds, with the usual 1 s delay: nothing. */
  char *brief[] = {"diagrams/beaver.xml", "--stop", "10", "-o", out, NULL};
  text = stderr_of(brief, 1, NULL, &status);
  assert_int_equal(status, 0);
  assert_string_equal(text, "");
  free(text);
  rt_rm_rf(dir);
}

/* A trim has no known end: the line counts its evaluations. */
static void trim_progress(void **state) {
  (void)state;
  char *trim[] = {"trim",   "diagrams/beaver.xml", "--V", "35", "--H", "609.6",
                  "--free", "de,da,dr,pz",         NULL};
  int status;
  char *text = stderr_of(trim, 1, "0", &status);
  assert_int_equal(status, 0);
  if (!strstr(text, "trim: ") || !strstr(text, " evaluations, largest rate "))
    fail_msg("no trim progress on the terminal: '%s'", text);
  free(text);
  text = stderr_of(trim, 0, "0", &status);
  assert_int_equal(status, 0);
  assert_string_equal(text, "");
  free(text);
  char *quiet[] = {"trim",   "diagrams/beaver.xml", "--V",     "35", "--H", "609.6",
                   "--free", "de,da,dr,pz",         "--quiet", NULL};
  text = stderr_of(quiet, 1, "0", &status);
  assert_int_equal(status, 0);
  assert_null(strstr(text, "evaluations, largest rate"));
  free(text);
}

/* A batch counts its cases: "batch: 12 of 24 cases  50%  ... cases/s  ... left". */
static void batch_progress(void **state) {
  (void)state;
  char dir[64], out[128];
  rt_tmpdir("progress-batch", dir, sizeof dir);
  snprintf(out, sizeof out, "%s/trims.csv", dir);
  char *batch[] = {"batch", "diagrams/studies/level_trims.xml", "-o", out, NULL};
  int status;
  char *text = stderr_of(batch, 1, "0", &status);
  assert_int_equal(status, 0);
  if (!strstr(text, "batch: ") || !strstr(text, " cases  ") || !strstr(text, "cases/s"))
    fail_msg("no batch progress on the terminal: '%s'", text);
  size_t n = strlen(text);
  assert_true(n >= 4 && strcmp(text + n - 4, "\r\033[K") == 0);
  free(text);
  text = stderr_of(batch, 0, "0", &status);
  assert_int_equal(status, 0);
  assert_string_equal(text, "");
  free(text);
  char *quiet[] = {"batch", "diagrams/studies/level_trims.xml", "-o", out, "--quiet",
                   NULL};
  text = stderr_of(quiet, 1, "0", &status);
  assert_int_equal(status, 0);
  assert_string_equal(text, "");
  free(text);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(shown_on_a_terminal_only),
      cmocka_unit_test(trim_progress),
      cmocka_unit_test(batch_progress),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
