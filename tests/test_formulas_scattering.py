"""Seed 000 section 4: E3S (4.10), E5S (4.11), corrections (4.12), beam-sea E3S (4.15); the FK forms."""

import math
import warnings

import mpmath as mp
import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.formulas import froude_krylov as fk
from seasheet.engine.formulas import scattering as sc

# a Wigley-like hull with the LCF off G, to exercise the phase e^{-i k̄_l x̄_f} (seed 000 (4.10))
HULL = dict(L=2.0, B=0.3, d=0.125, Cb=0.56073, Cw=0.69333, xf=0.03, OG=0.0404, LCG=0.0, GML=2.05199, kyy=0.496)


def solve(p, c, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        return engine.solve_formulas(p, c, **kw)


def test_corrections_4_12_by_hand():
    # by hand at λ/L = 1: 0.48 + 0.53 = 1.01; 0.13 + 0.27 = 0.40; -0.08 + 0.36 = 0.28; 0.52 + 0.56 = 1.08
    assert sc.f_scattering(1.0) == pytest.approx((1.01, 0.40, 0.28, 1.08), rel=1e-14)
    # at λ/L = 0.5: 0.77, 0.335, 0.32, 0.82
    assert sc.f_scattering(0.5) == pytest.approx((0.77, 0.335, 0.32, 0.82), rel=1e-14)


def _seed_e3s_e5s(L, B, d, Cb, Cw, xf, lam_L, beta_deg, Fn, g):
    """(4.10), (4.11) exactly as printed (sin and cos, no rewriting), mpmath dps=30."""
    mp.mp.dps = 30
    L, B, d, Cb, Cw, xf, lam_L, Fn, g = (mp.mpf(v) for v in (L, B, d, Cb, Cw, xf, lam_L, Fn, g))
    beta = mp.radians(beta_deg)
    k = 2 * mp.pi / (lam_L * L)
    w = mp.sqrt(g * k)
    we = abs(w - k * Fn * mp.sqrt(g * L) * mp.cos(beta))
    kl, kw = k * L * mp.cos(beta), k * B * mp.sin(beta)
    xfb = xf / L
    Sw = 2 / kw * mp.sin(kw / 2) if kw != 0 else mp.mpf(1)
    fr3, fi3 = mp.mpf("0.48") * lam_L + mp.mpf("0.53"), mp.mpf("0.13") * lam_L + mp.mpf("0.27")
    fr5, fi5 = mp.mpf("-0.08") * lam_L + mp.mpf("0.36"), mp.mpf("0.52") * lam_L + mp.mpf("0.56")
    ph = mp.exp(-1j * kl * xfb - k * d * Cb / Cw)
    e3 = -(we / w) * k * B * (fr3 * mp.pi / 8 - 1j * fi3) * ph * Sw * (2 / kl * mp.sin(Cw * kl / 2))
    br = 1 / kl * ((2 / kl + 2j * xfb) * mp.sin(Cw * kl / 2) - Cw * mp.cos(Cw * kl / 2))
    e5 = -(we / w) * k * B * (1j * fi5 * mp.pi / 8 + fr5) * ph * Sw * br
    # (4.11'): the bracket's lever term (2i x̄_f/k̄_l)·sin(C_w k̄_l/2) taken out of the f5-corrected moment
    # and the heave force (4.10) put at the LCF instead: E5S = E5S_F − x̄_f·E3S
    lever = -(we / w) * k * B * (1j * fi5 * mp.pi / 8 + fr5) * ph * Sw * (2j * xfb / kl * mp.sin(Cw * kl / 2))
    e5_heave = e5 - lever - xfb * e3
    return complex(e3), complex(e5), complex(e5_heave)


@pytest.mark.parametrize("beta_deg, lam_L, Fn", [(180.0, 1.0, 0.15), (135.0, 1.2, 0.15), (150.0, 0.7, 0.0), (30.0, 1.5, 0.1)])
def test_e3s_e5s_against_the_printed_equations(beta_deg, lam_L, Fn):
    p = engine.Particulars(**HULL)
    c = engine.Conditions(froude=Fn, headings_deg=beta_deg, wavelength_ratios=lam_L)
    r = solve(p, c, scattering_lever="printed")
    e3, e5, e5_heave = _seed_e3s_e5s(2.0, 0.3, 0.125, 0.56073, 0.69333, 0.03, lam_L, beta_deg, Fn, engine.constants.G)
    # the default (docs/formulas.md (4.11')): E3S as printed, E5S's lever term with (4.10)'s corrections
    d = solve(p, c)
    assert d.scattering_lever == "heave" and r.scattering_lever == "printed"
    assert complex(d.nondim("E3S")[0, 0, 0]) == pytest.approx(e3, rel=1e-12)
    assert complex(d.nondim("E5S")[0, 0, 0]) == pytest.approx(e5_heave, rel=1e-12)
    assert abs(e5_heave - e5) > 1e-3 * abs(e5)  # x̄_f = 0.015: the two differ
    assert complex(r.nondim("E3S")[0, 0, 0]) == pytest.approx(e3, rel=1e-12)
    assert complex(r.nondim("E5S")[0, 0, 0]) == pytest.approx(e5, rel=1e-12)
    # dimensional: E3S = (E3S/ρgζBL)·ρgBL in seed 000's frame; with LCG = 0 the engine value is the same
    assert complex(r.E3S[0, 0, 0]) == pytest.approx(e3 * r.rho * r.g * 0.3 * 2.0, rel=1e-12)
    assert complex(r.E5S[0, 0, 0]) == pytest.approx(e5 * r.rho * r.g * 0.3 * 4.0, rel=1e-12)


def test_head_sea_worked_numbers():
    # modified-Wigley-like hull, Fn 0.15, β 180°, λ/L 1 (by hand, then mpmath dps=30 above):
    # k = π = 3.14159 1/m, ω = 5.5505 rad/s, ω_e = ω + kU = 5.5505 + 3.14159·0.15·4.4287 = 7.6375
    # ω_e/ω = 1.37600; kB = 0.94248; e^{-kdC_vp} = e^{-0.31757} = 0.72787; k̄_l = -2π
    e3, e5, _ = _seed_e3s_e5s(2.0, 0.3, 0.125, 0.56073, 0.69333, 0.0, 1.0, 180.0, 0.15, engine.constants.G)
    g = engine.constants.G
    we_w = 1 + math.pi * 0.15 * math.sqrt(2 * g) / math.sqrt(g * math.pi)
    assert we_w == pytest.approx(1.37600, abs=1e-5)
    # (2/k̄_l) sin(C_w k̄_l/2) at k̄_l = -2π: (1/π) sin(0.69333π) = 0.82115/π = 0.26138; real/imag split by (4.12)
    h = 1 / math.pi * math.sin(0.69333 * math.pi)
    assert h == pytest.approx(0.26138, abs=1e-5)
    ref3 = -we_w * math.pi * 0.3 * (1.01 * math.pi / 8 - 0.40j) * math.exp(-math.pi * 0.125 * 0.56073 / 0.69333) * h
    assert e3 == pytest.approx(ref3, rel=1e-12)


def test_beam_and_long_wave_limits_of_the_brackets():
    # β = 90°: k̄_l = 0, the brackets of (4.10), (4.11) tend to C_w and i x̄_f C_w (limits by hand)
    assert fk.rect_heave_integral(0.0, 0.7) == pytest.approx(0.7, rel=1e-15)
    assert complex(fk.rect_pitch_bracket(0.0, 0.7, 0.02)) == pytest.approx(0.014j, rel=1e-15)
    # small k̄_l: the series branch of j1 meets the closed form (both sides of the switch at |t| = 1e-2)
    # reference by mpmath dps=30 (double precision loses digits to cancellation there); limit C_w³k̄_l/12
    mp.mp.dps = 30
    for kl in (0.0285, 0.02857, 0.0286, 0.05, 1e-6):
        t = mp.mpf("0.35") * kl
        exact = (2 / mp.mpf(kl) ** 2) * mp.sin(t) - (mp.mpf("0.7") / kl) * mp.cos(t)  # (4.11)'s real bracket
        assert complex(fk.rect_pitch_bracket(kl, 0.7, 0.0)).real == pytest.approx(float(exact), rel=1e-13)
    assert complex(fk.rect_pitch_bracket(1e-6, 0.7, 0.0)).real == pytest.approx(0.7**3 * 1e-6 / 12, rel=1e-9)
    for kl in (-2 * math.pi, 0.3, 9.0):
        c, x = mp.mpf("0.7"), mp.mpf("0.02")
        br = 1 / mp.mpf(kl) * ((2 / mp.mpf(kl) + 2j * x) * mp.sin(c * kl / 2) - c * mp.cos(c * kl / 2))
        assert complex(fk.rect_pitch_bracket(kl, 0.7, 0.02)) == pytest.approx(complex(br), rel=1e-13)


def test_bare_relative_motion_form_4_7():
    # corrected=False: every f of (4.12) equal to 1, the last line of (4.7) with the rectangle (4.9)
    k, beta = np.array(math.pi), math.pi
    e3, _ = sc.scattering(k, 1.0, beta, 1.0, 2.0, 0.3, 0.125, 0.56073, 0.69333, 0.0, corrected=False)
    ref = -k * 0.3 * (math.pi / 8 - 1j) * math.exp(-k * 0.125 * 0.56073 / 0.69333) * (1 / math.pi) * math.sin(0.69333 * math.pi)
    assert complex(e3) == pytest.approx(complex(ref), rel=1e-13)


def test_beam_sea_4_15_by_hand_and_fed_by_formula_values():
    # (4.15) with given K A33/(ρBL) = 0.5, K B33/(ρBLω_e) = 0.2, kB = 1, kd = 0.4, C_vp = 0.8:
    # (2 sin 0.5) = 0.958851; -1.1 e^{-0.32}·0.5 = -0.399383; e^{0.5·0.4·0.64}·0.2 = e^{0.128}·0.2 = 0.227313
    got = complex(sc.scattering_beam_sea(1.0 / 0.3, 0.5, 0.2, 0.3, 0.4 * 0.3, 0.8))
    sw = 2 * math.sin(0.5)
    assert sw == pytest.approx(0.958851, abs=1e-6)
    ref = sw * (-1.1 * math.exp(-0.32) * 0.5 + 1j * math.exp(0.128) * 0.2)
    assert got == pytest.approx(ref, rel=1e-13)
    assert ref.real == pytest.approx(-0.958851 * 0.399383, abs=1e-6)
    # the result's E3S_beam is (4.15) fed by the formula A33, B33 at β = 90°
    p = engine.Particulars(**HULL)
    r = solve(p, engine.Conditions(froude=0.0, headings_deg=90.0, wavelength_ratios=1.0))
    k = 2 * math.pi / 2.0
    fed = sc.scattering_beam_sea(k, r.nondim("KA33")[0, 0, 0], r.nondim("KB33")[0, 0, 0], 0.3, 0.125, 0.56073 / 0.69333)
    assert complex(r.E3S_beam[0, 0, 0]) == pytest.approx(complex(fed) * r.rho * r.g * 0.6, rel=1e-13)
    # the unfitted form (4.14) reduces to -(2/kB) sin(kB/2)·(KA33 - i KB33) at d_e = 0
    u = complex(sc.scattering_beam_sea_uncorrected(1.0 / 0.3, 0.5, 0.2, 0.3, 0.0))
    assert u == pytest.approx(-sw * (0.5 - 0.2j), rel=1e-13)


def test_scattering_range_warning_4_12():
    p = engine.Particulars(**HULL)
    with pytest.warns(engine.RangeWarning) as rec:
        engine.solve_formulas(p, engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=[1.0, 2.0]))
    assert any("(4.12)" in str(w.message) for w in rec)


