/*
 * bench_beaver: what one evaluation of the Beaver's right-hand side costs
 * through the runtime (fdc_model_derivatives on diagrams/beaver.xml),
 * next to the hand-fused functions of beaver_fused.c; the same 600 s
 * flight through ARKODE with each as the right-hand side; and the wall
 * time of 600 s flights through fdc_simulate with no output sink.
 *
 *   build/tests/bench/bench_beaver [DIAGRAM.xml]
 *   build/tests/bench/bench_beaver --loop runtime|fused|sparse N [DIAGRAM.xml]
 *
 * The second form only evaluates N times, for a profiler (perf, callgrind).
 * Figures only, printed; nothing here is a timed test. Before timing it
 * checks that runtime and fused functions give the same xdot (to 1e-12
 * relative) at three states, and exits 1 if they do not.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include "beaver_fused.h"
#include "bench_util.h"
#include "build.h"
#include "csvout.h"
#include "instance.h"
#include "model.h"
#include "oppoint.h"
#include "solver.h"

enum { NX = 12, BATCHES = 101 };

/* run: the run settings over the diagram's, or NULL. */
static fdc_model *load_with(const char *path, const fdc_run_overrides *run) {
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  const char *dirs[] = {FDC_SOURCE_DIR};
  fdc_build_options opt = {.run = run};
  fdc_model *m = fdc_model_load(path, dirs, 1, &opt, &d);
  if (!m) {
    fprintf(stderr, "bench_beaver: %s did not load\n", path);
    exit(3);
  }
  return m;
}

static fdc_model *load(const char *path) { return load_with(path, NULL); }

/* The numbers of parameter `name` of the block at `path`. */
static const double *param(fdc_model *m, const char *path, const char *name, int count) {
  fdc_model_block *mb = fdc_model_find_block(m, path);
  int k = mb ? fdc_param_index(mb->b.type, name) : -1;
  if (k < 0 || mb->values[k].count != count) {
    fprintf(stderr, "bench_beaver: no %s (%d values) on block '%s'\n", name, count, path);
    exit(3);
  }
  return mb->values[k].v;
}

/* The numbers of the Constant block `name` (an input of the aircraft). */
static double *input(fdc_model *m, const char *name, int count) {
  char ref[64], err[600] = "its width differs";
  double *slot;
  snprintf(ref, sizeof ref, "%s.y[1]", name);
  if (fdc_input_slot(m, ref, &slot, err, sizeof err) != 0 ||
      m->signals[fdc_model_find_block(m, name)->signal0].width != count) {
    fprintf(stderr, "bench_beaver: input %s: %s\n", name, err);
    exit(3);
  }
  return slot;
}

typedef struct bench {
  fdc_model *m;
  beaver_fused f;
  double *uaero, *uprop, *uwind;
  double x[NX], dx[NX];
} bench;

typedef struct state_case {
  const char *what;
  double x[NX], uaero[4], uprop[2], uwind[6];
} state_case;

static const state_case cases[] = {
    {"FDC 1.4 level trim",
     {35, 0.218893146, -0.0225956102, 0, 0, 0, 0, 0.218893146, 0, 0, 0, 609.6},
     {-0.108711003, 0.00809466546, -0.0645833321, 0},
     {1800, 21.3996401},
     {0, 0, 0, 0, 0, 0}},
    {"FDC 1.2 check case",
     {35, 0.21131, -0.020667, 0, 0, 0, 0, 0.19190, 0, 0, 0, 0},
     {-0.093083, 0.0096242, -0.049506, 0},
     {1800, 20},
     {0, 0, 0, 0, 0, 0}},
    {"manoeuvring in gusty wind",
     {42, 0.12, 0.05, 0.1, -0.05, 0.08, 0.3, 0.15, 0.2, 100, -50, 1000},
     {-0.1, 0.02, -0.03, 0.05},
     {2000, 22},
     {1.0, -0.5, 0.3, 0.1, -0.05, 0.02}},
};

