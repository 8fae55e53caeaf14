"""A self-contained sea spectrum for the study's mean added resistance (until engine.seaway lands).

The two-parameter Bretschneider / ITTC spectrum over the wave frequency ω (m²·s/rad, one-sided):

    S(ω) = A/ω⁵ · exp(−B/ω⁴)                                                    (ITTC 7.5-02-07-02.1)

with A = 5/16 · H_s² ω_p⁴, B = 5/4 · ω_p⁴ from the peak period T_p = 2π/ω_p, or A = 173 H_s²/T_1⁴,
B = 691/T_1⁴ from the mean period T_1 (the ITTC 1978 form). Its zeroth moment A/(4B) is H_s²/16
(the T_1 form's rounded constants give 0.15 % more).

The mean added resistance in that sea state is the spectral sum of the regular-wave response
R_AW/ζ_a² (Strøm-Tejsen et al. 1973; ITTC 7.5-02-07-02.2):

    R̄ = 2 ∫₀^∞ S(ω) · R_AW(ω)/ζ_a² dω

here by the trapezoidal rule on the run's wave frequencies; the fraction of m0 the grid covers is kept
beside the value so a short grid shows. To be switched to ``engine.Spectrum`` / ``engine.seaway`` (issue
16) once that lands: :class:`Bretschneider` then becomes a thin alias of ``engine.Spectrum.ittc``.
"""

from __future__ import annotations

import math

import numpy as np


class Bretschneider:
    """The two-parameter spectrum of the module docstring from H_s and T_p (or T_1)."""

    def __init__(self, Hs_m: float, Tp_s: float | None = None, T1_s: float | None = None):
        self.Hs = float(Hs_m)
        if Tp_s is not None:
            wp = 2.0 * math.pi / float(Tp_s)
            self.A, self.B = 5.0 / 16.0 * self.Hs**2 * wp**4, 1.25 * wp**4
        else:
            T1 = float(T1_s)
            self.A, self.B = 173.0 * self.Hs**2 / T1**4, 691.0 / T1**4

    def density(self, omega) -> np.ndarray:
        """S(ω), m²·s/rad; zero at ω ≤ 0."""
        w = np.asarray(omega, float)
        out = np.zeros_like(w)
        pos = w > 0
        out[pos] = self.A / w[pos] ** 5 * np.exp(-self.B / w[pos] ** 4)
        return out

    @property
    def m0(self) -> float:
        """Zeroth moment ∫S dω = A/(4B) (H_s²/16 in the T_p form), m²."""
        return self.A / (4.0 * self.B)

    def covered(self, omega_lo: float, omega_hi: float) -> float:
        """∫ S dω over [ω_lo, ω_hi] over m0: ∫ S dω = A/(4B)·exp(−B/ω⁴) in closed form."""
        F = lambda w: math.exp(-self.B / w**4) if w > 0 else 0.0  # noqa: E731
        return F(omega_hi) - F(omega_lo)


def mean_response(spectrum: Bretschneider, omega: np.ndarray, response: np.ndarray):
    """(2∫S·response dω, covered fraction of m0) on the frequencies ``omega`` (n,).

    ``response`` (..., n) is per ζ_a² on the same frequencies, in any order; NaN entries make the
    sum NaN (a failed condition is not silently skipped).
    """
    omega = np.asarray(omega, float)
    order = np.argsort(omega)
    w = omega[order]
    r = np.asarray(response, float)[..., order]
    s = spectrum.density(w)
    total = 2.0 * np.trapezoid(s * r, w, axis=-1) if w.size > 1 else np.full(r.shape[:-1], np.nan)
    return total, spectrum.covered(float(w[0]), float(w[-1])) if w.size > 1 else 0.0
