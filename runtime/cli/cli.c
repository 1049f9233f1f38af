/* cli.c: shared command-line options of fdcrun (see cli.h). */
#include "cli.h"

#include "number.h"
#include "oppoint.h"
#include "seed.h"
#include "solver.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int fdc_cli_number(const char *opt, const char *text, double *out) {
  char err[300];
  if (fdc_number_parse(text, out, err, sizeof err) != 0) {
    fprintf(stderr, "fdcrun: %s: %s\n", opt, err);
    return -1;
  }
  return 0;
}

static int positive(const char *opt, const char *text, double *out) {
  if (fdc_cli_number(opt, text, out) != 0) return -1;
  if (*out <= 0) {
    fprintf(stderr, "fdcrun: %s must be positive, got %s\n", opt, text);
    return -1;
  }
  return 0;
}

static int out_of_memory(void) {
  fprintf(stderr, "fdcrun: out of memory\n");
  return -1;
}

/* Appends item to a list of strings; 0, or -1 after a message. */
static int push(const char ***list, int *n, const char *item) {
  const char **grown = realloc(*list, (size_t)(*n + 1) * sizeof *grown);
  if (!grown) return out_of_memory();
  *list = grown;
  grown[(*n)++] = item;
  return 0;
}

static int add_set(fdc_cli *cli, const char *text) {
  const char *eq = strchr(text, '=');
  const char *dot = eq ? memchr(text, '.', (size_t)(eq - text)) : NULL;
  if (!eq || !dot || eq == text) {
    fprintf(stderr, "fdcrun: --set '%s': write --set BLOCKPATH.PARAM=VALUE\n", text);
    return -1;
  }
  size_t n = (size_t)(eq - text);
  fdc_override *sets = realloc(cli->sets, (size_t)(cli->nsets + 1) * sizeof *sets);
  char *key = sets ? malloc(n + 1) : NULL;
  if (sets) cli->sets = sets;
  if (!key) return out_of_memory();
  fdc_override *o = &cli->sets[cli->nsets++];
  memcpy(key, text, n);
  key[n] = '\0';
  o->key = key;
  o->value = eq + 1;
  o->used = 0;
  return 0;
}

int fdc_cli_parse(fdc_cli *cli, int argc, char **argv) {
  memset(cli, 0, sizeof *cli);
  return fdc_cli_parse_more(cli, argc, argv);
}

