/* matfile.c: MAT files with libmatio (see matfile.h). */
#define _POSIX_C_SOURCE 200809L
#include "matfile.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include <dlfcn.h>
#include <matio.h>

/*
 * libmatio is opened when a MAT file is first written, not linked: it
 * brings HDF5 and some forty libraries with it, which would add about
 * 0.1 s to the start of every fdcrun command (measured on the target
 * machine). The calls used go through this table.
 */
static struct {
  void *handle;
  mat_t *(*CreateVer)(const char *, const char *, enum mat_ft);
  int (*Close)(mat_t *);
  matvar_t *(*VarCreate)(const char *, enum matio_classes, enum matio_types, int,
                         size_t *, void *, int);
  void (*VarFree)(matvar_t *);
  matvar_t *(*VarSetCell)(matvar_t *, int, matvar_t *);
  int (*VarWrite)(mat_t *, matvar_t *, enum matio_compression);
  int (*VarWriteAppend)(mat_t *, matvar_t *, enum matio_compression, int);
} mio;

#ifndef FDC_MATIO_SONAME
#define FDC_MATIO_SONAME "libmatio.so"
#endif

/* 0, or -1 with the reason in err. */
static int load_matio(char *err, size_t len) {
  if (mio.handle) return 0;
  void *h = dlopen(FDC_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    snprintf(err, len, "MAT files need libmatio (%s): %s", FDC_MATIO_SONAME, dlerror());
    return -1;
  }
  /* POSIX: a function pointer converts from dlsym's void * this way. */
  *(void **)&mio.CreateVer = dlsym(h, "Mat_CreateVer");
  *(void **)&mio.Close = dlsym(h, "Mat_Close");
  *(void **)&mio.VarCreate = dlsym(h, "Mat_VarCreate");
  *(void **)&mio.VarFree = dlsym(h, "Mat_VarFree");
  *(void **)&mio.VarSetCell = dlsym(h, "Mat_VarSetCell");
  *(void **)&mio.VarWrite = dlsym(h, "Mat_VarWrite");
  *(void **)&mio.VarWriteAppend = dlsym(h, "Mat_VarWriteAppend");
  if (!mio.CreateVer || !mio.Close || !mio.VarCreate || !mio.VarFree || !mio.VarSetCell ||
      !mio.VarWrite || !mio.VarWriteAppend) {
    snprintf(err, len,
             "%s lacks a function fdc uses (libmatio 1.5.13 or later is needed)",
             FDC_MATIO_SONAME);
    dlclose(h);
    return -1;
  }
  mio.handle = h;
  return 0;
}

/* Rows read back from the spool at a time; rows appended to a MAT 7.3
   file at a time. */
enum { SPOOL_ROWS = 4096, CHUNK_ROWS = 1024 };

void fdc_mat_name(const char *text, char *buf, size_t len) {
  size_t k = 0;
  if (len < 2) {
    if (len) buf[0] = '\0';
    return;
  }
  if (!isalpha((unsigned char)text[0])) buf[k++] = 'v';
  for (const char *p = text; *p && k + 1 < len && k < 63; p++) {
    unsigned char c = (unsigned char)*p;
    if (c == ']') continue; /* y[3] -> y_3 */
    buf[k++] = isalnum(c) ? (char)c : '_';
  }
  buf[k] = '\0';
}

static int fail(fdc_mat *mat, const char *what) {
  if (!mat->err) {
    mat->err = errno ? errno : EIO;
    snprintf(mat->message, sizeof mat->message, "%s: %s: %s", mat->file.path, what,
             strerror(mat->err));
  }
  return -1;
}

int fdc_mat_init(fdc_mat *mat, const char *path, int v73) {
  memset(mat, 0, sizeof *mat);
  mat->v73 = v73;
  if (load_matio(mat->message, sizeof mat->message) != 0) {
    mat->err = ENOSYS;
    return -1;
  }
  if (fdc_outfile_begin(&mat->file, path, mat->message, sizeof mat->message) != 0) {
    mat->err = EIO;
    return -1;
  }
  if (v73) return 0;
  /* The spool is an unnamed temporary file: nothing to clean up if the
     process ends. */
  mat->spool = tmpfile();
  if (!mat->spool) return fail(mat, "cannot make a temporary file");
  return 0;
}

static long log_columns(const fdc_log_item *it, const fdc_model *m) {
  return it->element < 0 ? m->signals[it->signal].width : 1;
}

