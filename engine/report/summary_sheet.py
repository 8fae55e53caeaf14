"""The Summary sheet of the Excel report (engine/report/excel.py registers it): the inputs, the hydrostatics,
the conditions, the methods, the conventions, the program version and the date; the styles are excel.py's."""

from __future__ import annotations

import math

import numpy as np

from .content import CONVENTIONS

_HYDRO_DOC = {
    "volume": "displaced volume ∇", "displacement": "displacement ρ∇", "waterplane_area": "waterplane area A_W",
    "lcb": "LCB from midship, + forward", "lcf": "LCF from midship, + forward", "kb": "KB, centre of buoyancy above keel",
    "bm": "transverse metacentric radius BM", "bml": "longitudinal metacentric radius BM_L",
    "km": "KM", "gm": "transverse metacentric height GM", "gml": "longitudinal metacentric height GM_L",
    "Cb": "block coefficient", "Cw": "waterplane-area coefficient", "Cm": "midship-section coefficient",
    "Cp": "prismatic coefficient", "Cvp": "vertical prismatic coefficient", "wetted_area": "wetted surface",
    "midship_area": "midship-section area A_M", "ob": "depth of B below the waterline",
    "i_t": "transverse second moment of the waterplane", "i_l": "longitudinal second moment of the waterplane (about LCF)",
    "mass": "mass ρ∇",
}


