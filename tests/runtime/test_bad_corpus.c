/*
 * The bad-diagram corpus, tests/bad/: every tests/bad/<name>.xml whose
 * first line is
 *     <!-- expect: LINE: FRAGMENT -->            error in the case's own file
 *     <!-- expect: OTHER:LINE: FRAGMENT -->      error in tests/bad/OTHER
 *     <!-- expect: -: FRAGMENT -->               error without a line
 *     <!-- expect: OTHER:-: FRAGMENT -->         ... in another file
 *     <!-- expect once: LINE: FRAGMENT -->       ... and it is the only error
 * is a case: loading it must fail, and the FIRST error reported must be
 *     tests/bad/<name>.xml:LINE: error: ...FRAGMENT...
 * (or tests/bad/<name>.xml: error: ... for "-"). With "once", every other
 * error reported must repeat it word for word (one wrong value read by many
 * blocks is shown once). Helper files the cases
 * include live in subdirectories (tests/bad/inc/) and are not cases.
 *
 * Also: a few cases through the real fdcrun (exit code 3, nothing on
 * standard output, no output file left by -o), an empty file, a missing
 * file.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>

#include "harness.h"
#include "rt_support.h"

/* The number of cases the corpus had when this test was written; more
   may be added, none should disappear. */
#define MIN_CASES 117

#define CORPUS "tests/bad"

typedef struct expectation {
  char file[512];     /* the file the error must be located in */
  long line;          /* 0: no line */
  char fragment[600]; /* must appear in the message */
  int once;           /* no other distinct error may be reported */
} expectation;

/*
 * Parses the first line of a case. 1: it is a case (filled in); 0: not a
 * case (no expect comment); -1: an expect comment that does not parse
 * (why in err).
 */
static int parse_expectation(const char *name, const char *first_line, expectation *ex,
                             char *err, size_t errlen) {
  static const char head[] = "<!-- expect:", head_once[] = "<!-- expect once:";
  ex->once = strncmp(first_line, head_once, strlen(head_once)) == 0;
  if (!ex->once && strncmp(first_line, head, strlen(head)) != 0) return 0;
  const char *s = first_line + strlen(ex->once ? head_once : head);
  while (*s == ' ')
    s++;
  const char *tail = strstr(s, " -->");
  if (!tail) {
    snprintf(err, errlen,
             "the expect comment does not end with ' -->' on the first line");
    return -1;
  }
  /* LOCATION is "-", "N", "FILE:-" or "FILE:N", followed by ": ". */
  const char *sep = strstr(s, ": ");
  if (!sep || sep > tail) {
    snprintf(err, errlen, "write <!-- expect: LINE: FRAGMENT -->");
    return -1;
  }
  char loc[400];
  snprintf(loc, sizeof loc, "%.*s", (int)(sep - s), s);
  char *colon = strrchr(loc, ':');
  const char *line_text = loc;
  if (colon) {
    *colon = '\0';
    snprintf(ex->file, sizeof ex->file, "%s/%s", CORPUS, loc);
    line_text = colon + 1;
  } else {
    snprintf(ex->file, sizeof ex->file, "%s/%s", CORPUS, name);
  }
  if (strcmp(line_text, "-") == 0) {
    ex->line = 0;
  } else {
    char *end;
    ex->line = strtol(line_text, &end, 10);
    if (end == line_text || *end || ex->line < 1) {
      snprintf(err, errlen, "'%.40s' is not a line number (or '-')", line_text);
      return -1;
    }
  }
  const char *frag = sep + 2;
  snprintf(ex->fragment, sizeof ex->fragment, "%.*s", (int)(tail - frag), frag);
  if (!ex->fragment[0]) {
    snprintf(err, errlen, "the expected fragment is empty");
    return -1;
  }
  return 1;
}

/* The first line of a file, at most len - 1 bytes of it ("" for an empty
   file); -1 if it cannot be read. */
