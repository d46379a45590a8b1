"""What a notebook and a process pool need: pickling of Run and Sweep, DataFrames with the CSV's
columns, an xarray Dataset on the grid, the map's orientation, plot_map's contours, hatching and
boundaries, both spellings of each model, run's warnings, and the package's metadata."""

import pickle
import re
import warnings
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import plate_impact

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def elastic():
    return plate_impact.run(alpha_deg=8.6, v_m_s=6.0, modes=7, snapshots=[0.3, 0.45])


@pytest.fixture(scope="module")
def small():
    # A 4 x 5 rigid map with cavitation and three classes, refined (the shipped ci-small grid
    # is 5 x 9; this one is smaller and still has boundaries).
    return plate_impact.sweep({
        "name": "nb", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
        "alpha_deg": {"from": 6.0, "to": 12.0, "count": 4},
        "v_m_s": {"from": 1.0, "to": 9.0, "count": 5},
    }, refine=True)


def test_a_run_pickles_to_an_equal_run_whose_state_is_solved_again(elastic):
    back = pickle.loads(pickle.dumps(elastic))
    assert back.to_json() == elastic.to_json() and back.to_csv() == elastic.to_csv()
    assert str(back) == str(elastic) and repr(back) == repr(elastic)
    assert back.summary == elastic.summary
    for name in elastic.series_names:
        assert np.array_equal(getattr(back, name), getattr(elastic, name)), name
    assert [s["t"] for s in back.snapshots] == [s["t"] for s in elastic.snapshots]
    # pressure() and shape() need the recorded state: the unpickled run solves the case
    # again from the keywords it was called with, deterministically, so to the last bit.
    for t in (0.2, 0.45):
        for f in ("pressure", "shape"):
            a, b = getattr(elastic, f)(t), getattr(back, f)(t)
            assert all(np.array_equal(x, y) for x, y in zip(a, b)), (f, t)


def test_a_sweep_pickles_to_an_equal_sweep(small):
    back = pickle.loads(pickle.dumps(small))
    assert back.to_json() == small.to_json()
    assert np.array_equal(back.field("t_end"), small.field("t_end"))


def test_process_pool_submit_of_run_over_a_parameter_list():
    # The README's recipe: the natural pattern of a parameter study.
    speeds = [2.0, 4.0, 6.0]
    with ProcessPoolExecutor(2) as pool:
        futures = [pool.submit(plate_impact.run, alpha_deg=8.6, v_m_s=v, modes=2) for v in speeds]
        runs = [f.result() for f in futures]
    for v, r in zip(speeds, runs):
        assert r.to_json() == plate_impact.run(alpha_deg=8.6, v_m_s=v, modes=2).to_json()


def test_run_to_pandas_is_the_csv_one_row_per_time(elastic):
    pd = pytest.importorskip("pandas")
    df = elastic.to_pandas()
    header = elastic.to_csv().splitlines()[0].split(",")
    assert list(df.columns) == header
    assert len(df) == len(elastic.t)
    # The run CSV prints 11 significant digits (1.0000000000e0): read back within half a unit
    # of the 11th, 5e-11 relative, and pandas' parser adds an ulp at most.
    for col, arr in [("t", elastic.t), ("force_kn_per_m", elastic.force_kn_per_m),
                     ("a0", elastic.a[:, 0])]:
        assert np.allclose(df[col].to_numpy(), arr, rtol=6e-11, atol=0), col


def test_sweep_to_pandas_has_the_csv_s_columns_failure_included(small):
    pd = pytest.importorskip("pandas")
    df = small.to_pandas()
    header = small.to_csv().splitlines()[0].split(",")
    assert list(df.columns) == header and "failure_kind" in header
    assert len(df) == len(small)
    assert df["failure_message"].isna().all()             # no failed cell in this map
    assert df["termination"].value_counts().to_dict() == small.counts


def test_to_xarray_names_dims_and_coordinates_after_the_axes_with_units():
    xr = pytest.importorskip("xarray")
    m = plate_impact.sweep("ci-small")
    ds = m.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["t_end"].dims == ("v_m_s", "alpha_deg")
    assert ds["alpha_deg"].attrs["units"] == "deg" and ds["v_m_s"].attrs["units"] == "m/s"
    assert ds["peak_force_kn_per_m"].attrs["units"] == "kN/m"
    assert list(ds["alpha_deg"].values) == list(m.x)
    # Label-based selection gives the cell at that point.
    c = next(c for c in m.cells if (c["alpha_deg"], c["v_m_s"]) == (8.0, 6.0))
    assert ds["t_end"].sel(alpha_deg=8.0, v_m_s=6.0).item() == c["t_end"]
    assert ds["termination"].sel(alpha_deg=8.0, v_m_s=6.0).item() == c["termination"]
    assert set(plate_impact.FIELDS) <= set(ds.data_vars)


