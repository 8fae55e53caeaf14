"""Froude-Krylov forms on the power-law waterline (2.4) (docs/formulas.md (F7)-(F13), issue 20).

References: mpmath quadrature (dps 30) of the incident-wave pressure over the waterline (2.4) centred at
the LCF, with the Smith factor at d·C_vp and the beam-wise integral over the breadth B, exactly the
assumptions (a)-(c) of docs/formulas.md section 4 with the rectangle (4.9) replaced by (2.4); the
hypergeometric closed forms (F8) evaluated by mpmath; the quasi-static limits X3 → 1 and
X5/(kζ_a) → i cos β (THEORY.md identities); and the rectangle forms for a box, where both coincide.
"""

import math
import sys
import warnings
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.formulas import froude_krylov as fk
from seasheet.engine.formulas import restoring as rest_mod


def solve(p, c, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        return engine.solve_formulas(p, c, **kw)


def mp_fk(k, beta, L, B, d, Cb, Cw, xf):
    """E3FK/(ρgζ'BL), E5FK/(ρgζ'BL²) in seed 000's frame by mpmath quadrature of the pressure.

    p0/(ρgζ') = e^{−k d C_vp}·e^{−ik(x cos β + y sin β)} on the waterline B̄_w(ξ) = 1 − (2|ξ|)^n,
    ξ = x̄ − x̄_f (x̄ from G); the y-integral over the breadth B (as (4.6)); E5 = −∫x f3 dx.
    """
    with mp.workdps(30):
        k, beta, L, B, d, Cb, Cw, xf = (mp.mpf(v) for v in (k, beta, L, B, d, Cb, Cw, xf))
        n = Cw / (1 - Cw)
        xfb = xf / L
        kl = k * L * mp.cos(beta)
        beam = mp.quad(lambda y: mp.exp(-1j * k * y * mp.sin(beta)), [-B / 2, 0, B / 2]) / B
        smith = mp.exp(-k * d * Cb / Cw)
        bw = lambda xi: 1 - (2 * abs(xi)) ** n  # noqa: E731  (2.4)
        pts = mp.linspace(-0.5, 0.5, 2 * int(abs(kl)) + 9)  # the kink at ξ = 0 is a node (odd count)
        e3 = mp.quad(lambda xi: bw(xi) * mp.exp(-1j * kl * (xi + xfb)), pts)
        e5 = -mp.quad(lambda xi: (xi + xfb) * bw(xi) * mp.exp(-1j * kl * (xi + xfb)), pts)
        return complex(smith * beam * e3), complex(smith * beam * e5)


CASES = [  # (C_w, x_f/L, β deg, λ/L): fine to full waterlines, both quadrature branches (n ≤ / > 500)
    (0.55, 0.0, 180.0, 0.5), (0.69333, 0.0, 180.0, 1.0), (0.69333, 0.0, 135.0, 0.2),
    (0.7103, -0.0249, 180.0, 1.5), (0.7103, -0.0249, 60.0, 3.0), (0.8, 0.02, 0.0, 0.7),
    (0.8, 0.02, 90.0, 1.0), (0.9, -0.01, 150.0, 40.0), (0.97, 0.0, 120.0, 0.3), (0.9985, 0.01, 180.0, 0.5),
]


@pytest.mark.parametrize("Cw, xfb, beta_deg, lam", CASES)
def test_power_law_fk_equals_mpmath_pressure_quadrature(Cw, xfb, beta_deg, lam):
    L, B, d = 100.0, 16.0, 6.0
    Cb = 0.9 * Cw
    k, beta = 2 * math.pi / (lam * L), math.radians(beta_deg)
    want3, want5 = mp_fk(k, beta, L, B, d, Cb, Cw, xfb * L)
    factors = fk.waterplane_factors(k, beta, L, B, d, Cb, Cw, xfb * L, "power-law", 1.0)
    got3, got5 = fk.froude_krylov(k, beta, L, B, d, Cb, Cw, xfb * L, factors=factors)
    assert abs(complex(got3) - want3) < 1e-12
    assert abs(complex(got5) - want5) < 1e-12


def test_solve_formulas_power_law_fk_against_mpmath_on_a_grid():
    # the whole (speed, heading, wavelength) grid through solve_formulas: GM_L not given and KG unknown,
    # so GM_L = BM_L of (2.4) and the moment scale (F13) is 1 (to round-off)
    # lcb at the LCF (LCG + x_f): the depth deficit where (F12) puts it, so (F14) adds nothing
    p = engine.Particulars(L=120.0, B=18.0, d=7.0, Cb=0.62, Cw=0.76, xf=-2.5, LCG=-1.0, kyy=30.0)
    heads, lams = [180.0, 135.0, 45.0], [0.4, 1.0, 2.5]
    r = solve(p, engine.Conditions(froude=[0.0, 0.1], headings_deg=heads, wavelength_ratios=lams), lcb=-3.5)
    assert r.waterplane == "power-law"
    assert r.fk_moment_scale == pytest.approx(1.0, abs=1e-14)
    e3, e5 = (np.broadcast_to(r.nondim(q), r.shape) for q in ("E3FK", "E5FK"))  # seed 000's frame, at G
    worst = 0.0
    for i, b in enumerate(heads):
        for j, lam in enumerate(lams):
            w3, w5 = mp_fk(2 * math.pi / (lam * p.L), math.radians(b), p.L, p.B, p.d, p.Cb, p.Cw, p.xf)
            for s in range(2):  # FK does not depend on speed
                worst = max(worst, abs(e3[s, i, j] - w3), abs(e5[s, i, j] - w5))
    assert worst < 1e-12


@pytest.mark.parametrize("n", [0.6, 2.2627, 9.0, 120.0, 400.0, 999.0])  # 999: the series branch (F9)
@pytest.mark.parametrize("a", [0.0, 0.3, 4.0, 25.0, -7.5, 60.0])
def test_moments_against_the_hypergeometric_closed_forms(n, a):
    # (F8): Re I_n(a) = 1F2((n+1)/2; 1/2, (n+3)/2; −a²/4)/(n+1),
    #       Im I_{n+1}(a) = a·1F2((n+3)/2; 3/2, (n+5)/2; −a²/4)/(n+3)
    re0, im1 = fk.power_law_moments(np.array([a]), n)
    with mp.workdps(40):
        z = -mp.mpf(a) ** 2 / 4
        c = mp.hyp1f2((n + 1) / 2, 0.5, (n + 3) / 2, z) / (n + 1)
        s = a * mp.hyp1f2((n + 3) / 2, 1.5, (n + 5) / 2, z) / (n + 3)
    assert abs(re0[0] - float(c)) < 1e-13
    assert abs(im1[0] - float(s)) < 1e-13


def test_series_branch_agrees_with_gauss_jacobi():
    # (F9) is used above JACOBI_MAX_N; both are valid at n = 300 and must agree there
    a = np.linspace(-40.0, 40.0, 81)
    q0, q1 = fk.power_law_moments(a, 300.0)
    s0, s1 = fk._series_moment(a, 300.0).real, fk._series_moment(a, 301.0).imag
    np.testing.assert_allclose(q0, s0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(q1, s1, rtol=0, atol=1e-15)
    assert fk.JACOBI_MAX_N < 300.0 * 2  # the branch switch lies above this overlap's n


def test_long_wave_limits_and_moment_scale():
    # (F7), (F11): H → C_w, M → κ·I_L/(BL³) (R4); (F13): the long-wave moment carries ∇·GM_L + A_W x_f²
    Cw = 0.75  # n = 3: I_L/(BL³) = 1/12 − 1/24 = 1/24
    h, m = fk.power_law_integrals(np.array([1e-6, -1e-6]), Cw)
    np.testing.assert_allclose(h, Cw, rtol=1e-11)
    np.testing.assert_allclose(m, np.array([1e-6, -1e-6]) / 24.0, rtol=1e-11)
    p = engine.Particulars(L=100.0, B=20.0, d=5.0, Cb=0.6, Cw=Cw, xf=-1.5, OG=1.0, GML=120.0, kyy=25.0)
    rest = rest_mod.restoring(p, 1025.0, 9.81)
    # by hand: s = ∇GM_L/(I_L) = 6000·120/(20·100³/24) = 720000/833333.3 = 0.864
    assert rest_mod.moment_scale(rest, p) == pytest.approx(0.864, rel=1e-14)
    lam = 4000.0
    r = solve(p, engine.Conditions(froude=0.0, headings_deg=[180.0, 135.0], wavelength_ratios=lam), rho=1025.0)
    assert r.fk_moment_scale == pytest.approx(0.864, rel=1e-14)
    k = 2 * math.pi / (lam * p.L)
    e5 = r.seed_frame["E5FK"][0, :, 0] / (1025.0 * 9.81)  # m³ per unit ζ' (seed frame)
    aw = Cw * p.L * p.B
    want_im = (6000.0 * 120.0 + aw * p.xf**2) * k * np.cos(np.radians([180.0, 135.0]))
    np.testing.assert_allclose(e5.imag, want_im, rtol=2e-3)  # O(kL) = 1.6e-3 corrections
    np.testing.assert_allclose(e5.real, -aw * p.xf, rtol=2e-3)


@pytest.mark.parametrize("LCG", [0.0, 1.3])
def test_box_gives_the_rectangle_numbers_to_round_off(LCG):
    # C_w = 1: the waterline (2.4) is the rectangle (4.9); GM_L = BM_L (G at the height of B), so s = 1
    p = engine.Particulars(L=10.0, B=2.0, d=0.5, Cb=1.0, Cw=1.0, Cm=1.0, xf=-LCG, LCG=LCG, OG=0.25,
                           GML=100.0 / 6.0, kyy=2.5)
    c = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 135.0, 90.0, 30.0],
                          wavelength_ratios=[0.3, 0.5, 1.0, 1.5, 3.0, 40.0])
    for ex in ("seed", "hold"):
        a = solve(p, c, extrapolation=ex)
        b = solve(p, c, extrapolation=ex, waterplane="rectangle")
        assert (a.waterplane, b.waterplane) == ("power-law", "rectangle")
        for name in ("E3FK", "E5FK", "E3S", "E5S", "rao_heave", "rao_pitch"):
            x, y = getattr(a, name), getattr(b, name)
            np.testing.assert_allclose(x, y, rtol=1e-13, atol=1e-13 * np.max(np.abs(y)), err_msg=name)


