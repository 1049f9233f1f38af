/*
 * signals.h: the element order of the signals many FDC blocks pass between
 * them, declared once so that a block's port spec and the indices it reads
 * cannot disagree with the block that writes the signal (yhlp has its own
 * header, yhlp.h).
 *
 *   x     the aircraft state in FDC's order (the x ports of lib/beaver.xml
 *         and lib/beaver_level2.xml name their elements the same way)
 *   xdot  its time derivative, element by element
 *   yatm  Atmosph's output
 *   yad1  Airdata1's output
 */
#ifndef FDC_BLOCKS_SIGNALS_H
#define FDC_BLOCKS_SIGNALS_H

#define X_ELEMENTS "V alpha beta p q r psi theta phi xe ye H"

enum {
  X_V,
  X_ALPHA,
  X_BETA,
  X_P,
  X_Q,
  X_R,
  X_PSI,
  X_THETA,
  X_PHI,
  X_XE,
  X_YE,
  X_H,
  X_WIDTH
};

#define XDOT_ELEMENTS                                                                    \
  "Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot xedot yedot Hdot"

enum {
  XDOT_VDOT,
  XDOT_ALPHADOT,
  XDOT_BETADOT,
  XDOT_PDOT,
  XDOT_QDOT,
  XDOT_RDOT,
  XDOT_PSIDOT,
  XDOT_THETADOT,
  XDOT_PHIDOT,
  XDOT_XEDOT,
  XDOT_YEDOT,
  XDOT_HDOT,
  XDOT_WIDTH
};

#define YATM_ELEMENTS "rho ps T mu g"

enum { YATM_RHO, YATM_PS, YATM_T, YATM_MU, YATM_G, YATM_WIDTH };

#define YAD1_ELEMENTS "a M qdyn"

enum { YAD1_A, YAD1_M, YAD1_QDYN, YAD1_WIDTH };

#endif
