/* batch.c: `fdcrun batch`, cases on worker threads (see batch.h). */
#define _POSIX_C_SOURCE 200809L
#include "batch.h"
#include "progress.h"

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "batch_plan.h"
#include "batch_runner.h"
#include "batch_table.h"
#include "fdc/status.h"
#include "matfile.h"
#include "numfmt.h"
#include "outfile.h"

static const char usage[] =
    "usage: fdcrun batch PLAN.xml [-o RESULTS.csv|RESULTS.mat] [options]\n"
    "       fdcrun batch merge -o RESULTS.csv PART.csv...\n"
    "\n"
    "Runs every case of a batch plan (docs/batch.md) and writes one row per case.\n"
    "  -o FILE          the results table (default: standard output); a name\n"
    "                   ending in .mat writes a MAT file (one variable a column)\n"
    "  --threads N      worker threads (default: the number of cores)\n"
    "  --shard K/N      run only the K-th of N equal parts of the cases (1 <= K <= N)\n"
    "  -I DIR           add DIR to the library path\n"
    "  --quiet, -q      no progress line on the terminal\n"
    "exit codes: 0 every case succeeded, 4 some case failed (its row says why),\n"
    "  2 bad command line, 3 invalid plan or diagram, 5 output error, 7 interrupted.\n";

static volatile sig_atomic_t interrupted;

static void on_signal(int sig) {
  (void)sig;
  interrupted = 1;
}

/* A case that has run, on its way to the table: its CSV row, or, for a
   MAT table, its numbers (index, values, metrics) and message. */
typedef struct done_case {
  int status;
  char *row;
  double *numbers;
  char *message;
} done_case;

static void done_free(done_case *d) {
  if (!d) return;
  free(d->row);
  free(d->numbers);
  free(d->message);
  free(d);
}

typedef struct study {
  const fdc_batch_plan *plan;
  fdc_batch_runner **runners;
  int mat; /* the table is a MAT file */
  long long next_take, next_write, end;
  done_case **ring; /* cases done but not yet written, by case % cap */
  long long cap;
  pthread_mutex_t mu;
  pthread_cond_t taken, done;
} study;

typedef struct worker {
  study *s;
  int id;
} worker;

static const char *status_word(int status) {
  switch (status) {
  case FDC_OK:
    return "ok";
  case FDC_ERR_NO_TRIM:
    return "no-trim";
  case FDC_ERR_SOLVER:
    return "solver-failed";
  case FDC_ERR_DIAGRAM:
    return "invalid-case";
  case FDC_ERR_USAGE:
    return "bad-trim-request";
  case FDC_ERR_IO:
    return "io-error";
  case FDC_ERR_MEMORY:
    return "out-of-memory";
  default:
    return "failed";
  }
}

/* The fewest significant digits (15 to 17) that read back as v exactly:
   a drawn value in the table is the value the case ran with. */
static int shortest(double v, char *out) {
  int n = 0;
  for (int digits = 15; digits <= 17; digits++) {
    n = sprintf(out, "%.*g", digits, v);
    if (strtod(out, NULL) == v) break;
  }
  return n;
}

/* One case's row; NULL when out of memory. */
static char *format_row(const fdc_batch_plan *p, long long index, const double *values,
                        const fdc_batch_outcome *o) {
  size_t cap = 64 + 26 * (size_t)(p->nvars + p->nmetrics) + 2 * strlen(o->message) + 8;
  char *row = malloc(cap), *w = row;
  if (!row) return NULL;
  w += sprintf(w, "%lld", index);
  for (int k = 0; k < p->nvars; k++) {
    *w++ = ',';
    w += shortest(values[k], w);
  }
  w += sprintf(w, ",%s,", status_word(o->status));
  if (o->message[0]) {
    *w++ = '"';
    for (const char *c = o->message; *c; c++) {
      if (*c == '"') *w++ = '"';
      *w++ = (*c == '\n' || *c == '\r') ? ' ' : *c;
    }
    *w++ = '"';
  }
  for (int k = 0; k < p->nmetrics; k++) {
    *w++ = ',';
    if (isfinite(o->metrics[k])) w += fdc_format_g15(o->metrics[k], w);
  }
  *w++ = '\n';
  *w = '\0';
  return row;
}

