"""The analytic Wigley family: seed 001 (244)-(247), Fig. 5, and the panel sets handed to the 2D solver."""

import numpy as np
import pytest

from seasheet import engine


@pytest.mark.parametrize("L,B,d", [(2.0, 0.3, 0.125), (175.0, 25.4, 9.5), (1.0, 0.5, 0.05), (3.0, 0.6, 0.1875)])
def test_modified_wigley_hydrostatics_247(L, B, d):
    # source: seed 001 (247): ∇ = 0.56073 LBd, A_W = 0.69333 LB, OB = 0.42990 d,
    # BM_L = 0.25817 a²/d, BM = 0.29088 b²/d (a = L/2, b = B/2); 4 significant figures at any L, B, d
    hs = engine.wigley_hull(L, B, d).hydrostatics()
    a, b = L / 2, B / 2
    got = [hs.volume / (L * B * d), hs.waterplane_area / (L * B), hs.ob / d, hs.bml * d / a**2, hs.bm * d / b**2]
    ref = [0.56073, 0.69333, 0.42990, 0.25817, 0.29088]
    np.testing.assert_allclose(got, ref, rtol=5e-5)  # the printed 5 figures, rounded
    assert hs.lcb == pytest.approx(0.0, abs=1e-12 * L) and hs.lcf == pytest.approx(0.0, abs=1e-12 * L)
    assert hs.kb == pytest.approx(d - hs.ob)
    assert hs.Cp == pytest.approx(hs.Cb / hs.Cm)


def test_other_family_members():
    # source: THEORY.md "Hulls used in the checks": classic Wigley Cb = 4/9, Cw = 2/3 (closed form);
    # Journée's Wigley III/IV (alpha = 0, c2 = 0.2) Cb 0.4622, Cw 0.6933 (TU Delft report 0909, 1992)
    classic = engine.wigley_hull(3.0, 0.3, 0.1875, c2=0.0, alpha=0.0).hydrostatics()
    assert classic.Cb == pytest.approx(4 / 9, rel=1e-12) and classic.Cw == pytest.approx(2 / 3, rel=1e-12)
    # classic Wigley: midship section 1 − ζ², Cm = 2/3; waterline 1 − ξ²: I_T = (2/3)·a b³·(32/35)
    assert classic.Cm == pytest.approx(2 / 3, rel=1e-12)
    assert classic.i_t == pytest.approx((2 / 3) * 1.5 * 0.15**3 * 32 / 35, rel=1e-12)
    j3 = engine.wigley_hull(3.0, 0.3, 0.1875, c2=0.2, alpha=0.0).hydrostatics()
    assert j3.Cb == pytest.approx(0.4622, abs=5e-5) and j3.Cw == pytest.approx(0.6933, abs=5e-5)


def test_fig5_mass_properties():
    # source: seed 001 Fig. 5: OG = 0.04040 m, GM = 0.03902 m, GM_L = 2.05199 m, kxx/B = 0.35, k/L = 0.248
    h = engine.example_hull("modified-wigley")
    P = h.particulars
    assert (P.L, P.B, P.d, h.rho, h.n_sections) == (2.0, 0.3, 0.125, 1000.0, 60)
    assert P.OG == pytest.approx(0.0404, abs=1e-12)
    assert P.GM == pytest.approx(0.03902, abs=5e-6)
    assert P.GML == pytest.approx(2.05199, abs=5e-6)
    assert P.KG == pytest.approx(0.125 - 0.0404)
    assert (P.kxx / P.B, P.kyy / P.L, P.kzz / P.L) == pytest.approx((0.35, 0.248, 0.248))
    assert P.xf == pytest.approx(0.0, abs=1e-12)
    assert h.mass == pytest.approx(1000.0 * 0.56073 * 2.0 * 0.3 * 0.125, rel=1e-5)
    # source: seed 001 Fig. 5: C55/(A_W a²) = 0.20744, C44/(A_W b²) = 0.17533, with C55 = ρg∇GM_L, C44 = ρg∇GM
    hs = h.hydrostatics()
    assert hs.volume * P.GML / (hs.waterplane_area * 1.0**2) == pytest.approx(0.20744, abs=5e-6)
    assert hs.volume * P.GM / (hs.waterplane_area * 0.15**2) == pytest.approx(0.17533, abs=5e-6)


def test_defaults_and_one_vertical_position():
    h = engine.wigley_hull(2.0, 0.3, 0.125)
    P = h.particulars
    # source: API.md defaults: kyy = kzz = 0.25 L, kxx = 0.35 B, GM = 0.05 B
    assert (P.kxx, P.kyy, P.kzz, P.GM) == pytest.approx((0.105, 0.5, 0.5, 0.015))
    assert P.KG + P.OG == pytest.approx(P.d)
    kg = engine.wigley_hull(2.0, 0.3, 0.125, KG=0.1).particulars
    assert kg.GM == pytest.approx(h.hydrostatics().kb + h.hydrostatics().bm - 0.1)
    # consistent duplicates are accepted, inconsistent ones name both
    engine.wigley_hull(2.0, 0.3, 0.125, KG=0.1, OG=0.025)
    with pytest.raises(engine.InputError) as ei:
        engine.wigley_hull(2.0, 0.3, 0.125, KG=0.1, GM=0.5)
    assert any("KG" in p.field and "GM" in p.field for p in ei.value.problems)


def test_bad_dimensions_listed_together():
    with pytest.raises(engine.InputError) as ei:
        engine.wigley_hull(-2.0, float("nan"), 0.0, n_sections=7)
    fields = {p.field for p in ei.value.problems}
    assert {"L", "B", "d"} <= fields


