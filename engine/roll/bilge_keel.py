"""Bilge-keel roll damping, normal force and hull pressure, per section: Ikeda, Komatsu, Himeno & Tanaka
(1976), Himeno (1981); ROLL.md (30a)-(30g).

    f = 1 + 0.3 exp[−160(1 − σ)]                                              (30a) velocity increase
    r = d √{[H0 − (1 − √2/2) R/d]² + [1 − OG/d − (1 − √2/2) R/d]²}             (30b) axis to keel
    C_D = 22.5 b/(π r φ_a f) + 2.4                                             (30c)
    B'_BKN = (8/(3π)) ρ r³ ω φ_a b f² C_D          (the pair of keels, per unit length)    (30d)
    B'_BKH = (4/(3π)) ρ r² ω φ_a d² f² I,  I = −A C_p⁻ + B C_p⁺                (30e)-(30g)
    C_p⁺ = 1.2,  C_p⁻ = −22.5 b/(π r φ_a f) − 1.2,  S0 = 0.3 π f r φ_a + 1.95 b

The readings settled in docs/roll.md ("Open points"): f² in both components (the keel and the hull
near it see the local velocity f·r·φ̇ and the forces are quadratic in it), m7² and (H0 − 0.215 m1) in
A and B (dimensional consistency: A and B are products of two lengths over d²; 1/m1 would be singular
for a sharp bilge), 0.0651 in m5 and m6; (8/3π) counts both keels (per keel B2 = ½ρ C_D b (f r)² r).
Independent of speed ([H81], [IHT78a]); the keel-lift term at speed and the keel wave term are not
modelled (ROLL.md (30h), (30i)).
"""

from __future__ import annotations

import numpy as np

CP_PLUS = 1.2
_K = 1.0 - np.sqrt(2.0) / 2.0


def keel_radius(breadth, draught, bilge_radius, OG):
    """r of ROLL.md (30b), m: the roll axis to the keel root at 45° on a circular bilge."""
    d = np.asarray(draught, float)
    H0, m = np.asarray(breadth, float) / (2.0 * d), np.asarray(bilge_radius, float) / d
    return d * np.hypot(H0 - _K * m, 1.0 - OG / d - _K * m)


def velocity_factor(sigma):
    """f of ROLL.md (30a)."""
    return 1.0 + 0.3 * np.exp(-160.0 * (1.0 - np.asarray(sigma, float)))


def normal_force(rho, b_keel, r, f, omega, phi_a):
    """B'_BKN per unit length of keel (pair), N·s/rad, ROLL.md (30c)-(30d); arrays broadcast."""
    CD = 22.5 * b_keel / (np.pi * r * phi_a * f) + 2.4
    return 8.0 / (3.0 * np.pi) * rho * r**3 * np.abs(omega) * phi_a * b_keel * f**2 * CD


def pressure_integral(breadth, draught, bilge_radius, OG, b_keel, r, f, phi_a):
    """I = −A C_p⁻ + B C_p⁺ of ROLL.md (30f)-(30g) (dimensionless); arrays broadcast."""
    d = np.asarray(draught, float)
    H0, R = np.asarray(breadth, float) / (2.0 * d), np.asarray(bilge_radius, float)
    m1, m2 = R / d, OG / d
    m3, m4 = 1.0 - m1 - m2, H0 - m1
    den = (H0 - 0.215 * m1) * (1.0 - 0.215 * m1)
    m5 = (0.414 * H0 + 0.0651 * m1**2 - (0.382 * H0 + 0.0106) * m1) / den
    m6 = (0.414 * H0 + 0.0651 * m1**2 - (0.382 + 0.0106 * H0) * m1) / den
    S0 = 0.3 * np.pi * f * r * phi_a + 1.95 * b_keel
    long = S0 > np.pi * R / 4.0
    m7 = np.where(long, S0 / d - np.pi * m1 / 4.0, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        short = 1.414 * m1 * (1.0 - np.cos(np.where(R > 0, S0 / np.where(R > 0, R, 1.0), 0.0)))
    m8 = np.where(long, m7 + 0.414 * m1, m7 + short)
    A = (m3 + m4) * m8 - m7**2
    B = m2**2 / (3.0 * (H0 - 0.215 * m1)) + (1.0 - m1) ** 2 * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1)) + m1 * (
        m3 * m5 + m4 * m6)
    cp_minus = -22.5 * b_keel / (np.pi * r * phi_a * f) - 1.2
    return -A * cp_minus + B * CP_PLUS


def hull_pressure(rho, breadth, draught, bilge_radius, OG, b_keel, r, f, omega, phi_a):
    """B'_BKH per unit length of keel, N·s/rad, ROLL.md (30e)."""
    d = np.asarray(draught, float)
    I = pressure_integral(breadth, draught, bilge_radius, OG, b_keel, r, f, phi_a)
    return 4.0 / (3.0 * np.pi) * rho * r**2 * np.abs(omega) * phi_a * d**2 * f**2 * I


def sectional_bilge_keel(rho, breadth, draught, sigma, bilge_radius, OG, b_keel, omega, phi_a):
    """(B'_BKN, B'_BKH) per unit length: omega, phi_a (…, 1) against sections (n_sec,) -> (…, n_sec) each.

    Zero at sections without breadth or draught (outside a keel's span the caller weights them by 0).
    """
    B, d = np.asarray(breadth, float), np.asarray(draught, float)
    live = (B > 0) & (d > 0)
    Bs, ds = np.where(live, B, 1.0), np.where(live, d, 1.0)
    r = keel_radius(Bs, ds, bilge_radius, OG)
    f = velocity_factor(sigma)
    phi_a = np.maximum(phi_a, 1e-9)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        bn = normal_force(rho, b_keel, r, f, omega, phi_a)
        bh = hull_pressure(rho, Bs, ds, bilge_radius, OG, b_keel, r, f, omega, phi_a)
    bn = np.where(live & np.isfinite(bn), bn, 0.0)
    bh = np.where(live & np.isfinite(bh), bh, 0.0)
    return bn, bh
