"""The seaway sheets of the Excel report: sea states, point responses, operability table, polar chart.

Registered by one line in engine/report/excel.py (``add_sheets(wb, content.seaway)``); reads an
engine.seaway.report.SeawayReport. Every header carries its unit; deviations are coloured by
engine.comparison.DEVIATION_BANDS as on the report's other sheets.
"""

from __future__ import annotations

import numpy as np

from ..comparison import deviation_band, deviation_legend
from .spreading import mirrored_headings

SHEETS = (
    ("Sea states", "the sea state, its spectrum on the ω grid, mean steady forces from both sides"),
    ("Point responses", "RMS, significant (4√m0) and Tz of every response, formula beside strip, and events"),
    ("Operability", "the criteria, % operability per speed and heading, limiting Hs per period"),
    ("Operability polar", "operability over headings (180° head seas at the top) per speed"),
)
_HEAD = "D9E1F2"
_BAND = {"green": "C6EFCE", "amber": "FFEB9C", "red": "FFC7CE"}


def _style_head(ws, row, ncol):
    from openpyxl.styles import Font, PatternFill

    for c in range(1, ncol + 1):
        cell = ws.cell(row=row, column=c)
        cell.font = Font(bold=True)
        cell.fill = PatternFill("solid", fgColor=_HEAD)


def _put(ws, row, values):
    for c, v in enumerate(values, start=1):
        if isinstance(v, float) and not np.isfinite(v):
            v = "∞" if v > 0 else None if np.isnan(v) else "-∞"
        ws.cell(row=row, column=c, value=v)


def _title(ws, title, subtitle):
    from openpyxl.styles import Font

    ws.cell(row=1, column=1, value=title).font = Font(bold=True, size=14)
    ws.cell(row=2, column=1, value=subtitle)


def _band_fill(cell, dev):
    from openpyxl.styles import PatternFill

    b = deviation_band(dev)
    if b in _BAND:
        cell.fill = PatternFill("solid", fgColor=_BAND[b])


def _sea_states(ws, rep):
    _title(ws, "Sea state", SHEETS[0][1])
    s = rep.spectrum
    lines = [("spectrum", s.describe(), ""), ("Hs", s.Hs_m, "m"), ("Tp", s.Tp_s, "s"), ("Tz", s.Tz_s, "s"),
             ("T1", s.T1_s, "s"), ("spreading", rep.spreading.describe(), "")]
    rl = getattr(rep.strip, "roll_linearisation", None) if rep.strip is not None else None
    if rl is not None:
        lines.append(("roll linearisation (strip)", rl.describe(), ""))
    for i, (k, v, u) in enumerate(lines, start=4):
        _put(ws, i, [k, v, u])
    row = 4 + len(lines) + 1
    _put(ws, row, ["side", "Fn", "heading β (deg)", "mean added resistance (N)", "mean sway force (N)",
                   "mean yaw moment (N·m)", "power increase R̄V/η_D, η_D = 0.7 (kW)",
                   "deviation of R̄ (formula − strip)/|strip|"])
    _style_head(ws, row, 8)
    cmp = rep.comparison
    dev = cmp.quantities["mean added resistance"].deviation if cmp is not None else None
    for side, r, _ in rep.sides:
        p = r.power_increase(0.7) / 1e3
        for i, fn in enumerate(r.froude):
            for j, b in enumerate(r.headings_deg):
                row += 1
                d = float(dev[i, j]) if (dev is not None and side == "formula") else None
                _put(ws, row, [side, float(fn), float(b), float(r.mean_added_resistance[i, j]),
                               float(r.mean_sway_force[i, j]), float(r.mean_yaw_moment[i, j]), float(p[i, j]), d])
                if d is not None:
                    _band_fill(ws.cell(row=row, column=8), d)
    if rl is not None and rl.mode == "stochastic":
        row += 2
        _put(ws, row, ["side", "Fn", "heading β (deg)", "roll linearised at σ_φ̇ (rad/s)", "σ_φ (deg)",
                       "φ_eq = √(9π/8)σ_φ (deg)", "iterations", "converged"])
        _style_head(ws, row, 8)
        for i, fn in enumerate(rep.strip.froude):
            for j, b in enumerate(rep.strip.headings_deg):
                row += 1
                _put(ws, row, ["strip", float(fn), float(b), float(rl.sigma_roll_velocity[i, j]),
                               float(np.degrees(rl.sigma_roll[i, j])), float(np.degrees(rl.roll_amplitude[i, j])),
                               int(rl.iterations[i, j]), bool(rl.converged[i, j])])
    row += 2
    _put(ws, row, ["ω (rad/s)", "S(ω) (m²·s/rad)"])
    _style_head(ws, row, 2)
    r0 = rep.sides[0][1]
    for w, v in zip(r0.omega, r0.wave_density(), strict=True):
        row += 1
        _put(ws, row, [float(w), float(v)])
    ws.column_dimensions["A"].width = 22
    ws.column_dimensions["B"].width = 40


