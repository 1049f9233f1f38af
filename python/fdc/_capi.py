"""ctypes declarations of include/fdc/fdc.h (the fdc_sim API) and finding libfdc.

The library is looked for, in order:
  1. $FDC_LIBRARY, the path of libfdc.so (tests point it at the build tree);
  2. beside this package once installed (the relative path to the library
     directory is written into _install.py by ``cmake --install``);
  3. the system's library path (``libfdc.so.0``).
"""

import ctypes
import os

from ctypes import (POINTER, c_char_p, c_double, c_int, c_long, c_size_t,
                    c_void_p)

_here = os.path.dirname(os.path.abspath(__file__))


def _candidates():
    env = os.environ.get("FDC_LIBRARY")
    if env:
        yield env
        return
    try:
        from . import _install  # written at install time
        yield os.path.normpath(os.path.join(_here, _install.LIBDIR_FROM_PACKAGE,
                                            "libfdc.so.0"))
    except ImportError:
        pass
    yield "libfdc.so.0"


def _load():
    errors = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append(str(e))
    raise OSError("fdc: cannot load libfdc (set FDC_LIBRARY to the path of "
                  "libfdc.so): " + "; ".join(errors))


class OpenOptions(ctypes.Structure):
    _fields_ = [("lib_dirs", POINTER(c_char_p)), ("nlib_dirs", c_int),
                ("sets", POINTER(c_char_p)), ("nsets", c_int),
                ("init", c_char_p), ("plan", c_char_p)]


class TrimRange(ctypes.Structure):
    _fields_ = [("name", c_char_p), ("lo", c_double), ("hi", c_double)]


class TrimRequest(ctypes.Structure):
    _fields_ = [("kind", c_char_p), ("states", c_char_p),
                ("V", c_double), ("H", c_double), ("psi", c_double),
                ("gamma", c_double), ("climb_rate", c_double),
                ("turn_rate", c_double), ("pitch_rate", c_double),
                ("roll_rate", c_double), ("phi", c_double),
                ("body_axis_roll", c_int),
                ("free", c_char_p), ("fix", c_char_p), ("drift", c_char_p),
                ("ranges", POINTER(TrimRange)), ("nranges", c_int),
                ("tol", c_double), ("max_iter", c_int), ("g0", c_double)]


class OperatingPointC(ctypes.Structure):
    _fields_ = [("status", c_int),
                ("nx", c_int), ("state_name", POINTER(c_char_p)),
                ("x", POINTER(c_double)),
                ("nu", c_int), ("input_name", POINTER(c_char_p)),
                ("u", POINTER(c_double)),
                ("nvar", c_int), ("var_name", POINTER(c_char_p)),
                ("var_value", POINTER(c_double)),
                ("neq", c_int), ("eq_name", POINTER(c_char_p)),
                ("residual", POINTER(c_double)), ("max_residual", c_double),
                ("flight", c_int),
                ("gamma", c_double), ("theta", c_double), ("phi", c_double),
                ("psidot", c_double), ("thetadot", c_double),
                ("phidot", c_double),
                ("iterations", c_long), ("evaluations", c_long),
                ("message", ctypes.c_char * 1200)]


class LinRequest(ctypes.Structure):
    _fields_ = [("states", c_char_p), ("subset", c_char_p),
                ("inputs", c_char_p), ("outputs", c_char_p),
                ("perturb", c_double)]


class LinMode(ctypes.Structure):
    _fields_ = [("re", c_double), ("im", c_double), ("wn", c_double),
                ("zeta", c_double), ("period", c_double),
                ("t_half", c_double), ("name", ctypes.c_char * 40)]


class LinearModelC(ctypes.Structure):
    _fields_ = [("nx", c_int), ("nu", c_int), ("ny", c_int),
                ("A", POINTER(c_double)), ("B", POINTER(c_double)),
                ("C", POINTER(c_double)), ("D", POINTER(c_double)),
                ("x_name", POINTER(c_char_p)), ("u_name", POINTER(c_char_p)),
                ("y_name", POINTER(c_char_p)), ("x_index", POINTER(c_int)),
                ("x0", POINTER(c_double)), ("u0", POINTER(c_double)),
                ("y0", POINTER(c_double)), ("f0", POINTER(c_double)),
                ("nmodes", c_int), ("modes", POINTER(LinMode))]


