"""Equivalent linearisation of the amplitude-dependent roll damping, ROLL.md (3) and §2.6.

Ikeda's components are equivalent linear values at a roll amplitude φ_a (energy per cycle). A roll RAO
computed with them holds for one amplitude, so every RAO is labelled with the amplitude it was
linearised at:

* at a fixed roll amplitude: B(φ_a) once;
* in regular waves of amplitude ζ_a: φ_a = ζ_a |X4(B(φ_a))| solved per condition (:func:`consistent`);
* in a sea state (stochastic linearisation, Roberts & Spanos): B_eq = B1 + √(8/π) σ_φ̇ B2 for the
  damping moment B1 φ̇ + B2 φ̇|φ̇|, solved for σ_φ̇² = ∫ ω_e² |X4|² S(ω) dω (:func:`stochastic`; for a
  strip run in a sea state with spreading, per speed and heading: engine/seaway/roll_stochastic.py,
  ``engine.seaway(..., roll_linearisation="stochastic")``).

The fixed point φ = F(φ) is found on log φ by regula falsi with the Illinois modification inside the
bracket [φ_min, F(φ_min)] (F decreases as the damping grows with φ): TOL relative change in φ_a,
at most MAX_ITER evaluations of F; conditions that miss it are reported, never hidden.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

TOL = 1e-4  # relative tolerance on the roll amplitude (or σ_φ̇): |F(φ) − φ| ≤ TOL·φ
MAX_ITER = 19  # evaluations of F (roll solves) per condition, at most
PHI_MIN = 1e-4  # rad: the lower end of the bracket; a roll below it is taken as converged there
# φ_eq of the stochastic linearisation: (8/3π) ω φ_eq = √(8/π) σ_φ̇ for the quadratic part
STOCHASTIC_FACTOR = math.sqrt(9.0 * math.pi / 8.0)


@dataclass(frozen=True, eq=False)
class FixedPoint:
    """Result of :func:`consistent`: (n,) arrays."""

    x: np.ndarray  # the consistent amplitude (the last iterate where not converged)
    converged: np.ndarray  # bool
    iterations: np.ndarray  # evaluations of F used


def consistent(F, n: int, x_min: float = PHI_MIN, tol: float = TOL, max_iter: int = MAX_ITER) -> FixedPoint:
    """Solve x = F(x) > 0 elementwise for a decreasing F: (n,) -> (n,) (module docstring)."""
    it = np.zeros(n, int)
    lo = np.full(n, float(x_min))
    f_lo = np.asarray(F(lo), float)
    it += 1
    x = np.where(np.isfinite(f_lo), np.maximum(f_lo, 0.0), np.nan)
    done = ~np.isfinite(f_lo) | (f_lo <= x_min)  # no response to speak of: converged at ≈ F(x_min)
    conv = np.isfinite(f_lo) & (f_lo <= x_min)
    hi = np.where(done, x_min * 2, f_lo)
    f_hi = np.asarray(F(hi), float)
    it += ~done
    ok_hi = ~done & (np.abs(f_hi - hi) <= tol * hi)
    x = np.where(ok_hi, hi, x)
    conv |= ok_hi
    done |= ok_hi
    with np.errstate(divide="ignore", invalid="ignore"):
        u_lo, u_hi = np.log(lo), np.log(hi)
        h_lo = np.log(np.maximum(f_lo, 1e-300)) - u_lo
        h_hi = np.log(np.maximum(f_hi, 1e-300)) - u_hi
    side = np.zeros(n, int)
    while np.any(~done) and int(np.max(it[~done])) < max_iter:
        act = ~done
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(act, (u_lo * h_hi - u_hi * h_lo) / (h_hi - h_lo), u_lo)
        u = np.where(np.isfinite(u), u, 0.5 * (u_lo + u_hi))
        xt = np.exp(u)
        f = np.asarray(F(np.where(act, xt, x_min)), float)
        it += act
        h = np.log(np.maximum(f, 1e-300)) - u
        good = act & (np.abs(f - xt) <= tol * xt)
        x = np.where(act, xt, x)
        conv |= good
        done |= good | (act & ~np.isfinite(f))
        upd = act & ~good
        pos = upd & (h > 0)  # root above u: move the lower end
        neg = upd & ~(h > 0)
        # Illinois: halve the function value at the end that stays twice in a row
        h_hi = np.where(pos & (side == 1), 0.5 * h_hi, h_hi)
        h_lo = np.where(neg & (side == -1), 0.5 * h_lo, h_lo)
        u_lo, h_lo = np.where(pos, u, u_lo), np.where(pos, h, h_lo)
        u_hi, h_hi = np.where(neg, u, u_hi), np.where(neg, h, h_hi)
        side = np.where(pos, 1, np.where(neg, -1, side))
    return FixedPoint(x=x, converged=conv, iterations=it)


def regular_waves(damping, response, zeta_a: float, n: int, tol: float = TOL, max_iter: int = MAX_ITER):
    """The roll amplitude consistent with regular waves of amplitude ζ_a (m).

    damping(φ_a) -> (n,) viscous B44 (N·m·s/rad) at roll amplitudes φ_a (n,);
    response(b) -> (n,) roll RAO magnitude |X4| (rad/m) with the viscous b (n,) added.
    Returns the :class:`FixedPoint` of φ_a (rad).
    """
    return consistent(lambda phi: zeta_a * response(damping(phi)), n, tol=tol, max_iter=max_iter)


@dataclass(frozen=True, eq=False)
class Stochastic:
    """Result of :func:`stochastic`."""

    sigma_roll_velocity: float  # σ_φ̇, rad/s
    sigma_roll: float  # σ_φ, rad
    b44: np.ndarray  # (n,) the equivalent viscous B44 at each frequency, N·m·s/rad
    roll_amplitude: np.ndarray  # (n,) φ_eq at which the components were evaluated, rad
    converged: bool
    iterations: int


def stochastic(omega, spectrum, damping, response, omega_e=None, tol: float = TOL, max_iter: int = MAX_ITER):
    """Stochastic linearisation of the roll damping on the RMS roll velocity in a sea state.

    Parameters
    ----------
    omega, spectrum : array (n,)
        Wave frequencies ω (rad/s, ascending) and the wave spectrum S(ω) (m²·s/rad) there; the seaway
        module's spectra give them (``Spectrum.density(omega)``).
    damping : callable
        ``damping(phi_a)`` -> (n,) viscous B44 at each frequency for roll amplitudes φ_a (n,) (rad), e.g.
        a model's components evaluated at the encounter frequencies.
    response : callable
        ``response(b)`` -> (n,) |X4| (rad/m) with the viscous b (n,) added.
    omega_e : array (n,), optional
        Encounter frequencies (default ω): the roll velocity is ω_e X4.

    Returns
    -------
    Stochastic
        σ_φ̇ with B_eq = B1 + √(8/π) σ_φ̇ B2, i.e. the components at φ_eq = √(9π/8) σ_φ̇/|ω_e|.
    """
    omega = np.asarray(omega, float)
    S = np.asarray(spectrum, float)
    we = np.abs(omega if omega_e is None else np.asarray(omega_e, float))
    n = omega.size

    def phi_eq(sig):
        return STOCHASTIC_FACTOR * sig / np.maximum(we, 1e-12)

    def sigma_of(sig):
        b = damping(phi_eq(np.full(n, sig)))
        x = response(b)
        return math.sqrt(max(float(np.trapezoid(we**2 * np.abs(x) ** 2 * S, omega)), 0.0))

    fp = consistent(lambda s: np.array([sigma_of(float(s[0]))]), 1, x_min=1e-6, tol=tol, max_iter=max_iter)
    sig = float(fp.x[0])
    b = damping(phi_eq(np.full(n, sig)))
    x = response(b)
    sroll = math.sqrt(max(float(np.trapezoid(np.abs(x) ** 2 * S, omega)), 0.0))
    return Stochastic(sigma_roll_velocity=sig, sigma_roll=sroll, b44=b, roll_amplitude=phi_eq(np.full(n, sig)),
                      converged=bool(fp.converged[0]), iterations=int(fp.iterations[0]))
