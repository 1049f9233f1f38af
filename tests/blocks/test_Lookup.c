/* Lookup: n-D linear interpolation, per-axis extrapolation, kept intervals. */
#include "harness.h"

static fdc_test_block *start(const char *const *params, int width) {
  fdc_test_block *tb = tb_new("Lookup", params);
  tb_input_width(tb, 0, width);
  tb_start(tb);
  return tb;
}

static double at(fdc_test_block *tb, const double *u, int n, int o) {
  memcpy(tb_in(tb, 0), u, (size_t)n * sizeof *u);
  tb_output(tb, 0.0);
  return tb_out(tb, 0)[o];
}

/* One axis, table through (0, 0), (1, 10), (3, -10): slopes 10 and -10. */
static void test_one_axis(void **state) {
  (void)state;
  fdc_test_block *lin =
      start((const char *[]){"bp1", "0 1 3", "table", "0 10 -10", NULL}, 1);
  assert_near(at(lin, (double[]){1.0}, 1, 0), 10.0, 0.0);     /* breakpoint */
  assert_near(at(lin, (double[]){0.5}, 1, 0), 5.0, 1e-15);    /* 0 + 10*0.5 */
  assert_near(at(lin, (double[]){2.0}, 1, 0), 0.0, 1e-15);    /* 10 - 10*1 */
  assert_near(at(lin, (double[]){-1.0}, 1, 0), -10.0, 1e-15); /* 0 + 10*(-1) */
  assert_near(at(lin, (double[]){4.0}, 1, 0), -20.0, 1e-15);  /* -10 - 10*1 */
  tb_free(lin);
  fdc_test_block *clip = start((const char *[]){"bp1", "0 1 3", "table", "0; 10; -10",
                                                "extrapolate", "clip", NULL},
                               1);
  assert_near(at(clip, (double[]){-1.0}, 1, 0), 0.0, 0.0);
  assert_near(at(clip, (double[]){4.0}, 1, 0), -10.0, 0.0);
  assert_near(at(clip, (double[]){2.5}, 1, 0), -5.0, 1e-15); /* 10 - 10*1.5 */
  tb_free(clip);
}

/* Two tables over one axis: one row each. */
static void test_several_outputs(void **state) {
  (void)state;
  fdc_test_block *tb = start(
      (const char *[]){"bp1", "0 1 3", "table", "0 10 -10; 1 2 6", "outputs", "2", NULL},
      1);
  tb_assert_output(tb, 0, "y", 2, NULL);
  assert_near(at(tb, (double[]){2.0}, 1, 0), 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[1], 4.0, 1e-15);                /* 2 + (6 - 2)*0.5 */
  assert_near(at(tb, (double[]){-2.0}, 1, 1), -1.0, 1e-15); /* 1 + 1*(-2) */
  tb_free(tb);
}

/* f(a, b) = 10 a + b on a 2x3 grid: interpolation and linear extrapolation
   reproduce a linear function exactly; clipping holds each axis alone. */
static void test_two_axes(void **state) {
  (void)state;
  const char *grid[] = {"bp1", "0 1", "bp2", "0 2 4", "table", "0 2 4; 10 12 14", NULL};
  fdc_test_block *tb = start(grid, 2);
  assert_near(at(tb, (double[]){1, 4}, 2, 0), 14.0, 0.0);      /* corner */
  assert_near(at(tb, (double[]){0.5, 1}, 2, 0), 6.0, 1e-14);   /* mid-cell */
  assert_near(at(tb, (double[]){0.5, 3}, 2, 0), 8.0, 1e-14);   /* second cell */
  assert_near(at(tb, (double[]){2, 5}, 2, 0), 25.0, 1e-13);    /* above both */
  assert_near(at(tb, (double[]){-1, -2}, 2, 0), -12.0, 1e-13); /* below both */
  assert_near(at(tb, (double[]){-1, 3}, 2, 0), -7.0, 1e-13);   /* below axis 1 */
  assert_near(at(tb, (double[]){0.25, 6}, 2, 0), 8.5, 1e-13);  /* above axis 2 */
  tb_free(tb);
  const char *mixed[] = {"bp1",         "0 1",         "bp2",
                         "0 2 4",       "table",       "0 2 4; 10 12 14",
                         "extrapolate", "clip linear", NULL};
  tb = start(mixed, 2);
  assert_near(at(tb, (double[]){2, 5}, 2, 0), 15.0, 1e-13);   /* a held at 1 */
  assert_near(at(tb, (double[]){-1, -2}, 2, 0), -2.0, 1e-13); /* a held at 0 */
  tb_free(tb);
  /* Bilinear, not linear: the corners 0 0 0 1 give a*b. */
  tb = start((const char *[]){"bp1", "0 1", "bp2", "0 1", "table", "0 0; 0 1", NULL}, 2);
  assert_near(at(tb, (double[]){0.5, 0.5}, 2, 0), 0.25, 1e-15);
  assert_near(at(tb, (double[]){0.2, 0.6}, 2, 0), 0.12, 1e-15);
  assert_near(at(tb, (double[]){2, 3}, 2, 0), 6.0, 1e-14); /* a*b continues outside */
  tb_free(tb);
}

