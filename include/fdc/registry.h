/*
 * fdc/registry.h: the block types fdc knows: those built in (blocks/core,
 * blocks/fdc) and those a program linking libfdc registers itself.
 */
#ifndef FDC_REGISTRY_H
#define FDC_REGISTRY_H

#include <stddef.h>

#include "fdc/block.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The block type called name, or NULL. */
const fdc_block_type *fdc_find_block_type(const char *name);

/* All block types, built-in and registered, sorted by name; *count
   receives their number (NULL and 0 only if the list could not be
   allocated). The list stays valid until the next registration. */
const fdc_block_type *const *fdc_block_types(int *count);

/* The type name closest to name (for "did you mean"), or NULL when
   nothing is reasonably close. */
const char *fdc_nearest_block_type(const char *name);

/* Prints the full description of a type: help text, ports, parameters. */
void fdc_print_block_help(const fdc_block_type *type, void *stdio_file);

/*
 * Adds a block type, so that diagrams loaded afterwards may use it. The
 * type (and everything it points to) must outlive its use; fdc keeps the
 * pointer. Refused (-1, with the reason in err) when the name is that of
 * a built-in or already registered type, or when the type fails
 * fdc_check_block_type. 0 on success.
 */
int fdc_register_block_type(const fdc_block_type *type, char *err, size_t errlen);

/*
 * Checks what a type promises: its name, summary and help text present;
 * port and parameter counts and tables consistent, names unique and
 * legal; widths legal (fixed > 0, 0 for "set by setup", FDC_WIDTH_ANY
 * for inputs, FDC_SAME_AS_INPUT(k) with k < ninputs for outputs);
 * element names as many as a fixed width; parameter shapes legal and
 * defaults that parse to them; an output function; a derivative exactly
 * when it may have states and an update exactly when it may be sampled;
 * the flags consistent with the ports. 0, or -1 with the first broken
 * promise in msg.
 */
int fdc_check_block_type(const fdc_block_type *type, char *msg, size_t len);

#ifdef __cplusplus
}
#endif
#endif
