"""plate_impact.run against the CLI's `run --json` (same numbers to the last digit) and the
consistency of its arrays, pressure and shape with the run JSON."""

import json
import math
import threading

import numpy as np
import pytest

import plate_impact

SERIES = ["t", "t_s", "c", "c_dot", "force_kn_per_m"]


def flags_for(**kw):
    """The CLI flags for plate_impact.run keyword arguments (repr keeps every float digit)."""
    out = []
    for k, v in kw.items():
        if k == "plate":
            if isinstance(v, str):
                out += ["--preset", v]
            else:
                for f, x in v.items():
                    out += ["--" + f.replace("_", "-"), repr(x)]
        elif k == "snapshots":
            out += ["--snapshots", ",".join(repr(t) for t in v)]
        else:
            out += ["--" + k.replace("_", "-"), v if isinstance(v, str) else repr(v)]
    return out


def test_paper_case_json_is_byte_identical_to_the_cli(paper, paper_cli):
    # The defaults of run() are the CLI's, and the report is the one the CLI serialises.
    assert paper.to_json() == paper_cli


def test_every_json_field_is_an_attribute_with_the_same_value(paper, paper_cli):
    j = json.loads(paper_cli)
    fields = [k for k in j if k not in ("series", "snapshots")]
    assert {"termination", "t_end", "peak_force_kn_per_m", "min_pressure_kpa"} <= set(fields)
    for k in fields:
        assert getattr(paper, k) == j[k], k  # exact: the same f64, not a rounded copy
    assert paper.summary == {k: j[k] for k in fields}
    assert list(paper.summary) == fields  # in the JSON's order
    assert paper.termination == "fully_wetted"
    assert set(fields) <= set(dir(paper))
    with pytest.raises(AttributeError):
        paper.no_such_field


def test_series_are_the_json_series_as_numpy_arrays(paper, paper_cli):
    s = json.loads(paper_cli)["series"]
    # Every series of the JSON, in its order, and none shadows a summary field.
    assert paper.series_names == list(s) and set(SERIES) <= set(s)
    assert not set(s) & set(paper.summary)
    for k in SERIES:
        a = getattr(paper, k)
        assert a.dtype == np.float64 and a.ndim == 1
        assert np.array_equal(a, np.array(s[k])), k
    assert paper.a.shape == (len(s["t"]), paper.case["modes"])
    assert np.array_equal(paper.a, np.array(s["a"]))
    # Read-only: the same arrays are handed out on every access.
    assert not paper.t.flags.writeable and not paper.a.flags.writeable
    with pytest.raises(ValueError):
        paper.t[0] = 1.0


CASES = [
    # Rigid plate that leaves the water (region C), a given dt, snapshot times of our own.
    dict(alpha_deg=12.0, v_m_s=1.0, modes=2, dt=5e-4, snapshots=[0.05, 0.1]),
    # Another plate as a dict, other water and gravity, fewer modes, numerics set by hand.
    dict(plate={"length_m": 1.5, "thickness_m": 0.02, "density_kg_m3": 2700.0,
                "rigidity_n_m": 7.5e4},
         modes=4, u_m_s=20.0, alpha_deg=6.0, v_m_s=2.5, water_density_kg_m3=1025.0,
         gravity_m_s2=0.0, t_max=1.0, quadrature=96, sine_terms=40, tolerance=1e-5),
    # Preset with one plate value overridden, as --preset with --thickness-m.
    dict(plate="paper-steel", thickness_m=0.03, alpha_deg=4.0, v_m_s=4.0, modes=3),
    # A plate from a material, D from E, nu and h, with its yield stress (stress_to_yield).
    dict(material="steel", thickness_m=0.02, alpha_deg=8.6, v_m_s=4.0, modes=3),
    # Another material with its own criteria, given by hand.
    dict(material="aluminium", length_m=1.2, thickness_m=0.012, yield_stress_pa=2e8,
         ambient_pressure_kpa=90.0, vapour_pressure_kpa=3.0, modes=2, v_m_s=3.0),
    # The mode count chosen by the run (issue 22), as --modes auto.
    dict(material="steel", thickness_m=0.003, alpha_deg=4.0, v_m_s=2.0, modes="auto"),
]


@pytest.mark.parametrize("kw", CASES, ids=["rigid-exit", "plate-dict", "preset-override",
                                           "material-steel", "material-aluminium-criteria",
                                           "modes-auto"])
def test_other_cases_equal_the_cli(cli, kw):
    text, csv = cli.run(*flags_for(**kw))
    r = plate_impact.run(**kw)
    assert r.to_json() == text
    assert r.to_csv() == csv


