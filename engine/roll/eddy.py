"""Eddy-making roll damping of the naked hull, per section, Ikeda, Himeno & Tanaka (1978b), ROLL.md (17)-(28).

    B'_E0 = (4/(3π)) ρ d⁴ ω φ_a C_R                                                    (17) per unit length
    C_R = (r_max/d)² C_P [(1 − f1 R/d)(1 − OG/d − f1 R/d) + f2 (H0 − f1 R/d)²]        (18)
    f1 = ½[1 + tanh(20(σ − 0.7))],  f2 = ½(1 − cos πσ) − 1.5(1 − e^(−5(1−σ))) sin² πσ  (19)
    C_P = ½[0.87 e^(−γ) − 4 e^(−0.187γ) + 3]                                          (20)
    γ = √π f3 [r_max + (2M/H) √(A0² + B0²)] / [2d (1 − OG/d) √(H0′ σ′)]               (21)
    f3 = 1 + 4 exp(−1.65e5 (1−σ)²),  H0′ = H0/(1 − OG/d),  σ′ = (σ − OG/d)/(1 − OG/d) (22)
    Lewis form: M, r_max(ψ), ψ ∈ {0, ½ arccos[a1(1+a3)/(4a3)]}, A0, B0, H               (23)-(26)
    B_E = B_E0 (0.04K)²/(1 + (0.04K)²),  K = ωL/U                                      (28) speed factor

Sectional d, H0 = B_s/(2d), σ and R; OG (+ down) is the ship's. A section that is a circle about the
roll axis (a semicircle rolling about its centre) moves only tangentially: it has no normal velocity,
hence no separation and no eddy, and its B'_E0 is 0 (ROLL.md's regression is not exactly 0 there).
"""

from __future__ import annotations

import numpy as np


def lewis_coefficients(H0, sigma):
    """(a1, a3) of a Lewis form with half-breadth/draught H0 and area coefficient σ, ROLL.md (26)."""
    H0, sigma = np.asarray(H0, float), np.asarray(sigma, float)
    q = (H0 - 1.0) / (H0 + 1.0)
    C1 = (3.0 + 4.0 * sigma / np.pi) + (1.0 - 4.0 * sigma / np.pi) * q**2
    a3 = (-C1 + 3.0 + np.sqrt(np.maximum(9.0 - 2.0 * C1, 0.0))) / C1
    return (1.0 + a3) * q, a3


def _rmax_at(psi, a1, a3, M):
    """r_max(ψ) of ROLL.md (23)."""
    return M * np.hypot((1 + a1) * np.sin(psi) - a3 * np.sin(3 * psi), (1 - a1) * np.cos(psi) + a3 * np.cos(3 * psi))


def pressure_coefficient_terms(breadth, draught, sigma, OG):
    """(r_max, γ) of a section, ROLL.md (21)-(25); arrays broadcast over sections."""
    B, d, sigma = (np.asarray(a, float) for a in (breadth, draught, sigma))
    H0 = B / (2.0 * d)
    a1, a3 = lewis_coefficients(H0, sigma)
    M = B / (2.0 * (1.0 + a1 + a3))
    arg = np.divide(a1 * (1.0 + a3), 4.0 * a3, out=np.full(a3.shape, 2.0), where=np.abs(a3) > 1e-12)
    psi2 = 0.5 * np.arccos(np.clip(arg, -1.0, 1.0))
    r1, r2 = _rmax_at(0.0, a1, a3, M), _rmax_at(psi2, a1, a3, M)
    psi = np.where(r2 > r1, psi2, 0.0)  # (24): the ψ of the larger r_max
    rmax = np.maximum(r1, r2)
    A0 = (-2 * a3 * np.cos(5 * psi) + a1 * (1 - a3) * np.cos(3 * psi)
          + ((6 - 3 * a1) * a3**2 + (a1**2 - 3 * a1) * a3 + a1**2) * np.cos(psi))
    B0 = (-2 * a3 * np.sin(5 * psi) + a1 * (1 - a3) * np.sin(3 * psi)
          + ((6 + 3 * a1) * a3**2 + (3 * a1 + a1**2) * a3 + a1**2) * np.sin(psi))
    H = 1 + a1**2 + 9 * a3**2 + 2 * a1 * (1 - 3 * a3) * np.cos(2 * psi) - 6 * a3 * np.cos(4 * psi)
    f3 = 1.0 + 4.0 * np.exp(-1.65e5 * (1.0 - sigma) ** 2)
    og = OG / d
    H0p, sigp = H0 / (1.0 - og), (sigma - og) / (1.0 - og)
    gamma = (np.sqrt(np.pi) * f3 * (rmax + 2.0 * M / H * np.hypot(A0, B0))
             / (2.0 * d * (1.0 - og) * np.sqrt(np.maximum(H0p * sigp, 1e-300))))
    return rmax, gamma


def eddy_coefficient(breadth, draught, sigma, bilge_radius, OG):
    """C_R of ROLL.md (18)-(22) per section (dimensionless)."""
    B, d, sigma, R = (np.asarray(a, float) for a in (breadth, draught, sigma, bilge_radius))
    H0, og, m = B / (2.0 * d), OG / d, R / d
    rmax, gamma = pressure_coefficient_terms(B, d, sigma, OG)
    f1 = 0.5 * (1.0 + np.tanh(20.0 * (sigma - 0.7)))
    f2 = 0.5 * (1.0 - np.cos(np.pi * sigma)) - 1.5 * (1.0 - np.exp(-5.0 * (1.0 - sigma))) * np.sin(np.pi * sigma) ** 2
    CP = 0.5 * (0.87 * np.exp(-gamma) - 4.0 * np.exp(-0.187 * gamma) + 3.0)
    return (rmax / d) ** 2 * CP * ((1.0 - f1 * m) * (1.0 - og - f1 * m) + f2 * (H0 - f1 * m) ** 2)


def sectional_eddy(rho, breadth, draught, sigma, bilge_radius, OG, omega, phi_a, circular=None):
    """B'_E0 per unit length (N·s/rad), ROLL.md (17): omega, phi_a (…, 1) against sections (n_sec,) -> (…, n_sec).

    Zero at sections without breadth or draught and at ``circular`` ones (module docstring).
    """
    B, d = np.asarray(breadth, float), np.asarray(draught, float)
    live = (B > 0) & (d > 0)
    if circular is not None:
        live &= ~np.asarray(circular, bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        CR = np.where(live, eddy_coefficient(np.where(live, B, 1.0), np.where(live, d, 1.0), sigma,
                                             bilge_radius, OG), 0.0)
    CR = np.where(np.isfinite(CR), CR, 0.0)
    return 4.0 / (3.0 * np.pi) * rho * d**4 * np.abs(omega) * phi_a * CR


def speed_factor(omega, U, L: float):
    """B_E/B_E0 = (0.04K)²/(1 + (0.04K)²), K = ωL/U, ROLL.md (28); 1 at U = 0."""
    U = np.abs(np.asarray(U, float))
    q = U / (0.04 * np.maximum(np.abs(omega), 1e-300) * L)  # 1/(0.04K)
    return 1.0 / (1.0 + q**2)
