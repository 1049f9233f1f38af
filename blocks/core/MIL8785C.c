/*
 * MIL8785C: Dryden turbulence intensities and scale lengths with height,
 * from MIL-F-8785C, section 3.7 (the Dryden form), for the UDRYD/VDRYD/
 * WDRYD filters or Dryden.
 *
 * Low altitude, h < 1000 ft (h above ground, W20 the wind speed at 20 ft):
 *   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2          (h in ft)
 *   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
 * Medium/high altitude, h > 2000 ft:
 *   L_u = L_v = L_w = 1750 ft, sigma_u = sigma_v = sigma_w from the
 *   probability-of-exceedance curves of MIL-F-8785C Figure 7 (interpolated
 *   linearly in altitude between its tabulated points: 500, 1750, 3750,
 *   7500, 15000, 25000 ... 80000 ft; the last value holds above 80000 ft).
 * 1000 to 2000 ft: each length and intensity linear in h between the low-
 * altitude value at 1000 ft and the medium/high-altitude value at 2000 ft.
 *
 * level picks the curve of Figure 7 and the standard's W20:
 *   light    P(exceed) = 10^-2,  W20 = 15 knots
 *   moderate P(exceed) = 10^-3,  W20 = 30 knots
 *   severe   P(exceed) = 10^-5,  W20 = 45 knots
 * Heights below 10 ft are taken as 10 ft (L_w = h would vanish at the
 * ground). Inputs and outputs are SI; the formulas are evaluated in ft.
 *
 * Ports
 *   input  h      1  height above ground [m]
 *   output sigma  3  sigma_u sigma_v sigma_w, RMS gust intensities [m/s]
 *   output L      3  L_u L_v L_w, scale lengths [m]
 *
 * Parameters
 *   level  text: light, moderate or severe (default moderate)
 *   W20    wind speed at 20 ft for the low-altitude intensities, >= 0, or 0
 *          for the level's (7.7167, 15.433, 23.150 m/s) (default 0)   [m/s]
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"
#include "interval.h"
#include "param.h"

enum { IN_H };
enum { OUT_SIGMA, OUT_L };
enum { P_LEVEL, P_W20 };
enum { LIGHT, MODERATE, SEVERE, NLEVELS };

#define FT        0.3048            /* m */
#define KNOT      (1852.0 / 3600.0) /* m/s */
#define LOW_TOP   1000.0            /* ft: low-altitude formulas up to here */
#define HIGH_FROM 2000.0            /* ft: Figure 7 from here on */
#define HIGH_L    1750.0            /* ft */
#define MIN_H     10.0              /* ft */

static const fdc_port_spec inputs[] = {
    [IN_H] = {.name = "h", .width = 1, .direct = 1, .doc = "height above ground"},
};

static const fdc_port_spec outputs[] = {
    [OUT_SIGMA] = {.name = "sigma",
                   .width = 3,
                   .elements = "sigma_u sigma_v sigma_w",
                   .doc = "RMS gust intensities"},
    [OUT_L] = {.name = "L",
               .width = 3,
               .elements = "L_u L_v L_w",
               .doc = "scale lengths"},
};

static const fdc_param_spec params[] = {
    [P_LEVEL] = {.name = "level",
                 .kind = FDC_TEXT,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "moderate",
                 .unit = "",
                 .doc = "light, moderate or severe"},
    [P_W20] = {.name = "W20",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = 1,
               .default_value = "0",
               .unit = "m/s",
               .doc = "wind speed at 20 ft, 0 for the level's"},
};

static const char *const level_names[NLEVELS] = {"light", "moderate", "severe"};
static const double level_W20_knots[NLEVELS] = {15.0, 30.0, 45.0};

/* MIL-F-8785C Figure 7: altitude [ft] and RMS intensity [ft/s] on the
   curves for 10^-2, 10^-3 and 10^-5. */
enum { NFIG7 = 12 };
static const double fig7_h[NFIG7] = {500,   1750,  3750,  7500,  15000, 25000,
                                     35000, 45000, 55000, 65000, 75000, 80000};