/* A 1 x n cell array of strings. NULL when out of memory. */
static matvar_t *string_cell(const char *name, char *const *text, int n) {
  size_t dims[2] = {1, (size_t)n};
  matvar_t *cell = mio.VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
  if (!cell) return NULL;
  for (int i = 0; i < n; i++) {
    const char *s = text[i] ? text[i] : "";
    size_t sd[2] = {1, strlen(s)};
    matvar_t *str = mio.VarCreate(NULL, MAT_C_CHAR, MAT_T_UINT8, 2, sd, (void *)s, 0);
    if (!str) {
      mio.VarFree(cell);
      return NULL;
    }
    mio.VarSetCell(cell, i, str);
  }
  return cell;
}

/* Writes a rows x cols matrix given row by row (it is stored column by
   column). 0, or -1. */
static int write_matrix(mat_t *f, const char *name, const double *rowmajor, size_t rows,
                        size_t cols) {
  double *colmajor = malloc((rows * cols + 1) * sizeof *colmajor);
  if (!colmajor) return -1;
  for (size_t i = 0; i < rows; i++)
    for (size_t j = 0; j < cols; j++)
      colmajor[j * rows + i] = rowmajor[i * cols + j];
  size_t dims[2] = {rows, cols};
  matvar_t *v = mio.VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, colmajor, 0);
  int rc = v && mio.VarWrite(f, v, MAT_COMPRESSION_NONE) == 0 ? 0 : -1;
  mio.VarFree(v);
  free(colmajor);
  return rc;
}

static int write_cell(mat_t *f, const char *name, char *const *text, int n) {
  matvar_t *v = string_cell(name, text, n);
  int rc = v && mio.VarWrite(f, v, MAT_COMPRESSION_NONE) == 0 ? 0 : -1;
  mio.VarFree(v);
  return rc;
}

/* Columns first .. first+width-1 of every spooled row, as one N x width
   variable. */
static int write_spooled(fdc_mat *mat, mat_t *f, const char *name, long first,
                         long width) {
  size_t N = (size_t)mat->rows, W = (size_t)width, C = (size_t)mat->columns;
  double *data = malloc((N * W + 1) * sizeof *data);
  double *block = malloc((size_t)SPOOL_ROWS * C * sizeof *block);
  int rc = -1;
  if (!data || !block) {
    errno = ENOMEM;
    goto done;
  }
  if (fseek(mat->spool, 0, SEEK_SET) != 0) goto done;
  for (size_t r0 = 0; r0 < N; r0 += SPOOL_ROWS) {
    size_t n = N - r0 < SPOOL_ROWS ? N - r0 : SPOOL_ROWS;
    if (fread(block, sizeof *block * C, n, mat->spool) != n) goto done;
    for (size_t r = 0; r < n; r++)
      for (size_t j = 0; j < W; j++)
        data[j * N + r0 + r] = block[r * C + (size_t)first + j];
  }
  size_t dims[2] = {N, W};
  matvar_t *v = mio.VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data, 0);
  rc = v && mio.VarWrite(f, v, MAT_COMPRESSION_NONE) == 0 ? 0 : -1;
  mio.VarFree(v);
done:
  free(block);
  free(data);
  return rc;
}

/* Is name among the first n of names? */
static int taken(char (*names)[64], int n, const char *name) {
  for (int i = 0; i < n; i++)
    if (strcmp(names[i], name) == 0) return 1;
  return 0;
}

/* The variables' names, unique: "time", then one per log item. */
static int name_variables(fdc_mat *mat, const fdc_model *m) {
  mat->names = calloc((size_t)m->nlog + 1, sizeof *mat->names);
  if (!mat->names) {
    errno = ENOMEM;
    return fail(mat, "out of memory");
  }
  snprintf(mat->names[0], sizeof mat->names[0], "time");
  for (int i = 0; i < m->nlog; i++) {
    const fdc_log_item *it = &m->log[i];
    char base[64], name[64];
    if (it->element >= 0) {
      char el[400];
      fdc_element_name_as(&m->signals[it->signal], it->name, it->element, el, sizeof el);
      fdc_mat_name(el, base, sizeof base);
    } else {
      fdc_mat_name(it->name, base, sizeof base);
    }
    /* "_names" and "_units" must fit in 63 characters after it. */
    base[56] = '\0';
    snprintf(name, sizeof name, "%s", base);
    for (int k = 2; taken(mat->names, i + 1, name); k++)
      snprintf(name, sizeof name, "%.50s_%d", base, k);
    snprintf(mat->names[i + 1], sizeof mat->names[i + 1], "%s", name);
  }
  return 0;
}

