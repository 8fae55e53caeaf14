"""Immersed ends (transom, cut bulb, box end walls) and the long-wave limits: StripOptions.end_terms.

'include' (default) adds the closed-body Froude-Krylov n1 terms (end walls by Gauss's theorem) and the
transom terms of seed 001 (50), (69) at the aft end; 'seed' gives seed 001's closed-end strip sums;
'closed' also closes hulls whose sections end with zero area (the Wigley family). docs/strip.md "Ends".
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.bem2d import solve_batch
from seasheet.engine.strip import exciting, radiation, section_data

LONG = [40.0, 80.0]


def _cos(beta_deg):
    return np.abs(np.cos(np.radians(beta_deg)))


@pytest.fixture(scope="module")
def s175_long():
    hull = engine.example_hull("s175")
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 135.0, 90.0], wavelength_ratios=LONG)
    return {m: engine.solve_strip(hull, cond, engine.StripOptions(end_terms=m)) for m in ("include", "seed")}


def test_s175_long_wave_limits(s175_long):
    # long waves (λ/L 40, 80): the ship follows the water. Heave → 1; pitch → the wave slope, k0 ζa |cos β|;
    # surge → the horizontal orbital displacement ζa |cos β| scaled by (ω0/ω_e)²: the Froude-Krylov surge
    # force is ρ g ∇ k0 |cos β| ζa (the pressure gradient over the volume) and the inertia ρ∇ ω_e², so
    # X1 = |cos β| g k0/ω_e² = |cos β| (ω0/ω_e)², which → |cos β| as k0 → 0 (ω_e/ω0 = 1 + U ω0 cos(π−β)/g).
    res = s175_long["include"]
    assert res.failures == []
    k0 = 2 * np.pi / (np.asarray(LONG) * res.L)
    X = res.rao()  # (n_speed, n_heading, n_wavelength, 6)
    cb = _cos(res.headings_deg)[None, :, None]
    np.testing.assert_allclose(np.abs(X[..., 2]), 1.0, atol=0.005)
    assert np.all(np.abs(np.abs(X[..., 4]) / k0 - cb) < 0.015)  # "within a few %": 1.5 % of the head-sea value
    surge_expect = cb * (res.omega[None, None, :] / res.omega_e) ** 2
    assert np.all(np.abs(np.abs(X[..., 0]) - surge_expect) < 0.02 * np.maximum(surge_expect, 0.05))
    # bounded: doubling λ does not grow the surge (seed sums: it doubles in beam seas, next test)
    assert np.all(np.abs(X[..., 1, 0]) <= np.abs(X[..., 0, 0]) * 1.0 + 0.05)


def test_s175_long_wave_limits_every_method(s175_long):
    # the same limits with the NSM and STF scattering forces (their transom terms use their own section
    # integrals); NSM's looser: its φ7 (72) is approximate (beam seas at Fn 0.2: pitch/(k0 ζa) 0.017)
    res = s175_long["include"]
    k0 = 2 * np.pi / (np.asarray(LONG) * res.L)
    cb = _cos(res.headings_deg)[None, :, None]
    for m, tol in (("stf", 0.015), ("nsm", 0.02)):
        X = res.rao(m)
        np.testing.assert_allclose(np.abs(X[..., 2]), 1.0, atol=0.005)
        assert np.all(np.abs(np.abs(X[..., 4]) / k0 - cb) < tol), m


def test_s175_exact_and_stf_agree_with_end_terms():
    # source: seed 001 Fig. 6 / §8.3: EXACT and STF agree (issue 4: within 0.5 % of each curve's peak); the
    # section-level Green identity ∫φ7 n_j ds = ∫φ_j ∂φ7/∂n ds holds at the transom section as well
    hull = engine.example_hull("s175")
    res = engine.solve_strip(hull, engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 135.0, 90.0],
                                                     wavelength_ratios=[0.5, 1.0, 1.5]),
                             engine.StripOptions(n_panels=20))
    ex, st = res.exciting("exact"), res.exciting("stf")
    peak = np.abs(ex).max(axis=-2)
    assert np.all(np.abs(ex - st).max(axis=-2) <= 2e-3 * peak)


def test_s175_seed_switch_gives_the_seed_sums(s175_long):
    inc, seed = s175_long["include"], s175_long["seed"]
    # source: docs/strip.md "Known limits" before the end terms (commit 3fd79cf): at Fn 0, β 90°, λ/L 40 the
    # seed's sums leave surge 0.44 m/m and pitch/(k0 ζa) 0.07 (the open-ended hull's FK surge ≠ 0 as k0 → 0)
    ib, k0 = 2, 2 * np.pi / (LONG[0] * seed.L)
    assert abs(seed.rao()[0, ib, 0, 0]) == pytest.approx(0.44, rel=0.03)
    assert abs(seed.rao()[0, ib, 0, 4]) / k0 == pytest.approx(0.07, abs=0.005)
    assert abs(seed.rao()[0, ib, 1, 0]) > 1.8 * abs(seed.rao()[0, ib, 0, 0])  # grows like 1/ω² (λ doubled)
    # the seed's FK is the strip sum (68) alone; its restoring uses the hull's hydrostatics
    hull = engine.example_hull("s175")
    sec = section_data(hull.panels(30))
    beta = np.radians(np.repeat(seed.headings_deg, len(LONG)))
    kk = np.tile(2 * np.pi / (np.asarray(LONG) * seed.L), len(seed.headings_deg))
    fk = exciting.froude_krylov(sec, kk, beta, seed.rho, seed.g).reshape(seed.shape[1:] + (6,))
    np.testing.assert_allclose(seed.froude_krylov_about("O")[0], fk, rtol=1e-12, atol=1e-9 * np.abs(fk).max())
    hs = hull.hydrostatics()
    assert seed.restoring[2, 2] == pytest.approx(seed.rho * seed.g * hs.waterplane_area, rel=1e-12)
    # the end terms of (50) carry U/iω: at zero speed the radiation coefficients are the same either way
    np.testing.assert_array_equal(inc.added_mass_o[0], seed.added_mass_o[0])
    np.testing.assert_array_equal(inc.damping_o[0], seed.damping_o[0])
    assert not np.allclose(inc.damping_o[1], seed.damping_o[1])  # and at Fn 0.2 they act
    assert any("end terms included" in n for n in inc.notes)
    assert any("end_terms='seed'" in n for n in seed.notes)


def test_asymmetric_hull_with_zero_area_ends_is_closed_too():
    # a hull synthesised from particulars (fuller aft than forward, zero-area ends, LCG = LCB): its sections'
    # n_x ds dx integrate to 3.3 m², not 0, so with the seed's sums uniform pressure pushes it along x and the
    # surge grows like 1/ω² (beam seas: 0.35, 0.70 m/m at λ/L 40, 80); 'include' closes it (limits as on the S-175)
    p = engine.Particulars(L=100, B=15, d=6, Cb=0.6, Cw=0.75, xf=0.0, LCG=-2.0, KG=6, kxx=5.25, kyy=25, kzz=25)
    hull = engine.hull_from_particulars(p)
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 135.0, 90.0], wavelength_ratios=LONG)
    inc = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=16))
    seed = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=16, end_terms="seed"))
    assert any("do not close the body" in n for n in inc.notes)
    k0 = 2 * np.pi / (np.asarray(LONG) * inc.L)
    cb = _cos(inc.headings_deg)[None, :, None]
    X = inc.rao()
    assert np.all(np.abs(np.abs(X[..., 4]) / k0 - cb) < 0.015)
    surge_expect = cb * (inc.omega[None, None, :] / inc.omega_e) ** 2
    assert np.all(np.abs(np.abs(X[..., 0]) - surge_expect) < 0.02 * np.maximum(surge_expect, 0.05))
    s = np.abs(seed.rao()[0, 2, :, 0])
    assert s[0] > 0.2 and s[1] > 1.8 * s[0]  # the seed's sums: unbounded


def test_wigley_zero_area_ends_unchanged():
    # the modified Wigley closes at both ends (zero-area stations, fore-aft symmetric): 'include' adds nothing
    # but c33, c35 from the sections (84), so Fig. 6 (tests/test_fig6.py) does not move
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=0.2, headings_deg=[180.0, 120.0], wavelength_ratios=[0.8, 1.5])
    a = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12))
    b = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12, end_terms="seed"))
    for m in ("exact", "nsm", "stf"):
        np.testing.assert_array_equal(a.exciting(m), b.exciting(m))
        # c33 from Simpson over 21 stations vs the exact A_W: 1e-5 (60 stations, Fig. 6: 1e-8)
        np.testing.assert_allclose(a.rao(m), b.rao(m), rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(a.restoring[2, 2], b.restoring[2, 2], rtol=1e-4)
    np.testing.assert_array_equal(a.added_mass, b.added_mass)
    assert not any("end terms" in n for n in a.notes)


def _f3(u):
    """(sin u − u cos u)/u², with its series near 0 (no cancellation)."""
    u = np.asarray(u, float)
    small = np.abs(u) < 1e-3
    us = np.where(small, 1.0, u)
    return np.where(small, u / 3 - u**3 / 30, (np.sin(us) - us * np.cos(us)) / us**2)


def _sinc(u):
    return np.sinc(np.asarray(u, float) / np.pi)


def test_box_froude_krylov_equals_the_closed_body_pressure_integral():
    # source: analytic integration of ρ g ∬ φ0 n_j dS, φ0 of seed 001 (4), over the box's bottom, sides and
    # both end walls (x = ±L/2, n1 = ±1); h = L/2, b = B/2, a = k0 sinβ, ℓ = −k0 cosβ:
    #   surge: 2i sin(ℓh) C_y I0;  sway: −2i sin(ab) I0 · 2h sinc(ℓh)
    #   pitch: 2i sin(ℓh) C_y I1 (walls, z·n1) − e^{−k0 d} C_y J (bottom, −x n3)
    #   yaw:   −2 S_y I0 sin(ℓh) (walls, −y·n1) − 2i sin(ab) J I0 (sides, x n2)
    # with C_y = 2b sinc(ab), S_y = 2b² f(ab), J = 2i h² f(ℓh), f(u) = (sin u − u cos u)/u²,
    # I0 = ∫_0^d e^{−k0 z} dz, I1 = ∫_0^d z e^{−k0 z} dz.
    L, B, d = 10.0, 2.0, 0.5
    hull = engine.box_hull(L, B, d, n_sections=40, GM=0.5, kxx=0.7, kyy=2.5, kzz=2.5)
    lam = np.array([0.7, 1.5, 20.0])
    betas = np.array([180.0, 135.0, 60.0, 90.0])
    res = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=betas, wavelength_ratios=lam),
                             engine.StripOptions(n_panels=12))
    E = res.froude_krylov_about("O")[0] / (res.rho * res.g)  # (n_heading, n_wavelength, 6)
    k0 = (2 * np.pi / (lam * L))[None, :]
    be = np.radians(betas)[:, None]
    h, b = L / 2, B / 2
    a, ell = k0 * np.sin(be), -k0 * np.cos(be)
    I0 = (1 - np.exp(-k0 * d)) / k0
    I1 = (1 - (1 + k0 * d) * np.exp(-k0 * d)) / k0**2
    Cy, Sy, J = 2 * b * _sinc(a * b), 2 * b**2 * _f3(a * b), 2j * h**2 * _f3(ell * h)
    ref = {
        0: 2j * np.sin(ell * h) * Cy * I0,
        1: -2j * np.sin(a * b) * I0 * 2 * h * _sinc(ell * h),
        4: 2j * np.sin(ell * h) * Cy * I1 - np.exp(-k0 * d) * Cy * J,
        5: -2 * Sy * I0 * np.sin(ell * h) - 2j * np.sin(a * b) * J * I0,
    }
    for j, r in ref.items():
        # Simpson along x on 40 intervals: relative error ~(ℓ Δx)⁴/180 ≈ 1e-5 at λ/L 0.7
        np.testing.assert_allclose(E[..., j], r, rtol=1e-4, atol=1e-4 * np.abs(r).max(), err_msg=f"dof {j}")
    # the seed's sum has no end walls: its surge FK is zero on a box (n_x = 0 on every section)
    seed = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=135.0, wavelength_ratios=1.5),
                              engine.StripOptions(n_panels=12, end_terms="seed"))
    assert np.all(seed.froude_krylov_about("O")[..., 0] == 0)
    np.testing.assert_allclose(seed.froude_krylov_ends[0, 0, 0, 0], res.froude_krylov[0, 1, 1, 0], rtol=1e-4)


def test_closed_body_n1_terms_by_two_quadratures():
    # the section-area integrals of the closed-body n1 terms: by Gauss's theorem on the panels (production)
    # and by a fan of triangles, 4 × 4 Gauss each (sections.area_quadrature), on the S-175 (bulb and transom)
    from seasheet.engine.strip.sections import area_quadrature

    hull = engine.example_hull("s175")
    panels = hull.panels(30)
    sec = section_data(panels)
    lam = np.array([0.3, 1.0, 3.0, 40.0, 1e4])
    k0 = np.tile(2 * np.pi / (lam * 175.0), 4)
    beta = np.radians(np.repeat([180.0, 135.0, 90.0, 30.0], lam.size))
    a = exciting.froude_krylov_n1_closed(sec, k0, beta, 1025.0, 9.81)
    b = exciting._froude_krylov_n1_closed_fan(area_quadrature(panels), sec.wx, k0, beta, 1025.0, 9.81)
    assert np.all(np.abs(a - b) <= 1e-6 * np.abs(b).max(axis=0))
    # k0 → 0: ∬ x n1 dS → ∇ and ∬ x z n1 dS → ∇·OB of the same Simpson sums (E ≈ iℓ ρ g (…), ℓ = k0 head seas)
    kk, bb = np.array([1e-7]), np.array([np.pi])
    E = exciting.froude_krylov_n1_closed(sec, kk, bb, 1.0, 1.0) / (1j * kk[0])
    vol = np.sum(sec.area * sec.wx)
    assert E[0, 0].real == pytest.approx(vol, rel=1e-6)
    mz = area_quadrature(panels)
    oz = np.sum(2 * (mz.wq * mz.zq).sum(-1) * sec.wx)
    assert E[0, 1].real == pytest.approx(oz, rel=1e-6)
    assert oz / vol == pytest.approx(hull.hydrostatics().ob, rel=2e-3)  # Simpson on 41 stations vs the hull's


def test_box_long_waves_and_damping_sign():
    # a box's surge force is its end walls' alone: the seed's sums give no surge at all; with the end walls
    # the box follows the water like the S-175 (expected values as in test_s175_long_wave_limits)
    hull = engine.example_hull("box")
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 135.0, 90.0], wavelength_ratios=LONG)
    res = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=16))
    seed = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=16, end_terms="seed"))
    k0 = 2 * np.pi / (np.asarray(LONG) * res.L)
    cb = _cos(res.headings_deg)[None, :, None]
    X = res.rao()
    np.testing.assert_allclose(np.abs(X[..., 2]), 1.0, atol=0.005)
    assert np.all(np.abs(np.abs(X[..., 4]) / k0 - cb) < 0.015)
    surge_expect = cb * (res.omega[None, None, :] / res.omega_e) ** 2
    assert np.all(np.abs(np.abs(X[..., 0]) - surge_expect) < 0.02 * np.maximum(surge_expect, 0.05))
    assert np.all(np.abs(seed.rao()[..., 0]) < 1e-12)
    # with the transom terms the wave damping stays positive at speed over a sweep (the seed's sums do not:
    # b33 and b55 < 0 in 2 of the 108 conditions each)
    sweep = engine.Conditions(froude=[0.1, 0.2, 0.3], headings_deg=np.arange(0.0, 181.0, 30.0),
                              wavelength_ratios=[0.3, 0.5, 0.8, 1.2, 2.0, 3.0])
    d = np.diagonal(engine.solve_strip(hull, sweep, engine.StripOptions(n_panels=16)).damping, axis1=-2, axis2=-1)
    assert np.all(d[..., 1:] > 0) and np.all(d[..., 0] >= 0)


def test_transom_terms_match_salvesen_tuck_faltinsen():
    # source: Salvesen, Tuck & Faltinsen (1970, Trans. SNAME 78), transom terms with the aft section's 2D
    # a, b (x_A < 0) and seed 001's signs (n5 = −x n3, (16)): from the end term of the integration by parts (50)
    #   Δa33 = −(U/ω²) b^A                       Δb33 = U a^A
    #   Δa35 = (U/ω²) x_A b^A − (U²/ω²) a^A       Δb35 = −U x_A a^A − (U²/ω²) b^A
    #   Δa53 = (U/ω²) x_A b^A                      Δb53 = −U x_A a^A
    #   Δa55 = −(U/ω²) x_A² b^A + (U²/ω²) x_A a^A  Δb55 = U x_A² a^A + (U²/ω²) x_A b^A
    # and the lateral set with a22, b22 (n6 = +x n2: 66 as 55, 26 and 62 with the opposite sign of 35, 53).
    hull = engine.box_hull(10.0, 2.0, 0.5, n_sections=20, GM=0.5, kxx=0.7, kyy=2.5, kzz=2.5)
    cond = engine.Conditions(froude=0.2, headings_deg=[180.0, 150.0], wavelength_ratios=[0.8, 1.5])
    opt = dict(n_panels=12)
    inc = engine.solve_strip(hull, cond, engine.StripOptions(**opt))
    seed = engine.solve_strip(hull, cond, engine.StripOptions(**opt, end_terms="seed"))
    da, db = inc.added_mass_o - seed.added_mass_o, inc.damping_o - seed.damping_o
    panels = hull.panels(12)
    sec = section_data(panels)
    w = inc.omega_e.ravel()
    sol = solve_batch(panels, w**2 / inc.g)
    Q = radiation.section_coefficients(sol.phi, sec, inc.rho)[:, 0]  # aft station (x_A = −L/2)
    U, xA = float(inc.speed[0]), float(sec.x[0])
    shp = inc.shape
    for (j, k), m, sgn in (((2, 2), 2, 0), ((2, 4), 2, 1), ((4, 2), 2, 2), ((4, 4), 2, 3),
                           ((1, 1), 1, 0), ((1, 5), 1, -1), ((5, 1), 1, -2), ((5, 5), 1, 3)):
        A, Bd = Q[:, m, m].real, -w * Q[:, m, m].imag
        if abs(sgn) == 0:
            ea, eb = -U / w**2 * Bd, U * A
        elif abs(sgn) == 1:
            ea, eb = U / w**2 * xA * Bd - U**2 / w**2 * A, -U * xA * A - U**2 / w**2 * Bd
        elif abs(sgn) == 2:
            ea, eb = U / w**2 * xA * Bd, -U * xA * A
        else:
            ea, eb = -U / w**2 * xA**2 * Bd + U**2 / w**2 * xA * A, U * xA**2 * A + U**2 / w**2 * xA * Bd
        s = -1.0 if sgn < 0 else 1.0
        np.testing.assert_allclose(da[..., j, k], s * ea.reshape(shp), rtol=1e-9, atol=1e-9 * np.abs(ea).max())
        np.testing.assert_allclose(db[..., j, k], s * eb.reshape(shp), rtol=1e-9, atol=1e-9 * np.abs(eb).max())
    # surge: its 2D coefficient carries no x factor, so Δb11 = U a11^A like heave
    np.testing.assert_allclose(db[..., 0, 0], (U * Q[:, 0, 0].real).reshape(shp), rtol=1e-9, atol=1e-12)


def test_wigley_long_wave_residual_is_the_nx_measure():
    # item 2 of the follow-up: with seed 001's measure (n_x ds dx, zero-area end stations) ∬ x n1 dS ≈ 0.95 ∇
    # on the modified Wigley, so surge → 0.955 and, through the surge-pitch coupling, pitch/(k0 ζa) → 1.006.
    # The restoring/FK consistency (87) holds to 1e-4 already. The closed-body n1 terms ('closed') remove both.
    hull = engine.example_hull("modified-wigley")
    lam = np.array([80.0, 160.0])
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=lam)
    opt = dict(n_panels=16)
    k0 = 2 * np.pi / (lam * 2.0)
    d = engine.solve_strip(hull, cond, engine.StripOptions(**opt)).rao()[0, 0]
    c = engine.solve_strip(hull, cond, engine.StripOptions(**opt, end_terms="closed")).rao()[0, 0]
    assert np.all(np.abs(d[:, 4]) / k0 - 1 > 0.004) and np.all(np.abs(d[:, 0]) < 0.96)
    assert np.all(np.abs(np.abs(c[:, 4]) / k0 - 1) < 0.002)
    assert np.all(np.abs(np.abs(c[:, 0]) - 1) < 0.005)


def test_end_terms_option_is_validated():
    with pytest.raises(engine.InputError) as e:
        engine.StripOptions(end_terms="transom")
    assert e.value.problems[0].field == "end_terms"
    assert engine.StripOptions().end_terms == "include"
    hull = engine.example_hull("modified-wigley").with_sections(10)
    opt = engine.StripOptions(n_panels=8, end_terms="seed")
    res = engine.solve_strip(hull, engine.Conditions(froude=0.1, headings_deg=150.0, wavelength_ratios=1.0), opt)
    assert res.options == opt


# --- findings of the robustness sweep (docs/robustness.md, "Findings" 7 and 8) ----------------

def test_hull_section_spacing_is_kept_and_cosine_option_respaces():
    # robustness finding 8: solve_strip re-discretised a with_sections(n, "cosine") hull to the default "uniform"
    base = engine.example_hull("modified-wigley")
    c = engine.Conditions(froude=0.2, headings_deg=150.0, wavelength_ratios=[0.5, 1.0])
    opt = engine.StripOptions(n_panels=10)
    ru = engine.solve_strip(base.with_sections(12), c, opt)
    rc = engine.solve_strip(base.with_sections(12, "cosine"), c, opt)
    assert np.abs(rc.rao() - ru.rao()).max() > 1e-3
    ro = engine.solve_strip(base.with_sections(12), c, engine.StripOptions(n_panels=10, section_spacing="cosine"))
    np.testing.assert_allclose(ro.rao(), rc.rao(), rtol=1e-12, atol=1e-15)
    assert any("re-spaced" in n for n in ro.notes) and not any("re-spaced" in n for n in rc.notes)


def test_steady_force_nans_are_listed():
    # robustness finding 7: steady forces NaN where ω ≤ 0 (region III, solved since) or τ = 1/4, with no .failures entry
    hull = engine.example_hull("modified-wigley").with_sections(20)
    lam = [0.3, 1.0, 8 * math.pi * 0.3**2]  # region III; region I; τ = Uω/g = 1/4 exactly (λ/L = 8π Fn²)
    r = engine.solve_strip(hull, engine.Conditions(froude=0.3, headings_deg=0.0, wavelength_ratios=lam),
                           engine.StripOptions(n_panels=10))
    assert r.failures == [] and np.all(np.isfinite(r.rao()))
    st = r.steady()
    R = st.added_resistance
    listed = {i: why for i, why in st.failures}
    for i in map(tuple, np.argwhere(~np.isfinite(R))):
        assert "steady forces only" in listed[i]
    # region III (ω < 0) is solved since 1b4a498 (the conjugate flow at |ω|, heading β + π): finite, not listed
    assert np.isfinite(R[0, 0, 0]) and (0, 0, 0) not in listed and "1/4" in listed[(0, 0, 2)]
    assert (0, 0, 1) not in listed and np.isfinite(R[0, 0, 1])
    assert any(n.startswith("steady forces (exact, free)") for n in st.notes) and r.failures == []


def test_each_distinct_incident_wave_is_integrated_once():
    # issue 14: the panel integrals of the incident wave and the closed-body area integrals depend on (k0, k0 sin β)
    # only; speeds and the headings β, 180° − β where sin β has the same bits share one evaluation, with the
    # bits of each condition's own (the rows are compared bit for bit)
    hull = engine.example_hull("s175").with_sections(12)
    sec = section_data(hull.panels(10))
    k0 = np.tile(np.repeat([0.02, 0.05, 0.11], 5), 2)  # two "speeds": every wave twice
    beta = np.tile(np.radians([0.0, 30.0, 90.0, 150.0, 180.0]), 6)
    first, inv = exciting.distinct_waves(k0, beta)
    assert first.size <= k0.size // 2 and np.array_equal(np.stack([k0, k0 * np.sin(beta)])[:, first][:, inv],
                                                          np.stack([k0, k0 * np.sin(beta)]))
    shared = exciting.wave_integrals_by_condition(sec, k0, beta)(np.arange(k0.size))
    for i in range(k0.size):
        own = exciting._wave_panel_integrals(sec, k0[i:i + 1], beta[i:i + 1])
        assert all(np.array_equal(shared[key][i], own[key][0]) for key in own), i
        assert np.array_equal(exciting.froude_krylov_n1_closed(sec, k0, beta, 1025.0, 9.81)[i],
                              exciting.froude_krylov_n1_closed(sec, k0[i:i + 1], beta[i:i + 1], 1025.0, 9.81)[0]), i
