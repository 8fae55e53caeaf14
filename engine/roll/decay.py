"""A simulated roll-decay curve from the same damping model, ROLL.md (3)-(4).

    (I + A44) φ̈ + B1 φ̇ + B2 φ̇|φ̇| + C44 φ = 0,   φ(0) = φ0, φ̇(0) = 0

B1 and B2 come from the equivalent linear B_eq(φ_a) at the roll natural frequency, fitted as
B_eq = B1 + (8/(3π)) ω φ_a B2 through φ_a = φ0 and φ0/2 (the quadratic components, eddy and bilge
keels, carry the φ_a term; ROLL.md (3)). Integrated by the classical 4th-order Runge-Kutta method at 60
steps per natural period; the extinction Δφ per half cycle against the mean amplitude is what designers
compare with decay tests (ROLL.md (4)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class DecayCurve:
    """A roll-decay time series and its model."""

    t: np.ndarray  # (n,) s
    roll: np.ndarray  # (n,) rad
    omega_n: float  # natural frequency, rad/s
    B1: float  # linear damping, N·m·s/rad
    B2: float  # quadratic damping, N·m·s²/rad²
    inertia: float  # I + A44, kg·m²
    c44: float  # N·m/rad

    @property
    def zeta_initial(self) -> float:
        """Equivalent fraction of critical at the initial amplitude, B_eq/(2 ω_n (I + A44))."""
        beq = self.B1 + 8.0 / (3.0 * math.pi) * self.omega_n * abs(float(self.roll[0])) * self.B2
        return beq / (2.0 * self.omega_n * self.inertia)


def fit_b1_b2(damping, omega_n: float, phi0: float) -> tuple[float, float]:
    """(B1, B2) of B_eq(φ) = B1 + (8/3π) ω_n φ B2 through φ0 and φ0/2; damping(φ) -> B_eq (N·m·s/rad)."""
    b_full, b_half = float(damping(phi0)), float(damping(0.5 * phi0))
    slope = (b_full - b_half) / (0.5 * phi0)
    B1 = b_full - slope * phi0
    return max(B1, 0.0), max(slope * 3.0 * math.pi / (8.0 * omega_n), 0.0)


def simulate(inertia: float, c44: float, B1: float, B2: float, phi0: float, cycles: float = 10.0,
             steps_per_period: int = 60) -> DecayCurve:
    """Free roll decay from φ0 (rad) at rest: the :class:`DecayCurve` over ``cycles`` natural periods."""
    wn = math.sqrt(c44 / inertia)
    T = 2.0 * math.pi / wn
    n = int(cycles * steps_per_period) + 1
    h = T / steps_per_period

    def acc(p, v):
        return -(B1 * v + B2 * v * abs(v) + c44 * p) / inertia

    t = np.arange(n) * h
    phi = np.empty(n)
    p, v = float(phi0), 0.0
    for i in range(n):  # a scalar ODE: a short loop in time (no panels or sections involved)
        phi[i] = p
        k1p, k1v = v, acc(p, v)
        k2p, k2v = v + 0.5 * h * k1v, acc(p + 0.5 * h * k1p, v + 0.5 * h * k1v)
        k3p, k3v = v + 0.5 * h * k2v, acc(p + 0.5 * h * k2p, v + 0.5 * h * k2v)
        k4p, k4v = v + h * k3v, acc(p + h * k3p, v + h * k3v)
        p += h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p)
        v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return DecayCurve(t=t, roll=phi, omega_n=wn, B1=B1, B2=B2, inertia=inertia, c44=c44)


def decay_of_run(result, i_speed: int = 0, i_heading: int = 0, phi0_deg: float = 10.0, cycles: float = 10.0):
    """The decay curve of a strip run with viscous roll damping at one speed and heading.

    The natural frequency solves ω² = C44/(M44 + a44(ω)) on the run's encounter frequencies (linear
    interpolation); B_eq(φ) is the wave part interpolated there plus the run's viscous components at φ.
    None when the run has no viscous roll damping or no root in its frequency range.
    """
    rd = getattr(result, "roll_damping", None)
    if rd is None:
        return None
    we = np.abs(np.asarray(result.omega_e[i_speed, i_heading], float))
    a44 = np.asarray(result.added_mass[i_speed, i_heading, :, 3, 3], float)
    wave = rd.grid("wave")[i_speed, i_heading]
    c44 = float(result.restoring[3, 3])
    I44 = float(result.mass) * float(result.particulars.kxx) ** 2
    order = np.argsort(we)
    we, a44, wave = we[order], a44[order], wave[order]
    f = we**2 * (I44 + a44) - c44
    ok = np.isfinite(f)
    we, a44, wave, f = we[ok], a44[ok], wave[ok], f[ok]
    cross = np.flatnonzero(np.sign(f[:-1]) != np.sign(f[1:]))
    if cross.size == 0:
        return None
    j = int(cross[0])
    t = f[j] / (f[j] - f[j + 1])
    wn = float(we[j] + t * (we[j + 1] - we[j]))
    a_n = float(a44[j] + t * (a44[j + 1] - a44[j]))
    bw = float(wave[j] + t * (wave[j + 1] - wave[j]))
    U = float(result.speed[i_speed])
    model = rd.model()

    def damping(phi):
        return bw + float(sum(v[0] for v in model.viscous(np.array([wn]), np.array([phi]), U).values()))

    B1, B2 = fit_b1_b2(damping, wn, math.radians(phi0_deg))
    return simulate(I44 + a_n, c44, B1, B2, math.radians(phi0_deg), cycles)