/* Log item i's column names as <variable>_names. 0, or -1. */
static int write_column_names(mat_t *f, const fdc_model *m, int i, const char *var) {
  const fdc_log_item *it = &m->log[i];
  long w = log_columns(it, m);
  char **cols = calloc((size_t)w, sizeof *cols);
  int ok = cols != NULL;
  for (long k = 0; ok && k < w; k++) {
    char el[400];
    fdc_element_name_as(&m->signals[it->signal], it->name,
                        it->element >= 0 ? it->element : (int)k, el, sizeof el);
    ok = (cols[k] = strdup(el)) != NULL;
  }
  char cellname[80];
  snprintf(cellname, sizeof cellname, "%s_names", var);
  if (ok) ok = write_cell(f, cellname, cols, (int)w) == 0;
  /* And their units as the model declares them ("" not declared), as
     <variable>_units, when it declares any. */
  const fdc_signal *sg = &m->signals[it->signal];
  if (ok && sg->units) {
    for (long k = 0; k < w; k++) {
      free(cols[k]); /* the names are written: the slots now point at units */
      cols[k] = sg->units[it->element >= 0 ? it->element : (int)k];
    }
    snprintf(cellname, sizeof cellname, "%s_units", var);
    ok = write_cell(f, cellname, cols, (int)w) == 0;
    memset(cols, 0, (size_t)w * sizeof *cols);
  }
  for (long k = 0; cols && k < w; k++)
    free(cols[k]);
  free(cols);
  return ok ? 0 : -1;
}

static const char header_text[] =
    "fdcrun: a run's log (time, one variable per logged "
    "signal, <name>_names its columns, <name>_units their units)";

int fdc_mat_begin(void *ctx, const fdc_model *m) {
  fdc_mat *mat = ctx;
  mat->columns = 1;
  for (int i = 0; i < m->nlog; i++)
    mat->columns += log_columns(&m->log[i], m);
  if (name_variables(mat, m) != 0) return 1;
  if (!mat->v73) return 0;
  /* MAT 7.3: the file now, the names first, then rows appended in chunks. */
  mat->f = mio.CreateVer(mat->file.tmp, header_text, MAT_FT_MAT73);
  mat->chunk = malloc((size_t)CHUNK_ROWS * (size_t)mat->columns * sizeof *mat->chunk);
  mat->block = malloc((size_t)CHUNK_ROWS * (size_t)mat->columns * sizeof *mat->block);
  if (!mat->f || !mat->chunk || !mat->block) {
    if (!mat->f) errno = EACCES;
    return fail(mat, mat->f ? "out of memory" : "cannot write") != 0;
  }
  for (int i = 0; i < m->nlog; i++)
    if (write_column_names(mat->f, m, i, mat->names[i + 1]) != 0)
      return fail(mat, "write failed") != 0;
  return 0;
}

/* MAT 7.3: appends the rows gathered to every variable (HDF5 datasets
   that grow along their first dimension). */
static int append_chunk(fdc_mat *mat, const fdc_model *m) {
  size_t n = (size_t)mat->chunk_rows, C = (size_t)mat->columns;
  long first = 0;
  for (int v = 0; v <= m->nlog && n > 0; v++) {
    size_t w = v == 0 ? 1 : (size_t)log_columns(&m->log[v - 1], m);
    for (size_t r = 0; r < n; r++)
      for (size_t j = 0; j < w; j++)
        mat->block[j * n + r] = mat->chunk[r * C + (size_t)first + j];
    size_t dims[2] = {n, w};
    matvar_t *var = mio.VarCreate(mat->names[v], MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                  mat->block, MAT_F_DONT_COPY_DATA);
    int rc = var ? mio.VarWriteAppend(mat->f, var, MAT_COMPRESSION_NONE, 1) : -1;
    mio.VarFree(var);
    if (rc != 0) return fail(mat, "write failed");
    first += (long)w;
  }
  mat->chunk_rows = 0;
  return 0;
}