static void set_case(bench *bn, const state_case *c) {
  memcpy(bn->x, c->x, sizeof bn->x);
  memcpy(bn->uaero, c->uaero, sizeof c->uaero);
  memcpy(bn->uprop, c->uprop, sizeof c->uprop);
  memcpy(bn->uwind, c->uwind, sizeof c->uwind);
}

/*
 * Runtime and fused function agree to 1e-12 relative. At a trimmed state
 * the first six derivatives are residuals of forces that cancel, so
 * there "relative" is taken against the same derivative at a state that
 * is not trimmed (the third case, checked first): the size its terms have.
 */
typedef void (*fused_fn)(const beaver_fused *, const double *, const double *,
                         const double *, const double *, double *);

static int check_agreement(bench *bn, fused_fn fused, const char *name) {
  double scale[NX] = {0};
  int ok = 1;
  for (int c = (int)(sizeof cases / sizeof cases[0]) - 1; c >= 0; c--) {
    set_case(bn, &cases[c]);
    double a[NX], b[NX];
    fdc_model_derivatives(bn->m, 0.0, bn->x, a);
    fused(&bn->f, bn->x, bn->uaero, bn->uprop, bn->uwind, b);
    double worst = 0;
    for (int i = 0; i < NX; i++) {
      if (c == 2) scale[i] = fmax(fabs(a[i]), fabs(b[i]));
      double ref = fmax(fmax(fabs(a[i]), fabs(b[i])), i < 6 ? scale[i] : 0.0);
      double rel = ref > 0 ? fabs(a[i] - b[i]) / ref : 0.0;
      worst = fmax(worst, rel);
    }
    printf("  %-10s %-28s max relative difference %.2g\n", name, cases[c].what, worst);
    if (!(worst <= 1e-12)) ok = 0;
  }
  return ok;
}

/* Median cost of one call of what over BATCHES batches of n calls [ns];
 *fastest gets the fastest batch's. */
static double time_it(void (*what)(bench *), bench *bn, int n, double *fastest) {
  double t[BATCHES];
  for (int k = 0; k < 3 * n; k++)
    what(bn); /* warm up */
  for (int b = 0; b < BATCHES; b++) {
    double t0 = now_ns();
    for (int k = 0; k < n; k++)
      what(bn);
    t[b] = (now_ns() - t0) / n;
  }
  double med = median(t, BATCHES); /* sorts t */
  *fastest = t[0];
  return med;
}

static void eval_runtime(bench *bn) { fdc_model_derivatives(bn->m, 0.0, bn->x, bn->dx); }
static void eval_outputs(bench *bn) { fdc_model_outputs(bn->m, 0.0, bn->x); }
static void eval_fused(bench *bn) {
  beaver_fused_xdot(&bn->f, bn->x, bn->uaero, bn->uprop, bn->uwind, bn->dx);
}
static void eval_sparse(bench *bn) {
  beaver_fused_xdot_sparse(&bn->f, bn->x, bn->uaero, bn->uprop, bn->uwind, bn->dx);
}

/*
 * Chained: the next state depends on this derivative, as a solver's
 * stages do, so one evaluation cannot start before the last has ended
 * (above, successive evaluations of the same state overlap in the
 * processor). The step of 1e-300 leaves the state as it is.
 */
static void advance(bench *bn) {
  for (int i = 0; i < NX; i++)
    bn->x[i] += 1e-300 * bn->dx[i];
}
static void chain_runtime(bench *bn) {
  eval_runtime(bn);
  advance(bn);
}
static void chain_fused(bench *bn) {
  eval_fused(bn);
  advance(bn);
}
static void chain_sparse(bench *bn) {
  eval_sparse(bn);
  advance(bn);
}

static double time_calls(const fdc_call *c, int n) {
  double t[BATCHES];
  for (int b = 0; b < BATCHES; b++) {
    double t0 = now_ns();
    for (int i = 0; i < n; i++)
      c->fn(c->b, 0.0);
    t[b] = (now_ns() - t0) / n;
  }
  return median(t, BATCHES);
}

