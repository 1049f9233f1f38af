/*
 * dryden_support.h: what the six Dryden filter tests share. A filter is
 * run on its own: its derivative integrated by classical Runge-Kutta with
 * the inputs held over each step (as a WhiteNoise holds its samples), and
 * compared with
 *  - the closed-form response of its transfer function to a staircase
 *    input (a sum of steps), worked out from H(s) as the issue gives it;
 *  - the long-run variance sigma^2 under held Gaussian noise of variance
 *    1/Ts (unit two-sided PSD, as WhiteNoise with PSD 1 makes it);
 *  - the averaged (Welch, Hann window) periodogram against |H(j 2 pi f)|^2.
 */
#ifndef FDC_TEST_DRYDEN_SUPPORT_H
#define FDC_TEST_DRYDEN_SUPPORT_H

#include <complex.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "harness.h"

#define TWO_PI 6.283185307179586

typedef struct dryden_case {
  const char *type;
  int order;   /* 1: H_u, 2: H_v / H_w */
  int V_input; /* 1 for the *DRYD2 blocks */
  double V, L, sigma;
} dryden_case;

static inline fdc_test_block *dryden_new(const dryden_case *c) {
  char V[32], L[32], s[32];
  snprintf(V, sizeof V, "%.17g", c->V);
  snprintf(L, sizeof L, "%.17g", c->L);
  snprintf(s, sizeof s, "%.17g", c->sigma);
  const char *with_V[] = {"V", V, "L", L, "sigma", s, NULL};
  const char *without_V[] = {"L", L, "sigma", s, NULL};
  fdc_test_block *tb = tb_new(c->type, c->V_input ? without_V : with_V);
  tb_start(tb);
  assert_int_equal(tb->b.nx, c->order);
  assert_int_equal(tb->b.direct[0], 1); /* gdot has a white-noise term */
  if (c->V_input) tb_in(tb, 1)[0] = c->V;
  return tb;
}

/* One RK4 step of length h of any block of up to 8 states, its inputs
   held. */
static inline void rk4_step(fdc_test_block *tb, double h) {
  int n = tb->b.nx;
  double x0[8], k[4][8];
  double *x = tb_x(tb);
  for (int i = 0; i < n; i++)
    x0[i] = x[i];
  static const double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int s = 0; s < 4; s++) {
    for (int i = 0; i < n; i++)
      x[i] = x0[i] + (s ? c[s] * h * k[s - 1][i] : 0.0);
    tb_derivative(tb, 0.0);
    for (int i = 0; i < n; i++)
      k[s][i] = tb_dx(tb)[i];
  }
  for (int i = 0; i < n; i++)
    x[i] = x0[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
}

/* One step with the noise input held at w. */
static inline void dryden_step(fdc_test_block *tb, double w, double h) {
  tb_in(tb, 0)[0] = w;
  rk4_step(tb, h);
}

/*
 * Unit-step response of H and its rate at t >= 0, from the issue's
 * transfer functions with k = V/L:
 *   H_u = K/(1 + tau s):  K (1 - e^{-t/tau}),  (K/tau) e^{-t/tau}
 *   H_vw = (b1 s + b0)/(s + k)^2 (a0 = k^2, a1 = 2k: a double pole at -k):
 *     1/(s+k)^2 steps to (1 - e^{-kt}(1 + kt))/k^2, with rate t e^{-kt};
 *     s/(s+k)^2 steps to t e^{-kt}, with rate (1 - kt) e^{-kt}.
 */
static inline void dryden_step_response(const dryden_case *c, double t, double *y,
                                        double *ydot) {
  double V = c->V, L = c->L, sg = c->sigma, k = V / L;
  if (c->order == 1) {
    double K = sg * sqrt(2.0 * L / V), tau = L / V;
    *y = K * (1.0 - exp(-t / tau));
    *ydot = K / tau * exp(-t / tau);
    return;
  }
  double b0 = sg * sqrt(L / V) * k * k, b1 = sg * sqrt(3.0 * L / V) * k, e = exp(-k * t);
  *y = b0 * (1.0 - e * (1.0 + k * t)) / (k * k) + b1 * t * e;
  *ydot = b0 * t * e + b1 * (1.0 - k * t) * e;
}

