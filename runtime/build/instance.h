/*
 * instance.h: making one block instance from its type and parameter texts.
 * Shared by the diagram builder and by the per-block tests.
 */
#ifndef FDC_INSTANCE_H
#define FDC_INSTANCE_H

#include <stddef.h>

#include "fdc/block.h"

/* Most states one block may declare (a guard against absurd parameters). */
#define FDC_MAX_BLOCK_STATES 100000
/* The widest port, FDC_MAX_WIDTH, is in fdc/block.h: blocks check
   their parameters against it too. */

/* Clears b and fills in what the type's static description says. */
void fdc_block_begin(fdc_block *b, const fdc_block_type *type, const char *path);

/*
 * Index of the parameter called name in type, or -1.
 */
int fdc_param_index(const fdc_block_type *type, const char *name);

/*
 * Parses the default of every parameter for which given[i] is NULL and
 * checks every value's shape. values has type->nparams entries; entries
 * already filled are kept. Returns the index of a required parameter
 * that is missing or of a value of the wrong shape (with a message),
 * or -1 when all is well.
 */
int fdc_params_complete(const fdc_block_type *type, fdc_value *values,
                        const unsigned char *given, char *err, size_t errlen);

/*
 * Runs the type's setup (if any) and checks what it declared: port
 * counts, widths and state count within limits. 0 or -1 (b->message).
 */
int fdc_block_setup(fdc_block *b);

/* Name of input i / output i ("u3" for variadic ports), into buf. */
const char *fdc_input_name(const fdc_block *b, int i, char *buf, size_t len);
const char *fdc_output_name(const fdc_block *b, int i, char *buf, size_t len);

/* Element names of output i as given by the type, or NULL. */
const char *fdc_output_elements(const fdc_block *b, int i);

#endif
