"""The wave (radiation) part of roll damping, ROLL.md (13)-(14).

In a strip run the wave part is the strip solution's own B44 about G (seed 001 (57)-(63) moved to G by
(107)-(109)), which already carries the forward-speed terms of the strip theory: it is reported as the
wave component and never added a second time. Ikeda's speed factor (14) is given for the formula side
and for users who start from zero-speed 2D damping:

    B_W/B_W0 = ½[A2 + 1 + (A2 − 1) tanh(20(τ − 0.3)) + (2A1 − A2 − 1) exp(−150(τ − 0.25)²)]     (14)
    τ = ωU/g,  ξ_d = ω² d/g,  A1 = 1 + ξ_d^(−1.2) e^(−2ξ_d),  A2 = 0.5 + ξ_d^(−1) e^(−2ξ_d)

(≈ 1.0004 at U = 0, not exactly 1, as the formula is written.)
"""

from __future__ import annotations

import numpy as np


def speed_factor(omega, U, d: float, g: float):
    """B_W/B_W0 of ROLL.md (14); broadcasts."""
    omega = np.abs(np.asarray(omega, float))
    tau = omega * np.abs(np.asarray(U, float)) / g
    xi = np.maximum(omega**2 * d / g, 1e-12)
    A1 = 1.0 + xi**-1.2 * np.exp(-2.0 * xi)
    A2 = 0.5 + xi**-1.0 * np.exp(-2.0 * xi)
    bump = (2.0 * A1 - A2 - 1.0) * np.exp(-150.0 * (tau - 0.25) ** 2)
    return 0.5 * (A2 + 1.0 + (A2 - 1.0) * np.tanh(20.0 * (tau - 0.3)) + bump)


def b44_about_g(b_o, OG: float):
    """Roll damping about G from the damping matrix about O (…, 6, 6): b44 + OG (b24 + b42) + OG² b22,
    seed 001 (107)-(109) (F4^G = F4 + l_z F2, engine/strip/to_g.py)."""
    b_o = np.asarray(b_o, float)
    return b_o[..., 3, 3] + OG * (b_o[..., 1, 3] + b_o[..., 3, 1]) + OG**2 * b_o[..., 1, 1]