def test_modes_auto_says_whether_its_count_is_converged():
    # 3 mm steel at 4 deg, 2 m/s: 12 modes (the cap), the last carrying 4.9 % of the curvature,
    # above the 0.8 % of a converged count (docs/convergence.md, "Mode count"). The paper's
    # plate: 12 modes too, at 0.78 %, converged. Both as the CLI reports them.
    thin = plate_impact.run(material="steel", thickness_m=0.003, alpha_deg=4.0, v_m_s=2.0,
                            modes="auto")
    assert thin.case["modes"] == 12 and thin.modes_auto["modes_converged"] is False
    paper = plate_impact.run(modes="auto")
    assert paper.modes_auto["tried"] == list(range(7, 13))
    assert paper.modes_auto["modes_converged"] is True
    assert paper.modes_auto["last_mode_share"] <= 0.008


def test_a_material_plate_reports_its_stress_to_yield():
    # Steel (yield 355 MPa): the ratio is the largest bending stress over the yield stress.
    r = plate_impact.run(material="steel", thickness_m=0.02, v_m_s=4.0, modes=3)
    assert r.stress_to_yield == pytest.approx(r.max_bending_stress_mpa / 355.0, rel=1e-12)
    # D = E h^3 / (12 (1 - nu^2)) (model.md 1.3), E 210 GPa, nu 0.3.
    assert r.case["plate"]["rigidity_n_m"] == pytest.approx(
        210e9 * 0.02**3 / (12 * (1 - 0.3**2)), rel=1e-12)


def test_dropped_snapshot_times_warn_and_match_the_cli(cli):
    kw = dict(modes=2, snapshots=[0.0, 0.3, 5.0])
    with pytest.warns(UserWarning, match="dropped") as w:
        r = plate_impact.run(**kw)
    assert len(w) == 2  # t = 0 (no wetted part) and t = 5 (after the end)
    assert [s["t"] for s in r.snapshots] == [0.3]
    assert r.to_json() == cli.run(*flags_for(**kw))[0]


def test_pressure_reproduces_the_json_snapshots(paper, paper_cli):
    snaps = json.loads(paper_cli)["snapshots"]
    assert len(snaps) == 2  # default: the time of peak force and the end
    assert [s["t"] for s in snaps] == [paper.t_peak, paper.t[-1]]
    for snap, mine in zip(snaps, paper.snapshots):
        s, p = paper.pressure(snap["t"])
        # The same computation at the same time: equal to the last digit.
        assert np.array_equal(s, snap["s"]) and np.array_equal(p, snap["p_kpa"])
        assert np.array_equal(mine["s"], s) and np.array_equal(mine["p_kpa"], p)
        assert mine["t"] == snap["t"] and mine["c"] == snap["c"]
        assert 0 < s[0] and s[-1] < snap["c"]  # on the wetted part, both ends open
    s, p = paper.pressure(0.3)
    assert s.flags.writeable and p.flags.writeable  # a fresh result is the caller's


def test_pressure_and_shape_reject_times_outside_the_run(paper):
    for t in (-0.1, paper.t[-1] + 1e-3, math.nan):
        for f in (paper.pressure, paper.shape):
            with pytest.raises(plate_impact.InputError) as e:
                f(t)
            assert e.value.field == "t"
            assert "must be in [0, " in str(e.value)
    with pytest.raises(ValueError, match=r"^t = 0: no wetted part \(c = 0\)$"):
        paper.pressure(0.0)


def simpson(y, h):
    return h / 3 * (y[0] + y[-1] + 4 * y[1:-1:2].sum() + 2 * y[2:-1:2].sum())