static inline double dryden_H2(const dryden_case *c, double f) {
  double V = c->V, L = c->L, sg = c->sigma, k = V / L;
  double complex s = I * TWO_PI * f, H;
  if (c->order == 1) {
    H = sg * sqrt(2.0 * L / V) / (1.0 + (L / V) * s);
  } else {
    double b0 = sg * sqrt(L / V) * k * k, b1 = sg * sqrt(3.0 * L / V) * k;
    H = (b1 * s + b0) / (s * s + 2.0 * k * s + k * k);
  }
  return creal(H * conj(H));
}

/* The staircase w = 1, -2, 0.5, 3, 0, ... over intervals of 0.5 s from
   rest: y(t) = sum_j (w_j - w_{j-1}) step(t - t_j), checked every 0.25 s
   for 6 s (the filter's time constant L/V is 1 to 3 s in the cases). */
static inline void dryden_check_staircase(const dryden_case *c) {
  static const double w[] = {1.0, -2.0, 0.5, 3.0, 0.0};
  const int nw = (int)(sizeof w / sizeof w[0]);
  const double seg = 0.5, h = 1e-3;
  fdc_test_block *tb = dryden_new(c);
  double scale = c->sigma * sqrt(c->V / c->L) * 3.0; /* size of gdot per unit w */
  int steps_per_seg = (int)lround(seg / h), done = 0;
  for (int n = 1; n <= 24; n++) {
    double t_end = 0.25 * n;
    int target = (int)lround(t_end / h);
    for (; done < target; done++) {
      int j = done / steps_per_seg;
      dryden_step(tb, j < nw ? w[j] : 0.0, h);
    }
    double y = 0.0, ydot = 0.0;
    for (int j = 0; j <= nw; j++) {
      double tj = j * seg;
      if (tj > t_end) break;
      double jump = (j < nw ? w[j] : 0.0) - (j > 0 ? w[j - 1] : 0.0);
      double ys, yds;
      dryden_step_response(c, t_end - tj, &ys, &yds);
      y += jump * ys, ydot += jump * yds;
    }
    /* the output at t_end with the input of the interval that starts there */
    int j = target / steps_per_seg;
    tb_in(tb, 0)[0] = j < nw ? w[j] : 0.0;
    tb_output(tb, t_end);
    assert_near(tb_out(tb, 0)[0], y, 1e-9 * scale);
    assert_near(tb_out(tb, 1)[0], ydot, 1e-9 * scale);
  }
  tb_free(tb);
}

/*
 * 10^6 samples at Ts = 0.01 s of held Gaussian noise of variance 1/Ts
 * (GSL's MT19937, a fixed seed), one RK4 step per sample. The variance
 * estimate of a process with correlation time L/V (1 s here) over T =
 * 10^4 s has a relative standard deviation near sqrt((L/V)/T) = 1%; the
 * bound is 4%. Welch: 244 Hann-windowed segments of 4096 samples, five
 * bins averaged around each checked frequency (about 1200 averages, 3%
 * standard deviation), compared with |H|^2 averaged over the same bins;
 * the bound is 12%.
 */
