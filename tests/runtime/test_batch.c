/*
 * test_batch.c: `fdcrun batch` and its plan: the draws' distributions
 * against their closed forms, reproducibility across threads and shards
 * (byte for byte), a case against the same flight run by `fdcrun --set`,
 * a failing case among good ones, and bad plans refused with located
 * errors and no results file.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "rt_support.h"

#include <math.h>

#include <matio.h>

#include "batch_plan.h"

static char dir[512];

static void write_plan(const char *name, const char *text) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  rt_write_file(path, text);
}

static rt_run_result batch(const char *args) {
  char cmd[4096];
  snprintf(cmd, sizeof cmd, "batch %s", args);
  return rt_fdcrun(dir, cmd);
}

static char *result(const char *name) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return rt_read_file(path);
}

/* Writes the plan plan_fmt (its %s: the source tree) as name, runs it with
   opts into out, checks the exit status and returns the table. */
static char *run_study(const char *name, const char *plan_fmt, const char *opts,
                       const char *out, int status) {
  char plan[4000], args[3000];
  snprintf(plan, sizeof plan, plan_fmt, FDC_SOURCE_DIR);
  write_plan(name, plan);
  snprintf(args, sizeof args, "'%s/%s' %s -o '%s/%s'", dir, name, opts, dir, out);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, status);
  rt_run_free(&r);
  char *t = result(out);
  assert_non_null(t);
  return t;
}

/* Field k (0-based) of CSV line text, unquoted fields only. */
static double field(const char *line, int k) {
  for (int i = 0; i < k; i++) {
    line = strchr(line, ',');
    assert_non_null(line);
    line++;
  }
  return strtod(line, NULL);
}

static fdc_batch_plan load_plan(const char *name, const char *text) {
  write_plan(name, text);
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  fdc_batch_plan p;
  assert_int_equal(fdc_batch_plan_load(&p, path, &d), 0);
  return p;
}

/* Sample means of the draws against the distributions' closed-form means;
   20000 draws give a standard error below 1 % of the spread. */
static void test_draws(void **state) {
  (void)state;
  fdc_batch_plan p = load_plan(
      "draws.xml", "<batch diagram='x.xml' seed='7'><random draws='20000'>"
                   "<uniform name='u' target='a' lo='2' hi='4'/>"
                   "<normal name='n' target='b' mean='0' sd='1' lo='0'/>"
                   "<normal name='t' target='c' mean='10' sd='2' lo='9' hi='11'/>"
                   "<lognormal name='l' target='d' mu='0' sigma='0.5'/>"
                   "<seed name='s' target='e'/></random></batch>");
  assert_int_equal(p.ncases, 20000);
  double sum[5] = {0}, v[5];
  for (long long i = 0; i < p.ncases; i++) {
    fdc_batch_case_values(&p, i, v);
    assert_true(v[0] > 2 && v[0] < 4);
    assert_true(v[1] >= 0);
    assert_true(v[2] >= 9 && v[2] <= 11);
    assert_true(v[3] > 0);
    assert_true(v[4] >= 1 && v[4] <= 2147483647 && v[4] == floor(v[4]));
    for (int k = 0; k < 5; k++)
      sum[k] += v[k];
  }
  /* uniform: (2 + 4) / 2 = 3, sd 0.577 -> se 0.004 */
  assert_true(fabs(sum[0] / 20000 - 3) < 0.02);
  /* half-normal: phi(0) / (1 - Phi(0)) = 0.39894 / 0.5 = 0.79788, se 0.0043 */
  assert_true(fabs(sum[1] / 20000 - 0.79788) < 0.02);
  /* symmetric truncation about the mean: the mean stays 10 */
  assert_true(fabs(sum[2] / 20000 - 10) < 0.02);
  /* log-normal: exp(mu + sigma^2 / 2) = exp(0.125) = 1.13315, sd 0.604 -> se 0.0043 */
  assert_true(fabs(sum[3] / 20000 - 1.13315) < 0.02);
  /* A case's values depend on its index alone: draw case 12345 again. */
  double again[5], first[5];
  fdc_batch_case_values(&p, 12345, first);
  fdc_batch_case_values(&p, 3, again);
  fdc_batch_case_values(&p, 12345, again);
  assert_memory_equal(first, again, sizeof first);
  fdc_batch_plan_free(&p);
}