@pytest.mark.parametrize("spacing", ["uniform", "cosine"])
def test_panels_lie_on_the_surface_and_normals_are_246(spacing):
    h = engine.example_hull("modified-wigley")
    P = h.panels(30, spacing)
    assert P.n_sections == 61 and P.n_panels == 30
    assert np.all(np.diff(P.x) > 0) and P.x[0] == pytest.approx(-1.0) and P.x[-1] == pytest.approx(1.0)
    assert P.degenerate[0] and P.degenerate[-1] and not P.degenerate[1:-1].any()
    np.testing.assert_allclose(P.z[:, -1], 0.0, atol=1e-15)
    np.testing.assert_allclose(P.z[:, 0], 0.125)
    np.testing.assert_allclose(P.y[:, 0], 0.0, atol=1e-15)
    # nodes on (244)
    xi, zeta = (P.x / 1.0)[:, None], P.z / 0.125
    eta = (1 - zeta**2) * (1 - xi**2) * (1 + 0.2 * xi**2) + zeta**2 * (1 - zeta**8) * (1 - xi**2) ** 4
    np.testing.assert_allclose(P.y, 0.15 * eta, atol=1e-12)
    # n_x against a central-difference gradient of F (245), independent of (246)
    ym, zm = P.midpoints
    zm = zm / 0.125

    def F(x, y, z):
        return y / 0.15 - ((1 - z**2) * (1 - x**2) * (1 + 0.2 * x**2) + z**2 * (1 - z**8) * (1 - x**2) ** 4)

    X = np.broadcast_to(xi, zm.shape)
    Y = 0.15 * ((1 - zm**2) * (1 - X**2) * (1 + 0.2 * X**2) + zm**2 * (1 - zm**8) * (1 - X**2) ** 4)
    e = 1e-6
    gx = (F(X + e, Y / 0.15, zm) - F(X - e, Y / 0.15, zm)) / (2 * e)  # ∂F/∂ξ ; a = 1 m
    gy = 1 / 0.15
    gz = (F(X, Y / 0.15, zm + e) - F(X, Y / 0.15, zm - e)) / (2 * e) / 0.125
    nx_ref = gx / np.sqrt(gx**2 + gy**2 + gz**2)
    np.testing.assert_allclose(P.nx, nx_ref, atol=1e-8)
    # outward: n_x > 0 at the bow, < 0 at the stern, n_y > 0 on the starboard side
    assert np.all(P.nx[P.x > 0.05] > 0) and np.all(P.nx[P.x < -0.05] < 0)
    ny, nz = P.normals_2d
    assert np.all(ny[1:-1, -1] > 0) and np.all(nz[1:-1, 0] > 0)


def test_panel_spacing_by_arc_length():
    P = engine.example_hull("modified-wigley").panels(20, "uniform")
    lengths = P.lengths[30]  # midship: uniform in arc length up to the chord/arc difference
    assert lengths.max() / lengths.min() < 1.02
    Pc = engine.example_hull("modified-wigley").panels(20, "cosine")
    lc = Pc.lengths[30]
    assert lc[0] < 0.2 * lc[10] and lc[-1] < 0.2 * lc[10]


def test_section_areas_integrate_to_the_volume():
    # Simpson over the 61 panel sections vs the analytic ∇: checks the panels against (247)
    from scipy.integrate import simpson

    h = engine.example_hull("modified-wigley")
    P = h.panels(60)
    assert simpson(P.area, x=P.x) == pytest.approx(0.56073 * 2 * 0.3 * 0.125, rel=2e-3)  # chords cut the convex contour: −O(N⁻²)
    assert 2 * simpson(P.half_breadth, x=P.x) == pytest.approx(0.69333 * 0.6, rel=1e-4)


def test_with_sections_and_box():
    h = engine.example_hull("modified-wigley").with_sections(20, "cosine")
    assert h.n_sections == 20 and h.particulars.GM == pytest.approx(0.03902, abs=5e-6)
    x = h.x_sections
    assert np.diff(x)[0] < np.diff(x)[10]
    box = engine.example_hull("box")
    hs = box.hydrostatics()
    L, B, d = box.particulars.L, box.particulars.B, box.particulars.d
    # closed forms: KB = d/2, BM = B²/(12 d), BM_L = L²/(12 d)
    assert (hs.Cb, hs.Cw, hs.Cm, hs.kb, hs.bm, hs.bml) == pytest.approx((1, 1, 1, d / 2, B**2 / (12 * d), L**2 / (12 * d)))
    P = box.panels(12, "cosine")
    assert np.all(P.nx == 0) and not P.degenerate.any()
    assert P.area == pytest.approx(np.full(41, B * d))
    with pytest.raises(engine.InputError):
        engine.example_hull("no-such-hull")
    assert set(engine.example_hulls()) >= {"modified-wigley", "box", "s175"}


def test_panels_are_built_once_per_discretisation_and_read_only():
    # the 2D solver caches its K-independent parts per PanelSet object: one PanelSet per (n, spacing)
    hull = engine.example_hull("modified-wigley").with_sections(10)
    p = hull.panels(12)
    assert hull.panels(12) is p and hull.panels(12, "cosine") is not p and hull.panels(14) is not p
    with pytest.raises(ValueError):
        p.y[0, 0] = 1.0  # shared by every caller: frozen
    assert hull.with_mass(kyy=1.0).panels(12) is not p  # a new hull, its own


def test_example_hulls_are_built_once():
    # immutable, so shared: the S-175 file is read once and runs reuse the example's panels
    for name in engine.example_hulls():
        assert engine.example_hull(name) is engine.example_hull(name)
    assert engine.example_hull("box").with_mass(GM=0.4) is not engine.example_hull("box")