def test_shape_is_the_modal_sum_of_the_json_amplitudes(paper, paper_cli):
    # zeta = sum_k a_k psi_k with psi_0 = 1, psi_1 = sqrt(3) (2s - 1) orthonormal on (0, 1), so
    # the projections of the shape onto them give back a_0 and a_1 of the JSON's series.
    a = np.array(json.loads(paper_cli)["series"]["a"])
    t = paper.t
    for i in (0, len(t) // 3, len(t) // 2, len(t) - 1):
        s, z = paper.shape(t[i])
        assert s.shape == z.shape == (201,) and s[0] == 0.0 and s[-1] == 1.0
        h = s[1] - s[0]
        # Simpson on 201 points: error ~ h^4 max|psi''''| / 180 ~ 3e-7 |a| for lambda_6 ~ 17.3.
        tol = 1e-6 * np.abs(a[i]).max()
        assert abs(simpson(z, h) - a[i, 0]) < tol
        assert abs(simpson(z * math.sqrt(3) * (2 * s - 1), h) - a[i, 1]) < tol
    # Between two steps the state is interpolated linearly in time, and zeta is linear in a.
    j = len(t) // 2
    tm = 0.5 * (t[j] + t[j + 1])
    w = (tm - t[j]) / (t[j + 1] - t[j])
    z0, z1, zm = paper.shape(t[j])[1], paper.shape(t[j + 1])[1], paper.shape(tm)[1]
    assert np.allclose(zm, z0 + w * (z1 - z0), rtol=0, atol=1e-12)  # round-off


def test_rigid_shape_is_a_straight_line_through_the_amplitudes(cli):
    r = plate_impact.run(modes=2)
    a = np.array(json.loads(cli.run("--modes", "2")[0])["series"]["a"])
    for i in (0, len(r.t) - 1):
        s, z = r.shape(r.t[i])
        expect = a[i, 0] + a[i, 1] * math.sqrt(3) * (2 * s - 1)
        assert np.allclose(z, expect, rtol=0, atol=1e-13)  # round-off of the modal sum


def test_the_gil_is_released_while_solving():
    # A Python thread counts while run() solves: with the GIL held it could not count at all.
    count, stop = [0], threading.Event()

    def spin():
        while not stop.is_set():
            count[0] += 1

    th = threading.Thread(target=spin)
    th.start()
    try:
        before = count[0]
        plate_impact.run(modes=7)
        during = count[0] - before
    finally:
        stop.set()
        th.join()
    assert during > 1000


def test_runs_in_threads_equal_runs_in_turn(paper):
    from concurrent.futures import ThreadPoolExecutor

    kws = [dict(modes=2, v_m_s=v) for v in (2.0, 4.0)] + [{}]
    with ThreadPoolExecutor(2) as ex:
        par = list(ex.map(lambda kw: plate_impact.run(**kw).to_json(), kws))
    assert par == [plate_impact.run(**kw).to_json() for kw in kws[:2]] + [paper.to_json()]


def test_module_surface():
    # Every preset, with its values: the plate of [P] and the two materials.
    assert list(plate_impact.PRESETS) == ["paper-steel", "steel", "aluminium"]
    assert plate_impact.PRESETS["paper-steel"]["rigidity_n_m"] == 2.86e6
    assert plate_impact.PRESETS["aluminium"]["youngs_modulus_pa"] == 70e9
    assert {p["kind"] for p in plate_impact.PRESETS.values()} == {"plate", "material"}
    assert "fully_wetted" in plate_impact.TERMINATIONS and "failed" in plate_impact.TERMINATIONS
    assert issubclass(plate_impact.InputError, ValueError)
    r = repr(plate_impact.run(modes=2))
    assert r.startswith("<plate_impact.Run alpha_deg=8.6 v_m_s=6 modes=2: ")


def test_the_signature_shows_the_real_defaults(paper):
    # The signature is written out by hand (text_signature): passing every default shown must
    # give the run with no arguments at all.
    import inspect

    params = inspect.signature(plate_impact.run).parameters
    assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in params.values())
    assert params["plate"].default == "paper-steel"
    defaults = {k: p.default for k, p in params.items()}
    assert plate_impact.run(**defaults).to_json() == paper.to_json()


def test_the_type_stub_lists_what_the_module_has():
    # plate_impact/_core.pyi is written by hand: it must not name what does not exist.
    import ast
    from pathlib import Path

    import plate_impact._core as core

    tree = ast.parse((Path(plate_impact.__file__).parent / "_core.pyi").read_text())
    top = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    top |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    assert top == {k for k in dir(core) if not k.startswith("_")} | {"__version__"}
    run_stub = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Run")
    r = plate_impact.run(modes=2)
    for n in run_stub.body:
        name = n.target.id if isinstance(n, ast.AnnAssign) else n.name
        if not name.startswith("__"):
            assert hasattr(r, name), name
    import inspect

    stub_run = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "run")
    assert [a.arg for a in stub_run.args.kwonlyargs] == list(
        inspect.signature(plate_impact.run).parameters)


def test_a_failed_run_says_why_as_data(cli):
    # A plate of almost no mass fails at its first evaluation (the CLI's `run --density-kg-m3
    # 1e-300` exits 1): `failure` is the run JSON's record, as a dict, and survives a pickle.
    import pickle

    r = plate_impact.run(density_kg_m3=1e-300)
    assert r.termination == "failed"
    f = r.failure
    assert f["kind"] == "evaluation" and f["stage"] == "start"
    assert f["t"] == r.t_end and 0 < f["c"] < 1e-3
    assert f["message"].startswith("start: mass matrix not positive definite at t = ")
    assert f"({f['message']})" in str(r)
    assert json.loads(r.to_json())["failure"] == f == r.summary["failure"]
    assert pickle.loads(pickle.dumps(r)).failure == f
    # The CLI's run JSON has the same record (its exit status 1 is the failure).
    import subprocess

    j = cli.tmp / "failed.json"
    p = subprocess.run([cli.exe, "run", "--density-kg-m3", "1e-300", "--json", str(j)],
                       capture_output=True, text=True)
    assert p.returncode == 1, p.stderr
    assert json.loads(j.read_text())["failure"] == f
    assert plate_impact.run(modes=2).failure is None
