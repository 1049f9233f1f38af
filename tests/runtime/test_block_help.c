/*
 * Block help has one source for ports and parameters: for every
 * registered type, the names `fdcrun help <Type>` lists under Inputs,
 * Outputs and Parameters are the type's own tables, in order, and the
 * prose above them carries no port or parameter list of its own (the
 * "Ports" and "Parameters" paragraphs of the block files' comments).
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"

static char *help_of(const fdc_block_type *t) {
  FILE *f = tmpfile();
  assert_non_null(f);
  fdc_print_block_help(t, f);
  long len = ftell(f);
  assert_true(len > 0);
  rewind(f);
  char *text = malloc((size_t)len + 1);
  assert_non_null(text);
  assert_int_equal(fread(text, 1, (size_t)len, f), (size_t)len);
  text[len] = '\0';
  fclose(f);
  return text;
}

/* The names listed under the heading (the lines indented by exactly two
   spaces up to the next heading), compared with want[0..n). */
static void check_section(const char *type, const char *help, const char *heading,
                          const char *const *want, int n) {
  const char *s = strstr(help, heading);
  if (!s) fail_msg("%s: no '%s' in its help", type, heading);
  s += strlen(heading);
  int i = 0;
  while (*s == ' ') {
    const char *eol = strchr(s, '\n');
    if (s[1] == ' ' && s[2] != ' ' && strncmp(s + 2, "(none)", 6) != 0) {
      size_t w = strcspn(s + 2, " \n");
      char name[80];
      snprintf(name, sizeof name, "%.*s", (int)w, s + 2);
      char *dots = strstr(name, "1..N"); /* a variadic port's suffix */
      if (dots) *dots = '\0';
      if (i >= n) fail_msg("%s: %s lists '%s' beyond the table", type, heading, name);
      if (strcmp(name, want[i]) != 0)
        fail_msg("%s: %s lists '%s', the table has '%s'", type, heading, name, want[i]);
      i++;
    }
    s = eol ? eol + 1 : s + strlen(s);
  }
  if (i != n) fail_msg("%s: %s lists %d names, the table has %d", type, heading, i, n);
}

static void test_listings_are_the_tables(void **state) {
  (void)state;
  int count = 0;
  const fdc_block_type *const *types = fdc_block_types(&count);
  assert_true(count > 50); /* blocks/core and blocks/fdc hold 60 files */
  for (int k = 0; k < count; k++) {
    const fdc_block_type *t = types[k];
    char *help = help_of(t);
    const char *names[256];
    assert_true(t->ninputs < 256 && t->noutputs < 256 && t->nparams < 256);
    for (int i = 0; i < t->ninputs; i++)
      names[i] = t->inputs[i].name;
    check_section(t->name, help, "\nInputs:\n", names, t->ninputs);
    for (int i = 0; i < t->noutputs; i++)
      names[i] = t->outputs[i].name;
    check_section(t->name, help, "\nOutputs:\n", names, t->noutputs);
    for (int i = 0; i < t->nparams; i++)
      names[i] = t->params[i].name;
    check_section(t->name, help, "\nParameters:\n", names, t->nparams);
    /* The prose, before the generated listing, lists nothing itself. */
    const char *listing = strstr(help, "\nInputs:\n");
    size_t prose = (size_t)(listing - help);
    for (const char *p = help; p && (size_t)(p - help) < prose; p = strchr(p + 1, '\n')) {
      const char *line = *p == '\n' ? p + 1 : p;
      if (strncmp(line, "Ports\n", 6) == 0 || strncmp(line, "Parameters\n", 11) == 0 ||
          strncmp(line, "Parameters (", 12) == 0)
        fail_msg("%s: its prose has a listing of its own at '%.20s'", t->name, line);
    }
    free(help);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_listings_are_the_tables),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
