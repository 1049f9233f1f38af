/*
 * fdc/registry.h: the table of block types built into fdc.
 */
#ifndef FDC_REGISTRY_H
#define FDC_REGISTRY_H

#include "fdc/block.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The block type called name, or NULL. */
const fdc_block_type *fdc_find_block_type(const char *name);

/* All block types, sorted by name; *count receives their number (NULL and
   0 only if the list could not be allocated). */
const fdc_block_type *const *fdc_block_types(int *count);

/* The registered type name closest to name (for "did you mean"), or NULL
   when nothing is reasonably close. */
const char *fdc_nearest_block_type(const char *name);

/* Prints the full description of a type: header comment, ports, parameters. */
void fdc_print_block_help(const fdc_block_type *type, void *stdio_file);

#ifdef __cplusplus
}
#endif
#endif