/* The grid: the last variable fastest, times the draws. */
static void test_grid_order(void **state) {
  (void)state;
  fdc_batch_plan p = load_plan(
      "grid.xml", "<batch diagram='x.xml'><grid>"
                  "<values name='a' target='a' list='1 2'/>"
                  "<range name='b' target='b' from='0' to='1' count='3'/>"
                  "</grid><random draws='2'><seed target='s'/></random></batch>");
  assert_int_equal(p.ncases, 12);
  double v[3];
  fdc_batch_case_values(&p, 0, v);
  assert_true(v[0] == 1 && v[1] == 0);
  fdc_batch_case_values(&p, 3, v); /* point 1: a = 1, b = 0.5 */
  assert_true(v[0] == 1 && v[1] == 0.5);
  fdc_batch_case_values(&p, 11, v); /* point 5: a = 2, b = 1 */
  assert_true(v[0] == 2 && v[1] == 1);
  fdc_batch_plan_free(&p);
}

/* The grid of level trims: at 35 m/s and 2000 ft it finds FDC 1.4's
   published trim (beaver-model.md: de = -0.108711003, pz = 21.3996401,
   alpha = 0.218893146). */
static void test_level_trims(void **state) {
  (void)state;
  char args[1500];
  snprintf(args, sizeof args,
           "diagrams/studies/level_trims.xml --threads 2 -o '%s/lt.csv'", dir);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, 0);
  char *t = result("lt.csv");
  assert_non_null(t);
  char line[2000];
  int found = 0;
  for (int k = 2; rt_line(t, k, line, sizeof line) == 0; k++) {
    if (field(line, 1) == 35 && field(line, 2) == 609.6) {
      found = 1;
      assert_true(strstr(line, ",ok,") != NULL);
      assert_true(fabs(field(line, 5) - 0.218893146) < 1e-7);
      assert_true(fabs(field(line, 6) - -0.108711003) < 1e-7);
      assert_true(fabs(field(line, 7) - 21.3996401) < 1e-5);
    }
  }
  assert_true(found);
  assert_int_equal(rt_count_lines(t), 2 + 20);
  free(t);
  rt_run_free(&r);
}

static const char small_plan[] =
    "<batch diagram='%s/diagrams/examples/elevator_step.xml' seed='99' stop='2'>"
    "<grid><values name='de' target='de_step.final[1]' list='-0.01 -0.03'/></grid>"
    "<random draws='5'>"
    "<normal name='mass' target='aircraft.GM1[10]' mean='2288' sd='80' lo='2000' "
    "hi='2500'/>"
    "<uniform name='V0' target='beaver.x.V' lo='33' hi='37'/></random>"
    "<metric name='H' of='final' signal='beaver.x.H'/>"
    "<metric name='qmax' of='max' signal='beaver.x.q'/>"
    "<metric name='qrms' of='rms' signal='beaver.x.q'/></batch>";

/* One table whatever the threads or shards. */
static void test_threads_and_shards(void **state) {
  (void)state;
  char plan[2000], args[4000];
  snprintf(plan, sizeof plan, small_plan, FDC_SOURCE_DIR);
  write_plan("small.xml", plan);
  const char *runs[] = {"--threads 1 -o '%s/t1.csv'", "--threads 2 -o '%s/t2.csv'",
                        "--threads 2 --shard 1/3 -o '%s/p1.csv'",
                        "--threads 1 --shard 2/3 -o '%s/p2.csv'",
                        "--threads 2 --shard 3/3 -o '%s/p3.csv'"};
  for (int i = 0; i < 5; i++) {
    char opts[1500];
    snprintf(opts, sizeof opts, runs[i], dir);
    snprintf(args, sizeof args, "'%s/small.xml' %s", dir, opts);
    rt_run_result r = batch(args);
    assert_int_equal(r.status, 0);
    rt_run_free(&r);
  }
  snprintf(args, sizeof args, "merge -o '%s/m.csv' '%s/p2.csv' '%s/p3.csv' '%s/p1.csv'",
           dir, dir, dir, dir);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, 0);
  rt_run_free(&r);
  char *t1 = result("t1.csv"), *t2 = result("t2.csv"), *m = result("m.csv");
  assert_non_null(t1);
  assert_int_equal(rt_count_lines(t1), 2 + 10);
  assert_string_equal(t1, t2);
  assert_string_equal(t1, m);
  free(t1);
  free(t2);
  free(m);
}

