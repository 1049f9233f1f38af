/*
 * yhlp.h: the element order of yhlp, Hlpfcn's output, for the blocks that
 * read their sines and cosines from it instead of working them out again
 * (FDC computes them once per evaluation, in Hlpfcn).
 */
#ifndef FDC_YHLP_H
#define FDC_YHLP_H

#define YHLP_ELEMENTS                                                                    \
  "cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta sinphi cosphi"

enum {
  YHLP_COSA,
  YHLP_SINA,
  YHLP_COSB,
  YHLP_SINB,
  YHLP_TANB,
  YHLP_SINPSI,
  YHLP_COSPSI,
  YHLP_SINTHETA,
  YHLP_COSTHETA,
  YHLP_SINPHI,
  YHLP_COSPHI,
  YHLP_WIDTH
};

#endif