int fdc_mat_row(void *ctx, const fdc_model *m, double t) {
  fdc_mat *mat = ctx;
  if (mat->err) return 1;
  if (mat->v73) {
    double *row = mat->chunk + (size_t)mat->chunk_rows * (size_t)mat->columns;
    *row++ = t;
    for (int i = 0; i < m->nlog; i++) {
      const fdc_log_item *it = &m->log[i];
      const double *v = m->signals[it->signal].data + (it->element < 0 ? 0 : it->element);
      long n = log_columns(it, m);
      memcpy(row, v, (size_t)n * sizeof *v);
      row += n;
    }
    mat->rows++;
    if (++mat->chunk_rows == CHUNK_ROWS) return append_chunk(mat, m) != 0;
    return 0;
  }
  if (fwrite(&t, sizeof t, 1, mat->spool) != 1) return fail(mat, "temporary file") != 0;
  for (int i = 0; i < m->nlog; i++) {
    const fdc_log_item *it = &m->log[i];
    const double *v = m->signals[it->signal].data + (it->element < 0 ? 0 : it->element);
    size_t n = (size_t)log_columns(it, m);
    if (fwrite(v, sizeof *v, n, mat->spool) != n) return fail(mat, "temporary file") != 0;
  }
  mat->rows++;
  return 0;
}

/* MAT 5: every variable from the spool, one at a time. */
static int write_from_spool(fdc_mat *mat, const fdc_model *m) {
  if (fflush(mat->spool) != 0) return fail(mat, "temporary file");
  mat->f = mio.CreateVer(mat->file.tmp, header_text, MAT_FT_MAT5);
  if (!mat->f) {
    errno = EACCES;
    return fail(mat, "cannot write");
  }
  long first = 0;
  for (int v = 0; v <= m->nlog; v++) {
    long w = v == 0 ? 1 : log_columns(&m->log[v - 1], m);
    if (write_spooled(mat, mat->f, mat->names[v], first, w) != 0 ||
        (v > 0 && write_column_names(mat->f, m, v - 1, mat->names[v]) != 0))
      return fail(mat, "write failed");
    first += w;
  }
  return 0;
}

int fdc_mat_finish(fdc_mat *mat, const fdc_model *m) {
  int rc = mat->err ? -1 : 0;
  if (rc == 0 && !mat->names) rc = name_variables(mat, m);
  if (rc == 0 && mat->v73 && !mat->f) rc = fdc_mat_begin(mat, m) ? -1 : 0;
  if (rc == 0) rc = mat->v73 ? append_chunk(mat, m) : write_from_spool(mat, m);
  if (mat->f && mio.Close(mat->f) != 0 && rc == 0) rc = fail(mat, "write failed");
  mat->f = NULL;
  if (rc == 0 && fdc_outfile_commit(&mat->file, mat->message, sizeof mat->message) != 0)
    rc = -1;
  fdc_mat_abandon(mat);
  return rc;
}

void fdc_mat_abandon(fdc_mat *mat) {
  if (mat->spool) fclose(mat->spool);
  mat->spool = NULL;
  if (mat->f) mio.Close(mat->f);
  mat->f = NULL;
  free(mat->names);
  free(mat->chunk);
  free(mat->block);
  mat->names = NULL;
  mat->chunk = mat->block = NULL;
  fdc_outfile_abandon(&mat->file);
}

