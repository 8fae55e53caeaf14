"""Empirical added resistance in regular waves for the formula side (docs/formulas.md section 5).

- STAwave-2: ITTC Recommended Procedure 7.5-04-01-01.1 (2017/2021), ISO 15016:2015 Annex; after Boom,
  Huisman & Mennen (2013). Head waves within ±45° of the bow.
- Liu & Papanikolaou (2020), "Regression analysis of experimental data for added resistance in waves of
  arbitrary heading and development of a semi-empirical formula", Ocean Eng. 206, 107357.

Both return R_AW/ζ_a² in N/m² (positive opposing forward motion) and a list of range problems
(text) for the caller to warn about. Letters: ω the absolute wave frequency, λ = 2πg/ω²,
Fr = U/√(gL), α the heading with α = π head seas (the engine's β folded into [0, π]).
"""

from __future__ import annotations

import numpy as np
from scipy.special import i1e, k1e

from .radiation import power_law_exponent

# Ranges as usually quoted for STAwave-2 (ITTC 7.5-04-01-01.1 section on STAwave-2).
STAWAVE2_RANGE = {"L": (75.0, np.inf), "L/B": (4.0, 9.0), "B/T": (2.2, 9.0), "Fr": (0.10, 0.30), "Cb": (0.50, 0.90)}
# Liu & Papanikolaou (2020): the database's span as summarised in public sources (docs/formulas.md).
LIU2020_RANGE = {"L/B": (4.0, 9.0), "B/T": (2.2, 9.0), "Fr": (0.0, 0.30), "Cb": (0.50, 0.90)}


# How each range's quantity is named to a user, and its unit ("" for a ratio).
_RANGE_NAMES = {"L": ("L", "m"), "L/B": ("L/B", ""), "B/T": ("B/T", ""), "Fr": ("Fn", ""), "Cb": ("Cb", "")}
METHOD_NAMES = {"stawave2": "STAwave-2", "liu2020": "Liu & Papanikolaou (2020)"}


def _value_text(name, unit, lo, hi):
    """'L = 2 m', or 'Fn 0.32 to 0.35' when the values outside differ."""
    u = f" {unit}" if unit else ""
    return f"{name} = {lo:.4g}{u}" if f"{lo:.4g}" == f"{hi:.4g}" else f"{name} {lo:.4g} to {hi:.4g}{u}"


def _range_text(name, unit, lo, hi):
    """'L ≥ 75 m', or 'L/B 4 to 9'."""
    u = f" {unit}" if unit else ""
    if not np.isfinite(hi):
        return f"{name} ≥ {lo:g}{u}"
    return f"{name} from {lo:g} to {hi:g}{u}"


def range_sentence(method, key, values, lo, hi):
    """The plain note for inputs of ``method`` outside its fitted range, or None when all are inside.

    E.g. "STAwave-2 was fitted for ships with L ≥ 75 m; this hull's L = 2 m is outside, so its added
    resistance is an extrapolation".
    """
    v = np.atleast_1d(np.asarray(values, dtype=float))
    bad = (v < lo) | (v > hi)
    if not np.any(bad):
        return None
    name, unit = _RANGE_NAMES[key]
    whose = "this run's" if key == "Fr" else "this hull's"
    return (f"{METHOD_NAMES[method]} was fitted for ships with {_range_text(name, unit, lo, hi)}; {whose} "
            f"{_value_text(name, unit, np.min(v[bad]), np.max(v[bad]))} is outside, so its added resistance is "
            "an extrapolation")


def _check(method, table, L, B, T, Cb, Fr):
    values = {"L": L, "L/B": L / B, "B/T": B / T, "Fr": Fr, "Cb": Cb}
    out = []
    for key, (lo, hi) in table.items():
        msg = range_sentence(method, key, values[key], lo, hi)
        if msg:
            out.append(msg)
    return out


