"""fdc from Python: open a diagram, set values, run, trim and linearise.

    import fdc
    m = fdc.Model("diagrams/beaver.xml")
    m.set("uaero.y.de", -0.12)                  # an input, parameter or data entry
    r = m.run(stop=60)                           # numpy arrays by signal name
    r["beaver.x.V"], r.t, r["beaver.x"]          # one element, time, a whole signal
    op = m.trim(V=35, H=609.6, free=["de", "da", "dr", "pz"])
    lin = m.lin(op)                              # lin.A, lin.B, ..., lin.modes

Errors raise fdc.FdcError, carrying the status (fdc/status.h's numbers,
fdcrun's exit codes) and the located message. Units are SI and radians.
A thin layer over the C API of include/fdc/fdc.h (docs/api.md).
"""

import ctypes
from collections import namedtuple

import numpy as np

from . import _capi

__all__ = ["Model", "Result", "OperatingPoint", "Linear", "Mode", "FdcError",
           "OK", "ERR_USAGE", "ERR_DIAGRAM", "ERR_SOLVER", "ERR_IO",
           "ERR_NO_TRIM", "ERR_MEMORY"]

OK, ERR_USAGE, ERR_DIAGRAM, ERR_SOLVER, ERR_IO, ERR_NO_TRIM = 0, 2, 3, 4, 5, 6
ERR_MEMORY = 8


