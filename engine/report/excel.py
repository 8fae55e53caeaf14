"""The Excel report (openpyxl): a Summary, one sheet per result family, formula vs strip, charts, notes.

Layout of every table sheet (so scripts can read it back):

- row 1 title, row 2 what the sheet holds;
- row 3 (hidden) a machine key per column, e.g. ``strip.exciting.exact.F3:amplitude``
  (the keys of ``docs/report.md``);
- row 4 group headers (source and method), row 5 column headers with units; rows 6… one condition
  each, ordered by speed, then heading, then λ/L. Panes are frozen below row 5 and right of the
  condition columns. A missing value is an empty cell.

Cells hold the full double-precision numbers; number formats only choose what is displayed.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass

import numpy as np

from .. import comparison as _bands
from . import gallery_sheet, panel3d, roll_sheet, summary_sheet
from .atomic import atomic_write_bytes, check_target
from .content import METHOD_LABEL, Comparison, ReportContent, Series, build_content

HEADER_ROW = 5
KEY_ROW = 3
GROUP_ROW = 4
FIRST_DATA_ROW = 6
N_COND_COLS = 5

_BLUE = "1F3864"
_FILL_HEAD = "D9E1F2"
_FILL_COND = "EDEDED"
_FILL_FORMULA = "FCE4D6"
_FILL_STRIP = "DDEBF7"
_FILL_DEV = "E2EFDA"
_FILL_GREEN, _FILL_AMBER, _FILL_RED = "C6EFCE", "FFEB9C", "FFC7CE"  # the deviation bands' fills

_C_FORMULA = "C55A11"
_C_FORMULA2 = "7F6000"
_C_STRIP = "2F5597"


def _bands_pct() -> tuple[str, str]:
    """The deviation bands (engine.comparison.DEVIATION_BANDS) in percent, as the rules' operands."""
    return tuple(f"{100 * b:g}" for b in _bands.DEVIATION_BANDS)


def _bands_legend() -> str:
    """The bands in words (engine.comparison.deviation_legend): the colours' legend."""
    return _bands.deviation_legend()

SHEETS = (
    ("Summary", "inputs, hydrostatics, conditions, methods, conventions, program version and date"),
    ("Key results", "formula beside strip at λ/L 0.5, 0.7, 1.0, 1.5 (seed 000's check points), with deviation"),
    ("Charts", "A33, A55, B33, B55, E3S, E5S, heave and pitch RAO, added resistance"),
    ("Radiation", "added mass and wave damping about G, formula and strip"),
    ("Exciting", "Froude-Krylov, scattering and total exciting forces by method, amplitude and phase"),
    ("Motions", "RAOs: formula heave and pitch; strip six DOF by exciting-force method"),
    ("Steady forces", "added resistance (empirical and strip), steady sway force and yaw moment"),
    ("Formula vs strip", "the formula beside the strip value with the deviation, per condition"),
    ("Notes", "warnings, formula validity notes and conditions that could not be solved"),
    ("Roll damping", "viscous roll damping by component, the simplified method beside it, roll RAO with and without, decay"),
)


@dataclass
class _Col:
    key: str
    group: str
    header: str
    values: np.ndarray  # flat, row order
    fmt: str
    fill: str = _FILL_HEAD
    width: float | None = None


def write_excel(path, content: ReportContent | None = None, **build_kw):
    """Write the report workbook to ``path`` atomically; return the absolute path.

    Pass a :class:`ReportContent`, or the keywords of :func:`engine.report.build_content`
    (``hull``, ``conditions``, ``formula``, ``strip``, …).
    """
    check_target(path, "xlsx")
    if content is None:
        content = build_content(**build_kw)
    wb = workbook(content)
    buf = io.BytesIO()
    wb.save(buf)
    return atomic_write_bytes(path, buf.getvalue(), "xlsx")