def _motion_shape(wbar, b1, d1):
    """ω̄^{b1}·exp[(b1/d1)(1 − ω̄^{d1})], the common spectral shape of both methods."""
    with np.errstate(divide="ignore", over="ignore", invalid="ignore", under="ignore"):
        r = wbar**b1 * np.exp((b1 / d1) * (1.0 - wbar**d1))
    return np.where(wbar > 0, r, 0.0)


def entrance_run_power_law(L, Cw):
    """L_E = L_R = (L/2)(1 − 0.01^{1/n}): where the power-law waterline (2.4) reaches 99 % of B."""
    n = float(power_law_exponent(Cw))
    return 0.5 * L * (1.0 - 0.01 ** (1.0 / n))


def reflection_coefficient_bessel(x):
    """π²I1²(x)/(π²I1²(x) + K1²(x)) with scaled Bessel functions (no overflow at large x)."""
    x = np.asarray(x, dtype=float)
    ratio = k1e(x) / i1e(x) * np.exp(-2.0 * x)  # K1/I1 from the exponentially scaled K1, I1
    return 1.0 / (1.0 + (ratio / np.pi) ** 2)


def stawave2(omega, U, L, B, T, Cb, kyy_L, beta, rho, g):
    """STAwave-2 R_AW/ζ_a² = (R_AWML + R_AWRL)/ζ_a²; NaN outside ±45° of the bow.

    # omega, U, beta: broadcast to (n_speed, n_heading, n_wavelength). kyy_L = k_yy/L (0.25 typical).
    """
    omega = np.asarray(omega, dtype=float)
    U = np.asarray(U, dtype=float)
    Fr = U / np.sqrt(g * L)
    with np.errstate(divide="ignore"):
        fr_pow = np.where(Fr > 0, Fr, 1.0) ** 0.143
    wbar = np.where(Fr > 0, np.sqrt(L / g) * np.cbrt(kyy_L) * fr_pow / 1.17 * omega, 0.0)
    a1 = 60.3 * Cb**1.34
    low = wbar < 1.0
    b1 = np.where(low, 11.0, -8.5)
    d1 = np.where(low, 14.0, -566.0 * (L / B) ** -2.66)
    r_aw = _motion_shape(wbar, b1, d1) * a1 * Fr**1.5 * np.exp(-3.5 * Fr)
    r_ml = 4.0 * rho * g * B**2 / L * r_aw
    k = omega**2 / g
    f1 = 0.692 * (U / np.sqrt(T * g)) ** 0.769 + 1.81 * Cb**6.95
    r_rl = 0.5 * rho * g * B * reflection_coefficient_bessel(1.5 * k * T) * f1
    beta = np.asarray(beta, dtype=float)
    off_bow = np.abs(np.angle(np.exp(1j * (beta - np.pi))))  # angle from head seas, rad
    sector = off_bow <= np.deg2rad(45.0) + 1e-12
    out = np.where(sector, r_ml + r_rl, np.nan)
    problems = _check("stawave2", STAWAVE2_RANGE, L, B, T, Cb, Fr)
    if not np.all(sector):
        problems.append("STAwave-2 covers head waves within 45° of the bow (β from 135° to 225°); at the headings "
                        "further off its added resistance is not defined and is left blank (NaN)")
    return out, problems


