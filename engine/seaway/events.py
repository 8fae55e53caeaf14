"""Slamming, deck wetness and propeller emergence from the relative motion (SEAWAY.md §2.2, Ochi).

Relative displacement and velocity at a point are independent Gaussians (moments m0,rel of the relative
motion, m2,rel = the variance of the relative velocity), so per relative-motion cycle:

- slamming (Ochi 1964): keel emergence at the station (relative motion > local draught T_s) with a
  re-entry velocity above v_th: P = exp[−T_s²/(2 m0) − v_th²/(2 m2)] (31); v_th = 0.093 √(gL) (Ochi's
  12 ft/s for the 520-ft Mariner, Froude-scaled: SEAWAY.md; the station 0.1 L aft of FP is common usage,
  Ochi's own station is unverified [U]);
- deck wetness: P = exp[−f²/(2 m0)], f the freeboard at the point (32);
- propeller emergence: P = exp[−d²/(2 m0)], d the immersion of the propeller tip (33);
- events per hour: 3600/(2π) √(m2/m0) · P.

Limiting Hs of a probability or a rate criterion by linear scaling of the unit-Hs moments, (39)-(41).
"""

from __future__ import annotations

import numpy as np

OCHI_THRESHOLD = 0.093
"""v_th/√(gL) of Ochi's slamming velocity threshold (12 ft/s at 520 ft, Froude-scaled)."""


def ochi_threshold_velocity(L, g):
    """v_th = 0.093 √(gL), m/s."""
    return OCHI_THRESHOLD * np.sqrt(g * L)


def probability(depth_m, m0, m2=None, v_th=0.0):
    """exp[−depth²/(2 m0) − v_th²/(2 m2)] per cycle: (31) with v_th, (32)/(33) with v_th = 0."""
    with np.errstate(divide="ignore", invalid="ignore"):
        a = np.asarray(depth_m, float) ** 2 / (2.0 * m0)
        if v_th:
            a = a + v_th**2 / (2.0 * m2)
        return np.exp(-a)


def per_hour(p, m0, m2):
    """Events per hour: 3600/(2π) √(m2/m0) · P (31)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return 3600.0 / (2.0 * np.pi) * np.sqrt(m2 / m0) * p


def exponent_unit(depth_m, m0_1, m2_1=None, v_th=0.0):
    """E = depth²/(2 m0,1) + v_th²/(2 m2,1) for Hs = 1 m: then P(Hs) = exp(−E/Hs²)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        e = np.asarray(depth_m, float) ** 2 / (2.0 * m0_1)
        if v_th:
            e = e + v_th**2 / (2.0 * m2_1)
        return e


def hs_limit_probability(E1, p_crit):
    """Hs with exp(−E1/Hs²) = p_crit: √(E1/(−ln p_crit)), (39)/(40)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.sqrt(E1 / -np.log(p_crit))


def hs_limit_rate(E1, m0_1, m2_1, n_per_hour):
    """Hs with 3600 ν0 exp(−E1/Hs²) = N (41), ν0 = √(m2/m0)/2π (independent of Hs); ∞ when 3600 ν0 ≤ N."""
    with np.errstate(divide="ignore", invalid="ignore"):
        n0 = 3600.0 / (2.0 * np.pi) * np.sqrt(m2_1 / m0_1)
        ln = np.log(n0 / n_per_hour)
        return np.where(ln > 0, np.sqrt(E1 / np.where(ln > 0, ln, 1.0)), np.inf)