def test_parity_set_box_gives_the_rectangle_numbers_to_round_off():
    hull = engine.box_hull(10.0, 2.0, 0.5, n_sections=20, OG=0.25, kyy=2.5)  # as in scripts/parity_study.py
    c = engine.Conditions(froude=[0.0, 0.15], headings_deg=[180.0, 135.0], wavelength_ratios=[0.5, 1.0, 1.5, 4.0])
    a, b = solve(hull, c), solve(hull, c, waterplane="rectangle")
    assert a.fk_moment_scale == pytest.approx(1.0, abs=1e-12)  # the hull's GM_L is its BM_L
    for name in ("E3FK", "E5FK", "rao_heave", "rao_pitch"):
        x, y = getattr(a, name), getattr(b, name)
        np.testing.assert_allclose(x, y, rtol=1e-11, atol=1e-11 * np.max(np.abs(y)), err_msg=name)


def _parity_hulls():
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    try:
        import parity_study
    finally:
        sys.path.pop(0)
    return parity_study.hulls(20)


HEADS = [180.0, 150.0, 135.0, 120.0]


def quasi_static_errors(hull_or_p, lam=40.0, **kw):
    """max |X3 − 1| and max |X5/(kζ_a) − i cos β|/|cos β| over HEADS, Fn 0, extrapolation 'hold'."""
    L = (hull_or_p.particulars if hasattr(hull_or_p, "particulars") else hull_or_p).L
    r = solve(hull_or_p, engine.Conditions(froude=0.0, headings_deg=HEADS, wavelength_ratios=lam), extrapolation="hold",
              **kw)
    k = 2 * math.pi / (lam * L)
    cb = np.cos(np.radians(HEADS))
    e3 = np.abs(r.rao_heave[0, :, 0] - 1.0).max()
    e5 = (np.abs(r.rao_pitch[0, :, 0] / k - 1j * cb) / np.abs(cb)).max()
    return float(e3), float(e5)


