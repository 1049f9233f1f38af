/*
 * beaver_fused.c: the whole Beaver right-hand side in one function (see
 * beaver_fused.h): each sine and cosine once, only what xdot needs, no
 * ports or buffers in between. The equations are those of
 * ../shared/beaver-model.md in the order FDC evaluates them. The parts
 * both versions share are static inline, so that each version compiles
 * to one function.
 */
#include "beaver_fused.h"

#include <math.h>
#include <string.h>

void beaver_fused_init(beaver_fused *f, const double *GM1, const double *AM,
                       const double *EM, const double *Pcoef, const double *dptcoef,
                       const beaver_fused_atmosphere *atm) {
  f->cbar = GM1[0];
  f->b = GM1[1];
  f->S = GM1[2];
  f->m = GM1[9];
  f->atm = *atm;
  memcpy(f->AM, AM, sizeof f->AM);
  memcpy(f->EM, EM, sizeof f->EM);
  memcpy(f->Pcoef, Pcoef, sizeof f->Pcoef);
  memcpy(f->dptcoef, dptcoef, sizeof f->dptcoef);
  f->ncols = 0;
  for (int j = 0; j < 18; j++) {
    int used = 0;
    for (int i = 0; i < 6; i++)
      used |= AM[i * 19 + j] != 0.0;
    if (!used) continue;
    for (int i = 0; i < 6; i++)
      f->colcoef[f->ncols][i] = AM[i * 19 + j];
    f->col[f->ncols++] = j;
  }
  const double Ix = GM1[3], Iy = GM1[4], Iz = GM1[5];
  const double Jxy = GM1[6], Jxz = GM1[7], Jyz = GM1[8];
  const double det = Ix * Iy * Iz - 2 * Jxy * Jxz * Jyz - Ix * Jyz * Jyz -
                     Iy * Jxz * Jxz - Iz * Jxy * Jxy;
  const double I1 = Iy * Iz - Jyz * Jyz, I2 = Jxy * Iz + Jyz * Jxz,
               I3 = Jxy * Jyz + Iy * Jxz;
  const double I4 = Ix * Iz - Jxz * Jxz, I5 = Ix * Jyz + Jxy * Jxz,
               I6 = Ix * Iy - Jxy * Jxy;
  const double abc[3][3] = {{I1, I2, I3}, {I2, I4, I5}, {I3, I5, I6}};
  for (int i = 0; i < 3; i++) {
    const double a = abc[i][0], b = abc[i][1], c = abc[i][2];
    double *k = f->K[i];
    k[0] = a / det;
    k[1] = b / det;
    k[2] = c / det;
    k[3] = -(Jxz * b - Jxy * c) / det;
    k[4] = (Jxz * a - Jyz * b - (Iy - Ix) * c) / det;
    k[5] = -(Jxy * a + (Ix - Iz) * b - Jyz * c) / det;
    k[6] = (Jyz * a - Jxy * c) / det;
    k[7] = -((Iz - Iy) * a - Jxy * b + Jxz * c) / det;
    k[8] = -(Jyz * a - Jxz * b) / det;
  }
}

/* The ISA and Earth constants as Atmosph's defaults give them, and Power's
   rho0: the zero-pattern version has them in code, as a person fusing the
   Beaver by hand would. */
static const double T0_ISA = 288.15, LAMBDA_ISA = -0.0065, P0_ISA = 101325.0;
static const double R_AIR = 287.053, G0 = 9.80665, R_EARTH = 6371020.0, RHO0 = 1.225;

/*
 * Both versions in one body: inlined into each wrapper below with a
 * constant `sparse`, each compiles to one straight function with the
 * other branch gone (and every intermediate a local).
 */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void
