/* registry_table.h: the generated table of built-in block types. */
#ifndef FDC_REGISTRY_TABLE_H
#define FDC_REGISTRY_TABLE_H

#include "fdc/block.h"

typedef struct fdc_registry_entry {
  const fdc_block_type *type;
  const char *help;
} fdc_registry_entry;

/* Sorted by type name (the generator sorts the block file names). */
extern const fdc_registry_entry fdc_registry_table[];
extern const int fdc_registry_count;

/* The help text of a type: its own, or its built-in file's comment ("" if
   neither). */
const char *fdc_block_type_help(const fdc_block_type *type);

#endif
