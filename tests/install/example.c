/*
 * example.c: a program that uses an installed fdc, built by
 * tests/install/run.sh with pkg-config and with find_package(fdc).
 *
 * It opens the diagram named on its command line, prints the number of
 * states and their names, prints the right-hand side at the initial state
 * and runs the experiment into a CSV file, so the test can check
 * that the library, its headers and the installed FDC library all work.
 */
#include <fdc/fdc.h>
#include <stdio.h>

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: example DIAGRAM OUT.csv\n");
    return 2;
  }
  char err[1024];
  fdc_model *m = fdc_open(argv[1], err, sizeof err);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return 3;
  }
  int n = fdc_num_states(m);
  printf("states %d:", n);
  for (int i = 0; i < n; i++)
    printf(" %s", fdc_state_name(m, i));
  printf("\n");
  double x[64], dx[64];
  if (n > 64) return 1;
  fdc_initial_state(m, x);
  fdc_rhs(m, 0.0, x, dx);
  for (int i = 0; i < n; i++)
    printf("dx %s %.3g\n", fdc_state_name(m, i), dx[i]);
  FILE *out = fopen(argv[2], "w");
  if (!out) return 5;
  int status = fdc_run_csv(m, out, err, sizeof err);
  if (fclose(out) != 0 && status == 0) status = 5;
  if (status != 0) fprintf(stderr, "%s\n", err);
  fdc_close(m);
  return status;
}
