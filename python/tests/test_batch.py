"""fdc.batch: a plan's results table as numpy arrays."""
import math
import os

import numpy as np
import pytest

import fdc


def test_level_trims_grid():
    r = fdc.batch("diagrams/studies/level_trims.xml", threads=2)
    assert len(r) == 20
    assert r.columns[:3] == ["case", "V", "H"]
    assert not r.failed.any()
    assert list(r["case"]) == list(range(20))
    # FDC 1.4's published trim at 35 m/s, 2000 ft (beaver-model.md):
    # de = -0.108711003, pz = 21.3996401, alpha = 0.218893146.
    k = np.flatnonzero((r["V"] == 35) & (r["H"] == 609.6))
    assert len(k) == 1
    assert abs(r["de"][k[0]] - -0.108711003) < 1e-7
    assert abs(r["pz"][k[0]] - 21.3996401) < 1e-5
    assert abs(r["alpha"][k[0]] - 0.218893146) < 1e-7


def test_same_table_as_fdcrun_and_shards(tmp_path):
    out = tmp_path / "all.csv"
    whole = fdc.batch("diagrams/studies/level_trims.xml", threads=1, output=out)
    part = fdc.batch("diagrams/studies/level_trims.xml", shard=(2, 4))
    assert list(part["case"]) == list(range(5, 10))
    assert np.array_equal(part["de"], whole["de"][5:10])
    assert whole.identity.startswith("# fdc batch plan=")
    assert "shard=2/4" in part.identity
    assert os.path.exists(out)


def test_failing_case_is_a_row(tmp_path):
    plan = tmp_path / "fail.xml"
    source = os.getcwd()
    plan.write_text(
        f"<batch diagram='{source}/diagrams/beaver.xml'><grid>"
        "<values target='trim.V' list='35 8'/></grid>"
        "<trim free='de,da,dr,pz' fly='false'/>"
        "<metric name='de' of='trim' var='de'/></batch>")
    r = fdc.batch(plan)
    assert list(r.status) == ["ok", "no-trim"]
    assert list(r.failed) == [False, True]
    assert math.isnan(r["de"][1])
    assert r["message"][1] != ""


def test_bad_plan_raises_located(tmp_path):
    plan = tmp_path / "bad.xml"
    source = os.getcwd()
    plan.write_text(
        f"<batch diagram='{source}/diagrams/beaver.xml'>\n"
        "<grid><values target='beaver.nosuch' list='1'/></grid></batch>")
    with pytest.raises(fdc.FdcError) as e:
        fdc.batch(plan)
    assert e.value.status == fdc.ERR_DIAGRAM
    assert "bad.xml:2: error: 'beaver.nosuch'" in e.value.message


def same_table(a, b):
    """Every column of a and b equal, NaN where the other has NaN."""
    assert a.columns == b.columns
    for name in a.columns:
        x, y = a[name], b[name]
        if x.dtype.kind == "f":
            assert np.array_equal(np.isnan(x), np.isnan(y)), name
            assert np.array_equal(x[~np.isnan(x)], y[~np.isnan(y)]), name
        else:
            assert list(x) == list(y), name


def test_plan_built_in_python_is_the_plan_file():
    # diagrams/studies/level_trims.xml, said in Python
    p = fdc.Plan("diagrams/beaver.xml", name="Beaver level trims")
    p.range("V", "trim.V", 35, 55, 5)
    p.values("H", "trim.H", [0, 609.6, 1500, 3000])
    p.trim(kind="level", free="de,da,dr,pz", fly=False)
    for name in ("alpha", "de", "pz", "residual"):
        p.metric(name, "trim", var=name)
    same_table(fdc.batch(p), fdc.batch("diagrams/studies/level_trims.xml"))


