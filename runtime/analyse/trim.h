/*
 * trim.h: steady states of a diagram (FDC's ACTRIM), the engine behind
 * `fdcrun trim`. docs/trim-lin.md describes the method and the options.
 *
 * A trim solves F(z) = 0 where z are the trim variables and F the
 * derivatives that must vanish:
 *
 *   flight kinds (the diagram has flight states V alpha beta p q r psi
 *   theta phi ...): z = alpha, beta, the free inputs (and gamma when it is
 *   free), and every state outside the flight set that is neither fixed nor
 *   drifting; F = Vdot alphadot betadot pdot qdot rdot and the derivatives
 *   of those other states that do not drift. V, H and psi are given; theta follows from
 * the rate-of-climb relation, phi from the turn coordination constraint, and p q r from
 * the Euler rates of the manoeuvre (Stevens and Lewis).
 *
 *   FDC_TRIM_STEADY (any diagram): z = the states neither fixed nor
 *   drifting, and the free inputs; F = the derivatives of the states that do
 *   not drift.
 *
 * A fixed state keeps its value and must still be at rest (a free input
 * takes its place: fix an engine speed, free the throttle); a drifting
 * state keeps its value and may move (a position, a clock).
 *
 * The number of trim variables must equal the number of equations.
 */
#ifndef FDC_TRIM_H
#define FDC_TRIM_H

#include "model.h"
#include "oppoint.h"

typedef enum fdc_trim_kind {
  FDC_TRIM_DEFAULT = 0, /* LEVEL when the diagram has flight states, else STEADY */
  FDC_TRIM_STEADY,      /* every state at rest, except drifting ones */
  FDC_TRIM_LEVEL,       /* steady wings-level flight, level or climbing */
  FDC_TRIM_TURN,        /* steady turn, coordinated unless phi is given */
  FDC_TRIM_PULLUP,      /* steady pull-up at a pitch rate */
  FDC_TRIM_ROLL         /* steady roll at a roll rate */
} fdc_trim_kind;

/* Accepted range of a trim variable. */
typedef struct fdc_trim_range {
  const char *name; /* alpha, beta, gamma, an input or a state */
  double lo, hi;    /* alpha, beta, gamma in rad unless degrees */
  /* 1: lo and hi are in degrees where the variable turns out to be alpha,
     beta or gamma, however it was named (the command line's unit). */
  int degrees;
} fdc_trim_range;

typedef struct fdc_trim_spec {
  fdc_trim_kind kind;
  const char *states_prefix; /* signal of the flight states, NULL: searched for */
  double V, H, psi;          /* m/s, m, rad */
  int has_V, has_H, has_psi; /* otherwise the diagram's initial values */
  double gamma;              /* flight-path angle, rad */
  int has_gamma;
  double climb_rate; /* m/s; gamma = asin(climb_rate / V) */
  int has_climb_rate;
  double rate; /* turn (psidot), pitch (thetadot) or roll (phidot) rate, rad/s */
  double phi;  /* bank angle, rad: an uncoordinated turn, or a roll's phi */
  int has_phi;
  int body_axis_roll; /* roll about the body x-axis instead of the stability axis */
  double g0;          /* for the turn coordination G = psidot V / g0 */
  int has_g0;         /* g0 given (--g0); otherwise the aircraft's signal
                         PREFIX.g0 (e.g. f16.g0 for states f16.x.*) when
                         the diagram has one, else the default */
  char **free_names;  /* inputs (and "gamma") to solve for */
  int nfree;
  char **fix_names; /* states held at their given values, still at rest */
  int nfix;
  char **drift_names; /* states held at their values that need not be at rest */
  int ndrift;
  const fdc_trim_range *ranges;
  int nranges;
  double tol; /* required max |F| */
  int max_iter;
  /* Called after each right-hand-side evaluation with the count so far and
     the largest rate of that evaluation (a progress line); may be NULL. */
  void (*on_evaluation)(void *ctx, long evaluations, double max_rate);
  void *on_evaluation_ctx;
} fdc_trim_spec;

/* The kind a name stands for: level, climb (level with a flight-path
   angle), wings-level, turn, pullup, pull-up, roll, steady. 0, or -1 for
   another name. */
int fdc_trim_kind_parse(const char *name, fdc_trim_kind *kind);

/* kind default, g0 = 9.80665, tol = 1e-12, max_iter = 200. */
void fdc_trim_spec_init(fdc_trim_spec *spec);

typedef struct fdc_trim_var {
  char name[256];
  double value, lo, hi;
  int is_angle; /* alpha, beta, gamma: radians */
} fdc_trim_var;

typedef struct fdc_trim_result {
  int status; /* FDC_OK, FDC_ERR_NO_TRIM or FDC_ERR_USAGE (bad request) */
  int kind;   /* the kind solved (the default resolved) */
  int nvar;
  fdc_trim_var *var;
  int neq;
  char **eq_name;   /* name of the state whose derivative each equation is */
  double *residual; /* F at the point reached */
  double max_residual;
  double gamma, theta, phi, psidot, thetadot, phidot; /* flight kinds */
  int flight;                                         /* 1 for the flight kinds */
  const char *method;                                 /* how the point was reached */
  long iterations;    /* nonlinear iterations, all stages */
  long evaluations;   /* right-hand-side evaluations */
  char message[1200]; /* why not, for FDC_ERR_NO_TRIM / FDC_ERR_USAGE */
} fdc_trim_result;

/*
 * Trims m. Afterwards m->x0 and the Constant values hold the point found
 * (on FDC_ERR_NO_TRIM the closest point found), ready for a run or for
 * fdc_oppoint_write. Returns res->status.
 */
int fdc_trim(fdc_model *m, const fdc_trim_spec *spec, fdc_trim_result *res);

void fdc_trim_result_free(fdc_trim_result *res);

#endif