/* A case of the table is the flight `fdcrun --set` makes with the same
   values: the final height agrees to every printed digit. */
static void test_case_is_the_single_run(void **state) {
  (void)state;
  char args[3000], line[2000];
  char *t = result("t1.csv");
  assert_non_null(t);
  assert_int_equal(rt_line(t, 2 + 7, line, sizeof line), 0); /* case 7: de -0.03 */
  char mass[64], v0[64];
  double de = field(line, 1);
  assert_true(de == -0.03);
  const char *c = strchr(strchr(line, ',') + 1, ',') + 1;
  snprintf(mass, sizeof mass, "%.*s", (int)strcspn(c, ","), c);
  c = strchr(c, ',') + 1;
  snprintf(v0, sizeof v0, "%.*s", (int)strcspn(c, ","), c);
  /* mass through the data entry, V0 as the first element of x0 */
  snprintf(
      args, sizeof args,
      "diagrams/examples/elevator_step.xml --stop 2 --log beaver.x.H "
      "--set 'de_step.final=-0.03 0 0 0' "
      "--set 'beaver.GM1=1.5875 14.63 23.23 5368.39 6928.93 11158.75 0 117.64 0 %s' "
      "--set 'beaver.x0=%s 0.218893146 -0.0225956102 0 0 0 0 0.218893146 0 0 0 609.6'",
      mass, v0);
  rt_run_result r = rt_fdcrun(dir, args);
  assert_int_equal(r.status, 0);
  char last[200];
  assert_int_equal(rt_line(r.out, rt_count_lines(r.out) - 1, last, sizeof last), 0);
  const char *H = strchr(last, ',') + 1;
  char want[100];
  snprintf(want, sizeof want, ",%.*s,", (int)strcspn(H, "\n"), H);
  assert_non_null(strstr(line, want));
  free(t);
  rt_run_free(&r);
}

/* Cases that change only inputs run on one model, put back between them:
   the third case (the first's value again, after a trim and a flight with
   another) gives the first's row, and both are the flight `fdcrun --set`
   makes afresh. */
static void test_model_reset_between_cases(void **state) {
  (void)state;
  char line[2000], first[2000];
  char *t = run_study("reset.xml",
                      "<batch diagram='%s/diagrams/beaver.xml' stop='3'><grid>"
                      "<values name='de' target='uaero.y.de' list='-0.1 -0.12 -0.1'/>"
                      "</grid><metric name='q' of='final' signal='beaver.x.q'/>"
                      "<metric name='H' of='min' signal='beaver.x.H'/></batch>",
                      "--threads 1", "reset.csv", 0);
  assert_int_equal(rt_line(t, 2, first, sizeof first), 0);
  assert_int_equal(rt_line(t, 4, line, sizeof line), 0);
  assert_string_equal(strchr(first, ','), strchr(line, ','));
  assert_int_equal(rt_line(t, 3, line, sizeof line), 0);
  /* the second case's metrics differ */
  assert_non_null(strstr(line, ",ok,,"));
  assert_string_not_equal(strstr(first, ",ok,,"), strstr(line, ",ok,,"));
  rt_run_result f = rt_fdcrun(dir, "diagrams/beaver.xml --stop 3 --log beaver.x.q "
                                   "--set 'uaero.value=-0.1 0.0080946660498036269 "
                                   "-0.06458331425498709 0'");
  assert_int_equal(f.status, 0);
  char last[200], want[220];
  assert_int_equal(rt_line(f.out, rt_count_lines(f.out) - 1, last, sizeof last), 0);
  snprintf(want, sizeof want, ",ok,,%s,", strchr(last, ',') + 1);
  assert_non_null(strstr(first, want));
  free(t);
  rt_run_free(&f);
  /* With a trim per case (which writes the initial states and the inputs):
     the third case starts where the first did, not where the second ended. */
  t = run_study("reset2.xml",
                "<batch diagram='%s/diagrams/beaver.xml' stop='3'><grid>"
                "<values name='V' target='trim.V' list='35 45 35'/></grid>"
                "<trim free='de,da,dr,pz'/>"
                "<metric name='de' of='trim' var='de'/>"
                "<metric name='q' of='max' signal='beaver.x.q'/></batch>",
                "--threads 1", "reset2.csv", 0);
  assert_int_equal(rt_line(t, 2, first, sizeof first), 0);
  assert_int_equal(rt_line(t, 4, line, sizeof line), 0);
  assert_string_equal(strchr(first, ','), strchr(line, ','));
  free(t);
}

