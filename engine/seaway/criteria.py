"""Seakeeping criteria: what a criterion limits, and the NORDFORSK 1987 merchant-ship defaults.

A :class:`Criterion` names a response (``engine.seaway.responses``: ``roll``, ``vertical_acceleration@FP``,
…) or an event at a point (``slamming@P``, ``deck_wetness@P``, ``propeller_emergence@P``), the statistic
it limits ('rms', 'significant_amplitude' 2σ, 'significant_double_amplitude' 4σ, 'probability' per
cycle, 'rate_per_hour') and the limit in a stated unit ('g', 'm/s²', 'deg', 'rad', 'm', 'm/s', '-',
'1/h'). A :class:`CriteriaSet` holds the criteria and the points they refer to; it is what the project
file stores (``to_dict``/``from_dict``) and what the GUI's table edits.

NORDFORSK (1987) "Assessment of Ship Performance in a Seaway" general operability criteria for merchant
ships, SEAWAY.md §4.1: the values are FROM SECONDARY SOURCES (recalled, not checked against NORDFORSK
1987; SEAWAY.md marks them [U]). The L-dependent limits (vertical acceleration at FP, 0.275 g at
L ≤ 100 m to 0.050 g at L ≥ 330 m; slamming probability 0.03 at L ≤ 100 m to 0.01 at L ≥ 300 m) are
interpolated linearly in L, as commonly assumed (unconfirmed). The lateral acceleration at the bridge is
evaluated with the g·sin φ part (``lateral_acceleration_felt``), as NORDFORSK is commonly read
(unconfirmed, SEAWAY.md (29)). The default points are placeholders to edit: FP on deck, a bridge 0.30 L
aft of midship 0.5 B above the waterline, the slamming station 0.1 L aft of FP at the keel, the deck at
FP with a freeboard of 0.6 d.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import InputError, Problems
from .points import Point

STATISTICS = ("rms", "significant_amplitude", "significant_double_amplitude", "probability", "rate_per_hour")
EVENTS = ("slamming", "deck_wetness", "propeller_emergence")
UNITS = {"g": None, "m/s²": 1.0, "deg": math.pi / 180.0, "rad": 1.0, "m": 1.0, "m/s": 1.0, "-": 1.0, "1/h": 1.0}
NORDFORSK_SOURCE = ("NORDFORSK 1987 merchant ships, from secondary sources (not verified against the original; "
                    "SEAWAY.md §4.1)")


@dataclass(frozen=True)
class Criterion:
    """One limit on one statistic of one response or event (module docstring)."""

    name: str
    response: str
    statistic: str
    limit: float
    unit: str
    enabled: bool = True
    source: str = ""

    def __post_init__(self):
        p = Problems()
        where = f"criterion '{self.name}'"
        if not isinstance(self.name, str) or not self.name.strip():
            p.add("criterion.name", self.name, "a non-empty name")
        if self.statistic not in STATISTICS:
            p.add(f"{where}.statistic", self.statistic, "one of " + ", ".join(STATISTICS))
        if self.unit not in UNITS:
            p.add(f"{where}.unit", self.unit, "one of " + ", ".join(UNITS))
        base = str(self.response).split("@")[0]
        if self.is_event and self.statistic not in ("probability", "rate_per_hour"):
            p.add(f"{where}.statistic", self.statistic, f"'probability' or 'rate_per_hour' for {base}")
        if self.is_event and "@" not in str(self.response):
            p.add(f"{where}.response", self.response, f"'{base}@<point name>'")
        try:
            v = float(self.limit)
            ok = math.isfinite(v) and v > 0 and (self.statistic != "probability" or v < 1)
        except (TypeError, ValueError):
            ok = False
        if not ok:
            p.add(f"{where}.limit", self.limit, "a probability in (0, 1)" if self.statistic == "probability"
                  else "a finite number > 0")
        p.raise_if_any()

    @property
    def is_event(self) -> bool:
        """True for slamming, deck wetness and propeller emergence."""
        return str(self.response).split("@")[0] in EVENTS

    @property
    def point(self) -> str | None:
        """The point name after '@', if any."""
        return self.response.split("@", 1)[1] if "@" in self.response else None

    def limit_si(self, g) -> float:
        """The limit in SI (g → m/s² with the run's ``g``; deg → rad)."""
        f = UNITS[self.unit]
        return float(self.limit) * (g if f is None else f)


@dataclass(frozen=True)
class CriteriaSet:
    """Criteria and the named points they refer to (what the project stores)."""

    criteria: tuple = ()
    points: tuple = ()
    name: str = ""
    v_th_m_s: float | None = None
    """Slamming threshold velocity, m/s; None: 0.093 √(gL) (Ochi)."""
    notes: tuple = field(default_factory=tuple)

    def __post_init__(self):
        names = [p.name for p in self.points]
        p = Problems()
        if len(set(names)) != len(names):
            p.add("points", names, "distinct point names")
        for c in self.criteria:
            if c.point is not None and c.point not in names:
                p.add(f"criterion '{c.name}'.response", c.response, "a point of the set: " + (", ".join(names) or "none"))
        p.raise_if_any()

    @property
    def enabled(self) -> tuple:
        """The criteria switched on."""
        return tuple(c for c in self.criteria if c.enabled)

    def with_limit(self, name, limit) -> CriteriaSet:
        """A copy with criterion ``name``'s limit changed (the GUI's edit)."""
        out = []
        for c in self.criteria:
            out.append(replace(c, limit=limit) if c.name == name else c)
        if not any(c.name == name for c in self.criteria):
            raise InputError.single("criterion", name, "one of " + ", ".join(c.name for c in self.criteria))
        return replace(self, criteria=tuple(out))

    def to_dict(self) -> dict:
        """JSON-ready dict (the project file's ``seaway.criteria``)."""
        return {"name": self.name, "v_th_m_s": self.v_th_m_s, "notes": list(self.notes),
                "points": [{"name": p.name, "x_m": p.x_m, "y_m": p.y_m, "z_m": p.z_m} for p in self.points],
                "criteria": [{"name": c.name, "response": c.response, "statistic": c.statistic,
                              "limit": c.limit, "unit": c.unit, "enabled": c.enabled, "source": c.source}
                             for c in self.criteria]}

    @classmethod
    def from_dict(cls, d, where="seaway.criteria") -> CriteriaSet:
        """The inverse of :meth:`to_dict`; engine.InputError naming the entry for any defect."""
        if not isinstance(d, dict):
            raise InputError.single(where, type(d).__name__, "an object with points and criteria")
        p = Problems()
        points, crits = [], []
        for i, e in enumerate(d.get("points", [])):
            try:
                points.append(Point(str(e["name"]), float(e["x_m"]), float(e.get("y_m", 0.0)), float(e.get("z_m", 0.0))))
            except InputError as exc:
                p.items.extend(exc.problems)
            except (KeyError, TypeError, ValueError):
                p.add(f"{where}.points[{i}]", e, "an object with name, x_m, y_m, z_m (numbers, m)")
        for i, e in enumerate(d.get("criteria", [])):
            try:
                crits.append(Criterion(str(e["name"]), str(e["response"]), str(e["statistic"]), e["limit"],
                                       str(e["unit"]), bool(e.get("enabled", True)), str(e.get("source", ""))))
            except InputError as exc:
                p.items.extend(exc.problems)
            except (KeyError, TypeError):
                p.add(f"{where}.criteria[{i}]", e, "an object with name, response, statistic, limit, unit")
        v = d.get("v_th_m_s")
        if v is not None and not (isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0):
            p.add(f"{where}.v_th_m_s", v, "a velocity > 0 m/s or null (Ochi's 0.093 √(gL))")
        p.raise_if_any()
        notes = d.get("notes", [])
        if not (isinstance(notes, list) and all(isinstance(n, str) for n in notes)):
            p.add(f"{where}.notes", notes, "a list of text")
            notes = []
        p.raise_if_any()
        return cls(tuple(crits), tuple(points), str(d.get("name", "")), v, tuple(notes))


def _interp_L(L, lo_L, lo_v, hi_L, hi_v):
    return float(np.interp(L, [lo_L, hi_L], [lo_v, hi_v]))


def nordforsk_merchant(L, B, d) -> CriteriaSet:
    """The NORDFORSK 1987 merchant-ship criteria for a ship of L, B, d (m), with placeholder points
    (module docstring). Values from secondary sources, unverified."""
    acc_fp = _interp_L(L, 100.0, 0.275, 330.0, 0.050)
    p_slam = _interp_L(L, 100.0, 0.03, 300.0, 0.01)
    pts = (Point("FP", 0.5 * L, 0.0, 0.0), Point("bridge", -0.30 * L, 0.0, -0.5 * B),
           Point("slam", 0.4 * L, 0.0, d), Point("FP_deck", 0.5 * L, 0.0, -0.6 * d),
           Point("propeller_tip", -0.48 * L, 0.0, 0.3 * d))
    s = NORDFORSK_SOURCE
    crit = (
        Criterion("RMS vertical acceleration at FP", "vertical_acceleration@FP", "rms", round(acc_fp, 4), "g",
                  source=s + f"; interpolated in L = {L:g} m"),
        Criterion("RMS vertical acceleration at bridge", "vertical_acceleration@bridge", "rms", 0.15, "g", source=s),
        Criterion("RMS lateral acceleration at bridge", "lateral_acceleration_felt@bridge", "rms", 0.12, "g",
                  source=s + "; with g·sin φ (unconfirmed)"),
        Criterion("RMS roll", "roll", "rms", 6.0, "deg", source=s),
        Criterion("Probability of slamming", "slamming@slam", "probability", round(p_slam, 4), "-",
                  source=s + f"; interpolated in L = {L:g} m"),
        Criterion("Probability of deck wetness", "deck_wetness@FP_deck", "probability", 0.05, "-", source=s),
        Criterion("Probability of propeller emergence", "propeller_emergence@propeller_tip", "probability", 0.1, "-",
                  enabled=False, source="project choice (0.1 is quoted in the literature, SEAWAY.md (33) [U])"),
    )
    return CriteriaSet(crit, pts, "NORDFORSK 1987 merchant ships (secondary sources)",
                       notes=("NORDFORSK 1987 values from secondary sources, not verified against the original",
                              "default points are placeholders: set the ship's own bridge, FP deck, slamming "
                              "station and propeller tip"))
