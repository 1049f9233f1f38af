/*
 * harness.h: runs one block on its own, outside any diagram, for the
 * per-block tests.
 *
 *   fdc_test_block *tb = tb_new("Gain", (const char *[]){"K", "2", NULL});
 *   tb_input_width(tb, 0, 3);      // only for inputs of width "any"
 *   tb_start(tb);                  // widths, buffers, init
 *   tb_in(tb, 0)[0] = 1.5;
 *   tb_output(tb, 0.0);
 *   assert_near(tb_out(tb, 0)[0], 3.0, 1e-15);
 */
#ifndef FDC_TEST_HARNESS_H
#define FDC_TEST_HARNESS_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <string.h>

#include <cmocka.h>

#include "fdc/block.h"

typedef struct fdc_test_block {
  fdc_block b;
  fdc_value *values;
  int nvalues;
  double *in[FDC_MAX_PORTS];
  double *out[FDC_MAX_PORTS];
  double *x;
  double *dx;
  double *z;
  double t_segment;
  unsigned long long seed;         /* the experiment's seed the block sees (0) */
  struct fdc_shared_store *shared; /* the block's own, as a model's */
  int set_up;
  int started;
} fdc_test_block;

/*
 * Makes a block of the named type; params is a NULL-terminated list of
 * name, text pairs (NULL for none). Returns NULL and fills err when the
 * type is unknown or its parameters or setup are refused. A parameter
 * named twice fails the test: that is a mistake in the test.
 */
fdc_test_block *tb_try_new(const char *type, const char *const *params, char *err,
                           size_t errlen);

/* As tb_try_new, failing the test on error. */
fdc_test_block *tb_new(const char *type, const char *const *params);

/* Sets the width of an input declared FDC_WIDTH_ANY (before tb_start). */
void tb_input_width(fdc_test_block *tb, int input, int width);

/* Resolves widths, allocates buffers, runs init; 0 or -1 with err. */
int tb_try_start(fdc_test_block *tb, char *err, size_t errlen);
void tb_start(fdc_test_block *tb);

double *tb_in(fdc_test_block *tb, int input);
const double *tb_out(fdc_test_block *tb, int output);
double *tb_x(fdc_test_block *tb); /* the states, initialised by init */
double *tb_z(fdc_test_block *tb); /* the sampled states, initialised by init */
const double *tb_dx(fdc_test_block *tb);

/* Sets the segment start time that discontinuous blocks look at. */
void tb_segment(fdc_test_block *tb, double t_segment);

/* The block's functions; each returns what the block's function did. */
fdc_block_status tb_output(fdc_test_block *tb, double t);
fdc_block_status tb_derivative(fdc_test_block *tb, double t);
fdc_block_status tb_update(fdc_test_block *tb, double t);
double tb_next_event(fdc_test_block *tb, double t);

void tb_free(fdc_test_block *tb);

/* Fails unless |actual - expected| <= tol (CMocka's float check is single
   precision). */
#define assert_near(actual, expected, tol)                                               \
  tb_assert_near((actual), (expected), (tol), #actual, __FILE__, __LINE__)
void tb_assert_near(double actual, double expected, double tol, const char *what,
                    const char *file, int line);

/* Relative form: |actual - expected| <= rel * |expected|. */
#define assert_rel(actual, expected, rel)                                                \
  tb_assert_near((actual), (expected), (rel)*fabs((double)(expected)), #actual,          \
                 __FILE__, __LINE__)

/*
 * Checks a port of a started or set-up block: its name, its width and,
 * unless elements is NULL, its element names as the type declares them.
 */
#define tb_assert_input(tb, i, name, width, elements)                                    \
  tb_assert_port((tb), 1, (i), (name), (width), (elements), __FILE__, __LINE__)
#define tb_assert_output(tb, i, name, width, elements)                                   \
  tb_assert_port((tb), 0, (i), (name), (width), (elements), __FILE__, __LINE__)
void tb_assert_port(fdc_test_block *tb, int input, int index, const char *name, int width,
                    const char *elements, const char *file, int line);

/*
 * Checks that input `input` is free of direct feedthrough in fact:
 * outputs do not change when only that input changes. Fills the inputs
 * with a fixed pattern first. Fails the test for an output wider than 64
 * elements, which it cannot compare whole.
 */
void tb_assert_no_feedthrough(fdc_test_block *tb, int input, double t);

/*
 * Fails the test unless a block of `type` with these parameters is refused,
 * by tb_try_new or by tb_try_start (inputs of width "any" given `width`),
 * with a message that contains `text`.
 */
void tb_assert_refused(const char *type, const char *const *params, int width,
                       const char *text);

#endif
