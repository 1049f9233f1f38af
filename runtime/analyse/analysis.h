/*
 * analysis.h: fdcrun's analysis commands (FDC's ACTRIM and ACLIN).
 *
 *   fdcrun trim DIAGRAM.xml [options]   a steady state, written with -o as
 *                                       an operating point for --init
 *   fdcrun lin DIAGRAM.xml [options]    A, B, C, D about an operating point
 *                                       and the modes of A
 *
 * argv[0] is the command's name ("trim", "lin"); the return value is the
 * exit code (fdc/status.h). docs/trim-lin.md describes both.
 */
#ifndef FDC_ANALYSIS_H
#define FDC_ANALYSIS_H

#include "options.h"

int fdc_cmd_trim(int argc, char **argv);
int fdc_cmd_lin(int argc, char **argv);

/* The commands' own option tables (besides fdc_cli_options). */
const fdc_option *fdc_trim_options(void);
const fdc_option *fdc_lin_options(void);

#endif