def workbook(c: ReportContent):
    """Build the openpyxl Workbook of the report (not saved)."""
    from openpyxl import Workbook

    c = _clean_content(c)
    wb = Workbook()
    wb.properties.creator = f"SeaSheet {c.program_version}"
    wb.properties.title = c.title
    wb.properties.subject = "Ship motions in waves: strip theory and simplified formulas"
    ws = wb.active
    ws.title = SHEETS[0][0]
    sheets = {name: (ws if i == 0 else wb.create_sheet(name)) for i, (name, _) in enumerate(SHEETS)}
    summary_sheet.write(sheets["Summary"], c)  # engine/report/summary_sheet.py
    _key_results(sheets["Key results"], c)
    _radiation(sheets["Radiation"], c)
    _exciting(sheets["Exciting"], c)
    _motions(sheets["Motions"], c)
    _steady(sheets["Steady forces"], c)
    _comparison(sheets["Formula vs strip"], c)
    _charts(sheets["Charts"], sheets["Formula vs strip"], c)
    _notes(sheets["Notes"], c)
    roll_sheet.write(sheets["Roll damping"], c)  # engine/report/roll_sheet.py (issue 15)
    panel3d.write_sheet(wb, c)  # the 3D column's sheet when a 3D result is attached (engine/report/panel3d.py)
    if c.seaway is not None:  # the seaway sheets (engine/seaway/excel.py)
        from ..seaway.excel import add_sheets

        add_sheets(wb, c.seaway)
    gallery_sheet.write_sheet(wb, c)  # the validation gallery when one is attached (engine/report/gallery_sheet.py)
    for sheet in wb.worksheets:
        _page(sheet, c)
    _no_formulas(wb)
    return wb


def clean_text(text: str) -> str:
    """``text`` with the control characters a workbook cannot hold replaced by U+FFFD (visibly)."""
    from openpyxl.cell.cell import ILLEGAL_CHARACTERS_RE

    return ILLEGAL_CHARACTERS_RE.sub("\ufffd", text)


def _clean(v):
    if isinstance(v, str):
        return clean_text(v)
    if isinstance(v, (list, tuple)):
        return type(v)(_clean(x) for x in v)
    return v


def _clean_content(c: ReportContent) -> ReportContent:
    """The user's and the files' text (title, hull name and source, command, notes, options) made safe."""
    import dataclasses

    names = ("title", "hull_name", "hull_source", "command", "notes", "failures", "options", "methods",
             "particulars", "hydrostatics")
    return dataclasses.replace(c, **{n: _clean(getattr(c, n)) for n in names})


def _no_formulas(wb) -> None:
    """Every text cell is a string: text starting with '=' (a title, a hull or file name) is never a
    live formula. The report itself writes no formulas (its conditional formats are not cells)."""
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for cell in row:
                if cell.data_type == "f":
                    cell.data_type = "s"


# -------------------------------------------------------------------------------------------- helpers

def _font(**kw):
    from openpyxl.styles import Font

    return Font(name="Calibri", **kw)


def _fill(color):
    from openpyxl.styles import PatternFill

    return PatternFill("solid", start_color=color, end_color=color)


def _cell_value(v):
    """A float for the cell, or None for NaN/inf (an empty cell)."""
    if v is None:
        return None
    f = float(v)
    return f if math.isfinite(f) else None


def number_format(values) -> str:
    """About four significant figures for the column's largest magnitude; scientific outside 1e-3..1e6."""
    a = np.asarray(values, float)
    fin = np.abs(a[np.isfinite(a)])
    if fin.size == 0 or fin.max() == 0.0:
        return "0.000"
    m = float(fin.max())
    if 1e-3 <= m < 1e6:
        dec = max(0, min(6, 3 - math.floor(math.log10(m))))
        return "#,##0" + ("." + "0" * dec if dec else "")
    return "0.000E+00"


def _title(ws, title: str, subtitle: str) -> None:
    ws["A1"] = title
    ws["A1"].font = _font(bold=True, size=14, color=_BLUE)
    ws["A2"] = subtitle
    ws["A2"].font = _font(italic=True, size=10, color="595959")


