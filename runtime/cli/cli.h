/*
 * cli.h: the options fdcrun's commands share (diagram, -I, --set, --log,
 * experiment overrides, -o, --init), and loading a model with them.
 */
#ifndef FDC_CLI_H
#define FDC_CLI_H

#include "build.h"
#include "options.h"

typedef struct fdc_cli fdc_cli;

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
  fdc_plan_kind plan;      /* --plan */
  const char *command;     /* in messages: "trim"; NULL for the plain run */
  const fdc_option *extra; /* the command's own options, or NULL */
  void *extra_ctx;         /* what their handlers get */
};

/* The shared options (the table behind fdc_cli_parse). */
extern const fdc_option fdc_cli_options[];

/* argv[0] is the command's name. 0: go on; 1: --help was asked for;
   -1: error (printed). fdc_cli_parse clears cli first; fdc_cli_parse_more
   keeps what the caller set (command, extra, extra_ctx). */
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
