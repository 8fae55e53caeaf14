"""Derived Froude-Krylov forms (docs/formulas.md (F5), (F6)) against an exact FK integration of a box.

The box (C_b = C_w = C_vp = 1, x_f = 0 about its centre) is where the derived closed forms must be
exact: the incident-wave pressure of seed 001 (65)-(68) is integrated here over the box's bottom by
Gauss-Legendre quadrature (pitch: the bottom's −x·n3 part); the end walls' z·n1 part, which the closed
form does not carry, is computed beside it.
"""

import math
import warnings

import numpy as np
import pytest

from seasheet import engine

L, B, D = 10.0, 2.0, 0.5
COND = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 150.0, 120.0, 90.0, 30.0],
                         wavelength_ratios=[0.5, 0.7, 1.0, 1.5, 3.0])


def box_particulars(LCG=0.0):
    # G at the centre of buoyancy height; LCG moves G forward of midship (the box's LCF)
    return engine.Particulars(L=L, B=B, d=D, Cb=1.0, Cw=1.0, Cm=1.0, xf=-LCG, LCG=LCG, OG=0.25,
                              GML=L**2 / (12 * D), kyy=0.25 * L)


def exact_box_fk(LCG, k, beta, n=64):
    """E3, E5 (bottom, −(x − LCG)·n3) and the end walls' z·n1 part, per ρgζ_a, engine frame.

    seed 001 (65): E_j/(ρgζ_a) = ∬ φ0 n_j dS, φ0 = e^{-kz - ik(x cosβ + y sinβ)}, n out of the body
    (bottom n3 = +1 with z down; ends n1 = ±1). Gauss-Legendre, n nodes per direction.
    """
    t, w = np.polynomial.legendre.leggauss(n)
    x, wx = 0.5 * L * t, 0.5 * L * w
    y, wy = 0.5 * B * t, 0.5 * B * w
    z, wz = 0.5 * D * (t + 1), 0.5 * D * w
    ex = np.exp(-1j * k * x * np.cos(beta))  # (n,)
    ey = np.exp(-1j * k * y * np.sin(beta))
    bottom = math.exp(-k * D) * (wx * ex) @ np.ones(n) * ((wy * ey).sum())
    e3 = bottom
    e5 = -math.exp(-k * D) * (wx * (x - LCG) * ex).sum() * (wy * ey).sum()
    zint = (wz * z * np.exp(-k * z)).sum()  # ∫0^d z e^{-kz} dz
    ends = 0.0
    for xe, n1 in ((0.5 * L, 1.0), (-0.5 * L, -1.0)):
        ends += n1 * np.exp(-1j * k * xe * np.cos(beta)) * zint * (wy * ey).sum()
    return complex(e3), complex(e5), complex(ends)