def liu2020(omega, U, L, B, T, Cb, kyy_L, beta, rho, g, L_E, L_R, T_A=None, T_F=None):
    """Liu & Papanikolaou (2020) R_AW/ζ_a² = (R_AWM + R_AWR)/ζ_a² for head to beam seas.

    Level trim when T_A, T_F are None; L_E, L_R: lengths of entrance and run (m), see
    :func:`entrance_run_power_law` when only C_w is known. Following seas (α < π/2) are computed with
    the same expressions and flagged (the public versions disagree there).
    # omega, U, beta: broadcast to (n_speed, n_heading, n_wavelength).
    """
    omega = np.asarray(omega, dtype=float)
    U = np.asarray(U, dtype=float)
    Fr = U / np.sqrt(g * L)
    alpha = np.abs(np.angle(np.exp(1j * np.asarray(beta, dtype=float))))  # fold into [0, π]
    ca = np.cos(alpha)
    lam = 2.0 * np.pi * g / omega**2
    trim = 0.0 if T_A is None or T_F is None else abs(T_A - T_F) / L
    at = np.arctan(trim)
    lnBT = np.log(B / T)
    # motion part
    a1 = 60.3 * Cb**1.34 * (4.0 * kyy_L) ** 2 * (0.87 / Cb) ** (-(1.0 + Fr) * ca) / lnBT * (1.0 - 2.0 * ca) / 3.0
    with np.errstate(invalid="ignore"):
        a2 = np.where(Fr < 0.12, 0.0072 + 0.1676 * Fr, Fr**1.5 * np.exp(-3.5 * Fr))
    a3 = 1.0 + 28.7 * at
    wbar = (
        2.142 * np.cbrt(kyy_L) * np.sqrt(L / lam) * (1.0 - 0.111 / Cb * (lnBT - np.log(2.75))) * (Cb / 0.65) ** 0.17
        * ((-1.377 * Fr**2 + 1.157 * Fr) * np.abs(ca) + 0.618 * (13.0 + np.cos(2.0 * alpha)) / 14.0)
    )
    low = wbar < 1.0
    b1 = np.where(low, 11.0, -8.5)
    d1 = np.where(low, 566.0 * (L * Cb / B) ** -2.66, -566.0 * (L / B) ** -2.66 * (4.0 - 125.0 * at))
    r_m = 4.0 * rho * g * B**2 / L * _motion_shape(wbar, b1, d1) * a1 * a2 * a3
    # reflection part
    E1 = np.arctan2(0.495 * B, L_E)  # π/2 for a blunt end (L_E = 0, a box)
    E2 = np.arctan2(0.495 * B, L_R)

    def alpha_T(Ts):
        return np.where(lam / L <= 2.5, 1.0 - np.exp(-4.0 * np.pi * (Ts / lam - Ts / (2.5 * L))), 0.0)

    T12 = T
    sq = np.sqrt(np.abs(ca))
    T34 = np.where(Cb <= 0.75, T * (4.0 + sq) / 5.0, T * (2.0 + sq) / 3.0)
    c = 2.25 / 4.0 * rho * g * B
    tau = 2.0 * omega * U / g
    f_a = np.where(alpha >= np.pi - E1, -ca, 0.0)
    fore = (0.87 / Cb) ** ((1.0 + 4.0 * np.sqrt(Fr)) * f_a)
    r1 = c * alpha_T(T12) * (np.sin(E1 - alpha) ** 2 + tau * (np.cos(E1) * np.cos(E1 - alpha) - ca)) * fore
    r2 = c * alpha_T(T12) * (np.sin(E1 + alpha) ** 2 + tau * (np.cos(E1) * np.cos(E1 + alpha) - ca)) * fore
    r3 = -c * alpha_T(T34) * (np.sin(E2 + alpha) ** 2 + tau * (np.cos(E2) * np.cos(E2 + alpha) - ca))
    r4 = -c * alpha_T(T34) * (np.sin(E2 - alpha) ** 2 + tau * (np.cos(E2) * np.cos(E2 - alpha) - ca))
    eps = 1e-12
    r_r = (
        np.where(alpha >= E1 - eps, r1, 0.0)
        + np.where(alpha >= np.pi - E1 - eps, r2, 0.0)
        + np.where(alpha <= np.pi - E2 + eps, r3, 0.0)
        + np.where(alpha <= E2 + eps, r4, 0.0)
    )
    problems = _check("liu2020", LIU2020_RANGE, L, B, T, Cb, Fr)
    if np.any(alpha < np.pi / 2 - 1e-12):
        problems.append("Liu & Papanikolaou (2020) was fitted for head to beam seas (β from 90° to 180°); in "
                        "following and quartering seas (β below 90°) its added resistance is an extrapolation")
    return r_m + r_r, problems
