"""Short-term statistics of a narrow-band Gaussian response from its spectral moments (SEAWAY.md §2).

Pure functions of the moments m0 (variance), m1, m2, m4; they broadcast.

- RMS σ = √m0; significant amplitude 2√m0, significant double amplitude 4√m0 (20);
- periods Tz = 2π√(m0/m2), Tc = 2π√(m2/m4), T1 = 2π m0/m1, bandwidth ε = √(1 − m2²/(m0 m4)) (21);
- Rayleigh exceedance per cycle exp(−a²/(2m0)) (22); cycles in a duration (T/2π)√(m2/m0) and the
  up-crossing rate of a level (23); the most probable largest amplitude in N cycles √(2 m0 ln N) (24).
"""

from __future__ import annotations

import numpy as np


def rms(m0):
    """σ = √m0 (19)."""
    return np.sqrt(m0)


def significant_amplitude(m0):
    """Significant single amplitude 2√m0 (20)."""
    return 2.0 * np.sqrt(m0)


def significant_double_amplitude(m0):
    """Significant double amplitude 4√m0 (20): Hs for the wave elevation itself."""
    return 4.0 * np.sqrt(m0)


def zero_crossing_period(m0, m2):
    """Tz = 2π√(m0/m2), s (21)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return 2.0 * np.pi * np.sqrt(m0 / m2)


def crest_period(m2, m4):
    """Tc = 2π√(m2/m4), s (21): depends on the cut-off of m4."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return 2.0 * np.pi * np.sqrt(m2 / m4)


def mean_period(m0, m1):
    """T1 = 2π m0/m1, s (21)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return 2.0 * np.pi * m0 / m1


def bandwidth(m0, m2, m4):
    """ε = √(1 − m2²/(m0 m4)) (21)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.sqrt(np.clip(1.0 - m2**2 / (m0 * m4), 0.0, 1.0))


def exceedance(level, m0):
    """P(amplitude > level) per cycle, Rayleigh: exp(−a²/(2m0)) (22)."""
    with np.errstate(divide="ignore"):
        return np.exp(-np.asarray(level, float) ** 2 / (2.0 * m0))


def cycles(duration_s, m0, m2):
    """N = (T/2π)√(m2/m0) cycles in ``duration_s`` (23)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return duration_s / (2.0 * np.pi) * np.sqrt(m2 / m0)


def upcrossing_rate(level, m0, m2):
    """ν(a) = (1/2π)√(m2/m0) exp(−a²/(2m0)) per second (23)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.sqrt(m2 / m0) / (2.0 * np.pi) * exceedance(level, m0)


def most_probable_maximum(m0, m2, duration_s):
    """Most probable largest amplitude in ``duration_s``: √(2 m0 ln N), N from (23); (24). 0 when N ≤ 1."""
    n = cycles(duration_s, m0, m2)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.sqrt(2.0 * m0 * np.log(np.maximum(n, 1.0)))