fused_xdot(const beaver_fused *f, const double *x, const double *uaero,
           const double *uprop, const double *uwind, double *xdot, int sparse) {
  const double V = x[0], al = x[1], be = x[2], p = x[3], q = x[4], r = x[5];
  const double psi = x[6], th = x[7], ph = x[8], H = x[11];
  const double de = uaero[0], da = uaero[1], dr = uaero[2], df = uaero[3];
  const double n = uprop[0], pz = uprop[1];
  const double uw = uwind[0], vw = uwind[1], ww = uwind[2];
  const double cbar = f->cbar, b = f->b, S = f->S, m = f->m;
  const beaver_fused_atmosphere *atm = &f->atm;
  const double T0 = sparse ? T0_ISA : atm->T0, lambda = sparse ? LAMBDA_ISA : atm->lambda;
  const double p0 = sparse ? P0_ISA : atm->p0, R = sparse ? R_AIR : atm->R;
  const double g0 = sparse ? G0 : atm->g0, Re = sparse ? R_EARTH : atm->Rearth;
  const double rho0 = sparse ? RHO0 : atm->rho0;

  const double ca = cos(al), sa = sin(al), cb = cos(be), sb = sin(be);
  const double cpsi = cos(psi), spsi = sin(psi), cth = cos(th), sth = sin(th);
  const double cph = cos(ph), sph = sin(ph);

  /* Atmosph, Airdata1 (qdyn only) */
  const double T = T0 + lambda * H;
  const double ratio = Re / (Re + H);
  const double g = g0 * ratio * ratio;
  const double ps = p0 * pow(T / T0, -g / (lambda * R));
  const double rho = ps / (R * T);
  const double qdyn = 0.5 * rho * V * V;

  /* Dimless, Aeromod's regressor (the bdot^ term is zero: xdotcorr below) */
  const double reg[19] = {1,
                          al,
                          al * al,
                          al * al * al,
                          be,
                          be * be,
                          be * be * be,
                          p * b / (2 * V),
                          q * cbar / V,
                          r * b / (2 * V),
                          de,
                          df,
                          da,
                          dr,
                          al * df,
                          al * dr,
                          al * da,
                          de * be * be,
                          0.0};
  /* Power */
  const double *c = f->Pcoef;
  const double P =
      c[0] *
      (c[1] + (c[2] * (pz + c[3]) * (n + c[4]) + (c[5] + c[6] * n) * (1 - rho / rho0)));
  const double dpt = f->dptcoef[0] + f->dptcoef[1] * P / (0.5 * rho * V * V * V);

  double C[6];
  if (sparse) {
    /* The spec's coefficient equations term by term (each coefficient read
       from its place in AM and EM: rows CX CY CZ Cl Cm Cn; AM over the
       regressor, EM over [dpt, dpt^3, a dpt^2, a^2 dpt]). */
    const double(*A)[19] = f->AM;
    const double(*E)[4] = f->EM;
    const double ph_ = reg[7], qh = reg[8], rh = reg[9];
    C[0] = A[0][0] + A[0][1] * al + A[0][2] * reg[2] + A[0][3] * reg[3] + A[0][8] * qh +
           A[0][13] * dr + A[0][11] * df + A[0][14] * reg[14] + E[0][0] * dpt +
           E[0][2] * al * dpt * dpt;
    C[1] = A[1][0] + A[1][4] * be + A[1][7] * ph_ + A[1][9] * rh + A[1][12] * da +
           A[1][13] * dr + A[1][15] * reg[15];
    C[2] = A[2][0] + A[2][1] * al + A[2][3] * reg[3] + A[2][8] * qh + A[2][10] * de +
           A[2][17] * reg[17] + A[2][11] * df + A[2][14] * reg[14] + E[2][0] * dpt;
    C[3] = A[3][0] + A[3][4] * be + A[3][7] * ph_ + A[3][9] * rh + A[3][12] * da +
           A[3][13] * dr + A[3][16] * reg[16] + E[3][3] * al * al * dpt;
    C[4] = A[4][0] + A[4][1] * al + A[4][2] * reg[2] + A[4][8] * qh + A[4][10] * de +
           A[4][5] * reg[5] + A[4][9] * rh + A[4][11] * df + E[4][0] * dpt;
    C[5] = A[5][0] + A[5][4] * be + A[5][6] * reg[6] + A[5][7] * ph_ + A[5][8] * qh +
           A[5][9] * rh + A[5][12] * da + A[5][13] * dr + E[5][1] * dpt * dpt * dpt;
  } else {
    /* Aeromod: AM r over AM's used columns, two interleaved sets of sums */
    double e0 = 0, e1 = 0, e2 = 0, e3 = 0, e4 = 0, e5 = 0;
    double o0 = 0, o1 = 0, o2 = 0, o3 = 0, o4 = 0, o5 = 0;
    int k = 0;
    for (; k + 1 < f->ncols; k += 2) {
      const double re = reg[f->col[k]], ro = reg[f->col[k + 1]];
      const double *ae = f->colcoef[k], *ao = f->colcoef[k + 1];
      e0 += ae[0] * re, e1 += ae[1] * re, e2 += ae[2] * re;
      e3 += ae[3] * re, e4 += ae[4] * re, e5 += ae[5] * re;
      o0 += ao[0] * ro, o1 += ao[1] * ro, o2 += ao[2] * ro;
      o3 += ao[3] * ro, o4 += ao[4] * ro, o5 += ao[5] * ro;
    }
    if (k < f->ncols) {
      const double re = reg[f->col[k]];
      const double *ae = f->colcoef[k];
      e0 += ae[0] * re, e1 += ae[1] * re, e2 += ae[2] * re;
      e3 += ae[3] * re, e4 += ae[4] * re, e5 += ae[5] * re;
    }
    const double Caero[6] = {e0 + o0, e1 + o1, e2 + o2, e3 + o3, e4 + o4, e5 + o5};
    /* Engmod: EM over [dpt, dpt^3, a dpt^2, a^2 dpt]; FMsort adds the two */
    const double er[4] = {dpt, dpt * dpt * dpt, al * dpt * dpt, al * al * dpt};
    for (int i = 0; i < 6; i++) {
      double cprop = 0;
      for (int j = 0; j < 4; j++)
        cprop += f->EM[i][j] * er[j];
      C[i] = Caero[i] + cprop;
    }
  }

  /* FMdims, Gravity, Fwind, FMsort */
  const double qS = qdyn * S, W = m * g;
  const double Fx = C[0] * qS - W * sth - m * (uwind[3] + q * ww - r * vw);
  const double Fy = C[1] * qS + W * cth * sph - m * (uwind[4] - p * ww + r * uw);
  const double Fz = C[2] * qS + W * cth * cph - m * (uwind[5] + p * vw - q * uw);
  const double L = C[3] * qS * b, M = C[4] * qS * cbar, N = C[5] * qS * b;

  /* 12 ODEs: Vabdot */
  xdot[0] = (Fx * ca * cb + Fy * sb + Fz * sa * cb) / m;
  xdot[1] = (-Fx * sa + Fz * ca) / (m * V * cb) + q - (p * ca + r * sa) * (sb / cb);
  const double bdot_star =
      (-Fx * ca * sb + Fy * cb - Fz * sa * sb) / (m * V) + p * sa - r * ca;
  /* pqrdot */
  for (int i = 0; i < 3; i++) {
    const double *k = f->K[i];
    xdot[3 + i] = k[3] * p * p + k[4] * p * q + k[5] * p * r + k[6] * q * q +
                  k[7] * q * r + k[8] * r * r + k[0] * L + k[1] * M + k[2] * N;
  }
  /* Eulerdot */
  const double psidot = (q * sph + r * cph) / cth;
  xdot[6] = psidot;
  xdot[7] = q * cph - r * sph;
  xdot[8] = p + psidot * sth;
  /* uvw, xyHdot */
  const double ug = V * ca * cb + uw, vg = V * sb + vw, wg = V * sa * cb + ww;
  const double fwd = ug * cth + (vg * sph + wg * cph) * sth;
  const double right = vg * cph - wg * sph;
  xdot[9] = fwd * cpsi - right * spsi;
  xdot[10] = fwd * spsi + right * cpsi;
  xdot[11] = ug * sth - (vg * sph + wg * cph) * cth;
  /* xdotcorr: the CYbdot side force put back into betadot */
  xdot[2] = bdot_star / (1.0 - rho * S * b / (4.0 * m) * f->AM[1][18] * cb);
}

void beaver_fused_xdot(const beaver_fused *f, const double *x, const double *uaero,
                       const double *uprop, const double *uwind, double *xdot) {
  fused_xdot(f, x, uaero, uprop, uwind, xdot, 0);
}

void beaver_fused_xdot_sparse(const beaver_fused *f, const double *x, const double *uaero,
                              const double *uprop, const double *uwind, double *xdot) {
  fused_xdot(f, x, uaero, uprop, uwind, xdot, 1);
}