static void *work(void *arg) {
  worker *wk = arg;
  study *s = wk->s;
  const fdc_batch_plan *p = s->plan;
  double *values = malloc(((size_t)p->nvars + 1) * sizeof(double));
  fdc_batch_outcome out;
  out.metrics = malloc(((size_t)p->nmetrics + 1) * sizeof(double));
  for (;;) {
    pthread_mutex_lock(&s->mu);
    while (s->next_take < s->end && s->next_take >= s->next_write + s->cap &&
           !interrupted)
      pthread_cond_wait(&s->taken, &s->mu);
    if (s->next_take >= s->end || interrupted) {
      pthread_mutex_unlock(&s->mu);
      break;
    }
    long long i = s->next_take++;
    pthread_mutex_unlock(&s->mu);
    done_case *d = values && out.metrics ? calloc(1, sizeof *d) : NULL;
    if (d) {
      fdc_batch_case_values(p, i, values);
      fdc_batch_runner_run(s->runners[wk->id], i, values, &out);
      d->status = out.status;
      if (!s->mat) {
        d->row = format_row(p, i, values, &out);
      } else {
        d->numbers =
            malloc(((size_t)p->nvars + (size_t)p->nmetrics + 1) * sizeof(double));
        d->message = strdup(out.message);
        if (d->numbers) {
          d->numbers[0] = (double)i;
          memcpy(d->numbers + 1, values, (size_t)p->nvars * sizeof(double));
          memcpy(d->numbers + 1 + p->nvars, out.metrics,
                 (size_t)p->nmetrics * sizeof(double));
        }
      }
    }
    /* A case without its row or numbers (out of memory) ends the study. */
    if (d && !d->row && !(d->numbers && d->message)) d->status = -1;
    pthread_mutex_lock(&s->mu);
    s->ring[i % s->cap] = d ? d : calloc(1, sizeof *d);
    pthread_cond_broadcast(&s->done);
    pthread_mutex_unlock(&s->mu);
  }
  free(values);
  free(out.metrics);
  return NULL;
}

typedef struct options {
  const char *plan, *output;
  int threads, shard, nshards;
  int quiet; /* --quiet: no progress line */
  const char **lib_dirs;
  int nlib_dirs;
} options;

static int parse_options(options *o, int argc, char **argv) {
  memset(o, 0, sizeof *o);
  o->lib_dirs = calloc((size_t)argc + 1, sizeof *o->lib_dirs);
  if (!o->lib_dirs) return -1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *next = i + 1 < argc ? argv[i + 1] : NULL;
    int takes = strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0 ||
                strcmp(a, "--threads") == 0 || strcmp(a, "--shard") == 0 ||
                strcmp(a, "-I") == 0;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) return 1;
    if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) {
      o->quiet = 1;
      continue;
    }
    if (takes && !next) {
      fprintf(stderr, "fdcrun: batch: %s needs a value\n", a);
      return -1;
    }
    if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
      o->output = next;
    } else if (strcmp(a, "--threads") == 0) {
      char *end;
      long n = strtol(next, &end, 10);
      if (end == next || *end || n < 1 || n > 1024) {
        fprintf(stderr, "fdcrun: batch: --threads '%s': give a whole number 1 to 1024\n",
                next);
        return -1;
      }
      o->threads = (int)n;
    } else if (strcmp(a, "--shard") == 0) {
      char *end;
      long k = strtol(next, &end, 10), n = 0;
      if (*end == '/') n = strtol(end + 1, &end, 10);
      if (*end || n < 1 || n > 1000000 || k < 1 || k > n) {
        fprintf(stderr,
                "fdcrun: batch: --shard '%s': write K/N with 1 <= K <= N (the K-th of N "
                "parts)\n",
                next);
        return -1;
      }
      o->shard = (int)k;
      o->nshards = (int)n;
    } else if (strcmp(a, "-I") == 0) {
      o->lib_dirs[o->nlib_dirs++] = next;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "fdcrun: batch: unknown option '%s' (see fdcrun batch --help)\n",
              a);
      return -1;
    } else if (o->plan) {
      fprintf(stderr, "fdcrun: batch: more than one plan given ('%s' and '%s')\n",
              o->plan, a);
      return -1;
    } else {
      o->plan = a;
      continue;
    }
    i++;
  }
  if (!o->plan) {
    fprintf(stderr, "fdcrun: batch: no plan given (see fdcrun batch --help)\n");
    return -1;
  }
  return 0;
}

