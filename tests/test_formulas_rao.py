"""Formula-side restoring and RAO (docs/formulas.md (R1)-(R5), (M1)-(M3))."""

import math
import warnings

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.formulas import rao as rao_mod
from seasheet.engine.formulas import restoring as rest_mod

WIGLEY = dict(L=2.0, B=0.3, d=0.125, Cb=0.56073, Cw=0.69333, xf=0.0, OG=0.0404, GML=2.05199, kyy=0.496)


def solve(p, c, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        return engine.solve_formulas(p, c, **kw)


def test_restoring_by_hand():
    # C33 = ρgA_W, C35 = C53 = -ρgA_W x_f, C55 = ρg∇GM_L + ρgA_W x_f² (seed 001 (88), (103) at G)
    p = engine.Particulars(L=100.0, B=20.0, d=5.0, Cb=0.6, Cw=0.75, xf=-1.5, OG=1.0, GML=120.0, kyy=25.0)
    r = rest_mod.restoring(p, 1025.0, 9.81)
    aw, vol = 0.75 * 2000.0, 0.6 * 10000.0  # Cw·L·B = 1500 m², Cb·L·B·d = 6000 m³
    assert r.C33 == pytest.approx(1025 * 9.81 * aw, rel=1e-15)
    assert r.C35 == r.C53 == pytest.approx(1025 * 9.81 * aw * 1.5, rel=1e-15)
    assert r.C55 == pytest.approx(1025 * 9.81 * (vol * 120 + aw * 2.25), rel=1e-15)
    assert r.assumptions == ()


def test_power_law_inertia_and_estimated_gml():
    # I_L/(BL³) = 1/12 - 1/(4(n+3)); C_w = 0.75 → n = 3 → 1/12 - 1/24 = 1/24; box C_w = 1 → 1/12
    assert rest_mod.inertia_power_law(0.75) == pytest.approx(1 / 24, rel=1e-15)
    assert rest_mod.inertia_power_law(1.0) == pytest.approx(1 / 12, rel=1e-15)
    # Morrish KB = d(5/6 - C_b/(3C_w)): box → d/2
    assert rest_mod.kb_morrish(2.0, 1.0, 1.0) == pytest.approx(1.0, rel=1e-15)
    p = engine.Particulars(L=100.0, B=20.0, d=5.0, Cb=0.6, Cw=0.75, KG=6.0)
    r = rest_mod.restoring(p, 1025.0, 9.81)
    # by hand: BM_L = (1/24)·20·100³/6000 = 138.889; KB = 5(5/6 - 0.6/2.25) = 2.83333; GM_L = 135.722
    assert r.GML == pytest.approx(138.8889 + 2.83333 - 6.0, abs=1e-3)
    assert "Morrish" in r.assumptions[0]
    r2 = rest_mod.restoring(engine.Particulars(L=100.0, B=20.0, d=5.0, Cb=0.6, Cw=0.75), 1025.0, 9.81)
    assert r2.GML == pytest.approx(138.8889, abs=1e-3) and "BG neglected" in r2.assumptions[0]


def test_rao_solves_the_motion_equation():
    p = engine.Particulars(**dict(WIGLEY, xf=0.02))
    c = engine.Conditions(froude=[0.0, 0.15], headings_deg=[180.0, 135.0], wavelength_ratios=[0.6, 1.0, 1.4])
    r = solve(p, c, rho=1000.0)
    w = r.omega_e
    # (M4): the heave force acts at the LCF (seed 000 (4.9)), so A35 = A53 = -x_f A33, B35 = B53 = -x_f B33
    np.testing.assert_allclose(r.A35, -0.02 * r.A33, rtol=1e-15)
    np.testing.assert_allclose(r.B35, -0.02 * r.B33, rtol=1e-15)
    z33 = -w**2 * (r.mass + r.A33) + 1j * w * r.B33 + r.restoring.C33
    z55 = -w**2 * (r.inertia55 + r.A55) + 1j * w * r.B55 + r.restoring.C55
    z35 = r.restoring.C35 - w**2 * (-0.02 * r.A33) + 1j * w * (-0.02 * r.B33)
    res3 = z33 * r.rao_heave + z35 * r.rao_pitch - r.E3
    res5 = z35 * r.rao_heave + z55 * r.rao_pitch - r.E5
    assert np.max(np.abs(res3)) < 1e-10 * np.max(np.abs(r.E3))
    assert np.max(np.abs(res5)) < 1e-10 * np.max(np.abs(r.E5))
    assert r.mass == pytest.approx(1000.0 * 0.56073 * 2.0 * 0.3 * 0.125, rel=1e-14)
    assert r.inertia55 == pytest.approx(r.mass * 0.496**2, rel=1e-14)
    # uncoupled: X3 = E3/Z33
    x3, _ = rao_mod.heave_pitch_rao(w, r.mass, r.inertia55, r.A33, r.A55, r.B33, r.B55, r.restoring.C33,
                                    r.restoring.C35, r.restoring.C53, r.restoring.C55, r.E3, r.E5, coupled=False)
    np.testing.assert_allclose(x3, r.E3 / z33, rtol=1e-13)


@pytest.mark.parametrize("beta_deg", [180.0, 150.0, 120.0])
def test_long_wave_limit_box_quasi_static(beta_deg):
    # Quasi-static long waves (radiation and scattering → 0): the formula FK and restoring alone must
    # give heave → 1 and pitch/(k ζ_a) → i cos β (engine: down/down, bow up; THEORY.md identities).
    # For the box the rectangular waterplane (4.9) is exact, and G at the height of B gives GM_L = BM_L.
    p = engine.Particulars(L=10.0, B=2.0, d=0.5, Cb=1.0, Cw=1.0, xf=0.0, OG=0.25, GML=100.0 / 6.0, kyy=2.5)
    lam = 400.0
    r = solve(p, engine.Conditions(froude=0.0, headings_deg=beta_deg, wavelength_ratios=lam))
    k = 2 * math.pi / (lam * 10.0)
    s = r.restoring
    x3, x5 = rao_mod.heave_pitch_rao(0.0, r.mass, r.inertia55, 0, 0, 0, 0, s.C33, s.C35, s.C53, s.C55, r.E3FK, r.E5FK)
    assert complex(x3[0, 0, 0]) == pytest.approx(1.0, abs=2e-3)  # O(kd) = O(8e-4) Smith factor
    assert complex(x5[0, 0, 0]) / k == pytest.approx(1j * math.cos(math.radians(beta_deg)), abs=2e-3)


def test_long_wave_pitch_of_a_ship_shows_the_rectangle_limitation():
    # For a ship the rectangle (4.9) of length C_w L has I = B(C_w L)³/12 < the real waterplane's, so
    # the quasi-static pitch tends to (I_rect/(∇ GM_L))·k cos β, not k cos β: recorded in docs/formulas.md.
    # The rectangle is waterplane="rectangle" since issue 20 (the default power-law waterline removes this).
    p = engine.Particulars(**WIGLEY)
    r = solve(p, engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=400.0), rho=1000.0,
              waterplane="rectangle")
    k = 2 * math.pi / 800.0
    s = r.restoring
    _, x5 = rao_mod.heave_pitch_rao(0.0, r.mass, r.inertia55, 0, 0, 0, 0, s.C33, s.C35, s.C53, s.C55, r.E3FK, r.E5FK)
    i_rect = 0.3 * (0.69333 * 2.0) ** 3 / 12
    ratio = i_rect / (0.56073 * 2.0 * 0.3 * 0.125 * 2.05199)
    assert abs(complex(x5[0, 0, 0])) / k == pytest.approx(ratio, rel=2e-3)
    # by hand: I_rect = 0.3·1.38666³/12 = 0.066657 m⁴; ∇GM_L = 0.042055·2.05199 = 0.086296 m⁴ → 0.7724
    assert ratio == pytest.approx(0.7724, abs=1e-4)