def write(ws, c) -> None:
    """The Summary sheet: inputs, hydrostatics, conditions, methods, conventions, program version and date."""
    from openpyxl.styles import Alignment, Border, Side

    from . import excel

    for letter, width in zip("ABCD", (26, 16, 9, 62)):
        ws.column_dimensions[letter].width = width
    ws["A1"] = c.title
    ws["A1"].font = excel._font(bold=True, size=16, color=excel._BLUE)
    ws["A2"] = (f"SeaSheet {c.program_version} · created {c.created_utc:%Y-%m-%d %H:%M} UTC")
    ws["A2"].font = excel._font(italic=True, size=10, color="595959")
    hair = Border(bottom=Side(style="hair", color="BFBFBF"))
    top = Alignment(vertical="top", wrap_text=True)

    def section(row, text):
        for k in range(1, 5):
            ws.cell(row, k).fill = excel._fill(excel._BLUE)
        ws.cell(row, 1, text).font = excel._font(bold=True, size=11, color="FFFFFF")
        ws.row_dimensions[row].height = 17
        return row + 1

    def line(row, label, value, unit="", doc="", fmt=None, bold=False, align_right=True):
        ws.cell(row, 1, label).font = excel._font(size=10, bold=bold)
        vc = ws.cell(row, 2, value)
        vc.font = excel._font(size=10)
        is_num = isinstance(value, (int, float)) and not isinstance(value, bool)
        vc.alignment = Alignment(horizontal="right" if is_num or align_right else "left", vertical="top")
        if is_num:
            vc.number_format = fmt or ("0" if isinstance(value, int) else excel.number_format([value]))
            if isinstance(value, float) and abs(value) < 1e-12 * max(1.0, c.L):
                vc.number_format = "0.000"  # round-off of a zero (LCF of a symmetric hull, say)
        ws.cell(row, 3, unit).font = excel._font(size=10, color="595959")
        dc = ws.cell(row, 4, doc)
        dc.font = excel._font(size=9, color="404040")
        dc.alignment = top
        for k in range(1, 5):
            ws.cell(row, k).border = hair
        ws.cell(row, 1).alignment = Alignment(vertical="top")
        ws.cell(row, 3).alignment = Alignment(vertical="top")
        return row + 1

    def text_row(row, label, text, height_per_line=13.0, chars_per_line=95):
        ws.cell(row, 1, label).font = excel._font(size=10, bold=True)
        ws.cell(row, 1).alignment = Alignment(vertical="top")
        ws.merge_cells(start_row=row, start_column=2, end_row=row, end_column=4)
        cell = ws.cell(row, 2, text)
        cell.font = excel._font(size=10)
        cell.alignment = top
        n_lines = max(1, math.ceil(len(text) / chars_per_line))
        ws.row_dimensions[row].height = max(15.0, height_per_line * n_lines + 2)
        return row + 1

    r = section(4, "Hull")
    r = line(r, "name", c.hull_name, align_right=False)
    if c.hull_source:
        r = line(r, "source", c.hull_source, align_right=False)
    r += 1
    r = section(r, "Principal particulars and mass properties")
    for name, value, unit, doc in c.particulars:
        if isinstance(value, float) and not math.isfinite(value):
            value, doc = "—", (doc + " (not given)").strip()
        r = line(r, name, value, unit, doc)
    r = line(r, "ρ", c.rho, "kg/m³", "water density", "0.0")
    r = line(r, "g", c.g, "m/s²", "gravitational acceleration", "0.00000")
    r += 1
    r = section(r, "Hydrostatics (from the geometry)")
    if not c.hydrostatics:
        r = line(r, "—", "", "", "particulars only: no geometry")
    for name, value, unit in c.hydrostatics:
        r = line(r, name, value, unit, _HYDRO_DOC.get(name, ""))
    r += 1
    r = section(r, "Conditions")
    wl = c.wavelength_ratios
    wl_text = (f"{wl.min():g} to {wl.max():g}" if wl.size > 3 else ", ".join(f"{v:g}" for v in wl))
    r = line(r, "Froude number Fn", ", ".join(f"{v:g}" for v in c.froude), "-", "Fn = U/√(gL)")
    r = line(r, "speed U", ", ".join(f"{v:.4g}" for v in c.speeds_m_s), "m/s",
             ", ".join(f"{v * 3600 / 1852:.3g} kn" for v in c.speeds_m_s))
    r = line(r, "heading β", ", ".join(f"{v:g}" for v in c.headings_deg), "deg", "180 head seas, 90 beam seas from port")
    r = line(r, "wavelength λ/L", wl_text, "-", f"{wl.size} wavelengths, λ = {wl.min() * c.L:.4g} to {wl.max() * c.L:.4g} m")
    r = line(r, "conditions", int(np.prod(c.shape)), "", f"{c.shape[0]} speed(s) × {c.shape[1]} heading(s) × "
             f"{c.shape[2]} wavelength(s)")
    r += 1
    r = section(r, "Methods")
    if not c.methods:
        r = text_row(r, "none", "")
    for name, text in c.methods:
        r = text_row(r, name, text)
    for name, value in c.options:
        r = text_row(r, name, str(value))
    r += 1
    r = section(r, "Conventions")
    for topic, text in CONVENTIONS:
        r = text_row(r, topic, text)
    r += 1
    r = section(r, "Contents")
    for name, text in excel.SHEETS[1:]:
        cell = ws.cell(r, 1, name)
        cell.hyperlink = f"#'{name}'!A1"
        cell.font = excel._font(size=10, color="0563C1", underline="single")
        ws.merge_cells(start_row=r, start_column=2, end_row=r, end_column=4)
        ws.cell(r, 2, text).font = excel._font(size=10)
        r += 1
    r += 1
    solved = (f"{len(c.failures)} condition(s) not solved" if c.failures else "All conditions solved")
    msg = f"{solved}; {len(c.notes)} note(s) on the Notes sheet." if c.notes else f"{solved}; no warnings."
    ws.cell(r, 1, msg).font = excel._font(italic=True, size=10, color="C00000" if c.failures else "375623")
    if c.command:
        ws.merge_cells(start_row=r + 1, start_column=1, end_row=r + 1, end_column=4)
        ws.cell(r + 1, 1, f"command: {c.command}").font = excel._font(size=8, color="808080")
        ws.cell(r + 1, 1).alignment = Alignment(wrap_text=True, vertical="top")
