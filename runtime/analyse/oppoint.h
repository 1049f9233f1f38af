/*
 * oppoint.h: operating points: their variables found by name, and their
 * files (FDC's xinco/uinco) read and written, as fdcrun trim writes them
 * and fdcrun --init and fdcrun lin read them.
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

#include <stddef.h>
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

/* ---- variables by name ------------------------------------------------------ */
/*
 * The variables of an operating point, found by name, for the
 * analysis commands (fdcrun trim, fdcrun lin).
 *
 * States are named as `fdcrun check` lists them. Inputs are elements of
 * Constant blocks (uaero.y.de), a whole Constant output (uaero.y: every
 * element), or a bare element name that is unique among the Constant
 * blocks at the top level of the diagram (de).
 *
 * The flight-condition states (V alpha beta p q r psi theta phi, and xe ye
 * H where present) are found by element name: PREFIX.V, PREFIX.alpha, ...
 * for a given PREFIX (a signal such as beaver.x), or, without one, the one
 * prefix for which all nine of V .. phi are states.
 */

enum {
  FDC_FL_V,
  FDC_FL_ALPHA,
  FDC_FL_BETA,
  FDC_FL_P,
  FDC_FL_Q,
  FDC_FL_R,
  FDC_FL_PSI,
  FDC_FL_THETA,
  FDC_FL_PHI,
  FDC_FL_XE,
  FDC_FL_YE,
  FDC_FL_H,
  FDC_FL_COUNT,
  FDC_FL_REQUIRED = FDC_FL_PHI + 1 /* V .. phi must all be there */
};

/* "V", "alpha", ... in the order above. */
extern const char *const fdc_flight_element[FDC_FL_COUNT];

typedef struct fdc_flight {
  int found;             /* 1 when the flight states were found */
  char prefix[256];      /* e.g. "beaver.x" */
  int idx[FDC_FL_COUNT]; /* state index of each, -1 if absent */
} fdc_flight;

/*
 * Finds the flight-condition states. prefix NULL: searched for, and
 * fl->found = 0 (return 0) when the diagram has none; an ambiguous search
 * is an error. With a prefix every one of V .. phi must exist. 0, or -1
 * with err.
 */
int fdc_flight_find(const fdc_model *m, const char *prefix, fdc_flight *fl, char *err,
                    size_t len);

/* The flight role (FDC_FL_*) of state i, or -1. */
int fdc_flight_role(const fdc_flight *fl, int i);

/*
 * A state by name: the full name, PREFIX.NAME for the flight prefix, or a
 * unique state whose name ends in ".NAME". Index, or with err -2 when
 * several states end in ".NAME", -1 when none has the name.
 */
int fdc_resolve_state(const fdc_model *m, const fdc_flight *fl, const char *name,
                      char *err, size_t len);

/*
 * Element e of signal s as an input: a pointer into the parameter that the
 * signal is (output 0 of a type flagged FDC_OUTPUT_IS_PARAMETER: a
 * Constant), or NULL when the signal is computed or e is not an element.
 */
double *fdc_input_element(fdc_model *m, int s, int e);

/* Inputs: Constant elements, each a slot inside the block's parameter. */
typedef struct fdc_input_list {
  int n;
  double **slot;
  char **name; /* display names: uaero.y.de */
} fdc_input_list;

/* Appends the element(s) that name stands for; 0, or -1 with err. */
int fdc_resolve_inputs(fdc_model *m, const char *name, fdc_input_list *list, char *err,
                       size_t len);

/* Every element of every Constant block at the top level of the diagram. */
int fdc_top_inputs(fdc_model *m, fdc_input_list *list);

/* Index in list of the entry using slot, or -1. */
int fdc_input_list_find(const fdc_input_list *list, const double *slot);

void fdc_input_list_free(fdc_input_list *list);

/*
 * Splits a list written "a,b c" into words. Returns the count; *words is
 * a malloc'd array of malloc'd strings (free with fdc_words_free).
 */
int fdc_split_words(const char *text, char ***words);
void fdc_words_free(char **words, int n);

/*
 * Writes m's operating point (its x0 and the inputs: every element of the
 * top-level Constant blocks and any other in extra) as an <operating-point>
 * file, values with 17 significant digits, through libxml2's writer (which
 * escapes what needs escaping). notes: name, text pairs ending with NULL.
 * 0, or -1 (errno set).
 */
int fdc_oppoint_write(fdc_model *m, const char *path, const char *diagram,
                      const fdc_input_list *extra, const char *const *notes);

#endif