int fdc_cli_parse_more(fdc_cli *cli, int argc, char **argv) {
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *next = i + 1 < argc ? argv[i + 1] : NULL;
    /* --name=VALUE is --name VALUE, for every option of every command. */
    char name[64];
    const char *eq = strncmp(a, "--", 2) == 0 ? strchr(a, '=') : NULL;
    int joined = eq && (size_t)(eq - a) < sizeof name;
    if (joined) {
      snprintf(name, sizeof name, "%.*s", (int)(eq - a), a);
      a = name;
      next = eq + 1;
    }
    int needs = 0;
#define VALUE()                                                                          \
  do {                                                                                   \
    if (!next) {                                                                         \
      fprintf(stderr, "fdcrun: %s needs a value\n", a);                                  \
      return -1;                                                                         \
    }                                                                                    \
    needs = 1;                                                                           \
  } while (0)
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      return 1;
    } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
      VALUE();
      cli->run.output = next;
    } else if (strcmp(a, "--init") == 0) {
      VALUE();
      cli->init_file = next;
    } else if (strcmp(a, "--method") == 0) {
      VALUE();
      /* A method fdc does not know is the command line's fault (exit 2),
         found before the diagram is read. */
      fdc_run_config probe;
      char err[300];
      if (fdc_method_parse(next, &probe, err, sizeof err) != 0) {
        fprintf(stderr, "fdcrun: --method '%s': %s\n", next, err);
        return -1;
      }
      cli->run.method = next;
    } else if (strcmp(a, "--plan") == 0) {
      VALUE();
      if (fdc_plan_parse(next, &cli->plan) != 0) {
        fprintf(stderr, "fdcrun: --plan '%s': write fast or reference\n", next);
        return -1;
      }
    } else if (strcmp(a, "--start") == 0) {
      VALUE();
      if (fdc_cli_number(a, next, &cli->run.start) != 0) return -1;
      cli->run.has_start = 1;
    } else if (strcmp(a, "--stop") == 0) {
      VALUE();
      if (fdc_cli_number(a, next, &cli->run.stop) != 0) return -1;
      cli->run.has_stop = 1;
    } else if (strcmp(a, "--dt-out") == 0) {
      VALUE();
      if (positive(a, next, &cli->run.dt_out) != 0) return -1;
      cli->run.has_dt_out = 1;
    } else if (strcmp(a, "--rtol") == 0) {
      VALUE();
      if (positive(a, next, &cli->run.rtol) != 0) return -1;
      cli->run.has_rtol = 1;
    } else if (strcmp(a, "--atol") == 0) {
      VALUE();
      if (positive(a, next, &cli->run.atol) != 0) return -1;
      cli->run.has_atol = 1;
    } else if (strcmp(a, "--step") == 0) {
      VALUE();
      if (positive(a, next, &cli->run.step) != 0) return -1;
      cli->run.has_step = 1;
    } else if (strcmp(a, "--seed") == 0) {
      VALUE();
      if (fdc_seed_parse(next, &cli->run.seed) != 0) {
        fprintf(stderr, "fdcrun: --seed '%s': not an integer from 0 to 2^64 - 1\n", next);
        return -1;
      }
      cli->run.has_seed = 1;
    } else if (strcmp(a, "--set") == 0) {
      VALUE();
      if (add_set(cli, next) != 0) return -1;
    } else if (strcmp(a, "--log") == 0) {
      VALUE();
      if (push(&cli->logs, &cli->nlogs, next) != 0) return -1;
    } else if (strcmp(a, "-I") == 0) {
      VALUE();
      if (push(&cli->lib_dirs, &cli->nlib_dirs, next) != 0) return -1;
    } else if (strcmp(a, "-v") == 0 || strcmp(a, "--verbose") == 0) {
      cli->verbose = 1;
    } else if (a[0] == '-' && a[1] != '\0') {
      int took = cli->extra ? cli->extra(cli->extra_ctx, a, next) : 0;
      if (took < 0) return -1;
      if (took == 0) {
        fprintf(stderr, "fdcrun: unknown option '%s' (see fdcrun --help)\n", a);
        return -1;
      }
      needs = took - 1; /* 1: it took the value */
    } else if (!cli->diagram) {
      cli->diagram = a;
    } else {
      fprintf(stderr, "fdcrun: more than one diagram given ('%s' and '%s')\n",
              cli->diagram, a);
      return -1;
    }
    if (joined && !needs) {
      fprintf(stderr, "fdcrun: %s takes no value\n", a);
      return -1;
    }
    if (!joined) i += needs;
#undef VALUE
  }
  if (!cli->diagram) {
    fprintf(stderr, "fdcrun: no diagram given (see fdcrun --help)\n");
    return -1;
  }
  return 0;
}

fdc_model *fdc_cli_load(fdc_cli *cli, fdc_diag *diag) {
  fdc_build_options opt = {cli->sets,  cli->nsets, cli->logs,
                           cli->nlogs, cli->plan,  &cli->run};
  fdc_model *m = fdc_model_load(cli->diagram, cli->lib_dirs, cli->nlib_dirs, &opt, diag);
  if (m && cli->init_file && fdc_oppoint_apply(m, cli->init_file, diag) != 0) {
    fdc_model_free(m);
    return NULL;
  }
  return m;
}

void fdc_cli_free(fdc_cli *cli) {
  for (int i = 0; i < cli->nsets; i++)
    free((char *)cli->sets[i].key);
  free(cli->sets);
  free(cli->logs);
  free(cli->lib_dirs);
  memset(cli, 0, sizeof *cli);
}