static int first_line_of(const char *path, char *buf, size_t len) {
  char *text = rt_read_file(path);
  if (!text) return -1;
  if (rt_line(text, 0, buf, len) != 0) buf[0] = '\0';
  free(text);
  return 0;
}

/* The location prefix the first error must start with. */
static void expected_prefix(const expectation *ex, char *buf, size_t len) {
  if (ex->line > 0)
    snprintf(buf, len, "%s:%ld: error: ", ex->file, ex->line);
  else
    snprintf(buf, len, "%s: error: ", ex->file);
}

static int compare_names(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The corpus' *.xml names, sorted (caller frees each and the list). */
static char **corpus_files(int *n) {
  DIR *d = opendir(CORPUS);
  assert_non_null(d);
  char **names = NULL;
  *n = 0;
  for (struct dirent *e; (e = readdir(d)) != NULL;) {
    size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".xml") != 0) continue;
    names = realloc(names, (size_t)(*n + 1) * sizeof *names);
    names[(*n)++] = strdup(e->d_name);
  }
  closedir(d);
  qsort(names, (size_t)*n, sizeof *names, compare_names);
  return names;
}

static void test_corpus(void **state) {
  (void)state;
  int nfiles;
  char **names = corpus_files(&nfiles);
  int cases = 0, bad = 0;
  for (int i = 0; i < nfiles; i++) {
    char path[600], line1[4096], err[300];
    snprintf(path, sizeof path, "%s/%s", CORPUS, names[i]);
    assert_int_equal(first_line_of(path, line1, sizeof line1), 0);
    expectation ex;
    int kind = parse_expectation(names[i], line1, &ex, err, sizeof err);
    if (kind == 0) {
      fprintf(stderr, "note: %s has no expect comment; not a case\n", path);
      continue;
    }
    if (kind < 0) {
      fprintf(stderr, "MISMATCH %s: %s\n", path, err);
      bad++;
      continue;
    }
    cases++;
    fdc_diag d;
    fdc_diag_init(&d, NULL);
    fdc_model *m = fdc_model_load(path, NULL, 0, NULL, &d);
    char prefix[700];
    expected_prefix(&ex, prefix, sizeof prefix);
    if (m) {
      fprintf(stderr, "MISMATCH %s: it loaded without an error\n", path);
      fdc_model_free(m);
      bad++;
    } else if (d.errors == 0) {
      fprintf(stderr, "MISMATCH %s: refused, but no error was reported\n", path);
      bad++;
    } else if (strncmp(d.first, prefix, strlen(prefix)) != 0 ||
               !strstr(d.first + strlen(prefix), ex.fragment)) {
      fprintf(stderr, "MISMATCH %s:\n  expected: %s...%s...\n  reported: %s\n", path,
              prefix, ex.fragment, d.first);
      bad++;
    } else if (ex.once && d.distinct != 1) {
      fprintf(stderr, "MISMATCH %s: %d distinct errors reported, not 1 (the last: %s)\n",
              path, d.distinct, d.last);
      bad++;
    }
  }
  for (int i = 0; i < nfiles; i++)
    free(names[i]);
  free(names);
  fprintf(stderr, "%d corpus cases, %d mismatching\n", cases, bad);
  assert_int_equal(bad, 0);
  assert_true(cases >= MIN_CASES);
}

/* The parser of the expect comment itself, so that a typo in a case is
   found rather than skipped. */
