"""The 'Validation' sheet of the Excel report (engine/report/gallery_sheet.py, issue 17)."""

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import validation
from seasheet.engine.report import build_content, gallery_sheet, workbook


def _gallery():
    """A gallery of Wigley I's tank rows (the engine's table) with two made-up straight curves, so the
    interpolated values and deviations are known by hand."""
    rows = validation.journee("wigley-I")
    fn = rows[0].froude
    sel = sorted((r for r in rows if r.froude == fn), key=lambda r: r.wavelength_ratio)
    measured = {fn: tuple(np.array([getattr(r, a) for r in sel]) for a in ("wavelength_ratio", "heave", "pitch"))}
    wl = np.array([0.0, 4.0])
    curves = {("formula", fn): (wl, np.array([1.0, 1.0]), np.array([2.0, 2.0])),
              ("strip", fn): (wl, np.array([0.0, 4.0]), np.array([0.0, 4.0]))}
    return validation.Gallery("wigley-I", (fn,), measured, curves), sel


def test_validation_sheet_holds_points_values_and_deviations():
    g, sel = _gallery()
    hull = engine.example_hull("wigley-I")
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=[1.0])
    f = engine.solve_formulas(hull.particulars, cond, rho=hull.rho)
    c = build_content(hull=hull, conditions=cond, formula=f)
    assert gallery_sheet.SHEET not in workbook(c).sheetnames  # nothing without a gallery
    c.extras["gallery"] = g
    ws = workbook(c)[gallery_sheet.SHEET]
    for k, r in enumerate(sel):
        row = [ws.cell(5 + k, col).value for col in range(1, 13)]
        assert row[0] == pytest.approx(r.froude) and row[1] == pytest.approx(r.wavelength_ratio)
        assert row[2] == pytest.approx(r.heave) and row[7] == pytest.approx(r.pitch)
        assert row[3] == pytest.approx(1.0) and row[4] == pytest.approx(r.wavelength_ratio)  # the curves at λ/L
        assert row[5] == pytest.approx(100 * (1.0 - r.heave) / r.heave, abs=1e-3)
        assert row[11] == pytest.approx(100 * (r.wavelength_ratio - r.pitch) / r.pitch, abs=1e-3)