/* The cost of each call of the derivative evaluation on its own. */
static void per_block(bench *bn, double total) {
  fdc_model *m = bn->m;
  enum { N = 20000 };
  printf("\nper call of the evaluation (the block function alone, median of %d x %d "
         "calls):\n",
         BATCHES, N);
  fdc_model_derivatives(m, 0.0, bn->x, bn->dx); /* binds states and derivatives */
  double sum = 0;
  for (int k = 0; k < m->plan.nrhs_calls; k++) {
    const fdc_call *c = &m->plan.rhs_calls[k];
    double ns = time_calls(c, N);
    sum += ns;
    printf("  %-28s %-10s %7.1f ns%s\n", c->b->path, c->b->type->name, ns,
           c->fn == c->b->type->derivative ? " (derivative)" : "");
  }
  int skipped = m->plan.nrhs - (m->plan.nrhs_calls - m->nstateful +
                                m->plan.nderivative_ins + m->plan.nwriters);
  printf(
      "  not called: %d of the %d blocks (Constants read in place, Muxes their drivers\n"
      "  write into, pass-throughs, and %d integrator(s), whose states and derivatives\n"
      "  the runtime copies itself)\n",
      skipped, m->plan.nrhs, m->plan.nstate_outs);
  printf("  sum of the calls %.1f ns; whole evaluation %.1f ns; the rest (loop, calls, "
         "copies) %.1f ns\n",
         sum, total, total - sum);
}

/* The same flight through ARKODE's ERKStep with the experiment's
   tolerances, the right-hand side the runtime or a fused function: what
   the runtime adds to a simulation, the solver's own work included. */
typedef struct ode_case {
  bench *bn;
  fused_fn fused; /* NULL: the runtime */
} ode_case;

static int ode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data) {
  ode_case *oc = data;
  bench *bn = oc->bn;
  const double *x = N_VGetArrayPointer(y);
  double *dx = N_VGetArrayPointer(ydot);
  if (oc->fused)
    oc->fused(&bn->f, x, bn->uaero, bn->uprop, bn->uwind, dx);
  else
    fdc_model_derivatives(bn->m, t, x, dx);
  return 0;
}

static double ode_flight(bench *bn, fused_fn fused, double seconds, long *nrhs) {
  fdc_model *m = bn->m;
  ode_case oc = {bn, fused};
  double t[5];
  for (int k = 0; k < 5; k++) {
    SUNContext ctx;
    if (SUNContext_Create(NULL, &ctx) != 0) exit(4);
    N_Vector y = N_VNew_Serial(m->nx, ctx);
    memcpy(N_VGetArrayPointer(y), m->x0, (size_t)m->nx * sizeof(double));
    double t0 = now_ns();
    void *mem = ERKStepCreate(ode_rhs, 0.0, y, ctx);
    int rc = mem ? 0 : -1;
    rc |= ERKStepSetUserData(mem, &oc);
    rc |= ERKStepSStolerances(mem, m->run.rtol, m->run.atol);
    rc |= ERKStepSetMaxNumSteps(mem, m->run.max_steps);
    double dt = m->run.dt_out > 0 ? m->run.dt_out : 0.1, tret = 0;
    /* Landing on each output time, as fdc_simulate does. */
    for (long i = 1; rc == 0 && tret < seconds; i++) {
      double tout = fmin((double)i * dt, seconds);
      rc = ERKStepSetStopTime(mem, tout) != 0 ||
           ERKStepEvolve(mem, tout, y, &tret, ARK_NORMAL) < 0;
    }
    t[k] = (now_ns() - t0) / 1e6;
    ERKStepGetNumRhsEvals(mem, nrhs);
    ERKStepFree(&mem);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    if (rc != 0) {
      fprintf(stderr, "bench_beaver: the ARKODE flight failed\n");
      exit(4);
    }
  }
  return median(t, 5);
}

/* A flight of `seconds` through fdc_simulate: median wall and CPU time of
   five runs, with no sink, or (csv) writing the diagram's log as CSV to a
   temporary file as fdcrun does. */