static inline void dryden_check_statistics(const dryden_case *c, unsigned long seed) {
  enum { N = 1000000, SEG = 4096, NF = 5, HALF = 2 };
  const double Ts = 0.01;
  static const double fcheck[NF] = {0.1, 0.25, 0.5, 1.0, 2.0}; /* Hz */
  fdc_test_block *tb = dryden_new(c);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, seed);
  double *y = malloc(sizeof *y * N);
  /* settle for 50 s (50 time constants) before recording */
  for (int i = 0; i < 5000; i++)
    dryden_step(tb, gsl_ran_gaussian_ziggurat(r, 1.0 / sqrt(Ts)), Ts);
  for (int i = 0; i < N; i++) {
    tb_output(tb, 0.0);
    y[i] = tb_out(tb, 0)[0];
    dryden_step(tb, gsl_ran_gaussian_ziggurat(r, 1.0 / sqrt(Ts)), Ts);
  }
  double mean = 0.0, var = 0.0;
  for (int i = 0; i < N; i++)
    mean += y[i];
  mean /= N;
  for (int i = 0; i < N; i++)
    var += (y[i] - mean) * (y[i] - mean);
  var /= N - 1;
  double s2 = c->sigma * c->sigma;
  if (fabs(var / s2 - 1.0) > 0.04)
    fail_msg("%s: variance %g, sigma^2 = %g (%.1f%% off)", c->type, var, s2,
             100.0 * (var / s2 - 1.0));

  double win[SEG], wsum = 0.0;
  for (int n = 0; n < SEG; n++) {
    win[n] = 0.5 - 0.5 * cos(TWO_PI * n / SEG);
    wsum += win[n] * win[n];
  }
  int nseg = N / SEG;
  for (int q = 0; q < NF; q++) {
    int k0 = (int)lround(fcheck[q] * SEG * Ts);
    double est = 0.0, model = 0.0;
    for (int k = k0 - HALF; k <= k0 + HALF; k++) {
      double complex step = cexp(-I * TWO_PI * k / SEG);
      for (int g = 0; g < nseg; g++) {
        double complex acc = 0.0, ph = 1.0;
        const double *seg = y + (size_t)g * SEG;
        for (int n = 0; n < SEG; n++) {
          acc += win[n] * (seg[n] - mean) * ph;
          ph *= step;
        }
        est += Ts / wsum * creal(acc * conj(acc));
      }
      model += dryden_H2(c, k / (SEG * Ts)) * nseg;
    }
    if (fabs(est / model - 1.0) > 0.12)
      fail_msg("%s: PSD at %g Hz is %g, |H|^2 = %g (%.1f%% off)", c->type, fcheck[q],
               est / (nseg * (2 * HALF + 1)), model / (nseg * (2 * HALF + 1)),
               100.0 * (est / model - 1.0));
  }
  free(y);
  gsl_rng_free(r);
  tb_free(tb);
}

static inline void dryden_expect_refused(const char *type, const char *const *params,
                                         const char *text) {
  char err[300];
  fdc_test_block *tb = tb_try_new(type, params, err, sizeof err);
  assert_null(tb);
  if (!strstr(err, text)) fail_msg("message '%s' lacks '%s'", err, text);
}

static inline void dryden_check_refusals(const char *type, int V_input) {
  dryden_expect_refused(type, (const char *[]){"L", "0", NULL},
                        "parameter 'L' is 0; L must be positive");
  dryden_expect_refused(type, (const char *[]){"sigma", "-1", NULL},
                        "parameter 'sigma' is -1; sigma must not be negative");
  if (!V_input)
    dryden_expect_refused(type, (const char *[]){"V", "-3", NULL},
                          "parameter 'V' is -3; V must be positive");
}

/*
 * The whole test program of one of the six blocks: NAME, its ORDER (1 for
 * H_u, 2 for H_v and H_w) and V_INPUT (1 for the *DRYD2 blocks). L/V = 1 s
 * for the statistics (a short correlation time, so 10^4 s is long); 3 s
 * and another airspeed for the staircase.
 */
#define DRYDEN_TEST_PROGRAM(NAME, ORDER, V_INPUT)                                        \
  static const dryden_case fast = {#NAME, ORDER, V_INPUT, 50.0, 50.0, 1.5};              \
  static const dryden_case slow = {#NAME, ORDER, V_INPUT, 35.0, 105.0, 2.0};             \
  static void test_staircase(void **state) {                                             \
    (void)state;                                                                         \
    dryden_check_staircase(&fast);                                                       \
    dryden_check_staircase(&slow);                                                       \
  }                                                                                      \
  static void test_variance_and_spectrum(void **state) {                                 \
    (void)state;                                                                         \
    dryden_check_statistics(&fast, 20261216);                                            \
  }                                                                                      \
  static void test_refusals(void **state) {                                              \
    (void)state;                                                                         \
    dryden_check_refusals(#NAME, V_INPUT);                                               \
  }                                                                                      \
  int main(void) {                                                                       \
    const struct CMUnitTest tests[] = {                                                  \
        cmocka_unit_test(test_staircase),                                                \
        cmocka_unit_test(test_variance_and_spectrum),                                    \
        cmocka_unit_test(test_refusals),                                                 \
    };                                                                                   \
    return cmocka_run_group_tests(tests, NULL, NULL);                                    \
  }

#endif
