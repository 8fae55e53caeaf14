"""The wave spectrum in encounter frequency, for plots only (SEAWAY.md (15)-(17)).

Statistics never use it: they integrate in wave frequency (engine.seaway.responses). With c = U cos μ/g,
ω_e = ω − cω² (15); in following and quartering seas (c > 0) three wave frequencies give one |ω_e| (17):
ω1,2 = [1 ∓ √(1 − 4cω_e)]/(2c) for 0 < ω_e < 1/(4c), ω3 = [1 + √(1 + 4cω_e)]/(2c) (ω_e < 0, waves overtaken,
counted at |ω_e|); S_e(|ω_e|) = Σ_k S(ω_k)/|1 − 2cω_k| (16), singular (integrably) at ω_e = 1/(4c).
"""

from __future__ import annotations

import numpy as np


def wave_frequencies(omega_e_abs, U, mu_rad, g):
    """The wave frequencies (n_branch, …) that meet |ω_e| (NaN where a branch does not exist): ω1, ω2, ω3
    for c > 0 (17); the one root [−1 + √(1 + 4|c|ω_e)]/(2|c|) for head and bow seas (c < 0); ω_e itself
    for c = 0."""
    we = np.asarray(omega_e_abs, float)
    c = U * np.cos(mu_rad) / g
    if abs(c) < 1e-12:
        return we[None]
    if c < 0:
        a = -c
        return ((-1.0 + np.sqrt(1.0 + 4.0 * a * we)) / (2.0 * a))[None]
    disc = 1.0 - 4.0 * c * we
    ok = disc >= 0
    r = np.sqrt(np.where(ok, disc, 0.0))
    w1 = np.where(ok, (1.0 - r) / (2.0 * c), np.nan)
    w2 = np.where(ok, (1.0 + r) / (2.0 * c), np.nan)
    w3 = (1.0 + np.sqrt(1.0 + 4.0 * c * we)) / (2.0 * c)
    return np.stack([w1, w2, w3])


def encounter_spectrum(omega_e_abs, density, U, mu_rad, g):
    """S_e(|ω_e|), m²·s/rad, summed over the branches (16)-(17); ``density`` is S(ω) (a callable)."""
    w = wave_frequencies(omega_e_abs, U, mu_rad, g)
    c = U * np.cos(mu_rad) / g
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = np.where(np.isfinite(w), density(np.nan_to_num(w)) / np.abs(1.0 - 2.0 * c * np.nan_to_num(w)), 0.0)
    return terms.sum(axis=0)
