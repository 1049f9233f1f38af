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

/* One of the shared options; opt is its spelling, next its value. */
static int shared_set(void *ctx, const char *opt, const char *next) {
  fdc_cli *cli = ctx;
  const char *a = opt;
  if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
    cli->run.output = next;
  } else if (strcmp(a, "--init") == 0) {
    cli->init_file = next;
  } else if (strcmp(a, "--method") == 0) {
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
    if (fdc_plan_parse(next, &cli->plan) != 0) {
      fprintf(stderr, "fdcrun: --plan '%s': write fast or reference\n", next);
      return -1;
    }
  } else if (strcmp(a, "--start") == 0) {
    if (fdc_cli_number(a, next, &cli->run.start) != 0) return -1;
    cli->run.has_start = 1;
  } else if (strcmp(a, "--stop") == 0) {
    if (fdc_cli_number(a, next, &cli->run.stop) != 0) return -1;
    cli->run.has_stop = 1;
  } else if (strcmp(a, "--dt-out") == 0) {
    if (positive(a, next, &cli->run.dt_out) != 0) return -1;
    cli->run.has_dt_out = 1;
  } else if (strcmp(a, "--rtol") == 0) {
    if (positive(a, next, &cli->run.rtol) != 0) return -1;
    cli->run.has_rtol = 1;
  } else if (strcmp(a, "--atol") == 0) {
    if (positive(a, next, &cli->run.atol) != 0) return -1;
    cli->run.has_atol = 1;
  } else if (strcmp(a, "--step") == 0) {
    if (positive(a, next, &cli->run.step) != 0) return -1;
    cli->run.has_step = 1;
  } else if (strcmp(a, "--seed") == 0) {
    if (fdc_seed_parse(next, &cli->run.seed) != 0) {
      fprintf(stderr, "fdcrun: --seed '%s': not an integer from 0 to 2^64 - 1\n", next);
      return -1;
    }
    cli->run.has_seed = 1;
  } else if (strcmp(a, "--set") == 0) {
    if (add_set(cli, next) != 0) return -1;
  } else if (strcmp(a, "--log") == 0) {
    if (push(&cli->logs, &cli->nlogs, next) != 0) return -1;
  } else if (strcmp(a, "-I") == 0) {
    if (push(&cli->lib_dirs, &cli->nlib_dirs, next) != 0) return -1;
  } else if (strcmp(a, "--verbose") == 0) {
    cli->verbose = 1;
  } else {
    return -1; /* not reached: the table and this function agree */
  }
  return 0;
}

const fdc_option fdc_cli_options[] = {
    {"output", 'o', "FILE", "write the output to FILE (default: standard output)",
     shared_set},
    {"start", 0, "T", "start time [s]", shared_set},
    {"stop", 0, "T", "stop time [s]", shared_set},
    {"dt-out", 0, "H", "output interval [s]", shared_set},
    {"method", 0, "M", "erk | implicit | an ARKODE table name", shared_set},
    {"rtol", 0, "R", "relative tolerance", shared_set},
    {"atol", 0, "A", "absolute tolerance", shared_set},
    {"step", 0, "H", "fixed step [s]", shared_set},
    {"seed", 0, "N", "random seed of the noise blocks (integer, default 0)", shared_set},
    {"set", 0, "PATH.PARAM=VALUE", "change a block or subsystem parameter (repeatable)",
     shared_set},
    {"log", 0, "SIGNAL", "log this signal instead of the diagram's log (repeatable)",
     shared_set},
    {"init", 0, "FILE", "start from an operating point written by fdcrun trim",
     shared_set},
    {"plan", 0, "P", "fast (default) | reference", shared_set},
    {NULL, 'I', "DIR", "add DIR to the library path (and allow files there)", shared_set},
    {"verbose", 'v', NULL, "say how many rows, steps and evaluations it took",
     shared_set},
    {NULL, 0, NULL, NULL, NULL},
};

static int take_diagram(void *ctx, const char *arg) {
  fdc_cli *cli = ctx;
  if (!cli->diagram) {
    cli->diagram = arg;
    return 0;
  }
  fprintf(stderr, "fdcrun: more than one diagram given ('%s' and '%s')\n", cli->diagram,
          arg);
  return -1;
}

int fdc_cli_parse(fdc_cli *cli, int argc, char **argv) {
  memset(cli, 0, sizeof *cli);
  return fdc_cli_parse_more(cli, argc, argv);
}

int fdc_cli_parse_more(fdc_cli *cli, int argc, char **argv) {
  fdc_option_group groups[] = {{fdc_cli_options, cli}, {cli->extra, cli->extra_ctx}};
  int rc = fdc_options_parse(cli->command, groups, cli->extra ? 2 : 1, argc, argv,
                             take_diagram, cli);
  if (rc != 0) return rc;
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
