/*
 * outfile.h: writing a result file so that it appears whole or not at
 * all. The file is written under a temporary name in the same directory
 * (so the rename cannot cross file systems) and renamed into place only
 * when every write succeeded; a failure removes the temporary file, and
 * the name the user gave never holds a partial file.
 */
#ifndef FDC_OUTFILE_H
#define FDC_OUTFILE_H

#include <stddef.h>

typedef struct fdc_outfile {
  char *path; /* the name asked for */
  char *tmp;  /* where it is written until fdc_outfile_commit */
} fdc_outfile;

/* Chooses the temporary name (and checks that the directory can be written,
   by creating it empty). 0, or -1 with a message in err. */
int fdc_outfile_begin(fdc_outfile *o, const char *path, char *err, size_t len);

/* Renames the temporary file to the final name. 0, or -1 with err (the
   temporary file removed). */
int fdc_outfile_commit(fdc_outfile *o, char *err, size_t len);

/* Removes the temporary file (after a failure) and frees. Safe after commit. */
void fdc_outfile_abandon(fdc_outfile *o);

/* The extension of path in lower case ("pdf"), or "" (at most 7 letters). */
const char *fdc_file_extension(const char *path, char *buf, size_t len);

/*
 * The format for path by its extension: table lists extension, format
 * pairs and ends with NULL ({"svg", "svgcairo", ..., NULL}). NULL, with
 * "PATH: cannot tell the format: give a name ending in .a, .b" in err, for
 * an extension the table lacks.
 */
const char *fdc_format_for(const char *path, const char *const *table, char *err,
                           size_t len);

#endif
