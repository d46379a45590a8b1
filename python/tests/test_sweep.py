"""plate_impact.sweep against the CLI's `plate-impact sweep`: the same driver, so the same bytes."""

import json
import math
import sys
from pathlib import Path

import pytest

import plate_impact

ROOT = Path(__file__).resolve().parents[2]
CI_SMALL = ROOT / "sweeps" / "ci-small.json"

# A rigid 3 x 4 grid across the zero-angle / fully-wetted boundary (12 solves of ~10 ms).
SMALL = {
    "name": "small", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
    "alpha_deg": {"from": 6.0, "to": 10.0, "count": 3},
    "v_m_s": {"from": 2.0, "to": 8.0, "count": 4},
}


@pytest.fixture(scope="module")
def ci_small():
    return plate_impact.sweep(CI_SMALL)


def write(tmp_path, spec, name="spec.json"):
    p = tmp_path / name
    p.write_text(json.dumps(spec) if isinstance(spec, dict) else spec)
    return p


def test_the_json_and_csv_are_the_cli_s_bytes(cli, ci_small):
    # ci-small refines (its file asks for 0.01 m/s): grid, bisection and assembly all compared.
    out = cli.sweep(CI_SMALL)
    assert ci_small.to_json() == (out / "ci-small.json").read_text()
    assert ci_small.to_csv() == (out / "ci-small.csv").read_text()
    doc = json.loads((out / "ci-small.json").read_text())
    # Every number to the last digit: the dicts hold the floats the JSON text reads back to.
    assert ci_small.cells == doc["cells"]
    assert ci_small.boundaries == doc["boundaries"]
    assert ci_small.counts == doc["counts"]
    assert ci_small.axes == doc["axes"] == ["alpha_deg", "v_m_s"]
    assert list(ci_small.x) == doc["alpha_deg"] and list(ci_small.y) == doc["v_m_s"]
    assert ci_small.solves == doc["solves"] and ci_small.spec == doc["spec"]
    assert len(ci_small) == 45 and ci_small.shape == (9, 5)          # (len(y), len(x))


def test_a_dict_a_path_and_a_shipped_name_are_the_same_sweep(tmp_path, ci_small):
    as_dict = json.loads(CI_SMALL.read_text())
    assert plate_impact.sweep(as_dict).to_json() == ci_small.to_json()
    assert plate_impact.sweep(str(CI_SMALL)).to_json() == ci_small.to_json()
    assert plate_impact.sweep("ci-small").to_json() == ci_small.to_json()


def test_out_dir_writes_the_cli_s_files(cli, tmp_path):
    spec = write(tmp_path, SMALL)
    m = plate_impact.sweep(spec, out_dir=tmp_path / "py")
    out = cli.sweep(spec)
    names = sorted(p.name for p in out.iterdir())
    assert names == ["small.csv", "small.json", "small.svg"]
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == names
    for n in names:
        assert (tmp_path / "py" / n).read_bytes() == (out / n).read_bytes(), n
    assert [Path(f).name for f in m.files] == ["small.json", "small.svg", "small.csv"]
    assert plate_impact.sweep(spec).files == []


def test_threads_do_not_change_the_result():
    one = plate_impact.sweep(SMALL, threads=1, refine=True).to_json()
    assert plate_impact.sweep(SMALL, threads=2, refine=True).to_json() == one


def test_refine_bisects_each_change_of_class_as_the_cli(cli, tmp_path):
    plain = plate_impact.sweep(SMALL)
    assert plain.boundaries is None
    m = plate_impact.sweep(SMALL, refine=True)
    assert m.to_json() == (cli.sweep(write(tmp_path, SMALL), "--refine") / "small.json").read_text()
    along_v = zip(*m.classes)                             # classes: rows along y (V)
    changes = sum(a != b for col in along_v for a, b in zip(col, col[1:]))
    # At least one boundary per change of class on the grid: a third class inside a grid
    # interval gives two (the bisection follows both sides; src/sweep/refine.rs).
    assert len(m.boundaries) >= changes > 0
    for b in m.boundaries:
        lo, hi = b["bracket"]
        # The default tolerance along V: 0.005 m/s (SweepPlan::default_refine).
        assert 0 < hi - lo <= 0.005 + 1e-12
        assert lo <= b["v_m_s"] <= hi and b["lower"] != b["upper"]
        # The bracket's ends are in the classes it separates: a run there says so.
        assert plate_impact.run(alpha_deg=b["alpha_deg"], v_m_s=lo, modes=2).termination == b["lower"]
        assert plate_impact.run(alpha_deg=b["alpha_deg"], v_m_s=hi, modes=2).termination == b["upper"]
    assert m.solves["refine"] > 0 and plain.solves["refine"] == 0