def test_convention_conversion_with_lcg_offset():
    # moving G forward by LCG multiplies every complex engine value by e^{-i k LCG cos β}
    # (docs/formulas.md (C3)): the seed-frame values depend on x_f = LCF - LCG only.
    base = dict(HULL, LCG=0.0, xf=0.0)
    shifted = dict(HULL, LCG=0.1, xf=0.0)
    c = engine.Conditions(froude=0.1, headings_deg=[135.0, 180.0], wavelength_ratios=[0.8, 1.2])
    r0, r1 = solve(engine.Particulars(**base), c), solve(engine.Particulars(**shifted), c)
    k = 2 * np.pi / (np.asarray(c.wavelength_ratios) * 2.0)
    ph = np.exp(-1j * k[None, None, :] * 0.1 * np.cos(np.deg2rad(c.headings_deg))[None, :, None])
    for name in ("E3S", "E5S", "E3FK", "E5FK", "rao_heave", "rao_pitch"):
        np.testing.assert_allclose(getattr(r1, name), getattr(r0, name) * ph, rtol=1e-13)
    for name in ("E3S", "E5S", "E3FK", "E5FK"):  # seed 000's own frame (phase at G): unchanged
        np.testing.assert_allclose(r1.nondim(name), r0.nondim(name), rtol=1e-13)


