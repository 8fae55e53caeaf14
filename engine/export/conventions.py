"""From SeaSheet's conventions to the z-up ones of WAMIT and OrcaFlex: axes, headings, phase reference.

SeaSheet (API.md): axes x forward, y starboard, z down, origin O at midship on the waterline; time factor
e^{iωt}; complex amplitudes per unit wave amplitude ζ_a, the phase referred to ζ_a e^{iωt} at O, which is
the elevation measured positive *downward*; heading β = direction of wave travel from +x toward +y
(starboard): 180° head seas, 90° waves from port travelling to starboard.

WAMIT (manual ch. 3) and OrcaFlex (vessel axes) use x forward, y port, z up, and refer phases to the
*upward* elevation at the origin; their heading is the direction of travel from +x toward +y (port).

Conversion, one step each:

1. Axes: the two frames differ by a half turn about x, (x, y, z) → (x, −y, −z). A proper rotation carries
   moments and rotations as it carries forces and translations: the component signs are ``SIGNS`` =
   (+1, −1, −1, +1, −1, −1) for (surge, sway, heave, roll, pitch, yaw); a 6 × 6 matrix takes s_i s_j.
2. Phase reference: the upward elevation at O is Re{A e^{iωt}} with A = −ζ_a, so an amplitude per unit A
   is −1 times the amplitude per unit ζ_a.
3. Together: X_zup,i = −s_i X_SeaSheet,i (an involution: the same map converts back).
4. Heading: the direction of travel measured toward port instead of starboard: θ = (−β) mod 360°
   (head seas 180° → 180°, SeaSheet's 90° (toward starboard) → 270°).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError

SIGNS = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
"""Component signs from SeaSheet's axes (x fwd, y stbd, z down) to z-up axes (x fwd, y port, z up)."""


def amplitude_to_z_up(x) -> np.ndarray:
    """A complex (…, 6) amplitude per ζ_a in SeaSheet's conventions → per upward-elevation amplitude, z-up axes."""
    return -SIGNS * np.asarray(x)


amplitude_from_z_up = amplitude_to_z_up  # the map is its own inverse


def matrix_to_z_up(m) -> np.ndarray:
    """A real (…, 6, 6) matrix (added mass, damping, restoring) in z-up axes: m_ij s_i s_j."""
    return np.asarray(m) * SIGNS[:, None] * SIGNS[None, :]


def heading_to_z_up(beta_deg) -> np.ndarray:
    """SeaSheet's β (deg, toward starboard from +x) → the z-up programs' direction of travel (deg, toward port)."""
    return np.mod(-np.asarray(beta_deg, float), 360.0)


heading_from_z_up = heading_to_z_up


def zero_speed(result, what: str) -> int:
    """The index of Froude number 0 in ``result``, or an InputError naming the export."""
    froude = np.asarray(result.froude, float)
    hit = np.nonzero(froude == 0.0)[0]
    if hit.size == 0:
        raise InputError.single("result", f"Froude numbers {froude.tolist()}",
                                f"a result with Froude number 0: {what} is written for zero speed only")
    return int(hit[0])


def text_lines(*blocks) -> str:
    """Lines joined with newlines, ending in one."""
    return "\n".join(line for block in blocks for line in block) + "\n"
