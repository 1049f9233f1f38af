/*
 * bench_build: how long loading and building large diagrams takes, for the
 * shapes that would be quadratic if a lookup scanned all names or a chain
 * were swept once per link, and for a data file read by many instances
 * (read and parsed once, shared). Prints figures; asserts nothing about time
 * (tests/runtime/test_untrusted_numbers.c checks the results at a tenth
 * of these sizes).
 *
 *   bench_build [SCALE]     SCALE multiplies the sizes (default 1)
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "build.h"

static double seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A chain of n pass-through subsystems, each stage read by a Gain. */
static void write_chain(FILE *f, int n) {
  fputs("<diagram>\n<subsystem type=\"P\"><inport name=\"u\"/><outport name=\"y\"/>"
        "<connect from=\"u\" to=\"y\"/></subsystem>\n"
        "<block type=\"Constant\" name=\"c\"><param name=\"value\">1 2</param></block>\n",
        f);
  for (int i = 0; i < n; i++)
    fprintf(f,
            "<block type=\"P\" name=\"p%d\"/><block type=\"Gain\" name=\"g%d\">"
            "<param name=\"K\">2</param></block>\n",
            i, i);
  fputs("<connect from=\"c.y\" to=\"p0.u\"/>\n", f);
  for (int i = 1; i < n; i++)
    fprintf(f, "<connect from=\"p%d.y\" to=\"p%d.u\"/>\n", i - 1, i);
  for (int i = 0; i < n; i++)
    fprintf(f, "<connect from=\"p%d.y\" to=\"g%d.u\"/>\n", i, i);
  fputs("</diagram>\n", f);
}

/* n Gains in a line whose widths follow their input, declared last first. */
static void write_widths(FILE *f, int n) {
  fputs("<diagram>\n", f);
  for (int i = n - 1; i >= 0; i--)
    fprintf(f, "<block type=\"Gain\" name=\"g%d\"><param name=\"K\">2</param></block>\n",
            i);
  fputs(
      "<block type=\"Constant\" name=\"c\"><param name=\"value\">1 2 3</param></block>\n"
      "<connect from=\"c.y\" to=\"g0.u\"/>\n",
      f);
  for (int i = 1; i < n; i++)
    fprintf(f, "<connect from=\"g%d.y\" to=\"g%d.u\"/>\n", i - 1, i);
  fputs("</diagram>\n", f);
}

/* n instances of a subsystem whose FromFile reads one CSV of 60000 rows
   (0.8 MB, in the same directory): read and parsed once however large n
   is, so the time should hardly grow with n. */
static char shared_csv[64];

static void write_shared_file(FILE *f, int n) {
  fprintf(f,
          "<diagram>\n<subsystem type=\"G\"><block type=\"FromFile\" name=\"w\">"
          "<param name=\"file\">%s</param></block></subsystem>\n",
          strrchr(shared_csv, '/') + 1);
  for (int i = 0; i < n; i++)
    fprintf(f, "<block type=\"G\" name=\"g%d\"/>\n", i);
  fputs("</diagram>\n", f);
}

static void write_csv(void) {
  snprintf(shared_csv, sizeof shared_csv, "/tmp/fdc-bench-gust-XXXXXX");
  int fd = mkstemp(shared_csv);
  FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
  if (!f) {
    perror("mkstemp");
    exit(1);
  }
  fputs("time,u\n", f);
  for (long k = 0; k < 60000; k++)
    fprintf(f, "%ld,%ld\n", k, 2 * k + 1);
  fclose(f);
}

static void measure(const char *what, int n, void (*write)(FILE *, int)) {
  char path[] = "/tmp/fdc-bench-build-XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) {
    perror("mkstemp");
    exit(1);
  }
  FILE *f = fdopen(fd, "w");
  write(f, n);
  fclose(f);
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  double t0 = seconds();
  fdc_model *m = fdc_model_load(path, NULL, 0, NULL, &d);
  double t1 = seconds();
  printf("  %-44s n = %7d: %8.1f ms (%d blocks)\n", what, n, 1e3 * (t1 - t0),
         m ? m->nblocks : -1);
  fdc_model_free(m);
  unlink(path);
}

int main(int argc, char **argv) {
  int scale = argc > 1 ? atoi(argv[1]) : 1;
  if (scale < 1) scale = 1;
  printf("load + build, wall time:\n");
  for (int k = 1; k <= 4; k *= 2) {
    measure("chain of pass-through subsystems", 10000 * k * scale, write_chain);
    measure("widths following inputs, declared last first", 15000 * k * scale,
            write_widths);
  }
  /* At most 80 uses: each counts 0.8 MB toward the 64 MiB a diagram reads. */
  write_csv();
  for (int n = 1; n <= 64; n *= 8)
    measure("one CSV read by n FromFile instances", n, write_shared_file);
  unlink(shared_csv);
  return 0;
}