def _time_domain_relative_motion(L, B, d, Cb, Cw, xf, lam_L, beta_deg, Fn, g, t, rho, lever="printed"):
    """Relative-motion heave force and pitch moment (seed 000 (4.5) before any complex algebra), by quadrature.

    Seed 000's frame: x from G, z up, upward elevation ζ_a cos(ωt − k x_e cos β) in the earth frame with
    ζ_a = 1 m. In the ship frame (x_e = x + U t) the upward fluid velocity at the depth d·C_vp is
    w(x, t) = −ω e^{−k d C_vp} sin(ω_e t − k x cos β), with ω_e = ω − kU cos β SIGNED (seed 001 (3)), and
    its rate of change seen by the section is ∂w/∂t. Force per length a'·∂w/∂t + b'·w with (4.6)'s
    a' = ρB²π/8, b' = ρB²|ω_e| (d_e = 0 for the damping) on the rectangle (4.9), times the beam-wise
    factor (2/k̄_w) sin(k̄_w/2); E3 = ∫f dx, E5 = −∫x f dx. The corrections (4.12) scale a' and b'
    (f_Re3, f_Im3 for heave; f_Im5, f_Re5 for pitch). Gauss-Legendre, 200 nodes, on the rectangle.
    ``lever="printed"``: E5 = −∫x f5 dx, (4.11) as printed; ``"heave"`` (4.11'): the heave force density f3
    acts at the LCF and f5 carries the moment about it, E5 = −∫(x − x_f) f5 dx − x_f ∫f3 dx.
    """
    k = 2 * math.pi / (lam_L * L)
    w = math.sqrt(g * k)
    beta = math.radians(beta_deg)
    we = w - k * Fn * math.sqrt(g * L) * math.cos(beta)
    fr3, fi3, fr5, fi5 = 0.48 * lam_L + 0.53, 0.13 * lam_L + 0.27, -0.08 * lam_L + 0.36, 0.52 * lam_L + 0.56
    kw = k * B * math.sin(beta)
    sw = 1.0 if kw == 0 else 2 / kw * math.sin(kw / 2)
    xg, wg = np.polynomial.legendre.leggauss(200)
    x = xf + 0.5 * Cw * L * xg  # rectangle of length C_w L centred at the LCF (x from G)
    wx = 0.5 * Cw * L * wg
    amp = w * math.exp(-k * d * Cb / Cw) * sw
    phase = we * t - k * x * math.cos(beta)
    vel = -amp * np.sin(phase)  # w(x, t)
    acc = -amp * we * np.cos(phase)  # ∂w/∂t in the ship frame
    a_, b_ = rho * B**2 * math.pi / 8, rho * B**2 * abs(we)
    f3 = (fr3 * a_ * acc + fi3 * b_ * vel)
    f5 = (fi5 * a_ * acc + fr5 * b_ * vel)
    if lever == "heave":
        return float(np.sum(wx * f3)), float(-np.sum(wx * (x - xf) * f5) - xf * np.sum(wx * f3)), we
    return float(np.sum(wx * f3)), float(-np.sum(wx * x * f5)), we