def test_radiation_coupling_of_an_offset_box_matches_strip_and_keeps_the_rao():
    # A box with G 1 m forward of midship (x_f = LCF - LCG = -1 m). Strip theory about G has exactly
    # A35 = -x_f A33 and B35 = -x_f B33 (the sections are symmetric about midship = LCF; seed 001 (89)-(110));
    # the formula side must carry the same coupling (docs/formulas.md (M4)). Without it the formula RAO
    # put the heave inertia and damping at G while the exciting force and restoring act about the LCF:
    # at λ/L 1.5, 2 its heave RAO deviated from strip by 0.41, 0.51 (0.04, 0.08 with G at midship).
    conds = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=[1.5, 2.0])
    dev = {}
    for lcg in (0.0, 1.0):
        hull = engine.box_hull(10.0, 2.0, 0.5, n_sections=20, OG=0.25, kyy=2.5, LCG=lcg)
        s = engine.solve_strip(hull, conds, engine.StripOptions(n_panels=12))
        # the box's centre of buoyancy stays at midship (with G moved it is not at rest): (F14) needs it
        r = solve(hull, conds, lcb=hull.hydrostatics().lcb)
        xf = hull.particulars.xf
        assert xf == pytest.approx(-lcg, abs=1e-12)
        if lcg:
            np.testing.assert_allclose(s.added_mass[..., 2, 4], -xf * s.added_mass[..., 2, 2], rtol=1e-9)
            np.testing.assert_allclose(s.damping[..., 2, 4], -xf * s.damping[..., 2, 2], rtol=1e-9)
            np.testing.assert_allclose(r.A35, -xf * r.A33, rtol=1e-15)
            np.testing.assert_allclose(r.B35, -xf * r.B33, rtol=1e-15)
        k = 2 * math.pi / (np.array([1.5, 2.0]) * 10.0)
        dev[lcg] = (np.abs(r.rao_heave - s.rao("exact")[..., 2]).max(),
                    np.abs((r.rao_pitch - s.rao("exact")[..., 4]) / k).max())
    # Moving G by L/10 must not multiply the formula-strip deviation (the fits (2.9), (4.12) differ from
    # strip by about 0.1 in X3 and 0.15 in X5/(kζ_a) here). Measured, max over λ/L 1.5, 2 (X3, X5/(kζ_a)):
    # 0.083, 0.117 with G at midship; with the offset 0.51, 0.46 without (M4), 0.112, 0.159 with (M4) alone,
    # 0.080, 0.105 with E5S's heave force at the LCF (4.11') and the depth deficit at the box's LCB (F14)
    # (issue 20). With every vertical force on its own line of action the offset adds nothing.
    assert dev[1.0][0] < dev[0.0][0] + 0.02
    assert dev[1.0][1] < dev[0.0][1] + 0.02