static void test_expectation_syntax(void **state) {
  (void)state;
  expectation ex;
  char err[300];
  assert_int_equal(
      parse_expectation("a.xml", "<!-- expect: 12: no driver -->", &ex, err, sizeof err),
      1);
  assert_string_equal(ex.file, "tests/bad/a.xml");
  assert_int_equal(ex.line, 12);
  assert_string_equal(ex.fragment, "no driver");
  assert_int_equal(parse_expectation("a.xml", "<!-- expect: inc/b.xml:3: x: y -->", &ex,
                                     err, sizeof err),
                   1);
  assert_string_equal(ex.file, "tests/bad/inc/b.xml");
  assert_int_equal(ex.line, 3);
  assert_string_equal(ex.fragment, "x: y");
  assert_int_equal(
      parse_expectation("a.xml", "<!-- expect: -: cannot open -->", &ex, err, sizeof err),
      1);
  assert_string_equal(ex.file, "tests/bad/a.xml");
  assert_int_equal(ex.line, 0);
  assert_int_equal(parse_expectation("a.xml", "<diagram>", &ex, err, sizeof err), 0);
  assert_int_equal(
      parse_expectation("a.xml", "<!-- expect once: 4: x -->", &ex, err, sizeof err), 1);
  assert_int_equal(ex.once, 1);
  assert_int_equal(ex.line, 4);
  assert_int_equal(
      parse_expectation("a.xml", "<!-- expect: 4: x -->", &ex, err, sizeof err), 1);
  assert_int_equal(ex.once, 0);
  assert_int_equal(
      parse_expectation("a.xml", "<!-- expect: twelve: x -->", &ex, err, sizeof err), -1);
  assert_int_equal(parse_expectation("a.xml", "<!-- expect: 3: x", &ex, err, sizeof err),
                   -1);
  assert_int_equal(
      parse_expectation("a.xml", "<!-- expect: 3:  -->", &ex, err, sizeof err), -1);
}

/*
 * Through the real binary: a bad diagram exits 3, prints nothing on
 * standard output, reports the corpus' expected first error on standard
 * error, and leaves no file behind for -o (neither for `fdcrun check`).
 */
static void test_fdcrun_refuses(void **state) {
  (void)state;
  static const char *const cases[] = {
      "unknown_block_type.xml", "algebraic_loop.xml", "malformed_xml.xml",
      "include_cycle.xml",      "bad_experiment.xml", "bad_log_signal.xml",
      "wrong_root.xml",         "width_mismatch.xml", "no_driver_subsystem_inport.xml",
  };
  char dir[1024], out[1200], args[3000];
  rt_tmpdir("bad_corpus", dir, sizeof dir);
  snprintf(out, sizeof out, "%s/out.csv", dir);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char path[600], line1[4096], err[300], prefix[700];
    snprintf(path, sizeof path, "%s/%s", CORPUS, cases[i]);
    assert_int_equal(first_line_of(path, line1, sizeof line1), 0);
    expectation ex;
    assert_int_equal(parse_expectation(cases[i], line1, &ex, err, sizeof err), 1);
    expected_prefix(&ex, prefix, sizeof prefix);

    remove(out);
    snprintf(args, sizeof args, "'%s' -o '%s'", path, out);
    rt_run_result r = rt_fdcrun(dir, args);
    if (r.status != 3 || r.out[0] || strncmp(r.err, prefix, strlen(prefix)) != 0)
      fprintf(stderr, "fdcrun %s: exit %d\nstdout: %s\nstderr: %s\n", path, r.status,
              r.out, r.err);
    assert_int_equal(r.status, 3);
    assert_string_equal(r.out, "");
    assert_int_equal(strncmp(r.err, prefix, strlen(prefix)), 0);
    assert_non_null(strstr(r.err, ex.fragment));
    assert_false(rt_exists(out));
    rt_run_free(&r);

    snprintf(args, sizeof args, "check '%s'", path);
    r = rt_fdcrun(dir, args);
    assert_int_equal(r.status, 3);
    assert_string_equal(r.out, "");
    assert_int_equal(strncmp(r.err, prefix, strlen(prefix)), 0);
    rt_run_free(&r);
  }
  rt_rm_rf(dir);
}

static int count_of(const char *text, const char *what) {
  int n = 0;
  for (const char *c = text; (c = strstr(c, what)) != NULL; c += strlen(what))
    n++;
  return n;
}

/*
 * A value with the wrong number of numbers is reported once, at the line
 * the user wrote it on, naming it, on fdcrun's standard error too: an x0
 * of 11 numbers for the Beaver's 12 states (which once gave seven width
 * errors inside lib/beaver.xml), a GM1 of 9 in a data file (once ten
 * errors, none at the data file), a decimal comma (with a hint).
 */
