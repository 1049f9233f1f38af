/*
 * FMsort: Ftot = aero + prop + gravity + wind forces, Mtot = aero + prop
 * moments. Expected values: closed-form sums and the FDC 1.2 check case
 * worked out by hand (python3) through the chain of blocks. Whether those
 * totals give the published derivatives is Vabdot's test, not this one.
 */
#include "harness.h"

static fdc_test_block *sort(const double aero[6], const double prop[6],
                            const double gr[3], const double w[3]) {
  fdc_test_block *tb = tb_new("FMsort", NULL);
  tb_start(tb);
  memcpy(tb_in(tb, 0), aero, 6 * sizeof(double));
  memcpy(tb_in(tb, 1), prop, 6 * sizeof(double));
  memcpy(tb_in(tb, 2), gr, 3 * sizeof(double));
  memcpy(tb_in(tb, 3), w, 3 * sizeof(double));
  tb_output(tb, 0.0);
  return tb;
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("FMsort", NULL);
  const fdc_block_type *t = tb->b.type;
  static const char *const in_names[4] = {"FMaero", "FMprop", "Fgr", "Fw"};
  static const char *const in_elements[4] = {"X Y Z L M N", "X Y Z L M N", "Xgr Ygr Zgr",
                                             "Xw Yw Zw"};
  static const int in_widths[4] = {6, 6, 3, 3};
  assert_int_equal(tb->b.nin, 4);
  for (int i = 0; i < 4; i++) {
    assert_string_equal(t->inputs[i].name, in_names[i]);
    assert_string_equal(t->inputs[i].elements, in_elements[i]);
    assert_int_equal(tb->b.in_width[i], in_widths[i]);
    assert_int_equal(tb->b.direct[i], 1);
  }
  assert_int_equal(tb->b.nout, 2);
  tb_assert_output(tb, 0, "Ftot", 3, "Fx Fy Fz");
  tb_assert_output(tb, 1, "Mtot", 3, "L M N");
  tb_free(tb);
}

static void test_sums(void **state) {
  (void)state;
  /* gravity and wind add forces but no moment */
  const double aero[6] = {1, 2, 3, 4, 5, 6};
  const double prop[6] = {10, 20, 30, 40, 50, 60};
  const double gr[3] = {100, 200, 300};
  const double w[3] = {1000, 2000, 3000};
  fdc_test_block *tb = sort(aero, prop, gr, w);
  const double F[3] = {1111, 2222, 3333}, M[3] = {44, 55, 66};
  for (int i = 0; i < 3; i++) {
    assert_near(tb_out(tb, 0)[i], F[i], 0.0);
    assert_near(tb_out(tb, 1)[i], M[i], 0.0);
  }
  tb_free(tb);
}

static void test_fdc12_check_case(void **state) {
  (void)state;
  /* FDC 1.2 check case, still air: FMaero, FMprop (test_FMdims), Fgr
     (test_Gravity), worked out by hand */
  const double aero[6] = {2761.520614313079,  37.39214282657273,  -20280.739118211324,
                          102.59771230100742, 1401.6181781138521, 203.31758975018695};
  const double prop[6] = {1518.9029818889182,  0,
                          -1748.1626251378093, -102.72889101675463,
                          -1401.8086040737376, -203.89163392243017};
  const double gr[3] = {-4279.8318764075093, 0, 22027.965806818611};
  const double w[3] = {0, 0, 0};
  fdc_test_block *tb = sort(aero, prop, gr, w);
  const double *F = tb_out(tb, 0), *M = tb_out(tb, 1);
  /* hand: element-wise sums */
  const double Fwant[3] = {0.59171979448819911, 37.39214282657273, -0.93593653052084846};
  const double Mwant[3] = {-0.13117871574721107, -0.19042595988548783,
                           -0.57404417224321946};
  for (int i = 0; i < 3; i++) {
    assert_near(F[i], Fwant[i], 1e-10);
    assert_near(M[i], Mwant[i], 1e-12);
  }
  tb_free(tb);
}

static void test_manoeuvre(void **state) {
  (void)state;
  /* V 45, alpha 0.1, beta 0.05, p 0.2, q -0.1, r 0.15, theta 0.1, phi 0.3,
     H 1500, with wind: FMaero, FMprop, Fgr, Fw worked out by hand */
  const double aero[6] = {507.12157658926083, -1029.0058392332176, -25582.525253278534,
                          -6235.354450661649, 11064.002010571648,  -3200.1877255876943};
  const double prop[6] = {2478.3289940974064,  0,
                          -3039.2775730211729, -39.998254021739911,
                          -2437.1219191884793, -525.4830715356087};
  const double gr[3] = {-2239.1954216496219, 6595.2026354105992, 21320.497173330401};
  const double w[3] = {-457.64620000000008, 114.41154999999999, -686.46930000000009};
  fdc_test_block *tb = sort(aero, prop, gr, w);
  const double Fwant[3] = {288.60894903704508, 5680.6083461773815, -7987.7749529693056};
  const double Mwant[3] = {-6275.3527046833888, 8626.8800913831692, -3725.6707971233031};
  for (int i = 0; i < 3; i++) {
    assert_near(tb_out(tb, 0)[i], Fwant[i], 1e-10);
    assert_near(tb_out(tb, 1)[i], Mwant[i], 1e-10);
  }
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_sums),
      cmocka_unit_test(test_fdc12_check_case),
      cmocka_unit_test(test_manoeuvre),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
