/*
 * The command-line parser: every option of every command's real table is
 * taken the same way as `--opt=VALUE` and as `--opt VALUE` (and a flag
 * refuses a value); an unknown option is answered with the nearest name
 * and exit 2; a missing value is exit 2 with a clear message.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "analysis.h"
#include "cli.h"
#include "draw.h"
#include "run_outputs.h"

/* What the recording handler saw: the spelling and value of each call. */
typedef struct record {
  int calls;
  char opt[80];
  char arg[80];
  int had_arg;
} record;

static int remember(void *ctx, const char *opt, const char *arg) {
  record *r = ctx;
  r->calls++;
  snprintf(r->opt, sizeof r->opt, "%s", opt);
  r->had_arg = arg != NULL;
  snprintf(r->arg, sizeof r->arg, "%s", arg ? arg : "");
  return 0;
}

static int positional(void *ctx, const char *arg) {
  (void)arg;
  (*(int *)ctx)++;
  return 0;
}

/* Parses argv (NULL-terminated) against one entry of a table, its handler
   replaced by the recorder. Returns what the parser returned. */
static int parse_one(const fdc_option *entry, record *r, int *npos, char **argv) {
  fdc_option copy[2] = {*entry, {NULL, 0, NULL, NULL, NULL}};
  copy[0].set = remember;
  memset(r, 0, sizeof *r);
  *npos = 0;
  int argc = 0;
  while (argv[argc])
    argc++;
  fdc_option_group g = {copy, r};
  return fdc_options_parse("test", &g, 1, argc, argv, positional, npos);
}

static void check_table(const fdc_option *table) {
  int n = fdc_options_count(table);
  assert_true(n > 0);
  for (int i = 0; i < n; i++) {
    const fdc_option *o = &table[i];
    record r;
    int npos;
    char name[80], joined[120];
    snprintf(name, sizeof name, "--%s", o->name ? o->name : "");
    if (o->name && o->value) {
      snprintf(joined, sizeof joined, "--%s=4.5", o->name);
      char *a1[] = {"cmd", "d.xml", joined, NULL};
      assert_int_equal(parse_one(o, &r, &npos, a1), 0);
      assert_int_equal(r.calls, 1);
      assert_string_equal(r.opt, name);
      assert_true(r.had_arg);
      assert_string_equal(r.arg, "4.5");
      assert_int_equal(npos, 1);
      char *a2[] = {"cmd", name, "4.5", "d.xml", NULL};
      assert_int_equal(parse_one(o, &r, &npos, a2), 0);
      assert_int_equal(r.calls, 1);
      assert_string_equal(r.opt, name);
      assert_string_equal(r.arg, "4.5");
      assert_int_equal(npos, 1); /* the value is not taken for the diagram */
      /* a value that looks like an option is still the value */
      char *a3[] = {"cmd", name, "-3", NULL};
      assert_int_equal(parse_one(o, &r, &npos, a3), 0);
      assert_string_equal(r.arg, "-3");
      char *a4[] = {"cmd", "d.xml", name, NULL};
      assert_int_equal(parse_one(o, &r, &npos, a4), -1);
      assert_int_equal(r.calls, 0);
    } else if (o->name) {
      char *a1[] = {"cmd", name, "d.xml", NULL};
      assert_int_equal(parse_one(o, &r, &npos, a1), 0);
      assert_int_equal(r.calls, 1);
      assert_false(r.had_arg);
      assert_int_equal(npos, 1);
      snprintf(joined, sizeof joined, "--%s=1", o->name);
      char *a2[] = {"cmd", joined, NULL};
      assert_int_equal(parse_one(o, &r, &npos, a2), -1);
      assert_int_equal(r.calls, 0);
    }
    if (o->letter) {
      char letter[3] = {'-', o->letter, '\0'};
      char *a1[] = {"cmd", letter, o->value ? "4.5" : "d.xml", NULL};
      assert_int_equal(parse_one(o, &r, &npos, a1), 0);
      assert_int_equal(r.calls, 1);
      assert_string_equal(r.arg, o->value ? "4.5" : "");
    }
    /* A prefix is not the name (getopt_long alone would take it). */
    if (o->name && strlen(o->name) > 2) {
      snprintf(joined, sizeof joined, "--%.*s", (int)strlen(o->name) - 1, o->name);
      char *a1[] = {"cmd", joined, "4.5", NULL};
      assert_int_equal(parse_one(o, &r, &npos, a1), -1);
      assert_int_equal(r.calls, 0);
    }
  }
}

