"""Empirical added resistance: STAwave-2 (ITTC 7.5-04-01-01.1) and Liu & Papanikolaou (2020).

References are worked step by step with mpmath from the equations as written in ../shared/EMPIRICAL.md
(two public implementations agree on them); no published worked example with numbers was reachable.
"""

import math
import warnings

import mpmath as mp
import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.formulas import empirical as emp

# S-175-like container ship (ITTC S-175: L 175 m, B 25.4 m, d 9.5 m, Cb 0.572), k_yy = 0.25 L
SHIP = dict(L=175.0, B=25.4, d=9.5, Cb=0.572, Cw=0.7, xf=-2.0, OG=0.0, GML=200.0, kyy=43.75)


def result(froude, headings, lam):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        return engine.solve_formulas(engine.Particulars(**SHIP), engine.Conditions(froude, headings, lam))


def stawave2_mp(L, B, T, Cb, kyy, Fr, lam_L, rho, g):
    mp.mp.dps = 30
    L, B, T, Cb, kyy, Fr, rho, g = (mp.mpf(v) for v in (L, B, T, Cb, kyy, Fr, rho, g))
    lam = mp.mpf(lam_L) * L
    k = 2 * mp.pi / lam
    w = mp.sqrt(g * k)
    U = Fr * mp.sqrt(g * L)
    wbar = mp.sqrt(L / g) * mp.cbrt(kyy) / (mp.mpf("1.17") * Fr ** mp.mpf("-0.143")) * w
    b1, d1 = (11, 14) if wbar < 1 else (mp.mpf("-8.5"), -566 * (L / B) ** mp.mpf("-2.66"))
    a1 = mp.mpf("60.3") * Cb ** mp.mpf("1.34")
    raw = wbar**b1 * mp.exp(b1 / d1 * (1 - wbar**d1)) * a1 * Fr ** mp.mpf("1.5") * mp.exp(-mp.mpf("3.5") * Fr)
    rml = 4 * rho * g * B**2 / L * raw
    x = mp.mpf("1.5") * k * T
    i1, k1 = mp.besseli(1, x), mp.besselk(1, x)
    f1 = mp.mpf("0.692") * (U / mp.sqrt(T * g)) ** mp.mpf("0.769") + mp.mpf("1.81") * Cb ** mp.mpf("6.95")
    a_1 = mp.pi**2 * i1**2 / (mp.pi**2 * i1**2 + k1**2) * f1
    rrl = rho * g * B * a_1 / 2
    return float(rml), float(rrl), float(wbar)


@pytest.mark.parametrize("lam_L", [0.3, 0.8, 1.2, 2.0])
def test_stawave2_against_mpmath(lam_L):
    r = result(0.2, 180.0, lam_L)
    got = r.added_resistance("stawave2")  # inside every stated range: no warning (warnings are errors)
    rml, rrl, wbar = stawave2_mp(175.0, 25.4, 9.5, 0.572, 0.25, 0.2, lam_L, r.rho, r.g)
    assert float(got[0, 0, 0]) == pytest.approx(rml + rrl, rel=1e-12)


def test_stawave2_intermediate_values_and_limits():
    # λ/L = 1.2, Fr 0.2, by hand: ω = √(2πg/210) = 0.54169; √(L/g) = 4.2244; ∛0.25 = 0.62996;
    # Fr^{0.143} = 0.79443 → ω̄ = 4.2244·0.62996·0.79443/1.17·0.54169 = 0.9788 < 1 (b1 = 11, d1 = 14)
    rml, rrl, wbar = stawave2_mp(175.0, 25.4, 9.5, 0.572, 0.25, 0.2, 1.2, 1025.0, engine.constants.G)
    assert wbar == pytest.approx(0.9788, abs=1e-4)
    # R_AWML/(ρgζ²B²/L) = 4·r̄_aw; the peak of the shape ω̄^{b1}exp[(b1/d1)(1 − ω̄^{d1})] is 1 at ω̄ = 1
    assert float(emp._motion_shape(np.array(1.0), 11.0, 14.0)) == pytest.approx(1.0, rel=1e-15)
    # short waves: α1 → f1 (I1 dominates K1), R_AWRL → ½ρgB f1
    assert float(emp.reflection_coefficient_bessel(50.0)) == pytest.approx(1.0, abs=1e-15)
    # and the scaled-Bessel ratio agrees with mpmath where both are finite
    mp.mp.dps = 30
    for x in (0.05, 0.7, 3.0, 12.0):
        i1, k1 = mp.besseli(1, x), mp.besselk(1, x)
        ref = mp.pi**2 * i1**2 / (mp.pi**2 * i1**2 + k1**2)
        assert float(emp.reflection_coefficient_bessel(x)) == pytest.approx(float(ref), rel=1e-13)
    # zero speed: no motion part (Fr^1.5) and f1 = 1.81 C_B^6.95
    out, _ = emp.stawave2(np.array(2.0), np.array(0.0), 175.0, 25.4, 9.5, 0.572, 0.25, math.pi, 1025.0, 9.81)
    k = 4.0 / 9.81
    ref = 0.5 * 1025 * 9.81 * 25.4 * float(emp.reflection_coefficient_bessel(1.5 * k * 9.5)) * 1.81 * 0.572**6.95
    assert float(out) == pytest.approx(ref, rel=1e-13)


