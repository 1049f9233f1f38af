/* Dryden: three filters with sigma and L as inputs, against the transfer
   functions' staircase responses (dryden_support.h). */
#include "dryden_support.h"

/* One case per axis, at the same V: the block's axes u, v, w. */
static const dryden_case axes[3] = {
    {"u", 1, 1, 40.0, 60.0, 1.2},
    {"v", 2, 1, 40.0, 90.0, 0.8},
    {"w", 2, 1, 40.0, 120.0, 2.5},
};

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Dryden", NULL);
  tb_start(tb);
  assert_int_equal(tb->b.nx, 5);
  tb_assert_input(tb, 0, "w", 3, NULL);
  tb_assert_input(tb, 1, "V", 1, NULL);
  tb_assert_input(tb, 2, "sigma", 3, "sigma_u sigma_v sigma_w");
  tb_assert_input(tb, 3, "L", 3, "L_u L_v L_w");
  tb_assert_output(tb, 0, "gust", 6, "ug vg wg ugdot vgdot wgdot");
  tb_free(tb);
}

static void set_noise(fdc_test_block *tb, const double *w, int nw, int j) {
  for (int a = 0; a < 3; a++)
    tb_in(tb, 0)[a] = (a + 1) * (j < nw ? w[j] : 0.0);
}

/* Each axis gets its own staircase (w_j scaled by axis+1, so that the
   axes differ); y(t) = sum_j jump_j step(t - t_j) per axis. */
static void test_staircase(void **state) {
  (void)state;
  static const double w[] = {1.0, -2.0, 0.5, 3.0, 0.0};
  const int nw = (int)(sizeof w / sizeof w[0]);
  const double seg = 0.5, h = 1e-3;
  fdc_test_block *tb = tb_new("Dryden", NULL);
  tb_start(tb);
  tb_in(tb, 1)[0] = axes[0].V;
  for (int a = 0; a < 3; a++) {
    tb_in(tb, 2)[a] = axes[a].sigma;
    tb_in(tb, 3)[a] = axes[a].L;
  }
  int steps_per_seg = (int)lround(seg / h), done = 0;
  for (int n = 1; n <= 24; n++) {
    double t_end = 0.25 * n;
    int target = (int)lround(t_end / h);
    for (; done < target; done++) {
      set_noise(tb, w, nw, done / steps_per_seg);
      rk4_step(tb, h);
    }
    set_noise(tb, w, nw, target / steps_per_seg);
    tb_output(tb, t_end);
    for (int a = 0; a < 3; a++) {
      double y = 0.0, ydot = 0.0;
      for (int j = 0; j <= nw && j * seg <= t_end; j++) {
        double jump = (a + 1) * ((j < nw ? w[j] : 0.0) - (j > 0 ? w[j - 1] : 0.0));
        double ys, yds;
        dryden_step_response(&axes[a], t_end - j * seg, &ys, &yds);
        y += jump * ys, ydot += jump * yds;
      }
      assert_near(tb_out(tb, 0)[a], y, 1e-9);
      assert_near(tb_out(tb, 0)[3 + a], ydot, 1e-9);
    }
  }
  tb_free(tb);
}

/* A scale length of 0 (MIL8785C never gives one) stops the run. */
static void test_nonpositive_length_fails(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Dryden", NULL);
  tb_start(tb);
  tb_in(tb, 1)[0] = 40.0;
  for (int a = 0; a < 3; a++)
    tb_in(tb, 2)[a] = 1.0, tb_in(tb, 3)[a] = 100.0;
  assert_int_equal(tb_output(tb, 0.0), FDC_BLOCK_OK);
  tb_in(tb, 3)[2] = 0.0;
  assert_int_equal(tb_output(tb, 0.0), FDC_BLOCK_FAIL);
  assert_non_null(strstr(tb->b.message, "scale length L_w is 0 m; it must be positive"));
  assert_int_equal(tb_derivative(tb, 0.0), FDC_BLOCK_FAIL);
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_staircase),
      cmocka_unit_test(test_nonpositive_length_fails),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
