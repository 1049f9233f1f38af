"""MAT files from fdcrun load with scipy.io.loadmat (as in MATLAB and Octave).

A run written both as CSV and as MAT must give the same table: time, every
logged signal's columns, their names as the CSV header has them. A linear
model's MAT file must give the matrices the --txt files hold (both written
with every digit) and its names and modes.

Run: FDCRUN=build/fdcrun python3 -m pytest python/tests (from the source
tree); skipped when scipy is not installed.
"""
import os
import subprocess
import tempfile

import numpy as np
import pytest

scipy_io = pytest.importorskip("scipy.io")

FDCRUN = os.environ.get("FDCRUN", "build/fdcrun")


def fdcrun(*args):
    done = subprocess.run([FDCRUN, *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done


def names(cell):
    return [str(c[0]) for c in cell.ravel()]


def test_run_log_matches_csv():
    with tempfile.TemporaryDirectory() as d:
        csv, mat = os.path.join(d, "run.csv"), os.path.join(d, "run.mat")
        step = ["diagrams/examples/elevator_step.xml", "--stop", "5"]
        fdcrun(*step, "-o", csv)
        fdcrun(*step, "-o", mat)
        header = open(csv).readline().strip().split(",")
        table = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
        m = scipy_io.loadmat(mat)
        assert m["time"].shape == (table.shape[0], 1)
        np.testing.assert_allclose(m["time"][:, 0], table[:, 0], rtol=1e-14, atol=1e-14)
        col = 1
        for var in ["uaero_total_y", "beaver_x", "beaver_yfp", "beaver_yacc"]:
            values, cols = m[var], names(m[var + "_names"])
            assert values.shape == (table.shape[0], len(cols))
            assert cols == header[col:col + len(cols)]
            # The CSV has 15 significant digits, the MAT file every one.
            np.testing.assert_allclose(values, table[:, col:col + len(cols)],
                                       rtol=1e-14, atol=1e-300)
            col += len(cols)
        assert col == len(header)


def test_linear_model_matches_txt():
    with tempfile.TemporaryDirectory() as d:
        mat, prefix = os.path.join(d, "lin.mat"), os.path.join(d, "lin")
        fdcrun("lin", "diagrams/beaver.xml", "--long", "-o", mat)
        fdcrun("lin", "diagrams/beaver.xml", "--long", "--txt", prefix)
        m = scipy_io.loadmat(mat)
        for k in "ABCD":
            txt = np.loadtxt(prefix + "_" + k + ".txt", ndmin=2)
            np.testing.assert_array_equal(m[k], txt)
        assert names(m["state_names"]) == [
            "beaver.x.V", "beaver.x.alpha", "beaver.x.q", "beaver.x.theta"]
        # Four longitudinal states: the short period and the phugoid pairs.
        assert sorted(names(m["mode_names"])) == ["phugoid", "short period"]
        modes = m["modes"]
        assert modes.shape == (2, 6)
        # Each pair's eigenvalues are eigenvalues of A.
        ev = np.linalg.eigvals(m["A"])
        for re, im in modes[:, :2]:
            assert np.min(np.abs(ev - complex(re, im))) < 1e-9 * max(1, abs(complex(re, im)))
