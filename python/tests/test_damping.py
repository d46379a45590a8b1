"""plate_impact.run(damping_ratio=) against the CLI's `run --damping-ratio` (issue 26,
model-bv-retreat.md R6): the same JSON and CSV byte for byte, 0 the undamped run, the range
refused by name, and damping_ratio as a sweep spec's axis."""

import json
import pickle

import pytest

import plate_impact


@pytest.mark.parametrize("sep", ["trailing_edge", "brillouin_villat"])
def test_a_damped_run_is_byte_identical_to_the_cli(cli, sep):
    text, csv = cli.run("--damping-ratio", "0.02", "--separation", sep)
    r = plate_impact.run(damping_ratio=0.02, separation=sep)
    assert r.to_json() == text
    assert r.to_csv() == csv
    j = json.loads(text)
    assert j["case"]["damping_ratio"] == 0.02
    assert j["energy"]["dissipated"] > 0
    # The Run pickles with its damping (solved again from its keywords).
    assert pickle.loads(pickle.dumps(r)).to_json() == text


def test_zero_damping_is_the_undamped_run(paper, paper_cli):
    r = plate_impact.run(damping_ratio=0.0)
    assert r.to_json() == paper_cli
    assert "damping_ratio" not in paper_cli and "dissipated" not in paper_cli


@pytest.mark.parametrize("z", [0.25, -0.01, float("nan")])
def test_a_damping_ratio_out_of_range_is_an_input_error(z):
    with pytest.raises(plate_impact.InputError, match=r"must be in \[0, 0\.2\]") as e:
        plate_impact.run(damping_ratio=z)
    assert e.value.field == "damping_ratio"


def test_a_damping_ratio_must_be_a_number():
    with pytest.raises(TypeError, match="damping_ratio"):
        plate_impact.run(damping_ratio="0.02")


def test_damping_ratio_is_a_sweep_axis(tmp_path):
    # R6: the paper plate with the variant reverses at 0.1775 undamped, 0.3465 at 2 %.
    spec = {
        "name": "z",
        "plate": "paper-steel",
        "u_m_s": 24.0,
        "modes": 7,
        "separation": "brillouin_villat",
        "v_m_s": 6.0,
        "axes": [
            {"name": "alpha_deg", "from": 8.6, "to": 8.6, "count": 1},
            {"name": "damping_ratio", "from": 0.0, "to": 0.02, "count": 2},
        ],
    }
    s = plate_impact.sweep(spec, out_dir=tmp_path, threads=1)
    ends = [c["t_end"] for c in json.loads(s.to_json())["cells"]]
    assert len(ends) == 2
    assert abs(ends[0] - 0.1775) <= 1e-3 and abs(ends[1] - 0.3465) <= 1e-3
    # Both on an axis and fixed: refused, naming the field.
    with pytest.raises(plate_impact.SpecError, match="damping_ratio"):
        plate_impact.sweep({**spec, "damping_ratio": 0.01}, out_dir=tmp_path)
