"""The Python package fdc over the C API.

Expected values: the first-order lag of tests/runtime/diagrams/first_order.xml
in closed form, dx/dt = K x + u, K = -1/tau = -0.5, u = 2, x(0) = 1:
    x(t) = -u/K + (x0 + u/K) exp(K t)                               (1)
FDC 1.4's published Beaver trim (/work/shared/beaver-model.md, "Published
results" 2), and the modes every FDC user knows at that point.
"""
import math
import os

import numpy as np
import pytest

import fdc

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIRST = os.path.join(SOURCE, "tests/runtime/diagrams/first_order.xml")
BEAVER = os.path.join(SOURCE, "diagrams/beaver.xml")


def lag(t, K=-0.5, u=2.0, x0=1.0):  # (1)
    return -u / K + (x0 + u / K) * np.exp(K * np.asarray(t))


def test_names():
    m = fdc.Model(FIRST)
    assert m.states == ["x.y"]
    assert m.signals["rate.y"] == 1
    assert m.params["k.K"] == (1, 1)
    assert m.data == ["plant.K"]
    assert m.inputs == ["u.y"]
    b = fdc.Model(BEAVER)
    assert b.elements("beaver.x")[0] == "beaver.x.V"
    assert b.states[11] == "beaver.x.H"
    assert "uaero.y.de" in b.inputs
    assert b.params["beaver.aero.aeromod.AM"] == (6, 19)  # beaver-model.md
    assert "beaver.GM1" in b.params and "aircraft.GM1" in b.data


def test_run_closed_form():
    m = fdc.Model(FIRST)
    r = m.run()
    assert len(r) == 21  # 0 to 2 s every 0.1 s
    np.testing.assert_allclose(r.t, np.arange(21) * 0.1, atol=1e-12)
    np.testing.assert_allclose(r["x.y"], lag(r.t), rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["rate.y"], -0.5 * lag(r.t) + 2, atol=1e-9)
    r = m.run(stop=6, dt_out=0.5, signals=["x.y"])
    assert r.columns == ["x.y"] and len(r) == 13
    np.testing.assert_allclose(r["x.y"], lag(r.t), atol=1e-9)


def test_pandas():
    pd = pytest.importorskip("pandas")
    r = fdc.Model(FIRST).run()
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == ["x.y", "rate.y"]


def test_advance_set_get():
    m = fdc.Model(FIRST)
    assert m.advance(1.0) == 1.0
    assert m.get("x.y") == pytest.approx(lag(1.0), abs=1e-9)
    x1 = m.get("x.y")
    # tau = 1 from here on, u = 1: (1) over 1 s from x(1).
    m.set("plant.K", -1.0)
    m.set("u.y", 1)
    m.advance(2.0)
    assert m.get("x.y") == pytest.approx(lag(1.0, K=-1.0, u=1.0, x0=x1), abs=1e-9)
    m.reset()
    assert m.time == 0.0 and m.get("x.y") == 1.0
    m.set("k.K[1]", -0.25)
    r = m.run()
    np.testing.assert_allclose(r["x.y"], lag(r.t, K=-0.25, u=1.0), atol=1e-9)


def test_errors():
    m = fdc.Model(FIRST)
    with pytest.raises(fdc.FdcError) as e:
        m.set("k.k", 1)
    assert e.value.status == fdc.ERR_USAGE
    assert "did you mean 'k.K'" in e.value.message
    with pytest.raises(fdc.FdcError) as e:
        m.set("x.x0", [1, 2])  # width 2 into blocks of width 1
    assert e.value.status == fdc.ERR_DIAGRAM
    assert "first_order.xml:" in e.value.message
    with pytest.raises(fdc.FdcError) as e:
        m.get("x.z")
    with pytest.raises(fdc.FdcError) as e:
        fdc.Model(os.path.join(SOURCE, "no_such_diagram.xml"))
    assert e.value.status == fdc.ERR_IO
    with pytest.raises(fdc.FdcError) as e:
        fdc.Model(xml="<diagram name='x'>\n<block type='Nope' name='a'/></diagram>")
    assert e.value.status == fdc.ERR_DIAGRAM
    assert e.value.message.startswith("<string>:2: error:")
    # Nothing changed by the failures: (1) still holds.
    np.testing.assert_allclose(m.run()["x.y"], lag(m.run().t), atol=1e-9)


