"""Batch studies from Python: run a plan (docs/batch.md) on every core and
get its results table as numpy arrays.

    import fdc
    r = fdc.batch("diagrams/studies/level_trims.xml", threads=2)
    r["V"], r["de"], r.status              # a column each, one entry per case
    r.failed                               # cases whose status is not "ok"
    r.to_pandas()                          # the table as a DataFrame

The study runs in libfdc (fdc_batch_run, the engine of `fdcrun batch`),
on worker threads, into a table that is the file `fdcrun batch` writes
(``output=`` keeps it). A failing case is a row, not an exception; an
invalid plan raises FdcError with the located message.
"""

import csv
import ctypes
import os
import tempfile

import numpy as np

from . import _capi

_run = _capi._fn("fdc_batch_run", ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                 ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_char_p,
                 ctypes.c_size_t)

_TEXT_COLUMNS = ("status", "message")


class BatchResult:
    """A study's results table: .columns (names in order), one numpy array
    per column by name (``case`` whole numbers, ``status`` and ``message``
    text, every other column float with NaN where the table has no value),
    and .identity, the table's first line (plan hash, seed, cases)."""

    def __init__(self, identity, names, rows):
        self.identity = identity
        self.columns = list(names)
        self._data = {}
        for k, name in enumerate(names):
            cells = [row[k] for row in rows]
            if name == "case":
                self._data[name] = np.array([int(c) for c in cells], dtype=np.int64)
            elif name in _TEXT_COLUMNS:
                self._data[name] = np.array(cells, dtype=str)
            else:
                self._data[name] = np.array(
                    [float(c) if c != "" else np.nan for c in cells], dtype=float)

    def __getitem__(self, name):
        return self._data[name]

    def __contains__(self, name):
        return name in self._data

    def __len__(self):
        return len(self._data["case"])

    @property
    def status(self):
        return self._data["status"]

    @property
    def failed(self):
        """A boolean array: True for each case that did not succeed."""
        return self._data["status"] != "ok"

    def to_pandas(self):
        import pandas as pd
        return pd.DataFrame({name: self._data[name] for name in self.columns})


def read_table(path):
    """Reads a results table written by `fdcrun batch` (or merge)."""
    with open(path, newline="") as f:
        identity = f.readline().rstrip("\n")
        reader = csv.reader(f)
        names = next(reader)
        rows = [row for row in reader]
    return BatchResult(identity, names, rows)


def read_mat(path):
    """Reads a results table that `fdcrun batch -o FILE.mat` wrote (needs
    scipy): the same BatchResult as the CSV table gives."""
    from scipy.io import loadmat
    m = loadmat(path)

    def words(cell):
        return [str(c[0]) if c.size else "" for c in cell.ravel()]

    columns, variables = words(m["columns"]), words(m["variables"])
    r = BatchResult.__new__(BatchResult)
    r.identity = "# " + str(m["study"][0])
    r.columns = columns
    r._data = {}
    for name, var in zip(columns, variables):
        if name in _TEXT_COLUMNS:
            r._data[name] = np.array(words(m[var]), dtype=str)
        elif name == "case":
            r._data[name] = m[var].ravel().astype(np.int64)
        else:
            r._data[name] = m[var].ravel().astype(float)
    return r


def batch(plan, threads=None, shard=None, output=None):
    """Runs a batch plan and returns its BatchResult: ``plan`` is the path
    of a plan file, a Plan (fdc.Plan) or a dict (Plan.from_dict), which is
    written as a plan file in a temporary directory for the run.

    threads: worker threads (default: the cores); shard: (K, N) runs only the
    K-th of N parts, as ``--shard K/N``; output: also keep the table there
    (otherwise it is written to a temporary file and removed); a name
    ending in .mat writes the MAT file `fdcrun batch` writes, read back
    with scipy.
    """
    from . import FdcError
    from .plan import Plan
    if isinstance(plan, dict):
        plan = Plan.from_dict(plan)
    if isinstance(plan, Plan):
        with tempfile.TemporaryDirectory(prefix="fdc-plan-") as d:
            path = os.path.join(d, "plan.xml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(plan.to_xml())
            return batch(path, threads=threads, shard=shard, output=output)
    k, n = (0, 0) if shard is None else (int(shard[0]), int(shard[1]))
    keep = output is not None
    if not keep:
        fd, output = tempfile.mkstemp(prefix="fdc-batch-", suffix=".csv")
        os.close(fd)
    message = ctypes.create_string_buffer(2048)
    try:
        status = _run(str(plan).encode(), str(output).encode(), int(threads or 0), k, n,
                      message, len(message))
        if status not in (0, 4):
            raise FdcError(status, message.value.decode(errors="replace"))
        if str(output).lower().endswith(".mat"):
            return read_mat(output)
        return read_table(output)
    finally:
        if not keep and os.path.exists(output):
            os.remove(output)
