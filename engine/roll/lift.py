"""Hull-lift roll damping at forward speed, Ikeda, Himeno & Tanaka (1978a), ROLL.md (15)-(16).

    B_L = (ρ/2) S U k_N l_0 l_R [1 − 1.4 OG/l_R + 0.7 OG²/(l_0 l_R)],  S = L d, l_0 = 0.3 d, l_R = 0.5 d
    k_N = 2π d/L + κ (4.1 B/L − 0.045),  κ = 0 (Cm ≤ 0.92), 0.1 (≤ 0.97), 0.3 (above)

OG is the depth of G below the waterline (+ down). Zero at zero speed; linear in U.
"""

from __future__ import annotations

import numpy as np


def kappa(Cm: float) -> float:
    """κ of ROLL.md (16), in steps of Cm."""
    return 0.0 if Cm <= 0.92 else (0.1 if Cm <= 0.97 else 0.3)


def lift_slope(L: float, B: float, d: float, Cm: float) -> float:
    """k_N of ROLL.md (16)."""
    return 2.0 * np.pi * d / L + kappa(Cm) * (4.1 * B / L - 0.045)


def lift(rho, L, B, d, Cm, OG, U):
    """B_L (N·m·s/rad) of ROLL.md (15); U (m/s) broadcasts, and B_L = 0 at U = 0."""
    l0, lR = 0.3 * d, 0.5 * d
    arm = 1.0 - 1.4 * OG / lR + 0.7 * OG**2 / (l0 * lR)
    return 0.5 * rho * (L * d) * np.abs(np.asarray(U, float)) * lift_slope(L, B, d, Cm) * l0 * lR * arm
