/*
 * am.h: the layout of FDC's AM, the aerodynamic model, shared by the block
 * that evaluates it (Aeromod) and the one that reads its CYbdot (xdotcorr).
 *
 *   AM  6x19, one row per coefficient CX CY CZ Cl Cm Cn over the regressor
 *       [1 a a^2 a^3 b b^2 b^3 p^ q^ r^ de df da dr a.df a.dr a.da de.b^2 bdot^]
 *
 * bdot^ is the last column: Aeromod leaves its term out by reading only
 * the columns before it, and xdotcorr puts its effect back into betadot.
 */
#ifndef FDC_BLOCKS_AM_H
#define FDC_BLOCKS_AM_H

enum { AM_ROW_CX, AM_ROW_CY, AM_ROW_CZ, AM_ROW_CL, AM_ROW_CM, AM_ROW_CN, AM_ROWS };

enum { AM_COLS = 19, AM_COL_BDOT = AM_COLS - 1 };

#endif
