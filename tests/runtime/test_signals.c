/*
 * fdcrun signals: every signal of the Beaver listed once, by a name that
 * --log accepts, with its width, source block and the units its ports
 * declare (the bracketed list of a port's doc, read by hand from
 * lib/beaver.xml).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "rt_support.h"

#include "signals_list.h"

static void units_from_a_port_doc(void **state) {
  (void)state;
  char u[12][32];
  /* The Beaver's outport x. */
  assert_int_equal(
      fdc_port_units("state [m/s, rad, rad, rad/s (x3), rad (x3), m (x3)]", 12, u), 1);
  const char *want[] = {"m/s", "rad", "rad", "rad/s", "rad/s", "rad/s",
                        "rad", "rad", "rad", "m",     "m",     "m"};
  for (int i = 0; i < 12; i++)
    assert_string_equal(u[i], want[i]);
  /* Commas inside parentheses belong to the unit. */
  assert_int_equal(fdc_port_units("[kg/m^3, Pa, K, kg/(m s), m/s^2]", 5, u), 1);
  assert_string_equal(u[3], "kg/(m s)");
  assert_string_equal(u[4], "m/s^2");
  /* One unit for every element. */
  assert_int_equal(fdc_port_units("dimensionless rates [-]", 3, u), 1);
  assert_string_equal(u[2], "-");
  /* A list that does not fit the width, or none: no units. */
  assert_int_equal(fdc_port_units("[m, m]", 3, u), 0);
  assert_int_equal(fdc_port_units("no units here", 3, u), 0);
  assert_int_equal(fdc_port_units(NULL, 3, u), 0);
}

static void beaver_catalogue(void **state) {
  (void)state;
  char dir[64];
  rt_tmpdir("signals", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(dir, "signals diagrams/beaver.xml");
  assert_int_equal(r.status, 0);
  fdc_model *m = rt_load("diagrams/beaver.xml", NULL);
  /* One entry per signal: a line that starts with its name. */
  int entries = 0;
  char line[4096];
  for (int k = 1; rt_line(r.out, k, line, sizeof line) == 0; k++) {
    if (line[0] == '\0' || line[0] == ' ') continue;
    char name[512];
    assert_int_equal(sscanf(line, "%511s", name), 1);
    int s, e;
    char err[600];
    if (fdc_model_find_signal(m, name, &s, &e, err, sizeof err) != 0)
      fail_msg("listed '%s' is not a signal: %s", name, err);
    assert_int_equal(e, -1);
    entries++;
  }
  assert_int_equal(entries, m->nsignals);
  assert_non_null(
      strstr(r.out, "beaver.x  width 12  from beaver.eom.integrator (Integrator)"));
  assert_non_null(strstr(r.out,
                         "  elements: V (m/s), alpha (rad), beta (rad), p (rad/s), "
                         "q (rad/s), r (rad/s), psi (rad), theta (rad), phi (rad), "
                         "xe (m), ye (m), H (m)\n"));
  /* The inputs' units come from the Beaver's inport docs. */
  assert_non_null(strstr(r.out, "uaero.y  width 4  from uaero (Constant)"));
  assert_non_null(strstr(r.out, "  elements: de (rad), da (rad), dr (rad), df (rad)\n"));
  fdc_model_free(m);
  rt_run_free(&r);
  r = rt_fdcrun(dir, "signals tests/bad/connect_unknown_block.xml");
  assert_int_equal(r.status, 3);
  rt_run_free(&r);
  rt_rm_rf(dir);
}

/* The F-16's catalogue in its own units (lib/f16.xml: ft/s, ft, lbf), and
   a units= that does not fit its port is a located error. */
static void f16_units(void **state) {
  (void)state;
  char dir[64], path[128], args[256];
  rt_tmpdir("signals", dir, sizeof dir);
  rt_run_result r = rt_fdcrun(dir, "signals diagrams/f16.xml");
  assert_int_equal(r.status, 0);
  assert_non_null(strstr(r.out,
                         "  elements: V (ft/s), alpha (rad), beta (rad), p (rad/s), "
                         "q (rad/s), r (rad/s), psi (rad), theta (rad), phi (rad), "
                         "xe (ft), ye (ft), H (ft)\n"));
  assert_non_null(
      strstr(r.out, "  elements: thtl (-), el (deg), ail (deg), rdr (deg)\n"));
  assert_non_null(strstr(r.out, "  elements: X (lbf), Y (lbf), Z (lbf), L (lbf ft), "
                                "M (lbf ft), N (lbf ft)\n"));
  rt_run_free(&r);
  snprintf(path, sizeof path, "%s/bad_units.xml", dir);
  rt_write_file(path, "<diagram name=\"u\">\n"
                      "  <subsystem type=\"S\">\n"
                      "    <outport name=\"y\" width=\"3\" units=\"m, s\"/>\n"
                      "    <block type=\"Constant\" name=\"c\"><param name=\"value\">1 2 "
                      "3</param></block>\n"
                      "    <connect from=\"c.y\" to=\"y\"/>\n"
                      "  </subsystem>\n"
                      "  <block type=\"S\" name=\"s\"/>\n"
                      "</diagram>\n");
  snprintf(args, sizeof args, "signals %s", path);
  r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 3);
  if (!strstr(r.err,
              "bad_units.xml:3: error: port 's.y': units=\"m, s\" does not fit its "
              "width 3"))
    fail_msg("stderr: %s", r.err);
  rt_run_free(&r);
  rt_rm_rf(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(units_from_a_port_doc),
      cmocka_unit_test(beaver_catalogue),
      cmocka_unit_test(f16_units),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