@pytest.mark.parametrize("beta_deg, lam_L", [(0.0, 0.4), (30.0, 0.35), (180.0, 1.0)])
def test_rao_time_domain_equation_holds_in_region_iii(beta_deg, lam_L):
    # The motion equation in the time domain, (M + A)Ẍ + BẊ + CX = F(t) with B ≥ 0, must hold for
    # X(t) = Re[X e^{iω_e t}], F(t) = Re[E e^{iω_e t}] with the SIGNED ω_e = ω − kU cos β (seed 001 (3)),
    # derivatives by central differences (independent of the complex algebra). At Fn 0.3 the first two
    # cases are in region III (ω_e < 0); the first version solved with |ω_e| and failed there.
    p = engine.Particulars(L=100.0, B=16.0, d=6.0, Cb=0.6, Cw=0.75, xf=-1.5, OG=0.5, GML=150.0, kyy=25.0)
    g = engine.constants.G
    r = solve(p, engine.Conditions(froude=0.3, headings_deg=beta_deg, wavelength_ratios=lam_L), rho=1025.0)
    k = 2 * math.pi / (lam_L * 100.0)
    we = math.sqrt(g * k) - k * 0.3 * math.sqrt(g * 100.0) * math.cos(math.radians(beta_deg))
    assert (we < 0) == (beta_deg < 90.0)
    c = {n: float(np.asarray(getattr(r, n))[0, 0, 0]) for n in ("A33", "A55", "B33", "B55", "A35", "B35")}
    s = r.restoring
    x3, x5, e3, e5 = (complex(np.asarray(getattr(r, n))[0, 0, 0]) for n in ("rao_heave", "rao_pitch", "E3", "E5"))
    h = 1e-3 / abs(we)

    def hist(z, t):
        return (z * np.exp(1j * we * t)).real

    for t in np.linspace(0.0, 2 * math.pi / abs(we), 5):
        d = {}
        for name, z in (("x3", x3), ("x5", x5)):
            v0, vp, vm = hist(z, t), hist(z, t + h), hist(z, t - h)
            d[name] = (v0, (vp - vm) / (2 * h), (vp - 2 * v0 + vm) / h**2)
        (p3, v3, a3), (p5, v5, a5) = d["x3"], d["x5"]
        res3 = ((r.mass + c["A33"]) * a3 + c["B33"] * v3 + s.C33 * p3 + c["A35"] * a5 + c["B35"] * v5 + s.C35 * p5
                - hist(e3, t))
        res5 = (c["A35"] * a3 + c["B35"] * v3 + s.C53 * p3 + (r.inertia55 + c["A55"]) * a5 + c["B55"] * v5
                + s.C55 * p5 - hist(e5, t))
        # central differences: relative error O((ω_e h)²) = 1e-6 of the inertia terms
        assert abs(res3) < 1e-5 * abs(e3) + 1e-5 * abs(s.C33 * x3)
        assert abs(res5) < 1e-5 * abs(e5) + 1e-5 * abs(s.C55 * x5)


