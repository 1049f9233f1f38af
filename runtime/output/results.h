/*
 * results.h: fdcrun's commands and options for results people look at:
 * plots (plot.h), pictures of diagrams (draw.h), the signal catalogue
 * (signals_list.h), MAT files and progress of a run (run_outputs.h).
 * One header for main.c to include.
 */
#ifndef FDC_RESULTS_H
#define FDC_RESULTS_H

#include "draw.h"
#include "plot.h"
#include "run_outputs.h"
#include "signals_list.h"

/* `fdcrun help plot|draw|signals`: prints that command's help and returns
   1, or 0 for another name. */
int fdc_results_help(const char *command);

#endif
