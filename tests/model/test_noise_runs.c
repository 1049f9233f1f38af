/*
 * WhiteNoise in a run: the samples change only at multiples of Ts and are
 * held in between (the integral of the held noise is piecewise linear:
 * sum(t) = sum(t_k) + y_k (t - t_k), checked to 1e-9); the experiment's
 * seed and --seed pick the realisation (the same seed, the same run; another
 * seed, another); adding another noise block leaves this one's samples as
 * they were; rows further apart than the hits see the same run.
 */
#define _POSIX_C_SOURCE 200809L
#include "model_util.h"

#define HOLD  "tests/model/diagrams/noise_hold.xml"
#define ADDED "tests/model/diagrams/noise_added.xml"

static void record(const char *rel, unsigned long long seed, int set_seed, rt_record *r) {
  fdc_run_overrides run = {.seed = seed, .has_seed = set_seed};
  fdc_model *m = mu_load_run(rel, NULL, &run);
  rt_record_log(r, m);
  mu_run(m, r);
  fdc_model_free(m);
}

/* columns: noise.y[1], noise.y[2], sum.y[1], sum.y[2] */
static void test_held_between_multiples_of_Ts(void **state) {
  (void)state;
  rt_record r;
  record(HOLD, 0, 0, &r);
  assert_int_equal(r.nvars, 4);
  assert_int_equal(r.rows, 151);
  int changes = 0;
  for (int k = 1; k < r.rows; k++) {
    double t = r.t[k];
    double phase = t / 0.1 - floor(t / 0.1 + 1e-9);
    int at_hit = phase < 1e-6;
    for (int i = 0; i < 2; i++) {
      int changed = rt_at(&r, k, i) != rt_at(&r, k - 1, i);
      if (changed && !at_hit) fail_msg("noise[%d] changed at t = %g, not a hit", i, t);
      changes += changed;
      /* over (t_{k-1}, t_k] the held value is the previous row's */
      double dt = r.t[k] - r.t[k - 1];
      assert_near(rt_at(&r, k, 2 + i), rt_at(&r, k - 1, 2 + i) + rt_at(&r, k - 1, i) * dt,
                  1e-9);
    }
  }
  /* 30 hits after the start, each element changes at each (with
     probability 1) */
  assert_int_equal(changes, 60);
  rt_record_free(&r);
}

/* The output grid does not change the run: rows every 0.5 s (five hits
   apart) see the same integral of the noise as rows every 0.02 s. */
static void test_rows_coarser_than_hits(void **state) {
  (void)state;
  rt_record fine, coarse;
  record(HOLD, 0, 0, &fine);
  fdc_run_overrides run = {.dt_out = 0.5, .has_dt_out = 1};
  fdc_model *m = mu_load_run(HOLD, NULL, &run);
  rt_record_log(&coarse, m);
  mu_run(m, &coarse);
  fdc_model_free(m);
  assert_int_equal(coarse.rows, 7);
  for (int k = 0; k < coarse.rows; k++)
    for (int i = 0; i < 4; i++)
      assert_near(rt_at(&coarse, k, i), rt_at_time(&fine, coarse.t[k], i), 1e-9);
  rt_record_free(&fine);
  rt_record_free(&coarse);
}

static int same_column(const rt_record *a, const rt_record *b, int col) {
  for (int k = 0; k < a->rows; k++)
    if (rt_at(a, k, col) != rt_at(b, k, col)) return 0;
  return 1;
}

static void test_seeds(void **state) {
  (void)state;
  rt_record a, b, c, d;
  record(HOLD, 0, 0, &a);  /* the diagram's seed="5" */
  record(HOLD, 5, 1, &b);  /* the same, set */
  record(HOLD, 6, 1, &c);  /* another */
  record(ADDED, 0, 0, &d); /* another block added */
  assert_true(same_column(&a, &b, 0) && same_column(&a, &b, 1));
  assert_false(same_column(&a, &c, 0));
  assert_false(same_column(&a, &c, 1));
  assert_true(same_column(&a, &d, 0) && same_column(&a, &d, 1));
  rt_record_free(&a);
  rt_record_free(&b);
  rt_record_free(&c);
  rt_record_free(&d);
}

/* fdcrun --seed: the same seed, the same CSV; another, another. */
static void test_fdcrun_seed(void **state) {
  (void)state;
  char cmd[2048];
  char *out[3];
  const char *seeds[3] = {"11", "11", "12"};
  for (int i = 0; i < 3; i++) {
    snprintf(cmd, sizeof cmd, "%s %s/%s --seed %s", FDCRUN, FDC_SOURCE_DIR, HOLD,
             seeds[i]);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t cap = 1 << 20, n = 0;
    out[i] = malloc(cap);
    for (size_t got; (got = fread(out[i] + n, 1, cap - 1 - n, p)) > 0;)
      n += got;
    out[i][n] = '\0';
    assert_int_equal(pclose(p), 0);
    assert_true(n > 1000);
  }
  assert_string_equal(out[0], out[1]);
  assert_true(strcmp(out[0], out[2]) != 0);
  for (int i = 0; i < 3; i++)
    free(out[i]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_held_between_multiples_of_Ts),
      cmocka_unit_test(test_rows_coarser_than_hits),
      cmocka_unit_test(test_seeds),
      cmocka_unit_test(test_fdcrun_seed),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
