/* lin_command.c: the command line of fdcrun lin (see analysis.h). */
#include "analysis.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis_args.h"
#include "cli.h"
#include "fdc/status.h"
#include "lin.h"
#include "oppoint.h"
#include "results.h"
#include "trim.h"

/* ---- fdcrun lin --------------------------------------------------------------- */

static const char lin_help[] =
    "usage: fdcrun lin DIAGRAM.xml [options]\n"
    "\n"
    "Linearises a diagram about an operating point (FDC's ACLIN): A, B, C, D of\n"
    "  d/dt (x - x0) = A (x - x0) + B (u - u0),  y - y0 = C (x - x0) + D (u - u0)\n"
    "by central differences, and prints the modes of A (eigenvalues, natural\n"
    "frequency, damping, period, time to half or double amplitude; flight modes\n"
    "named). See docs/trim-lin.md.\n"
    "\n"
    "  --init FILE        the operating point (from fdcrun trim); default: the\n"
    "                     diagram's initial states and Constant values\n"
    "  --input NAME=V     change an input of the operating point first\n"
    "  --subset LIST      linearise these states only (names, or flight-state element\n"
    "                     names: V,alpha,q,theta); the others stay at the point\n"
    "  --long             the longitudinal flight states V alpha q theta\n"
    "  --lat              the lateral flight states beta p r phi\n"
    "  --states PREFIX    the signal of the flight states (e.g. beaver.x)\n"
    "  --inputs LIST      the inputs u: Constant elements (uaero.y.de, de, or a whole\n"
    "                     uaero.y); default every element of the top-level Constants\n"
    "  --outputs LIST     the outputs y: states or signals (a whole signal gives all\n"
    "                     its elements), `log` for the logged signals (the diagram's\n"
    "                     <log>, or --log's); default the states\n"
    "  --perturb REL      relative difference step (default cbrt(eps) = 6.06e-6):\n"
    "                     h = REL * max(|v|, 1) for each variable v\n"
    "  -o FILE.m          write an Octave/MATLAB script: A B C D, x0 u0 y0 f0 and\n"
    "                     state_names, input_names, output_names\n"
    "  -o FILE.mat        the same as a MAT file, with the modes (modes, mode_names)\n"
    "  --plot FILE        the poles in the s-plane, modes named (PDF, SVG or PNG)\n"
    "  --txt PREFIX       write PREFIX_A.txt .. PREFIX_D.txt for numpy.loadtxt(f,\n"
    "                     ndmin=2), the names in # header lines\n"
    "  --set, -I          as for a run\n"
    "Without -o or --txt the matrices are printed (Octave syntax) after the modes.\n"
    "\n"
    "example: fdcrun trim diagrams/beaver.xml --V 35 --H 609.6 --free de,da,dr,pz\n"
    "           -o op.xml && fdcrun lin diagrams/beaver.xml --init op.xml --long\n";

typedef struct lin_opts {
  char **subset;
  int nsubset;
  char **inputs;
  int ninputs, inputs_given;
  char **outputs;
  int noutputs;
  const char *prefix;
  const char *txt;
  const char *plot; /* --plot FILE: the poles */
  double rel;
  int preset; /* 0, 1 long, 2 lat */
  assignment *sets;
  int nsets;
} lin_opts;

static int lin_extra(void *ctx, const char *opt, const char *arg) {
  lin_opts *o = ctx;
  if (strcmp(opt, "--long") == 0 || strcmp(opt, "--lat") == 0) {
    int p = opt[3] == 'o' ? 1 : 2;
    if (o->preset && o->preset != p) {
      fprintf(stderr, "fdcrun: give --long or --lat, not both\n");
      return -1;
    }
    o->preset = p;
    return 1;
  }
  if (strcmp(opt, "--subset") == 0) {
    if (analysis_need(opt, arg) != 0 ||
        analysis_add_words(&o->subset, &o->nsubset, arg) != 0)
      return -1;
    return 2;
  }
  if (strcmp(opt, "--inputs") == 0) {
    if (analysis_need(opt, arg) != 0 ||
        analysis_add_words(&o->inputs, &o->ninputs, arg) != 0)
      return -1;
    o->inputs_given = 1;
    return 2;
  }
  if (strcmp(opt, "--outputs") == 0) {
    if (analysis_need(opt, arg) != 0 ||
        analysis_add_words(&o->outputs, &o->noutputs, arg) != 0)
      return -1;
    return 2;
  }
  if (strcmp(opt, "--states") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    o->prefix = arg;
    return 2;
  }
  if (strcmp(opt, "--txt") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    o->txt = arg;
    return 2;
  }
  if (strcmp(opt, "--plot") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    if (!fdc_plot_format_ok(arg)) {
      fprintf(stderr,
              "fdcrun: lin: --plot %s: give a name ending in .pdf, .svg or .png\n", arg);
      return -1;
    }
    o->plot = arg;
    return 2;
  }
  if (strcmp(opt, "--perturb") == 0) {
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &o->rel) != 0) return -1;
    if (!(o->rel > 0 && o->rel < 0.1)) {
      fprintf(stderr, "fdcrun: --perturb must be between 0 and 0.1\n");
      return -1;
    }
    return 2;
  }
  if (strcmp(opt, "--input") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    assignment *g = realloc(o->sets, (size_t)(o->nsets + 1) * sizeof *g);
    if (!g) return -1;
    o->sets = g;
    if (analysis_parse_assignment(opt, arg, &o->sets[o->nsets]) != 0) return -1;
    o->nsets++;
    return 2;
  }
  return 0;
}

