"""plate_impact.run(separation="brillouin_villat") against the CLI's `run --separation
brillouin-villat` (issue 13): the same JSON and CSV byte for byte, pressure on the wetted patch."""

import json

import numpy as np
import pytest

import plate_impact

BV = ["--separation", "brillouin-villat"]


@pytest.mark.parametrize("modes", [2, 7], ids=["rigid", "elastic"])
def test_brillouin_villat_run_is_byte_identical_to_the_cli(cli, modes):
    text, csv = cli.run("--modes", str(modes), *BV)
    r = plate_impact.run(modes=modes, separation="brillouin_villat")
    assert r.to_json() == text
    assert r.to_csv() == csv
    j = json.loads(text)
    assert j["case"]["separation"] == "brillouin_villat"
    # The snapshots lie on the wetted patch: s from just above d to just below c.
    for s in j["snapshots"]:
        assert s["d"] <= s["s"][0] < s["s"][-1] < s["c"]


def test_trailing_edge_by_name_is_the_default(paper, paper_cli):
    assert plate_impact.run(separation="trailing_edge").to_json() == paper_cli
    assert "d" not in json.loads(paper_cli)["snapshots"][0]


def test_pressure_at_a_time_is_on_the_patch():
    r = plate_impact.run(modes=2, separation="brillouin_villat")
    s, p = r.pressure(0.3)
    j = json.loads(r.to_json())
    d = np.interp(0.3, j["series"]["t"], j["series"]["d"])
    # d interpolated in the recorded series as the snapshot's state is (linear in time).
    assert s[0] > d - 1e-12 and s[0] - d < 1e-4
    # BV12: no suction on the patch (the issue's -1e-6 of the pressure scale, here in kPa).
    assert p.min() >= -1e-6 * j["scales"]["pressure_pa"] / 1e3


def test_an_unknown_separation_model_is_an_input_error():
    with pytest.raises(plate_impact.InputError, match="separation") as e:
        plate_impact.run(separation="kutta")
    assert e.value.field == "separation"
    # The variant's tolerance bound (1e-4) holds here as on the CLI.
    with pytest.raises(plate_impact.InputError, match="tolerance"):
        plate_impact.run(modes=2, separation="brillouin_villat", tolerance=1e-3)
