"""The labelled result model (issue 11): one table of names, to_xarray, NetCDF, immutability, concat.

References: the names and units are engine/variables.py's table; the values are the results' own
arrays (API.md), so every check compares the labelled form with the array form of the same run.
"""

import warnings

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import dataset, variables


@pytest.fixture(scope="module")
def runs():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180, 135], wavelength_ratios=[0.5, 1.0, 1.5])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        form = engine.solve_formulas(hull, cond)
    strip = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12))
    return hull, cond, form, strip


def _equal(a, b):
    return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind in "fc")


def test_every_variable_has_units_and_a_long_name(runs):
    _, _, form, strip = runs
    for ds in (strip.to_xarray(), form.to_xarray()):
        for name, var in ds.data_vars.items():
            assert var.attrs["long_name"] and var.attrs["units"], name
            assert name in variables.VARIABLES
        assert ds.attrs["convention"] == dataset.CONVENTION
        assert list(ds["froude"].values) == [0.0, 0.2] and "omega_e" in ds.coords and "omega" in ds.coords


def test_strip_dataset_holds_the_result_arrays(runs):
    _, _, _, s = runs
    ds = s.to_xarray()
    # source: API.md, DOF order and added_mass[..., i, j] = force in i per acceleration in j
    a = ds["added_mass"].sel(influenced_dof="heave", dof="pitch").values
    assert _equal(a, s.added_mass[..., 2, 4])
    assert _equal(ds["rao"].sel(exciting_method="nsm").values, s.rao("nsm"))
    assert _equal(ds["exciting"].sel(exciting_method="stf").values, s.exciting("stf"))
    assert _equal(ds["scattering"].sel(exciting_method="exact").values, s.exciting("exact") - s.froude_krylov)
    assert _equal(ds["added_resistance"].sel(exciting_method="nsm", motion="fixed").values, s.added_resistance("nsm", "fixed"))
    assert np.all(np.isnan(ds["added_resistance"].sel(exciting_method="stf").values))  # STF has no steady force of its own
    assert _equal(ds["omega_e"].values, s.omega_e) and _equal(ds["omega"].values, s.omega)
    assert ds["rao"].dtype.kind == "c"
    assert variables.unit("added_mass", "heave", "pitch") == "kg·m" and variables.unit("rao", dof="roll") == "rad/m"


def test_formula_dataset_has_the_strip_names(runs):
    _, _, f, s = runs
    ds = f.to_xarray()
    assert _equal(ds["added_mass"].sel(influenced_dof="heave", dof="heave").values, np.broadcast_to(f.A33, f.shape))
    assert _equal(ds["damping"].sel(influenced_dof="pitch", dof="pitch").values, np.broadcast_to(f.B55, f.shape))
    assert _equal(ds["scattering"].sel(influenced_dof="heave").values, f.E3S)
    assert _equal(ds["rao"].sel(dof="pitch").values, f.rao_pitch)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        assert _equal(ds["formula_added_resistance"].sel(resistance_method="liu2020").values, f.added_resistance("liu2020"))
    # the same selection reads both sides: the old f.A33 / s.added_mass[..., 2, 2] in one form
    sel = dict(influenced_dof="heave", dof="heave")
    both = [r.to_xarray()["added_mass"].sel(**sel) for r in (f, s)]
    assert both[0].dims == both[1].dims and both[0].shape == both[1].shape


@pytest.mark.parametrize("side", ["strip", "formula"])
def test_netcdf_round_trip_is_bit_equal(runs, side, tmp_path):
    _, _, form, strip = runs
    res = strip if side == "strip" else form
    ds = res.to_xarray()
    path = tmp_path / f"{side}.nc"
    res.to_netcdf(path)
    back = engine.read_netcdf(path)
    assert set(back.variables) == set(ds.variables)
    for name in ds.variables:
        assert _equal(back[name].values, ds[name].values), name
        assert back[name].attrs == ds[name].attrs, name
    assert back.attrs["notes"] == ds.attrs["notes"]
    # Capytaine's layout on disk: complex variables split along a 'complex' dimension
    import xarray as xr

    with xr.open_dataset(path, engine="scipy") as raw:
        assert list(raw["complex"].values) == ["re", "im"] and "complex" in raw["rao"].dims


def test_dataframe_is_the_long_table(runs):
    _, _, _, s = runs
    df = s.to_dataframe(steady=False).reset_index()
    pick = ((df.froude == 0.2) & (df.heading_deg == 135.0) & (df.wavelength_ratio == 1.0)
            & (df.influenced_dof == "heave") & (df.dof == "pitch") & (df.exciting_method == "exact"))
    row = df[pick & (df.complex == "re")]
    assert len(row) == 1
    assert row["added_mass"].iloc[0] == s.added_mass[1, 1, 1, 2, 4]
    assert row["rao"].iloc[0] == s.rao("exact")[1, 1, 1, 4].real
    assert df[pick & (df.complex == "im")]["rao"].iloc[0] == s.rao("exact")[1, 1, 1, 4].imag