def test_field_is_in_the_orientation_pcolormesh_expects(small):
    f = small.field("t_end")
    assert f.shape == small.shape == (len(small.y), len(small.x))
    ny = len(small.y)
    for k, c in enumerate(small.cells):                   # cells: x outer, y inner
        i, j = divmod(k, ny)
        assert f[j, i] == c["t_end"]
        assert small.classes[j][i] == c["termination"]


def test_plot_map_draws_contours_hatching_and_class_boundaries():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PatchCollection, QuadMesh

    m = plate_impact.sweep("ci-small")
    ax = plate_impact.plot_map(m, field="min_pressure_kpa", contours=[-50.0])
    mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
    # shading="nearest": one quad per grid point, centred on it, values as field() gives them.
    assert mesh.get_array().shape == m.shape
    coords = mesh.get_coordinates()
    assert np.allclose(coords[0, :-1, 0] + np.diff(coords[0, :, 0]) / 2, m.x)
    # The contour at -50 kPa: a labelled line.
    assert ax.texts and all(t.get_text() == "-50" for t in ax.texts)
    lines = [c for c in ax.collections if isinstance(c, LineCollection)]
    boundary = next(c for c in lines if c.get_label() == "class boundary")
    # One segment per pair of neighbouring cells of different classes.
    cls = m.classes
    pairs = sum(a != b for row in cls for a, b in zip(row, row[1:]))
    pairs += sum(a != b for col in zip(*cls) for a, b in zip(col, col[1:]))
    assert len(boundary.get_segments()) == pairs > 0
    hatched = next(c for c in ax.collections if isinstance(c, PatchCollection))
    cavitating = sum(c["cavitation"] is True for c in m.cells)
    assert hatched.get_hatch() == "///" and len(hatched.get_paths()) == cavitating > 0
    plt.close(ax.figure)
    with pytest.raises(ValueError, match="contours: needs a field"):
        plate_impact.plot_map(m, contours=[1.0])


def test_both_spellings_of_each_model():
    a = plate_impact.run(modes=2, separation="brillouin-villat")
    b = plate_impact.run(modes=2, separation="brillouin_villat")
    assert a.to_json() == b.to_json() and a.case["separation"] == "brillouin_villat"
    assert plate_impact.run(modes=2, separation="trailing-edge").to_json() == \
        plate_impact.run(modes=2).to_json()
    with pytest.raises(plate_impact.InputError, match="brillouin-villat"):
        plate_impact.run(modes=2, separation="bv")


def test_run_warns_of_loose_numerics_as_sweep_does():
    with pytest.warns(UserWarning, match="looser than the default"):
        plate_impact.run(modes=2, tolerance=1e-4)
    with pytest.warns(UserWarning, match="fixed dt"):
        plate_impact.run(modes=2, dt=1e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                    # the default settings: no warning
        plate_impact.run(modes=2)


def test_versions_agree_and_the_project_says_where_it_lives():
    tomllib = pytest.importorskip("tomllib")              # Python 3.11+
    py = tomllib.loads((ROOT / "python" / "pyproject.toml").read_text())
    crate = tomllib.loads((ROOT / "Cargo.toml").read_text())
    binding = tomllib.loads((ROOT / "python" / "Cargo.toml").read_text())
    v = crate["package"]["version"]
    assert py["project"]["version"] == binding["package"]["version"] == v
    assert plate_impact.__version__ == v
    cff = (ROOT / "CITATION.cff").read_text()
    assert re.search(rf"^version: {re.escape(v)}$", cff, re.M)
    assert py["project"]["authors"] and {"Repository", "Documentation"} <= set(py["project"]["urls"])
    floor = re.match(r"numpy>=([\d.]+)", py["project"]["dependencies"][0]).group(1)
    # .ci/run installs exactly this NumPy in a venv of its own and runs the tests there.
    assert floor in (ROOT / ".ci" / "run").read_text()