static const fdc_option lin_options[] = {
    {"input", 0, "NAME=V", "change an input of the operating point first", lin_extra},
    {"subset", 0, "LIST", "linearise these states only", lin_extra},
    {"long", 0, NULL, "the longitudinal flight states V alpha q theta", lin_extra},
    {"lat", 0, NULL, "the lateral flight states beta p r phi", lin_extra},
    {"states", 0, "PREFIX", "the signal of the flight states", lin_extra},
    {"inputs", 0, "LIST", "the inputs u", lin_extra},
    {"outputs", 0, "LIST", "the outputs y (states, signals, or log)", lin_extra},
    {"perturb", 0, "REL", "relative difference step", lin_extra},
    {"plot", 0, "FILE", "the poles in the s-plane (PDF, SVG or PNG)", lin_extra},
    {"txt", 0, "PREFIX", "write PREFIX_A.txt .. PREFIX_D.txt", lin_extra},
    {NULL, 0, NULL, NULL, NULL},
};

const fdc_option *fdc_lin_options(void) { return lin_options; }

static void print_modes(const fdc_mode *md, int n) {
  printf("modes of A:\n");
  printf("  %-32s %11s %9s %10s %10s  %s\n", "eigenvalue [1/s]", "wn [rad/s]", "damping",
         "period [s]", "T1/2 [s]", "mode");
  for (int k = 0; k < n; k++) {
    const fdc_mode *o = &md[k];
    char ev[64], per[32], th[32];
    if (o->im > 0)
      snprintf(ev, sizeof ev, "%.6g +- %.6gi", o->re, o->im);
    else
      snprintf(ev, sizeof ev, "%.6g", o->re);
    if (o->im > 0)
      snprintf(per, sizeof per, "%.4g", o->period);
    else
      snprintf(per, sizeof per, "-");
    if (!isfinite(o->t_half))
      snprintf(th, sizeof th, "-");
    else if (o->t_half > 0)
      snprintf(th, sizeof th, "%.4g", o->t_half);
    else
      snprintf(th, sizeof th, "T2 %.4g", -o->t_half);
    char damp[32];
    if (o->wn > 0)
      snprintf(damp, sizeof damp, "%.4f", o->zeta);
    else
      snprintf(damp, sizeof damp, "-");
    printf("  %-32s %11.5g %9s %10s %10s  %s\n", ev, o->wn, damp, per, th, o->name);
  }
  printf("  (T1/2: time to half amplitude; T2: time to double, for an unstable root)\n");
}

static void print_matrix(const char *name, const double *a, int rows, int cols) {
  if (rows == 0 || cols == 0) {
    printf("%s = zeros(%d, %d);\n", name, rows, cols);
    return;
  }
  printf("%s = [\n", name);
  for (int i = 0; i < rows; i++) {
    for (int j = 0; j < cols; j++)
      printf(" %13.6g", a[(size_t)i * (size_t)cols + (size_t)j]);
    printf(i + 1 < rows ? ";\n" : "\n");
  }
  printf("];\n");
}

/* The states to linearise: --long, --lat, --subset or every state. 0, or
   -1 after a message. */
static int pick_states(const fdc_model *m, const fdc_flight *fl, const lin_opts *o,
                       int *states, int *nstates) {
  char err[800];
  if (o->preset) {
    if (!fl->found) {
      fprintf(stderr,
              "fdcrun: lin: --%s needs flight states (V alpha beta p q r psi theta phi, "
              "found "
              "by element name); this diagram has none (--states PREFIX names them)\n",
              o->preset == 1 ? "long" : "lat");
      return -1;
    }
    static const int lng[] = {FDC_FL_V, FDC_FL_ALPHA, FDC_FL_Q, FDC_FL_THETA};
    static const int lat[] = {FDC_FL_BETA, FDC_FL_P, FDC_FL_R, FDC_FL_PHI};
    for (int k = 0; k < 4; k++)
      states[(*nstates)++] = fl->idx[o->preset == 1 ? lng[k] : lat[k]];
  } else if (o->nsubset) {
    for (int k = 0; k < o->nsubset; k++) {
      int s = fdc_resolve_state(m, fl, o->subset[k], err, sizeof err);
      if (s < 0) {
        fprintf(stderr, "fdcrun: lin: --subset: %s\n", err);
        return -1;
      }
      int dup = 0;
      for (int j = 0; j < *nstates; j++)
        dup |= states[j] == s;
      if (!dup) states[(*nstates)++] = s;
    }
  } else {
    for (int i = 0; i < m->nx; i++)
      states[(*nstates)++] = i;
  }
  return 0;
}

