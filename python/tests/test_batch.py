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