def test_beaver_trim_published():
    m = fdc.Model(BEAVER)
    m.set("uaero.y.de", 0.0)  # away from the diagram's own trim
    op = m.trim(V=35, H=609.6, free=["de", "da", "dr", "pz"])
    assert op.ok and op.max_residual <= 1e-12
    # FDC 1.4's published values; its simplex's residual shows in the last
    # printed digits (1e-7 rad, 1e-5 inches Hg).
    assert op["beaver.x.alpha"] == pytest.approx(0.218893146, abs=1e-7)
    assert op.theta == pytest.approx(0.218893146, abs=1e-7)
    assert op["beaver.x.beta"] == pytest.approx(-0.0225956102, abs=1e-7)
    assert op["uaero.y.de"] == pytest.approx(-0.108711003, abs=1e-7)
    assert op["uaero.y.da"] == pytest.approx(0.00809466546, abs=1e-7)
    assert op["uaero.y.dr"] == pytest.approx(-0.0645833321, abs=1e-7)
    assert op["uprop.y.pz"] == pytest.approx(21.3996401, abs=1e-5)
    # A minute from the point: speed and height held.
    r = m.run(stop=60, dt_out=1, signals=["beaver.x.V", "beaver.x.H"])
    assert np.max(np.abs(r["beaver.x.V"] - 35)) < 1e-6
    assert np.max(np.abs(r["beaver.x.H"] - 609.6)) < 1e-5


def test_beaver_modes():
    m = fdc.Model(BEAVER)
    op = m.trim(V=35, H=609.6, free="de,da,dr,pz")
    lin = m.lin(op)
    assert lin.A.shape == (12, 12) and lin.B.shape[0] == 12
    assert lin.x_names[0] == "beaver.x.V"
    sp, ph, dr = lin.mode("short period"), lin.mode("phugoid"), lin.mode("Dutch roll")
    # Short period well damped and much faster than the lightly damped
    # phugoid, whose period is near Lanchester's pi sqrt(2) V / g (15.9 s).
    assert 0.4 < sp.zeta < 1.0
    assert 0.0 < ph.zeta < 0.2
    assert sp.wn > 5 * ph.wn
    lanchester = math.pi * math.sqrt(2) * 35 / 9.80665
    assert abs(ph.period - lanchester) < 0.25 * lanchester
    assert dr.zeta > 0 and 1 < dr.period < 10
    # Roll subsidence: a fast stable real root.
    roll = lin.mode("roll")
    assert roll.eigenvalue.imag == 0 and roll.eigenvalue.real < -1
    # The eigenvalues are those of A.
    ev = np.sort_complex(np.linalg.eigvals(lin.A))
    np.testing.assert_allclose(np.sort_complex(lin.eigenvalues), ev, atol=1e-8)
    long = m.lin(op, subset="long", inputs=["de"])
    assert long.x_names == ["beaver.x.V", "beaver.x.alpha", "beaver.x.q",
                            "beaver.x.theta"]
    assert long.u_names == ["uaero.y.de"]
    # dqdot/dde by hand: M = Cm qdyn S cbar, qdot = M / Iy at p = r = 0, so
    # dqdot/dde = Cmde qdyn S cbar / Iy with Cmde = -1.921, S = 23.23 m^2,
    # cbar = 1.5875 m, Iy = 6928.93 kg m^2 (beaver-model.md), qdyn = rho V^2/2
    # at V = 35 m/s and ISA rho(609.6 m) = 1.225 (1 - 0.0065 H / 288.15)^4.2559
    # = 1.15490 kg/m^3: qdyn = 707.38 Pa, dqdot/dde = -7.2324 1/s^2.
    assert long.B[2, 0] == pytest.approx(-7.2324, rel=2e-4)


def test_subsystem_element():
    # The Beaver's mass, GM1(10), from 2288.231 kg (beaver-model.md) to 2500:
    # trimmed for the lighter aircraft, the heavier one sinks.
    m = fdc.Model(BEAVER)
    m.set("beaver.GM1[10]", 2500)
    r = m.run(stop=10, signals=["beaver.x.H"])
    assert r["beaver.x.H"][-1] < 609.6 - 1
    with pytest.raises(fdc.FdcError) as e:
        m.set("beaver.GM1[11]", 1)
    assert "1x10" in e.value.message


def test_oppoint_file(tmp_path):
    m = fdc.Model(FIRST)
    m.set("x.x0", 3)
    m.set("u.y", 0.5)
    path = str(tmp_path / "op.xml")
    m.save_oppoint(path)
    n = fdc.Model(FIRST, init=path)
    assert n.get("x.y") == 3.0 and n.get("u.y") == 0.5
    n2 = fdc.Model(FIRST, sets={"x.x0": 3})
    assert n2.get("x.y") == 3.0


def test_example_script(tmp_path):
    # The example runs as a user would run it (a short flight).
    import subprocess
    import sys
    script = os.path.join(SOURCE, "python/examples/beaver_elevator_step.py")
    env = dict(os.environ, PYTHONPATH=os.path.join(SOURCE, "python"))
    out = subprocess.run([sys.executable, script, BEAVER, "--stop", "3",
                          "-o", str(tmp_path / "step.png")],
                         capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "trimmed: max |residual|" in out.stdout
    assert "short period" in out.stdout and "phugoid" in out.stdout
    assert ("plot written" in out.stdout or
            "matplotlib is not installed" in out.stdout)
