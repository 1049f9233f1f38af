/*
 * fdcrun: the command line of fdc.
 *
 *   fdcrun DIAGRAM.xml [options]     run it, write CSV
 *   fdcrun check DIAGRAM.xml         validate, print the evaluation order
 *   fdcrun trim ... / fdcrun lin ... steady states and linear models
 *   fdcrun blocks | help TYPE        the block library
 *
 * Exit codes are those of fdc/status.h (see `fdcrun --help`).
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis.h"
#include "batch.h"
#include "build.h"
#include "cli.h"
#include "csvout.h"
#include "fdc/registry.h"
#include "fdc/status.h"
#include "results.h"
#include "signals.h"
#include "solver.h"

static const char usage[] =
    "usage: fdcrun DIAGRAM.xml [options]      run a diagram, write its signals as CSV\n"
    "       fdcrun check DIAGRAM.xml [-I DIR]  validate; print the evaluation order\n"
    "       fdcrun trim DIAGRAM.xml [options]  find a steady state (fdcrun trim --help)\n"
    "       fdcrun lin DIAGRAM.xml [options]   linear model and modes (fdcrun lin "
    "--help)\n"
    "       fdcrun plot RUN.csv... -o FILE     plot runs (fdcrun plot --help)\n"
    "       fdcrun draw DIAGRAM.xml -o FILE    a picture of the diagram (draw --help)\n"
    "       fdcrun signals DIAGRAM.xml         every signal that can be logged\n"
    "       fdcrun batch PLAN.xml [options]    many cases on every core (fdcrun batch "
    "--help)\n"
    "       fdcrun blocks                      list the block types\n"
    "       fdcrun help TYPE                   describe a block type (or: help trim, "
    "help lin)\n"
    "       fdcrun --help | --version\n"
    "\n"
    "options for a run (an option's value may also be written --option=VALUE):\n"
    "  -o FILE            write the CSV to FILE (default: standard output)\n"
    "  --start T          start time [s]          --stop T      stop time [s]\n"
    "  --dt-out H         output interval [s]\n"
    "  --method M         erk | implicit | an ARKODE table name\n"
    "  --rtol R --atol A  tolerances              --step H      fixed step [s]\n"
    "  --seed N           random seed of the noise blocks (integer, default 0)\n"
    "  --set PATH.PARAM=VALUE   change a block or subsystem parameter (repeatable)\n"
    "  --log SIGNAL       log this signal instead of the diagram's log (repeatable)\n"
    "  --init FILE        start from an operating point written by fdcrun trim\n"
    "  --plan P           fast (default) | reference: every block called, every\n"
    "                     signal in its own buffer (the same results, slower)\n"
    "  -I DIR             add DIR to the library path (and allow files there)\n"
    "  --plot FILE        plot the run (FDC's standard panels) as PDF, SVG or PNG\n"
    "  --quiet            no progress line (shown on a terminal for runs over 1 s)\n"
    "  -v, --verbose      after a run, say how many rows, steps and evaluations it took\n"
    "  (-o FILE.mat writes a MAT file for MATLAB, Octave and scipy instead of CSV)\n"
    "  --mat73            the MAT file as MAT 7.3 (HDF5), written as the run goes\n"
    "\n"
    "exit codes: 0 success (or a stop condition reached), 2 bad command line,\n"
    "  3 invalid diagram, 4 simulation failed (output kept up to the failure),\n"
    "  5 input/output error, 6 no steady state found, 7 interrupted (output kept),\n"
    "  8 out of memory; a stop condition may set its own code.\n";

static int cmd_blocks(void) {
  int n;
  const fdc_block_type *const *types = fdc_block_types(&n);
  if (!types) {
    fprintf(stderr, "fdcrun: out of memory\n");
    return FDC_ERR_MEMORY;
  }
  for (int i = 0; i < n; i++)
    printf("%-12s %s\n", types[i]->name, types[i]->summary);
  return FDC_OK;
}

static int cmd_help(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "fdcrun: help needs a block type (see fdcrun blocks)\n");
    return FDC_ERR_USAGE;
  }
  /* The commands have help pages too: `fdcrun help trim` = `fdcrun trim --help`. */
  if (strcmp(argv[2], "trim") == 0 || strcmp(argv[2], "lin") == 0) {
    char *args[] = {argv[2], "--help", NULL};
    return strcmp(argv[2], "trim") == 0 ? fdc_cmd_trim(2, args) : fdc_cmd_lin(2, args);
  }
  if (fdc_results_help(argv[2])) return FDC_OK;
  const fdc_block_type *t = fdc_find_block_type(argv[2]);
  if (!t) {
    const char *near = fdc_nearest_block_type(argv[2]);
    if (near)
      fprintf(stderr, "fdcrun: no block type '%s' (did you mean '%s'?)\n", argv[2], near);
    else
      fprintf(stderr, "fdcrun: no block type '%s' (see fdcrun blocks)\n", argv[2]);
    return FDC_ERR_USAGE;
  }
  fdc_print_block_help(t, stdout);
  return FDC_OK;
}

