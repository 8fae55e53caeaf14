"""engine.compare: formula vs strip for one hull (runs once the strip engine imports)."""

import warnings

import numpy as np
import pytest

from seasheet import engine


def _strip_available():
    try:
        engine.solve_strip  # noqa: B018
        return True
    except (ImportError, AttributeError):
        return False


pytestmark = pytest.mark.skipif(not _strip_available(), reason="engine.solve_strip not available yet")


@pytest.fixture(scope="module")
def wigley_cmp():
    hull = engine.example_hull("modified-wigley").with_sections(30)
    c = engine.Conditions(froude=[0.0, 0.15], headings_deg=[180.0, 90.0], wavelength_ratios=[0.5, 0.7, 1.0, 1.5])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        strip = engine.solve_strip(hull, c)
    return hull, c, strip, engine.compare(hull, c, strip=strip)


def test_quantities_pair_the_two_sides(wigley_cmp):
    hull, c, strip, cmp = wigley_cmp
    f = cmp.formulas
    assert cmp.strip is strip  # a given strip result is used, not recomputed
    np.testing.assert_array_equal(cmp["A33"].formula, f.A33)
    np.testing.assert_array_equal(cmp["A33"].strip, strip.added_mass[..., 2, 2])
    np.testing.assert_array_equal(cmp["B55"].strip, strip.damping[..., 4, 4])
    # strip scattering = exciting − Froude-Krylov
    np.testing.assert_allclose(cmp["E5S"].strip, strip.exciting("exact")[..., 4] - strip.froude_krylov[..., 4])
    np.testing.assert_array_equal(cmp["rao_pitch"].formula, f.rao_pitch)
    np.testing.assert_array_equal(cmp["A33"].deviation, f.A33 - strip.added_mass[..., 2, 2])
    # non-dimensional forms are seed 000's, identical to FormulaResult.nondim on the formula side
    np.testing.assert_allclose(cmp["B33"].formula_nd, f.nondim("KB33"), rtol=1e-14)
    np.testing.assert_allclose(cmp["E3S"].formula_nd, f.nondim("E3S", frame="engine"), rtol=1e-14)
    # RMS by hand from the arrays
    d = np.abs(cmp["A55"].formula_nd - cmp["A55"].strip_nd).ravel()
    assert cmp["A55"].rms() == pytest.approx(float(np.sqrt(np.mean(d**2))), rel=1e-14)
    assert set(cmp.rms()) == set(cmp.names)
    assert cmp.notes  # the formula side's range warnings are collected, not raised


def test_table_and_markdown(wigley_cmp):
    _, c, _, cmp = wigley_cmp
    rows = cmp.table(speed=1, heading=0)
    assert len(rows) == 4 * 6 and rows[0][:2] == (0.5, "A33")
    lam, name, fv, sv, dv = rows[7]
    assert name == "A55" and dv == fv - sv
    md = cmp.to_markdown(speed=1, heading=0)
    assert "Fn 0.15, β 180°" in md and md.count("\n| ") == 5


def test_agreement_where_the_formulas_are_fitted(wigley_cmp):
    # Zero speed, head seas, λ/L 0.5-1.5 (the fitted range). Seed 000 shows its formulas against a 3D
    # panel code within roughly ±20 % for A33, B33 of merchant ships (Figs. 2.5, 3.4); against strip
    # theory on the modified Wigley (30 sections) we measured A33 20-27 % above strip (docs/parity.md),
    # so the bound is 30 %; the FK heave force within 45 % at λ/L ≥ 1 (the rectangle (4.9) is crude
    # for a Wigley waterplane). Bounds are regression guards on measured deviations, not accuracy claims.
    _, _, _, cmp = wigley_cmp
    a = cmp["A33"]
    rel = np.abs(a.formula[0, 0] / a.strip[0, 0] - 1)
    assert np.all(rel < 0.30), rel
    e = cmp["E3FK"]
    rel = np.abs(e.formula[0, 0, 2:] / e.strip[0, 0, 2:] - 1)
    assert np.all(rel < 0.45), rel


