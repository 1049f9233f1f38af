/*
 * signals_list.h: `fdcrun signals DIAGRAM.xml`, the catalogue of every
 * signal a diagram can log: its name (and the other names it has where it
 * passes through subsystem ports), width, element names, units where the
 * ports declare them (units.h: a port's units= or the bracketed list at the
 * end of its doc, "[m/s, rad (x2)]"), and the block that drives it.
 */
#ifndef FDC_SIGNALS_LIST_H
#define FDC_SIGNALS_LIST_H

#include <stdio.h>

#include "loader.h"
#include "model.h"
#include "units.h"

/* Prints the catalogue of m (loaded by l) to out. */
void fdc_print_signals(const fdc_model *m, FILE *out);

/* `fdcrun signals ...`; argv[0] is "signals". Returns the exit code. */
int fdc_cmd_signals(int argc, char **argv);

#endif
