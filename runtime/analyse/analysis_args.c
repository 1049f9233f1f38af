/* analysis_args.c: what fdcrun trim and fdcrun lin share (analysis_args.h). */
#include "analysis_args.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "oppoint.h"

int analysis_need(const char *opt, const char *arg) {
  if (arg) return 0;
  fprintf(stderr, "fdcrun: %s needs a value\n", opt);
  return -1;
}

int analysis_add_words(char ***list, int *n, const char *text) {
  char **w;
  int k = fdc_split_words(text, &w);
  char **grown = realloc(*list, (size_t)(*n + k + 1) * sizeof *grown);
  if (!grown) {
    fdc_words_free(w, k);
    return -1;
  }
  *list = grown;
  for (int i = 0; i < k; i++)
    (*list)[(*n)++] = w[i];
  free(w);
  return 0;
}

/* NAME=VALUE with a number. */
int analysis_parse_assignment(const char *opt, const char *arg, assignment *a) {
  const char *eq = strchr(arg, '=');
  if (!eq || eq == arg) {
    fprintf(stderr, "fdcrun: %s '%s': write %s NAME=VALUE\n", opt, arg, opt);
    return -1;
  }
  a->name = arg;
  a->name_len = (size_t)(eq - arg);
  return fdc_cli_number(opt, eq + 1, &a->value);
}

/* Sets inputs named in assignments; 0, or -1 after a message. */
int analysis_apply_inputs(fdc_model *m, const assignment *a, int n,
                          fdc_input_list *touched) {
  for (int i = 0; i < n; i++) {
    char name[512], err[700];
    snprintf(name, sizeof name, "%.*s", (int)a[i].name_len, a[i].name);
    fdc_input_list l = {0};
    if (fdc_resolve_inputs(m, name, &l, err, sizeof err) != 0) {
      fprintf(stderr, "fdcrun: --input: %s\n", err);
      fdc_input_list_free(&l);
      return -1;
    }
    for (int k = 0; k < l.n; k++) {
      *l.slot[k] = a[i].value;
      if (touched) fdc_resolve_inputs(m, l.name[k], touched, err, sizeof err);
    }
    fdc_input_list_free(&l);
  }
  return 0;
}

/* Loads the diagram with the shared options (-I, --set, --init, ...),
   errors on stderr; NULL after a message. */
/* NULL with *status set to the exit status when the load is refused. */
fdc_model *analysis_load(fdc_cli *cli, int *status) {
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_model *m = fdc_cli_load(cli, &diag);
  if (!m) *status = fdc_diag_status(&diag);
  return m;
}
