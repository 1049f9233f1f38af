/*
 * A data file that many block instances read is read and parsed once per
 * model and shared (fdc_block_shared): a FromFile CSV inside a subsystem
 * used many times, and an aircraft data file read under several names.
 * Each use still counts toward the 64 MiB a diagram may read (that limit
 * is tested in test_untrusted_xml.c); here: the file is read once, memory
 * grows by far less than the number of uses, every instance gives the
 * same, correct signal, and two models built at once in two threads are
 * independent.
 */
#define _GNU_SOURCE
#include <malloc.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hard_support.h"
#include "rt_support.h"
#include "loader.h"
#include "shared.h"

/* The CSV: time k, value 2k + 1, k = 0 .. ROWS - 1: the signal is
   y(t) = 2t + 1 exactly, between rows and on them. */
enum { ROWS = 60000, USES = 48 };

static char dir[256];

static int setup(void **state) {
  (void)state;
  rt_tmpdir("shared", dir, sizeof dir);
  char path[512];
  snprintf(path, sizeof path, "%s/gust.csv", dir);
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  fputs("time,u\n", f);
  for (long k = 0; k < ROWS; k++)
    fprintf(f, "%ld,%ld\n", k, 2 * k + 1);
  fclose(f);
  /* The subsystem Gust reads the file; `uses` instances of it. */
  for (int uses = 1; uses <= USES; uses += USES - 1) {
    char name[64], text[8192];
    int n = snprintf(text, sizeof text,
                     "<diagram>\n  <subsystem type=\"Gust\">\n"
                     "    <block type=\"FromFile\" name=\"w\">"
                     "<param name=\"file\">gust.csv</param></block>\n"
                     "  </subsystem>\n");
    for (int i = 0; i < uses; i++)
      n += snprintf(text + n, sizeof text - (size_t)n,
                    "  <block type=\"Gust\" name=\"s%d\"/>\n", i);
    snprintf(text + n, sizeof text - (size_t)n, "</diagram>\n");
    snprintf(name, sizeof name, "uses%d.xml", uses);
    hs_write(dir, name, text);
  }
  return 0;
}

static int teardown(void **state) {
  (void)state;
  rt_rm_rf(dir);
  return 0;
}

/* Bytes the heap holds now (arena and mapped blocks), by glibc's
   allocator; where another one has replaced it (ASan's, valgrind's) that
   says 0, and the resident set size stands in. */
static size_t heap_in_use(int resident) {
  if (!resident) {
    struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
  }
  long pages = 0, rss = 0;
  FILE *f = fopen("/proc/self/statm", "r");
  if (f) {
    if (fscanf(f, "%ld %ld", &pages, &rss) != 2) rss = 0;
    fclose(f);
  }
  return (size_t)rss * (size_t)sysconf(_SC_PAGESIZE);
}

static fdc_model *load_uses(int uses) {
  char name[64];
  snprintf(name, sizeof name, "uses%d.xml", uses);
  fdc_diag d;
  fdc_model *m = hs_load(dir, name, NULL, 0, &d);
  if (!m) fail_msg("%s", d.first);
  return m;
}

/* Every instance's output at a few times is 2t + 1 (0 if all hold). */
static int check_signals(fdc_model *m, int uses) {
  static const double times[] = {0, 0.25, 1234.5, 59998.75, 70000};
  for (size_t k = 0; k < sizeof times / sizeof *times; k++) {
    if (fdc_model_outputs(m, times[k], m->x0) != 0) return -1;
    double t = times[k] > ROWS - 1 ? ROWS - 1 : times[k]; /* held after the last row */
    for (int i = 0; i < uses; i++) {
      char ref[64], err[600];
      int s, e;
      snprintf(ref, sizeof ref, "s%d.w.y", i);
      if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) return -1;
      if (m->signals[s].data[0] != 2 * t + 1) {
        fprintf(stderr, "%s(%g) = %.17g, not %.17g\n", ref, times[k],
                m->signals[s].data[0], 2 * t + 1);
        return -1;
      }
    }
  }
  return 0;
}

static void test_one_read_for_many_uses(void **state) {
  (void)state;
  struct mallinfo2 probe = mallinfo2();
  int resident = probe.uordblks == 0 && probe.hblkhd == 0;
  /* A first build makes what every later one shares (the schema, the
     block registry): not counted. */
  fdc_model_free(load_uses(1));
  size_t before = heap_in_use(resident);
  fdc_model *one = load_uses(1);
  size_t grew_one = heap_in_use(resident) - before;
  assert_int_equal(fdc_shared_store_made(one->shared), 1);
  assert_int_equal(check_signals(one, 1), 0);
  fdc_model_free(one);

  before = heap_in_use(resident);
  fdc_model *many = load_uses(USES);
  size_t grew_many = heap_in_use(resident) - before;
  /* 48 blocks asked for the table; it was read and parsed once. */
  assert_int_equal(fdc_shared_store_requests(many->shared), USES);
  assert_int_equal(fdc_shared_store_made(many->shared), 1);
  assert_int_equal(check_signals(many, USES), 0);
  /* One table (60000 rows of 2 doubles, 0.96 MB at least) is most of
     what one use costs; 48 private tables would grow the heap 48 times
     that. Shared, the 47 more uses add their blocks and signals only. */
  assert_true(grew_one > (size_t)ROWS * 2 * sizeof(double));
  if (!(grew_many < 2 * grew_one))
    fail_msg("%d uses grew the heap by %zu bytes, one use by %zu", USES, grew_many,
             grew_one);
  print_message("one use: %zu bytes more, %d uses: %zu bytes more (%s)\n", grew_one, USES,
                grew_many, resident ? "resident set" : "heap");
  /* Every instance points at the one table. */
  const void *table = NULL;
  for (int i = 0; i < many->nblocks; i++) {
    const fdc_block *b = &many->blocks[i].b;
    if (strcmp(b->type->name, "FromFile") != 0) continue;
    if (!table) table = b->work;
    assert_ptr_equal(b->work, table);
  }
  assert_non_null(table);
  fdc_model_free(many);
}

