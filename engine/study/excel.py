"""The study's workbook: the variant table and trend charts of formula against strip (openpyxl).

Sheets: "Variants" (one row per variant at each speed and heading, blocks of one speed and heading
one after another; the parameters as given, the hull's figures, status and reason, then a formula and
a strip column per quantity, units in the second header row), "Trends" (native scatter charts of each
quantity against the first parameter, formula and strip, per speed and heading up to four) and "Notes"
(failures, notes, the spec). Written atomically (engine/report/atomic.py). A workbook of its own, so
the single-hull report (engine/report/excel.py) is untouched.
"""

from __future__ import annotations

import io
import math

import numpy as np

from ..report.atomic import atomic_write_bytes
from .outputs import all_variables
from .spec import PARAMETER_UNITS

FIRST_ROW = 5  # first data row of the Variants sheet (title, subtitle, blank, header+units above)
MAX_BLOCKS = 4
HULL = (("L", "m"), ("B", "m"), ("d", "m"), ("Cb", "-"), ("Cw", "-"), ("L/B", "-"), ("B/d", "-"), ("volume", "m³"))
_C_FORMULA, _C_STRIP = "C55A11", "1F4E79"


def quantities(result) -> list:
    """[(label, unit, values (n_variant, 2, n_speed, n_heading))] of every scalar the study kept."""
    spec = result.spec
    out = []
    coef = spec.output("coefficients")
    wl = sorted(set(coef.wavelength_ratios)) if coef else []
    ss = spec.output("seastate")
    for name, (dims, _shape, _ln, units) in all_variables(spec).items():
        if dims[:3] != ("side", "froude", "heading_deg"):
            continue
        v = result.values(name)
        if len(dims) == 3:
            out.append((name, units, v))
        elif dims[3] == "wavelength_ratio":
            for k, w in enumerate(wl):
                out.append((f"{name} at λ/L {w:g}", units, v[..., k]))
        elif dims[3] == "seastate":
            per = "Tp" if ss.Tp_s is not None else "T1"
            for k, (h, t) in enumerate(zip(ss.Hs_m, ss.periods)):
                out.append((f"{name} Hs {h:g} m {per} {t:g} s", units, v[..., k]))
    return out


def _bold(ws, cell, size=None):
    from openpyxl.styles import Font

    ws[cell].font = Font(bold=True, size=size) if size else Font(bold=True)


def _variants_sheet(ws, result, qs):
    from openpyxl.styles import Font

    spec = result.spec
    c = spec.conditions
    params = list(spec.variants.names)
    ws["A1"] = f"Study: {spec.name}"
    _bold(ws, "A1", 14)
    ws["A2"] = (f"{result.summary()}. One row per variant at each speed and heading; formula (seed 000) and "
                "strip (seed 001) side by side; SI, amplitudes per unit wave amplitude.")
    head = (["variant", "status", "reason"] + [f"{p} (given)" for p in params] + [f"hull {h}" for h, _ in HULL]
            + ["Fn", "β"])
    units = ["", "", ""] + [PARAMETER_UNITS[p] for p in params] + [u for _, u in HULL] + ["-", "deg"]
    for label, unit, _ in qs:
        head += [f"{label} formula", f"{label} strip"]
        units += [unit, unit]
    for j, (h, u) in enumerate(zip(head, units), start=1):
        ws.cell(3, j, h)
        ws.cell(4, j, u)
        ws.cell(3, j).font = Font(bold=True)
    row = FIRST_ROW
    n = len(result)
    blocks = [(i, j) for i in range(len(c.froude)) for j in range(len(c.headings_deg))]
    hull = {h: result.hull_value(h) for h, _ in HULL}
    for i, j in blocks:
        for k, v in enumerate(result.variants):
            r = result.results[k]
            vals = [v.index, r.status if r else "not run", (r.reason if r else "")[:500]]
            vals += [v.get(p) for p in params] + [_cell(hull[h][k]) for h, _ in HULL] + [c.froude[i], c.headings_deg[j]]
            for _label, _unit, a in qs:
                vals += [_cell(a[k, 0, i, j]), _cell(a[k, 1, i, j])]
            for col, x in enumerate(vals, start=1):
                ws.cell(row, col, x)
            row += 1
    ws.freeze_panes = ws.cell(FIRST_ROW, 4)
    ws.column_dimensions["C"].width = 30
    return {"first_quantity_col": len(head) - 2 * len(qs) + 1, "x_col": 4 if params else 1, "n": n,
            "blocks": blocks}


def _cell(x):
    x = float(x)
    return None if math.isnan(x) else x