def test_box_froude_krylov_deviation_is_quadrature_error():
    # against seed 001's sums (sections only): the closed forms leave out the end walls (trap 9)
    hull = engine.box_hull(10.0, 2.0, 0.5, n_sections=40, OG=0.25, kyy=2.5)
    c = engine.Conditions(froude=0.0, headings_deg=[180.0, 135.0], wavelength_ratios=[0.7, 1.0, 1.5])
    cmp = engine.compare(hull, c, options=engine.StripOptions(end_terms="seed"))
    for n in ("E3FK", "E5FK"):
        q = cmp[n]
        assert q.rms() < 2e-5 * np.max(np.abs(q.strip_nd))


def test_grid_mismatch_is_an_input_error(wigley_cmp):
    hull, _, strip, _ = wigley_cmp
    other = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1.0)
    with pytest.raises(engine.InputError):
        engine.compare(hull, other, strip=strip)
    with pytest.raises(engine.InputError):
        engine.compare(hull, engine.Conditions(0.0, 180.0, [0.5, 0.7, 1.0, 1.5]), strip=strip)["nope"]


def test_compare_accepts_particulars_by_synthesising_a_hull():
    # found by the API-contract sweep: compare(Particulars, ...) raised AttributeError
    p = engine.Particulars(L=100, B=15, d=6, Cb=0.6, Cw=0.75, KG=6, kxx=5.25, kyy=25, kzz=25)
    c = engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=1.0)
    cmp = engine.compare(p, c, options=engine.StripOptions(n_panels=10))
    assert any("synthesised" in n for n in cmp.notes)
    with pytest.raises(engine.InputError) as info:
        engine.compare("not a hull", c)
    assert info.value.problems[0].field == "hull"


def test_beam_sea_formula_fed_by_the_strip_coefficients(wigley_cmp):
    # seed 000 (4.15) (Fig. 4.3): the beam-sea scattering force from K·A33/(ρBL), K·B33/(ρBLω_e),
    # here with the strip's A33, B33, set against the strip's own E3S
    from seasheet.engine.formulas.scattering import scattering_beam_sea

    hull, c, strip, cmp = wigley_cmp
    p, f = hull.particulars, cmp.formulas
    rho, g = f.rho, f.g
    we = np.abs(strip.omega_e)
    K = we**2 / g
    k0 = (f.omega**2 / g)[None, None, :]
    ka = K * strip.added_mass[..., 2, 2] / (rho * p.B * p.L)
    kb = K * strip.damping[..., 2, 2] / (rho * p.B * p.L * we)
    beta = np.deg2rad(c.headings_deg)[None, :, None]
    want = (scattering_beam_sea(k0, ka, kb, p.B, p.d, p.Cb / p.Cw) * rho * g * p.B * p.L
            * np.exp(-1j * k0 * p.LCG * np.cos(beta)))
    q = cmp["E3S_beam"]
    np.testing.assert_allclose(q.formula, want, rtol=1e-12)
    np.testing.assert_array_equal(q.strip, cmp["E3S"].strip)


def test_public_compare_stays_the_function_after_importing_its_module():
    # the implementing module is engine.comparison: a submodule named "compare" would rebind
    # engine.compare to the module on import and break engine.compare(...) for everyone after
    import importlib

    importlib.import_module("seasheet.engine.comparison")
    assert callable(engine.compare) and engine.compare.__name__ == "compare"


def test_repr_is_a_short_summary(wigley_cmp):
    # issue 12 item 11: print(engine.compare(...)) is a few lines (it dumped about 10,600 characters)
    hull, c, strip, cmp = wigley_cmp
    text = repr(cmp)
    assert str(cmp) == text and len(text.splitlines()) <= 8 and len(text) < 1000
    assert text.startswith(f"Comparison of {hull.name}: formula vs strip")
    assert "2 Fn (0-0.15) × 2 β (90°-180°) × 4 λ/L (0.5-1.5)" in text
    for name, q in cmp.quantities.items():  # every RMS deviation, as rms() computes it
        assert f"{name} {q.rms():.3g}" in text
    assert ".to_markdown()" in text and "array(" not in text
