"""engine.solve_formulas / FormulaResult: the API.md contract (shapes, names, errors, labels)."""

import warnings

import numpy as np
import pytest

from seasheet import engine

WIGLEY = dict(L=2.0, B=0.3, d=0.125, Cb=0.56073, Cw=0.69333, xf=0.0, OG=0.0404, GML=2.05199, kyy=0.496)


def test_shapes_dtypes_and_names():
    c = engine.Conditions(froude=[0.0, 0.1, 0.2], headings_deg=[180.0, 90.0], wavelength_ratios=[0.5, 1.0, 1.5, 1.2])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        r = engine.solve_formulas(engine.Particulars(**WIGLEY), c)
    assert isinstance(r, engine.FormulaResult)
    for name in ("A33", "A55", "B33", "B55"):
        a = getattr(r, name)
        assert a.shape == (3, 2, 4) and a.dtype == float and np.all(np.isfinite(a))
    for name in ("E3S", "E5S", "E3FK", "E5FK", "rao_heave", "rao_pitch"):
        assert getattr(r, name).shape == (3, 2, 4) and np.iscomplexobj(getattr(r, name))
    assert r.rho == engine.constants.RHO and r.g == engine.constants.G
    assert r.omega.shape == (4,) and r.omega_e.shape == (3, 2, 4)
    for name in ("KA33", "KA55", "KB33", "KB55", "E3S", "E5S"):
        assert r.nondim(name).shape == (3, 2, 4)
        assert name in r.labels
    for name in ("A33", "E3S", "rao_pitch", "added_resistance"):
        long, unit = r.labels[name]
        assert long and unit
    assert "seed 001 axes" in r.convention
    with pytest.raises(engine.InputError):
        r.nondim("KA22")


def test_impossible_inputs_raise_input_error_listing_every_problem():
    bad = engine.Particulars(L=-1.0, B=0.3, d=0.1, Cb=0.8, Cw=0.7)
    with pytest.raises(engine.InputError) as err:
        engine.solve_formulas(bad, engine.Conditions(0.0, 180.0, 1.0), rho=-5.0)
    fields = {p.field for p in err.value.problems}
    assert {"L", "Cw", "rho"} <= fields  # Cw < Cb is impossible (the waterplane holds the block)
    with pytest.raises(engine.InputError) as err:
        engine.solve_formulas(engine.Particulars(**WIGLEY), {"froude": 0.1})
    assert err.value.problems[0].field == "conditions"


def test_zero_encounter_frequency_gives_nan_and_a_note():
    # following seas: ω_e = ω - kU cosβ vanishes where U cos β equals the phase speed √(g/k)
    L = 2.0
    lam = 1.0 * L
    c_phase = np.sqrt(engine.constants.G * lam / (2 * np.pi))
    fn = c_phase / np.sqrt(engine.constants.G * L)
    with pytest.warns(engine.RangeWarning):
        r = engine.solve_formulas(engine.Particulars(**WIGLEY), engine.Conditions([fn], [0.0], [1.0]))
    assert np.isnan(r.A33[0, 0, 0]) and any("encounter frequency zero" in n for n in r.notes)


def test_a_hull_is_accepted_for_its_particulars_and_water():
    hull = engine.example_hull("modified-wigley")
    c = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1.0)
    r1 = engine.solve_formulas(hull, c)
    r2 = engine.solve_formulas(hull.particulars, c, rho=hull.rho)
    assert r1.rho == 1000.0  # seed 001 Fig. 5 model in fresh water
    np.testing.assert_array_equal(r1.A33, r2.A33)
    np.testing.assert_array_equal(r1.E5S, r2.E5S)