def test_results_do_not_change_when_read(runs):
    _, _, form, strip = runs
    before = (strip.notes, strip.failures, list(form.notes))
    strip.added_resistance("exact", "free")
    strip.yaw_moment("nsm", "fixed")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        form.added_resistance("stawave2")
        form.added_resistance("liu2020")
    assert (strip.notes, strip.failures, list(form.notes)) == before
    a = strip.added_mass
    a[...] = 0.0  # a copy: the result is not changed through it
    assert np.any(strip.added_mass != 0.0)
    with pytest.raises(AttributeError):
        form.A33 = 0.0


def test_range_notes_are_returned_beside_the_value(runs):
    _, _, form, _ = runs
    # source: STAwave-2's L range [75, ∞) m (engine/formulas/empirical.py); the example is a 2 m model
    values, notes = form.added_resistance_with_notes("stawave2")
    assert any("STAwave-2 was fitted for ships with L ≥ 75 m" in n for n in notes)
    with pytest.warns(engine.RangeWarning):
        again = form.added_resistance("stawave2")
    assert _equal(values, again)


def test_steady_record_carries_its_notes_and_failures():
    # ω = 0 at λ/L where U cos β equals the phase speed: Fn 0.2, β 0, λ/L = 2π Fn² (seed 001 (N.4))
    hull = engine.example_hull("box")
    cond = engine.Conditions(froude=0.2, headings_deg=[0, 180], wavelength_ratios=[2 * np.pi * 0.04, 1.0])
    s = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=8))
    st = s.steady("exact", "free")
    assert any(i == (0, 0, 0) for i, _ in s.failures)
    assert st.notes and all(n.startswith("steady forces (exact, free)") for n in st.notes)
    assert st.added_resistance.shape == s.shape


def test_concat_equals_one_run(runs):
    hull, cond, _, whole = runs
    opts = engine.StripOptions(n_panels=12)
    a = engine.solve_strip(hull, engine.Conditions(froude=cond.froude, headings_deg=cond.headings_deg,
                                                   wavelength_ratios=cond.wavelength_ratios[:1]), opts)
    b = engine.solve_strip(hull, engine.Conditions(froude=cond.froude, headings_deg=cond.headings_deg,
                                                   wavelength_ratios=cond.wavelength_ratios[1:]), opts)
    j = engine.concat_results([a, b])
    assert engine.concat_results([a]) is a
    assert _equal(j.wavelength_ratios, whole.wavelength_ratios) and _equal(j.omega_e, whole.omega_e)
    np.testing.assert_allclose(j.added_mass, whole.added_mass, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(j.rao("nsm"), whole.rao("nsm"), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(j.added_resistance("exact", "free"), whole.added_resistance("exact", "free"),
                               rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(j.kochin_inputs.kochin_rad, whole.kochin_inputs.kochin_rad, rtol=1e-12, atol=1e-15)
    other = engine.solve_strip(hull, engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=1.0), opts)
    with pytest.raises(engine.InputError):
        engine.concat_results([a, other])


def test_nondim_factors_are_the_seed_forms():
    # source: seed 000 Figs. 2.5, 3.4 (K·A33/(ρBL), K·B33/(ρBLω_e)); seed 001 (243) (R̄/(ρgζ²B²/L))
    L, B, rho, g, we = 100.0, 20.0, 1025.0, 9.81, 0.5
    K = we**2 / g
    assert variables.nondim_factor("KA33", L=L, B=B, rho=rho, g=g, omega_e=we) == pytest.approx(K / (rho * B * L))
    assert variables.nondim_factor("KB55", L=L, B=B, rho=rho, g=g, omega_e=-we) == pytest.approx(
        K / (rho * B * L**3 * we))
    assert variables.nondim_factor("R'", L=L, B=B, rho=rho, g=g) == pytest.approx(L / (rho * g * B**2))
    assert variables.nondim_factor("R", L=L, B=B, rho=rho, g=g, k0=0.02) == pytest.approx(50.0)


def test_steady_forces_have_one_cache(runs, monkeypatch):
    # the far field computes all four (method, motion) once per set of inputs and options
    # (engine/farfield/steady.py steady_forces_all); a StripResult keeps no second copy
    from seasheet.engine.farfield import steady as steady_mod

    hull, cond, _, _ = runs
    s = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12))
    real, count = steady_mod._compute, []
    monkeypatch.setattr(steady_mod, "_compute", lambda *a: count.append(1) or real(*a))
    first = s.added_resistance("exact", "free")
    for m in ("exact", "nsm"):
        for mo in ("free", "fixed"):
            s.sway_force(m, mo)
    s.to_xarray()
    assert len(count) == 1 and np.array_equal(first, s.added_resistance("exact", "free"))
    assert not any(k.startswith("_steady") for k in vars(s))


def test_docs_show_the_one_table():
    # docs/results.md shows engine.variables' table as `python3 -m seasheet.engine.variables` prints it
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[1] / "docs/results.md").read_text(encoding="utf-8")
    assert variables.markdown_table() in doc