def _cond_columns(c: ReportContent) -> list:
    rows = list(c.condition_rows())
    i_s = np.array([r[0] for r in rows], int)
    i_h = np.array([r[1] for r in rows], int)
    i_w = np.array([r[2] for r in rows], int)
    we = np.array([c.omega_e[r] for r in rows], float) if rows else np.zeros(0)
    return [
        _Col("condition.froude", "condition", "Fn (-)", c.froude[i_s], "0.000", _FILL_COND, 8),
        _Col("condition.heading_deg", "condition", "β (deg)", c.headings_deg[i_h], "0.0", _FILL_COND, 8),
        _Col("condition.wavelength_ratio", "condition", "λ/L (-)", c.wavelength_ratios[i_w], "0.000", _FILL_COND, 8),
        _Col("condition.omega0_rad_s", "condition", "ω0 (rad/s)", c.omega0[i_w], number_format(c.omega0), _FILL_COND, 10),
        _Col("condition.omega_e_rad_s", "condition", "ωe (rad/s)", we, number_format(we), _FILL_COND, 10),
    ]


def _flat(c: ReportContent, values: np.ndarray) -> np.ndarray:
    rows = list(c.condition_rows())
    return np.array([values[r] for r in rows]) if rows else np.zeros(0)


def _group_of(s: Series) -> str:
    if s.source == "formula":
        if s.method in ("stawave2", "liu2020"):
            return f"formula, {METHOD_LABEL[s.method]}"
        return "formula (seed 000)"
    if s.method == "fk":
        return "strip, Froude-Krylov"
    if s.method:
        label = f"strip, {METHOD_LABEL[s.method]}"
        return f"{label}, {s.motion} body" if s.motion else label
    return "strip (seed 001)"


def _series_cols(c: ReportContent, s: Series, nondim_rot: bool = False) -> list:
    fill = _FILL_FORMULA if s.source == "formula" else _FILL_STRIP
    group = _group_of(s)
    flat = _flat(c, s.values)
    if not s.is_complex:
        return [_Col(s.key, group, f"{s.symbol} ({s.unit})", flat, number_format(flat), fill)]
    amp = np.abs(flat)
    phase = np.degrees(np.angle(flat))
    name = s.symbol
    cols = [_Col(f"{s.key}:amplitude", group, f"|{name}| ({s.unit})", amp, number_format(amp), fill),
            _Col(f"{s.key}:phase_deg", group, f"∠{name} (deg)", phase, "0.0", fill, 9)]
    if nondim_rot and s.dof is not None and s.dof >= 3:
        nd = amp / _flat(c, np.broadcast_to(c.k0[None, None, :], c.shape))
        cols.append(_Col(f"{s.key}:amplitude_k0", group, f"|{name}|/k0 (-)", nd, number_format(nd), fill))
    return cols


def _table(ws, c: ReportContent, title: str, subtitle: str, cols: list, empty_msg: str | None = None) -> None:
    """Write a condition table with its key, group and header rows; freeze the panes."""
    from openpyxl.styles import Alignment, Border, Side
    from openpyxl.utils import get_column_letter

    if not (c.has_formula and c.has_strip):
        subtitle = f"{subtitle} Note: {_absent(c, '')}."
    _title(ws, title, subtitle)
    allcols = _cond_columns(c) + cols
    thin = Side(style="thin", color="8EA9DB")
    for j, col in enumerate(allcols, start=1):
        ws.cell(KEY_ROW, j, col.key).font = _font(size=8, color="808080")
        hc = ws.cell(HEADER_ROW, j, col.header)
        hc.font = _font(bold=True, size=10)
        hc.fill = _fill(col.fill)
        hc.alignment = Alignment(horizontal="center", vertical="center", wrap_text=True)
        hc.border = Border(bottom=thin, top=thin)
        for i, v in enumerate(col.values):
            cell = ws.cell(FIRST_DATA_ROW + i, j, _cell_value(v))
            cell.number_format = col.fmt
        width = col.width or max(10.0, min(18.0, 1.1 * len(col.header) + 1))
        ws.column_dimensions[get_column_letter(j)].width = width
    # group header: merge runs of equal group labels
    j = 1
    while j <= len(allcols):
        k = j
        while k + 1 <= len(allcols) and allcols[k].group == allcols[j - 1].group:
            k += 1
        label = "condition" if allcols[j - 1].group == "condition" else allcols[j - 1].group
        gc = ws.cell(GROUP_ROW, j, label)
        gc.font = _font(bold=True, size=10, color=_BLUE)
        gc.fill = _fill(allcols[j - 1].fill)
        # a long run of columns: put the label at its left so it shows on the first printed page
        gc.alignment = Alignment(horizontal="center" if k - j < 6 else "left", vertical="center", wrap_text=k - j < 6,
                                 indent=0 if k - j < 6 else 1)
        for jj in range(j, k + 1):
            ws.cell(GROUP_ROW, jj).fill = _fill(allcols[j - 1].fill)
            ws.cell(GROUP_ROW, jj).border = Border(top=thin)
        if k > j:
            ws.merge_cells(start_row=GROUP_ROW, start_column=j, end_row=GROUP_ROW, end_column=k)
        j = k + 1
    ws.row_dimensions[KEY_ROW].hidden = True
    ws.row_dimensions[GROUP_ROW].height = 30
    ws.row_dimensions[HEADER_ROW].height = 32
    ws.freeze_panes = ws.cell(FIRST_DATA_ROW, N_COND_COLS + 1)
    ws.print_title_rows = f"{GROUP_ROW}:{HEADER_ROW}"
    ws.print_title_cols = f"A:{get_column_letter(N_COND_COLS)}"
    if empty_msg and not cols:
        ws.cell(FIRST_DATA_ROW, N_COND_COLS + 1, empty_msg).font = _font(italic=True, color="C00000")


