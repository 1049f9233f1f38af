/*
 * bench_batch: cases per second of `fdcrun batch` for 60 s Beaver flights
 * from a stored operating point with summary output only, on 1 and 2
 * threads (and the scaling from 1 to 2), and with a level trim per case;
 * the peak memory of `fdcrun batch` for two plan sizes (flat in the number
 * of cases: rows are written as they finish); and, for comparison, one
 * `fdcrun` process per flight (what a shell loop over --set costs).
 * Prints figures; asserts nothing about time.
 *
 *   bench_batch [CASES]     CASES per measurement (default 400)
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* wait4 */
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "analysis.h"
#include "batch.h"
#include "build.h"
#include "oppoint.h"
#include "solver.h"

static double seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double cpu_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the last run_batch: on a shared machine wall time tells
   more about the neighbours than about fdc. */
static double last_cpu;

static int no_begin(void *ctx, const fdc_model *m) {
  (void)ctx, (void)m;
  return 0;
}

static int no_row(void *ctx, const fdc_model *m, double t) {
  (void)ctx, (void)m, (void)t;
  return 0;
}

/* CPU ms of one such flight by fdc_simulate alone on one model (output
   evaluated at the same 601 rows, nothing kept): what a case costs
   before the batch adds anything. */
static double plain_flight_ms(const char *op, int n) {
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  fdc_model *m = fdc_model_load(FDC_SOURCE_DIR "/diagrams/beaver.xml", NULL, 0, NULL, &d);
  if (!m || fdc_oppoint_apply(m, op, &d) != 0) exit(1);
  double *slot;
  char err[300];
  if (fdc_input_slot(m, "uaero.y.de", &slot, err, sizeof err) != 0) exit(1);
  fdc_sink sink = {no_begin, no_row, NULL};
  fdc_run_result res;
  double c0 = cpu_seconds();
  for (int i = 0; i < n; i++) {
    *slot = -0.115 + 0.015 * (i + 0.5) / n;
    fdc_simulate(m, NULL, &sink, NULL, &res);
  }
  double ms = 1e3 * (cpu_seconds() - c0) / n;
  fdc_model_free(m);
  return ms;
}

static char dir[] = "/tmp/fdc-bench-batch-XXXXXX";

static void write_plan(const char *name, long cases, int trim, double stop) {
  char path[256];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  if (!f) exit(1);
  fprintf(f,
          "<batch diagram='%s/diagrams/beaver.xml' init='op.xml' seed='1' stop='%g'>\n"
          "<random draws='%ld'>\n",
          FDC_SOURCE_DIR, stop, cases);
  if (trim)
    fputs("<uniform name='V' target='trim.V' lo='35' hi='45'/>\n", f);
  else
    fputs("<uniform name='de' target='uaero.y.de' lo='-0.115' hi='-0.100'/>\n", f);
  fputs("</random>\n", f);
  if (trim) fputs("<trim kind='level' free='de,da,dr,pz'/>\n", f);
  fputs("<metric name='q_max' of='max' signal='beaver.x.q'/>\n"
        "<metric name='q_rms' of='rms' signal='beaver.x.q'/>\n"
        "<metric name='V_min' of='min' signal='beaver.x.V'/>\n"
        "<metric name='H_final' of='final' signal='beaver.x.H'/>\n"
        "</batch>\n",
        f);
  fclose(f);
}

static double run_batch(const char *plan, const char *threads) {
  char p[256], out[256];
  snprintf(p, sizeof p, "%s/%s", dir, plan);
  snprintf(out, sizeof out, "%s/results.csv", dir);
  char *argv[] = {"batch", p, "--threads", (char *)threads, "-o", out, NULL};
  double t0 = seconds(), c0 = cpu_seconds();
  int rc = fdc_cmd_batch(6, argv);
  double t = seconds() - t0;
  last_cpu = cpu_seconds() - c0;
  if (rc != 0) {
    fprintf(stderr, "bench_batch: fdcrun batch %s failed (%d)\n", plan, rc);
    exit(1);
  }
  return t;
}

/* Peak resident memory [MB] of `fdcrun batch PLAN` as a process of its own. */
static double peak_rss_mb(const char *plan) {
  char p[256], out[256];
  snprintf(p, sizeof p, "%s/%s", dir, plan);
  snprintf(out, sizeof out, "%s/rss.csv", dir);
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) exit(1);
  if (pid == 0) {
    execl(FDCRUN, "fdcrun", "batch", p, "--threads", "2", "-q", "-o", out, (char *)NULL);
    _exit(127);
  }
  int st;
  struct rusage ru;
  if (wait4(pid, &st, 0, &ru) != pid || !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    fprintf(stderr, "bench_batch: fdcrun batch %s failed\n", plan);
    exit(1);
  }
  return (double)ru.ru_maxrss / 1024.0; /* kilobytes on Linux */
}