static void write_header(FILE *f, const fdc_batch_plan *p, const options *o) {
  char ident[200];
  fdc_batch_identity(ident, sizeof ident, p->hash, p->seed, p->ncases, o->shard,
                     o->nshards);
  fprintf(f, "%s\ncase", ident);
  for (int k = 0; k < p->nvars; k++)
    fprintf(f, ",%s", p->vars[k].name);
  fputs(",status,message", f);
  for (int k = 0; k < p->nmetrics; k++)
    fprintf(f, ",%s", p->metrics[k].name);
  fputc('\n', f);
}

/* Runs the cases with the runners made, writing rows in case order.
   Returns the number of failed cases, or -1 (out of memory). */
/* Where the rows go: a CSV file, or a MAT table's spools. */
typedef struct table_out {
  FILE *csv;
  fdc_mat_table *mat;
} table_out;

/* One case into the table; 0, or -1 (out of memory, or a MAT spool
   that could not be written). */
static int write_case(const table_out *out, const done_case *d) {
  if (d->status < 0) return -1;
  if (out->csv) {
    fputs(d->row, out->csv); /* an error shows when the file is closed */
    return 0;
  }
  const char *words[2] = {status_word(d->status), d->message};
  return fdc_mat_table_row(out->mat, d->numbers, words);
}

static long long run_study(study *s, int nthreads, long long first, const table_out *out,
                           fdc_progress *progress) {
  pthread_t *tid = calloc((size_t)nthreads, sizeof *tid);
  worker *wk = calloc((size_t)nthreads, sizeof *wk);
  s->cap = 8LL * nthreads;
  s->ring = calloc((size_t)s->cap, sizeof *s->ring);
  if (!tid || !wk || !s->ring) {
    free(tid);
    free(wk);
    free(s->ring);
    return -1;
  }
  s->next_take = s->next_write = first;
  pthread_mutex_init(&s->mu, NULL);
  pthread_cond_init(&s->taken, NULL);
  pthread_cond_init(&s->done, NULL);
  int started = 0;
  for (int t = 0; t < nthreads; t++) {
    wk[t].s = s;
    wk[t].id = t;
    if (pthread_create(&tid[t], NULL, work, &wk[t]) == 0)
      started++;
    else
      break;
  }
  long long failed = started ? 0 : -1;
  while (started && s->next_write < s->end) {
    pthread_mutex_lock(&s->mu);
    done_case **slot = &s->ring[s->next_write % s->cap];
    while (!*slot && !interrupted) {
      /* Woken by a finished case, or every 0.2 s to notice Ctrl-C. */
      struct timespec until;
      clock_gettime(CLOCK_REALTIME, &until);
      until.tv_nsec += 200000000L;
      if (until.tv_nsec >= 1000000000L) {
        until.tv_sec++;
        until.tv_nsec -= 1000000000L;
      }
      pthread_cond_timedwait(&s->done, &s->mu, &until);
    }
    done_case *d = *slot;
    *slot = NULL;
    if (d) s->next_write++;
    pthread_cond_broadcast(&s->taken);
    pthread_mutex_unlock(&s->mu);
    if (!d) break; /* interrupted */
    if (write_case(out, d) != 0) {
      failed = -1;
      done_free(d);
      break;
    }
    if (d->status != FDC_OK) failed++;
    done_free(d);
    fdc_progress_cases(progress, s->next_write - first);
  }
  fdc_progress_done(progress);
  if (failed < 0 || s->next_write < s->end) {
    pthread_mutex_lock(&s->mu);
    s->end = s->next_take; /* no more cases taken */
    pthread_cond_broadcast(&s->taken);
    pthread_mutex_unlock(&s->mu);
  }
  for (int t = 0; t < started; t++)
    pthread_join(tid[t], NULL);
  for (long long i = 0; i < s->cap; i++)
    done_free(s->ring[i]);
  free(s->ring);
  free(tid);
  free(wk);
  pthread_mutex_destroy(&s->mu);
  pthread_cond_destroy(&s->taken);
  pthread_cond_destroy(&s->done);
  return failed;
}

