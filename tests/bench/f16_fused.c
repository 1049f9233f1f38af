/* f16_fused.c: see f16_fused.h. */
#include "f16_fused.h"

#include <math.h>

/* The interval of v among n breakpoints, the end intervals extended. */
static int find(const double *bp, int n, double v) {
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (bp[mid] <= v)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

/* Output o of a one-axis table (rows are outputs). */
static double lookup1(const f16_table *t, int o, double a) {
  int i = find(t->bp1, t->n1, a);
  double f = (a - t->bp1[i]) / (t->bp1[i + 1] - t->bp1[i]);
  const double *row = t->v + o * t->n1;
  return (1 - f) * row[i] + f * row[i + 1];
}

/* A two-axis table, rows along bp1. */
static double lookup2(const f16_table *t, double a1, double a2) {
  int i = find(t->bp1, t->n1, a1), j = find(t->bp2, t->n2, a2);
  double f = (a1 - t->bp1[i]) / (t->bp1[i + 1] - t->bp1[i]);
  double g = (a2 - t->bp2[j]) / (t->bp2[j + 1] - t->bp2[j]);
  const double *r0 = t->v + i * t->n2, *r1 = r0 + t->n2;
  return (1 - f) * ((1 - g) * r0[j] + g * r0[j + 1]) +
         f * ((1 - g) * r1[j] + g * r1[j + 1]);
}

void f16_fused_xdot(const f16_fused *f, const double *x, const double *u, double *dx) {
  const double POW = x[0], V = x[1], alpha = x[2], beta = x[3], p = x[4], q = x[5];
  const double r = x[6], psi = x[7], theta = x[8], phi = x[9], H = x[12];
  const double thtl = u[0], el = u[1], ail = u[2], rdr = u[3];
  const double cbar = f->gm1[0], b = f->gm1[1], S = f->gm1[2], m = f->gm1[9];
  /* Hlpfcn */
  const double ca = cos(alpha), sa = sin(alpha), cb = cos(beta), sb = sin(beta);
  const double tb = sb / cb, spsi = sin(psi), cpsi = cos(psi), sth = sin(theta);
  const double cth = cos(theta), sphi = sin(phi), cphi = cos(phi);
  /* the book's ADC */
  const double tfac = 1 - 0.703e-5 * H;
  const double T = H >= 35000 ? 390 : 519 * tfac;
  const double rho = 2.377e-3 * pow(tfac, 4.14);
  const double Mach = V / sqrt(1.4 * 1716.3 * T), qdyn = 0.5 * rho * V * V;
  /* angles, Dimless, look-ups */
  const double ad = alpha * 180 / 3.14159265358979323846,
               bd = beta * 180 / 3.14159265358979323846;
  const double abd = fabs(bd);
  const double pb2V = p * b / (2 * V), qcV = q * cbar / V, rb2V = r * b / (2 * V);
  double D[9];
  for (int k = 0; k < 9; k++)
    D[k] = lookup1(&f->damp, k, ad);
  const double CX0 = lookup2(&f->cx, el, ad), CZ0 = lookup1(&f->cz, 0, ad);
  const double Cm0 = lookup2(&f->cm, el, ad), Cl0 = lookup2(&f->cl, abd, ad);
  const double Cn0 = lookup2(&f->cn, abd, ad), DLDA = lookup2(&f->dlda, bd, ad);
  const double DLDR = lookup2(&f->dldr, bd, ad), DNDA = lookup2(&f->dnda, bd, ad);
  const double DNDR = lookup2(&f->dndr, bd, ad);
  /* build-up */
  const double dxcg = f->xcgr - f->xcg, sgn = bd >= 0 ? 1 : -1;
  const double CX = CX0 + 0.5 * qcV * D[0];
  const double CY =
      -0.02 * bd + 0.021 * (ail / 20) + 0.086 * (rdr / 30) + D[1] * rb2V + D[2] * pb2V;
  const double CZ =
      CZ0 * (1 - (bd / 57.3) * (bd / 57.3)) - 0.19 * (el / 25) + 0.5 * qcV * D[3];
  const double Cl =
      sgn * Cl0 + DLDA * (ail / 20) + DLDR * (rdr / 30) + D[4] * rb2V + D[5] * pb2V;
  const double Cm = Cm0 + 0.5 * qcV * D[6] + CZ * dxcg;
  const double Cn = sgn * Cn0 + DNDA * (ail / 20) + DNDR * (rdr / 30) + D[7] * rb2V +
                    D[8] * pb2V - CY * dxcg * cbar / b;
  /* engine */
  const double cpow = thtl <= 0.77 ? 64.94 * thtl : 217.38 * thtl - 117.38;
  const double p2 = cpow >= 50 ? (POW >= 50 ? cpow : 60) : (POW >= 50 ? 40 : cpow);
  const double dp = p2 - POW;
  const double rtau = dp <= 25 ? 1 : (dp >= 50 ? 0.1 : 1.9 - 0.036 * dp);
  dx[0] = (POW >= 50 ? 5 : rtau) * (p2 - POW);
  const double Ti = lookup2(&f->tidle, Mach, H), Tm = lookup2(&f->tmil, Mach, H);
  const double Tx = lookup2(&f->tmax, Mach, H);
  const double thrust =
      POW < 50 ? Ti + (Tm - Ti) * POW * 0.02 : Tm + (Tx - Tm) * (POW - 50) * 0.02;
  /* FMdims, Gravity, FMsort */
  const double qS = qdyn * S, W = m * f->g0;
  const double Fx = CX * qS + thrust - W * sth, Fy = CY * qS + W * cth * sphi;
  const double Fz = CZ * qS + W * cth * cphi;
  const double M[3] = {Cl * qS * b, Cm * qS * cbar - r * f->he, Cn * qS * b + q * f->he};
  /* Vabdot */
  dx[1] = (Fx * ca * cb + Fy * sb + Fz * sa * cb) / m;
  dx[2] = (-Fx * sa + Fz * ca) / (m * V * cb) + q - (p * ca + r * sa) * tb;
  dx[3] = (-Fx * ca * sb + Fy * cb - Fz * sa * sb) / (m * V) + p * sa - r * ca;
  /* pqrdot */
  const double rates[6] = {p * p, p * q, p * r, q * q, q * r, r * r};
  for (int i = 0; i < 3; i++) {
    const double *k = f->gm2[i];
    dx[4 + i] = k[3] * rates[0] + k[4] * rates[1] + k[5] * rates[2] + k[6] * rates[3] +
                k[7] * rates[4] + k[8] * rates[5] + k[0] * M[0] + k[1] * M[1] +
                k[2] * M[2];
  }
  /* Eulerdot */
  const double psidot = (q * sphi + r * cphi) / cth;
  dx[7] = psidot;
  dx[8] = q * cphi - r * sphi;
  dx[9] = p + psidot * sth;
  /* uvw, xyHdot */
  const double ug = V * ca * cb, vg = V * sb, wg = V * sa * cb;
  const double fwd = ug * cth + (vg * sphi + wg * cphi) * sth,
               right = vg * cphi - wg * sphi;
  dx[10] = fwd * cpsi - right * spsi;
  dx[11] = fwd * spsi + right * cpsi;
  dx[12] = ug * sth - (vg * sphi + wg * cphi) * cth;
}