/* The last value of column col (0-based) of a CSV log, as written. */
static void last_field(const char *csv, int col, char *out, size_t len) {
  char line[4000];
  assert_int_equal(rt_line(csv, rt_count_lines(csv) - 1, line, sizeof line), 0);
  const char *c = line;
  for (int i = 0; i < col; i++)
    c = strchr(c, ',') + 1;
  snprintf(out, len, "%.*s", (int)strcspn(c, ",\n"), c);
}

/* A summary row evaluates only the blocks its metrics read (here Vc and
   Re from air-data blocks nothing else needs, Cm from the aerodynamics
   the derivatives need, H a state); the same plan with every case's full
   log evaluates every output at every row. The two tables agree byte for
   byte after the identity line (which names each plan's own bytes), and
   the final H of each case is the last H of its log. */
static void test_summary_is_the_full_logs(void **state) {
  (void)state;
  const char *body =
      "<batch diagram='%s/diagrams/beaver.xml' stop='4'><grid>"
      "<values name='de' target='uaero.y.de' list='-0.1 -0.115 -0.13'/></grid>"
      "<metric name='Vc_max' of='max' signal='beaver.yad2.Vc'/>"
      "<metric name='Re_rms' of='rms' signal='beaver.yad3.Re'/>"
      "<metric name='Cm_min' of='min' signal='beaver.Caero.Cm'/>"
      "<metric name='q_rms' of='rms' signal='beaver.x.q'/>"
      "<metric name='H' of='final' signal='beaver.x.H'/>%s</batch>";
  char plan[3000], logs[1100], args[3000];
  snprintf(logs, sizeof logs, "<case-log dir='%s/logs'/>", dir);
  snprintf(args, sizeof args, "mkdir -p '%s/logs'", dir);
  assert_int_equal(system(args), 0);
  const char *names[2] = {"sum.xml", "full.xml"};
  for (int k = 0; k < 2; k++) {
    snprintf(plan, sizeof plan, body, FDC_SOURCE_DIR, k ? logs : "");
    write_plan(names[k], plan);
    snprintf(args, sizeof args, "'%s/%s' --threads 2 -o '%s/%s.csv'", dir, names[k], dir,
             names[k]);
    rt_run_result r = batch(args);
    assert_int_equal(r.status, 0);
    rt_run_free(&r);
  }
  char *sum = result("sum.xml.csv"), *full = result("full.xml.csv");
  assert_non_null(sum);
  assert_non_null(full);
  assert_int_equal(rt_count_lines(sum), 2 + 3);
  assert_string_equal(strchr(sum, '\n'), strchr(full, '\n'));
  for (int c = 0; c < 3; c++) {
    char name[64], line[2000], H[64], want[80];
    snprintf(name, sizeof name, "logs/case-%06d.csv", c);
    char *log = result(name);
    assert_non_null(log);
    /* the log: time, then beaver.x (V alpha beta p q r psi theta phi xe ye H) */
    last_field(log, 12, H, sizeof H);
    assert_int_equal(rt_line(sum, 2 + c, line, sizeof line), 0);
    snprintf(want, sizeof want, ",%s", H);
    size_t n = strlen(line), w = strlen(want);
    assert_true(n > w && strcmp(line + n - w, want) == 0);
    free(log);
  }
  free(sum);
  free(full);
}

/* stop-time: when the diagram's stop condition (ground contact) ended
   the case's flight; the root function evaluates only what the condition
   reads, and the time and the last row are the ones `fdcrun --set` gives
   for the same flight, to every printed digit. A flight that stays up
   has no stop time. */