/* The MAT table's variables, named after the CSV header's columns. */
static int finish_mat(fdc_mat_table *mat, const fdc_batch_plan *p, const options *o,
                      FILE *err) {
  char ident[200];
  fdc_batch_identity(ident, sizeof ident, p->hash, p->seed, p->ncases, o->shard,
                     o->nshards);
  int n = 3 + p->nvars + p->nmetrics, k = 0;
  char **columns = calloc((size_t)n, sizeof *columns);
  int *is_word = calloc((size_t)n, sizeof *is_word);
  int rc = -1;
  if (columns && is_word) {
    columns[k++] = "case";
    for (int v = 0; v < p->nvars; v++)
      columns[k++] = p->vars[v].name;
    is_word[k] = is_word[k + 1] = 1;
    columns[k++] = "status";
    columns[k++] = "message";
    for (int m = 0; m < p->nmetrics; m++)
      columns[k++] = p->metrics[m].name;
    /* "# fdc batch plan=..." without the comment mark */
    rc = fdc_mat_table_finish(mat, ident + 2, columns, is_word, n);
  } else {
    fdc_mat_table_abandon(mat);
    snprintf(mat->message, sizeof mat->message, "out of memory");
  }
  if (rc != 0) fprintf(err, "fdcrun: batch: %s; no results file written\n", mat->message);
  free(columns);
  free(is_word);
  return rc;
}

/* Runs the study; messages go to err. catch_signals: Ctrl-C and SIGTERM
   end it cleanly (the command; a library caller keeps its own handlers). */
