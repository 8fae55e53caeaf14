"""The seaway part of a report: one record gathered once, and its JSON and CSV exports.

:class:`SeawayReport` holds the sea state, the points, both sides' statistics, their comparison and
(with a scatter diagram) both sides' operability. The Excel sheets (engine/seaway/excel.py), the CLI
(engine/seaway/cli.py) and the GUI read it. JSON: ``{"format": "seasheet-seaway", "schema_version": 1,
...}`` with every value beside its unit; CSV: one row per value (side, quantity, response, unit, froude,
heading_deg, period_s, value).
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass, field

import numpy as np

from .analysis import seaway
from .compare import compare_results
from .operability import operability

FORMAT = "seasheet-seaway"
SCHEMA_VERSION = 1
CSV_HEADER = ("side", "quantity", "response", "unit", "froude", "heading_deg", "period_s", "value")


@dataclass(frozen=True, eq=False)
class SeawayReport:
    """What the seaway sheets and exports show (module docstring); sides absent are None."""

    spectrum: object
    spreading: object
    criteria: object
    scatter: object = None
    strip: object = None
    formula: object = None
    comparison: object = None
    operability_strip: object = None
    operability_formula: object = None
    notes: tuple = field(default_factory=tuple)

    @property
    def sides(self) -> list:
        """[(label, SeawayResult, OperabilityResult or None)] of the sides present, formula first."""
        out = []
        if self.formula is not None:
            out.append(("formula", self.formula, self.operability_formula))
        if self.strip is not None:
            out.append(("strip", self.strip, self.operability_strip))
        return out


def build_report(spectrum, *, strip=None, formula=None, criteria=None, scatter=None, spreading=None,
                 method="exact", ar_method="liu2020", roll_linearisation="run") -> SeawayReport:
    """Compute both sides (those given) in ``spectrum`` with the criteria's points, and operability over
    ``scatter`` when given. ``criteria`` None: engine.seaway.nordforsk_merchant of the run's ship.
    ``roll_linearisation`` ('run' or 'stochastic') for the strip side's statistics in ``spectrum``; the
    operability uses the run's linearisation (its limiting Hs scales linearly; docs/seaway.md)."""
    from .criteria import nordforsk_merchant

    base = strip if strip is not None else formula
    if criteria is None:
        p = base.particulars
        criteria = nordforsk_merchant(p.L, p.B, p.d)
    kw = {"spreading": spreading, "points": criteria.points}
    s = seaway(strip, spectrum, method=method, roll_linearisation=roll_linearisation, **kw) \
        if strip is not None else None
    f = seaway(formula, spectrum, ar_method=ar_method, **kw) if formula is not None else None
    cmp = None
    if s is not None and f is not None:
        cmp = compare_results(s, f, criteria=criteria, scatter=scatter, spreading=spreading)  # the sides above
        os_, of = cmp.operability_strip, cmp.operability_formula
    else:
        os_ = operability(s, scatter, criteria, spreading=spreading) if (s is not None and scatter is not None) else None
        of = operability(f, scatter, criteria, spreading=spreading) if (f is not None and scatter is not None) else None
    notes = []
    for r in (f, s, of, os_):
        if r is not None:
            notes += [n for n in r.notes if n not in notes]
    notes += [n for n in criteria.notes if n not in notes]
    if scatter is not None and scatter.label:
        notes.append(f"scatter diagram: {scatter.label}")
    return SeawayReport(spectrum, s.spreading if s is not None else f.spreading, criteria, scatter, s, f, cmp, os_, of,
                        tuple(notes))


def _f(v):
    v = float(v)
    return v if math.isfinite(v) else None


def rows(rep: SeawayReport):
    """Every value as (side, quantity, response, unit, froude, heading_deg, period_s, value)."""
    out = []
    for side, r, op in rep.sides:
        fr, hd = r.froude, r.headings_deg
        for name in r.names:
            unit = r.unit(name)
            stats = (("rms", r.rms(name), unit), ("significant_double_amplitude", r.significant(name), unit),
                     ("zero_crossing_period", r.zero_crossing_period(name), "s"))
            for q, a, u in stats:
                for i, fn in enumerate(fr):
                    for j, b in enumerate(hd):
                        if np.isfinite(a[i, j]):
                            out.append((side, q, name, u, float(fn), float(b), None, float(a[i, j])))
        rl = getattr(r, "roll_linearisation", None)
        if rl is not None and rl.mode == "stochastic":  # what the lateral statistics are linearised at
            for q, a, u in (("roll_linearised_at_sigma_roll_velocity", rl.sigma_roll_velocity, "rad/s"),
                            ("roll_linearised_at_amplitude", rl.roll_amplitude, "rad"),
                            ("roll_linearisation_iterations", rl.iterations.astype(float), "")):
                for i, fn in enumerate(fr):
                    for j, b in enumerate(hd):
                        out.append((side, q, "roll", u, float(fn), float(b), None, float(a[i, j])))
        for q, a, u in (("mean_added_resistance", r.mean_added_resistance, "N"),
                        ("mean_sway_force", r.mean_sway_force, "N"), ("mean_yaw_moment", r.mean_yaw_moment, "N·m")):
            for i, fn in enumerate(fr):
                for j, b in enumerate(hd):
                    if np.isfinite(a[i, j]):
                        out.append((side, q, "", u, float(fn), float(b), None, float(a[i, j])))
        if op is not None:
            for i, fn in enumerate(op.froude):
                for j, b in enumerate(op.headings_deg):
                    out.append((side, "operability", "", "%", float(fn), float(b), None, float(op.percent[i, j])))
                    for k, t in enumerate(op.scatter.periods_s):
                        v = op.limiting_hs_m[i, j, k]
                        out.append((side, "limiting_hs", "", "m", float(fn), float(b), float(t),
                                    float(v) if np.isfinite(v) else math.inf))
    return out


def as_dict(rep: SeawayReport) -> dict:
    """The JSON document (module docstring)."""
    from .project_io import spectrum_to_dict

    keys = CSV_HEADER
    return {"format": FORMAT, "schema_version": SCHEMA_VERSION, "sea_state": spectrum_to_dict(rep.spectrum),
            "sea_state_text": rep.spectrum.describe(), "spreading": rep.spreading.describe(),
            "criteria": rep.criteria.to_dict(),
            "scatter": (rep.scatter.label or rep.scatter.source.splitlines()[0] if rep.scatter.source else "user file")
            if rep.scatter is not None else None,
            "values": [{k: (_f(v) if isinstance(v, float) else v) for k, v in zip(keys, r, strict=True)}
                       for r in rows(rep)],
            "notes": list(rep.notes)}


def json_text(rep: SeawayReport) -> str:
    """:func:`as_dict` as JSON text (infinite limiting Hs written as null)."""
    return json.dumps(as_dict(rep), indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def csv_text(rep: SeawayReport) -> str:
    """:func:`rows` as CSV text with a header line (infinite limiting Hs written as 'inf')."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_HEADER)
    for r in rows(rep):
        w.writerow(["" if v is None else (f"{v:.10g}" if isinstance(v, float) else v) for v in r])
    return buf.getvalue()


def write_json(path, rep: SeawayReport):
    """Write :func:`json_text` atomically; return the path."""
    from ..report.atomic import atomic_write_text

    return atomic_write_text(path, json_text(rep), "--seaway-json")


def write_csv(path, rep: SeawayReport):
    """Write :func:`csv_text` atomically; return the path."""
    from ..report.atomic import atomic_write_text

    return atomic_write_text(path, csv_text(rep), "--seaway-csv")
