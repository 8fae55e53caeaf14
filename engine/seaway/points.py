"""Motions at a point from the 6-DOF RAOs (SEAWAY.md §2.1-2.2, rewritten in the engine's axes).

Engine axes (API.md): x forward, y starboard, z down, origin O at midship on the waterline; rotations
(η4, η5, η6) by the right-hand rule in those axes: roll + starboard down, pitch + bow up, yaw + bow to
starboard. The small-angle displacement of a point r = (x, y, z) from O is s = ξ + θ × r
(SEAWAY.md (25)-(27) in these axes):

    s_x = η1 + z η5 − y η6,   s_y = η2 + x η6 − z η4,   s_z = η3 + y η4 − x η5   (z down).

Velocity and acceleration: i ω_e s and −ω_e² s (time factor e^{iω_e t}, SEAWAY.md (28)). The lateral
acceleration felt in ship axes (what an accelerometer or a person reads) adds gravity's component:
a_y,felt = −ω_e² s_y − g η4 (SEAWAY.md (29) with y to starboard: heeled starboard-down, η4 > 0, the
specific force points to port). Relative vertical motion against the local undisturbed incident wave,
SEAWAY.md (30): H_rel = s_z − e^{−ik(x cos β + y sin β)} (downward; the incident elevation of amplitude 1
at O is the phase reference, API.md). Dynamic swell-up and the ship's own waves are NOT modelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import Problems


@dataclass(frozen=True)
class Point:
    """A named point on the ship in engine axes: x forward from midship, y to starboard, z down from the
    waterline (m). A keel point has z = local draught > 0; a deck point z = −freeboard < 0."""

    name: str
    x_m: float
    y_m: float = 0.0
    z_m: float = 0.0

    def __post_init__(self):
        p = Problems()
        if not (isinstance(self.name, str) and self.name.strip() and "@" not in self.name):
            p.add("point.name", self.name, "a non-empty name without '@'")
        for f in ("x_m", "y_m", "z_m"):
            v = getattr(self, f)
            try:
                ok = math.isfinite(float(v)) and abs(float(v)) <= 2000.0
            except (TypeError, ValueError):
                ok = False
            if not ok:
                p.add(f"point {self.name}.{f[0]}", v, "a finite coordinate in m (|value| ≤ 2000)")
        p.raise_if_any()

    @property
    def r(self) -> np.ndarray:
        """(3,) position from O, m."""
        return np.array([self.x_m, self.y_m, self.z_m], float)


def displacement(rao_o, r):
    """s (…, 3) of point ``r`` (3,) from the RAOs about O ``rao_o`` (…, 6): module docstring."""
    x, y, z = (float(v) for v in r)
    e = [rao_o[..., j] for j in range(6)]
    return np.stack([e[0] + z * e[4] - y * e[5], e[1] + x * e[5] - z * e[3], e[2] + y * e[3] - x * e[4]], axis=-1)


def velocity(s, omega_e):
    """i ω_e s, SEAWAY.md (28); ``omega_e`` broadcasts against s without its last axis."""
    return 1j * omega_e[..., None] * s


def acceleration(s, omega_e):
    """−ω_e² s, SEAWAY.md (28)."""
    return -(omega_e[..., None] ** 2) * s


def lateral_felt(s_y, roll, omega_e, g):
    """a_y,felt = −ω_e² s_y − g η4 (module docstring; SEAWAY.md (29) in engine axes)."""
    return -(omega_e**2) * s_y - g * roll


def incident_wave(k0, x, y, beta_rad):
    """e^{−ik(x cos β + y sin β)}: the incident elevation (down) at (x, y) per unit amplitude at O, seed 001 (4)."""
    return np.exp(-1j * k0 * (x * np.cos(beta_rad) + y * np.sin(beta_rad)))


def relative_motion(s_z, k0, x, y, beta_rad):
    """H_rel = s_z − ζ(x, y) (down-positive; swell-up not modelled), SEAWAY.md (30)."""
    return s_z - incident_wave(k0, x, y, beta_rad)