def test_quasi_static_limits_for_every_hull_of_the_parity_set():
    # THEORY.md: X3 → 1, X5/(kζ_a) → i cos β (engine frame) in long waves; issue 20 asks 1 % at λ/L 40.
    # Measured (docs/formulas.md section 6): 0.3-0.7 % in X3, 0.1-0.5 % in X5 for the ten hulls with
    # x_f = 0, 0.5-0.6 % and 0.4-0.7 % for the S-175 (x_f = −4.36 m), whose pitch needs both completions
    # of section 6: the Smith factor's depth deficit at the LCB (F14) and E5S's heave force at the LCF
    # (4.11'); the rectangle (4.9) gave 77-99 % of the pitch limit for the ships (77 % for the Wigleys).
    for name, hull in _parity_hulls().items():
        e3, e5 = quasi_static_errors(hull)
        assert e3 < 0.01, (name, e3)
        assert e5 < 0.01, (name, e5)


def test_quasi_static_pitch_of_the_s175_needs_both_lever_completions():
    # The S-175 is the parity hull with the LCF away from G. Without either completion of docs/formulas.md
    # section 6 its pitch misses the limit by a term of order k·x_f that does not vanish relative to X5:
    # measured 3.2-6.0 % with neither, 1.6-3.2 % with the deficit at the LCB only (scattering_lever
    # 'printed'), 2.7-4.6 % with E5S's lever only (lcb at the LCF, LCG + x_f, where (F12) puts the deficit).
    hull = _parity_hulls()["S-175 (ITTC offsets)"]
    p = hull.particulars
    lcf = p.LCG + p.xf
    assert p.xf < -4.0  # the lever this test is about
    for kw in (dict(scattering_lever="printed"), dict(lcb=lcf), dict(scattering_lever="printed", lcb=lcf)):
        assert quasi_static_errors(hull, **kw)[1] > 0.01, kw
    # with both, what is left is of order k: halving k (λ/L 40 → 80) halves it; with neither it stays
    e40, e80 = quasi_static_errors(hull)[1], quasi_static_errors(hull, lam=80.0)[1]
    assert e80 < 0.6 * e40
    old40 = quasi_static_errors(hull, scattering_lever="printed", lcb=lcf)[1]
    old80 = quasi_static_errors(hull, lam=80.0, scattering_lever="printed", lcb=lcf)[1]
    assert old80 > 0.9 * old40
    # the same particulars with the LCF at G need neither (both completions vanish with x_f = 0)
    from dataclasses import replace
    q = replace(p, xf=0.0)
    assert quasi_static_errors(q)[1] == pytest.approx(quasi_static_errors(q, scattering_lever="printed")[1], rel=1e-12)
    assert quasi_static_errors(q)[1] < 0.01