def _roll_dependent(name) -> bool:
    """Responses that move with the roll linearisation: the lateral DOFs and every lateral point response."""
    return name in ("sway", "roll", "yaw") or name.startswith("lateral_")


def _point_responses(ws, rep):
    _title(ws, "Point responses", SHEETS[1][1] + "; " + deviation_legend())
    row = 4
    _put(ws, row, ["point", "x (m, + forward of midship)", "y (m, + starboard)", "z (m, + down from waterline)"])
    _style_head(ws, row, 4)
    for p in rep.criteria.points:
        row += 1
        _put(ws, row, [p.name, p.x_m, p.y_m, p.z_m])
    row += 2
    head = ["response", "unit", "Fn", "heading β (deg)"]
    sides = rep.sides
    for side, _, _ in sides:
        head += [f"{side} RMS", f"{side} significant 4√m0", f"{side} Tz (s)"]
    if len(sides) == 2:
        head.append("RMS deviation (formula − strip)/|strip|")
    rl = getattr(rep.strip, "roll_linearisation", None) if rep.strip is not None else None
    if rl is not None:
        head.append("roll linearisation (strip)")
    _put(ws, row, head)
    _style_head(ws, row, len(head))
    ref = sides[-1][1]
    for name in ref.names:
        vals = [(r.rms(name), r.significant(name), r.zero_crossing_period(name)) for _, r, _ in sides]
        for i, fn in enumerate(ref.froude):
            for j, b in enumerate(ref.headings_deg):
                cells = [name, ref.unit(name), float(fn), float(b)]
                for v in vals:
                    cells += [float(a[i, j]) for a in v]
                if len(sides) == 2:
                    f, s = vals[0][0][i, j], vals[1][0][i, j]
                    d = float((f - s) / abs(s)) if (np.isfinite(f) and np.isfinite(s) and s != 0) else None
                    cells.append(d)
                n_dev = len(cells)
                if rl is not None:
                    cells.append(rl.label(i, j) if _roll_dependent(name) else "")
                row += 1
                _put(ws, row, cells)
                if len(sides) == 2 and cells[n_dev - 1] is not None:
                    _band_fill(ws.cell(row=row, column=n_dev), cells[n_dev - 1])
    row += 2
    _put(ws, row, ["event", "point", "side", "Fn", "heading β (deg)", "probability per cycle", "per hour"])
    _style_head(ws, row, 7)
    for side, r, _ in sides:
        for ev, method in (("slamming", r.slamming), ("deck_wetness", r.deck_wetness),
                           ("propeller_emergence", r.propeller_emergence)):
            for c in rep.criteria.criteria:
                if c.response.startswith(ev + "@"):
                    pr, ph = method(c.point)
                    for i, fn in enumerate(r.froude):
                        for j, b in enumerate(r.headings_deg):
                            row += 1
                            _put(ws, row, [ev, c.point, side, float(fn), float(b), float(pr[i, j]), float(ph[i, j])])
    ws.column_dimensions["A"].width = 34