def solve(p, c=COND, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        return engine.solve_formulas(p, c, rho=1025.0, **kw)


@pytest.mark.parametrize("LCG", [0.0, 1.3])
def test_box_fk_equals_exact_integration_to_round_off(LCG):
    # the box's centre of buoyancy is at midship whatever LCG is (with LCG ≠ 0 it is not at rest), so
    # lcb=0 tells the formula side where the Smith factor's depth deficit acts (docs/formulas.md (F14))
    r = solve(box_particulars(LCG), lcb=0.0)
    scale3 = r.rho * r.g  # per ρgζ_a
    worst3 = worst5 = 0.0
    for ih, bdeg in enumerate(COND.headings_deg):
        for iw, lam in enumerate(COND.wavelength_ratios):
            k = 2 * math.pi / (lam * L)
            e3, e5, ends = exact_box_fk(LCG, k, math.radians(bdeg))
            for js in range(2):  # FK does not depend on speed (seed 001 (65): no ω/ω0 factor)
                worst3 = max(worst3, abs(r.E3FK[js, ih, iw] / scale3 - e3) / (L * B))
                worst5 = max(worst5, abs(r.E5FK[js, ih, iw] / scale3 - e5) / (L**2 * B))
    # round-off: relative to the long-wave magnitudes A_W and A_W·L
    assert worst3 < 1e-13
    assert worst5 < 1e-13


def test_box_end_walls_part_reported_beside():
    # the z·n1 part of the end walls (seed 001 (68) F5) that the closed form leaves out, by hand:
    # λ/L = 1, head seas: k = 2π/10; ∫0^d z e^{-kz} dz = (1 - (1 + kd) e^{-kd})/k² = 0.105773...;
    # ends: (e^{ikL/2} - e^{-ikL/2})·B·0.105773 = 2i sin(π)·... = 0 at λ/L = 1; at λ/L = 2 it is 2i·B·I.
    k = 2 * math.pi / 20.0
    zint = (1 - (1 + k * D) * math.exp(-k * D)) / k**2
    _, e5, ends = exact_box_fk(0.0, k, math.pi)
    assert ends == pytest.approx(2j * B * zint, rel=1e-13)
    assert zint == pytest.approx(0.1126498, abs=1e-7)
    assert e5 == pytest.approx(-34.63709j, rel=1e-6)
    assert abs(ends) / abs(e5) == pytest.approx(0.0130092, abs=1e-7)


def test_box_fk_matches_strip_engine():
    try:
        from seasheet.engine import solve_strip  # noqa: F401
    except (ImportError, AttributeError):
        pytest.skip("engine.solve_strip not available yet")
    hull = engine.box_hull(L, B, D, n_sections=40, OG=0.25, kyy=0.25 * L, rho=1025.0)
    lams = [0.7, 1.0, 1.5, 2.0]
    c = engine.Conditions(froude=0.0, headings_deg=[180.0, 135.0, 90.0], wavelength_ratios=lams)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        s_seed = engine.solve_strip(hull, c, engine.StripOptions(end_terms="seed"))
        s_full = engine.solve_strip(hull, c)  # default: the immersed end walls included (docs/strip.md "Ends")
    f = solve(hull.particulars, c)
    fk = s_seed.froude_krylov
    # seed 001's strip sums (sections only, trap 9) by Simpson's rule over 41 stations: agreement to
    # the quadrature error, measured 2.3e-6 (heave) and 5.0e-6 (pitch) of the peak
    np.testing.assert_allclose(f.E3FK, fk[..., 2], atol=2e-5 * np.abs(fk[..., 2]).max())
    np.testing.assert_allclose(f.E5FK, fk[..., 4], atol=2e-5 * np.abs(fk[..., 4]).max())
    # the closed body adds the end walls' n1 part that the closed form leaves out: pitch (z − OG)·n1
    # about G (G 0.25 m below the waterline), by Gauss-Legendre (exact_box_fk's walls), per ρgζ_a
    t, w = np.polynomial.legendre.leggauss(64)
    y, wy = 0.5 * B * t, 0.5 * B * w
    z, wz = 0.5 * D * (t + 1), 0.5 * D * w
    extra = (s_full.froude_krylov - fk) / (1025.0 * engine.constants.G)
    for ih, bdeg in enumerate(c.headings_deg):
        for iw, lam in enumerate(lams):
            k, beta = 2 * math.pi / (lam * L), math.radians(bdeg)
            ey = (wy * np.exp(-1j * k * y * np.sin(beta))).sum()
            walls = sum(n1 * np.exp(-1j * k * xe * np.cos(beta)) * ey for xe, n1 in ((L / 2, 1.0), (-L / 2, -1.0)))
            e1 = walls * (wz * np.exp(-k * z)).sum()
            e5 = walls * (wz * (z - 0.25) * np.exp(-k * z)).sum()
            assert complex(extra[0, ih, iw, 0]) == pytest.approx(complex(e1), abs=1e-5 * L * B)
            assert complex(extra[0, ih, iw, 4]) == pytest.approx(complex(e5), abs=1e-5 * L**2 * B)
            assert abs(extra[0, ih, iw, 2]) < 1e-12 * L * B  # the walls carry no heave force


def test_fk_long_wave_limit():
    # k → 0 by hand: E3FK → ρgA_W (force down per elevation down); the engine's pitch moment of a
    # downward force F3 at the LCF, x_f forward of G, is (r × F)_y = -x_f·F3 (n5 = -x n3): -ρgA_W x_f
    p = engine.Particulars(L=100.0, B=15.0, d=6.0, Cb=0.7, Cw=0.8, xf=2.0, LCG=-1.0, OG=0.0, kyy=25.0)
    r = solve(p, engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1e5))
    aw = 0.8 * 100.0 * 15.0
    assert r.E3FK[0, 0, 0] == pytest.approx(r.rho * r.g * aw, rel=1e-4)
    assert r.E5FK[0, 0, 0].real == pytest.approx(-r.rho * r.g * aw * 2.0, rel=1e-3)
