"""Batch plans built in Python: the same study as a plan file
(docs/batch.md), written as the XML `fdcrun batch` reads.

    import fdc
    p = fdc.Plan("diagrams/examples/elevator_step.xml", seed=20261216, stop=30)
    p.normal("mass", "aircraft.GM1[10]", mean=2288.231, sd=100, lo=1900, hi=2650)
    p.draws = 200
    p.trim(kind="level", V=35, H=609.6, free="uaero.y[1] uprop.y[2]")
    p.metric("q_max", "max", signal="beaver.x.q")
    r = fdc.batch(p)          # a BatchResult, as for a plan file

or the same as a dict (fdc.Plan.from_dict, or fdc.batch(dict) directly):

    {"diagram": "...", "seed": 1, "stop": 30,
     "grid": [{"name": "V", "target": "trim.V", "range": (35, 55, 5)},
              {"name": "H", "target": "trim.H", "values": [0, 609.6]}],
     "random": {"draws": 200,
                "vars": [{"dist": "normal", "name": "mass", "target": "...",
                          "mean": 2288.231, "sd": 100}]},
     "trim": {"kind": "level", "free": "de,da,dr,pz"},
     "metrics": [{"name": "q_max", "of": "max", "signal": "beaver.x.q"}],
     "case_log": "cases"}

Numbers are written so that they read back exactly (repr), so a plan built
here and the plan file that says the same give the same cases, bit for bit.
The diagram, operating point and case-log paths are taken relative to the
current directory (a plan file's are relative to the file).
"""

import os
from xml.sax.saxutils import quoteattr

_DISTS = {"uniform": ("lo", "hi"), "normal": ("mean", "sd", "lo", "hi"),
          "lognormal": ("mu", "sigma", "lo", "hi"), "seed": ()}
_TRIM = ("kind", "V", "H", "psi", "gamma", "climb-rate", "rate", "phi", "free", "fix",
         "drift", "states", "tol", "max-iter", "fly")
_METRICS = ("final", "min", "max", "rms", "stop-time", "trim")


def _number(x):
    if isinstance(x, bool):
        raise TypeError("a number, not a truth value")
    return repr(float(x)) if not isinstance(x, int) else str(x)


def _value(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, (int, float)):
        return _number(x)
    if isinstance(x, (list, tuple)):  # free= and the like, as words
        return ",".join(str(w) for w in x)
    return str(x)


