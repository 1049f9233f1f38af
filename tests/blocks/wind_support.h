/* wind_support.h: a state vector for the wind-field tests and the check
   of a field's grad against central differences of its wind. */
#ifndef FDC_TEST_WIND_SUPPORT_H
#define FDC_TEST_WIND_SUPPORT_H

#include "harness.h"

/* V alpha beta p q r psi theta phi xe ye H */
static inline void wind_state(fdc_test_block *tb, double xe, double ye, double H) {
  double *x = tb_in(tb, 0);
  for (int i = 0; i < 12; i++)
    x[i] = 0.0;
  x[0] = 40.0;
  x[9] = xe, x[10] = ye, x[11] = H;
}

/* grad's xe, ye, H columns against (W(+h) - W(-h)) / 2h at (xe, ye, H). */
static inline void wind_check_grad(fdc_test_block *tb, double xe, double ye, double H,
                                   double step, double tol) {
  double pos[3] = {xe, ye, H}, g[12];
  wind_state(tb, xe, ye, H);
  tb_output(tb, 0.0);
  for (int i = 0; i < 12; i++)
    g[i] = tb_out(tb, 1)[i];
  for (int k = 0; k < 3; k++) {
    double plus[3], minus[3], p[3] = {pos[0], pos[1], pos[2]};
    p[k] = pos[k] + step;
    wind_state(tb, p[0], p[1], p[2]);
    tb_output(tb, 0.0);
    for (int i = 0; i < 3; i++)
      plus[i] = tb_out(tb, 0)[i];
    p[k] = pos[k] - step;
    wind_state(tb, p[0], p[1], p[2]);
    tb_output(tb, 0.0);
    for (int i = 0; i < 3; i++)
      minus[i] = tb_out(tb, 0)[i];
    for (int i = 0; i < 3; i++)
      assert_near(g[3 * k + i], (plus[i] - minus[i]) / (2.0 * step), tol);
  }
  for (int i = 9; i < 12; i++)
    assert_near(g[i], 0.0, 0.0); /* steady fields */
}

#endif
