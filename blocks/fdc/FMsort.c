/*
 * FMsort: total force and moment on the aircraft.
 *
 *   Ftot = [X Y Z]aero + [X Y Z]prop + Fgr + Fw
 *   Mtot = [L M N]aero + [L M N]prop
 * (gravity and wind forces act at the centre of gravity: no moment).
 *
 * Ports
 *   input  FMaero  6  X Y Z L M N   aerodynamic forces [N] and moments [N m]
 *   input  FMprop  6  X Y Z L M N   propulsive forces [N] and moments [N m]
 *   input  Fgr     3  Xgr Ygr Zgr   gravity force [N]
 *   input  Fw      3  Xw Yw Zw      wind force [N]
 *   output Ftot    3  Fx Fy Fz [N]
 *   output Mtot    3  L M N [N m]
 *
 * No parameters.
 */
#include "fdc/block.h"

enum { IN_AERO, IN_PROP, IN_GR, IN_W };

static const fdc_port_spec inputs[] = {
    [IN_AERO] = {.name = "FMaero",
                 .width = 6,
                 .elements = "X Y Z L M N",
                 .direct = 1,
                 .doc = "aerodynamic forces and moments"},
    [IN_PROP] = {.name = "FMprop",
                 .width = 6,
                 .elements = "X Y Z L M N",
                 .direct = 1,
                 .doc = "propulsive forces and moments"},
    [IN_GR] = {.name = "Fgr",
               .width = 3,
               .elements = "Xgr Ygr Zgr",
               .direct = 1,
               .doc = "gravity force"},
    [IN_W] = {.name = "Fw",
              .width = 3,
              .elements = "Xw Yw Zw",
              .direct = 1,
              .doc = "wind force"},
};

enum { OUT_FTOT, OUT_MTOT };

static const fdc_port_spec outputs[] = {
    [OUT_FTOT] = {.name = "Ftot",
                  .width = 3,
                  .elements = "Fx Fy Fz",
                  .doc = "total force along the body axes"},
    [OUT_MTOT] = {.name = "Mtot",
                  .width = 3,
                  .elements = "L M N",
                  .doc = "total moment about the body axes"},
};

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *aero = b->u[IN_AERO], *prop = b->u[IN_PROP];
  const double *gr = b->u[IN_GR], *w = b->u[IN_W];
  for (int i = 0; i < 3; i++) {
    b->y[OUT_FTOT][i] = aero[i] + prop[i] + gr[i] + w[i];
    b->y[OUT_MTOT][i] = aero[3 + i] + prop[3 + i];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_FMsort = {
    .name = "FMsort",
    .summary = "total force (aero + prop + gravity + wind) and moment (aero + prop)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
