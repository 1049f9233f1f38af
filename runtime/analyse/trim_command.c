/* trim_command.c: the command line of fdcrun trim (see analysis.h). */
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

#define DEG (3.14159265358979323846 / 180.0)

/* ---- fdcrun trim -------------------------------------------------------------- */

static const char trim_help[] =
    "usage: fdcrun trim DIAGRAM.xml [options]\n"
    "\n"
    "Finds a steady state (FDC's ACTRIM) and writes it as an operating point that\n"
    "`fdcrun DIAGRAM.xml --init FILE` starts from. A diagram with flight states\n"
    "(V alpha beta p q r psi theta phi [xe ye H], found by element name) is trimmed\n"
    "in flight; any other diagram is brought to rest (--kind steady). Trim is in the\n"
    "diagram's inputs as they are: keep the wind inputs at zero (still air) and xfix\n"
    "at ones. See docs/trim-lin.md.\n"
    "\n"
    "the flight condition:\n"
    "  --kind K           level (default), climb, turn, pullup, roll, or steady\n"
    "  --V V              airspeed          --H H       altitude\n"
    "                     (in the model's units: m/s and m for the Beaver, ft/s and\n"
    "                     ft for the F-16)\n"
    "  --psi DEG          heading            (default: the diagram's initial values)\n"
    "  --gamma DEG        flight-path angle  --climb-rate VZ    rate of climb\n"
    "                     (default: level, gamma = 0)\n"
    "  --turn-rate DEG/S  steady turn (psidot; + to the right), coordinated\n"
    "  --phi DEG          bank angle: makes a turn uncoordinated (or a roll's phi)\n"
    "  --pitch-rate DEG/S steady pull-up (thetadot)\n"
    "  --roll-rate DEG/S  steady roll (phidot)  --roll-axis stability|body\n"
    "  --states PREFIX    the signal of the flight states (e.g. beaver.x) when the\n"
    "                     search finds none or more than one\n"
    "what is solved for:\n"
    "  --free LIST        inputs to solve for, besides alpha and beta: Constant\n"
    "                     elements (uaero.y.de, or a unique element name: de) and\n"
    "                     `gamma` (with a fixed throttle); e.g. --free de,da,dr,pz\n"
    "  --fix LIST         states outside the flight set held at their values, still\n"
    "                     at rest (each needs a free input); the others are solved for\n"
    "  --drift LIST       states held at their values that may move (a position)\n"
    "  --input NAME=V     set an input first (fixed value, or a free one's start)\n"
    "  --range NAME=LO:HI accepted range of a trim variable (alpha, beta, gamma in\n"
    "                     deg; default alpha -15:30, beta -30:30, gamma -45:45)\n"
    "  --tol F            max |residual| accepted (default 1e-12)\n"
    "  --max-iter N       Newton iterations (default 200)\n"
    "  --g0 G             gravity of the turn coordination (default: the aircraft's\n"
    "                     signal g0, e.g. f16.g0, if it has one, else 9.80665)\n"
    "and:\n"
    "  -o FILE            write the operating point (<operating-point> XML)\n"
    "  --quiet            no progress line (shown on a terminal after 1 s)\n"
    "  --init FILE        start from an operating point; --set, -I as for a run\n"
    "\n"
    "example: fdcrun trim diagrams/beaver.xml --V 35 --H 609.6 --free de,da,dr,pz\n"
    "           -o op.xml && fdcrun diagrams/beaver.xml --init op.xml\n"
    "exit codes: 0 trimmed, 2 bad command line, 3 invalid diagram, 5 cannot write,\n"
    "  6 no steady state (the closest point is printed).\n";

typedef struct trim_opts {
  fdc_trim_spec spec;
  assignment *inputs;
  int ninputs;
  fdc_trim_range *ranges;
  char **range_names;
  int nranges;
  const char *kind;
  int has_turn, has_pitch, has_roll;
  int quiet; /* --quiet: no progress line */
} trim_opts;

static int angle_opt(const char *opt, const char *arg, double *out) {
  if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, out) != 0) return -1;
  *out *= DEG;
  return 2;
}

