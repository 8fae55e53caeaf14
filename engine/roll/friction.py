"""Skin-friction roll damping: Kato (1958) with Ikeda's speed factor, ROLL.md (6)-(12).

    r_f = [(0.887 + 0.145 Cb) S_f/L − 2 OG] / π                      (7)  mean radius, OG + down
    R_n = 0.512 (r_f φ_a)² ω / ν                                       (8)  roll Reynolds number
    C_f = 1.328 R_n^(−1/2) [+ 0.014 R_n^(−0.114)]                     (9), (10)  laminar [+ turbulent]
    B_F0 = (4/(3π)) ρ S_f r_f³ ω φ_a C_f                              (11)
    B_F = B_F0 (1 + 4.1 U/(ω L))                                       (12)  Ikeda et al. (1978a)

Notes: (11) with (10) is Kato's closed form 0.787 ρ S_f r_f² √(ων)[1 + 0.00814 (r_f² φ_a² ω/ν)^0.386]
(Himeno 1981), the identity of :func:`friction_closed_form`. The turbulent term is on by default (ship
scale); ``laminar=True`` gives the laminar form the simplified method uses (model scale).
"""

from __future__ import annotations

import numpy as np


def wetted_surface(L: float, B: float, d: float, Cb: float) -> float:
    """S_f = L (1.7 d + Cb B), ROLL.md (6): the estimate when the hull's own wetted surface is not known."""
    return L * (1.7 * d + Cb * B)


def mean_radius(S_f: float, L: float, Cb: float, OG: float) -> float:
    """r_f of ROLL.md (7), m (OG: depth of G below the waterline, + down)."""
    return ((0.887 + 0.145 * Cb) * S_f / L - 2.0 * OG) / np.pi


def reynolds(r_f, phi_a, omega, nu: float):
    """Roll Reynolds number R_n = 0.512 (r_f φ_a)² ω/ν, ROLL.md (8) (0.512 = 3.22/(2π))."""
    return 0.512 * (np.asarray(r_f) * np.asarray(phi_a)) ** 2 * np.abs(omega) / nu


def kato_cf(Rn, laminar: bool = False):
    """Kato's friction coefficient, ROLL.md (9) (laminar) or (10) (with the turbulent term)."""
    Rn = np.maximum(np.asarray(Rn, float), 1e-300)
    cf = 1.328 * Rn**-0.5
    return cf if laminar else cf + 0.014 * Rn**-0.114


def speed_factor(omega, U, L: float):
    """B_F/B_F0 = 1 + 4.1 U/(ω L), ROLL.md (12)."""
    return 1.0 + 4.1 * np.asarray(U, float) / (np.abs(omega) * L)


def friction(rho, S_f, r_f, omega, phi_a, U, L, nu, laminar: bool = False):
    """B_F (N·m·s/rad) of ROLL.md (11)-(12); ω, φ_a (rad), U broadcast."""
    omega, phi_a = np.abs(np.asarray(omega, float)), np.maximum(np.asarray(phi_a, float), 1e-12)
    cf = kato_cf(reynolds(r_f, phi_a, omega, nu), laminar)
    return 4.0 / (3.0 * np.pi) * rho * S_f * r_f**3 * omega * phi_a * cf * speed_factor(omega, U, L)


def friction_closed_form(rho, S_f, r_f, omega, phi_a, nu):
    """Kato's closed form at zero speed, 0.787 ρ S_f r_f² √(ων) [1 + 0.00814 (r_f² φ_a² ω/ν)^0.386]
    (Himeno 1981 as quoted in ROLL.md (11)); equal to :func:`friction` at U = 0 to the rounding of its
    constants (about 0.1 %)."""
    omega = np.abs(np.asarray(omega, float))
    return 0.787 * rho * S_f * r_f**2 * np.sqrt(omega * nu) * (1.0 + 0.00814 * (r_f**2 * phi_a**2 * omega / nu) ** 0.386)
