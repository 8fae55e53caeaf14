"""Formula and strip side by side in a sea state: the same statistics on both sides, with deviations.

Both sides go through the same code (engine.seaway.analysis, engine.seaway.operability): only the
transfers differ (formula: seed 000's heave and pitch RAOs and an empirical added resistance; strip:
six DOF and the far field's steady forces). Deviation = (formula − strip)/|strip|, banded by
engine.comparison.DEVIATION_BANDS.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..comparison import deviation_band
from .analysis import seaway
from .operability import operability


@dataclass(frozen=True)
class SideBySide:
    """One quantity from both sides, (n_speed, n_heading), in ``unit``."""

    name: str
    unit: str
    formula: np.ndarray
    strip: np.ndarray

    @property
    def deviation(self) -> np.ndarray:
        """(formula − strip)/|strip| (a fraction; NaN where the strip value is 0 or either is NaN)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(np.abs(self.strip) > 0, (self.formula - self.strip) / np.abs(self.strip), np.nan)

    def bands(self) -> np.ndarray:
        """'green' / 'amber' / 'red' / 'unknown' per entry."""
        d = self.deviation
        return np.vectorize(lambda v: deviation_band(float(v)), otypes=[object])(d)


@dataclass(frozen=True, eq=False)
class SeawayComparison:
    """``quantities[name]``: SideBySide; ``formula``/``strip`` the two SeawayResults (and operabilities)."""

    formula: object
    strip: object
    quantities: dict
    operability_formula: object = None
    operability_strip: object = None
    notes: tuple = field(default_factory=tuple)

    def rows(self):
        """(name, unit, Fn, heading, formula, strip, deviation) for every finite pair."""
        out = []
        fr, hd = self.strip.froude, self.strip.headings_deg
        for q in self.quantities.values():
            d = q.deviation
            for i, fn in enumerate(fr):
                for j, b in enumerate(hd):
                    out.append((q.name, q.unit, float(fn), float(b), float(q.formula[i, j]), float(q.strip[i, j]),
                                float(d[i, j])))
        return out


def compare_sides(strip_result, formula_result, spectrum, *, criteria=None, scatter=None, spreading=None,
                  method="exact", ar_method="liu2020", n_omega=None) -> SeawayComparison:
    """Significant heave and pitch, RMS vertical accelerations at the criteria's points, mean added
    resistance and (with ``scatter`` and ``criteria``) operability, from both sides on the same grid."""
    points = criteria.points if criteria is not None else ()
    kw = {"spreading": spreading, "points": points, "n_omega": n_omega}
    s = seaway(strip_result, spectrum, method=method, **kw)
    f = seaway(formula_result, spectrum, ar_method=ar_method, **kw)
    return compare_results(s, f, criteria=criteria, scatter=scatter, spreading=spreading)


def compare_results(s, f, *, criteria=None, scatter=None, spreading=None) -> SeawayComparison:
    """:func:`compare_sides` from the two sides' SeawayResults already computed (strip ``s``, formula ``f``)."""
    points = criteria.points if criteria is not None else ()
    q = {}
    for name in ("heave", "pitch"):
        q[f"significant {name}"] = SideBySide(f"significant {name} (4√m0)", s.unit(name), f.significant(name),
                                              s.significant(name))
    for p in points:
        n = f"vertical_acceleration@{p.name}"
        q[f"rms {n}"] = SideBySide(f"RMS vertical acceleration at {p.name}", "m/s²", f.rms(n), s.rms(n))
    q["mean added resistance"] = SideBySide("mean added resistance", "N", f.mean_added_resistance,
                                            s.mean_added_resistance)
    of = os_ = None
    notes = list(dict.fromkeys(f.notes + s.notes))
    if scatter is not None and criteria is not None:
        of = operability(f, scatter, criteria, spreading=spreading)
        os_ = operability(s, scatter, criteria, spreading=spreading)
        q["operability"] = SideBySide("operability", "%", of.percent, os_.percent)
        notes += list(of.notes) + list(os_.notes)
    return SeawayComparison(f, s, q, of, os_, tuple(notes))