def test_smith_deficit_acts_at_the_centre_of_buoyancy():
    # docs/formulas.md (F14): ΔE5FK = −k d C_vp (x_f − x_BG)·E3FK, x_BG = LCB − LCG (0 at rest, the default).
    # Reference: the long-wave moment balance about G, to first order in k (seed 000's frame, per ζ' at G):
    # E5FK − C53 − C55·(ik cos β) = ρgk∇·(x_G − x_B)·... = 0 for a hull at rest (the deficit and the heave
    # inertia ω²M = ρgk∇ act on one vertical), but ρgk∇·x_f with the deficit at the LCF (lcb = LCF).
    p = engine.Particulars(L=100.0, B=20.0, d=5.0, Cb=0.6, Cw=0.75, xf=-1.5, LCG=0.8, OG=1.0, GML=120.0, kyy=25.0)
    rho, g = 1025.0, engine.constants.G
    lam = 4000.0  # kL = 1.6e-3
    k = 2 * math.pi / (lam * p.L)
    heads = [180.0, 135.0]
    c = engine.Conditions(froude=0.0, headings_deg=heads, wavelength_ratios=lam)
    at_rest, at_lcf = solve(p, c, rho=rho), solve(p, c, rho=rho, lcb=p.LCG + p.xf)
    assert at_rest.lcb == p.LCG and at_lcf.lcb == p.LCG + p.xf
    assert any("(F14)" in a for a in at_rest.assumptions)
    assert not any("(F14)" in a for a in at_lcf.assumptions)
    vol = p.Cb * p.L * p.B * p.d
    rest = at_rest.restoring
    ikc = 1j * k * np.cos(np.radians(heads))
    unit = rho * g * k * vol * p.xf  # the old residual, ρgk∇x_f
    for r, want in ((at_rest, 0.0), (at_lcf, 1.0)):
        e5 = r.seed_frame["E5FK"][0, :, 0]
        resid = (e5 - rest.C53 - rest.C55 * ikc) / unit
        np.testing.assert_allclose(resid.real, want, atol=2e-2)  # O(kL, kd) = 1e-2 remainders
    # exactly (F14) between the two, with E3FK unchanged
    d = at_rest.seed_frame["E5FK"] - at_lcf.seed_frame["E5FK"]
    want = -k * p.d * (p.Cb / p.Cw) * p.xf * at_rest.seed_frame["E3FK"]
    np.testing.assert_allclose(d, want, rtol=1e-12)
    np.testing.assert_array_equal(at_rest.E3FK, at_lcf.E3FK)
    # x_f = 0 with LCB = LCG: nothing moves
    q = engine.Particulars(L=100.0, B=20.0, d=5.0, Cb=0.6, Cw=0.75, xf=0.0, OG=1.0, GML=120.0, kyy=25.0)
    cq = engine.Conditions(froude=0.0, headings_deg=heads, wavelength_ratios=[0.7, 1.0])
    np.testing.assert_array_equal(solve(q, cq).E5FK, solve(q, cq, lcb=0.0).E5FK)
    # lcb is validated
    for bad in (float("nan"), 60.0, "aft"):
        with pytest.raises(engine.InputError) as err:
            engine.solve_formulas(p, c, lcb=bad)
        assert [e[0] for e in err.value.problems] == ["lcb"]