/* --range NAME=LO:HI: 2, or -1 after a message. */
static int add_range(trim_opts *o, const char *opt, const char *arg) {
  if (analysis_need(opt, arg) != 0) return -1;
  const char *eq = strchr(arg, '=');
  const char *colon = eq ? strchr(eq, ':') : NULL;
  if (!eq || eq == arg || !colon) {
    fprintf(stderr, "fdcrun: --range '%s': write --range NAME=LO:HI\n", arg);
    return -1;
  }
  char lo_text[64], hi_text[64];
  snprintf(lo_text, sizeof lo_text, "%.*s", (int)(colon - eq - 1), eq + 1);
  snprintf(hi_text, sizeof hi_text, "%s", colon + 1);
  double lo, hi;
  if (fdc_cli_number(opt, lo_text, &lo) != 0 || fdc_cli_number(opt, hi_text, &hi) != 0)
    return -1;
  char *name = malloc((size_t)(eq - arg) + 1);
  fdc_trim_range *r = realloc(o->ranges, (size_t)(o->nranges + 1) * sizeof *r);
  char **rn = r ? realloc(o->range_names, (size_t)(o->nranges + 1) * sizeof *rn) : NULL;
  if (r) o->ranges = r;
  if (rn) o->range_names = rn;
  if (!name || !r || !rn) {
    free(name);
    return -1;
  }
  memcpy(name, arg, (size_t)(eq - arg));
  name[eq - arg] = '\0';
  /* Whether it is an angle is known once the trim has found the variable. */
  o->range_names[o->nranges] = name;
  o->ranges[o->nranges].name = name;
  o->ranges[o->nranges].lo = lo;
  o->ranges[o->nranges].hi = hi;
  o->ranges[o->nranges].degrees = 1;
  o->nranges++;
  return 2;
}

static int trim_extra(void *ctx, const char *opt, const char *arg) {
  trim_opts *o = ctx;
  fdc_trim_spec *s = &o->spec;
  if (strcmp(opt, "--quiet") == 0 || strcmp(opt, "-q") == 0) {
    o->quiet = 1;
    return 1;
  }
  if (strcmp(opt, "--kind") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    o->kind = arg;
    return 2;
  }
  if (strcmp(opt, "--V") == 0) {
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &s->V) != 0) return -1;
    s->has_V = 1;
    return 2;
  }
  if (strcmp(opt, "--H") == 0) {
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &s->H) != 0) return -1;
    s->has_H = 1;
    return 2;
  }
  if (strcmp(opt, "--psi") == 0) return s->has_psi = 1, angle_opt(opt, arg, &s->psi);
  if (strcmp(opt, "--gamma") == 0)
    return s->has_gamma = 1, angle_opt(opt, arg, &s->gamma);
  if (strcmp(opt, "--phi") == 0) return s->has_phi = 1, angle_opt(opt, arg, &s->phi);
  if (strcmp(opt, "--climb-rate") == 0) {
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &s->climb_rate) != 0)
      return -1;
    s->has_climb_rate = 1;
    return 2;
  }
  if (strcmp(opt, "--turn-rate") == 0)
    return o->has_turn = 1, angle_opt(opt, arg, &s->rate);
  if (strcmp(opt, "--pitch-rate") == 0)
    return o->has_pitch = 1, angle_opt(opt, arg, &s->rate);
  if (strcmp(opt, "--roll-rate") == 0)
    return o->has_roll = 1, angle_opt(opt, arg, &s->rate);
  if (strcmp(opt, "--roll-axis") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    if (strcmp(arg, "body") == 0)
      s->body_axis_roll = 1;
    else if (strcmp(arg, "stability") == 0)
      s->body_axis_roll = 0;
    else {
      fprintf(stderr, "fdcrun: --roll-axis '%s': use stability or body\n", arg);
      return -1;
    }
    return 2;
  }
  if (strcmp(opt, "--states") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    s->states_prefix = arg;
    return 2;
  }
  if (strcmp(opt, "--free") == 0) {
    if (analysis_need(opt, arg) != 0 ||
        analysis_add_words(&s->free_names, &s->nfree, arg) != 0)
      return -1;
    return 2;
  }
  if (strcmp(opt, "--fix") == 0) {
    if (analysis_need(opt, arg) != 0 ||
        analysis_add_words(&s->fix_names, &s->nfix, arg) != 0)
      return -1;
    return 2;
  }
  if (strcmp(opt, "--drift") == 0) {
    if (analysis_need(opt, arg) != 0 ||
        analysis_add_words(&s->drift_names, &s->ndrift, arg) != 0)
      return -1;
    return 2;
  }
  if (strcmp(opt, "--input") == 0) {
    if (analysis_need(opt, arg) != 0) return -1;
    assignment *g = realloc(o->inputs, (size_t)(o->ninputs + 1) * sizeof *g);
    if (!g) return -1;
    o->inputs = g;
    if (analysis_parse_assignment(opt, arg, &o->inputs[o->ninputs]) != 0) return -1;
    o->ninputs++;
    return 2;
  }
  if (strcmp(opt, "--range") == 0) return add_range(o, opt, arg);
  if (strcmp(opt, "--tol") == 0) {
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &s->tol) != 0) return -1;
    if (!(s->tol > 0)) {
      fprintf(stderr, "fdcrun: --tol must be positive\n");
      return -1;
    }
    return 2;
  }
  if (strcmp(opt, "--max-iter") == 0) {
    double v;
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &v) != 0) return -1;
    if (v < 1 || v > 1e6 || v != floor(v)) {
      fprintf(stderr, "fdcrun: --max-iter must be a whole number from 1\n");
      return -1;
    }
    s->max_iter = (int)v;
    return 2;
  }
  if (strcmp(opt, "--g0") == 0) {
    if (analysis_need(opt, arg) != 0 || fdc_cli_number(opt, arg, &s->g0) != 0) return -1;
    s->has_g0 = 1;
    if (!(s->g0 > 0)) {
      fprintf(stderr, "fdcrun: --g0 must be positive\n");
      return -1;
    }
    return 2;
  }
  return 0;
}