def _absent(c: ReportContent, family: str) -> str:
    bits = []
    if not c.has_formula:
        bits.append("formula results were not computed")
    if not c.has_strip:
        bits.append("strip results were not computed")
    return "; ".join(bits) + ("" if bits else f"no {family} in these results (see Notes)")


def _radiation(ws, c: ReportContent) -> None:
    cols = []
    for s in c.family("radiation"):
        cols += _series_cols(c, s)
    _table(ws, c, "Radiation coefficients", "Added mass and wave damping about G at the encounter frequency ωe. "
           "Formula: seed 000 (2.7), (2.8), (3.9), (3.10). Strip: seed 001 (49)-(63) converted to G (89)-(110).",
           cols, _absent(c, "radiation coefficients"))
    if c.restoring is not None:
        _restoring_block(ws, c, len(_cond_columns(c)) + len(cols) + 2)


def _restoring_block(ws, c: ReportContent, col0: int) -> None:
    from openpyxl.utils import get_column_letter

    from .content import _mat_unit

    ws.cell(GROUP_ROW, col0, "Restoring (strip, about G)").font = _font(bold=True, color=_BLUE)
    ws.cell(HEADER_ROW, col0, "term").font = _font(bold=True)
    ws.cell(HEADER_ROW, col0 + 1, "value").font = _font(bold=True)
    ws.cell(HEADER_ROW, col0 + 2, "unit").font = _font(bold=True)
    ws.cell(KEY_ROW, col0, "restoring.term")
    ws.cell(KEY_ROW, col0 + 1, "restoring.value")
    ws.cell(KEY_ROW, col0 + 2, "restoring.unit")
    r = FIRST_DATA_ROW
    for j in range(6):
        for k in range(6):
            v = c.restoring[j, k]
            if v != 0.0 and math.isfinite(v):
                ws.cell(r, col0, f"C{j + 1}{k + 1}")
                cell = ws.cell(r, col0 + 1, float(v))
                cell.number_format = number_format([v])
                ws.cell(r, col0 + 2, _mat_unit("C", j, k))
                r += 1
    ws.column_dimensions[get_column_letter(col0)].width = 10
    ws.column_dimensions[get_column_letter(col0 + 1)].width = 14


def _exciting(ws, c: ReportContent) -> None:
    cols = []
    for s in c.family("exciting"):
        cols += _series_cols(c, s)
    _table(ws, c, "Exciting forces", "Per unit wave amplitude, about G; phase relative to ζa·exp(iωt) at O. "
           "Formula: Froude-Krylov (derived) and scattering E3S, E5S, seed 000 (4.10)-(4.12). Strip: "
           "Froude-Krylov (65)-(68) and the total by EXACT (69)-(71), NSM (72)-(76), STF (77)-(82) of seed 001.",
           cols, _absent(c, "exciting forces"))


