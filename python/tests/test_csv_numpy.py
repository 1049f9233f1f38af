"""An fdcrun CSV read by numpy as README.md and docs/api.md say: with
deletechars='' genfromtxt keeps the column names whole (beaver.x.V, not
beaverxV)."""
import os
import subprocess
import tempfile

import numpy as np

FDCRUN = os.environ.get("FDCRUN", "build/fdcrun")


def test_genfromtxt_keeps_signal_names():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "beaver.csv")
        done = subprocess.run([FDCRUN, "diagrams/beaver.xml", "--stop", "1",
                               "-o", path], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        d = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
        assert "beaver.x.V" in d.dtype.names
        assert "beaver.x.H" in d.dtype.names
        # diagrams/beaver.xml starts at its trim: V = 35 m/s, H = 609.6 m.
        assert d["beaver.x.V"][0] == 35.0
        assert d["beaver.x.H"][0] == 609.6
        assert d["time"][-1] == 1.0
        # Without it numpy drops the dots: the pitfall the docs warn of.
        plain = np.genfromtxt(path, delimiter=",", names=True)
        assert "beaverxV" in plain.dtype.names