static void test_stop_time(void **state) {
  (void)state;
  char line[2000], last[300], want[400];
  char *t = run_study("stop.xml",
                      "<batch diagram='%s/diagrams/beaver.xml' stop='6'><grid>"
                      "<values name='H0' target='beaver.x.H' list='3 600'/>"
                      "<values name='de' target='uaero.y.de' list='-0.05'/></grid>"
                      "<metric name='t_ground' of='stop-time'/>"
                      "<metric name='H' of='final' signal='beaver.x.H'/></batch>",
                      "", "stop.csv", 0);
  rt_run_result f = rt_fdcrun(
      dir, "diagrams/beaver.xml --stop 6 --log beaver.x.H "
           "--set 'beaver.x0=35 0.21889310542981011 -0.02259560311541655 0 0 0 0 "
           "0.21889310542981008 0 0 0 3' --set 'uaero.value=-0.05 0.0080946660498036269 "
           "-0.06458331425498709 0'");
  assert_int_equal(f.status, 0);
  assert_non_null(strstr(f.err, "stop condition 'beaver.x.H below 0' reached"));
  assert_int_equal(rt_line(f.out, rt_count_lines(f.out) - 1, last, sizeof last), 0);
  assert_true(strtod(last, NULL) < 6);
  snprintf(want, sizeof want, "0,3,-0.05,ok,,%s", last);
  assert_int_equal(rt_line(t, 2, line, sizeof line), 0);
  assert_string_equal(line, want);
  assert_int_equal(rt_line(t, 3, line, sizeof line), 0);
  assert_true(strncmp(line, "1,600,-0.05,ok,,,", 17) == 0);
  free(t);
  rt_run_free(&f);
}

/* A case without a trim is a row with its status; the others go on. */
static void test_failing_case(void **state) {
  (void)state;
  char plan[2000], args[2000];
  snprintf(plan, sizeof plan,
           "<batch diagram='%s/diagrams/beaver.xml'><grid>"
           "<values target='trim.V' list='35 8 40'/></grid>"
           "<trim free='de,da,dr,pz' fly='false'/>"
           "<metric name='de' of='trim' var='de'/></batch>",
           FDC_SOURCE_DIR);
  write_plan("fail.xml", plan);
  snprintf(args, sizeof args, "'%s/fail.xml' -o '%s/f.csv'", dir, dir);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, 4);
  assert_non_null(strstr(r.err, "1 of 3 cases failed"));
  char *t = result("f.csv");
  char line[2000];
  assert_int_equal(rt_line(t, 3, line, sizeof line), 0);
  assert_true(strncmp(line, "1,8,no-trim,\"", 13) == 0);
  /* no metric for the case without a trim: the line ends in "," */
  assert_int_equal(line[strlen(line) - 1], ',');
  assert_int_equal(rt_line(t, 4, line, sizeof line), 0);
  assert_true(strncmp(line, "2,40,ok,,", 9) == 0);
  free(t);
  rt_run_free(&r);
}

/* Field k (0-based) of a CSV line, unquoted ("" doubled inside quotes). */
static void csv_field(const char *line, int k, char *out, size_t len) {
  const char *c = line;
  for (int f = 0;; f++) {
    size_t n = 0;
    if (*c == '"') {
      for (c++; *c && !(*c == '"' && c[1] != '"'); c++) {
        if (*c == '"') c++;
        if (f == k && n + 1 < len) out[n++] = *c;
      }
      if (*c == '"') c++;
    } else {
      for (; *c && *c != ',' && *c != '\n'; c++)
        if (f == k && n + 1 < len) out[n++] = *c;
    }
    if (f == k) {
      out[n] = '\0';
      return;
    }
    assert_true(*c == ',');
    c++;
  }
}

static void mat_string(matvar_t *cell, size_t i, char *out, size_t len) {
  matvar_t *s = Mat_VarGetCell(cell, (int)i);
  assert_non_null(s);
  assert_int_equal(s->class_type, MAT_C_CHAR);
  size_t n = s->dims[0] * s->dims[1];
  assert_true(n < len);
  memcpy(out, s->data, n);
  out[n] = '\0';
}

/* -o FILE.mat: the table of -o FILE.csv as MAT variables, read back with
   libmatio. Every column's name and every value agree: a drawn value
   exactly (the CSV writes it so that it reads back exactly), a metric to
   the CSV's 15 digits, an empty metric as NaN, status and message as
   strings; a case without a trim is among them. */
