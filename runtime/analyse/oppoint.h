/*
 * oppoint.h: operating-point files (FDC's xinco/uinco): states and inputs
 * by name, as fdcrun trim writes them and fdcrun --init reads them.
 *
 *   <operating-point diagram="diagrams/beaver.xml">
 *     <state name="ac.x.V" value="35"/>
 *     <input name="uaero.y.de" value="-0.1087"/>
 *   </operating-point>
 *
 * A state is named as in `fdcrun check`; an input is an element of a
 * Constant block's output.
 */
#ifndef FDC_OPPOINT_H
#define FDC_OPPOINT_H

#include <stdio.h>

#include "diag.h"
#include "model.h"

/* Sets m's initial states and Constant values from the file. */
int fdc_oppoint_apply(fdc_model *m, const char *path, fdc_diag *diag);

/*
 * Finds the Constant block element an input name stands for: *value
 * points at the number inside the block's parameter. -1 if the name is
 * not an element of a Constant's output.
 */
int fdc_input_slot(fdc_model *m, const char *name, double **value, char *err, size_t len);

#endif
