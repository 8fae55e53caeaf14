"""Bilge keels of a hull: the pair's size and place along the length (issue 15; docs/roll.md).

A hull carries at most one pair (port and starboard, the same size), given with
``Hull.with_bilge_keels(engine.BilgeKeels(length, breadth, x_center))``. Only the roll damping reads
them (engine/roll/bilge_keel.py); the strip theory's potential flow does not see them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

from ..errors import Problems


def _f(unit: str, doc: str, default=None):
    md = {"unit": unit, "doc": doc}
    return field(metadata=md) if default is None else field(default=default, metadata=md)


def _real(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass(frozen=True)
class BilgeKeels:
    """A pair of bilge keels (port and starboard, equal).

    Parameters
    ----------
    length : float
        Length of one keel along the hull, m, > 0.
    breadth : float
        Breadth (height) of a keel normal to the hull, m, > 0.
    x_center : float, default 0.0
        Longitudinal position of the keels' middle from midship, positive forward, m.

    Raises
    ------
    engine.InputError
        Naming each field that is not a finite number or not > 0; :meth:`check_on` adds the checks
        against a hull (the keels within its length, the breadth below its half-breadth and draught).

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.BilgeKeels(length=43.75, breadth=0.45).x_center
    0.0
    """

    length: float = _f("m", "Length of one bilge keel along the hull")
    breadth: float = _f("m", "Breadth (height) of a bilge keel normal to the hull")
    x_center: float = _f("m", "Middle of the bilge keels from midship, positive forward", 0.0)

    def __post_init__(self):
        p = Problems()
        for name in ("length", "breadth"):
            v = getattr(self, name)
            if not (_real(v) and v > 0):
                p.add(f"bilge_keels.{name}", v, "a finite length > 0 m")
        if not _real(self.x_center):
            p.add("bilge_keels.x_center", self.x_center, "a finite distance from midship in m")
        p.raise_if_any()

    def span(self) -> tuple[float, float]:
        """(x_aft, x_fwd) of the keels, m from midship."""
        return self.x_center - 0.5 * self.length, self.x_center + 0.5 * self.length

    def check_on(self, x_aft: float, x_fwd: float, B: float, d: float) -> BilgeKeels:
        """Check the keels against a hull spanning [x_aft, x_fwd] of breadth B and draught d; returns self."""
        p = Problems()
        a, f = self.span()
        if a < x_aft - 1e-9 * (x_fwd - x_aft) or f > x_fwd + 1e-9 * (x_fwd - x_aft):
            p.add("bilge_keels.x_center", self.x_center,
                  f"keels within the hull: x_center ± length/2 inside [{x_aft:.6g}, {x_fwd:.6g}] m "
                  f"(the keels span [{a:.6g}, {f:.6g}] m)")
        if self.breadth >= min(0.5 * B, d):
            p.add("bilge_keels.breadth", self.breadth, f"a keel breadth below min(B/2, d) = {min(0.5 * B, d):.6g} m")
        p.raise_if_any()
        return self

    def to_dict(self) -> dict:
        """{length, breadth, x_center} in m (the project file's ``hull.bilge_keels``)."""
        return {f.name: float(getattr(self, f.name)) for f in fields(self)}