def test_stawave2_sector_and_ranges():
    r = result(0.2, [180.0, 150.0, 120.0], 1.0)
    with pytest.warns(engine.RangeWarning, match="45°"):
        ar = r.added_resistance("stawave2")
    assert np.isfinite(ar[0, 0, 0]) and ar[0, 1, 0] == ar[0, 0, 0] and np.isnan(ar[0, 2, 0])
    values, notes = r.added_resistance_with_notes("stawave2")  # the notes beside the value
    assert any("45°" in n for n in notes) and np.array_equal(values, ar, equal_nan=True)
    # the modified Wigley model (L = 2 m) is outside L_pp > 75 m
    p = engine.Particulars(**dict(SHIP, L=2.0, B=0.3, d=0.125, xf=0.0, GML=2.0, kyy=0.5))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        rw = engine.solve_formulas(p, engine.Conditions(0.2, 180.0, 1.0))
    with pytest.warns(engine.RangeWarning) as rec:
        rw.added_resistance("stawave2")
    # a plain sentence with the unit (issue 12 item 10)
    assert any("STAwave-2 was fitted for ships with L ≥ 75 m; this hull's L = 2 m is outside" in str(w.message)
               for w in rec)


def liu_head_mp(L, B, T, Cb, kyy, Fr, lam_L, rho, g, LE):
    """Liu & Papanikolaou (2020) at α = π (head seas), worked from EMPIRICAL.md with mpmath."""
    mp.mp.dps = 30
    L, B, T, Cb, kyy, Fr, rho, g, LE = (mp.mpf(v) for v in (L, B, T, Cb, kyy, Fr, rho, g, LE))
    lam = mp.mpf(lam_L) * L
    w = mp.sqrt(2 * mp.pi * g / lam)
    U = Fr * mp.sqrt(g * L)
    ca = -1  # cos π
    lnbt = mp.log(B / T)
    a1 = mp.mpf("60.3") * Cb ** mp.mpf("1.34") * (4 * kyy) ** 2 * (mp.mpf("0.87") / Cb) ** (-(1 + Fr) * ca) / lnbt * (1 - 2 * ca) / 3
    a2 = mp.mpf("0.0072") + mp.mpf("0.1676") * Fr if Fr < mp.mpf("0.12") else Fr ** mp.mpf("1.5") * mp.exp(-mp.mpf("3.5") * Fr)
    wbar = (mp.mpf("2.142") * mp.cbrt(kyy) * mp.sqrt(L / lam) * (1 - mp.mpf("0.111") / Cb * (lnbt - mp.log(mp.mpf("2.75"))))
            * (Cb / mp.mpf("0.65")) ** mp.mpf("0.17") * ((-mp.mpf("1.377") * Fr**2 + mp.mpf("1.157") * Fr) * 1 + mp.mpf("0.618") * (13 + 1) / 14))
    if wbar < 1:
        b1, d1 = 11, 566 * (L * Cb / B) ** mp.mpf("-2.66")
    else:
        b1, d1 = mp.mpf("-8.5"), -566 * (L / B) ** mp.mpf("-2.66") * 4
    rm = 4 * rho * g * B**2 / L * wbar**b1 * mp.exp(b1 / d1 * (1 - wbar**d1)) * a1 * a2
    # head seas by hand: R_AWR1 + R_AWR2 = 2·(2.25/4)ρgB α_T sin²E1 (1 + 2ωU/g)(0.87/C_B)^{1+4√Fr}
    E1 = mp.atan(mp.mpf("0.495") * B / LE)
    aT = 1 - mp.exp(-4 * mp.pi * (T / lam - T / (mp.mpf("2.5") * L))) if lam_L <= 2.5 else 0
    rr = 2 * mp.mpf("2.25") / 4 * rho * g * B * aT * mp.sin(E1) ** 2 * (1 + 2 * w * U / g) * (mp.mpf("0.87") / Cb) ** (1 + 4 * mp.sqrt(Fr))
    return float(rm), float(rr)


