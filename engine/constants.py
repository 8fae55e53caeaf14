"""Physical constants: the one place they are written.

A signature's ``rho=None`` or ``g=None`` means "the default from here".
"""

import math

G = 9.80665
"""Standard gravity, m/s²."""

RHO_SEA = 1025.0
"""Sea-water density, kg/m³ (the default)."""

RHO_FRESH = 1000.0
"""Fresh-water density, kg/m³ (model basins; seed 001 Fig. 5)."""

RHO = RHO_SEA
"""Default density, kg/m³."""

NU = 1.14e-6
"""Kinematic viscosity of water, m²/s (the value of Ikeda's roll-damping programs; engine/roll)."""


def resolve(rho=None, g=None):
    """Return ``(rho, g)`` with ``None`` replaced by the defaults above.

    Raises :class:`engine.InputError` naming ``rho`` or ``g`` when a given value is not a finite
    positive number (a negative density would give finite nonsense, zero gives NaN).
    """
    from .errors import Problems

    problems = Problems()
    out = []
    for name, value, default, allowed in (
        ("rho", rho, RHO, "a water density > 0 kg/m³ (sea water 1025, fresh water 1000)"),
        ("g", g, G, "a gravitational acceleration > 0 m/s² (standard 9.80665)"),
    ):
        if value is None:
            out.append(default)
            continue
        try:
            v = float(value)
        except (TypeError, ValueError):
            problems.add(name, value, allowed)
            out.append(default)
            continue
        if not (math.isfinite(v) and v > 0.0):
            problems.add(name, value, allowed)
        out.append(v)
    problems.raise_if_any()
    return out[0], out[1]
