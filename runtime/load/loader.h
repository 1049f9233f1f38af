/*
 * loader.h: reading diagram, library and data files safely.
 *
 * Every file is read with a size limit, parsed with libxml2 without
 * network access, DTDs or entity expansion, and validated against the
 * compiled-in schema (docs/fdc.xsd). <include> and <data> pull in further
 * files: href= is relative to the including file and must stay inside an
 * allowed root (the top diagram's directory, or a library directory);
 * lib= is looked up on the library search path. Include cycles and depth
 * are checked. The result is the set of subsystem definitions, named data
 * parameters and the top diagram element, all pointing into the parsed
 * documents (kept alive by the loader).
 */
#ifndef FDC_LOADER_H
#define FDC_LOADER_H

#include <libxml/tree.h>

#include "diag.h"
#include "names.h"

#define FDC_MAX_FILE_BYTES (16L * 1024 * 1024)
/* All the files one diagram reads, together. */
#define FDC_MAX_TOTAL_BYTES   (64L * 1024 * 1024)
#define FDC_MAX_INCLUDE_DEPTH 16
#define FDC_MAX_FILES         256

typedef struct fdc_named_node {
  char *name;
  xmlNode *node;
} fdc_named_node;

typedef struct fdc_loader {
  fdc_diag *diag;
  char **roots; /* directories files may be read from (real paths) */
  int nroots;
  char **lib_dirs; /* search path for lib= */
  int nlib_dirs;
  xmlDoc **docs;
  char **doc_real; /* real path of each document, for cycle checks */
  int ndocs;
  char **stack; /* real paths of the files being included, outermost first */
  int depth;
  fdc_named_node *defs; /* subsystem definitions by type */
  int ndefs;
  fdc_named_node *data; /* data parameters by (prefixed) name */
  int ndata;
  xmlNode *top; /* the <diagram> element */
  long bytes;   /* read so far, against FDC_MAX_TOTAL_BYTES */
  /* &bytes: the tally that each use of a file parameter adds to, through a
     loader that is otherwise read-only once loaded. */
  long *tally;
  fdc_name_index def_ix, data_ix;
} fdc_loader;

/*
 * extra_lib_dirs: directories from -I (searched first, and allowed as roots).
 * Returns 0, or -1 after reporting to diag.
 */
int fdc_loader_load(fdc_loader *l, const char *diagram_path,
                    const char *const *extra_lib_dirs, int nextra, fdc_diag *diag);

/* Parses and validates one stand-alone file (an operating point, say)
   whose root must be `root`. NULL after reporting. Free with xmlFreeDoc. */
xmlDoc *fdc_read_xml_file(const char *path, const char *root, fdc_diag *diag);

void fdc_loader_free(fdc_loader *l);

/* Location of a node, for messages. */
const char *fdc_node_file(const xmlNode *n);
long fdc_node_line(const xmlNode *n);

/* The attribute as a string (owned by the caller, xmlFree) or NULL. */
char *fdc_attr(const xmlNode *n, const char *name);

/* Finds a subsystem definition / data parameter by name, or NULL. */
xmlNode *fdc_loader_find_def(const fdc_loader *l, const char *type);
xmlNode *fdc_loader_find_data(const fdc_loader *l, const char *name);

/*
 * The real path of a file a parameter names (a block's FDC_FILE parameter):
 * name is relative to the directory of base_file, the file its text was
 * written in, and must lie under an allowed root, be a regular file and
 * within FDC_MAX_FILE_BYTES. Each use counts its size toward
 * FDC_MAX_TOTAL_BYTES (every block that names a file reads it, so a data
 * file used by 256 instances of a subsystem counts 256 times). base_file
 * NULL means the user's own command
 * line: relative to the current directory, any directory. Returns a fresh
 * string, or NULL with a message in err.
 */
char *fdc_loader_file_path(const fdc_loader *l, const char *base_file, const char *name,
                           char *err, size_t errlen);

/* The built-in library directories ($FDC_LIB_PATH as it was on the first
   call, installed, source tree); safe from any thread. */
int fdc_default_lib_dirs(const char **dirs, int max);

#endif
