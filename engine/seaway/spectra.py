"""Wave-elevation spectra S(ω), one-sided, ω in rad/s, S in m²·s/rad (SEAWAY.md §1; pure functions).

Every density takes ``omega`` (any shape, rad/s; ω ≤ 0 gives 0) and returns S of the same shape.

- Bretschneider / ITTC two-parameter / modified Pierson-Moskowitz (ISSC): S = A ω⁻⁵ exp(−B ω⁻⁴),
  SEAWAY.md (1), with A = (5/16) Hs² ωp⁴, B = (5/4) ωp⁴ in (Hs, Tp) form; the T1 and Tz forms are the
  same spectrum through the exact period ratios (3) (:data:`T1_OVER_TP`, :data:`TZ_OVER_TP`).
- JONSWAP (Hasselmann et al. 1973), SEAWAY.md (4): C(γ) S_PM γ^r, normalised exactly to Hs by one
  quadrature per (γ, σa, σb) (5) (cached), or by Goda's (1988) approximation C = 1 − 0.287 ln γ (6).
- Pierson-Moskowitz (1964) in wind-speed form: α g² ω⁻⁵ exp[−β (g/(U ω))⁴], α = 8.1·10⁻³, β = 0.74.
- Ochi-Hubble six-parameter, SEAWAY.md (12).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

T1_OVER_TP = 1.0 / ((5.0 / 4.0) ** 0.25 * math.gamma(0.75))
"""T1/Tp of the Bretschneider shape, exact: 1/[(5/4)^¼ Γ(¾)] = 0.77177 (SEAWAY.md (3))."""
TZ_OVER_TP = 1.0 / ((5.0 / 4.0) ** 0.25 * math.pi ** 0.25)
"""Tz/Tp of the Bretschneider shape, exact: 1/[(5/4)^¼ π^¼] = 0.71037 (SEAWAY.md (3))."""

PM_ALPHA = 8.1e-3
"""Phillips' constant of the Pierson-Moskowitz (1964) spectrum."""
PM_BETA = 0.74
"""β of the Pierson-Moskowitz (1964) spectrum, wind speed at 19.5 m."""


def _positive(omega):
    w = np.asarray(omega, float)
    return w, w > 0, np.where(w > 0, w, 1.0)


def two_parameter(omega, A, B):
    """S = A ω⁻⁵ exp(−B ω⁻⁴), SEAWAY.md (1); 0 for ω ≤ 0. A in m²(rad/s)⁴, B in (rad/s)⁴."""
    w, pos, ws = _positive(omega)
    return np.where(pos, A * ws**-5 * np.exp(-B * ws**-4), 0.0)


def bretschneider(omega, Hs, Tp):
    """Bretschneider (ITTC, ISSC) spectrum in (Hs, Tp), SEAWAY.md (1): A = (5/16)Hs²ωp⁴, B = (5/4)ωp⁴."""
    wp = 2.0 * np.pi / np.asarray(Tp, float)
    return two_parameter(omega, 5.0 / 16.0 * np.asarray(Hs, float) ** 2 * wp**4, 1.25 * wp**4)


def pierson_moskowitz_wind(omega, wind_speed_m_s, g):
    """Pierson-Moskowitz (1964): α g² ω⁻⁵ exp[−β (g/(U19.5 ω))⁴], α = 0.0081, β = 0.74 (SEAWAY.md §1.1)."""
    return two_parameter(omega, PM_ALPHA * g**2, PM_BETA * (g / wind_speed_m_s) ** 4)


def pm_peak_period(Hs, g):
    """Tp of the fully developed Pierson-Moskowitz sea of height Hs: with A = α g² and A = Hs² B/4 (eq. 2),
    B = 4αg²/Hs², ωp = (4B/5)^¼; about 10.0 s for Hs = 4 m."""
    B = 4.0 * PM_ALPHA * g**2 / Hs**2
    return 2.0 * math.pi / (0.8 * B) ** 0.25


def _jonswap_peak(x, gamma, sigma_a, sigma_b):
    """γ^r with r = exp[−(x − 1)²/(2σ²)], x = ω/ωp, σ = σa for x ≤ 1, σb above (SEAWAY.md (4))."""
    sigma = np.where(x <= 1.0, sigma_a, sigma_b)
    return gamma ** np.exp(-((x - 1.0) ** 2) / (2.0 * sigma**2))