def test_scattering_lever_puts_e5s_heave_force_at_the_lcf():
    # docs/formulas.md (4.11'): E5S = E5S_F − x_f·E3S, E5S_F the moment about the LCF with f_Re5, f_Im5.
    # References: (a) translating the hull's waterline by x_f translates its force distribution, so the
    # moment about the LCF, E5S + x_f·E3S, is the x_f = 0 hull's E5S times the phase e^{−ik̄_l x̄_f} of the
    # shift (exact, every λ/L); (b) (4.11) as printed differs from it by the lever term with f5 in place of
    # f3: in long waves x_f·[(f_Im5 − f_Re3)π/8 − i(f_Re5 − f_Im3)]·ρgkB²LC_w, an order-k moment.
    base = dict(L=100.0, B=16.0, d=6.0, Cb=0.6, Cw=0.75, OG=0.5, GML=150.0, kyy=25.0)
    p, p0 = engine.Particulars(xf=-1.5, **base), engine.Particulars(xf=0.0, **base)
    rho, g = 1025.0, engine.constants.G
    heads, lams = [180.0, 135.0, 60.0], [0.7, 1.0, 1.5, 40.0, 80.0]
    c = engine.Conditions(froude=[0.0, 0.15], headings_deg=heads, wavelength_ratios=lams)
    new, old, zero = (solve(q, c, rho=rho, extrapolation="hold", scattering_lever=lv)
                      for q, lv in ((p, "heave"), (p, "printed"), (p0, "heave")))
    k = 2 * np.pi / (np.array(lams) * p.L)
    kl = k * p.L * np.cos(np.radians(heads))[:, None]  # (n_heading, n_wl)
    e3, e5 = new.seed_frame["E3S"], new.seed_frame["E5S"]
    want = zero.seed_frame["E5S"] * np.exp(-1j * kl * p.xf / p.L)
    np.testing.assert_allclose(e5 + p.xf * e3, want, rtol=1e-12, atol=1e-12 * np.abs(want).max())
    np.testing.assert_array_equal(new.seed_frame["E3S"], old.seed_frame["E3S"])  # (4.10) as printed either way
    # (b) at λ/L 40 and 80, Fn 0, β 180°; (4.12) held at λ/L 1.5: f_Re3 1.25, f_Im3 0.465, f_Re5 0.24,
    # f_Im5 1.34 (by hand), so the printed lever's excess is x_f·(0.0353 + 0.225i)·ρgkB²LC_w
    lever = (old.seed_frame["E5S"] - e5)[0, 0, 3:] / (rho * g * k[3:] * p.B**2 * p.L * p.Cw * p.xf)
    np.testing.assert_allclose(lever, 0.09 * np.pi / 8 + 0.225j, rtol=0.02)  # O(kB) = 1e-2 remainders
    # the same for x_f = 0
    z_old = solve(p0, c, rho=rho, extrapolation="hold", scattering_lever="printed")
    np.testing.assert_array_equal(z_old.seed_frame["E5S"], zero.seed_frame["E5S"])
    # validated and recorded
    with pytest.raises(engine.InputError) as err:
        engine.solve_formulas(p, c, scattering_lever="lcf")
    assert [e[0] for e in err.value.problems] == ["scattering_lever"]
    assert new.scattering_lever == "heave" and any("(4.11')" in a for a in new.assumptions)
    assert not any("(4.11')" in a for a in zero.assumptions + old.assumptions)
    assert new.to_xarray(added_resistance=False).attrs["scattering_lever"] == "heave"


def test_waterplane_is_validated_and_recorded():
    p = engine.Particulars(L=100.0, B=16.0, d=6.0, Cb=0.6, Cw=0.75, kyy=25.0)
    c = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1.0)
    for bad in ("ellipse", None, 1):
        with pytest.raises(engine.InputError) as err:
            engine.solve_formulas(p, c, waterplane=bad)
        assert [q[0] for q in err.value.problems] == ["waterplane"]
        assert "power-law" in str(err.value) and "rectangle" in str(err.value)
    r = solve(p, c)
    assert any("power-law waterline (2.4)" in a for a in r.assumptions)
    ds = r.to_xarray(added_resistance=False)
    assert ds.attrs["waterplane"] == "power-law"
    r2 = solve(p, c, waterplane="rectangle")
    assert any("rectangle (4.9)" in a for a in r2.assumptions) and r2.fk_moment_scale == 1.0
    # E3S, E5S keep seed 000's rectangle (4.9) either way; the FK forms differ
    np.testing.assert_array_equal(r.E3S, r2.E3S)
    np.testing.assert_array_equal(r.E5S, r2.E5S)
    assert abs(r.E3FK - r2.E3FK).max() > 0.01 * abs(r2.E3FK).max()