def _operability(ws, rep):
    _title(ws, "Operability", SHEETS[2][1])
    row = 4
    _put(ws, row, ["criterion", "response", "statistic", "limit", "unit", "enabled", "source"])
    _style_head(ws, row, 7)
    for c in rep.criteria.criteria:
        row += 1
        _put(ws, row, [c.name, c.response, c.statistic, float(c.limit), c.unit, "yes" if c.enabled else "no", c.source])
    row += 2
    if rep.scatter is None:
        _put(ws, row, ["no scatter diagram given (CLI --scatter FILE, or the GUI's Seaway tab)"])
        return
    _put(ws, row, ["scatter diagram", rep.scatter.label or rep.scatter.source.splitlines()[0]
                   if rep.scatter.source else "user file"])
    row += 2
    sides = [(s, op) for s, _, op in rep.sides if op is not None]
    head = ["Fn", "heading β (deg)"] + [f"{s} operability (%)" for s, _ in sides]
    if len(sides) == 2:
        head.append("deviation (formula − strip)/|strip|")
    _put(ws, row, head)
    _style_head(ws, row, len(head))
    op0 = sides[0][1]
    for i, fn in enumerate(op0.froude):
        for j, b in enumerate(op0.headings_deg):
            vals = [float(op.percent[i, j]) for _, op in sides]
            cells = [float(fn), float(b)] + vals
            if len(sides) == 2:
                cells.append((vals[0] - vals[1]) / abs(vals[1]) if vals[1] else None)
            row += 1
            _put(ws, row, cells)
            if len(sides) == 2 and cells[-1] is not None:
                _band_fill(ws.cell(row=row, column=len(cells)), cells[-1])
    row += 2
    periods = op0.scatter.periods_s
    head = ["side", "Fn", "heading β (deg)"] + [f"Hs_lim at {op0.scatter.period_kind} {t:g} s (m)" for t in periods]
    _put(ws, row, head)
    _style_head(ws, row, len(head))
    for s, op in sides:
        for i, fn in enumerate(op.froude):
            for j, b in enumerate(op.headings_deg):
                row += 1
                _put(ws, row, [s, float(fn), float(b)] + [float(v) for v in op.limiting_hs_m[i, j]])
    ws.column_dimensions["A"].width = 38


def polar_order(headings_deg):
    """Headings mirrored to the circle, ordered from 180° (head seas, the chart's top) clockwise, with the
    index of the run heading each one shows: ([180, 195, …, 345, 0, …, 165], src)."""
    ext, src, _ = mirrored_headings(headings_deg)
    key = np.mod(ext - 180.0, 360.0)
    order = np.argsort(key)
    return ext[order], src[order]


def _polar(ws, rep):
    from openpyxl.chart import RadarChart, Reference

    _title(ws, "Operability polar", SHEETS[3][1] + "; radius: operability (%), one line per side and speed")
    sides = [(s, op) for s, _, op in rep.sides if op is not None]
    if not sides:
        _put(ws, 4, ["no scatter diagram given"])
        return
    hd, src = polar_order(sides[0][1].headings_deg)
    row0 = 4
    head = ["heading β (deg, waves from; 180 = head)"]
    series = []
    for s, op in sides:
        for i, fn in enumerate(op.froude):
            head.append(f"{s} Fn {fn:g} (%)")
            series.append(op.percent[i, src])
    _put(ws, row0, head)
    _style_head(ws, row0, len(head))
    for k, b in enumerate(hd):
        _put(ws, row0 + 1 + k, [f"{b:g}"] + [float(v[k]) for v in series])
    chart = RadarChart()
    chart.type = "standard"
    chart.title = "Operability (%) over heading, 180° head seas at the top"
    chart.y_axis.scaling.min = 0
    chart.y_axis.scaling.max = 100
    data = Reference(ws, min_col=2, max_col=1 + len(series), min_row=row0, max_row=row0 + len(hd))
    cats = Reference(ws, min_col=1, min_row=row0 + 1, max_row=row0 + len(hd))
    chart.add_data(data, titles_from_data=True)
    chart.set_categories(cats)
    chart.height, chart.width = 14, 18
    ws.add_chart(chart, f"{chr(66 + len(series) + 1)}4")
    ws.column_dimensions["A"].width = 30


def add_sheets(wb, rep) -> None:
    """Append the four seaway sheets to workbook ``wb`` from a SeawayReport ``rep``."""
    _sea_states(wb.create_sheet(SHEETS[0][0]), rep)
    _point_responses(wb.create_sheet(SHEETS[1][0]), rep)
    _operability(wb.create_sheet(SHEETS[2][0]), rep)
    _polar(wb.create_sheet(SHEETS[3][0]), rep)