static const fdc_option trim_options[] = {
    {"kind", 0, "K", "level (default), climb, turn, pullup, roll, or steady", trim_extra},
    {"V", 0, "V", "airspeed (in the model's units)", trim_extra},
    {"H", 0, "H", "altitude (in the model's units)", trim_extra},
    {"psi", 0, "DEG", "heading", trim_extra},
    {"gamma", 0, "DEG", "flight-path angle", trim_extra},
    {"phi", 0, "DEG", "bank angle", trim_extra},
    {"climb-rate", 0, "VZ", "rate of climb", trim_extra},
    {"turn-rate", 0, "DEG/S", "steady turn (psidot), coordinated", trim_extra},
    {"pitch-rate", 0, "DEG/S", "steady pull-up (thetadot)", trim_extra},
    {"roll-rate", 0, "DEG/S", "steady roll (phidot)", trim_extra},
    {"roll-axis", 0, "AXIS", "stability or body", trim_extra},
    {"states", 0, "PREFIX", "the signal of the flight states", trim_extra},
    {"free", 0, "LIST", "inputs to solve for", trim_extra},
    {"fix", 0, "LIST", "states held at their values, at rest", trim_extra},
    {"drift", 0, "LIST", "states held at their values that may move", trim_extra},
    {"input", 0, "NAME=V", "set an input first", trim_extra},
    {"range", 0, "NAME=LO:HI", "accepted range of a trim variable", trim_extra},
    {"tol", 0, "F", "max |residual| accepted (default 1e-12)", trim_extra},
    {"max-iter", 0, "N", "Newton iterations (default 200)", trim_extra},
    {"g0", 0, "G", "gravity of the turn coordination", trim_extra},
    {"quiet", 'q', NULL, "no progress line", trim_extra},
    {NULL, 0, NULL, NULL, NULL},
};

const fdc_option *fdc_trim_options(void) { return trim_options; }