def _motions(ws, c: ReportContent) -> None:
    cols = []
    for s in c.family("motions"):
        cols += _series_cols(c, s, nondim_rot=True)
    _table(ws, c, "Motions (RAOs)", "Per unit wave amplitude, about G: translations m/m, rotations rad/m and "
           "/k0 (-). Formula: 2-DOF heave-pitch equation with the closed forms. Strip: seed 001 (111)-(115) with "
           "the exciting force of each method.", cols, _absent(c, "motions"))


def _steady(ws, c: ReportContent) -> None:
    cols = []
    scale = c.nondim_scale("added_resistance")  # R_AW/(ρgζa²B²/L), as engine.compare
    for s in c.family("steady"):
        cols += _series_cols(c, s)
        if s.symbol == "R_AW":
            nd = _flat(c, s.values) * scale
            cols.append(_Col(f"{s.key}:nondim", _group_of(s), f"{s.symbol}/(ρgζa²B²/L) (-)", nd, number_format(nd),
                             cols[-1].fill))
    _table(ws, c, "Steady forces", "Per unit wave amplitude squared. Strip: seed 001 (146)-(151), fixed body "
           "(diffraction only) and free body (with motions). Formula side: STAwave-2 (head seas) and "
           "Liu & Papanikolaou (2020).", cols, _absent(c, "steady forces"))


def _comparison(ws, c: ReportContent) -> None:
    from openpyxl.formatting.rule import FormulaRule
    from openpyxl.utils import get_column_letter

    cols = []
    for cmp in c.comparisons:
        cols += _cmp_cols(c, cmp)
    _table(ws, c, "Formula vs strip", "Formula beside strip at each condition; deviation = (formula − strip)/|strip|. "
           f"{_bands_legend().capitalize()}.", cols,
           "nothing to compare: " + _absent(c, "comparisons"))
    n = len(list(c.condition_rows()))
    if n == 0:
        return
    for j, col in enumerate(_cond_columns(c) + cols, start=1):
        if col.key.endswith(":deviation_pct"):
            letter = get_column_letter(j)
            rng = f"{letter}{FIRST_DATA_ROW}:{letter}{FIRST_DATA_ROW + n - 1}"
            ref = f"{letter}{FIRST_DATA_ROW}"
            green, amber = _bands_pct()
            for cond, color in ((f"AND(ISNUMBER({ref}),ABS({ref})<={green})", _FILL_GREEN),
                                (f"AND(ISNUMBER({ref}),ABS({ref})>{green},ABS({ref})<={amber})", _FILL_AMBER),
                                (f"AND(ISNUMBER({ref}),ABS({ref})>{amber})", _FILL_RED)):
                ws.conditional_formatting.add(rng, FormulaRule(formula=[cond], fill=_fill(color)))


def _cmp_cols(c: ReportContent, cmp: Comparison) -> list:
    cols = []
    base = f"compare.{cmp.symbol}"
    group = cmp.title
    if cmp.formula is not None:
        v = _flat(c, cmp.formula)
        cols.append(_Col(f"{base}.formula", group, f"{cmp.formula_label} ({cmp.unit})", v, number_format(v), _FILL_FORMULA))
    for i, (label, values) in enumerate(cmp.extra):
        v = _flat(c, values)
        cols.append(_Col(f"{base}.formula{i + 2}", group, f"{label} ({cmp.unit})", v, number_format(v), _FILL_FORMULA))
    if cmp.strip is not None:
        v = _flat(c, cmp.strip)
        cols.append(_Col(f"{base}.strip", group, f"{cmp.strip_label} ({cmp.unit})", v, number_format(v), _FILL_STRIP))
    dev = cmp.deviation_pct()
    if dev is not None:
        v = _flat(c, dev)
        cols.append(_Col(f"{base}:deviation_pct", group, "deviation (%)", v, "0.0", _FILL_DEV, 10))
    return cols


MAX_CHART_BLOCKS = 4
CHECK_POINTS = (0.5, 0.7, 1.0, 1.5)  # λ/L where seed 000 compares its formulas (Figs. 2.5, 3.4, 4.1, 4.2)