int fdc_lin_write_mat(const fdc_linear *lin, const fdc_mode *modes, int nmodes,
                      const char *path, char *err, size_t len) {
  fdc_outfile o;
  if (load_matio(err, len) != 0 || fdc_outfile_begin(&o, path, err, len) != 0) return -1;
  mat_t *f = mio.CreateVer(o.tmp, "fdcrun lin: a linear model about an operating point",
                           MAT_FT_MAT5);
  size_t X = (size_t)lin->nx, U = (size_t)lin->nu, Y = (size_t)lin->ny;
  size_t M = (size_t)(nmodes > 0 ? nmodes : 0);
  double *md = calloc(M * 6 + 1, sizeof *md);
  char **mnames = calloc(M + 1, sizeof *mnames);
  char *mcols[] = {"re", "im", "wn", "zeta", "period", "t_half"};
  int ok = f && md && mnames;
  for (size_t k = 0; ok && k < M; k++) {
    const fdc_mode *q = &modes[k];
    double row[6] = {q->re, q->im, q->wn, q->zeta, q->period, q->t_half};
    memcpy(md + 6 * k, row, sizeof row);
    mnames[k] = (char *)q->name;
  }
  ok = ok && write_matrix(f, "A", lin->A, X, X) == 0;
  ok = ok && write_matrix(f, "B", lin->B, X, U) == 0;
  ok = ok && write_matrix(f, "C", lin->C, Y, X) == 0;
  ok = ok && write_matrix(f, "D", lin->D, Y, U) == 0;
  ok = ok && write_matrix(f, "x0", lin->x0, X, 1) == 0;
  ok = ok && write_matrix(f, "u0", lin->u0, U, 1) == 0;
  ok = ok && write_matrix(f, "y0", lin->y0, Y, 1) == 0;
  ok = ok && write_matrix(f, "f0", lin->f0, X, 1) == 0;
  ok = ok && write_cell(f, "state_names", lin->xname, lin->nx) == 0;
  ok = ok && write_cell(f, "input_names", lin->uname, lin->nu) == 0;
  ok = ok && write_cell(f, "output_names", lin->yname, lin->ny) == 0;
  ok = ok && write_matrix(f, "modes", md, M, 6) == 0;
  ok = ok && write_cell(f, "mode_names", mnames, (int)M) == 0;
  ok = ok && write_cell(f, "modes_columns", mcols, 6) == 0;
  int saved = errno;
  if (f && mio.Close(f) != 0) ok = 0;
  free(md);
  free(mnames);
  if (!ok) {
    snprintf(err, len, "%s: write failed: %s", path, strerror(saved ? saved : EIO));
    fdc_outfile_abandon(&o);
    return -1;
  }
  return fdc_outfile_commit(&o, err, len);
}

/* ---- tables of results ---------------------------------------------------- */

static int table_fail(fdc_mat_table *t, const char *what) {
  if (!t->err) {
    t->err = errno ? errno : EIO;
    snprintf(t->message, sizeof t->message, "%s: %s: %s", t->file.path, what,
             strerror(t->err));
  }
  return -1;
}

int fdc_mat_table_begin(fdc_mat_table *t, const char *path, int nnumbers, int nwords) {
  memset(t, 0, sizeof *t);
  t->nnumbers = nnumbers;
  t->nwords = nwords;
  if (load_matio(t->message, sizeof t->message) != 0) {
    t->err = ENOSYS;
    return -1;
  }
  if (fdc_outfile_begin(&t->file, path, t->message, sizeof t->message) != 0) {
    t->err = EIO;
    return -1;
  }
  t->numbers = tmpfile();
  t->words = tmpfile();
  if (!t->numbers || !t->words) {
    table_fail(t, "cannot make a temporary file");
    fdc_mat_table_abandon(t);
    return -1;
  }
  return 0;
}

int fdc_mat_table_row(fdc_mat_table *t, const double *numbers, const char *const *words) {
  if (t->err) return -1;
  if (fwrite(numbers, sizeof *numbers, (size_t)t->nnumbers, t->numbers) !=
      (size_t)t->nnumbers)
    return table_fail(t, "temporary file");
  for (int k = 0; k < t->nwords; k++)
    if (fputs(words[k] ? words[k] : "", t->words) == EOF || fputc('\0', t->words) == EOF)
      return table_fail(t, "temporary file");
  t->rows++;
  return 0;
}

/* Numeric column k of every spooled row, as one N x 1 variable. */
static int table_numbers(fdc_mat_table *t, mat_t *f, const char *name, int k) {
  size_t N = (size_t)t->rows, C = (size_t)t->nnumbers;
  double *data = malloc((N + 1) * sizeof *data);
  double *block = malloc((size_t)SPOOL_ROWS * C * sizeof *block);
  int rc = -1;
  if (!data || !block) {
    errno = ENOMEM;
  } else if (fseek(t->numbers, 0, SEEK_SET) == 0) {
    rc = 0;
    for (size_t r0 = 0; r0 < N && rc == 0; r0 += SPOOL_ROWS) {
      size_t n = N - r0 < SPOOL_ROWS ? N - r0 : SPOOL_ROWS;
      if (fread(block, sizeof *block * C, n, t->numbers) != n) rc = -1;
      for (size_t r = 0; rc == 0 && r < n; r++)
        data[r0 + r] = block[r * C + (size_t)k];
    }
  }
  if (rc == 0) {
    size_t dims[2] = {N, 1};
    matvar_t *v = mio.VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data, 0);
    rc = v && mio.VarWrite(f, v, MAT_COMPRESSION_NONE) == 0 ? 0 : -1;
    mio.VarFree(v);
  }
  free(block);
  free(data);
  return rc;
}