/* Checks the kind against the rates given; 0 or -1 after a message. */
static int resolve_kind(trim_opts *o) {
  fdc_trim_spec *s = &o->spec;
  int rates = o->has_turn + o->has_pitch + o->has_roll;
  if (rates > 1) {
    fprintf(stderr, "fdcrun: trim: give one of --turn-rate, --pitch-rate, --roll-rate\n");
    return -1;
  }
  int implied = o->has_turn    ? FDC_TRIM_TURN
                : o->has_pitch ? FDC_TRIM_PULLUP
                : o->has_roll  ? FDC_TRIM_ROLL
                               : FDC_TRIM_DEFAULT;
  int kind = FDC_TRIM_DEFAULT;
  if (o->kind) {
    fdc_trim_kind parsed;
    kind = fdc_trim_kind_parse(o->kind, &parsed) == 0 ? (int)parsed : -1;
    if (kind < 0) {
      fprintf(stderr,
              "fdcrun: --kind '%s': use level, climb, turn, pullup, roll or steady\n",
              o->kind);
      return -1;
    }
    if (implied != FDC_TRIM_DEFAULT && implied != kind) {
      fprintf(stderr, "fdcrun: --kind %s does not go with --%s-rate\n", o->kind,
              o->has_turn    ? "turn"
              : o->has_pitch ? "pitch"
                             : "roll");
      return -1;
    }
    if (kind == FDC_TRIM_TURN && !o->has_turn) {
      fprintf(stderr, "fdcrun: --kind turn needs --turn-rate DEG/S\n");
      return -1;
    }
    if (kind == FDC_TRIM_PULLUP && !o->has_pitch) {
      fprintf(stderr, "fdcrun: --kind pullup needs --pitch-rate DEG/S\n");
      return -1;
    }
    if (kind == FDC_TRIM_ROLL && !o->has_roll) {
      fprintf(stderr, "fdcrun: --kind roll needs --roll-rate DEG/S\n");
      return -1;
    }
    if (strcmp(o->kind, "climb") == 0 && !s->has_gamma && !s->has_climb_rate) {
      int gamma_free = 0;
      for (int i = 0; i < s->nfree; i++)
        gamma_free |= strcmp(s->free_names[i], "gamma") == 0;
      if (!gamma_free) {
        fprintf(stderr, "fdcrun: --kind climb needs --gamma DEG or --climb-rate VZ (or "
                        "--free gamma)\n");
        return -1;
      }
    }
  } else {
    kind = implied;
  }
  if (s->has_gamma && s->has_climb_rate) {
    fprintf(stderr, "fdcrun: give --gamma or --climb-rate, not both\n");
    return -1;
  }
  if (s->has_phi && kind != FDC_TRIM_TURN && kind != FDC_TRIM_ROLL) {
    fprintf(stderr, "fdcrun: --phi is for a turn (uncoordinated) or a roll\n");
    return -1;
  }
  if (kind == FDC_TRIM_STEADY &&
      (s->has_V || s->has_H || s->has_psi || s->has_gamma || s->has_climb_rate)) {
    fprintf(stderr, "fdcrun: --kind steady takes no flight condition (--V, --H, ...)\n");
    return -1;
  }
  s->kind = (fdc_trim_kind)kind;
  return 0;
}

/* unit: 0 none, 1 an angle [rad], 2 an angular rate [rad/s]; angles are
   shown in degrees too. */
static void print_number(const char *name, double v, int unit) {
  if (unit == 1)
    printf("  %-28s %22.15g   (%.6f deg)\n", name, v, v / DEG);
  else if (unit == 2)
    printf("  %-28s %22.15g   (%.6f deg/s)\n", name, v, v / DEG);
  else
    printf("  %-28s %22.15g\n", name, v);
}

static void print_trim(fdc_model *m, const fdc_trim_result *r, const fdc_trim_spec *s,
                       const fdc_input_list *inputs, int ok) {
  fdc_flight fl;
  char err[600];
  if (fdc_flight_find(m, s->states_prefix, &fl, err, sizeof err) != 0) fl.found = 0;
  printf("%s\n", ok ? "trimmed" : "closest point found (not a steady state)");
  printf("  method: %s; %ld iterations, %ld evaluations\n", r->method ? r->method : "-",
         r->iterations, r->evaluations);
  printf("  max |residual| = %.3g (tolerance %.3g)\n", r->max_residual, s->tol);
  if (r->nvar > 0) printf("trim variables:\n");
  for (int k = 0; k < r->nvar; k++) {
    print_number(r->var[k].name, r->var[k].value, r->var[k].is_angle);
  }
  if (r->flight) {
    printf("flight path:\n");
    print_number("gamma", r->gamma, 1);
    if (r->psidot != 0) print_number("psidot", r->psidot, 2);
    if (r->thetadot != 0) print_number("thetadot", r->thetadot, 2);
    if (r->phidot != 0) print_number("phidot", r->phidot, 2);
  }
  printf("states:\n");
  for (int i = 0; i < m->nx; i++) {
    int role = fdc_flight_role(&fl, i);
    int angle = role == FDC_FL_ALPHA || role == FDC_FL_BETA || role == FDC_FL_PSI ||
                role == FDC_FL_THETA || role == FDC_FL_PHI;
    int rate = role == FDC_FL_P || role == FDC_FL_Q || role == FDC_FL_R;
    print_number(m->state_names[i], m->x0[i], angle ? 1 : rate ? 2 : 0);
  }
  if (inputs->n > 0) printf("inputs:\n");
  for (int i = 0; i < inputs->n; i++)
    print_number(inputs->name[i], *inputs->slot[i], 0);
  printf("residual (the rates that must vanish):\n");
  for (int i = 0; i < r->neq; i++) {
    char name[300];
    snprintf(name, sizeof name, "d/dt %s", r->eq_name[i]);
    printf("  %-28s %22.3e\n", name, r->residual[i]);
  }
}

