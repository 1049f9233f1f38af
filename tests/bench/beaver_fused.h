/*
 * beaver_fused.h: the Beaver's right-hand side xdot = f(x, u) as one
 * straight-line C function, written by hand from ../shared/beaver-model.md
 * for the benchmark to compare the block-diagram runtime with. Like the
 * blocks it is data-driven: the aircraft and the atmosphere come in as
 * GM1, AM, EM, Pcoef, dptcoef and the ISA constants (taken from the loaded
 * diagram), not as constants in code.
 *
 * Two versions, differing in how they get the coefficients (and the
 * zero-pattern one has the ISA constants and rho0 in code):
 *   beaver_fused_xdot         Caero = AM r and Cprop = EM r as Aeromod and
 *                             Engmod compute them, for any AM and EM: the
 *                             same arithmetic as the blocks, so that the
 *                             difference is what the runtime adds;
 *   beaver_fused_xdot_sparse  each coefficient written out over the terms
 *                             the Beaver's AM and EM use, as a person
 *                             fusing this one aircraft by hand would: wrong
 *                             for another AM with other nonzero entries.
 */
#ifndef FDC_BEAVER_FUSED_H
#define FDC_BEAVER_FUSED_H

/* Atmosph's parameters and Power's rho0. */
typedef struct beaver_fused_atmosphere {
  double T0, lambda, p0, R, g0, Rearth, rho0;
} beaver_fused_atmosphere;

typedef struct beaver_fused {
  double cbar, b, S, m;
  beaver_fused_atmosphere atm;
  double AM[6][19];
  double EM[6][4];
  double Pcoef[7], dptcoef[2];
  double K[3][9]; /* GM2: rows P Q R; columns l m n pp pq pr qq qr rr */
  /* AM's columns with a nonzero entry, less bdot^'s (as Aeromod keeps them) */
  int ncols, col[18];
  double colcoef[18][6];
} beaver_fused;

/* Fills in f from the parameter values (GM2 from the inertias of GM1). */
void beaver_fused_init(beaver_fused *f, const double *GM1, const double *AM,
                       const double *EM, const double *Pcoef, const double *dptcoef,
                       const beaver_fused_atmosphere *atm);

/* xdot (12) at state x (12), inputs uaero (4), uprop (2), uwind (6);
   xfix all ones. */
void beaver_fused_xdot(const beaver_fused *f, const double *x, const double *uaero,
                       const double *uprop, const double *uwind, double *xdot);
void beaver_fused_xdot_sparse(const beaver_fused *f, const double *x, const double *uaero,
                              const double *uprop, const double *uwind, double *xdot);

#endif