/* Text column k of every spooled row, as an N x 1 cell array of strings. */
static int table_words(fdc_mat_table *t, mat_t *f, const char *name, int k) {
  size_t N = (size_t)t->rows;
  size_t dims[2] = {N, 1};
  if (fseek(t->words, 0, SEEK_SET) != 0) return -1;
  matvar_t *cell = mio.VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
  char *word = NULL;
  size_t cap = 0;
  int rc = cell ? 0 : -1;
  for (size_t r = 0; rc == 0 && r < N; r++) {
    for (int w = 0; rc == 0 && w < t->nwords; w++) {
      ssize_t n = getdelim(&word, &cap, '\0', t->words);
      if (n <= 0) {
        rc = -1;
        break;
      }
      if (w != k) continue;
      size_t sd[2] = {1, strlen(word)};
      matvar_t *str = mio.VarCreate(NULL, MAT_C_CHAR, MAT_T_UINT8, 2, sd, word, 0);
      if (!str)
        rc = -1;
      else
        mio.VarSetCell(cell, (int)r, str);
    }
  }
  if (rc == 0 && mio.VarWrite(f, cell, MAT_COMPRESSION_NONE) != 0) rc = -1;
  if (cell) mio.VarFree(cell);
  free(word);
  return rc;
}

int fdc_mat_table_finish(fdc_mat_table *t, const char *study, char *const *columns,
                         const int *is_word, int ncolumns) {
  int rc = t->err ? -1 : 0;
  /* The variables' names: "columns", "variables" and "study" are the
     file's own; a column whose name is taken gets _2, _3, ... */
  char(*names)[64] = calloc((size_t)ncolumns + 3, sizeof *names);
  char **vars = calloc((size_t)ncolumns + 1, sizeof *vars);
  if (rc == 0 && (!names || !vars)) {
    errno = ENOMEM;
    rc = table_fail(t, "out of memory");
  }
  if (rc == 0) {
    snprintf(names[0], sizeof names[0], "columns");
    snprintf(names[1], sizeof names[1], "variables");
    snprintf(names[2], sizeof names[2], "study");
    for (int k = 0; k < ncolumns; k++) {
      char base[64];
      fdc_mat_name(columns[k], base, sizeof base);
      snprintf(names[k + 3], sizeof names[k + 3], "%s", base);
      for (int n = 2; taken(names, k + 3, names[k + 3]); n++)
        snprintf(names[k + 3], sizeof names[k + 3], "%.50s_%d", base, n);
      vars[k] = names[k + 3];
    }
  }
  mat_t *f = NULL;
  if (rc == 0 && (fflush(t->numbers) != 0 || fflush(t->words) != 0))
    rc = table_fail(t, "temporary file");
  if (rc == 0) {
    f = mio.CreateVer(t->file.tmp,
                      "fdcrun batch: a study's results, one variable a column",
                      MAT_FT_MAT5);
    if (!f) {
      errno = EACCES;
      rc = table_fail(t, "cannot write");
    }
  }
  for (int k = 0, num = 0, word = 0; rc == 0 && k < ncolumns; k++) {
    int bad = is_word[k] ? table_words(t, f, vars[k], word++)
                         : table_numbers(t, f, vars[k], num++);
    if (bad) rc = table_fail(t, "write failed");
  }
  if (rc == 0 && (write_cell(f, "columns", columns, ncolumns) != 0 ||
                  write_cell(f, "variables", vars, ncolumns) != 0))
    rc = table_fail(t, "write failed");
  if (rc == 0) {
    size_t sd[2] = {1, strlen(study)};
    matvar_t *v =
        mio.VarCreate("study", MAT_C_CHAR, MAT_T_UINT8, 2, sd, (void *)study, 0);
    if (!v || mio.VarWrite(f, v, MAT_COMPRESSION_NONE) != 0)
      rc = table_fail(t, "write failed");
    mio.VarFree(v);
  }
  if (f && mio.Close(f) != 0 && rc == 0) rc = table_fail(t, "write failed");
  if (rc == 0 && fdc_outfile_commit(&t->file, t->message, sizeof t->message) != 0)
    rc = -1;
  free(names);
  free(vars);
  fdc_mat_table_abandon(t);
  return rc;
}

void fdc_mat_table_abandon(fdc_mat_table *t) {
  if (t->numbers) fclose(t->numbers);
  if (t->words) fclose(t->words);
  t->numbers = t->words = NULL;
  fdc_outfile_abandon(&t->file);
}