def check_indices(wavelength_ratios) -> list:
    """Indices of the λ/L grid nearest the check points (within 0.05), else up to four spread over it."""
    wl = np.asarray(wavelength_ratios, float)
    idx = []
    for p in CHECK_POINTS:
        k = int(np.argmin(np.abs(wl - p)))
        if abs(wl[k] - p) <= 0.05 + 1e-12 and k not in idx:
            idx.append(k)
    if not idx:
        idx = sorted(set(np.linspace(0, wl.size - 1, min(4, wl.size)).round().astype(int).tolist()))
    return idx


def _key_results(ws, c: ReportContent) -> None:
    """Formula beside strip at the check points, one block per (Fn, β): the designer's answer."""
    from openpyxl.formatting.rule import CellIsRule
    from openpyxl.styles import Alignment, Border, Side
    from openpyxl.utils import get_column_letter
    from openpyxl.worksheet.pagebreak import Break

    subtitle = ("Formula beside strip at seed 000's check points; deviation = (formula − strip)/|strip|, "
                f"{_bands_legend()}. Every condition is on the 'Formula vs strip' sheet.")
    if not (c.has_formula and c.has_strip):
        subtitle += f" Note: {_absent(c, '')}."
    _title(ws, "Key results: formula vs strip", subtitle)
    ks = check_indices(c.wavelength_ratios)
    ws.column_dimensions["A"].width = 38
    ws.column_dimensions["B"].width = 9
    for n in range(3 * len(ks)):
        ws.column_dimensions[get_column_letter(3 + n)].width = 10 if n % 3 < 2 else 8
    thin = Side(style="thin", color="8EA9DB")
    ns, nh, _ = c.shape
    r = 4
    dev_cells = []
    blocks = [(i, j) for i in range(ns) for j in range(nh)]
    for b, (i, j) in enumerate(blocks):
        if b and b % 3 == 0:  # three blocks to a printed page, none split across pages
            ws.row_breaks.append(Break(id=r - 1))
        ws.cell(r, 1, f"Fn {c.froude[i]:g} (U = {c.speeds_m_s[i]:.3g} m/s), β {c.headings_deg[j]:g}°").font = _font(
            bold=True, size=11, color=_BLUE)
        r += 1
        ws.cell(r, 1, "quantity").font = _font(bold=True, size=10)
        ws.cell(r, 2, "unit").font = _font(bold=True, size=10)
        for n, k in enumerate(ks):
            col = 3 + 3 * n
            cell = ws.cell(r, col, f"λ/L = {c.wavelength_ratios[k]:g}")
            cell.font = _font(bold=True, size=10)
            cell.alignment = Alignment(horizontal="center")
            ws.merge_cells(start_row=r, start_column=col, end_row=r, end_column=col + 2)
            for m, (label, fill) in enumerate((("formula", _FILL_FORMULA), ("strip", _FILL_STRIP), ("dev. %", _FILL_DEV))):
                h = ws.cell(r + 1, col + m, label)
                h.font = _font(bold=True, size=9)
                h.fill = _fill(fill)
                h.alignment = Alignment(horizontal="center")
        for col in range(1, 3 + 3 * len(ks)):
            ws.cell(r + 1, col).border = Border(bottom=thin)
            if col < 3:
                ws.cell(r, col).fill = _fill(_FILL_HEAD)
                ws.cell(r + 1, col).fill = _fill(_FILL_HEAD)
        r += 2
        for cmp in c.comparisons:
            variants = [(cmp.formula_label, cmp.formula)] + list(cmp.extra)
            for label, fvals in variants:
                name = cmp.title if label == cmp.formula_label else f"{cmp.title}: {label}"
                if cmp.symbol == "R_AW" and fvals is not None:
                    name = f"Added resistance: {label}"
                ws.cell(r, 1, name).font = _font(size=10)
                ws.cell(r, 2, cmp.unit).font = _font(size=10, color="595959")
                row_vals = [v for v in (fvals, cmp.strip) if v is not None]
                fmt = number_format(np.concatenate([np.ravel(v[i, j, ks]) for v in row_vals])) if row_vals else "0.000"
                for n, k in enumerate(ks):
                    col = 3 + 3 * n
                    fv = None if fvals is None else fvals[i, j, k]
                    sv = None if cmp.strip is None else cmp.strip[i, j, k]
                    for m, v in enumerate((fv, sv)):
                        cell = ws.cell(r, col + m, _cell_value(v))
                        cell.number_format = fmt
                    if fv is not None and sv is not None and math.isfinite(fv) and math.isfinite(sv) and sv != 0:
                        cell = ws.cell(r, col + 2, 100.0 * (fv - sv) / abs(sv))
                        cell.number_format = "0.0"
                        dev_cells.append(cell.coordinate)
                for col in range(1, 3 + 3 * len(ks)):
                    ws.cell(r, col).border = Border(bottom=Side(style="hair", color="BFBFBF"))
                r += 1
        r += 1
    if not c.comparisons:
        ws.cell(r, 1, "nothing to compare: " + _absent(c, "comparisons")).font = _font(italic=True, color="C00000")
    if dev_cells:  # one rule set over every deviation cell (only cells holding a number)
        sqref = " ".join(dev_cells)
        green, amber = _bands_pct()
        for rule in (CellIsRule(operator="between", formula=[f"-{green}", f"{green}"], fill=_fill(_FILL_GREEN)),
                     CellIsRule(operator="between", formula=[f"-{amber}", f"{amber}"], fill=_fill(_FILL_AMBER)),
                     CellIsRule(operator="notBetween", formula=[f"-{amber}", f"{amber}"], fill=_fill(_FILL_RED))):
            ws.conditional_formatting.add(sqref, rule)
    ws.freeze_panes = "C4"