static void test_value_errors_once_at_the_value(void **state) {
  (void)state;
  char dir[1024];
  rt_tmpdir("bad_corpus_once", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(dir, "check " CORPUS "/beaver_x0_short.xml");
  assert_int_equal(r.status, 3);
  assert_int_equal(count_of(r.err, ": error: "), 1);
  assert_non_null(
      strstr(r.err, CORPUS "/beaver_x0_short.xml:11: error: 'x0' has 11 values"));
  rt_run_free(&r);

  r = rt_fdcrun(dir, "check " CORPUS "/beaver_gm1_short.xml");
  assert_int_equal(r.status, 3);
  assert_int_equal(count_of(r.err, ": error: "), 1);
  assert_non_null(
      strstr(r.err, CORPUS "/inc/gm1_nine_values.xml:4: error: parameter 'GM1'"));
  rt_run_free(&r);

  r = rt_fdcrun(dir, "check " CORPUS "/decimal_comma.xml");
  assert_int_equal(r.status, 3);
  assert_int_equal(count_of(r.err, ": error: "), 1);
  assert_non_null(
      strstr(r.err, CORPUS "/decimal_comma.xml:14: note: ',' separates values"));
  rt_run_free(&r);
  rt_rm_rf(dir);
}

/* A diagram or --init file that is not there is a file error, exit 5 (as
   the README's exit codes say), not an invalid diagram. */
static void test_missing_files_exit_5(void **state) {
  (void)state;
  char dir[1024];
  rt_tmpdir("bad_corpus_missing", dir, sizeof dir);
  static const char *const runs[] = {
      CORPUS "/no_such_case.xml",
      "check " CORPUS "/no_such_case.xml",
      "trim " CORPUS "/no_such_case.xml",
      "diagrams/beaver.xml --stop 1 --init " CORPUS "/no_such_op.xml",
  };
  for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
    rt_run_result r = rt_fdcrun(dir, runs[i]);
    if (r.status != 5)
      fprintf(stderr, "fdcrun %s: exit %d: %s\n", runs[i], r.status, r.err);
    assert_int_equal(r.status, 5);
    assert_non_null(strstr(r.err, "no_such_"));
    assert_non_null(strstr(r.err, "cannot open"));
    rt_run_free(&r);
  }
  /* A missing include is a mistake in the diagram: still 3. */
  rt_run_result r = rt_fdcrun(dir, "check " CORPUS "/missing_include.xml");
  assert_int_equal(r.status, 3);
  rt_run_free(&r);
  rt_rm_rf(dir);
}

/* A file of zero bytes cannot carry an expect comment: made here. */
static void test_empty_file(void **state) {
  (void)state;
  char dir[1024], path[1200];
  rt_tmpdir("bad_corpus_empty", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/empty.xml", dir);
  rt_write_file(path, "");
  fdc_diag d;
  fdc_diag_init(&d, NULL);
  assert_null(fdc_model_load(path, NULL, 0, NULL, &d));
  char want[1300];
  snprintf(want, sizeof want, "%s:1: error: Document is empty", path);
  assert_string_equal(d.first, want);
  rt_rm_rf(dir);
}

static void test_missing_file(void **state) {
  (void)state;
  fdc_diag d;
  fdc_diag_init(&d, NULL);
  assert_null(fdc_model_load(CORPUS "/no_such_case.xml", NULL, 0, NULL, &d));
  assert_string_equal(d.first,
                      CORPUS "/no_such_case.xml: error: cannot open: file not found");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_expectation_syntax),
      cmocka_unit_test(test_corpus),
      cmocka_unit_test(test_fdcrun_refuses),
      cmocka_unit_test(test_empty_file),
      cmocka_unit_test(test_missing_file),
      cmocka_unit_test(test_value_errors_once_at_the_value),
      cmocka_unit_test(test_missing_files_exit_5),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