@pytest.mark.parametrize("beta_deg", [180.0, 135.0])
def test_hold_extrapolation_keeps_the_long_wave_limits(beta_deg):
    # THEORY.md identities: heave RAO → 1 and pitch/(k ζ_a) → i cos β (engine frame) in long waves.
    # For the box (rectangle (4.9) exact, G at the height of B so GM_L = BM_L) the FULL formula RAO
    # (radiation and scattering included) must reach them with extrapolation="hold": A33 then stays
    # finite, ω²A33 = O(k), and E3S, E5S = O(k). As printed ("seed"), f_A33 (2.9) grows like (2π/KL)²,
    # ω²A33 like 1/k, and the heave RAO is far from 1 (measured −0.012 at λ/L 400, β 180°).
    p = engine.Particulars(L=10.0, B=2.0, d=0.5, Cb=1.0, Cw=1.0, xf=0.0, OG=0.25, GML=100.0 / 6.0, kyy=2.5)
    lam = 400.0
    c = engine.Conditions(froude=0.0, headings_deg=beta_deg, wavelength_ratios=lam)
    r = solve(p, c, extrapolation="hold")
    k = 2 * math.pi / (lam * 10.0)
    assert complex(r.rao_heave[0, 0, 0]) == pytest.approx(1.0, abs=5e-3)  # O(kB) = O(3e-3) terms
    assert complex(r.rao_pitch[0, 0, 0]) / k == pytest.approx(1j * math.cos(math.radians(beta_deg)), abs=5e-3)
    seed = solve(p, c)
    assert abs(complex(seed.rao_heave[0, 0, 0]) - 1.0) > 0.3
    # the held corrections are those at the range end, by hand: 2π/(KL) = 1.5, d/L = 0.05 in (2.9):
    # (1.35·2.25 − 9.9·1.5 + 5.2)·0.05 + 0.25·2.25 + 0.23·1.5 + 0.62 = −0.330625 + 1.5275 = 1.196875
    assert float(r.A33[0, 0, 0]) == pytest.approx(1025.0 * 4.0 * 10.0 * 1.196875 * math.pi / 8, rel=1e-12)
    # (4.12) at λ/L = 1.5: f_Re3 = 1.25, f_Im3 = 0.465 → E3S/(ρgζBL) = −kB(1.25π/8 − 0.465i)·e^{−kd}·H
    kl = k * 10.0 * math.cos(math.radians(beta_deg))
    h = 2 / kl * math.sin(kl / 2)
    kw = k * 2.0 * math.sin(math.radians(beta_deg))
    sw = 2 / kw * math.sin(kw / 2)  # beam-wise factor of (4.6)
    ref = -k * 2.0 * (1.25 * math.pi / 8 - 0.465j) * math.exp(-k * 0.5) * sw * h
    assert complex(r.nondim("E3S")[0, 0, 0]) == pytest.approx(ref, rel=1e-12)
    assert any("held" in a for a in r.assumptions)
    with pytest.raises(engine.InputError):
        solve(p, c, extrapolation="clamp")