static void test_mat_table(void **state) {
  (void)state;
  char plan[2000], args[3000];
  snprintf(plan, sizeof plan,
           "<batch diagram='%s/diagrams/beaver.xml' seed='7' stop='1'><grid>"
           "<values name='V' target='trim.V' list='35 8 40'/></grid>"
           "<random draws='2'><uniform name='study' target='trim.H' lo='100' hi='2000'/>"
           "</random><trim free='de,da,dr,pz'/>"
           "<metric name='de' of='trim' var='de'/>"
           "<metric name='_q' of='max' signal='beaver.x.q'/>"
           "<metric name='H' of='final' signal='beaver.x.H'/></batch>",
           FDC_SOURCE_DIR);
  write_plan("mat.xml", plan);
  const char *outs[2] = {"t.csv", "t.mat"};
  for (int k = 0; k < 2; k++) {
    snprintf(args, sizeof args, "'%s/mat.xml' -o '%s/%s'", dir, dir, outs[k]);
    rt_run_result r = batch(args);
    assert_int_equal(r.status, 4); /* the cases at 8 m/s have no trim */
    rt_run_free(&r);
  }
  char *csv = result("t.csv");
  assert_non_null(csv);
  char path[1100], header[2000], ident[300], line[3000], want[1400], got[1400];
  snprintf(path, sizeof path, "%s/t.mat", dir);
  mat_t *f = Mat_Open(path, MAT_ACC_RDONLY);
  assert_non_null(f);
  /* the study: the CSV's first line without its "# " */
  assert_int_equal(rt_line(csv, 0, ident, sizeof ident), 0);
  matvar_t *study = Mat_VarRead(f, "study");
  assert_non_null(study);
  size_t n = study->dims[0] * study->dims[1];
  assert_int_equal(n, strlen(ident) - 2);
  assert_memory_equal(study->data, ident + 2, n);
  Mat_VarFree(study);
  assert_int_equal(rt_line(csv, 1, header, sizeof header), 0);
  matvar_t *columns = Mat_VarRead(f, "columns"), *vars = Mat_VarRead(f, "variables");
  assert_non_null(columns);
  assert_non_null(vars);
  const int ncol = 8; /* case V study status message de _q H */
  assert_int_equal(columns->dims[1], ncol);
  /* MATLAB names, unique: the file's own "study" is taken, a name begins
     with a letter */
  const char *want_vars[] = {"case",    "V",  "study_2", "status",
                             "message", "de", "v_q",     "H"};
  const int rows = 6;
  for (int k = 0; k < ncol; k++) {
    csv_field(header, k, want, sizeof want);
    mat_string(columns, (size_t)k, got, sizeof got);
    assert_string_equal(got, want);
    mat_string(vars, (size_t)k, got, sizeof got);
    assert_string_equal(got, want_vars[k]);
    matvar_t *v = Mat_VarRead(f, want_vars[k]);
    if (!v) fail_msg("no variable %s", want_vars[k]);
    assert_int_equal(v->dims[0], rows);
    assert_int_equal(v->dims[1], 1);
    for (int r = 0; r < rows; r++) {
      assert_int_equal(rt_line(csv, 2 + r, line, sizeof line), 0);
      csv_field(line, k, want, sizeof want);
      if (k == 3 || k == 4) {
        assert_int_equal(v->class_type, MAT_C_CELL);
        mat_string(v, (size_t)r, got, sizeof got);
        assert_string_equal(got, want);
        continue;
      }
      assert_int_equal(v->class_type, MAT_C_DOUBLE);
      double x = ((const double *)v->data)[r];
      if (!want[0]) {
        assert_true(isnan(x));
      } else if (k < 3) {
        assert_true(x == strtod(want, NULL));
      } else {
        snprintf(got, sizeof got, "%.15g", x);
        assert_string_equal(got, want);
      }
    }
    Mat_VarFree(v);
  }
  /* the no-trim rows carry their reason */
  assert_int_equal(rt_line(csv, 2 + 2, line, sizeof line), 0);
  assert_non_null(strstr(line, ",no-trim,\""));
  Mat_VarFree(columns);
  Mat_VarFree(vars);
  Mat_Close(f);
  free(csv);
  /* A MAT file that cannot be written: exit 5, nothing left. */
  snprintf(args, sizeof args, "'%s/mat.xml' -o '%s/no/such/dir/t.mat'", dir, dir);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, 5);
  rt_run_free(&r);
}