@pytest.mark.parametrize("Fn, lam_L", [(0.2, 0.5), (0.2, 1.2), (0.05, 1.0), (0.15, 3.0)])
def test_liu2020_head_seas_against_mpmath(Fn, lam_L):
    r = result(Fn, 180.0, lam_L)
    LE = emp.entrance_run_power_law(175.0, 0.7)
    got = r.added_resistance("liu2020")
    rm, rr = liu_head_mp(175.0, 25.4, 9.5, 0.572, 0.25, Fn, lam_L, r.rho, r.g, LE)
    assert float(got[0, 0, 0]) == pytest.approx(rm + rr, rel=1e-11)


def test_liu2020_beam_seas_by_hand():
    # α = π/2, Fr = 0 (by hand from EMPIRICAL.md): cos α = 0, so a1 carries (1 - 0)/3 and
    # (0.87/C_B)^0 = 1; a2 = 0.0072; the reflection terms R1 (E1 ≤ α) and R3 (α ≤ π − E2) act:
    # R1 = c α_T sin²(E1 − π/2) = c α_T cos²E1,  R3 = −c α_T(T34) sin²(E2 + π/2) = −c α_T(T34) cos²E2
    LE = emp.entrance_run_power_law(175.0, 0.7)
    w = np.array(math.sqrt(2 * math.pi * 9.81 / 175.0))
    out, _ = emp.liu2020(w, np.array(0.0), 175.0, 25.4, 9.5, 0.572, 0.25, math.pi / 2, 1025.0, 9.81, L_E=LE, L_R=LE)
    E = math.atan(0.495 * 25.4 / LE)
    lam = 175.0
    aT12 = 1 - math.exp(-4 * math.pi * (9.5 / lam - 9.5 / (2.5 * 175.0)))
    aT34 = 1 - math.exp(-4 * math.pi * (9.5 * 4 / 5 / lam - 9.5 * 4 / 5 / (2.5 * 175.0)))  # T34 = T(4 + 0)/5
    c = 2.25 / 4 * 1025 * 9.81 * 25.4
    rr = c * aT12 * math.cos(E) ** 2 - c * aT34 * math.cos(E) ** 2
    lnbt = math.log(25.4 / 9.5)
    a1 = 60.3 * 0.572**1.34 * 1.0 / lnbt / 3
    wbar = 2.142 * 0.25 ** (1 / 3) * 1.0 * (1 - 0.111 / 0.572 * (lnbt - math.log(2.75))) * (0.572 / 0.65) ** 0.17 * 0.618 * 12 / 14
    d1 = 566 * (175 * 0.572 / 25.4) ** -2.66
    rm = 4 * 1025 * 9.81 * 25.4**2 / 175 * wbar**11 * math.exp(11 / d1 * (1 - wbar**d1)) * a1 * 0.0072
    assert wbar < 1
    # rel 1e-7: in floating point cos(π/2) = 6e-17, and √|cos α| = 8e-9 enters T*_34
    assert float(out) == pytest.approx(rm + rr, rel=1e-7)


def test_liu2020_following_seas_warn_and_bad_method():
    r = result(0.15, [180.0, 60.0], 1.0)
    with pytest.warns(engine.RangeWarning, match="following"):
        r.added_resistance("liu2020")
    with pytest.raises(engine.InputError) as err:
        r.added_resistance("maruo")
    assert err.value.problems[0].field == "method"


def test_entrance_run_from_power_law():
    # (2.4): B̄_w = 0.99 where (2|x̄|)^n = 0.01; C_w = 0.75 → n = 3 → |x̄| = 0.5·0.01^{1/3} = 0.107722
    assert emp.entrance_run_power_law(100.0, 0.75) == pytest.approx(100 * (0.5 - 0.5 * 0.01 ** (1 / 3)), rel=1e-14)
    assert emp.entrance_run_power_law(100.0, 0.75) == pytest.approx(39.2278, abs=1e-4)