def _charts(ws, data_ws, c: ReportContent) -> None:
    """Native scatter charts with lines, formula and strip side by side, for each (Fn, β) up to four."""
    from openpyxl.chart import Reference, ScatterChart
    from openpyxl.chart import Series as ChartSeries

    _title(ws, "Charts", "Formula (orange/brown, dashed) beside strip (blue, solid) against λ/L; data on the "
           "'Formula vs strip' sheet.")
    ns, nh, nw = c.shape
    blocks = [(i, j) for i in range(ns) for j in range(nh)]
    if len(blocks) > MAX_CHART_BLOCKS:
        ws["A3"] = (f"{len(blocks)} speed-heading pairs: the charts show the first {MAX_CHART_BLOCKS}; "
                    f"every pair is in the tables.")
        ws["A3"].font = _font(italic=True, color="C00000")
        blocks = blocks[:MAX_CHART_BLOCKS]
    if not c.comparisons or nw == 0:
        ws["A4"] = "no chartable results"
        return
    # column of each key on the data sheet
    keycol = {data_ws.cell(KEY_ROW, j).value: j for j in range(1, data_ws.max_column + 1)}
    xcol = keycol["condition.wavelength_ratio"]
    dashes = ("solid", "dash", "sysDot", "lgDash")
    for n, cmp in enumerate(c.comparisons):
        ch = ScatterChart()
        ch.title = _chart_title(cmp.title)
        ch.style = 2
        ch.scatterStyle = "line"
        ch.height, ch.width = 8.0, 14.6  # cm; anchored every 8 columns
        ch.x_axis.title = "λ/L"
        ch.y_axis.title = cmp.unit if cmp.unit != "-" else "(-)"
        ch.x_axis.delete = False
        ch.x_axis.axPos = "b"
        ch.y_axis.delete = False
        ch.x_axis.majorGridlines = None
        ch.x_axis.number_format = "0.0"
        ch.y_axis.number_format = "General"
        ch.legend.position = "b"
        ch.x_axis.scaling.min = 0.0
        ch.x_axis.scaling.max = math.ceil(2.0 * float(np.max(c.wavelength_ratios)) - 1e-9) / 2.0
        ch.x_axis.tickLblPos = "low"   # labels below the plot even when values go negative
        ch.x_axis.crosses = "min"
        for b, (i, j) in enumerate(blocks):
            r1 = FIRST_DATA_ROW + (i * nh + j) * nw
            r2 = r1 + nw - 1
            tag = "" if len(blocks) == 1 else f" Fn {c.froude[i]:g} β {c.headings_deg[j]:g}°"
            xref = Reference(data_ws, min_col=xcol, min_row=r1, max_row=r2)
            entries = []
            if cmp.formula is not None:
                entries.append((f"compare.{cmp.symbol}.formula", cmp.formula_label, _C_FORMULA, "dash"))
            for e, (label, _) in enumerate(cmp.extra):
                entries.append((f"compare.{cmp.symbol}.formula{e + 2}", label, _C_FORMULA2, "sysDash"))
            if cmp.strip is not None:
                entries.append((f"compare.{cmp.symbol}.strip", cmp.strip_label, _C_STRIP, "solid"))
            for key, label, color, dash in entries:
                yref = Reference(data_ws, min_col=keycol[key], min_row=r1, max_row=r2)
                s = ChartSeries(yref, xref, title=label + tag)
                s.marker.symbol = "none"
                s.smooth = False
                s.graphicalProperties.line.solidFill = color
                s.graphicalProperties.line.width = 22000  # EMU, about 1.75 pt
                s.graphicalProperties.line.dashStyle = dash if b == 0 else dashes[b % len(dashes)]
                ch.series.append(s)
        row = 5 + (n // 3) * 16
        col = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"[(n % 3) * 8]
        ws.add_chart(ch, f"{col}{row}")
    for letter in "ABCDEFGHIJKLMNOPQRSTUVWX":
        ws.column_dimensions[letter].width = 7.6  # 8 columns ≈ one chart width (LibreOffice and Excel)


def _chart_title(text: str):
    """A chart title in 11 pt bold (the default is too large for a grid of charts)."""
    from openpyxl.chart.text import RichText, Text
    from openpyxl.chart.title import Title
    from openpyxl.drawing.text import CharacterProperties, Paragraph, ParagraphProperties, RegularTextRun

    cp = CharacterProperties(sz=1100, b=True)
    para = Paragraph(pPr=ParagraphProperties(defRPr=cp), r=[RegularTextRun(rPr=cp, t=text)])
    return Title(tx=Text(rich=RichText(p=[para])), overlay=False)


def _notes(ws, c: ReportContent) -> None:
    from openpyxl.styles import Alignment

    _title(ws, "Notes", "Warnings from the formulas' validity ranges, results not available, and conditions left "
           "unsolved.")
    ws.column_dimensions["A"].width = 6
    ws.column_dimensions["B"].width = 40
    ws.column_dimensions["C"].width = 110
    r = 4
    ws.cell(r, 1, "Conditions not solved").font = _font(bold=True, color=_BLUE)
    r += 1
    if not c.failures:
        ws.cell(r, 2, "none: every condition was solved")
        r += 1
    for n, (cond, reason) in enumerate(c.failures, start=1):
        ws.cell(r, 1, n)
        ws.cell(r, 2, cond)
        ws.cell(r, 3, reason).alignment = Alignment(wrap_text=True)
        r += 1
    r += 1
    ws.cell(r, 1, "Notes and warnings").font = _font(bold=True, color=_BLUE)
    r += 1
    if not c.notes:
        ws.cell(r, 2, "none")
    for n, text in enumerate(c.notes, start=1):
        ws.cell(r, 1, n)
        cell = ws.cell(r, 2, text)
        cell.alignment = Alignment(wrap_text=False)
        r += 1


def _page(ws, c: ReportContent) -> None:
    """Print setup: A4 landscape, fitted to one page wide, footer with page numbers."""
    ws.page_setup.orientation = "portrait" if ws.title == "Summary" else "landscape"
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    if ws.title in ("Summary", "Key results", "Charts", "Notes"):
        ws.sheet_properties.pageSetUpPr.fitToPage = True
        ws.page_setup.fitToWidth = 1
        ws.page_setup.fitToHeight = 1 if ws.title in ("Summary", "Charts") else 0
    else:
        ws.page_setup.scale = 70  # wide tables run over pages; the condition columns repeat on each
    ws.print_options.horizontalCentered = True
    ws.page_margins.left = ws.page_margins.right = 0.5
    ws.page_margins.top = ws.page_margins.bottom = 0.6
    ws.oddFooter.left.text = f"SeaSheet {c.program_version} · {c.hull_name}"
    ws.oddFooter.left.size = 8
    ws.oddFooter.right.text = "&A · page &P of &N"
    ws.oddFooter.right.size = 8
