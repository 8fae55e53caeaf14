"""The 3D column in reports: the three-way comparison (formula vs 3D, strip vs 3D) and its Excel sheet.

At Fn = 0 only (the 3D column is zero-speed, docs/3d.md). A report carries the table in
``ReportContent.extras["panel3d"]`` (:func:`attach`); engine/report/excel.py writes the sheet with one call
to :func:`write_sheet`, which does nothing when no 3D result is attached.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SHEET = "3D panel"

# symbol, what, unit, strip/3D accessor, formula accessor (None: the formulas have no such quantity)
QUANTITIES = (
    ("A33", "heave added mass", "kg", lambda r: r.added_mass[..., 2, 2], lambda f: f.A33),
    ("B33", "heave wave damping", "N·s/m", lambda r: r.damping[..., 2, 2], lambda f: f.B33),
    ("A55", "pitch added inertia about G", "kg·m²", lambda r: r.added_mass[..., 4, 4], lambda f: f.A55),
    ("B55", "pitch wave damping about G", "N·m·s", lambda r: r.damping[..., 4, 4], lambda f: f.B55),
    ("B44", "roll wave damping about G", "N·m·s", lambda r: r.damping[..., 3, 3], None),
    ("|F3|", "heave exciting force amplitude", "N/m", lambda r: np.abs(r.exciting()[..., 2]),
     lambda f: np.abs(f.E3FK + f.E3S)),
    ("|F5|", "pitch exciting moment amplitude", "N·m/m", lambda r: np.abs(r.exciting()[..., 4]),
     lambda f: np.abs(f.E5FK + f.E5S)),
    ("|X3|", "heave RAO", "m/m", lambda r: np.abs(r.rao()[..., 2]), lambda f: np.abs(f.rao_heave)),
    ("|X5|", "pitch RAO", "rad/m", lambda r: np.abs(r.rao()[..., 4]), lambda f: np.abs(f.rao_pitch)),
)


@dataclass(frozen=True, eq=False)
class ThreeWay:
    """Formula, strip and 3D values at Fn = 0: ``values[symbol] = (formula, strip, panel)``, each
    (n_heading, n_wavelength) or None where that method is absent; ``deviation(symbol, which)`` in %."""

    headings_deg: np.ndarray
    wavelength_ratios: np.ndarray
    omega: np.ndarray
    values: dict
    notes: tuple = ()

    def deviation(self, symbol: str, which: str) -> np.ndarray | None:
        """100 (which − 3D) / |3D| for ``which`` in 'formula', 'strip'; None when that method is absent."""
        f, s, p = self.values[symbol]
        other = f if which == "formula" else s
        if other is None or p is None:
            return None
        with np.errstate(divide="ignore", invalid="ignore"):
            d = 100.0 * (other - p) / np.abs(p)
        return np.where(np.isfinite(d), d, np.nan)

    def median_abs_deviation(self, symbol: str, which: str, wl_range=(0.4, 2.0)) -> float:
        """Median |deviation| over the headings and the wavelengths within ``wl_range`` (λ/L), %."""
        d = self.deviation(symbol, which)
        if d is None:
            return float("nan")
        keep = (self.wavelength_ratios >= wl_range[0]) & (self.wavelength_ratios <= wl_range[1])
        return float(np.nanmedian(np.abs(d[:, keep])))


def three_way(panel, strip=None, formula=None) -> ThreeWay:
    """The :class:`ThreeWay` table of a 3D result beside the strip and formula results of the same hull,
    headings and wavelengths; the strip and formula values are taken at their Fn = 0 row."""
    def at_zero(res):
        if res is None:
            return None
        fr = np.asarray(res.froude, float)
        i = np.flatnonzero(fr == 0.0)
        return None if i.size == 0 else int(i[0])

    i_s, i_f = at_zero(strip), at_zero(formula)
    values = {}
    for sym, _, _, get, fget in QUANTITIES:
        p = np.asarray(get(panel))[0]
        s = np.asarray(get(strip))[i_s] if i_s is not None else None
        f = np.asarray(fget(formula))[i_f] if (i_f is not None and fget is not None) else None
        values[sym] = (f, s, p)
    return ThreeWay(np.asarray(panel.headings_deg), np.asarray(panel.wavelength_ratios), np.asarray(panel.omega),
                    values, tuple(panel.notes))


def attach(content, table: ThreeWay) -> None:
    """Carry ``table`` in the report (``content.extras['panel3d']``) for the writers."""
    content.extras["panel3d"] = table


def text_table(table: ThreeWay) -> str:
    """The three-way table as text: per heading, one row per λ/L (the CLI's print)."""
    lines = ["3D panel (Capytaine, Fn = 0) beside strip and formula; deviations (strip − 3D)/|3D| and "
             "(formula − 3D)/|3D| in %"]
    syms = [q[0] for q in QUANTITIES]
    for j, beta in enumerate(table.headings_deg):
        lines.append(f"\nFn 0, β {beta:g}°")
        head = f"{'λ/L':>6} " + " ".join(f"{s + ' 3d':>10} {'s%':>6} {'f%':>6}" for s in syms)
        lines.append(head)
        for k, wl in enumerate(table.wavelength_ratios):
            cells = []
            for s in syms:
                p = table.values[s][2][j, k]
                ds, df = table.deviation(s, "strip"), table.deviation(s, "formula")
                fmt = lambda d: f"{d[j, k]:6.1f}" if d is not None and np.isfinite(d[j, k]) else f"{'-':>6}"
                cells.append(f"{p:10.4g} {fmt(ds)} {fmt(df)}")
            lines.append(f"{wl:6.3f} " + " ".join(cells))
    return "\n".join(lines)


def write_sheet(wb, content) -> None:
    """The '3D panel' sheet: per heading and λ/L, formula, strip and 3D values with both deviations.
    Nothing when the report carries no 3D result."""
    table = getattr(content, "extras", {}).get("panel3d")
    if table is None:
        return
    from openpyxl.styles import Alignment, Font, PatternFill

    ws = wb.create_sheet(SHEET)
    ws["A1"] = "3D panel method (Capytaine) at zero speed beside strip theory and the simplified formulas"
    ws["A1"].font = Font(name="Calibri", bold=True, size=13, color="1F3864")
    ws["A2"] = ("About G, SeaSheet's conventions (Summary sheet). Deviation = (other − 3D)/|3D| in %. The 3D "
                "column is absent at forward speed (docs/3d.md).")
    heads = ["β (deg)", "λ/L", "ω (rad/s)"]
    for sym, _what, unit, _, _ in QUANTITIES:
        heads += [f"{sym} formula ({unit})", f"{sym} strip ({unit})", f"{sym} 3D ({unit})", f"{sym} formula vs 3D (%)",
                  f"{sym} strip vs 3D (%)"]
    fill = PatternFill("solid", fgColor="E2EFDA")
    for c, h in enumerate(heads, start=1):
        cell = ws.cell(4, c, h)
        cell.font = Font(name="Calibri", bold=True, size=10)
        cell.fill = fill
        cell.alignment = Alignment(wrap_text=True, horizontal="center")
        ws.column_dimensions[cell.column_letter].width = 12
    row = 5
    for j, beta in enumerate(table.headings_deg):
        for k, wl in enumerate(table.wavelength_ratios):
            vals = [float(beta), float(wl), float(table.omega[k])]
            for sym, *_ in QUANTITIES:
                f, s, p = table.values[sym]
                df, ds = table.deviation(sym, "formula"), table.deviation(sym, "strip")
                vals += [None if x is None else float(x[j, k]) for x in (f, s, p, df, ds)]
            for c, v in enumerate(vals, start=1):
                cell = ws.cell(row, c, None if (v is None or not np.isfinite(v)) else v)
                cell.number_format = "0.000E+00" if c > 3 else "0.000"
            row += 1
    ws.freeze_panes = "D5"
    ws.cell(row + 1, 1, "notes").font = Font(name="Calibri", bold=True)
    for i, n in enumerate(table.notes):
        ws.cell(row + 2 + i, 1, n)
