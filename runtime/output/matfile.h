/*
 * matfile.h: MATLAB/Octave MAT files (libmatio, MAT 5 format, which
 * MATLAB, Octave and scipy.io.loadmat all read).
 *
 * A run's log: `time` (N x 1) and one N x w variable per logged signal,
 * named after it (beaver.x -> beaver_x), with a companion cell array
 * <name>_names of its column names as the CSV header writes them.
 *
 * Rows are not held in memory: each row goes, as the run makes it, to an
 * unnamed temporary spool file (tmpfile: removed however the process ends). A MAT 5
 * variable is one contiguous element whose size is in its header, so none can be written
 * before the run's last row is known (a stop condition or an interruption ends it early),
 * and libmatio cannot write a MAT 5 variable in parts (its
 * Mat_VarWriteInfo/Mat_VarWriteData are for MAT 7.3 only). MAT 7.3 could
 * be appended to (HDF5 extendible datasets) but scipy.io.loadmat cannot
 * read it. So when the run ends, the variables are written one at a time
 * from the spool: at most one signal's columns are in memory at once.
 *
 * With v73 (fdcrun --mat73) the file is MAT 7.3 instead (HDF5, read by
 * MATLAB, Octave and h5py, not by scipy.io.loadmat), written as the run
 * goes: every 1024 rows are appended to each variable, an HDF5 dataset
 * that grows along time (libmatio's Mat_VarWriteAppend), so no spool is
 * needed and an interrupted run's file holds what was appended.
 */
#ifndef FDC_MATFILE_H
#define FDC_MATFILE_H

#include <stdio.h>

#include "lin.h"
#include "model.h"
#include "outfile.h"

typedef struct fdc_mat {
  fdc_outfile file;
  int v73;
  FILE *spool; /* MAT 5: rows of doubles: time, then every logged column */
  struct _mat_t *f;
  char (*names)[64];     /* the variables: time, then one per log item */
  double *chunk, *block; /* MAT 7.3: rows not yet appended, and a variable's share */
  long chunk_rows;
  long columns;
  long rows;
  int err; /* errno of the first failure */
  char message[600];
} fdc_mat;

/* Prepares to write path (MAT 7.3 if v73, else MAT 5); 0, or -1 with the
   reason in mat->message. */
int fdc_mat_init(fdc_mat *mat, const char *path, int v73);
/* Sink functions (solver.h) for fdc_simulate. */
int fdc_mat_begin(void *ctx, const fdc_model *m);
int fdc_mat_row(void *ctx, const fdc_model *m, double t);
/* Writes the MAT file from the rows so far and renames it into place; on
   failure nothing is left at the path. 0, or -1 with mat->message. */
int fdc_mat_finish(fdc_mat *mat, const fdc_model *m);
/* After an error before finish: removes what was written. */
void fdc_mat_abandon(fdc_mat *mat);

/* A linear model: A B C D, x0 u0 y0 f0, state_names, input_names,
   output_names, modes (one row per mode: re im wn zeta period t_half) with
   mode_names and modes_columns. 0, or -1 with err. */
int fdc_lin_write_mat(const fdc_linear *lin, const fdc_mode *modes, int nmodes,
                      const char *path, char *err, size_t len);

/*
 * A table of results (fdcrun batch -o FILE.mat, MAT 5): one N x 1 double
 * variable per numeric column, named after it (fdc_mat_name, made unique),
 * the text columns (a batch table's status and message) as N x 1 cell
 * arrays of strings, `columns` the table's column names in order (as the
 * CSV header writes them), `variables` the variable holding each, and
 * `study` a line naming the study. Rows are spooled to unnamed temporary
 * files as they come; finish writes the variables one at a time (a text
 * column's cell array is held whole while it is written) under a
 * temporary name and renames the file into place.
 */
typedef struct fdc_mat_table {
  fdc_outfile file;
  FILE *numbers, *words; /* the spools: doubles, and NUL-ended strings */
  int nnumbers, nwords;  /* numeric and text columns */
  long rows;
  int err;
  char message[600];
} fdc_mat_table;

/* 0, or -1 with t->message (nothing left at path). */
int fdc_mat_table_begin(fdc_mat_table *t, const char *path, int nnumbers, int nwords);
/* One row: nnumbers numbers (NaN: empty) and nwords strings. */
int fdc_mat_table_row(fdc_mat_table *t, const double *numbers, const char *const *words);
/* columns: the ncolumns names in table order; is_word[k] tells a text
   column (the others are numeric, in order). 0, or -1 with t->message and
   nothing at the path. Frees the table either way. */
int fdc_mat_table_finish(fdc_mat_table *t, const char *study, char *const *columns,
                         const int *is_word, int ncolumns);
void fdc_mat_table_abandon(fdc_mat_table *t);

/* A MATLAB variable name for text: letters, digits and '_', starting with a
   letter, at most 63 characters. */
void fdc_mat_name(const char *text, char *buf, size_t len);

#endif