static void refused(const char *plan_body, const char *extra, int status,
                    const char *message) {
  char plan[3000], args[2000], out[1100];
  snprintf(plan, sizeof plan, "<batch diagram='%s/diagrams/beaver.xml'>\n%s\n</batch>\n",
           FDC_SOURCE_DIR, plan_body);
  write_plan("bad.xml", plan);
  snprintf(out, sizeof out, "%s/bad.csv", dir);
  snprintf(args, sizeof args, "'%s/bad.xml' %s -o '%s'", dir, extra, out);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, status);
  if (!strstr(r.err, message)) fail_msg("expected '%s' in: %s", message, r.err);
  assert_false(rt_exists(out));
  rt_run_free(&r);
}

static void test_bad_plans(void **state) {
  (void)state;
  refused(
      "<grid><values target='beaver.nosuch' list='1'/></grid>", "", 3,
      "bad.xml:2: error: 'beaver.nosuch' is no block parameter, data entry, input, state "
      "or trim setting");
  refused("<random draws='3'><uniform target='beaver.x.V' lo='5' hi='5'/></random>", "",
          3, "bad.xml:2: error: 'beaver.x.V': lo 5 must be below hi 5");
  refused(
      "<random draws='3'><normal target='beaver.x.V' mean='0' sd='1' lo='50' hi='60'/>"
      "</random>",
      "", 3, "bad.xml:2: error: 'beaver.x.V': the bounds hold no probability");
  refused("<random draws='3'><lognormal target='beaver.x.V' mu='0' sigma='1' hi='-1'/>"
          "</random>",
          "", 3, "bad.xml:2: error: 'beaver.x.V': a log-normal value is positive");
  refused("<grid><values target='aircraft.GM1[11]' list='1'/></grid>", "", 3,
          "bad.xml:2: error: 'aircraft.GM1[11]': the value is 1x10; there is no such "
          "element");
  refused("<metric of='max' signal='beaver.x.nosuch'/>", "", 3, "bad.xml:2: error:");
  refused("<case-log dir='no/such/dir'/>", "", 3, "bad.xml:2: error: case-log: '");
  refused("<grid><values target='beaver.x.V' list='35'/></grid>", "--shard 3/2", 2,
          "--shard '3/2': write K/N with 1 <= K <= N");
  refused("<grid><values target='beaver.x.V' list='35'/></grid>", "--shard 0/2", 2,
          "--shard '0/2'");
}

/* Parts of different studies (here: seeds) are not merged. */
static void test_merge_refuses_mixed_parts(void **state) {
  (void)state;
  char plan[2000], args[3000];
  for (int seed = 1; seed <= 2; seed++) {
    snprintf(plan, sizeof plan,
             "<batch diagram='%s/diagrams/beaver.xml' seed='%d' stop='0.5'>"
             "<random draws='4'><uniform target='beaver.x.V' lo='34' hi='36'/></random>"
             "<metric of='final' signal='beaver.x.V'/></batch>",
             FDC_SOURCE_DIR, seed);
    write_plan("mix.xml", plan);
    snprintf(args, sizeof args, "'%s/mix.xml' --shard %d/2 -o '%s/mix%d.csv'", dir, seed,
             dir, seed);
    rt_run_result r = batch(args);
    assert_int_equal(r.status, 0);
    rt_run_free(&r);
  }
  snprintf(args, sizeof args, "merge -o '%s/mixed.csv' '%s/mix1.csv' '%s/mix2.csv'", dir,
           dir, dir);
  rt_run_result r = batch(args);
  assert_int_equal(r.status, 2);
  assert_non_null(strstr(r.err, "mix2.csv:1: error: a part of another study"));
  char out[1100];
  snprintf(out, sizeof out, "%s/mixed.csv", dir);
  assert_false(rt_exists(out));
  rt_run_free(&r);
}

int main(void) {
  rt_tmpdir("batch", dir, sizeof dir);
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_draws),
      cmocka_unit_test(test_grid_order),
      cmocka_unit_test(test_level_trims),
      cmocka_unit_test(test_threads_and_shards),
      cmocka_unit_test(test_case_is_the_single_run),
      cmocka_unit_test(test_model_reset_between_cases),
      cmocka_unit_test(test_summary_is_the_full_logs),
      cmocka_unit_test(test_mat_table),
      cmocka_unit_test(test_stop_time),
      cmocka_unit_test(test_failing_case),
      cmocka_unit_test(test_bad_plans),
      cmocka_unit_test(test_merge_refuses_mixed_parts),
  };
  int failed = cmocka_run_group_tests(tests, NULL, NULL);
  if (!failed) rt_rm_rf(dir);
  return failed;
}