MC_XML = """<batch diagram='{src}/diagrams/examples/elevator_step.xml' seed='20261216'
       stop='2' dt-out='0.05'>
  <grid><values name='de' target='de_step.final[1]' list='-0.03 -0.01'/></grid>
  <random draws='3'>
    <normal name='mass' target='aircraft.GM1[10]' mean='2288.231' sd='100' lo='1900'
            hi='2650'/>
    <uniform name='V0' target='trim.V' lo='33' hi='40'/>
    <lognormal name='k' target='aircraft.AM[5,1]+=0.01' mu='0' sigma='0.5' hi='3'/>
  </random>
  <trim kind='level' H='609.6' free='uaero.y[1] uaero.y[2] uaero.y[3] uprop.y[2]'/>
  <metric name='de_trim' of='trim' var='uaero.y[1]'/>
  <metric name='q_max' of='max' signal='beaver.x.q'/>
  <metric name='q_rms' of='rms' signal='beaver.x.q'/>
  <metric name='V_min' of='min' signal='beaver.x.V'/>
  <metric name='H_final' of='final' signal='beaver.x.H'/>
</batch>
"""


def test_plan_from_dict_with_draws_and_trim(tmp_path):
    xml = tmp_path / "mc.xml"
    xml.write_text(MC_XML.format(src=os.getcwd()))
    d = {
        "diagram": "diagrams/examples/elevator_step.xml", "seed": 20261216,
        "stop": 2, "dt_out": 0.05,
        "grid": [{"name": "de", "target": "de_step.final[1]", "values": [-0.03, -0.01]}],
        "random": {"draws": 3, "vars": [
            {"dist": "normal", "name": "mass", "target": "aircraft.GM1[10]",
             "mean": 2288.231, "sd": 100, "lo": 1900, "hi": 2650},
            {"dist": "uniform", "name": "V0", "target": "trim.V", "lo": 33, "hi": 40},
            {"dist": "lognormal", "name": "k", "target": "aircraft.AM[5,1]+=0.01",
             "mu": 0, "sigma": 0.5, "hi": 3}]},
        "trim": {"kind": "level", "H": 609.6,
                 "free": "uaero.y[1] uaero.y[2] uaero.y[3] uprop.y[2]"},
        "metrics": [{"name": "de_trim", "of": "trim", "var": "uaero.y[1]"},
                    {"name": "q_max", "of": "max", "signal": "beaver.x.q"},
                    {"name": "q_rms", "of": "rms", "signal": "beaver.x.q"},
                    {"name": "V_min", "of": "min", "signal": "beaver.x.V"},
                    {"name": "H_final", "of": "final", "signal": "beaver.x.H"}],
    }
    from_file = fdc.batch(xml, threads=2)
    assert len(from_file) == 6 and not from_file.failed.any()
    same_table(fdc.batch(d, threads=1), from_file)
    # the draws differ between cases, and the grid's de from the first three
    assert len(set(from_file["mass"])) == 6
    assert list(from_file["de"]) == [-0.03] * 3 + [-0.01] * 3


def test_plan_refuses_unknown_keys():
    with pytest.raises(ValueError):
        fdc.Plan.from_dict({"diagram": "diagrams/beaver.xml", "grids": []})
    with pytest.raises(ValueError):
        fdc.Plan("diagrams/beaver.xml").trim(velocity=35)


def test_mat_table_reads_back_as_the_csv(tmp_path):
    pytest.importorskip("scipy")
    xml = tmp_path / "mc.xml"
    xml.write_text(MC_XML.format(src=os.getcwd()))
    csv_table = fdc.batch(xml, output=tmp_path / "t.csv")
    mat_table = fdc.batch(xml, output=tmp_path / "t.mat")
    assert mat_table.identity == csv_table.identity
    assert mat_table.columns == csv_table.columns
    for name in csv_table.columns:
        x, y = csv_table[name], mat_table[name]
        if name in ("case",) or x.dtype.kind != "f":
            assert list(x) == list(y), name
        elif name in ("de", "mass", "V0", "k"):
            assert np.array_equal(x, y), name  # drawn values: exact in both
        else:
            # a metric: the CSV's 15 digits of the MAT file's double
            assert [f"{v:.15g}" for v in y] == [f"{v:.15g}" for v in x], name