static const double fig7_sigma[NLEVELS][NFIG7] = {
    [LIGHT] = {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0, 0, 0, 0, 0},
    [MODERATE] = {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0, 0, 0},
    [SEVERE] = {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
};

typedef struct mil_work {
  const double *curve; /* the level's row of Figure 7 */
  double sigma_w_low;  /* 0.1 W20, ft/s */
  /* the two ends of the 1000-2000 ft blend, fixed by the level: worked
     out once (their powers cost more than the rest of the block) */
  double L_low[3], sigma_low[3], L_high[3], sigma_high[3];
} mil_work;

static int level_index(const char *level) {
  int k = 0;
  while (k < NLEVELS && strcmp(level, level_names[k]) != 0)
    k++;
  return k;
}

static int setup(fdc_block *b) {
  const char *level = b->p[P_LEVEL].text;
  if (level_index(level) == NLEVELS)
    return fdc_block_fail(b, "level '%s' is not light, moderate or severe", level);
  return param_require_nonnegative(b, P_W20);
}

static void low_altitude(const mil_work *w, double h, double L[3], double sigma[3]);
static void high_altitude(const mil_work *w, double h, double L[3], double sigma[3]);

static int init(fdc_block *b, double *x0) {
  (void)x0;
  mil_work *w = malloc(sizeof *w);
  if (!w) return fdc_block_fail(b, "out of memory");
  int k = level_index(b->p[P_LEVEL].text);
  double W20 =
      b->p[P_W20].v[0] > 0.0 ? b->p[P_W20].v[0] / FT : level_W20_knots[k] * KNOT / FT;
  w->curve = fig7_sigma[k];
  w->sigma_w_low = 0.1 * W20;
  low_altitude(w, LOW_TOP, w->L_low, w->sigma_low);
  high_altitude(w, HIGH_FROM, w->L_high, w->sigma_high);
  b->work = w;
  return 0;
}

static void release(fdc_block *b) { free(b->work); }

/* Low-altitude lengths and intensities at h (ft), as [u v w]. */
static void low_altitude(const mil_work *w, double h, double L[3], double sigma[3]) {
  double d = 0.177 + 0.000823 * h;
  double d04 = pow(d, 0.4); /* d^1.2 = (d^0.4)^3: one power, not two */
  L[0] = L[1] = h / (d04 * d04 * d04);
  L[2] = h;
  sigma[2] = w->sigma_w_low;
  sigma[0] = sigma[1] = w->sigma_w_low / d04;
}

/* Medium/high-altitude ones: Figure 7 interpolated in h (ft). */
static void high_altitude(const mil_work *w, double h, double L[3], double sigma[3]) {
  double s;
  if (h >= fig7_h[NFIG7 - 1]) {
    s = w->curve[NFIG7 - 1];
  } else {
    int i = interval_find(fig7_h, 1, NFIG7, h);
    double f = (h - fig7_h[i]) / (fig7_h[i + 1] - fig7_h[i]);
    s = w->curve[i] + f * (w->curve[i + 1] - w->curve[i]);
  }
  for (int k = 0; k < 3; k++)
    L[k] = HIGH_L, sigma[k] = s;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const mil_work *w = b->work;
  double h = fmax(b->u[IN_H][0] / FT, MIN_H); /* NaN becomes MIN_H too */
  double L[3], sigma[3];
  if (h <= LOW_TOP) {
    low_altitude(w, h, L, sigma);
  } else if (h >= HIGH_FROM) {
    high_altitude(w, h, L, sigma);
  } else {
    double f = (h - LOW_TOP) / (HIGH_FROM - LOW_TOP);
    for (int k = 0; k < 3; k++) {
      L[k] = w->L_low[k] + f * (w->L_high[k] - w->L_low[k]);
      sigma[k] = w->sigma_low[k] + f * (w->sigma_high[k] - w->sigma_low[k]);
    }
  }
  for (int k = 0; k < 3; k++) {
    b->y[OUT_SIGMA][k] = sigma[k] * FT;
    b->y[OUT_L][k] = L[k] * FT;
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_MIL8785C = {
    .name = "MIL8785C",
    .summary = "MIL-F-8785C Dryden turbulence intensities and scale lengths with height",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .init = init,
    .output = output,
    .release = release,
};
