/*
 * bench_turbulence: the cost of turbulence. A 600 s flight of the Beaver
 * in moderate turbulence (diagrams/examples/beaver_turbulence.xml: Dryden
 * filters driven by WhiteNoise sampled at 100 Hz, so the solver stops and
 * restarts 60000 times) against the same flight in still air
 * (tests/bench/beaver_1000ft_still.xml), through fdc_simulate with no
 * output sink; and, to separate the two costs, the turbulence diagram with
 * zero noise power (the restarts without the gusts) and with the noise
 * sampled at 10 Hz; and the same flight with lib/turbulence.xml's
 * TurbulenceGroup2 (noise included, the intensities of 1000 ft fixed:
 * diagrams/examples/beaver_turbulence_group.xml). Medians of 5 runs, wall
 * and CPU time. A benchmark, not a test. Instruction counts, steadier on
 * a loaded machine: docs/performance.md.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "build.h"
#include "diag.h"
#include "model.h"
#include "solver.h"

#define STILL      FDC_SOURCE_DIR "/tests/bench/beaver_1000ft_still.xml"
#define TURBULENCE FDC_SOURCE_DIR "/diagrams/examples/beaver_turbulence.xml"
#define GROUP      FDC_SOURCE_DIR "/diagrams/examples/beaver_turbulence_group.xml"
#define RUNS       5

static double clock_ms(clockid_t which) {
  struct timespec ts;
  clock_gettime(which, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int by_value(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, by_value);
  return v[n / 2];
}

typedef struct figure {
  double wall, cpu;
  long steps, rhs;
} figure;

static figure flight(const char *path, const char *const *sets, const char *method) {
  double wall[RUNS], cpu[RUNS];
  fdc_run_result res;
  fdc_override ov[4];
  int n = 0;
  for (; sets && sets[2 * n] && n < 4; n++)
    ov[n] = (fdc_override){sets[2 * n], sets[2 * n + 1], 0};
  fdc_run_overrides run = {.stop = 600, .has_stop = 1, .method = method};
  fdc_build_options opt = {.overrides = ov, .noverrides = n, .run = &run};
  for (int k = 0; k < RUNS; k++) {
    fdc_diag d;
    fdc_diag_init(&d, stderr);
    const char *lib[] = {FDC_SOURCE_DIR "/lib"};
    fdc_model *m = fdc_model_load(path, lib, 1, &opt, &d);
    if (!m) {
      fprintf(stderr, "bench_turbulence: %s did not build\n", path);
      exit(3);
    }
    double w0 = clock_ms(CLOCK_MONOTONIC), c0 = clock_ms(CLOCK_THREAD_CPUTIME_ID);
    int rc = fdc_simulate(m, NULL, NULL, NULL, &res);
    wall[k] = clock_ms(CLOCK_MONOTONIC) - w0;
    cpu[k] = clock_ms(CLOCK_THREAD_CPUTIME_ID) - c0;
    fdc_model_free(m);
    if (rc != 0) {
      fprintf(stderr, "bench_turbulence: %s: run failed: %s\n", path, res.message);
      exit(4);
    }
  }
  return (figure){median(wall, RUNS), median(cpu, RUNS), res.steps, res.rhs_evals};
}

static void show(const char *what, figure f, const figure *base) {
  printf("  %-44s %7.2f ms wall %7.2f ms CPU %7ld steps %8ld rhs", what, f.wall, f.cpu,
         f.steps, f.rhs);
  if (base) printf("   %.2fx", f.cpu / base->cpu);
  printf("\n");
}

int main(void) {
  printf("600 s Beaver flights at 45 m/s, 1000 ft, erk rtol 1e-6 (medians of %d):\n",
         RUNS);
  figure still = flight(STILL, NULL, NULL);
  show("still air", still, NULL);
  show("moderate turbulence, noise at 100 Hz", flight(TURBULENCE, NULL, NULL), &still);
  show("the same, noise power 0 (restarts only)",
       flight(TURBULENCE, (const char *const[]){"noise.PSD", "0 0 0", NULL}, NULL),
       &still);
  show("FDC's Turbulence Group 2, noise at 100 Hz", flight(GROUP, NULL, NULL), &still);
  show("moderate turbulence, noise at 10 Hz",
       flight(TURBULENCE, (const char *const[]){"noise.Ts", "0.1", NULL}, NULL), &still);
  printf("with other explicit methods (the still-air flight with the same method):\n");
  static const char *const methods[] = {"ARKODE_BOGACKI_SHAMPINE_4_2_3"};
  for (int i = 0; i < 1; i++) {
    figure base = flight(STILL, NULL, methods[i]);
    printf("  %s\n", methods[i]);
    show("  still air", base, NULL);
    show("  moderate turbulence, noise at 100 Hz", flight(TURBULENCE, NULL, methods[i]),
         &base);
  }
  return 0;
}