@lru_cache(maxsize=256)
def jonswap_normalisation(gamma: float, sigma_a: float = 0.07, sigma_b: float = 0.09) -> float:
    """C(γ) exact, SEAWAY.md (5): (Hs²/16)/∫S_PM γ^r dω over 0 < ω < ∞ (0.65576 at γ 3.3).

    In x = ω/ωp with Hs = 4 m, Tp = 2π s (so ∫S_PM = 1) the integral is 1/C whatever Hs, Tp; scipy's
    adaptive quad with the peak as a break point, rel. tol. 1e-12. Cached per (γ, σa, σb)."""
    def f(x):
        return 5.0 * x**-5 * math.exp(-1.25 * x**-4) * float(_jonswap_peak(np.float64(x), gamma, sigma_a, sigma_b))

    from scipy import integrate  # on first use: scipy.integrate costs 0.2 s (the CLI's parser loads this module)

    parts = [integrate.quad(f, a, b, epsabs=0, epsrel=1e-12, limit=200)[0]
             for a, b in ((0.2, 0.9), (0.9, 1.0), (1.0, 1.1), (1.1, 3.0))]
    tail = integrate.quad(f, 3.0, np.inf, epsabs=0, epsrel=1e-12, limit=200)[0]
    head = integrate.quad(f, 1e-3, 0.2, epsabs=0, epsrel=1e-12, limit=200)[0]
    return 1.0 / (sum(parts) + tail + head)


def goda_normalisation(gamma):
    """Goda's (1988) approximation C ≈ 1 − 0.287 ln γ, SEAWAY.md (6) (≤ 0.3 % off for 1 ≤ γ ≤ 5)."""
    return 1.0 - 0.287 * np.log(gamma)


def jonswap(omega, Hs, Tp, gamma=3.3, sigma_a=0.07, sigma_b=0.09, normalisation="exact"):
    """JONSWAP, SEAWAY.md (4): C(γ) S_PM(ω; Hs, Tp) γ^r; ``normalisation`` 'exact' (5) or 'goda' (6)."""
    C = jonswap_normalisation(float(gamma), float(sigma_a), float(sigma_b)) if normalisation == "exact" \
        else goda_normalisation(gamma)
    wp = 2.0 * np.pi / Tp
    w = np.asarray(omega, float)
    return C * bretschneider(w, Hs, Tp) * _jonswap_peak(w / wp, gamma, sigma_a, sigma_b)


def dnv_gamma(Hs, Tp):
    """γ from (Hs, Tp) after DNV-RP-C205 (as SEAWAY.md (10) gives it): 5 for Tp/√Hs ≤ 3.6,
    exp(5.75 − 1.15 Tp/√Hs) up to 5, 1 beyond. Hs in m, Tp in s."""
    r = np.asarray(Tp, float) / np.sqrt(np.asarray(Hs, float))
    return np.where(r <= 3.6, 5.0, np.where(r < 5.0, np.exp(5.75 - 1.15 * r), 1.0))


def ittc1984_jonswap(omega, H, T1):
    """ITTC (17th, 1984) JONSWAP in (H1/3, T1), SEAWAY.md (11): 155H²/(T1⁴ω⁵) exp(−944/(T1⁴ω⁴)) 3.3^Y."""
    w, pos, ws = _positive(omega)
    sigma = np.where(ws <= 5.24 / T1, 0.07, 0.09)
    Y = np.exp(-(((0.191 * ws * T1 - 1.0) / (math.sqrt(2.0) * sigma)) ** 2))
    return np.where(pos, 155.0 * H**2 / (T1**4 * ws**5) * np.exp(-944.0 / (T1**4 * ws**4)) * 3.3**Y, 0.0)


def ochi_hubble(omega, components):
    """Ochi-Hubble, SEAWAY.md (12): Σ_j ¼ [((4λj+1)/4) ωmj⁴]^λj / Γ(λj) · Hsj² ω^−(4λj+1) exp[−((4λj+1)/4)(ωmj/ω)⁴].

    ``components``: ((Hs_j m, ωm_j rad/s, λ_j), ...); Hs² = Σ Hs_j²; λ = 1 is Bretschneider (1)."""
    from scipy import special  # on first use (see jonswap_normalisation)

    w, pos, ws = _positive(omega)
    out = np.zeros(np.shape(w))
    for hs, wm, lam in components:
        a = (4.0 * lam + 1.0) / 4.0
        coef = 0.25 * (a * wm**4) ** lam / special.gamma(lam) * hs**2
        out = out + np.where(pos, coef * ws ** -(4.0 * lam + 1.0) * np.exp(-a * (wm / ws) ** 4), 0.0)
    return out


def ochi_hubble_most_probable(Hs):
    """Ochi's 'most probable' six parameters for Hs (m): ((0.84 Hs, 0.70 e^−0.046Hs, 3.00),
    (0.54 Hs, 1.15 e^−0.039Hs, 1.54 e^−0.062Hs)). UNVERIFIED: SEAWAY.md §1.3 marks the family [U]
    (recalled, not read in Ochi & Hubble 1976 / Ochi 1998)."""
    return ((0.84 * Hs, 0.70 * math.exp(-0.046 * Hs), 3.00),
            (0.54 * Hs, 1.15 * math.exp(-0.039 * Hs), 1.54 * math.exp(-0.062 * Hs)))
