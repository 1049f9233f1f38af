/*
 * signals_list.h: `fdcrun signals DIAGRAM.xml`, the catalogue of every
 * signal a diagram can log: its name (and the other names it has where it
 * passes through subsystem ports), width, element names, units where the
 * ports declare them (the bracketed list at the end of a port's doc,
 * "[m/s, rad (x2)]"), and the block that drives it.
 */
#ifndef FDC_SIGNALS_LIST_H
#define FDC_SIGNALS_LIST_H

#include <stdio.h>

#include "loader.h"
#include "model.h"

/*
 * The unit of each of a port's width elements from its doc's last
 * bracketed list (one entry for all, or one per element; "X (xN)" counts
 * N). Fills units[0 .. width-1] and returns 1,
 * or 0 when the doc declares none that fit the width.
 */
int fdc_port_units(const char *doc, int width, char (*units)[32]);

/* Prints the catalogue of m (loaded by l) to out. */
void fdc_print_signals(const fdc_loader *l, const fdc_model *m, FILE *out);

/* `fdcrun signals ...`; argv[0] is "signals". Returns the exit code. */
int fdc_cmd_signals(int argc, char **argv);

#endif