@pytest.mark.parametrize("lever", ["heave", "printed"])
@pytest.mark.parametrize("beta_deg, lam_L", [(0.0, 0.4), (30.0, 0.4), (0.0, 1.2), (180.0, 0.8)])
def test_scattering_time_history_matches_relative_motion_in_every_region(beta_deg, lam_L, lever):
    # Fn 0.3: β 0° and 30° at λ/L 0.4 are in region III (the ship overtakes the waves, ω_e < 0, seed 001
    # Note 1); λ/L 1.2 following and 0.8 head are not. Re[E e^{iω_e t}] with the result's complex E and
    # the SIGNED ω_e must equal the time-domain relative-motion force at every t. With |ω_e| in the
    # time factor (the first version) the region-III added-mass part had the wrong sign.
    p = engine.Particulars(L=100.0, B=16.0, d=6.0, Cb=0.6, Cw=0.75, xf=-1.5, OG=0.5, GML=150.0, kyy=25.0)
    g, rho = engine.constants.G, 1025.0
    r = solve(p, engine.Conditions(froude=0.3, headings_deg=beta_deg, wavelength_ratios=lam_L), rho=rho,
              scattering_lever=lever)
    e3 = complex(r.nondim("E3S")[0, 0, 0]) * rho * g * 16.0 * 100.0  # seed 000's frame, per ζ_a = 1 m
    e5 = complex(r.nondim("E5S")[0, 0, 0]) * rho * g * 16.0 * 100.0**2
    _, _, we = _time_domain_relative_motion(100.0, 16.0, 6.0, 0.6, 0.75, -1.5, lam_L, beta_deg, 0.3, g, 0.0, rho)
    assert float(r.omega_e[0, 0, 0]) == pytest.approx(we, rel=1e-12)  # signed, as the strip engine's
    assert (we < 0) == (lam_L == 0.4)
    for t in np.linspace(0.0, 2 * math.pi / abs(we), 7):
        f3, m5, _ = _time_domain_relative_motion(100.0, 16.0, 6.0, 0.6, 0.75, -1.5, lam_L, beta_deg, 0.3, g, t, rho,
                                                  lever)
        scale3, scale5 = abs(e3), abs(e5)
        assert (e3 * np.exp(1j * we * t)).real == pytest.approx(f3, abs=1e-9 * scale3)
        assert (e5 * np.exp(1j * we * t)).real == pytest.approx(m5, abs=1e-9 * scale5)