def test_a_cell_is_the_run_at_its_point(ci_small):
    c = ci_small.cells[len(ci_small.y) * 2 + 5]            # alpha 8, V 6: x outer, y inner
    assert (c["alpha_deg"], c["v_m_s"]) == (8.0, 6.0)
    r = plate_impact.run(alpha_deg=8.0, v_m_s=6.0, modes=2)
    assert c["termination"] == r.termination
    for k in ("t_end", "peak_force_kn_per_m", "min_pressure_kpa"):
        assert c[k] == getattr(r, k), k                    # the same solve: equal to the bit
    # field(): row j is y[j], column i is x[i] (the orientation of pcolormesh).
    assert ci_small.field("peak_force_kn_per_m")[5, 2] == c["peak_force_kn_per_m"]
    assert ci_small.classes[5][2] == c["termination"]


@pytest.mark.parametrize("change, words", [
    ({"alpha_deg": {"from": 4.0, "to": 30.0, "count": 3}}, ["field `alpha_deg.to` = 30", "(0, 20]"]),
    ({"v_m_s": {"from": 1.0, "to": 9.0, "count": 0}}, ["v_m_s", "count"]),
    ({"modes": 40}, ["modes", "40"]),
    ({"colour": "red"}, ["colour"]),
])
def test_a_bad_spec_raises_the_cli_s_message(cli, tmp_path, change, words):
    spec = {**SMALL, **change}
    with pytest.raises(plate_impact.SpecError) as e:
        plate_impact.sweep(spec)
    assert isinstance(e.value, ValueError) and e.value.file == "sweep spec (dict)"
    for w in words:
        assert w in str(e.value), (w, str(e.value))
    # The file through the CLI and through Python: one message, the file's name in front.
    path = write(tmp_path, spec)
    with pytest.raises(plate_impact.SpecError) as f:
        plate_impact.sweep(path)
    assert cli.sweep_error(path) == f"error: {f.value}"
    # The same words; a dict's message has no "at line 1 column N" of a text nobody wrote.
    assert str(f.value).startswith(f"{path}: {e.value.message}")
    assert " at line " not in str(e.value)


def test_bad_arguments_name_themselves(tmp_path):
    with pytest.raises(plate_impact.SpecError, match="malformed JSON"):
        plate_impact.sweep(write(tmp_path, '{"name": "x",'))
    with pytest.raises(FileNotFoundError, match="no shipped sweep of that name.*ci-small"):
        plate_impact.sweep(tmp_path / "missing.json")
    with pytest.raises(plate_impact.InputError, match=r"threads = 0: must be an integer in \[1, 1024\]"):
        plate_impact.sweep(SMALL, threads=0)
    with pytest.raises(plate_impact.InputError, match="resume = True: needs out_dir"):
        plate_impact.sweep(SMALL, resume=True)
    with pytest.raises(TypeError, match="spec: expected a dict"):
        plate_impact.sweep(42)
    with pytest.raises(plate_impact.InputError, match="field = nope: must be one of t_end"):
        plate_impact.sweep(SMALL).field("nope")
    with pytest.raises(plate_impact.InputError, match="shard = 3/2"):
        plate_impact.sweep_shard(SMALL, "3/2", tmp_path)
    assert not (tmp_path / "small.json").exists()


def test_a_checkpoint_in_out_dir_is_refused_then_resumed(tmp_path):
    # An interrupted sweep's checkpoint (written here by a shard-less run cut short through
    # the CLI's file layout): a second sweep refuses it unless told to resume or start afresh.
    spec = write(tmp_path, SMALL)
    whole = plate_impact.sweep(spec).to_json()
    out = tmp_path / "out"
    plate_impact.sweep(spec, out_dir=out)
    (out / "small.json").unlink()
    ckpt = out / "small.partial.jsonl"
    ckpt.write_text("")
    with pytest.raises(plate_impact.SweepError, match="resume=True"):
        plate_impact.sweep(spec, out_dir=out)
    assert plate_impact.sweep(spec, out_dir=out, fresh=True).to_json() == whole
    assert not ckpt.exists()