static void flight(const char *path, double seconds, int csv) {
  double t[5], cpu[5];
  fdc_run_result res;
  long bytes = 0;
  for (int k = 0; k < 5; k++) {
    fdc_run_overrides run = {.stop = seconds, .has_stop = 1};
    fdc_model *m = load_with(path, &run);
    FILE *out = csv ? tmpfile() : NULL;
    if (csv && !out) {
      fprintf(stderr, "bench_beaver: no temporary file\n");
      exit(5);
    }
    fdc_csv sink_data;
    fdc_sink sink = {fdc_csv_begin, fdc_csv_row, &sink_data};
    if (csv) fdc_csv_init(&sink_data, out);
    double t0 = wall_ns(), c0 = now_ns();
    int rc = fdc_simulate(m, NULL, csv ? &sink : NULL, NULL, &res);
    if (csv && (fdc_csv_finish(&sink_data) != 0 || fflush(out) != 0)) rc = 5;
    t[k] = (wall_ns() - t0) / 1e6;
    cpu[k] = (now_ns() - c0) / 1e6;
    if (csv) {
      bytes = ftell(out);
      fclose(out);
    }
    fdc_model_free(m);
    if (rc != 0) {
      fprintf(stderr, "bench_beaver: %s: run failed: %s\n", path, res.message);
      exit(4);
    }
  }
  const char *name = strrchr(path, '/');
  printf("  %-20s %4.0f s flight: %6.2f ms wall, %6.2f ms CPU (medians of 5); %ld steps, "
         "%ld rhs evaluations, %ld output rows",
         name ? name + 1 : path, seconds, median(t, 5), median(cpu, 5), res.steps,
         res.rhs_evals, res.rows);
  if (csv) printf(", %.1f MB of CSV", (double)bytes / 1e6);
  printf("\n");
}

static double scalar(fdc_model *m, const char *path, const char *name) {
  return param(m, path, name, 1)[0];
}

/* A line of the evaluation table: median and fastest batch, and the
   ratio to the first fused function. */
static void row(const char *what, double med, double fast, double ref, double ref_fast) {
  printf("  %-36s %7.1f ns  (%7.1f)", what, med, fast);
  if (ref > 0) printf("   %5.2fx (%5.2fx)", med / ref, fast / ref_fast);
  printf("\n");
}