def _trends_sheet(ws, data_ws, result, qs, layout):
    from openpyxl.chart import Reference, ScatterChart
    from openpyxl.chart import Series as ChartSeries

    spec = result.spec
    c = spec.conditions
    params = list(spec.variants.names)
    xname = params[0] if params else "variant"
    ws["A1"] = f"Trends against {xname}: formula (orange) and strip (blue); data on the 'Variants' sheet"
    _bold(ws, "A1", 12)
    blocks = layout["blocks"][:MAX_BLOCKS]
    if len(layout["blocks"]) > MAX_BLOCKS:
        ws["A2"] = f"{len(layout['blocks'])} speed-heading pairs: the charts show the first {MAX_BLOCKS}."
    n = layout["n"]
    symbols = ("circle", "triangle", "square", "diamond")
    for q, (label, unit, _) in enumerate(qs):
        ch = ScatterChart()
        ch.title = label
        ch.style = 2
        ch.height, ch.width = 8.0, 14.6
        ch.x_axis.title = f"{xname} ({PARAMETER_UNITS.get(xname, '-')})"
        ch.y_axis.title = unit
        ch.x_axis.delete = ch.y_axis.delete = False
        ch.legend.position = "b"
        ch.x_axis.tickLblPos = "low"
        xs = result.parameter(xname) if params else np.arange(n, dtype=float)
        if np.isfinite(xs).any():
            lo, hi = float(np.nanmin(xs)), float(np.nanmax(xs))
            pad = 0.05 * (hi - lo) if hi > lo else 0.05 * abs(hi) + 1e-9
            ch.x_axis.scaling.min, ch.x_axis.scaling.max = lo - pad, hi + pad
        for b, (i, j) in enumerate(blocks):
            r1 = FIRST_ROW + b * n
            r2 = r1 + n - 1
            xref = Reference(data_ws, min_col=layout["x_col"], min_row=r1, max_row=r2)
            tag = "" if len(blocks) == 1 else f" Fn {c.froude[i]:g} β {c.headings_deg[j]:g}°"
            for side, color in ((0, _C_FORMULA), (1, _C_STRIP)):
                col = layout["first_quantity_col"] + 2 * q + side
                s = ChartSeries(Reference(data_ws, min_col=col, min_row=r1, max_row=r2), xref,
                                title=("formula" if side == 0 else "strip") + tag)
                s.marker.symbol = symbols[b % len(symbols)]
                s.marker.size = 6
                s.marker.graphicalProperties.solidFill = color
                s.marker.graphicalProperties.line.solidFill = color
                s.graphicalProperties.line.noFill = True
                ch.series.append(s)
        ws.add_chart(ch, f"{'ABCDEFGHIJKLMNOPQRSTUVWXYZ'[(q % 3) * 8]}{3 + (q // 3) * 16}")


def _notes_sheet(ws, result):
    from openpyxl.styles import Alignment

    ws["A1"] = "Notes"
    _bold(ws, "A1", 12)
    ws.column_dimensions["A"].width = 10
    ws.column_dimensions["B"].width = 120
    r = 3
    ws.cell(r, 1, "failures")
    _bold(ws, f"A{r}")
    r += 1
    for index, reason in result.failures or [("-", "none: every variant solved")]:
        ws.cell(r, 1, index)
        ws.cell(r, 2, reason)
        r += 1
    r += 1
    ws.cell(r, 1, "notes")
    _bold(ws, f"A{r}")
    r += 1
    seen = {}
    for v, res in zip(result.variants, result.results):
        for note in (res.notes if res else ()):
            seen.setdefault(note, []).append(v.index)
    for note, where in list(seen.items())[:200]:
        ws.cell(r, 1, f"{len(where)} variant(s)")
        ws.cell(r, 2, note)
        r += 1
    r += 1
    ws.cell(r, 1, "spec")
    _bold(ws, f"A{r}")
    ws.cell(r, 2, result.spec.to_json())
    ws.cell(r, 2).alignment = Alignment(wrap_text=True, vertical="top")


def write_study_excel(result, path):
    """Write the study's workbook (see the module docstring) to ``path`` atomically; return the path."""
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Variants"
    qs = quantities(result)
    layout = _variants_sheet(ws, result, qs)
    _trends_sheet(wb.create_sheet("Trends"), ws, result, qs, layout)
    _notes_sheet(wb.create_sheet("Notes"), result)
    buf = io.BytesIO()
    wb.save(buf)
    return atomic_write_bytes(path, buf.getvalue(), "xlsx")