int fdc_cmd_trim(int argc, char **argv) {
  trim_opts o;
  memset(&o, 0, sizeof o);
  fdc_trim_spec_init(&o.spec);
  fdc_cli cli;
  memset(&cli, 0, sizeof cli);
  cli.extra = trim_options;
  cli.command = "trim";
  cli.extra_ctx = &o;
  int status = FDC_OK;
  fdc_model *m = NULL;
  fdc_input_list shown = {0};
  fdc_trim_result res;
  memset(&res, 0, sizeof res);
  int rc = fdc_cli_parse_more(&cli, argc, argv);
  if (rc != 0) {
    if (rc > 0) fputs(trim_help, stdout);
    status = rc > 0 ? FDC_OK : FDC_ERR_USAGE;
    goto out;
  }
  if (resolve_kind(&o) != 0) {
    status = FDC_ERR_USAGE;
    goto out;
  }
  o.spec.ranges = o.ranges;
  o.spec.nranges = o.nranges;
  m = analysis_load(&cli, &status);
  if (!m) goto out;
  if (analysis_apply_inputs(m, o.inputs, o.ninputs, &shown) != 0) {
    status = FDC_ERR_USAGE;
    goto out;
  }
  fdc_progress progress;
  fdc_progress_init_count(&progress, stderr, "trim", o.quiet);
  o.spec.on_evaluation = fdc_progress_on_evaluation;
  o.spec.on_evaluation_ctx = &progress;
  status = fdc_trim(m, &o.spec, &res);
  fdc_progress_done(&progress);
  if (status == FDC_ERR_USAGE || status == FDC_ERR_MEMORY) {
    fprintf(stderr, "fdcrun: trim: %s\n", res.message);
    goto out;
  }
  /* Inputs to show and to write: the top-level ones, the free ones and any set. */
  fdc_input_list all = {0};
  fdc_top_inputs(m, &all);
  char err[600];
  for (int i = 0; i < o.spec.nfree; i++)
    if (strcmp(o.spec.free_names[i], "gamma") != 0)
      fdc_resolve_inputs(m, o.spec.free_names[i], &all, err, sizeof err);
  for (int i = 0; i < shown.n; i++)
    fdc_resolve_inputs(m, shown.name[i], &all, err, sizeof err);
  fdc_input_list_free(&shown);
  shown = all;
  print_trim(m, &res, &o.spec, &shown, status == FDC_OK);
  if (status != FDC_OK) {
    fprintf(stderr, "fdcrun: trim: %s\n", res.message);
    goto out;
  }
  if (cli.run.output) {
    char resid[64], kind[64];
    snprintf(resid, sizeof resid, "%.3g", res.max_residual);
    snprintf(kind, sizeof kind, "%s", res.flight ? "flight" : "steady");
    const char *notes[] = {"made_by",      "fdcrun trim", "kind", kind,
                           "max_residual", resid,         NULL};
    if (fdc_oppoint_write(m, cli.run.output, cli.diagram, &shown, notes) != 0) {
      fprintf(stderr, "fdcrun: %s: cannot write: %s\n", cli.run.output, strerror(errno));
      status = FDC_ERR_IO;
      goto out;
    }
    printf("operating point written to %s\n", cli.run.output);
  }
out:
  fdc_trim_result_free(&res);
  fdc_input_list_free(&shown);
  fdc_model_free(m);
  fdc_words_free(o.spec.free_names, o.spec.nfree);
  fdc_words_free(o.spec.fix_names, o.spec.nfix);
  fdc_words_free(o.spec.drift_names, o.spec.ndrift);
  for (int i = 0; i < o.nranges; i++)
    free(o.range_names[i]);
  free(o.range_names);
  free(o.ranges);
  free(o.inputs);
  fdc_cli_free(&cli);
  return status;
}
