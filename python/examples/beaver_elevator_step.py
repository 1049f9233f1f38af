#!/usr/bin/env python3
"""The Beaver from Python: trim, linearise, fly an elevator step, plot.

    python3 beaver_elevator_step.py [DIAGRAM] [-o PLOT.png] [--stop S]

Trims FDC 1.4's level flight (V = 35 m/s, H = 609.6 m), prints the modes of
the linear model, flies 0.05 rad more elevator from t = 1 s (the step is
made by stepping the simulation and setting the input on the way) and
plots V, alpha, q and theta with matplotlib when it is installed (it says
so when it is not). See docs/api.md.
"""
import argparse
import math
import os
import sys

import fdc


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.join(here, "..", "..", "diagrams", "beaver.xml")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("diagram", nargs="?", default=default)
    ap.add_argument("-o", "--output", default="beaver_elevator_step.png",
                    help="the plot (default %(default)s)")
    ap.add_argument("--stop", type=float, default=30.0, help="seconds to fly")
    ap.add_argument("--step", type=float, default=0.05, help="elevator step [rad]")
    args = ap.parse_args()

    m = fdc.Model(args.diagram)
    op = m.trim(V=35, H=609.6, free=["de", "da", "dr", "pz"])
    print("trimmed: max |residual| %.2g" % op.max_residual)
    for name in ("beaver.x.alpha", "uaero.y.de", "uprop.y.pz"):
        print("  %-16s %12.8f" % (name, op[name]))

    lin = m.lin(op)
    print("modes:")
    for mode in lin.modes:
        if mode.name in ("", "neutral", "height"):
            continue
        print("  %-13s wn %7.4f rad/s  zeta %7.4f  period %s" % (
            mode.name, mode.wn, mode.zeta,
            "%.2f s" % mode.period if mode.period else "-"))

    # The step: fly to 1 s, move the elevator, fly on, reading as we go.
    names = ["beaver.x.V", "beaver.x.alpha", "beaver.x.q", "beaver.x.theta"]
    t, rows = [], []
    de0 = op["uaero.y.de"]
    dt = 0.05
    for k in range(int(round(args.stop / dt)) + 1):
        time = k * dt
        if k:
            m.advance(time)
        if abs(time - 1.0) < 1e-9:
            m.set("uaero.y.de", de0 + args.step)
        t.append(time)
        rows.append([m.get(n) for n in names])
    q = [r[2] for r in rows]
    print("after the step: q from %.4f to %.4f rad/s, V at %g s: %.3f m/s" % (
        min(q), max(q), args.stop, rows[-1][0]))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (apt install python3-matplotlib)")
        return 0
    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(7, 8))
    for j, (ax, name) in enumerate(zip(axes, names)):
        scale = 1.0 if name.endswith(".V") else 180 / math.pi
        ax.plot(t, [r[j] * scale for r in rows])
        ax.set_ylabel(name.split(".")[-1] + (" [m/s]" if scale == 1 else " [deg]"))
        ax.grid(True)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("DHC-2 Beaver: elevator step of %g rad at t = 1 s" % args.step)
    fig.savefig(args.output, dpi=100)
    print("plot written to %s" % args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