/* A file that cannot be read as a table is refused at every use, with
   the same message (the failure is shared too). */
static void test_one_read_for_a_bad_file(void **state) {
  (void)state;
  hs_write(dir, "bad.csv", "time,u\n0,1\n0,2\n");
  hs_write(dir, "bad.xml",
           "<diagram>\n  <subsystem type=\"G\">\n"
           "    <block type=\"FromFile\" name=\"w\"><param name=\"file\">bad.csv</param>"
           "</block>\n  </subsystem>\n"
           "  <block type=\"G\" name=\"a\"/>\n  <block type=\"G\" name=\"b\"/>\n"
           "</diagram>\n");
  rt_diag rd;
  rt_diag_open(&rd);
  char path[512];
  snprintf(path, sizeof path, "%s/bad.xml", dir);
  fdc_model *m = fdc_model_load(path, NULL, 0, NULL, &rd.d);
  assert_null(m);
  const char *text = rt_diag_text(&rd);
  /* Both uses are refused, each naming the line of the file. */
  const char *first = strstr(text, "bad.csv:3: time 0 is not after 0 on line 2");
  assert_non_null(first);
  assert_non_null(strstr(first + 1, "bad.csv:3: time 0 is not after 0 on line 2"));
  rt_diag_close(&rd);
}

typedef struct built {
  fdc_model *m;
  long made;
} built;

static void *build_in_thread(void *arg) {
  built *b = arg;
  b->m = load_uses(USES);
  b->made = fdc_shared_store_made(b->m->shared);
  return NULL;
}

/* Two models of one diagram built at once: each reads the file once into
   its own store, and freeing one leaves the other whole. */
static void test_two_models_in_two_threads(void **state) {
  (void)state;
  built both[2] = {{0}, {0}};
  pthread_t th[2];
  for (int i = 0; i < 2; i++)
    assert_int_equal(pthread_create(&th[i], NULL, build_in_thread, &both[i]), 0);
  for (int i = 0; i < 2; i++)
    pthread_join(th[i], NULL);
  assert_non_null(both[0].m);
  assert_non_null(both[1].m);
  assert_int_equal(both[0].made, 1);
  assert_int_equal(both[1].made, 1);
  assert_ptr_not_equal(both[0].m->shared, both[1].m->shared);
  fdc_model_free(both[0].m);
  assert_int_equal(check_signals(both[1].m, USES), 0);
  fdc_model_free(both[1].m);
}

/* An aircraft data file read under two names is parsed once: the loader
   holds two documents (the diagram and the data file), and each name
   finds its entry in the one copy. */
static void test_data_file_under_two_names(void **state) {
  (void)state;
  hs_write(dir, "aircraft.xml",
           "<parameters>\n  <param name=\"mass\">1200</param>\n</parameters>\n");
  hs_write(dir, "two.xml",
           "<diagram>\n  <data href=\"aircraft.xml\" as=\"left\"/>\n"
           "  <data href=\"aircraft.xml\" as=\"right\"/>\n"
           "  <block type=\"Constant\" name=\"a\"><param name=\"value\" "
           "ref=\"left.mass\"/></block>\n"
           "  <block type=\"Constant\" name=\"b\"><param name=\"value\" "
           "ref=\"right.mass\"/></block>\n</diagram>\n");
  char path[512];
  snprintf(path, sizeof path, "%s/two.xml", dir);
  fdc_diag d;
  fdc_diag_init(&d, NULL);
  fdc_loader l;
  assert_int_equal(fdc_loader_load(&l, path, NULL, 0, &d), 0);
  assert_int_equal(l.ndocs, 2);
  xmlNode *left = fdc_loader_find_data(&l, "left.mass");
  xmlNode *right = fdc_loader_find_data(&l, "right.mass");
  assert_non_null(left);
  assert_ptr_equal(left, right);
  /* Each name counts toward the total: the diagram and the data file
     twice. */
  struct stat st_two, st_data;
  assert_int_equal(stat(path, &st_two), 0);
  snprintf(path, sizeof path, "%s/aircraft.xml", dir);
  assert_int_equal(stat(path, &st_data), 0);
  assert_int_equal(l.bytes, st_two.st_size + 2 * st_data.st_size);
  fdc_loader_free(&l);
  fdc_model *m = hs_load(dir, "two.xml", NULL, 0, &d);
  if (!m) fail_msg("%s", d.first);
  assert_int_equal(fdc_model_outputs(m, 0, m->x0), 0);
  for (int i = 0; i < 2; i++) {
    int s, e;
    char err[600];
    assert_int_equal(fdc_model_find_signal(m, i ? "b.y" : "a.y", &s, &e, err, sizeof err),
                     0);
    assert_true(m->signals[s].data[0] == 1200);
  }
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_one_read_for_many_uses),
      cmocka_unit_test(test_one_read_for_a_bad_file),
      cmocka_unit_test(test_two_models_in_two_threads),
      cmocka_unit_test(test_data_file_under_two_names),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