static int cmd_check(fdc_cli *cli) {
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_model *m = fdc_cli_load(cli, &diag);
  if (!m) return fdc_diag_status(&diag);
  printf("%s: %d blocks, %d states, %d signals; no algebraic loop\n", cli->diagram,
         m->nblocks, m->nx, m->nsignals);
  printf("evaluation order:\n");
  for (int k = 0; k < m->nblocks; k++) {
    const fdc_model_block *mb = &m->blocks[m->order[k]];
    printf("  %3d  %-40s %s\n", k + 1, mb->path, mb->b.type->name);
  }
  if (m->nx > 0) {
    printf("states:\n");
    for (int i = 0; i < m->nx; i++)
      printf("  %3d  %s\n", i + 1, m->state_names[i]);
  }
  fdc_model_free(m);
  return FDC_OK;
}

static int cmd_run(fdc_cli *cli) {
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_model *m = fdc_cli_load(cli, &diag);
  if (!m) return fdc_diag_status(&diag);
  const char *path = m->run.output; /* -o, in the run's configuration */
  /* The output file is opened only once the diagram is known to be good, so
     a bad diagram never leaves a misleading file behind. */
  FILE *out = stdout;
  fdc_run_outputs *extras = cli->extra_ctx;
  int to_csv = !fdc_run_outputs_claims(path);
  if (to_csv && path && strcmp(path, "-") != 0) {
    out = fopen(path, "w");
    if (!out) {
      fprintf(stderr, "fdcrun: %s: cannot write: %s\n", path, strerror(errno));
      fdc_model_free(m);
      return FDC_ERR_IO;
    }
  }
  fdc_signals_catch();

  fdc_csv csv;
  fdc_csv_init(&csv, out);
  fdc_sink sink = {fdc_csv_begin, fdc_csv_row, &csv};
  const fdc_sink *run_sink = fdc_run_outputs_begin(
      extras, m, cli->diagram, cli->run.output, to_csv ? &sink : NULL);
  if (!run_sink) {
    if (out != stdout) fclose(out);
    fdc_model_free(m);
    return FDC_ERR_IO;
  }
  fdc_run_result res;
  fdc_simulate(m, NULL, run_sink, &fdc_signal_caught, &res);
  int failed = fdc_csv_finish(&csv);
  if ((out != stdout ? fclose(out) : fflush(out)) != 0 && !failed) {
    csv.err = errno;
    failed = 1;
  }
  int code = res.exit_code;
  if (res.message[0]) fprintf(stderr, res.located ? "%s\n" : "fdcrun: %s\n", res.message);
  if (failed) {
    /* Never a silent success. A file is cut back to its last whole row,
       so that what is there can be read. */
    const char *name = out == stdout ? "standard output" : path;
    struct stat st;
    int cut_short = out != stdout && stat(path, &st) == 0 && S_ISREG(st.st_mode) &&
                    (csv.complete < 0 || truncate(path, (off_t)csv.complete) != 0);
    fprintf(stderr, "fdcrun: %s: write failed: %s; %ld complete row%s written%s\n", name,
            strerror(csv.err ? csv.err : EIO), csv.rows, csv.rows == 1 ? "" : "s",
            cut_short ? " (the last may be cut short)" : "");
    code = FDC_ERR_IO;
  }
  code = fdc_run_outputs_finish(extras, m, code);
  if (cli->verbose)
    fprintf(stderr, "fdcrun: %ld rows, %ld steps, %ld right-hand-side evaluations\n",
            res.rows, res.steps, res.rhs_evals);
  fdc_model_free(m);
  return code;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fputs(usage, stderr);
    return FDC_ERR_USAGE;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
    fputs(usage, stdout);
    return FDC_OK;
  }
  if (strcmp(cmd, "--version") == 0) {
    printf("fdcrun (fdc) %s\n", FDC_VERSION);
    return FDC_OK;
  }
  fdc_signals_file_limit();
  if (strcmp(cmd, "blocks") == 0) return cmd_blocks();
  if (strcmp(cmd, "help") == 0) return cmd_help(argc, argv);
  if (strcmp(cmd, "trim") == 0) return fdc_cmd_trim(argc - 1, argv + 1);
  if (strcmp(cmd, "lin") == 0) return fdc_cmd_lin(argc - 1, argv + 1);
  if (strcmp(cmd, "plot") == 0) return fdc_cmd_plot(argc - 1, argv + 1);
  if (strcmp(cmd, "draw") == 0) return fdc_cmd_draw(argc - 1, argv + 1);
  if (strcmp(cmd, "signals") == 0) return fdc_cmd_signals(argc - 1, argv + 1);
  if (strcmp(cmd, "batch") == 0) return fdc_cmd_batch(argc - 1, argv + 1);

  fdc_cli cli;
  int check = strcmp(cmd, "check") == 0;
  fdc_run_outputs extras;
  memset(&extras, 0, sizeof extras);
  memset(&cli, 0, sizeof cli);
  cli.extra = check ? NULL : fdc_run_outputs_options;
  cli.command = check ? "check" : NULL;
  cli.extra_ctx = &extras;
  int rc = fdc_cli_parse_more(&cli, check ? argc - 1 : argc, check ? argv + 1 : argv);
  if (rc != 0) {
    if (rc > 0) fputs(usage, stdout);
    fdc_cli_free(&cli);
    return rc < 0 ? FDC_ERR_USAGE : FDC_OK;
  }
  int status = check ? cmd_check(&cli) : cmd_run(&cli);
  fdc_cli_free(&cli);
  return status;
}
