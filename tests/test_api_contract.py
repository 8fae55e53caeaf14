"""The public API of ../shared/API.md, called exactly as written there (issue 10, item 1).

Every name, keyword, default, shape, dtype and unit that API.md promises is exercised here on tiny runs
(few sections, 10-12 panels, 2-3 wavelengths), with physics sanity checks along the way: symmetric
added mass at U = 0, damping diagonals ≥ 0, heave RAO → 1 in long waves, no sway force or yaw moment
in head seas on a symmetric hull, added resistance ≥ 0 in head seas. A failure here means an outside
check written from API.md would fail too.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import warnings

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import constants

OPTS = engine.StripOptions(n_panels=10)

# Every name API.md lists as importable from engine, the records its calls return, and the two named in
# the brief and README (hull_from_particulars, compare).
API_NAMES = [
    "example_hull", "example_hulls", "wigley_hull", "load_hull", "Conditions", "StripOptions", "Section",
    "solve_section", "solve_strip", "iter_strip", "Cancelled", "solve_formulas", "RangeWarning", "InputError",
    "Hull", "Progress", "hull_from_particulars", "Particulars", "StripResult", "FormulaResult", "SectionResult",
    "compare",
]


def _params(func):
    return inspect.signature(func).parameters


# --------------------------------------------------------------------------- names and signatures

@pytest.mark.parametrize("name", API_NAMES)
def test_public_name_importable(name):
    assert name in engine.__all__
    assert getattr(engine, name) is not None
    exec(f"from seasheet.engine import {name}", {})


def test_signatures_as_written_in_api_md():
    # source: ../shared/API.md (parameter names, order and defaults)
    p = _params(engine.wigley_hull)
    assert list(p)[:12] == ["L", "B", "d", "c2", "alpha", "n_sections", "KG", "LCG", "kxx", "kyy", "kzz", "rho"]
    assert {k: p[k].default for k in list(p)[3:12]} == {
        "c2": 0.2, "alpha": 1.0, "n_sections": 60, "KG": None, "LCG": 0.0, "kxx": None, "kyy": None,
        "kzz": None, "rho": 1025.0}
    p = _params(engine.load_hull)
    assert list(p)[0] == "path"
    for k, v in {"draft": None, "KG": None, "LCG": None, "kxx": None, "kyy": None, "kzz": None, "rho": None,
                 "x_positive": "forward", "x_origin": "midship"}.items():
        assert p[k].kind is inspect.Parameter.KEYWORD_ONLY and p[k].default == v, k
    p = _params(engine.solve_section)
    assert list(p)[:4] == ["section", "omega", "rho", "g"] and p["rho"].default is None and p["g"].default is None
    p = _params(engine.solve_strip)
    assert list(p)[:6] == ["hull", "conditions", "options", "progress", "rho", "g"]
    assert all(p[k].default is None for k in ("options", "progress", "rho", "g"))
    p = _params(engine.iter_strip)
    assert list(p)[:5] == ["hull", "conditions", "options", "rho", "g"]
    p = _params(engine.solve_formulas)
    assert list(p)[:4] == ["particulars", "conditions", "rho", "g"]
    assert list(_params(engine.example_hull)) == ["name"]
    p = _params(engine.Hull.with_sections)
    assert list(p)[1:3] == ["n", "spacing"]


def test_strip_options_fields_and_defaults():
    # source: API.md "engine.StripOptions(n_panels=30, panel_spacing="uniform", ...)"
    o = engine.StripOptions()
    assert (o.n_panels, o.panel_spacing, o.section_spacing, o.irregular_frequencies, o.roll_damping_ratio) == (
        30, "uniform", "uniform", "remove", 0.0)
    names = [f.name for f in dataclasses.fields(engine.StripOptions)]
    assert names[:5] == ["n_panels", "panel_spacing", "section_spacing", "irregular_frequencies",
                         "roll_damping_ratio"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        o.n_panels = 12
    engine.StripOptions(n_panels=12, panel_spacing="cosine", section_spacing="cosine",
                        irregular_frequencies="keep", roll_damping_ratio=0.05)


def test_conditions_accept_scalars_and_lists():
    c = engine.Conditions(froude=0.15, headings_deg=135, wavelength_ratios=1.2)
    assert c.froude == (0.15,) and c.headings_deg == (135.0,) and c.wavelength_ratios == (1.2,)
    c = engine.Conditions(froude=[0, 0.1], headings_deg=np.array([180.0, 90.0, 45.0]), wavelength_ratios=[1.0])
    assert c.shape == (2, 3, 1)


# --------------------------------------------------------------------------- errors and warnings

def test_input_error_lists_every_problem_with_field_value_allowed():
    with pytest.raises(engine.InputError) as ei:
        engine.Conditions(froude=-0.1, headings_deg=[180.0, math.nan], wavelength_ratios=[0.0, 1.0])
    probs = ei.value.problems
    assert {p.field for p in probs} >= {"froude", "headings_deg", "wavelength_ratios"}
    for p in probs:
        assert isinstance(p.field, str) and isinstance(p.allowed, str) and p.allowed
    assert probs[0].value == -0.1
    assert isinstance(ei.value, ValueError)
    with pytest.raises(engine.InputError) as ei:
        engine.StripOptions(n_panels=2, panel_spacing="random", irregular_frequencies="maybe")
    assert {p.field for p in ei.value.problems} == {"n_panels", "panel_spacing", "irregular_frequencies"}


def test_input_error_problems_unpack_as_triples():
    # source: API.md "Errors": `.problems` lists (field, value, allowed)
    with pytest.raises(engine.InputError) as ei:
        engine.Conditions(froude=2.0)
    field, value, allowed = ei.value.problems[0]
    assert (field, value) == ("froude", 2.0) and allowed
    for f, _v, a in ei.value.problems:  # attribute access keeps working beside the triples
        assert isinstance(f, str) and isinstance(a, str)
    assert ei.value.problems[0].field == "froude"


def test_range_warning_is_a_user_warning_and_listed_in_notes():
    assert issubclass(engine.RangeWarning, UserWarning)
    hull = engine.example_hull("modified-wigley")
    cond = engine.Conditions(froude=0.2, headings_deg=180, wavelength_ratios=[3.0])  # seed 000 fits λ/L 0.5-1.5
    with pytest.warns(engine.RangeWarning):
        f = engine.solve_formulas(hull, cond)
    assert f.notes and all(isinstance(n, str) for n in f.notes)


def test_bad_method_names_are_input_errors(strip_run):
    r = strip_run
    for call in (lambda: r.exciting("bogus"), lambda: r.rao("bogus"), lambda: r.added_resistance("stf"),
                 lambda: r.added_resistance("exact", "floating"), lambda: r.sway_force(motion="x"),
                 lambda: r.yaw_moment(method="nope")):
        with pytest.raises(engine.InputError):
            call()


# --------------------------------------------------------------------------- hulls

def test_example_hulls_and_modified_wigley_particulars():
    names = engine.example_hulls()
    assert "modified-wigley" in names and "box" in names
    for n in names:
        assert isinstance(engine.example_hull(n), engine.Hull)
    h = engine.example_hull("modified-wigley")
    P = h.particulars
    # source: seed 001 Fig. 5 / THEORY.md trap 4
    assert (P.L, P.B, P.d) == pytest.approx((2.0, 0.3, 0.125), rel=1e-12)
    assert P.OG == pytest.approx(0.0404, abs=5e-5)
    assert P.GM == pytest.approx(0.03902, abs=5e-6)
    assert P.GML == pytest.approx(2.05199, abs=5e-5)
    assert P.kxx / P.B == pytest.approx(0.35, abs=1e-6)
    assert P.kyy / P.L == pytest.approx(0.248, abs=1e-6) and P.kzz / P.L == pytest.approx(0.248, abs=1e-6)
    assert h.rho == 1000.0 and h.n_sections == 60  # Fig. 5: 60 sections (NX)
    assert P.KG == pytest.approx(P.d - P.OG, rel=1e-12)
    # source: seed 001 (247) / THEORY.md: Cb 0.56073, Cw 0.69333
    assert P.Cb == pytest.approx(0.56073, abs=5e-6) and P.Cw == pytest.approx(0.69333, abs=5e-6)
    for name in ("L", "B", "d", "Cb", "Cw", "Cm", "xf", "KG", "OG", "LCG", "GM", "GML", "kxx", "kyy", "kzz"):
        assert math.isfinite(getattr(P, name)), name


def test_wigley_defaults_and_family():
    L, B, d = 4.0, 0.5, 0.25
    h = engine.wigley_hull(L, B, d, n_sections=10)
    P = h.particulars
    # source: API.md defaults: k_yy = k_zz = 0.25 L, k_xx = 0.35 B, KG such that GM = 0.05 B
    assert P.kyy == pytest.approx(0.25 * L) and P.kzz == pytest.approx(0.25 * L)
    assert P.kxx == pytest.approx(0.35 * B)
    assert P.GM == pytest.approx(0.05 * B, rel=1e-9)
    assert h.rho == 1025.0 and P.LCG == 0.0
    assert h.n_sections == 10 and len(h.x_sections) == 11
    assert h.x_sections[0] == pytest.approx(-L / 2) and h.x_sections[-1] == pytest.approx(L / 2)
    # classic Wigley, source: THEORY.md "Hulls used in the checks": Cb 4/9, Cw 2/3
    c = engine.wigley_hull(L, B, d, c2=0.0, alpha=0.0, n_sections=10).hydrostatics()
    assert c.Cb == pytest.approx(4 / 9, rel=1e-4) and c.Cw == pytest.approx(2 / 3, rel=1e-4)
    # Journée's Wigley III, source: THEORY.md (TU Delft report 0909): Cb 0.4622, Cw 0.6933
    j = engine.wigley_hull(3.0, 0.3, 0.1875, c2=0.2, alpha=0.0).hydrostatics()
    assert j.Cb == pytest.approx(0.4622, abs=5e-5) and j.Cw == pytest.approx(0.6933, abs=5e-5)
    with pytest.raises(engine.InputError):
        engine.wigley_hull(L, B, d, n_sections=9)  # odd: Simpson's rule needs an even count


def test_hydrostatics_record():
    hs = engine.example_hull("modified-wigley").hydrostatics()
    d = hs.as_dict()
    for k in ("volume", "waterplane_area", "lcb", "lcf", "kb", "bm", "bml", "Cb", "Cw", "Cm"):
        assert getattr(hs, k) == d[k]
    with pytest.raises(dataclasses.FrozenInstanceError):
        hs.volume = 1.0
    # source: seed 001 (247): ∇ = (1/36)(16 + 4c2... ) evaluated: Cb·L·B·d with Cb 0.56073
    assert hs.volume == pytest.approx(0.56073 * 2.0 * 0.3 * 0.125, rel=2e-5)
    assert hs.lcb == pytest.approx(0.0, abs=1e-12) and hs.lcf == pytest.approx(0.0, abs=1e-12)


def test_with_sections_rediscretises_and_keeps_particulars():
    h = engine.example_hull("modified-wigley")
    h8 = h.with_sections(8, "uniform")
    hc = h.with_sections(12, spacing="cosine")
    assert h8.n_sections == 8 and len(h8.x_sections) == 9 and hc.n_sections == 12
    assert not np.allclose(np.diff(hc.x_sections), np.diff(hc.x_sections)[0])  # cosine spacing is uneven
    assert h8.particulars.GM == pytest.approx(h.particulars.GM, rel=1e-3)
    assert h8.particulars.L == h.particulars.L


def test_load_hull_s175_keywords(s175_path):
    # source: ../shared/data/README.md: volume ≈ 24015 m³, LCB ≈ 2.55 m aft of midship, KG 9.55 → GM ≈ 0.99 m
    h = engine.load_hull(s175_path, x_positive="aft", KG=9.55, kxx=8.331, kyy=42.0, kzz=42.0)
    hs = h.hydrostatics()
    assert hs.volume == pytest.approx(24015.0, rel=5e-3)
    assert hs.lcb == pytest.approx(-2.55, abs=0.1)  # + forward
    assert h.particulars.GM == pytest.approx(0.99, abs=0.02)
    assert h.rho == 1025.0
    assert (h.particulars.kxx, h.particulars.kyy, h.particulars.kzz) == (8.331, 42.0, 42.0)
    # x_positive flips the hull end for end; x_origin is checked by name
    hf = engine.load_hull(s175_path, x_positive="forward", KG=9.55)
    assert hf.hydrostatics().lcb == pytest.approx(-hs.lcb, abs=1e-9)
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(s175_path, x_positive="aft", x_origin="bow")
    assert ei.value.problems[0].field == "x_origin"
    # density keyword
    assert engine.load_hull(s175_path, x_positive="aft", KG=9.55, rho=1000.0).rho == 1000.0
    # API.md: xf = LCF − LCG (+ forward), LCG from midship (+ forward); OG = d − KG
    P = h.particulars
    assert P.xf == pytest.approx(hs.lcf - P.LCG, abs=1e-9)
    assert P.OG == pytest.approx(P.d - P.KG, abs=1e-12)
    hl = engine.load_hull(s175_path, x_positive="aft", KG=9.55, LCG=-3.0)
    assert hl.particulars.LCG == -3.0 and hl.particulars.xf == pytest.approx(hs.lcf + 3.0, abs=1e-9)
    # draft keyword cuts the offsets lower
    h8 = engine.load_hull(s175_path, x_positive="aft", KG=8.0, draft=8.0)
    assert h8.particulars.d == 8.0 and h8.hydrostatics().volume < 0.85 * hs.volume


def test_load_hull_value_given_twice_inconsistently_names_both(s175_path):
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(s175_path, x_positive="aft", KG=9.55, GM=3.0)
    text = " ".join(f"{p.field} {p.allowed}" for p in ei.value.problems)
    assert "KG" in text and "GM" in text
    # the same pair given consistently is accepted
    gm = engine.load_hull(s175_path, x_positive="aft", KG=9.55).particulars.GM
    assert engine.load_hull(s175_path, x_positive="aft", KG=9.55, GM=gm).particulars.KG == pytest.approx(9.55)


def test_load_hull_project_file_and_errors(tmp_path):
    from pathlib import Path
    proj = Path(__file__).resolve().parents[1] / "resources" / "modified-wigley.json"
    h = engine.load_hull(proj)
    assert h.particulars.L == pytest.approx(2.0) and h.particulars.GM == pytest.approx(0.03902, abs=5e-6)
    with pytest.raises(engine.InputError):
        engine.load_hull(tmp_path / "missing.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("this,is\nnot,offsets\n")
    with pytest.raises(engine.InputError):
        engine.load_hull(bad)


def test_load_hull_grid_table():
    from pathlib import Path
    grid = Path(__file__).resolve().parents[1] / "resources" / "wigley_grid.csv"  # modified Wigley tabulated
    h = engine.load_hull(grid, KG=0.0846, kxx=0.105, kyy=0.496, kzz=0.496, rho=1000.0)
    P = h.particulars
    assert (P.L, P.d) == pytest.approx((2.0, 0.125), rel=1e-9) and P.B == pytest.approx(0.3, rel=1e-3)
    # source: seed 001 (247) Cb 0.56073, Cw 0.69333; 11 waterlines interpolated linearly lose ~1 % of Cb
    assert P.Cb == pytest.approx(0.56073, rel=0.015) and P.Cw == pytest.approx(0.69333, rel=0.005)
    assert h.rho == 1000.0 and P.KG == pytest.approx(0.0846)


# --------------------------------------------------------------------------- one section

def test_section_constructors_and_solve_section_shapes():
    s = engine.Section.semicircle(1.0, 12)
    assert s.n_panels == 12
    # from_points: starboard half contour, keel to waterline, z down
    t = np.linspace(0.0, np.pi / 2, 13)
    s2 = engine.Section.from_points(np.sin(t), np.cos(t))
    r1 = engine.solve_section(s, 1.0)
    r2 = engine.solve_section(s2, 1.0)
    assert r1.added_mass.shape == (3, 3) and r1.damping.shape == (3, 3)
    assert r1.added_mass.dtype == np.float64
    np.testing.assert_allclose(r2.added_mass, r1.added_mass, rtol=1e-9, atol=1e-9)
    om = np.array([0.5, 1.0, 2.0])
    ra = engine.solve_section(s, om)
    assert ra.added_mass.shape == (3, 3, 3) and ra.damping.shape == (3, 3, 3)
    np.testing.assert_allclose(ra.added_mass[1], r1.added_mass, rtol=1e-10)
    # damping of heave and sway positive; no sway-heave coupling on a symmetric section
    assert np.all(ra.damping[:, 1, 1] > 0) and np.all(ra.damping[:, 0, 0] > 0)
    assert np.all(np.abs(ra.added_mass[:, 0, 1]) < 1e-9 * np.abs(ra.added_mass[:, 1, 1]))


def test_solve_section_high_frequency_limit_and_defaults():
    s = engine.Section.semicircle(1.0, 12)
    r = engine.solve_section(s, math.inf)
    # source: THEORY.md identities: high-frequency heave added mass of a half-immersed circle → ρπb²/2
    assert r.added_mass[1, 1] == pytest.approx(constants.RHO_SEA * math.pi / 2, rel=0.02)  # 12 flat panels
    np.testing.assert_array_equal(r.damping, 0.0)
    # rho=None, g=None mean engine.constants; rho scales linearly
    r0 = engine.solve_section(s, 1.2)
    assert r0.rho == constants.RHO_SEA and r0.g == constants.G
    r1 = engine.solve_section(s, 1.2, rho=1000.0, g=constants.G)
    np.testing.assert_allclose(r1.added_mass, r0.added_mass * 1000.0 / constants.RHO_SEA, rtol=1e-12, atol=1e-12)


# --------------------------------------------------------------------------- strip theory

@pytest.fixture(scope="module")
def small_hull():
    return engine.example_hull("modified-wigley").with_sections(10)


@pytest.fixture(scope="module")
def strip_cond():
    return engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0], wavelength_ratios=[0.6, 1.0, 6.0])


@pytest.fixture(scope="module")
def strip_run(small_hull, strip_cond):
    return engine.solve_strip(small_hull, strip_cond, OPTS)


def test_strip_shapes_dtypes_and_labels(strip_run, strip_cond, small_hull):
    r = strip_run
    lead = strip_cond.shape
    assert lead == (2, 2, 3)
    assert r.froude_krylov.shape == lead + (6,) and np.iscomplexobj(r.froude_krylov)
    for m in ("exact", "nsm", "stf"):
        e = r.exciting(m)
        assert e.shape == lead + (6,) and np.iscomplexobj(e)
    assert r.added_mass.shape == lead + (6, 6) and r.added_mass.dtype == np.float64
    assert r.damping.shape == lead + (6, 6) and r.damping.dtype == np.float64
    assert r.restoring.shape == (6, 6) and r.restoring.dtype == np.float64
    assert r.rao().shape == lead + (6,) and np.iscomplexobj(r.rao())
    np.testing.assert_array_equal(r.rao(), r.rao(method="exact"))
    for m in ("exact", "nsm"):
        for mo in ("free", "fixed"):
            for f in (r.added_resistance, r.sway_force, r.yaw_moment):
                v = f(method=m, motion=mo)
                assert v.shape == lead and v.dtype == np.float64
    assert r.omega.shape == (3,) and r.omega_e.shape == lead
    np.testing.assert_allclose(r.wavelength_ratios, strip_cond.wavelength_ratios)
    np.testing.assert_allclose(r.headings_deg, strip_cond.headings_deg)
    np.testing.assert_allclose(r.froude, strip_cond.froude)
    assert r.rho == small_hull.rho == 1000.0 and r.g == constants.G
    assert isinstance(r.failures, list) and r.failures == []


def test_strip_frequencies_and_units(strip_run, small_hull):
    r = strip_run
    L = small_hull.particulars.L
    lam = np.asarray(r.wavelength_ratios) * L
    # deep-water dispersion, seed 001 (1): ω0 = sqrt(g k0), k0 = 2π/λ
    k0 = 2 * np.pi / lam
    np.testing.assert_allclose(r.omega, np.sqrt(constants.G * k0), rtol=1e-12)
    # encounter frequency, seed 001 (5): ω = ω0 − k0 U cos β
    U = np.asarray(r.froude) * math.sqrt(constants.G * L)
    beta = np.radians(r.headings_deg)
    we = r.omega[None, None, :] - k0[None, None, :] * U[:, None, None] * np.cos(beta)[None, :, None]
    np.testing.assert_allclose(r.omega_e, we, rtol=1e-12)
    # restoring C33 = ρ g A_W, seed 001 (83)-(88)
    aw = small_hull.hydrostatics().waterplane_area
    assert r.restoring[2, 2] == pytest.approx(r.rho * r.g * aw, rel=2e-3)  # 10 sections (Simpson)


def test_strip_zero_speed_symmetry_and_positive_damping(strip_run):
    A, B = strip_run.added_mass[0], strip_run.damping[0]  # U = 0: (n_heading, n_wl, 6, 6)
    scale_a, scale_b = np.abs(A).max(), np.abs(B).max()
    # constant-panel collocation is symmetric only to discretisation error (measured ≤ 2e-4 at 10 panels)
    np.testing.assert_allclose(A, np.swapaxes(A, -1, -2), atol=1e-3 * scale_a)
    np.testing.assert_allclose(B, np.swapaxes(B, -1, -2), atol=1e-3 * scale_b)
    dg = np.diagonal(B, axis1=-2, axis2=-1)
    assert np.all(dg >= -1e-9 * scale_b)
    # radiation coefficients do not depend on the heading at U = 0
    np.testing.assert_allclose(A[0], A[1], rtol=1e-12, atol=1e-12 * scale_a)


def test_long_wave_limits(strip_run):
    rao = strip_run.rao()
    k = 2  # λ/L = 6
    # source: THEORY.md identities: heave RAO → 1; pitch/(k0 ζa) → |cos β| in long waves
    np.testing.assert_allclose(np.abs(rao[..., k, 2]), 1.0, atol=0.05)  # λ/L 6 is not infinite
    k0 = 2 * np.pi / (strip_run.wavelength_ratios[k] * 2.0)
    cosb = np.abs(np.cos(np.radians(strip_run.headings_deg)))
    np.testing.assert_allclose(np.abs(rao[..., k, 4]) / k0, np.broadcast_to(cosb, (2, 2)), atol=0.08)


def test_head_seas_symmetric_hull_lateral_zero_and_resistance_positive(strip_run):
    r = strip_run
    j = 0  # β = 180
    for mo in ("free", "fixed"):
        for m in ("exact", "nsm"):
            s = max(np.nanmax(np.abs(r.added_resistance(m, mo))), 1.0)
            np.testing.assert_allclose(r.sway_force(m, mo)[:, j], 0.0, atol=1e-9 * s)
            np.testing.assert_allclose(r.yaw_moment(m, mo)[:, j], 0.0, atol=1e-9 * s * 2.0)
    np.testing.assert_allclose(r.rao()[:, j][..., [1, 3, 5]], 0.0, atol=1e-9)
    # added resistance positive opposing forward motion: ≥ 0 in head seas, free body, typical λ/L
    ar = r.added_resistance("exact", "free")[:, j, :2]
    assert np.all(ar > 0), ar
    assert np.all(r.added_resistance("exact", "fixed")[:, j, :2] > 0)


def test_sway_force_sign_waves_from_port_push_to_starboard(small_hull):
    # API.md: sway_force positive toward +y (starboard); β = 90° waves travel from port to starboard.
    # Short waves reflect from the weather (port) side, so the drift force points to +y.
    c = engine.Conditions(froude=0.0, headings_deg=[90.0, 270.0], wavelength_ratios=[0.3])
    r = engine.solve_strip(small_hull, c, OPTS)
    y = r.sway_force("exact", "fixed")[0, :, 0]
    assert y[0] > 0 and y[1] == pytest.approx(-y[0], rel=1e-9)


def test_yaw_moment_sign_bow_quartering_waves_from_port(small_hull):
    # API.md: yaw_moment positive about +z (bow to starboard). Short waves from port bow (β = 135°, travelling
    # aft and to starboard) reflect mostly off the port bow, whose waterline faces them more squarely than the
    # port quarter's: the drift force there points to +y ahead of midship, so N > 0, Y > 0 (Faltinsen's
    # short-wave asymptote on this waterline gives the same signs; docs/farfield_check.md). β = 225° mirrors.
    c = engine.Conditions(froude=0.0, headings_deg=[135.0, 225.0], wavelength_ratios=[0.3])
    r = engine.solve_strip(small_hull, c, OPTS)
    n, y, R = (f("exact", "fixed")[0, :, 0] for f in (r.yaw_moment, r.sway_force, r.added_resistance))
    assert n[0] > 0 and y[0] > 0 and R[0] > 0
    assert n[1] == pytest.approx(-n[0], rel=1e-9) and y[1] == pytest.approx(-y[0], rel=1e-9)


def test_rho_and_g_keywords(small_hull):
    c = engine.Conditions(froude=0.1, headings_deg=150.0, wavelength_ratios=[1.0])
    r0 = engine.solve_strip(small_hull, c, OPTS)
    r1 = engine.solve_strip(small_hull, c, OPTS, rho=1025.0)
    assert r1.rho == 1025.0
    f = 1025.0 / small_hull.rho
    np.testing.assert_allclose(r1.exciting("exact"), r0.exciting("exact") * f, rtol=1e-10)
    np.testing.assert_allclose(r1.added_mass, r0.added_mass * f, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(r1.rao(), r0.rao(), rtol=1e-9, atol=1e-12)  # the mass scales with ρ too
    r2 = engine.solve_strip(small_hull, c, OPTS, g=9.81)
    assert r2.g == 9.81


def test_length_one_dims_kept(small_hull):
    r = engine.solve_strip(small_hull, engine.Conditions(froude=0.1, headings_deg=150, wavelength_ratios=1.0), OPTS)
    assert r.rao().shape == (1, 1, 1, 6) and r.added_mass.shape == (1, 1, 1, 6, 6)
    assert r.added_resistance().shape == (1, 1, 1) and r.omega.shape == (1,) and r.omega_e.shape == (1, 1, 1)


def test_iter_strip_progress_and_return_value(small_hull):
    c = engine.Conditions(froude=0.1, headings_deg=180.0, wavelength_ratios=[0.8, 1.5])
    gen = engine.iter_strip(small_hull, c, OPTS)
    seen = []
    with pytest.raises(StopIteration) as si:
        while True:
            seen.append(next(gen))
    result = si.value.value
    assert isinstance(result, engine.StripResult)
    assert seen and all(isinstance(p, engine.Progress) for p in seen)
    for p in seen:
        assert isinstance(p.done, int) and isinstance(p.total, int) and isinstance(p.stage, str)
        assert 0 <= p.done <= p.total
    assert [p.done for p in seen] == sorted(p.done for p in seen)
    assert seen[-1].done == seen[-1].total
    ref = engine.solve_strip(small_hull, c, OPTS)
    np.testing.assert_allclose(result.rao(), ref.rao(), rtol=1e-12)


def test_solve_strip_progress_callback_and_cancel(small_hull):
    c = engine.Conditions(froude=0.1, headings_deg=180.0, wavelength_ratios=[0.8, 1.5])
    calls = []
    engine.solve_strip(small_hull, c, OPTS, progress=lambda done, total, stage: calls.append((done, total, stage)))
    assert calls and calls[-1][0] == calls[-1][1]
    with pytest.raises(engine.Cancelled):
        engine.solve_strip(small_hull, c, OPTS, progress=lambda done, total, stage: False)
    # None (or True) continues
    engine.solve_strip(small_hull, c, OPTS, progress=lambda done, total, stage: True)


# --------------------------------------------------------------------------- formulas

def test_formula_result_names_shapes_and_nondim():
    hull = engine.example_hull("modified-wigley")
    c = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 150.0], wavelength_ratios=[0.8, 1.0, 1.2])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)  # L = 2 m is outside STAwave-2's range
        f = engine.solve_formulas(hull.particulars, c, rho=1000.0)
        ar = {m: f.added_resistance(m) for m in ("stawave2", "liu2020")}
    lead = (2, 2, 3)
    for name in ("A33", "A55", "B33", "B55"):
        v = np.asarray(getattr(f, name))
        assert np.broadcast_to(v, lead).shape == lead and np.isrealobj(v), name
        assert np.all(np.broadcast_to(v, lead)[0] > 0), name
    for name in ("E3S", "E5S", "E3FK", "E5FK", "rao_heave", "rao_pitch"):
        v = np.asarray(getattr(f, name))
        assert v.shape == lead and np.iscomplexobj(v), name
    for m, v in ar.items():
        assert v.shape == lead and np.isrealobj(v), m
    for n in ("KA33", "KA55", "KB33", "KB55", "E3S", "E5S"):
        assert np.broadcast_to(f.nondim(n), lead).shape == lead, n
    assert f.rho == 1000.0 and f.g == constants.G
    # a Hull is accepted in place of its particulars and brings its density
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        fh = engine.solve_formulas(hull, c)
    assert fh.rho == hull.rho
    np.testing.assert_allclose(np.broadcast_to(fh.A33, lead), np.broadcast_to(f.A33, lead), rtol=1e-12)
    with pytest.raises(engine.InputError):
        f.nondim("KX99")


@pytest.mark.parametrize("kw", [{"rho": -1.0}, {"rho": 0.0}, {"g": 0.0}, {"rho": math.nan}])
def test_rho_and_g_are_validated(kw, small_hull):
    c = engine.Conditions(froude=0.1, headings_deg=150.0, wavelength_ratios=[1.0])
    with pytest.raises(engine.InputError) as ei:
        engine.solve_strip(small_hull, c, OPTS, **kw)
    assert ei.value.problems[0].field in kw
    with pytest.raises(engine.InputError):
        engine.solve_section(engine.Section.semicircle(1.0, 10), 1.0, **kw)
    with pytest.raises(engine.InputError):
        engine.solve_formulas(small_hull, c, **kw)


def test_compare_accepts_a_hull_or_particulars(small_hull):
    # README: engine.compare(hull, cond); with particulars only the strip side synthesises a hull (noted)
    c = engine.Conditions(froude=0.1, headings_deg=180.0, wavelength_ratios=[1.0])
    p = engine.Particulars(L=100.0, B=15.0, d=6.0, Cb=0.6, Cw=0.75, KG=6.0, kxx=5.25, kyy=25.0, kzz=25.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        for what in (small_hull, p):
            t = engine.compare(what, c, options=OPTS)
            assert t.strip is not None and t.formulas is not None
    assert any("particulars" in n for n in t.notes)


def test_conditions_reject_booleans_and_accept_any_iterable_of_numbers():
    # issue 2 item 8 (bad input names its field): froude=True was read as Fn 1, a generator raised a bare
    # TypeError; booleans, text, complex and None are now InputErrors naming the field, iterables are read
    for bad, field in ((dict(froude=True), "froude"), (dict(headings_deg=[180.0, False]), "headings_deg"),
                       (dict(wavelength_ratios=np.array([True, False])), "wavelength_ratios"),
                       (dict(froude="0.2"), "froude"), (dict(headings_deg=None), "headings_deg"),
                       (dict(wavelength_ratios=[1.0 + 0.5j]), "wavelength_ratios"), (dict(froude=10**400), "froude")):
        with pytest.raises(engine.InputError) as ei:
            engine.Conditions(**bad)
        assert {p.field for p in ei.value.problems} == {field}, bad
    with pytest.raises(engine.InputError) as ei:  # every problem together: a type and a range problem
        engine.Conditions(froude=True, wavelength_ratios=[0.0])
    assert {p.field for p in ei.value.problems} == {"froude", "wavelength_ratios"}
    c = engine.Conditions(froude=(0.1 * i for i in range(3)), headings_deg=range(90, 181, 45),
                          wavelength_ratios=map(float, ("0.5", "1.0")))
    assert c.froude == pytest.approx((0.0, 0.1, 0.2)) and c.headings_deg == (90.0, 135.0, 180.0)
    assert c.wavelength_ratios == (0.5, 1.0) and c.shape == (3, 3, 2)
    c = engine.Conditions(froude=np.float32(0.25), headings_deg=[np.int64(180)], wavelength_ratios=np.array(1.5))
    assert c.froude == (0.25,) and c.headings_deg == (180.0,) and c.wavelength_ratios == (1.5,)
    assert all(type(v) is float for v in c.froude + c.headings_deg + c.wavelength_ratios)