static void every_table_takes_both_spellings(void **state) {
  (void)state;
  check_table(fdc_cli_options);
  check_table(fdc_run_outputs_options);
  check_table(fdc_trim_options());
  check_table(fdc_lin_options());
  check_table(fdc_draw_options());
}

/* Runs fdcrun with args (a shell word list); its standard error (or its
   standard output, with want_stdout) and exit. */
static char *run_fdcrun_for(const char *args, int *status, int want_stdout) {
  char cmd[1024];
  const char *err = FDC_BINARY_DIR "/test_options.err";
  if (want_stdout)
    snprintf(cmd, sizeof cmd, "%s %s >%s 2>/dev/null", FDCRUN, args, err);
  else
    snprintf(cmd, sizeof cmd, "%s %s >/dev/null 2>%s", FDCRUN, args, err);
  int rc = system(cmd);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  FILE *f = fopen(err, "r");
  assert_non_null(f);
  static char text[16384];
  size_t n = fread(text, 1, sizeof text - 1, f);
  text[n] = '\0';
  fclose(f);
  remove(err);
  return text;
}

static char *run_fdcrun(const char *args, int *status) {
  return run_fdcrun_for(args, status, 0);
}

/* Every option of the table is in the command's --help (as --name, or
   -L when it has a short letter). */
static void help_lists(const char *args, const fdc_option *table) {
  int status;
  const char *help = run_fdcrun_for(args, &status, 1);
  assert_int_equal(status, 0);
  for (int i = 0; i < fdc_options_count(table); i++) {
    char spelled[80];
    if (table[i].letter)
      snprintf(spelled, sizeof spelled, "-%c", table[i].letter);
    else
      snprintf(spelled, sizeof spelled, "--%s", table[i].name);
    if (!strstr(help, spelled))
      fail_msg("fdcrun %s: %s is not in the help", args, spelled);
  }
}

static void help_lists_every_option(void **state) {
  (void)state;
  help_lists("--help", fdc_cli_options);
  help_lists("--help", fdc_run_outputs_options);
  help_lists("trim --help", fdc_trim_options());
  help_lists("lin --help", fdc_lin_options());
  help_lists("draw --help", fdc_draw_options());
}

#define D FDC_SOURCE_DIR "/diagrams/beaver.xml"

static void unknown_options_get_the_nearest_name(void **state) {
  (void)state;
  static const struct {
    const char *args, *message;
  } cases[] = {
      {D " --stpo 10", "fdcrun: unknown option '--stpo' (did you mean '--stop'?)"},
      {D " --stpo=10", "fdcrun: unknown option '--stpo' (did you mean '--stop'?)"},
      {D " --qiuet", "fdcrun: unknown option '--qiuet' (did you mean '--quiet'?)"},
      {"check " D " --sett a.b=1",
       "fdcrun: unknown option '--sett' (did you mean '--set'?)"},
      {"trim " D " --kidn level",
       "fdcrun: unknown option '--kidn' (did you mean '--kind'?)"},
      {"trim " D " --clim-rate 1",
       "fdcrun: unknown option '--clim-rate' (did you mean '--climb-rate'?)"},
      {"lin " D " --longg", "fdcrun: unknown option '--longg' (did you mean '--long'?)"},
      {"lin " D " --perturbb 1e-6",
       "fdcrun: unknown option '--perturbb' (did you mean '--perturb'?)"},
      {"draw " D " --dept 1",
       "fdcrun: unknown option '--dept' (did you mean '--depth'?)"},
      {D " --zzzzzz", "fdcrun: unknown option '--zzzzzz' (see fdcrun --help)"},
      {"trim " D " --zzzzzz",
       "fdcrun: unknown option '--zzzzzz' (see fdcrun trim --help)"},
      /* missing values and values given to flags */
      {D " --stop", "fdcrun: --stop needs a value"},
      {"trim " D " --V", "fdcrun: --V needs a value"},
      {"lin " D " --long=yes", "fdcrun: --long takes no value"},
      {D " -o", "fdcrun: -o needs a value"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    int status;
    const char *err = run_fdcrun(cases[i].args, &status);
    if (!strstr(err, cases[i].message))
      fail_msg("fdcrun %s: wanted '%s', got '%s'", cases[i].args, cases[i].message, err);
    assert_int_equal(status, 2);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(every_table_takes_both_spellings),
      cmocka_unit_test(unknown_options_get_the_nearest_name),
      cmocka_unit_test(help_lists_every_option),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