int main(int argc, char **argv) {
  long cases = argc > 1 ? atol(argv[1]) : 400;
  if (cases < 1 || !mkdtemp(dir)) return 1;
  setenv("FDC_LIB_PATH", FDC_SOURCE_DIR "/lib", 1);
  /* The stored operating point: the level trim at 35 m/s, 2000 ft. */
  char op[256];
  snprintf(op, sizeof op, "%s/op.xml", dir);
  char *trim_argv[] = {"trim",   FDC_SOURCE_DIR "/diagrams/beaver.xml",
                       "--V",    "35",
                       "--H",    "609.6",
                       "--free", "de,da,dr,pz",
                       "-o",     op,
                       NULL};
  /* The trim's report is not a figure of the benchmark. */
  fflush(stdout);
  int saved = dup(1), null = open("/dev/null", O_WRONLY);
  if (saved < 0 || null < 0 || dup2(null, 1) < 0) return 1;
  int rc = fdc_cmd_trim(10, trim_argv);
  fflush(stdout);
  dup2(saved, 1);
  close(null);
  close(saved);
  if (rc != 0) return 1;
  write_plan("flights.xml", cases, 0, 60);
  write_plan("trims.xml", cases / 4 > 0 ? cases / 4 : 1, 1, 60);
  /* Memory: 2 s flights, so that many cases take little time. */
  const long small = 2000, large = 50000;
  write_plan("small.xml", small, 0, 2);
  write_plan("large.xml", large, 0, 2);

  double t1 = run_batch("flights.xml", "1"), c1 = last_cpu;
  double t2 = run_batch("flights.xml", "2"), c2 = last_cpu;
  double tt1 = run_batch("trims.xml", "1"), ct1 = last_cpu;
  double tt2 = run_batch("trims.xml", "2"), ct2 = last_cpu;
  long ntrims = cases / 4 > 0 ? cases / 4 : 1;

  /* One process per flight, as a shell loop would do it. */
  char cmd[1024];
  snprintf(cmd, sizeof cmd,
           "'%s' '%s/diagrams/beaver.xml' --init '%s' --set uaero.value='-0.11 0.0081 "
           "-0.0646 0' -o /dev/null",
           FDCRUN, FDC_SOURCE_DIR, op);
  int nproc = 20;
  double p0 = seconds();
  for (int i = 0; i < nproc; i++)
    if (system(cmd) != 0) return 1;
  double tp = (seconds() - p0) / nproc;

  double rss_small = peak_rss_mb("small.xml"), rss_large = peak_rss_mb("large.xml");
  double plain = plain_flight_ms(op, 200);
  FILE *o = stdout;
  fprintf(o, "the same 60 s flight by fdc_simulate alone: %.2f ms CPU\n", plain);
  fprintf(o,
          "60 s Beaver flights from a stored operating point, summary metrics only:\n");
  fprintf(o, "  1 thread : %ld cases in %.2f s = %.0f cases/s (%.2f ms CPU a case)\n",
          cases, t1, cases / t1, 1e3 * c1 / cases);
  fprintf(o, "  2 threads: %ld cases in %.2f s = %.0f cases/s (%.2f ms CPU a case)\n",
          cases, t2, cases / t2, 1e3 * c2 / cases);
  fprintf(o,
          "  scaling 1 -> 2 threads: %.2f x (linear 2; the goal, within 10 %%: at least "
          "1.8)\n",
          t1 / t2);
  fprintf(o, "  goal: at least 1000 cases/s on 2 threads: %s\n",
          cases / t2 >= 1000 ? "met" : "not met");
  fprintf(o, "with a level trim per case (V 35..45 m/s), then the flight:\n");
  fprintf(o, "  1 thread : %ld cases in %.2f s = %.0f cases/s (%.2f ms CPU a case)\n",
          ntrims, tt1, ntrims / tt1, 1e3 * ct1 / ntrims);
  fprintf(o,
          "  2 threads: %ld cases in %.2f s = %.0f cases/s (%.2f x 1 thread; %.2f ms CPU "
          "a case)\n",
          ntrims, tt2, ntrims / tt2, tt1 / tt2, 1e3 * ct2 / ntrims);
  fprintf(o, "one fdcrun process per flight: %.1f ms a flight = %.0f flights/s\n",
          tp * 1e3, 1 / tp);
  fprintf(o,
          "peak memory of fdcrun batch (2 threads, 2 s flights): %ld cases %.1f MB, %ld "
          "cases %.1f MB (%.2f x for %.0f x the cases)\n",
          small, rss_small, large, rss_large, rss_large / rss_small,
          (double)large / (double)small);
  char rm[300];
  snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
  return system(rm) == 0 ? 0 : 1;
}
