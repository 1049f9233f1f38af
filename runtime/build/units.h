/*
 * units.h: the unit of every element of a model's signals, as the diagram
 * and its libraries declare them, so that plots, MAT files and the signal
 * catalogue label values in the model's own units (the F-16 of Stevens and
 * Lewis in ft/s and ft, the Beaver in m/s and m) instead of assuming any.
 *
 * A signal's units come from the first of:
 *   1. a units= attribute on a subsystem port it passes through:
 *        <outport name="x" width="12" elements="V alpha ..."
 *                 units="ft/s, rad (x2), rad/s (x3), rad (x3), ft (x3)"/>
 *      one entry for every element, or one for all; "X (xN)" counts N.
 *      A list that does not fit the port's width is an error;
 *   2. the bracketed list at the end of such a port's doc, in the same form
 *      ("state [m/s, rad, rad, rad/s (x3), rad (x3), m (x3)]"); a list that
 *      does not fit is prose, not units, and is passed over, and so is a
 *      single unit after other bracketed text ("speed [RPM], pressure
 *      [inches Hg]" names the units of two elements, not one for both);
 *   3. the same in the doc of the block type's output port.
 * Among several ports of one kind the outermost (fewest dots: the name the
 * user sees) wins. An element none declares has the unit "" (unknown).
 */
#ifndef FDC_UNITS_H
#define FDC_UNITS_H

#include <stddef.h>

#include "diag.h"
#include "model.h"
#include "netlist.h"

enum { FDC_UNIT_LEN = 32 };

/* The units of width elements from a list "u1, u2 (x3), ..." (commas inside
   parentheses do not separate: "kg/(m s)"). Fills units[0 .. width-1] and
   returns 1, or 0 when the list does not fit the width. */
int fdc_units_parse(const char *list, int width, char (*units)[FDC_UNIT_LEN]);

/* The same from the last bracketed list of a doc; 0 when it has none that
   fits. */
int fdc_port_units(const char *doc, int width, char (*units)[FDC_UNIT_LEN]);

/* Sets m's signals' units from the declarations of nl (above). 0, or -1
   after reporting a units= that does not fit its port, or no memory. */
int fdc_model_units(fdc_model *m, const fdc_netlist *nl, fdc_diag *diag);

#endif
