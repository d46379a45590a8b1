"""plate_impact.compare: the CLI's `compare` from Python (issue 23)."""

import subprocess

import pytest

import plate_impact

# Rigid and elastic on one 3 x 4 grid across the zero-angle / fully-wetted boundary.
SMALL = {
    "name": "small", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
    "alpha_deg": {"from": 6.0, "to": 10.0, "count": 3},
    "v_m_s": {"from": 2.0, "to": 8.0, "count": 4},
}


def test_compare_gives_the_cli_s_status_summary_and_figure(cli, tmp_path):
    rigid = plate_impact.sweep(SMALL, out_dir=tmp_path / "r")
    elastic = plate_impact.sweep({**SMALL, "name": "small-el", "modes": 7}, out_dir=tmp_path / "e")
    same = plate_impact.compare(rigid, rigid)
    assert same.equal and same.status == 0 and same.differences == [] and same.pairs == {}
    c = plate_impact.compare(elastic, rigid)
    assert c.labels == ("elastic, 7 modes", "rigid")
    assert c.cells == 12
    assert sum(c.pairs.values()) == len(c.differences)
    for d in c.differences:
        assert set(d) == {"alpha_deg", "v_m_s", "a", "b"} and d["a"] != d["b"]
    out = subprocess.run(
        [cli.exe, "compare", str(tmp_path / "e" / "small-el.json"), str(tmp_path / "r" / "small.json")],
        capture_output=True, text=True,
    )
    assert out.returncode == c.status
    assert out.stdout.splitlines() == c.summary
    svg = c.to_svg(labels=True)
    assert svg.startswith("<svg") and "rigid: class boundary" in svg
    assert "paint-order" not in svg


def test_maps_of_other_grids_are_not_comparable():
    a = plate_impact.sweep(SMALL)
    b = plate_impact.sweep({**SMALL, "v_m_s": {"from": 2.0, "to": 8.0, "count": 3}})
    with pytest.raises(ValueError, match="not comparable: axis v_m_s: A has 4 values, B 3"):
        plate_impact.compare(a, b)
