"""Issue 25: Python refuses what the CLI refuses, each type or range error naming its field."""

import json
import os
import time
from pathlib import Path

import pytest

import plate_impact

ROOT = Path(__file__).resolve().parents[2]


def test_dt_with_tolerance_is_refused_as_by_the_cli():
    # The tolerance changed the fixed-step result (422.13 against 430.03 kN/m).
    with pytest.raises(plate_impact.InputError) as e:
        plate_impact.run(modes=2, dt=1e-4, tolerance=1e-6)
    assert e.value.field == "dt" and "not both" in str(e.value)
    assert plate_impact.run(modes=2, dt=1e-3).summary["termination"]


def test_dt_with_tolerance_in_a_sweep_dict_is_refused():
    spec = json.loads((ROOT / "sweeps/ci-small.json").read_text())
    spec["numerics"] = {"dt": 1e-3, "tolerance": 1e-6}
    with pytest.raises(plate_impact.SpecError) as e:
        plate_impact.sweep(spec)
    assert "numerics.dt" in str(e.value) and "not both" in str(e.value)


@pytest.mark.parametrize(
    "kw, field",
    [
        ({"alpha_deg": "8.6"}, "alpha_deg"),
        ({"alpha_deg": True}, "alpha_deg"),
        ({"modes": 2.0}, "modes"),
        ({"modes": True}, "modes"),
        ({"snapshots": "0.1,0.2"}, "snapshots"),
        ({"modes": 10**30}, "modes"),
    ],
)
def test_a_wrong_type_is_a_type_error_naming_the_field(kw, field):
    with pytest.raises(TypeError) as e:
        plate_impact.run(**kw)
    assert field in str(e.value), str(e.value)
    assert "Can't extract" not in str(e.value)


def test_a_number_beyond_a_float_is_refused_by_name_and_range():
    with pytest.raises(plate_impact.InputError) as e:
        plate_impact.run(alpha_deg=10**400)
    assert e.value.field == "alpha_deg" and "must be" in str(e.value)


def test_threads_beyond_64_bits_is_named():
    with pytest.raises(TypeError) as e:
        plate_impact.sweep("ci-small", threads=10**30)
    assert "threads" in str(e.value)


def test_a_huge_int_in_a_spec_dict_is_named_by_its_size():
    spec = json.loads((ROOT / "sweeps/ci-small.json").read_text())
    spec["u_m_s"] = 10**400
    with pytest.raises(plate_impact.SpecError) as e:
        plate_impact.sweep(spec)
    msg = str(e.value)
    assert "u_m_s" in msg and "401 digits" in msg and len(msg) < 300, msg


def test_a_fifo_lock_in_out_dir_is_refused_at_once(tmp_path):
    os.mkfifo(tmp_path / "ci-small.lock")
    start = time.monotonic()
    with pytest.raises(Exception) as e:
        plate_impact.sweep("ci-small", out_dir=tmp_path)
    # 10 s: far above a refusal (milliseconds), far below the former hang.
    assert time.monotonic() - start < 10
    assert "is a FIFO, not a regular file" in str(e.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ci-small.lock"]


@pytest.fixture(scope="module")
def rigid_map():
    return plate_impact.sweep("ci-small")


@pytest.mark.parametrize(
    "field, log, name",
    [
        ("min_pressure_kpa", True, "field"),  # the CLI: no log scale for gauge pressures
        (None, True, "log"),  # the class map takes no log scale
        ("max_bending_stress_mpa", True, "field"),  # a rigid plate does not bend
        ("nonsense", False, "field"),
    ],
)
def test_plot_map_refuses_what_plot_refuses(rigid_map, field, log, name):
    pytest.importorskip("matplotlib")
    from plate_impact._validate import check_map

    with pytest.raises(plate_impact.InputError) as e:
        check_map(rigid_map, field, log)
    assert e.value.field == name, str(e.value)


def test_plot_map_draws_the_class_map_for_termination(rigid_map):
    from plate_impact._validate import check_map

    assert check_map(rigid_map, "termination", False) is None
    assert check_map(rigid_map, "peak_force_kn_per_m", True) == "peak_force_kn_per_m"