class Plan:
    """A batch plan: the diagram, grid variables, random draws, an optional
    trim per case, the metrics and the seed (docs/batch.md says what each
    means). to_xml() gives the plan file's text."""

    def __init__(self, diagram, seed=None, init=None, start=None, stop=None,
                 dt_out=None, name=None, draws=None):
        self.diagram = str(diagram)
        self.seed, self.init, self.name = seed, init, name
        self.start, self.stop, self.dt_out = start, stop, dt_out
        self.draws = draws
        self._grid, self._random, self._metrics = [], [], []
        self._trim = None
        self._case_log = None

    # the cases
    def values(self, name, target, values):
        """A grid variable taking each of values."""
        values = [float(v) for v in values]
        if not values:
            raise ValueError(f"grid variable {name!r}: no values")
        self._grid.append(("values", name, target,
                           {"list": " ".join(_number(v) for v in values)}))
        return self

    def range(self, name, target, start, stop, count):
        """A grid variable over count evenly spaced values, start to stop."""
        self._grid.append(("range", name, target,
                           {"from": start, "to": stop, "count": int(count)}))
        return self

    def _draw(self, dist, name, target, **limits):
        attrs = {k: v for k, v in limits.items() if v is not None}
        self._random.append((dist, name, target, attrs))
        return self

    def uniform(self, name, target, lo, hi):
        return self._draw("uniform", name, target, lo=lo, hi=hi)

    def normal(self, name, target, mean, sd, lo=None, hi=None):
        return self._draw("normal", name, target, mean=mean, sd=sd, lo=lo, hi=hi)

    def lognormal(self, name, target, mu, sigma, lo=None, hi=None):
        return self._draw("lognormal", name, target, mu=mu, sigma=sigma, lo=lo, hi=hi)

    def seed_of(self, name, target):
        """A random seed drawn per case for a WhiteNoise (or other) seed."""
        return self._draw("seed", name, target)

    # per case
    def trim(self, **options):
        """A trim before each flight, with `fdcrun trim`'s options (climb_rate
        for climb-rate, max_iter for max-iter; fly=False: no flight)."""
        opts = {k.replace("_", "-"): v for k, v in options.items() if v is not None}
        bad = [k for k in opts if k not in _TRIM]
        if bad:
            raise ValueError(f"trim: no option {bad[0]!r} (options: {', '.join(_TRIM)})")
        self._trim = opts
        return self

    def metric(self, name, of, signal=None, var=None):
        if of not in _METRICS:
            raise ValueError(f"metric {name!r}: of= is one of {', '.join(_METRICS)}")
        self._metrics.append((name, of, signal, var))
        return self

    def case_log(self, directory):
        """Also write each case's full log into directory."""
        self._case_log = str(directory)
        return self

    @classmethod
    def from_dict(cls, d):
        d = dict(d)
        known = {"diagram", "seed", "init", "start", "stop", "dt_out", "name", "grid",
                 "random", "trim", "metrics", "case_log"}
        bad = [k for k in d if k not in known]
        if bad:
            raise ValueError(f"plan: no key {bad[0]!r} (keys: {', '.join(sorted(known))})")
        p = cls(d["diagram"], seed=d.get("seed"), init=d.get("init"),
                start=d.get("start"), stop=d.get("stop"), dt_out=d.get("dt_out"),
                name=d.get("name"))
        for g in d.get("grid", []):
            if "range" in g:
                p.range(g.get("name"), g["target"], *g["range"])
            else:
                p.values(g.get("name"), g["target"], g["values"])
        rnd = d.get("random")
        if rnd:
            p.draws = rnd["draws"]
            for v in rnd.get("vars", []):
                v = dict(v)
                dist = v.pop("dist")
                if dist not in _DISTS:
                    raise ValueError(f"random: no distribution {dist!r}")
                name, target = v.pop("name", None), v.pop("target")
                p._draw(dist, name, target, **v)
        if d.get("trim") is not None:
            p.trim(**d["trim"])
        for m in d.get("metrics", []):
            p.metric(m.get("name"), m["of"], signal=m.get("signal"), var=m.get("var"))
        if d.get("case_log"):
            p.case_log(d["case_log"])
        return p

    def to_xml(self):
        def attrs(pairs):
            return "".join(f" {k}={quoteattr(_value(v))}" for k, v in pairs
                           if v is not None)

        head = [("diagram", os.path.abspath(self.diagram)),
                ("init", os.path.abspath(self.init) if self.init else None),
                ("seed", self.seed), ("start", self.start), ("stop", self.stop),
                ("dt-out", self.dt_out), ("name", self.name)]
        out = ['<?xml version="1.0" encoding="UTF-8"?>', f"<batch{attrs(head)}>"]
        if self._grid:
            out.append("  <grid>")
            for kind, name, target, a in self._grid:
                out.append(f"    <{kind}{attrs([('name', name), ('target', target)])}"
                           f"{attrs(a.items())}/>")
            out.append("  </grid>")
        if self._random:
            if not self.draws:
                raise ValueError("random variables need draws= (the number of draws)")
            out.append(f"  <random{attrs([('draws', int(self.draws))])}>")
            for dist, name, target, a in self._random:
                out.append(f"    <{dist}{attrs([('name', name), ('target', target)])}"
                           f"{attrs(a.items())}/>")
            out.append("  </random>")
        if self._trim is not None:
            out.append(f"  <trim{attrs(self._trim.items())}/>")
        for name, of, signal, var in self._metrics:
            out.append(f"  <metric{attrs([('name', name), ('of', of)])}"
                       f"{attrs([('signal', signal), ('var', var)])}/>")
        if self._case_log:
            out.append(f"  <case-log{attrs([('dir', os.path.abspath(self._case_log))])}/>")
        out.append("</batch>")
        return "\n".join(out) + "\n"