class FdcError(Exception):
    """A failed call: .status (an fdc_status) and .message (located)."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status
        self.message = message


def _b(text):
    return None if text is None else str(text).encode()


def _s(raw):
    return None if raw is None else raw.decode()


def _words(value):
    """A list of names, or a comma/space separated string, as C text."""
    if value is None:
        return None
    if isinstance(value, str):
        return value.encode()
    return ",".join(value).encode()


def _strings(ptr, n):
    return [ptr[i].decode() for i in range(n)]


def _numbers(ptr, n):
    return np.array([ptr[i] for i in range(n)], dtype=float)


def _text(value):
    """A value for fdc_sim_set: numbers as rows x cols, or text as is."""
    if isinstance(value, str):
        return value, None
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        a = a.reshape(1, 1)
    elif a.ndim == 1:
        a = a.reshape(1, -1)
    elif a.ndim != 2:
        raise ValueError("a parameter is a scalar, a vector or a matrix")
    return None, np.ascontiguousarray(a)


class Result:
    """The rows of a run: .t, .columns, .values (rows x columns).

    r["beaver.x.V"] is one column; r["beaver.x"] the columns of a whole
    signal (rows x width) when the run logged it whole.
    """

    def __init__(self, t, columns, values, message=""):
        self.t = t
        self.columns = list(columns)
        self.values = values
        self.message = message
        self._index = {c: j for j, c in enumerate(self.columns)}

    def keys(self):
        return list(self.columns)

    def __contains__(self, name):
        try:
            self[name]
            return True
        except KeyError:
            return False

    def __getitem__(self, name):
        if name in ("t", "time"):
            return self.t
        j = self._index.get(name)
        if j is not None:
            return self.values[:, j]
        cols = [j for j, c in enumerate(self.columns)
                if c.startswith(name + ".") or c.startswith(name + "[")]
        if not cols:
            raise KeyError(name)
        return self.values[:, cols]

    def __len__(self):
        return len(self.t)

    def to_pandas(self):
        """A pandas DataFrame indexed by time (pandas must be installed)."""
        import pandas as pd
        return pd.DataFrame(self.values, index=pd.Index(self.t, name="time"),
                            columns=self.columns)


class OperatingPoint:
    """A trimmed (or closest) point: states .x and inputs .u by name, the
    trim variables .vars, .max_residual, .ok; flight trims also .gamma,
    .theta, .phi (rad)."""

    def __init__(self, ptr):
        self._ptr = ptr
        p = ptr.contents
        self.status = p.status
        self.ok = p.status == OK
        self.x = dict(zip(_strings(p.state_name, p.nx), _numbers(p.x, p.nx)))
        self.u = dict(zip(_strings(p.input_name, p.nu), _numbers(p.u, p.nu)))
        self.vars = dict(zip(_strings(p.var_name, p.nvar),
                             _numbers(p.var_value, p.nvar)))
        self.residual = dict(zip(_strings(p.eq_name, p.neq),
                                 _numbers(p.residual, p.neq)))
        self.max_residual = p.max_residual
        self.flight = bool(p.flight)
        self.gamma, self.theta, self.phi = p.gamma, p.theta, p.phi
        self.psidot, self.thetadot, self.phidot = p.psidot, p.thetadot, p.phidot
        self.iterations, self.evaluations = p.iterations, p.evaluations
        self.message = p.message.decode()

    def __getitem__(self, name):
        for d in (self.vars, self.x, self.u):
            if name in d:
                return d[name]
        raise KeyError(name)

    def __del__(self):
        if getattr(self, "_ptr", None):
            _capi.operating_point_free(self._ptr)
            self._ptr = None

    def __repr__(self):
        return "OperatingPoint(%s, max_residual=%.3g, vars=%r)" % (
            "trimmed" if self.ok else "not trimmed", self.max_residual,
            self.vars)


Mode = namedtuple("Mode", "name eigenvalue wn zeta period t_half")
Mode.__doc__ = ("A mode of A: name (short period, phugoid, Dutch roll, roll, "
                "spiral, or ''), eigenvalue (complex; a pair listed once, "
                "imag > 0), natural frequency wn [rad/s], damping zeta, period "
                "[s] (0 for a real root), t_half [s] (< 0: -time to double)")


class Linear:
    """d(dx)/dt = A dx + B du, dy = C dx + D du: .A .B .C .D (numpy), the
    names .x_names .u_names .y_names, the point .x0 .u0 .y0 .f0, .modes."""

    def __init__(self, ptr):
        p = ptr.contents
        nx, nu, ny = p.nx, p.nu, p.ny

        def mat(m, r, c):
            return _numbers(m, r * c).reshape(r, c)

        self.A, self.B = mat(p.A, nx, nx), mat(p.B, nx, nu)
        self.C, self.D = mat(p.C, ny, nx), mat(p.D, ny, nu)
        self.x_names = _strings(p.x_name, nx)
        self.u_names = _strings(p.u_name, nu)
        self.y_names = _strings(p.y_name, ny)
        self.x0, self.u0 = _numbers(p.x0, nx), _numbers(p.u0, nu)
        self.y0, self.f0 = _numbers(p.y0, ny), _numbers(p.f0, nx)
        self.modes = [Mode(p.modes[k].name.decode(),
                           complex(p.modes[k].re, p.modes[k].im),
                           p.modes[k].wn, p.modes[k].zeta, p.modes[k].period,
                           p.modes[k].t_half) for k in range(p.nmodes)]
        _capi.linear_model_free(ptr)

    def mode(self, name):
        """The mode called name (KeyError if there is none)."""
        for m in self.modes:
            if m.name == name:
                return m
        raise KeyError(name)

    @property
    def eigenvalues(self):
        """Every eigenvalue of A, complex pairs both."""
        ev = []
        for m in self.modes:
            ev.append(m.eigenvalue)
            if m.eigenvalue.imag > 0:
                ev.append(m.eigenvalue.conjugate())
        return np.array(ev)


def _c_strings(items):
    items = [_b(i) for i in items]
    return (ctypes.c_char_p * max(len(items), 1))(*items), len(items)


class Model:
    """A diagram opened for simulation (fdc_sim).

    Model(path) or Model(xml=TEXT); lib_dirs: library directories (fdcrun
    -I); sets: {"PATH.PARAM": value} or ["PATH.PARAM=VALUE"] (fdcrun --set);
    init: an operating-point file (fdcrun --init); plan: "fast" (default)
    or "reference" (fdcrun --plan).
    """

    def __init__(self, path=None, *, xml=None, lib_dirs=(), sets=None,
                 init=None, plan=None):
        if (path is None) == (xml is None):
            raise ValueError("give a diagram path or xml=, one of them")
        if isinstance(sets, dict):
            sets = ["%s=%s" % (k, v if isinstance(v, str) else
                               " ".join(repr(float(x)) for x in
                                        np.ravel(v)))
                    for k, v in sets.items()]
        dirs, ndirs = _c_strings(lib_dirs)
        sts, nsets = _c_strings(sets or ())
        self._keep = (dirs, sts)
        opt = _capi.OpenOptions(dirs, ndirs, sts, nsets, _b(init), _b(plan))
        status = ctypes.c_int(0)
        err = ctypes.create_string_buffer(2048)
        if path is not None:
            self._s = _capi.sim_open(_b(path), ctypes.byref(opt),
                                     ctypes.byref(status), err, len(err))
        else:
            self._s = _capi.sim_open_string(_b(xml), ctypes.byref(opt),
                                            ctypes.byref(status), err,
                                            len(err))
        if not self._s:
            raise FdcError(status.value, err.value.decode())

    # -- plumbing --
    def _check(self, status):
        if status != OK:
            raise FdcError(status, _s(_capi.sim_error(self._s)))
        return status

    def close(self):
        if getattr(self, "_s", None):
            _capi.sim_close(self._s)
            self._s = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- names --
    @property
    def states(self):
        """State names, in the order of the state vector."""
        return [_s(_capi.state_name(self._s, i))
                for i in range(_capi.num_states(self._s))]

    @property
    def signals(self):
        """{signal name: width} for every block output."""
        return {_s(_capi.signal_name(self._s, i)): _capi.signal_width(self._s, i)
                for i in range(_capi.num_signals(self._s))}

    def elements(self, signal):
        """The element names of a signal ("beaver.x" -> ["beaver.x.V", ...])."""
        for i in range(_capi.num_signals(self._s)):
            if _s(_capi.signal_name(self._s, i)) == signal:
                return [_s(_capi.signal_element(self._s, i, k))
                        for k in range(_capi.signal_width(self._s, i))]
        raise KeyError(signal)

    @property
    def params(self):
        """{"path.NAME": (rows, cols)} for every block parameter."""
        out = {}
        r, c = ctypes.c_int(), ctypes.c_int()
        for i in range(_capi.num_params(self._s)):
            _capi.param_shape(self._s, i, ctypes.byref(r), ctypes.byref(c))
            out[_s(_capi.param_name(self._s, i))] = (r.value, c.value)
        return out

    @property
    def data(self):
        """Names of the entries of the diagram's data files."""
        return [_s(_capi.data_name(self._s, i))
                for i in range(_capi.num_data(self._s))]

    @property
    def inputs(self):
        """The top-level Constant elements (what trim may free)."""
        return [_s(_capi.input_name(self._s, i))
                for i in range(_capi.num_inputs(self._s))]

    # -- values --
    def set(self, name, value):
        """Sets an input, a parameter, a data entry or one element of one
        ("aircraft.GM1[10]"): a number, a sequence, a 2-D array or text."""
        text, a = _text(value)
        if text is not None:
            self._check(_capi.sim_set(self._s, _b(name), _b(text)))
        else:
            ptr = a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
            self._check(_capi.sim_set_values(self._s, _b(name), ptr,
                                             a.shape[0], a.shape[1]))

    def experiment(self, **settings):
        """start=, stop=, dt_out=, rtol=, atol=, step=, method= (fdcrun's options)."""
        for key, value in settings.items():
            if value is None:
                continue
            self._check(_capi.set_experiment(self._s,
                                             _b(key.replace("_", "-")),
                                             _b(value if isinstance(value, str)
                                                else repr(float(value)))))

    @property
    def times(self):
        """(start, stop, dt_out) of the experiment."""
        a, b, c = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _capi.times(self._s, ctypes.byref(a), ctypes.byref(b), ctypes.byref(c))
        return a.value, b.value, c.value

    def load_oppoint(self, path):
        """Starts from an operating-point file (fdcrun --init)."""
        self._check(_capi.apply_oppoint(self._s, _b(path)))

    def save_oppoint(self, path):
        """Writes the initial states and inputs as an operating-point file."""
        self._check(_capi.write_oppoint(self._s, _b(path)))

    def apply(self, op):
        """Makes an OperatingPoint the initial state and inputs."""
        self._check(_capi.apply_point(self._s, op._ptr))

    # -- stepping --
    def reset(self):
        self._check(_capi.reset(self._s))

    def advance(self, t):
        """Integrates to time t; returns the time reached (earlier when a
        stop condition fired)."""
        self._check(_capi.advance(self._s, float(t)))
        return self.time

    @property
    def time(self):
        return _capi.time(self._s)

    @property
    def state(self):
        x = (ctypes.c_double * max(_capi.num_states(self._s), 1))()
        _capi.state(self._s, x)
        return np.array(x[:_capi.num_states(self._s)])

    def get(self, name):
        """A signal (array), an element or a state (float) at the time
        reached."""
        n = ctypes.c_int(0)
        buf = (ctypes.c_double * 1)()
        status = _capi.get(self._s, _b(name), buf, 1, ctypes.byref(n))
        if status != OK and n.value > 1:
            buf = (ctypes.c_double * n.value)()
            status = _capi.get(self._s, _b(name), buf, n.value,
                               ctypes.byref(n))
        self._check(status)
        return np.array(buf[:n.value]) if n.value > 1 else buf[0]

    # -- runs --
    def run(self, stop=None, *, start=None, dt_out=None, signals=None):
        """Runs the experiment from its start; a Result. signals: the
        signals or elements to record (default: the diagram's log)."""
        self.experiment(start=start, stop=stop, dt_out=dt_out)
        if signals is not None:
            if isinstance(signals, str):
                signals = [signals]
            names, n = _c_strings(signals)
            self._check(_capi.select(self._s, names, n))
        rows = _capi.max_rows(self._s)
        ncols = _capi.num_columns(self._s)
        t = np.empty(rows)
        v = np.empty((rows, ncols))
        got = ctypes.c_long(0)
        dp = ctypes.POINTER(ctypes.c_double)
        self._check(_capi.run_arrays(self._s, t.ctypes.data_as(dp),
                                     v.ctypes.data_as(dp), rows,
                                     ctypes.byref(got)))
        cols = [_s(_capi.column_name(self._s, j)) for j in range(ncols)]
        return Result(t[:got.value].copy(), cols, v[:got.value].copy(),
                      _s(_capi.sim_error(self._s)))

    # -- trim and linear models --
    def trim(self, V=None, H=None, *, free=None, fix=None, drift=None,
             kind=None, states=None, psi=None, gamma=None, climb_rate=None,
             turn_rate=None, pitch_rate=None, roll_rate=None, phi=None,
             body_axis_roll=False, ranges=None, tol=None, max_iter=None,
             g0=None, strict=True):
        """A steady state (fdcrun trim; angles in rad, rates in rad/s).
        free: inputs to solve for ("de" or "uaero.y.de"). The model then
        starts from the point found. strict: raise FdcError when no steady
        state is found (otherwise the closest point is returned)."""
        r = _capi.TrimRequest()
        _capi.trim_request_init(ctypes.byref(r))
        for name, value in (("V", V), ("H", H), ("psi", psi),
                            ("gamma", gamma), ("climb_rate", climb_rate),
                            ("turn_rate", turn_rate), ("pitch_rate", pitch_rate),
                            ("roll_rate", roll_rate), ("phi", phi),
                            ("tol", tol), ("g0", g0)):
            if value is not None:
                setattr(r, name, float(value))
        r.kind, r.states = _b(kind), _b(states)
        r.free, r.fix, r.drift = _words(free), _words(fix), _words(drift)
        r.body_axis_roll = int(bool(body_axis_roll))
        if max_iter:
            r.max_iter = int(max_iter)
        keep = None
        if ranges:
            keep = (_capi.TrimRange * len(ranges))(
                *[_capi.TrimRange(_b(k), float(lo), float(hi))
                  for k, (lo, hi) in ranges.items()])
            r.ranges, r.nranges = keep, len(ranges)
        out = ctypes.POINTER(_capi.OperatingPointC)()
        status = _capi.trim(self._s, ctypes.byref(r), ctypes.byref(out))
        del keep
        if out:
            op = OperatingPoint(out)
            if status == OK or not strict:
                return op
        self._check(status)

    def lin(self, op=None, *, subset=None, inputs=None, outputs=None,
            states=None, perturb=0.0):
        """The linear model about op (an OperatingPoint; default: the
        initial state and inputs). subset: "long", "lat" or state names."""
        if op is not None:
            self.apply(op)
        r = _capi.LinRequest(_b(states), _words(subset), _words(inputs),
                             _words(outputs), float(perturb))
        out = ctypes.POINTER(_capi.LinearModelC)()
        self._check(_capi.lin(self._s, ctypes.byref(r), ctypes.byref(out)))
        return Linear(out)


# Batch studies (python/fdc/batch.py, docs/batch.md).
from .batch import BatchResult, batch, read_mat, read_table  # noqa: E402
from .plan import Plan  # noqa: E402

__all__ += ["batch", "BatchResult", "read_table", "read_mat", "Plan"]
