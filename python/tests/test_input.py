"""Bad input raises plate_impact.InputError (a ValueError) naming the field, the value and the
allowed range, with the CLI's message less its `--` flag."""

import math
import re

import pytest

import plate_impact

# (keyword arguments, the same input as CLI flags, field named)
BAD = [
    (dict(alpha_deg=25.0), ["--alpha-deg", "25"], "alpha_deg"),
    (dict(alpha_deg=0.0), ["--alpha-deg", "0"], "alpha_deg"),
    (dict(v_m_s=-1.0), ["--v-m-s", "-1"], "v_m_s"),
    (dict(u_m_s=2000.0), ["--u-m-s", "2000"], "u_m_s"),
    (dict(modes=1), ["--modes", "1"], "modes"),
    (dict(modes=17), ["--modes", "17"], "modes"),
    (dict(material="steel", thickness_m=1e-9), ["--material", "steel", "--thickness-m", "1e-9"],
     "thickness_m"),
    (dict(modes=-1), ["--modes", "-1"], "modes"),
    (dict(length_m=math.nan), ["--length-m", "nan"], "length_m"),
    (dict(thickness_m=1.0), ["--thickness-m", "1"], "thickness_m"),
    (dict(density_kg_m3=0.0), ["--density-kg-m3", "0"], "density_kg_m3"),
    (dict(rigidity_n_m=math.inf), ["--rigidity-n-m", "inf"], "rigidity_n_m"),
    (dict(water_density_kg_m3=0.0), ["--water-density-kg-m3", "0"], "water_density_kg_m3"),
    (dict(gravity_m_s2=-9.81), ["--gravity-m-s2", "-9.81"], "gravity_m_s2"),
    (dict(dt=0.02), ["--dt", "0.02"], "dt"),
    (dict(dt=1e-8), ["--dt", "1e-8"], "dt"),
    (dict(tolerance=0.0), ["--tolerance", "0"], "tolerance"),
    (dict(tolerance=0.01), ["--tolerance", "0.01"], "tolerance"),
    (dict(tolerance=math.nan), ["--tolerance", "nan"], "tolerance"),
    (dict(t_max=0.0), ["--t-max", "0"], "t_max"),
    (dict(quadrature=8), ["--quadrature", "8"], "quadrature"),
    (dict(sine_terms=4), ["--sine-terms", "4"], "sine_terms"),
    # A plate from a material (issue 10's flags of run).
    (dict(material="titanium"), ["--material", "titanium"], "material"),
    (dict(youngs_modulus_pa=2e11), ["--youngs-modulus-pa", "2e11"], "poisson_ratio"),
    (dict(material="steel", rigidity_n_m=5.0), ["--material", "steel", "--rigidity-n-m", "5"],
     "rigidity_n_m"),
    (dict(material="steel", poisson_ratio=0.6), ["--material", "steel", "--poisson-ratio", "0.6"],
     "poisson_ratio"),
    (dict(yield_stress_pa=1.0), ["--yield-stress-pa", "1"], "yield_stress_pa"),
]


@pytest.mark.parametrize("kw,flags,field", BAD, ids=[b[2] + "=" + b[1][1] for b in BAD])
def test_bad_input_raises_with_the_clis_message(cli, kw, flags, field):
    with pytest.raises(plate_impact.InputError) as e:
        plate_impact.run(**kw)
    err = e.value
    assert isinstance(err, ValueError)
    assert err.field == field
    msg = str(err)
    assert msg == f"{err.field} = {err.value}: {err.allowed}"
    assert "must be" in err.allowed
    # The CLI says "error: --flag-name = value: allowed".
    expect = cli.error(*flags)
    flag = "--" + field.replace("_", "-")
    assert expect == f"error: {flag} = {err.value}: {err.allowed}"


def test_the_plate_is_a_preset_or_a_dict_of_four_fields():
    steel = dict(length_m=2.4, thickness_m=0.054, density_kg_m3=7850.0, rigidity_n_m=2.86e6)
    assert plate_impact.run(plate=steel, modes=2).to_json() == plate_impact.run(modes=2).to_json()
    with pytest.raises(plate_impact.InputError, match=r"^plate = nope: must be one of paper-steel"):
        plate_impact.run(plate="nope")
    with pytest.raises(ValueError, match="missing field `rigidity_n_m`"):
        plate_impact.run(plate={k: v for k, v in steel.items() if k != "rigidity_n_m"})
    with pytest.raises(ValueError, match="unknown field `e_pa`, expected one of `length_m`"):
        plate_impact.run(plate={**steel, "e_pa": 2e11})
    with pytest.raises(plate_impact.InputError, match=r"^length_m = -1: must be in \(0, 1000\]"):
        plate_impact.run(plate={**steel, "length_m": -1.0})
    with pytest.raises(TypeError):
        plate_impact.run(plate=3)


def test_negative_counts_report_the_value_given():
    with pytest.raises(plate_impact.InputError,
                       match=re.escape("quadrature = -5: must be an integer in [16, 1024]")):
        plate_impact.run(quadrature=-5)
    with pytest.raises(plate_impact.InputError,
                       match=re.escape("sine_terms = -1: must be an integer in [8, 256]")):
        plate_impact.run(sine_terms=-1)


def test_bad_snapshot_times():
    for t in (-1.0, math.inf):
        with pytest.raises(plate_impact.InputError) as e:
            plate_impact.run(snapshots=[0.1, t])
        assert e.value.field == "snapshots"


def test_wrong_types_and_names_raise_type_error():
    with pytest.raises(TypeError):
        plate_impact.run(alpha_deg="8.6")
    with pytest.raises(TypeError):
        plate_impact.run(alpha=8.6)  # not a field: the CLI's names only
    with pytest.raises(TypeError):
        plate_impact.run(8.6, 6.0)  # keywords only