int main(int argc, char **argv) {
  char path[1024], example[1024];
  snprintf(path, sizeof path, "%s/diagrams/beaver.xml", FDC_SOURCE_DIR);
  snprintf(example, sizeof example, "%s/diagrams/examples/elevator_step.xml",
           FDC_SOURCE_DIR);
  /* --loop WHAT N: only N evaluations, for a profiler. */
  const char *loop = NULL;
  long nloop = 0;
  if (argc > 3 && strcmp(argv[1], "--loop") == 0) {
    loop = argv[2];
    nloop = atol(argv[3]);
    argc -= 3;
    argv += 3;
  }
  const char *diagram = argc > 1 ? argv[1] : path;

  bench bn;
  bn.m = load(diagram);
  fdc_model *m = bn.m;
  if (m->nx != NX) {
    fprintf(stderr, "bench_beaver: %s has %d states, not the Beaver's 12\n", diagram,
            m->nx);
    return 3;
  }
  const char *atm = "beaver.airdata.atmosph";
  const beaver_fused_atmosphere air = {scalar(m, atm, "T0"),
                                       scalar(m, atm, "lambda"),
                                       scalar(m, atm, "p0"),
                                       scalar(m, atm, "R"),
                                       scalar(m, atm, "g0"),
                                       scalar(m, atm, "Rearth"),
                                       scalar(m, "beaver.engine.power", "rho0")};
  beaver_fused_init(&bn.f, param(m, "beaver.eom.odes.pqrdot", "GM1", 10),
                    param(m, "beaver.aero.aeromod", "AM", 6 * 19),
                    param(m, "beaver.engine.engmod", "EM", 6 * 4),
                    param(m, "beaver.engine.power", "Pcoef", 7),
                    param(m, "beaver.engine.power", "dptcoef", 2), &air);
  bn.uaero = input(m, "uaero", 4);
  bn.uprop = input(m, "uprop", 2);
  bn.uwind = input(m, "uwind", 6);
  state_case trimmed; /* the diagram's own inputs, for the flights */
  memcpy(trimmed.uaero, bn.uaero, sizeof trimmed.uaero);
  memcpy(trimmed.uprop, bn.uprop, sizeof trimmed.uprop);
  memcpy(trimmed.uwind, bn.uwind, sizeof trimmed.uwind);
  memcpy(trimmed.x, m->x0, sizeof trimmed.x);

  if (loop) {
    set_case(&bn, &cases[2]);
    void (*what)(bench *) = strcmp(loop, "fused") == 0    ? eval_fused
                            : strcmp(loop, "sparse") == 0 ? eval_sparse
                                                          : eval_runtime;
    for (long k = 0; k < nloop; k++)
      what(&bn);
    fdc_model_free(m);
    return 0;
  }

  printf("Beaver right-hand side: %s\n", diagram);
  printf("%d blocks in the diagram, %d evaluated for the derivatives in %d calls\n\n",
         m->nblocks, m->plan.nrhs, m->plan.nrhs_calls);
  printf("runtime and fused functions agree:\n");
  if (!check_agreement(&bn, beaver_fused_xdot, "fused") ||
      !check_agreement(&bn, beaver_fused_xdot_sparse, "sparse")) {
    fprintf(stderr, "bench_beaver: runtime and fused function disagree\n");
    return 1;
  }

  set_case(&bn, &cases[2]);
  enum { N = 20000 };
  double rt_min, fu_min, sp_min, all_min, crt_min, cfu_min, csp_min;
  double rt = time_it(eval_runtime, &bn, N, &rt_min);
  double fu = time_it(eval_fused, &bn, N, &fu_min);
  double sp = time_it(eval_sparse, &bn, N, &sp_min);
  double all = time_it(eval_outputs, &bn, N, &all_min);
  set_case(&bn, &cases[2]);
  double crt = time_it(chain_runtime, &bn, N, &crt_min);
  set_case(&bn, &cases[2]);
  double cfu = time_it(chain_fused, &bn, N, &cfu_min);
  set_case(&bn, &cases[2]);
  double csp = time_it(chain_sparse, &bn, N, &csp_min);
  set_case(&bn, &cases[2]);
  printf("\none evaluation, CPU time (median of %d batches of %d; fastest batch), and "
         "the\nratio to the fused function of the same arithmetic:\n",
         BATCHES, N);
  row("runtime, fdc_model_derivatives", rt, rt_min, fu, fu_min);
  row("fused, beaver_fused_xdot", fu, fu_min, 0, 0);
  row("fused to the Beaver's zero pattern", sp, sp_min, 0, 0);
  printf("  ratio runtime / zero-pattern fused     %5.2fx (%5.2fx)\n", rt / sp,
         rt_min / sp_min);
  row("every block, fdc_model_outputs", all, all_min, 0, 0);
  printf("chained, each state depending on the last derivative (as in a solver):\n");
  row("runtime", crt, crt_min, cfu, cfu_min);
  row("fused", cfu, cfu_min, 0, 0);
  row("fused to the Beaver's zero pattern", csp, csp_min, 0, 0);

  per_block(&bn, rt);

  set_case(&bn, &trimmed);
  printf("\nthe diagram's 600 s flight through ARKODE ERKStep alone (rtol %g, atol %g, "
         "CPU time,\nmedians of 5): the solver's work and the right-hand side's:\n",
         m->run.rtol, m->run.atol);
  long n_rt = 0, n_fu = 0;
  double f_rt = ode_flight(&bn, NULL, 600, &n_rt);
  double f_fu = ode_flight(&bn, beaver_fused_xdot, 600, &n_fu);
  printf("  right-hand side the runtime   %7.2f ms  (%ld evaluations)\n", f_rt, n_rt);
  printf("  right-hand side fused         %7.2f ms  (%ld evaluations)   ratio %.2fx\n",
         f_fu, n_fu, f_rt / f_fu);

  printf("\nflights through fdc_simulate, no output sink (the diagrams' experiment "
         "settings):\n");
  flight(path, 600, 0);
  flight(example, 600, 0);
  printf("the same writing the diagrams' log as CSV to a file:\n");
  flight(path, 600, 1);
  flight(example, 600, 1);
  fdc_model_free(m);
  return 0;
}
