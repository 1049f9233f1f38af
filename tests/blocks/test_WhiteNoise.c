/* WhiteNoise: held Gaussian samples of variance PSD/Ts, seeded from the
   experiment's seed, the block's seed and its path. */
#include <stdlib.h>

#include "harness.h"

enum { N = 100000 };

/* A block at path with the given parameters and experiment seed. */
static fdc_test_block *noise(const char *path, unsigned long long run_seed,
                             const char *const *params) {
  fdc_test_block *tb = tb_new("WhiteNoise", params);
  tb->b.path = path;
  tb->seed = run_seed;
  tb_start(tb);
  return tb;
}

/* n successive hits: the output at each, then the update, as the runtime
   calls them; out[k * width + i]. */
static void hits(fdc_test_block *tb, int n, double *out) {
  int width = tb->b.out_width[0];
  double Ts = tb->b.sample_period;
  for (int k = 0; k < n; k++) {
    assert_int_equal(tb_output(tb, k * Ts), FDC_BLOCK_OK);
    for (int i = 0; i < width; i++)
      out[(size_t)k * width + i] = tb_out(tb, 0)[i];
    assert_int_equal(tb_update(tb, k * Ts), FDC_BLOCK_OK);
  }
}

static void test_shape(void **state) {
  (void)state;
  fdc_test_block *tb =
      noise("a", 0, (const char *[]){"PSD", "1 4 0", "Ts", "0.02", NULL});
  assert_int_equal(tb->b.out_width[0], 3);
  assert_near(tb->b.sample_period, 0.02, 0.0);
  assert_near(tb->b.sample_offset, 0.0, 0.0);
  assert_int_equal(tb->b.nz, 1);
  tb_free(tb);
}

/*
 * 10^5 samples of three elements, PSD 2, 0.5 and 0 at Ts = 0.01 s:
 * variances 200, 50 and 0. Bounds at four standard errors: the mean within
 * 4 sigma/sqrt(N) (0.179 for sigma = 14.14), the variance within
 * 4 sqrt(2/N) = 1.8% of PSD/Ts, the correlation of two elements (and of
 * successive samples) within 4/sqrt(N) = 0.0126.
 */
static void test_mean_and_variance(void **state) {
  (void)state;
  fdc_test_block *tb = noise("plant.noise", 42, (const char *[]){"PSD", "2 0.5 0", NULL});
  double *y = malloc(sizeof *y * 3 * N);
  hits(tb, N, y);
  static const double var_expected[3] = {200.0, 50.0, 0.0};
  double mean[3] = {0}, var[3] = {0}, cross = 0.0, lag = 0.0;
  for (int k = 0; k < N; k++)
    for (int i = 0; i < 3; i++)
      mean[i] += y[3 * k + i] / N;
  for (int k = 0; k < N; k++) {
    for (int i = 0; i < 3; i++)
      var[i] += (y[3 * k + i] - mean[i]) * (y[3 * k + i] - mean[i]) / (N - 1);
    cross += (y[3 * k] - mean[0]) * (y[3 * k + 1] - mean[1]) / N;
    if (k > 0) lag += (y[3 * k] - mean[0]) * (y[3 * (k - 1)] - mean[0]) / (N - 1);
  }
  for (int i = 0; i < 2; i++) {
    double sd = sqrt(var_expected[i]);
    if (!(fabs(mean[i]) < 4.0 * sd / sqrt(N))) fail_msg("mean[%d] = %g", i, mean[i]);
    if (!(fabs(var[i] / var_expected[i] - 1.0) < 4.0 * sqrt(2.0 / N)))
      fail_msg("variance[%d] = %g, PSD/Ts = %g", i, var[i], var_expected[i]);
  }
  assert_near(var[2], 0.0, 0.0);
  assert_true(fabs(cross / sqrt(var[0] * var[1])) < 4.0 / sqrt(N));
  assert_true(fabs(lag / var[0]) < 4.0 / sqrt(N));
  free(y);
  tb_free(tb);
}

static int same(const double *a, const double *b, int n) {
  for (int i = 0; i < n; i++)
    if (a[i] != b[i]) return 0;
  return 1;
}

static int differs_everywhere(const double *a, const double *b, int n) {
  for (int i = 0; i < n; i++)
    if (a[i] == b[i]) return 0;
  return 1;
}

static void run(const char *path, unsigned long long run_seed, const char *own,
                double *y) {
  fdc_test_block *tb = noise(path, run_seed, (const char *[]){"seed", own, NULL});
  hits(tb, 1000, y);
  tb_free(tb);
}

static void test_streams(void **state) {
  (void)state;
  static double a[1000], b[1000];
  run("ac.gusts.noise", 7, "0", a);
  run("ac.gusts.noise", 7, "0", b);
  assert_true(same(a, b, 1000));
  run("ac.gusts.noise", 8, "0", b); /* another experiment seed */
  assert_true(differs_everywhere(a, b, 1000));
  run("ac.gusts.noise", 7, "1", b); /* the block's own seed */
  assert_true(differs_everywhere(a, b, 1000));
  run("ac.gusts.noise2", 7, "0", b); /* another path */
  assert_true(differs_everywhere(a, b, 1000));
}

/* A run that starts over (the sampled state back to 0) repeats its
   samples; so does a run after one with another seed. */
static void test_restart(void **state) {
  (void)state;
  static double a[200], b[200];
  fdc_test_block *tb = noise("n", 3, NULL);
  hits(tb, 200, a);
  tb_z(tb)[0] = 0.0;
  hits(tb, 200, b);
  assert_true(same(a, b, 200));
  tb->seed = 4;
  tb_z(tb)[0] = 0.0;
  hits(tb, 200, b);
  assert_true(differs_everywhere(a, b, 200));
  tb->seed = 3;
  tb_z(tb)[0] = 0.0;
  hits(tb, 200, b);
  assert_true(same(a, b, 200));
  tb_free(tb);
}

static void expect_refused(const char *const *params, const char *text) {
  char err[300];
  fdc_test_block *tb = tb_try_new("WhiteNoise", params, err, sizeof err);
  assert_null(tb);
  if (!strstr(err, text)) fail_msg("message '%s' lacks '%s'", err, text);
}

static void test_refusals(void **state) {
  (void)state;
  expect_refused((const char *[]){"PSD", "1 -1", NULL},
                 "PSD[2] is -1; a noise power must be 0 or more");
  expect_refused((const char *[]){"Ts", "0", NULL},
                 "parameter 'Ts' is 0; the sample period must be positive");
  expect_refused((const char *[]){"seed", "1.5", NULL},
                 "parameter 'seed' is 1.5; give an integer from 0 to 2^53");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_shape),    cmocka_unit_test(test_mean_and_variance),
      cmocka_unit_test(test_streams),  cmocka_unit_test(test_restart),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