def test_shards_merge_into_the_single_sweep(tmp_path, ci_small):
    paths = [plate_impact.sweep_shard(CI_SMALL, f"{k}/3", tmp_path, threads=1) for k in (1, 2, 3)]
    assert [p.name for p in paths] == [f"ci-small.shard-{k}-of-3.json" for k in (1, 2, 3)]
    assert plate_impact.merge(paths).to_json() == ci_small.to_json()
    m = plate_impact.merge(paths[::-1], out_dir=tmp_path / "merged")
    assert (tmp_path / "merged" / "ci-small.json").read_text() == ci_small.to_json() == m.to_json()
    with pytest.raises(plate_impact.SweepError, match=r"missing shard\(s\) 3/3"):
        plate_impact.merge(paths[:2])


def test_to_pandas_has_one_row_per_cell_and_the_json_s_columns(ci_small):
    pd = pytest.importorskip("pandas")
    df = ci_small.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 45
    assert list(df.columns[:3]) == ["alpha_deg", "v_m_s", "termination"]
    assert df["peak_force_kn_per_m"].tolist() == [c["peak_force_kn_per_m"] for c in ci_small.cells]
    assert df["termination"].value_counts().to_dict() == ci_small.counts


def test_a_failed_cell_is_a_row_with_its_reason():
    pd = pytest.importorskip("pandas")
    # A step bound of 100 attempts (the least allowed) stops ten of the twelve runs (101-116
    # attempts; the zero-angle ends at 6 deg, V 2 and 10 deg, V 4 take 90 and 86): those cells
    # fail, with the reason; the sweep goes on and the other two keep their class.
    m = plate_impact.sweep({**SMALL, "numerics": {"max_steps": 100}})
    df = m.to_pandas()
    failed = df[df["termination"] == "failed"]
    assert 0 < len(failed) < len(df) == 12
    assert failed["failure_message"].str.contains("step bound 100").all()
    assert (failed["failure_kind"] == "step_bound").all()
    assert (failed["failure_t"] == failed["t_end"]).all()
    assert (failed["failure_c"] > 0).all()
    assert failed["failure_stage"].isna().all()           # a stage is an evaluation's
    columns = ["failure_kind", "failure_stage", "failure_t", "failure_c", "failure_message"]
    assert df[df["termination"] != "failed"][columns].isna().all().all()
    at = list(df.columns).index("termination") + 1
    assert list(df.columns)[at:at + 5] == columns
    assert m.counts["failed"] == len(failed)
    # The cells hold the same record as a dict, the JSON's.
    cells = [c for c in m.cells if c["termination"] == "failed"]
    for c, (_, row) in zip(cells, failed.iterrows()):
        f = c["failure"]
        assert set(f) == {"kind", "t", "c", "message"}
        assert (f["kind"], f["t"], f["c"], f["message"]) == (
            row["failure_kind"], row["failure_t"], row["failure_c"], row["failure_message"])
        assert f["t"] == c["t_end"]
    assert all("failure" not in c for c in m.cells if c["termination"] != "failed")


def test_to_pandas_without_pandas_says_what_to_install(ci_small, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)      # `import pandas` raises ImportError
    with pytest.raises(ImportError, match="pip install pandas"):
        ci_small.to_pandas()


def test_plot_map_draws_the_classes_and_a_field(ci_small):
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.colors as mc
    import matplotlib.pyplot as plt

    ax = plate_impact.plot_map(ci_small)
    mesh = ax.collections[0]
    drawn = {mc.to_hex(c) for c in mesh.to_rgba(mesh.get_array()).reshape(-1, 4)}
    assert drawn == {plate_impact.CLASS_COLOURS[c] for c in ci_small.counts}
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        c.replace("_", " ") for c in plate_impact.CLASS_COLOURS if c in ci_small.counts]
    assert ax.get_xlabel() == ci_small.axis_titles[0]
    plt.close(ax.figure)
    fig, ax = plt.subplots()
    assert plate_impact.plot_map(ci_small, field="peak_force_kn_per_m", ax=ax) is ax
    assert len(fig.axes) == 2                             # the map and its colour bar
    values = ax.collections[0].get_array()
    assert values.tolist() == ci_small.field("peak_force_kn_per_m").tolist()
    plt.close(fig)
    with pytest.raises(ValueError, match="field = 'nope'"):
        plate_impact.plot_map(ci_small, field="nope")