ROW_FN = ctypes.CFUNCTYPE(c_int, c_void_p, c_double, POINTER(c_double), c_int)

lib = _load()

_sim = c_void_p


def _fn(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


sim_open = _fn("fdc_sim_open", _sim, c_char_p, POINTER(OpenOptions),
               POINTER(c_int), c_char_p, c_size_t)
sim_open_string = _fn("fdc_sim_open_string", _sim, c_char_p,
                      POINTER(OpenOptions), POINTER(c_int), c_char_p, c_size_t)
sim_close = _fn("fdc_sim_close", None, _sim)
sim_error = _fn("fdc_sim_error", c_char_p, _sim)
num_signals = _fn("fdc_sim_num_signals", c_int, _sim)
signal_name = _fn("fdc_sim_signal_name", c_char_p, _sim, c_int)
signal_width = _fn("fdc_sim_signal_width", c_int, _sim, c_int)
signal_element = _fn("fdc_sim_signal_element", c_char_p, _sim, c_int, c_int)
num_states = _fn("fdc_sim_num_states", c_int, _sim)
state_name = _fn("fdc_sim_state_name", c_char_p, _sim, c_int)
num_params = _fn("fdc_sim_num_params", c_int, _sim)
param_name = _fn("fdc_sim_param_name", c_char_p, _sim, c_int)
param_shape = _fn("fdc_sim_param_shape", None, _sim, c_int, POINTER(c_int),
                  POINTER(c_int))
num_data = _fn("fdc_sim_num_data", c_int, _sim)
data_name = _fn("fdc_sim_data_name", c_char_p, _sim, c_int)
num_inputs = _fn("fdc_sim_num_inputs", c_int, _sim)
input_name = _fn("fdc_sim_input_name", c_char_p, _sim, c_int)
sim_set = _fn("fdc_sim_set", c_int, _sim, c_char_p, c_char_p)
sim_set_values = _fn("fdc_sim_set_values", c_int, _sim, c_char_p,
                     POINTER(c_double), c_int, c_int)
set_experiment = _fn("fdc_sim_set_experiment", c_int, _sim, c_char_p, c_char_p)
times = _fn("fdc_sim_times", None, _sim, POINTER(c_double), POINTER(c_double),
            POINTER(c_double))
apply_oppoint = _fn("fdc_sim_apply_oppoint", c_int, _sim, c_char_p)
write_oppoint = _fn("fdc_sim_write_oppoint", c_int, _sim, c_char_p)
reset = _fn("fdc_sim_reset", c_int, _sim)
advance = _fn("fdc_sim_advance", c_int, _sim, c_double)
time = _fn("fdc_sim_time", c_double, _sim)
state = _fn("fdc_sim_state", None, _sim, POINTER(c_double))
get = _fn("fdc_sim_get", c_int, _sim, c_char_p, POINTER(c_double), c_int,
          POINTER(c_int))
select = _fn("fdc_sim_select", c_int, _sim, POINTER(c_char_p), c_int)
num_columns = _fn("fdc_sim_num_columns", c_int, _sim)
column_name = _fn("fdc_sim_column_name", c_char_p, _sim, c_int)
run = _fn("fdc_sim_run", c_int, _sim, ROW_FN, c_void_p)
max_rows = _fn("fdc_sim_max_rows", c_long, _sim)
run_arrays = _fn("fdc_sim_run_arrays", c_int, _sim, POINTER(c_double),
                 POINTER(c_double), c_long, POINTER(c_long))
trim_request_init = _fn("fdc_trim_request_init", None, POINTER(TrimRequest))
trim = _fn("fdc_sim_trim", c_int, _sim, POINTER(TrimRequest),
           POINTER(POINTER(OperatingPointC)))
apply_point = _fn("fdc_sim_apply_point", c_int, _sim, POINTER(OperatingPointC))
operating_point_free = _fn("fdc_operating_point_free", None,
                           POINTER(OperatingPointC))
lin = _fn("fdc_sim_lin", c_int, _sim, POINTER(LinRequest),
          POINTER(POINTER(LinearModelC)))
linear_model_free = _fn("fdc_linear_model_free", None, POINTER(LinearModelC))
status_text = _fn("fdc_status_text", c_char_p, c_int)
