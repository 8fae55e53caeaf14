"""Motion equations about G, seed 001 (111)-(115), solved as the longitudinal (1, 3, 5) and lateral
(2, 4, 6) sets, which do not couple on a port-starboard symmetric hull.

    Σ_k [−ω² (M_jk + a_jk) + iω b_jk + c_jk] X_k = E_j        (111) with F^R = −Σ((iω)² a + iω b) X (49)

M is diagonal: ρ∇ for j = 1..3 and ρ∇κ_j² for j = 4..6 (112). An optional linear viscous roll
damping adds ``2 ζ √(c44 (M44 + a44(ω)))`` to b44 (off by default; the seed has none).
"""

from __future__ import annotations

import numpy as np

LONGITUDINAL = (0, 2, 4)
LATERAL = (1, 3, 5)


def mass_matrix(mass: float, kxx: float, kyy: float, kzz: float) -> np.ndarray:
    """Rigid-body mass matrix about G, seed 001 (112): (6, 6)."""
    return np.diag([mass, mass, mass, mass * kxx**2, mass * kyy**2, mass * kzz**2])


def roll_damping(ratio: float, a44: np.ndarray, M44: float, c44: float) -> np.ndarray:
    """Linear viscous roll damping ``2 ζ √(c44 (M44 + a44))`` (N·m·s/rad), shape of a44."""
    if ratio <= 0:
        return np.zeros_like(a44)
    return 2.0 * ratio * np.sqrt(np.maximum(c44 * (M44 + a44), 0.0))


# The warning a roll RAO carries while it has no viscous roll damping (engine.pipeline's plan notes; the
# GUI's roll plot and the report show it): until viscous roll damping is modelled, this is the reader's cue.
ROLL_UNDAMPED_NOTE = (
    "roll RAO without viscous roll damping (StripOptions.roll_damping_ratio = 0, the default; --roll-damping in "
    "seasheet run): only the wave damping of strip theory limits roll, which for a ship is a small part of its "
    "real roll damping, so near the roll natural frequency the roll RAO (and the sway and yaw it drives) is far "
    "too large; give a roll damping ratio (a fraction of critical) until viscous roll damping is modelled")


def roll_undamped(ratio: float, headings_deg) -> bool:
    """True when roll is excited (a heading off the centre line, sin β ≠ 0) and ``ratio`` adds no damping."""
    beta = np.deg2rad(np.asarray(headings_deg, dtype=float))
    return ratio <= 0 and bool(np.any(np.abs(np.sin(beta)) > 1e-9))


def system_matrix(a: np.ndarray, b: np.ndarray, C: np.ndarray, M: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """``−ω²(M + a) + iω b + C`` of (111): complex (n_c, 6, 6)."""
    w = omega[:, None, None]
    return -(w**2) * (M + a) + 1j * w * b + C


def solve_motions(A: np.ndarray, E: np.ndarray) -> np.ndarray:
    """Complex motions about G per unit wave amplitude, seed 001 (111)/(115): (n_c, 6).

    A: (n_c, 6, 6) from :func:`system_matrix`; E: (n_c, 6) exciting force about G.
    Conditions whose set is singular or not finite come back NaN.
    """
    X = np.full(E.shape, np.nan + 0j)
    for idx in (LONGITUDINAL, LATERAL):
        ix = list(idx)
        As = A[:, ix][:, :, ix]  # (n_c, 3, 3)
        Es = E[:, ix]  # (n_c, 3)
        ok = np.all(np.isfinite(As), axis=(1, 2)) & np.all(np.isfinite(Es), axis=1)
        ok &= np.abs(np.linalg.det(np.where(ok[:, None, None], As, np.eye(3)))) > 0
        if np.any(ok):
            X[np.ix_(ok, ix)] = np.linalg.solve(As[ok], Es[ok][..., None])[..., 0]
    return X