def test_a_dict_takes_numpy_scalars_and_tuples_and_names_what_json_cannot_hold():
    np = pytest.importorskip("numpy")
    spec = {**SMALL, "u_m_s": np.float64(24.0),
            "alpha_deg": {"from": 6.0, "to": 10.0, "count": np.int64(3)}}
    assert plate_impact.sweep(spec).to_json() == plate_impact.sweep(SMALL).to_json()
    with pytest.raises(plate_impact.SpecError, match=r"field `u_m_s` = NaN: must be a finite number"):
        plate_impact.sweep({**SMALL, "u_m_s": float("nan")})
    with pytest.raises(plate_impact.SpecError, match=r"field `v_m_s.to` = inf: must be a finite"):
        plate_impact.sweep({**SMALL, "v_m_s": {"from": 2.0, "to": float("inf"), "count": 4}})
    with pytest.raises(TypeError, match=r"field `plate` = \{1\}: a set is not a JSON value"):
        plate_impact.sweep({**SMALL, "plate": {1}})
    with pytest.raises(TypeError, match="a key of `alpha_deg` is 1, not a str"):
        plate_impact.sweep({**SMALL, "alpha_deg": {1: 2}})


def test_a_sweep_pickles_and_reads_back_the_cli_s_json(cli, tmp_path):
    import pickle

    m = plate_impact.sweep(SMALL, refine=True)
    back = pickle.loads(pickle.dumps(m))
    assert back.to_json() == m.to_json() and back.cells == m.cells
    out = cli.sweep(write(tmp_path, SMALL))
    text = (out / "small.json").read_text()
    assert plate_impact.Sweep.from_json(text).to_json() == text
    doc = json.loads(text)
    doc["modes"] = 7                                       # not the map its spec defines
    with pytest.raises(plate_impact.SpecError, match="edited.json: .*modes"):
        plate_impact.Sweep.from_json(json.dumps(doc), "edited.json")
    with pytest.raises(plate_impact.SpecError, match="not a sweep result"):
        plate_impact.Sweep.from_json("{}")


def test_the_gil_is_released_while_a_sweep_runs():
    import threading
    import time

    # 100 rigid cells (~0.5 s on two cores): the main thread must run meanwhile.
    spec = {**SMALL, "alpha_deg": {"from": 2.0, "to": 12.0, "count": 10},
            "v_m_s": {"from": 1.0, "to": 9.0, "count": 10}}
    span = {}

    def work():
        span["start"] = time.monotonic()
        span["sweep"] = plate_impact.sweep(spec, threads=1)
        span["end"] = time.monotonic()

    t = threading.Thread(target=work)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.005)
    t.join()
    assert len(span["sweep"]) == 100
    inside = [x for x in ticks if span["start"] + 0.05 < x < span["end"] - 0.05]
    # Held, the GIL would stop this loop for the whole sweep: no tick inside it. Released, the
    # loop ticks every 5 ms; a tenth of that rate allows for a loaded machine.
    assert len(inside) >= 0.1 * (span["end"] - span["start"] - 0.1) / 0.005, (len(inside), span)


def test_plot_map_shows_failed_cells_black_and_a_log_field():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.colors as mc
    import matplotlib.pyplot as plt

    m = plate_impact.sweep({**SMALL, "numerics": {"max_steps": 100}})   # ten cells fail
    ax = plate_impact.plot_map(m)
    mesh = ax.collections[0]
    drawn = [mc.to_hex(c) for c in mesh.to_rgba(mesh.get_array()).reshape(-1, 4)]
    assert plate_impact.CLASS_COLOURS["failed"] == "#000000"
    assert drawn.count("#000000") == m.counts["failed"]
    plt.close(ax.figure)
    ax = plate_impact.plot_map(m, field="t_end", log=True)
    assert isinstance(ax.collections[0].norm, mc.LogNorm)
    # Failed cells have no value: masked (grey), as on the CLI's field maps.
    masked = ax.collections[0].get_array().mask
    failed = [[c == "failed" for c in row] for row in m.classes]
    assert masked.tolist() == failed
    plt.close(ax.figure)


def test_axis_units_are_the_cli_s(ci_small):
    # ci-small maps alpha (deg) against V (m/s): the units the CSV header and the SVG axes print.
    assert ci_small.axis_units == ["deg", "m/s"]