/* The inputs u: --inputs, or every element of the top-level Constants.
   FDC_OK, or the exit status after a message. */
static int pick_inputs(fdc_model *m, const lin_opts *o, fdc_input_list *in) {
  char err[800];
  if (o->inputs_given) {
    for (int k = 0; k < o->ninputs; k++)
      if (fdc_resolve_inputs(m, o->inputs[k], in, err, sizeof err) != 0) {
        fprintf(stderr, "fdcrun: lin: --inputs: %s\n", err);
        return FDC_ERR_USAGE;
      }
  } else if (fdc_top_inputs(m, in) != 0) {
    return FDC_ERR_MEMORY;
  }
  return FDC_OK;
}

/* The outputs y: --outputs (with `log`), or the states. FDC_OK, or the
   exit status after a message. */
static int pick_outputs(fdc_model *m, const fdc_flight *fl, const lin_opts *o,
                        const int *states, int nstates, fdc_lin_output **out, int *nout) {
  char err[800];
  if (o->noutputs) {
    for (int k = 0; k < o->noutputs; k++) {
      if (strcmp(o->outputs[k], "log") == 0) {
        /* The diagram's log (or --log's), signal by signal. */
        for (int i = 0; i < m->nlog; i++) {
          const fdc_signal *sg = &m->signals[m->log[i].signal];
          char name[300];
          if (m->log[i].element >= 0)
            fdc_element_name(sg, m->log[i].element, name, sizeof name);
          else
            snprintf(name, sizeof name, "%s", sg->name);
          if (fdc_lin_resolve_output(m, fl, name, out, nout, err, sizeof err) != 0) {
            fprintf(stderr, "fdcrun: lin: --outputs log: %s\n", err);
            return FDC_ERR_USAGE;
          }
        }
        continue;
      }
      if (fdc_lin_resolve_output(m, fl, o->outputs[k], out, nout, err, sizeof err) != 0) {
        fprintf(stderr, "fdcrun: lin: --outputs: %s\n", err);
        return FDC_ERR_USAGE;
      }
    }
  } else {
    for (int k = 0; k < nstates; k++)
      if (fdc_lin_resolve_output(m, fl, m->state_names[states[k]], out, nout, err,
                                 sizeof err) != 0) {
        return FDC_ERR_MEMORY;
      }
  }
  return FDC_OK;
}

/* A note when the operating point is not a steady state (heading,
   position and height aside). */
static void note_unsteady(const fdc_linear *lin, const fdc_flight *fl) {
  double f0max = 0;
  int f0arg = -1;
  for (int i = 0; i < lin->nx; i++) {
    /* Heading, position and height move in steady flight. */
    int role = fdc_flight_role(fl, lin->xstate[i]);
    if (role == FDC_FL_PSI || role == FDC_FL_XE || role == FDC_FL_YE || role == FDC_FL_H)
      continue;
    if (fabs(lin->f0[i]) > f0max) f0max = fabs(lin->f0[i]), f0arg = i;
  }
  if (f0arg >= 0 && f0max > 1e-8)
    printf("note: not a steady state: d/dt %s = %.3g at the operating point (fdcrun trim "
           "makes one)\n",
           lin->xname[f0arg], lin->f0[f0arg]);
}

/* The names and the matrices on stdout (Octave syntax). */
static void print_linear(const fdc_linear *lin) {
  printf("states:");
  for (int i = 0; i < lin->nx; i++)
    printf(" %s", lin->xname[i]);
  printf("\ninputs:");
  for (int i = 0; i < lin->nu; i++)
    printf(" %s", lin->uname[i]);
  printf("\noutputs:");
  for (int i = 0; i < lin->ny; i++)
    printf(" %s", lin->yname[i]);
  printf("\n");
  print_matrix("A", lin->A, lin->nx, lin->nx);
  print_matrix("B", lin->B, lin->nx, lin->nu);
  print_matrix("C", lin->C, lin->ny, lin->nx);
  print_matrix("D", lin->D, lin->ny, lin->nu);
}

