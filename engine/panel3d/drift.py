"""Mean drift force at zero speed from the 3D far field: the far-field (Maruo) formula on Capytaine's
Kochin functions.

With the Kochin functions of the diffraction problem H_7(θ) and of the radiation problems H_j(θ)
(solve.py, on :data:`solve.THETA`, Capytaine's conventions) and Capytaine's motions X_j^c, the free body's
far-field amplitude is H(θ) = i (H_7(θ) + Σ_j H_j(θ) X_j^c), and for one regular wave of direction β_c
in deep water (wavenumber m = ω²/g)

    F̄_x = −2πρω cos β_c Im H(β_c) − 2πρ m² ∫_0^{2π} |H(θ)|² cos θ dθ,

the k = l term of ``capytaine.post_pro.mean_drift_force.far_field_mean_drift_force`` (Capytaine 3.0),
here in numpy: that function's xarray path costs about 2 s per frequency, this one microseconds
(tests/test_panel3d_run.py checks the two agree). SeaSheet's motions map to Capytaine's by
X^c = −S·conj(X), the inverse of solve.py's map. The added resistance at U = 0 is −F̄_x per ζ_a² (API.md:
positive opposing forward motion, a force toward −x).
"""

from __future__ import annotations

import numpy as np

from .solve import N_THETA, SIGN, THETA


def far_field_amplitude(kochin_rad, kochin_dif, motions):
    """H(θ) (n_h, n_θ) of the module docstring: kochin_rad (6, n_θ), kochin_dif (n_h, n_θ), motions (n_h, 6)
    SeaSheet's RAOs about G."""
    Xc = -SIGN * np.conj(np.asarray(motions))  # (n_h, 6) Capytaine's convention
    return 1j * (np.asarray(kochin_dif) + Xc @ np.asarray(kochin_rad))


def added_resistance(omega: float, headings_rad, kochin_rad, kochin_dif, motions, rho: float, g: float) -> np.ndarray:
    """−F̄_x/ζ_a² (N/m²) per heading at wave frequency ``omega`` (rad/s), deep water (module docstring)."""
    beta_c = np.mod(-np.asarray(headings_rad, float), 2.0 * np.pi)  # (n_h,)
    H = far_field_amplitude(kochin_rad, kochin_dif, motions)  # (n_h, n_θ)
    m = omega**2 / g
    Hb = np.array([np.interp(b, THETA, h.real) + 1j * np.interp(b, THETA, h.imag) for b, h in zip(beta_c, H)])
    inside = slice(4, 4 + N_THETA + 1)  # θ from 0 to 2π inclusive
    integral = np.trapezoid(np.abs(H[:, inside]) ** 2 * np.cos(THETA[inside]), THETA[inside], axis=-1)
    fx = -2.0 * np.pi * rho * omega * np.cos(beta_c) * Hb.imag - 2.0 * np.pi * rho * m**2 * integral
    return -fx


def added_resistance_capytaine(omega, headings_rad, kochin_rad, kochin_dif, motions, rho, g) -> np.ndarray:
    """:func:`added_resistance` through Capytaine's own ``far_field_mean_drift_force`` (the check)."""
    import xarray as xr
    from capytaine.post_pro.mean_drift_force import far_field_mean_drift_force

    from .solve import DOFS

    bc = np.mod(-np.asarray(headings_rad, float), 2.0 * np.pi)
    Xc = -SIGN * np.conj(np.asarray(motions))
    dofs = list(DOFS)
    ds = xr.Dataset(
        {"kochin_diffraction": (("omega", "wave_direction", "theta"), np.asarray(kochin_dif)[None]),
         "kochin_radiation": (("omega", "radiating_dof", "theta"), np.asarray(kochin_rad)[None])},
        coords={"omega": [float(omega)], "wave_direction": bc, "theta": THETA, "radiating_dof": dofs,
                "wavenumber": ("omega", [omega**2 / g]), "water_depth": np.inf, "rho": rho, "g": g})
    X = xr.DataArray(Xc[None], dims=("omega", "wave_direction", "radiating_dof"),
                     coords={"omega": [float(omega)], "wave_direction": bc, "radiating_dof": dofs})
    fx = far_field_mean_drift_force(X, ds)["drift_force_surge"].values[0]
    return -np.real(np.diagonal(fx))
