/*
 * cli.h: the options fdcrun's commands share (diagram, -I, --set, --log,
 * experiment overrides, -o, --init), and loading a model with them.
 */
#ifndef FDC_CLI_H
#define FDC_CLI_H

#include "build.h"

typedef struct fdc_cli fdc_cli;

/*
 * A command's own options: returns how many arguments it took (1 for a
 * flag, 2 for an option with a value), 0 if opt is not its own, or -1
 * after printing an error.
 */
typedef int (*fdc_cli_extra)(void *ctx, const char *opt, const char *arg);

struct fdc_cli {
  const char *diagram;
  const char *init_file;
  fdc_run_overrides run; /* -o, --start, --stop, --dt-out, --method, ... */
  fdc_override *sets;
  int nsets;
  const char **logs;
  int nlogs;
  const char **lib_dirs;
  int nlib_dirs;
  int verbose;
  fdc_plan_kind plan; /* --plan */
  fdc_cli_extra extra;
  void *extra_ctx;
};

/* argv[0] is the command's name. 0: go on; 1: --help was asked for;
   -1: error (printed). fdc_cli_parse clears cli first; fdc_cli_parse_more
   keeps what the caller set (extra, extra_ctx). */
int fdc_cli_parse(fdc_cli *cli, int argc, char **argv);
int fdc_cli_parse_more(fdc_cli *cli, int argc, char **argv);

/* Loads and builds cli->diagram with the options applied (the run
   settings merged into the model's configuration as it is built, the
   operating point of --init applied); NULL after reporting. */
fdc_model *fdc_cli_load(fdc_cli *cli, fdc_diag *diag);

void fdc_cli_free(fdc_cli *cli);

/* Parses a finite number for option opt; prints an error and returns -1. */
int fdc_cli_number(const char *opt, const char *text, double *out);

#endif