int fdc_cmd_lin(int argc, char **argv) {
  lin_opts o;
  memset(&o, 0, sizeof o);
  o.rel = fdc_lin_default_step();
  fdc_cli cli;
  memset(&cli, 0, sizeof cli);
  cli.extra = lin_options;
  cli.command = "lin";
  cli.extra_ctx = &o;
  int status = FDC_ERR_USAGE;
  fdc_model *m = NULL;
  fdc_input_list in = {0};
  fdc_lin_output *out = NULL;
  int nout = 0;
  int *states = NULL;
  int nstates = 0;
  fdc_linear lin;
  memset(&lin, 0, sizeof lin);
  fdc_mode *md = NULL;
  char err[800];
  int rc = fdc_cli_parse_more(&cli, argc, argv);
  if (rc != 0) {
    if (rc > 0) fputs(lin_help, stdout);
    status = rc > 0 ? FDC_OK : FDC_ERR_USAGE;
    goto out;
  }
  if (o.preset && o.nsubset) {
    fprintf(stderr, "fdcrun: --%s and --subset: give one\n",
            o.preset == 1 ? "long" : "lat");
    goto out;
  }
  if (cli.run.output) {
    size_t n = strlen(cli.run.output);
    if ((n < 3 || strcmp(cli.run.output + n - 2, ".m") != 0) &&
        !fdc_lin_mat_output(cli.run.output)) {
      fprintf(stderr,
              "fdcrun: lin: -o writes an Octave/MATLAB script and needs a name ending in "
              ".m (or .mat for a MAT file; for numpy use --txt PREFIX)\n");
      goto out;
    }
  }
  m = analysis_load(&cli, &status);
  if (!m) goto out;
  if (analysis_apply_inputs(m, o.sets, o.nsets, NULL) != 0) goto out;
  fdc_flight fl;
  if (fdc_flight_find(m, o.prefix, &fl, err, sizeof err) != 0) {
    fprintf(stderr, "fdcrun: lin: %s\n", err);
    goto out;
  }
  /* States. */
  states = malloc(((size_t)m->nx + 1) * sizeof(int));
  if (!states) goto out;
  if (pick_states(m, &fl, &o, states, &nstates) != 0) goto out;
  status = pick_inputs(m, &o, &in);
  if (status != FDC_OK) goto out;
  status = pick_outputs(m, &fl, &o, states, nstates, &out, &nout);
  if (status != FDC_OK) goto out;
  status = FDC_ERR_USAGE;
  if (fdc_linearise(m, states, nstates, &in, out, nout, o.rel, &lin, err, sizeof err) !=
      0) {
    fprintf(stderr, "fdcrun: lin: %s\n", err);
    status = FDC_ERR_SOLVER;
    goto out;
  }
  char what[700];
  snprintf(what, sizeof what, "%s about %s (%d states, %d inputs, %d outputs)",
           cli.diagram, cli.init_file ? cli.init_file : "its initial state", lin.nx,
           lin.nu, lin.ny);
  printf("linear model of %s\n", what);
  note_unsteady(&lin, &fl);
  double V0 = fl.found ? m->x0[fl.idx[FDC_FL_V]] : 0.0;
  int nm = fdc_lin_modes(&lin, &fl, V0, &md, err, sizeof err);
  if (nm < 0) {
    fprintf(stderr, "fdcrun: lin: %s\n", err);
    status = FDC_ERR_SOLVER;
    goto out;
  }
  if (nm > 0) print_modes(md, nm);
  status = FDC_OK;
  if (fdc_lin_results(&lin, md, nm, cli.run.output, o.plot, cli.diagram, cli.init_file) !=
      0) {
    status = FDC_ERR_IO;
    goto out;
  }
  if (cli.run.output && !fdc_lin_mat_output(cli.run.output)) {
    if (fdc_lin_write_octave(&lin, cli.run.output, what) != 0) {
      fprintf(stderr, "fdcrun: %s: cannot write: %s\n", cli.run.output, strerror(errno));
      status = FDC_ERR_IO;
      goto out;
    }
    printf("written to %s\n", cli.run.output);
  }
  if (o.txt) {
    char failed[600];
    if (fdc_lin_write_txt(&lin, o.txt, what, failed, sizeof failed) != 0) {
      fprintf(stderr, "fdcrun: %s: cannot write: %s\n", failed, strerror(errno));
      status = FDC_ERR_IO;
      goto out;
    }
    printf("written to %s_A.txt, _B.txt, _C.txt, _D.txt\n", o.txt);
  }
  if (!cli.run.output && !o.txt) {
    print_linear(&lin);
  }
out:
  free(md);
  fdc_linear_free(&lin);
  free(out);
  free(states);
  fdc_input_list_free(&in);
  fdc_model_free(m);
  fdc_words_free(o.subset, o.nsubset);
  fdc_words_free(o.inputs, o.ninputs);
  fdc_words_free(o.outputs, o.noutputs);
  free(o.sets);
  fdc_cli_free(&cli);
  return status;
}