/* f = 100 a + 10 b + c over 2 x 2 x 3 breakpoints. */
static void test_three_axes(void **state) {
  (void)state;
  const char *p[] = {"bp1", "0 1",   "bp2",   "0 1",
                     "bp3", "0 1 2", "table", "0 1 2 10 11 12; 100 101 102 110 111 112",
                     NULL};
  fdc_test_block *tb = start(p, 3);
  assert_near(at(tb, (double[]){1, 0, 2}, 3, 0), 102.0, 0.0);
  assert_near(at(tb, (double[]){0.5, 0.25, 1.5}, 3, 0), 54.0, 1e-13);
  assert_near(at(tb, (double[]){0, 0, 3}, 3, 0), 3.0, 1e-13);      /* above axis 3 */
  assert_near(at(tb, (double[]){0, 0, -1}, 3, 0), -1.0, 1e-13);    /* below axis 3 */
  assert_near(at(tb, (double[]){-1, 2, 0.5}, 3, 0), -79.5, 1e-13); /* axes 1, 2 out */
  assert_near(at(tb, (double[]){2, -1, 0.5}, 3, 0), 190.5, 1e-13);
  tb_free(tb);
}

/* f = 1000 a + 100 b + 10 c + d over 2^4 breakpoints, axes read from u[2..5]. */
static void test_four_axes(void **state) {
  (void)state;
  const char *p[] = {
      "bp1",   "0 1",
      "bp2",   "0 1",
      "bp3",   "0 1",
      "bp4",   "0 1",
      "table", "0 1 10 11 100 101 110 111; 1000 1001 1010 1011 1100 1101 1110 1111",
      "axes",  "2 3 4 5",
      NULL};
  fdc_test_block *tb = start(p, 5);
  assert_near(at(tb, (double[]){99, 0.5, 0.5, 0.5, 0.5}, 5, 0), 555.5, 1e-12);
  assert_near(at(tb, (double[]){99, 1, 1, 0, 1}, 5, 0), 1101.0, 1e-12);
  assert_near(at(tb, (double[]){99, 2, -1, 0, 3}, 5, 0), 1903.0, 1e-12);
  assert_near(at(tb, (double[]){99, -1, 2, -2, -0.5}, 5, 0), -820.5, 1e-12);
  tb_free(tb);
}

/* The kept interval: small moves, jumps, back again, all give the table's
   values (f = 3 u + 1 through ten cells). */
static void test_moving_point(void **state) {
  (void)state;
  fdc_test_block *tb = start((const char *[]){"bp1", "0 1 2 3 4 5 6 7 8 9 10", "table",
                                              "1 4 7 10 13 16 19 22 25 28 31", NULL},
                             1);
  const double path[] = {0.5,  0.9, 1.1, 1.9,  2.2, 9.5,  9.9,
                         12.0, 3.3, 2.7, -4.0, 0.0, 10.0, 5.0};
  for (size_t i = 0; i < sizeof path / sizeof *path; i++)
    assert_near(at(tb, &path[i], 1, 0), 3 * path[i] + 1, 1e-13);
  tb_free(tb);
}

static void test_refused(void **state) {
  (void)state;
  tb_assert_refused("Lookup", (const char *[]){"bp1", "0 1 1", "table", "1 2 3", NULL}, 1,
                    "bp1 must be strictly increasing: bp1[3] = 1 follows bp1[2] = 1");
  tb_assert_refused(
      "Lookup",
      (const char *[]){"bp1", "0 1", "bp2", "0 2 1", "table", "1 2 3; 4 5 6", NULL}, 2,
      "bp2 must be strictly increasing: bp2[3] = 1 follows bp2[2] = 2");
  tb_assert_refused("Lookup", (const char *[]){"bp1", "0 1", "table", "1 2 3", NULL}, 1,
                    "table is 1x3 but the breakpoints (2) and 1 output need 1x2");
  /* Transposed: the right count, the wrong shape. */
  tb_assert_refused(
      "Lookup",
      (const char *[]){"bp1", "0 1", "bp2", "0 2 4", "table", "1 2; 3 4; 5 6", NULL}, 2,
      "table is 3x2 but the breakpoints (2 x 3) and 1 output need 2x3");
  tb_assert_refused(
      "Lookup", (const char *[]){"bp1", "0 1", "bp3", "0 1", "table", "1 2; 3 4", NULL},
      2, "bp3 is given but bp2 is not");
  tb_assert_refused("Lookup", (const char *[]){"bp1", "0", "table", "1", NULL}, 1,
                    "at least 2");
  tb_assert_refused(
      "Lookup",
      (const char *[]){"bp1", "0 1", "table", "1 2", "extrapolate", "cubic", NULL}, 1,
      "extrapolate is \"cubic\"");
  tb_assert_refused("Lookup",
                    (const char *[]){"bp1", "0 1", "table", "1 2", "axes", "1 2", NULL},
                    2, "axes is \"1 2\"");
  tb_assert_refused("Lookup",
                    (const char *[]){"bp1", "0 1", "table", "1 2", "axes", "3", NULL}, 2,
                    "axis 1 reads element 3 of u, which has width 2");
  tb_assert_refused("Lookup",
                    (const char *[]){"bp1", "0 1", "table", "1 2", "outputs", "0", NULL},
                    1, "outputs is 0");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_one_axis),  cmocka_unit_test(test_several_outputs),
      cmocka_unit_test(test_two_axes),  cmocka_unit_test(test_three_axes),
      cmocka_unit_test(test_four_axes), cmocka_unit_test(test_moving_point),
      cmocka_unit_test(test_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
