"""Ikeda's non-dimensional roll damping and frequency, ROLL.md (1) (Himeno 1981; Ikeda et al. 1978).

    B̂44 = B44 / (ρ ∇ B²) · √(B/(2g)),   ω̂ = ω √(B/(2g))
"""

from __future__ import annotations

import numpy as np


def b_hat(B44, rho: float, volume: float, B: float, g: float):
    """B̂ of a dimensional roll damping B44 (N·m·s/rad), ROLL.md (1); broadcasts."""
    return np.asarray(B44, float) / (rho * volume * B**2) * np.sqrt(B / (2.0 * g))


def b_dim(B_hat, rho: float, volume: float, B: float, g: float):
    """The dimensional B44 (N·m·s/rad) of a non-dimensional B̂, the inverse of :func:`b_hat`."""
    return np.asarray(B_hat, float) * (rho * volume * B**2) * np.sqrt(2.0 * g / B)


def omega_hat(omega, B: float, g: float):
    """ω̂ = ω √(B/(2g)), ROLL.md (1)."""
    return np.asarray(omega, float) * np.sqrt(B / (2.0 * g))
