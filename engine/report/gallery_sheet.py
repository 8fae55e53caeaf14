"""The validation gallery in the Excel report (issue 17, docs/3d.md "Validation gallery"): sheet 'Validation'.

A report carries an ``engine.validation.Gallery`` in ``ReportContent.extras["gallery"]``; engine/report/excel.py
writes the sheet with one call to :func:`write_sheet`, which does nothing without one. Two tables: the tank
points with the formula and strip values at the same Fn and λ/L (the computed curves interpolated linearly,
as ``Gallery.deviations``) and their deviations; then the computed curves (formula and strip per Fn, and the
3D at Fn 0 when present) over λ/L. Nothing is fitted to the measurements.
"""

from __future__ import annotations

import numpy as np

SHEET = "Validation"
SOURCE = ("Journée (1992), TU Delft Ship Hydromechanics Laboratory report 0909: Wigley I and II in head seas "
          "(resources/journee1992_wigley_I_II_head_seas.csv). Heave |z_a|/ζ_a; pitch θ_a/(2πζ_a/L).")


def _interp(curve, col, wl):
    return np.interp(wl, curve[0], curve[col]) if curve is not None else np.full(len(wl), np.nan)


def write_sheet(wb, content) -> None:
    """The 'Validation' sheet of the gallery carried by the report (nothing without one)."""
    g = getattr(content, "extras", {}).get("gallery")
    if g is None:
        return
    from openpyxl.styles import Font, PatternFill

    ws = wb.create_sheet(SHEET)
    ws["A1"] = f"Validation gallery: {g.hull}, tank measurements beside formula and strip"
    ws["A1"].font = Font(name="Calibri", bold=True, size=13, color="1F3864")
    ws["A2"] = SOURCE + " Deviation = (computed − measured)/measured in %. The 3D column is zero-speed (Fn 0 only)."
    bold, fill = Font(name="Calibri", bold=True, size=10), PatternFill("solid", fgColor="E2EFDA")

    def head(row, names):
        for c, h in enumerate(names, start=1):
            cell = ws.cell(row, c, h)
            cell.font, cell.fill = bold, fill
            ws.column_dimensions[cell.column_letter].width = 13

    def put(row, vals):
        for c, v in enumerate(vals, start=1):
            ok = v is not None and np.isfinite(v)
            ws.cell(row, c, float(v) if ok else None).number_format = "0.000"

    head(4, ["Fn", "λ/L", "heave tank", "heave formula", "heave strip", "heave formula (%)", "heave strip (%)",
             "pitch tank", "pitch formula", "pitch strip", "pitch formula (%)", "pitch strip (%)"])
    row = 5
    with np.errstate(divide="ignore", invalid="ignore"):
        for fn in g.froude:
            wl, h, p = g.measured[fn]
            cf, cs = g.curves.get(("formula", fn)), g.curves.get(("strip", fn))
            hf, hs, pf, ps = _interp(cf, 1, wl), _interp(cs, 1, wl), _interp(cf, 2, wl), _interp(cs, 2, wl)
            for k in range(len(wl)):
                put(row, [fn, wl[k], h[k], hf[k], hs[k], 100 * (hf[k] - h[k]) / h[k], 100 * (hs[k] - h[k]) / h[k],
                          p[k], pf[k], ps[k], 100 * (pf[k] - p[k]) / p[k], 100 * (ps[k] - p[k]) / p[k]])
                row += 1
    row += 1
    ws.cell(row, 1, "Computed curves").font = bold
    keys = sorted(g.curves, key=lambda k: (k[0] == "3d", k[0], k[1]))
    names = ["λ/L"] + [f"{q} {m} Fn {fn:g}" for m, fn in keys for q in ("heave", "pitch")]
    head(row + 1, names)
    wl = g.curves[keys[0]][0]
    for k in range(len(wl)):
        vals = [wl[k]]
        for key in keys:
            c = g.curves[key]
            vals += [_interp(c, 1, [wl[k]])[0], _interp(c, 2, [wl[k]])[0]]
        put(row + 2 + k, vals)
    ws.freeze_panes = "C5"