static int run_plan(const options *o, FILE *err, int catch_signals) {
  fdc_diag diag;
  fdc_diag_init(&diag, err);
  fdc_batch_plan plan;
  if (fdc_batch_plan_load(&plan, o->plan, &diag) != 0) {
    fdc_batch_plan_free(&plan);
    return FDC_ERR_DIAGRAM;
  }
  long long first = 0, end = plan.ncases;
  if (o->nshards) fdc_batch_shard_range(plan.ncases, o->shard, o->nshards, &first, &end);
  int nthreads = o->threads;
  if (nthreads <= 0) {
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    nthreads = cores > 0 ? (int)(cores < 1024 ? cores : 1024) : 1;
  }
  if (end - first < nthreads) nthreads = end - first > 0 ? (int)(end - first) : 1;
  /* Every runner is made here, before any thread starts: loading touches
     the library path and the schema, which are not for threads. The
     first reports what is wrong with the plan; the others are the same. */
  study s = {&plan,
             calloc((size_t)nthreads, sizeof(fdc_batch_runner *)),
             0,
             0,
             0,
             end,
             NULL,
             0,
             PTHREAD_MUTEX_INITIALIZER,
             PTHREAD_COND_INITIALIZER,
             PTHREAD_COND_INITIALIZER};
  int rc = s.runners ? FDC_OK : FDC_ERR_MEMORY;
  for (int t = 0; t < nthreads && rc == FDC_OK; t++) {
    s.runners[t] = fdc_batch_runner_new(&plan, o->lib_dirs, o->nlib_dirs, &diag);
    if (!s.runners[t]) rc = diag.errors ? FDC_ERR_DIAGRAM : FDC_ERR_MEMORY;
  }
  /* A MAT file by its name, as for a run; CSV otherwise. */
  char ext[8];
  s.mat = o->output && strcmp(fdc_file_extension(o->output, ext, sizeof ext), "mat") == 0;
  fdc_batch_file out;
  fdc_mat_table mat;
  table_out to = {NULL, s.mat ? &mat : NULL};
  if (rc == FDC_OK && s.mat) {
    if (fdc_mat_table_begin(&mat, o->output, 1 + plan.nvars + plan.nmetrics, 2) != 0) {
      fprintf(err, "fdcrun: batch: %s\n", mat.message);
      rc = FDC_ERR_IO;
    }
  } else if (rc == FDC_OK && fdc_batch_file_open(&out, o->output) != 0) {
    rc = FDC_ERR_IO;
  }
  if (rc == FDC_OK) {
    if (catch_signals) {
      struct sigaction sa;
      memset(&sa, 0, sizeof sa);
      sa.sa_handler = on_signal;
      sigaction(SIGINT, &sa, NULL);
      sigaction(SIGTERM, &sa, NULL);
    }
    if (!s.mat) {
      write_header(out.f, &plan, o);
      to.csv = out.f;
    }
    /* One progress line on fdcrun's terminal (not from the library call). */
    fdc_progress progress;
    fdc_progress_init_cases(&progress, catch_signals ? stderr : NULL, end - first,
                            o->quiet);
    long long failed = run_study(&s, nthreads, first, &to, &progress);
    if (failed < 0 || interrupted) {
      if (s.mat && mat.err)
        fprintf(err, "fdcrun: batch: %s; no results file written\n", mat.message);
      else
        fprintf(err, "fdcrun: batch: %s; no results file written\n",
                failed < 0 ? "out of memory" : "interrupted");
      if (s.mat)
        fdc_mat_table_abandon(&mat);
      else
        fdc_batch_file_abandon(&out);
      rc = s.mat && mat.err ? FDC_ERR_IO
           : failed < 0     ? FDC_ERR_MEMORY
                            : FDC_ERR_INTERRUPT;
    } else if (s.mat ? finish_mat(&mat, &plan, o, err) != 0
                     : fdc_batch_file_commit(&out) != 0) {
      rc = FDC_ERR_IO;
    } else {
      if (failed > 0)
        fprintf(err, "fdcrun: batch: %lld of %lld case%s failed (see their rows)\n",
                failed, end - first, end - first == 1 ? "" : "s");
      rc = failed > 0 ? FDC_ERR_SOLVER : FDC_OK;
    }
  }
  for (int t = 0; s.runners && t < nthreads; t++)
    fdc_batch_runner_free(s.runners[t]);
  free(s.runners);
  fdc_batch_plan_free(&plan);
  return rc;
}

int fdc_cmd_batch(int argc, char **argv) {
  if (argc >= 2 && strcmp(argv[1], "merge") == 0)
    return fdc_batch_merge(argc - 1, argv + 1);
  options o;
  int rc = parse_options(&o, argc, argv);
  if (rc != 0) {
    if (rc > 0) fputs(usage, stdout);
    free(o.lib_dirs);
    return rc > 0 ? FDC_OK : FDC_ERR_USAGE;
  }
  rc = run_plan(&o, stderr, 1);
  free(o.lib_dirs);
  return rc;
}

int fdc_batch_run(const char *plan, const char *output, int threads, int shard,
                  int nshards, char *message, size_t len) {
  options o;
  memset(&o, 0, sizeof o);
  o.plan = plan;
  o.output = output;
  o.threads = threads;
  if (message && len) message[0] = '\0';
  if (!plan || !output || threads < 0 || nshards < 0 ||
      (nshards > 0 && (shard < 1 || shard > nshards))) {
    if (message)
      snprintf(message, len, "fdc_batch_run: a plan, an output and 1 <= K <= N");
    return FDC_ERR_USAGE;
  }
  o.shard = shard;
  o.nshards = nshards;
  char *text = NULL;
  size_t size = 0;
  FILE *err = open_memstream(&text, &size);
  if (!err) return FDC_ERR_MEMORY;
  int rc = run_plan(&o, err, 0);
  fclose(err);
  /* The first line is the first error (or the count of failed cases). */
  if (message && len && text)
    snprintf(message, len, "%.*s", (int)strcspn(text, "\n"), text);
  free(text);
  return rc;
}
