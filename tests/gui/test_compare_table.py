"""The formula-vs-strip table shows engine.compare's numbers; the formula extrapolation setting."""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.gui import bridge, curves

pytestmark = pytest.mark.gui

needs_strip = pytest.mark.skipif(not bridge.strip_available(), reason="engine.iter_strip not available yet")


def _cells(w):
    return {(r, c): w.compare.cells[(r, c)] for r in range(len(curves.CHECK_POINTS)) for c in range(len(curves.COMPARE))}


@needs_strip
def test_table_numbers_are_engine_compare(make_window, qtbot, small):
    # the run's wavelengths are exactly the seed's check points, so no interpolation is involved
    w = make_window(parts=1)
    small(w)
    from tests.gui.conftest import set_cell

    set_cell(w.m_cond, "wavelength_ratios", "0.5, 0.7, 1.0, 1.5")
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    record = w.formula_inputs(w.inputs()[0])  # the mass set of the run (engine.RunInputs.on_hull)
    part, cond = record.particulars, record.conditions
    with pytest.warns(engine.RangeWarning):  # short waves at Fn 0.15 lie outside (2.9)'s fitted range
        fres = engine.solve_formulas(part, cond, rho=record.rho)
    ref = engine.compare(w._run_hull, cond, strip=w.strip, formulas=fres)
    for nondim in (False, True):
        w.units.setCurrentIndex(1 if nondim else 0)
        for c, (col, q) in enumerate(curves.COMPARE):
            Q = ref[q]
            f, s = (Q.formula_nd, Q.strip_nd) if nondim else (Q.formula, Q.strip)
            for r in range(len(curves.CHECK_POINTS)):
                fv, sv, dv = w.compare.cells[(r, c)]
                assert fv == pytest.approx(abs(f[0, 0, r]), rel=1e-12), (col, r)
                assert sv == pytest.approx(abs(s[0, 0, r]), rel=1e-12), (col, r)
                assert dv == pytest.approx((abs(f[0, 0, r]) - abs(s[0, 0, r])) / abs(s[0, 0, r]), rel=1e-9)
    # the colour follows the deviation's size
    from seasheet.gui.widgets import deviation_color

    item = w.compare.item(2, 0)
    assert item.background().color() == deviation_color(w.compare.cells[(2, 0)][2])
    # the deviations are the same in SI and non-dimensional forms (one scale on both sides)
    w.units.setCurrentIndex(0)
    si = _cells(w)
    w.units.setCurrentIndex(1)
    nd = _cells(w)
    for k in si:
        if math.isfinite(si[k][2]):
            assert nd[k][2] == pytest.approx(si[k][2], rel=1e-9, abs=1e-12)


def test_extrapolation_setting_changes_the_long_wave_formulas_and_is_remembered(make_window, settings, qtbot):
    w = make_window()
    assert w.extrapolation == "seed" and w.extrap.currentData() == "seed"  # default: as printed
    assert "hold" in w.extrap.toolTip() and "as printed" in w.extrap.toolTip()
    grid, fres_seed, _ = w.formula
    with qtbot.waitSignal(w.formulas_updated, timeout=10000):
        w.extrap.setCurrentIndex(w.extrap.findData("hold"))
    assert w.extrapolation == "hold"
    grid2, fres_hold, _ = w.formula
    np.testing.assert_array_equal(grid, grid2)
    # inside every fitted range: λ/L and 2π/(KL) (K = ω_e²/g) in [0.5, 1.5] (seed 000 (2.9)-(4.12))
    kl = 2 * np.pi / (np.asarray(fres_seed.K).reshape(-1) * fres_seed.particulars.L)
    inside = (grid >= 0.5) & (grid <= 1.5) & (kl >= 0.5) & (kl <= 1.5)
    assert inside.sum() >= 10
    hs, hh = np.abs(fres_seed.rao_heave).reshape(-1), np.abs(fres_hold.rao_heave).reshape(-1)
    # source: engine.solve_formulas docstring: identical inside the fitted range, different outside it
    np.testing.assert_allclose(hh[inside], hs[inside], rtol=1e-12)
    assert np.max(np.abs(hh[~inside] - hs[~inside])) > 1e-3
    record = w.formula_inputs(w.inputs()[0])
    assert record.extrapolation == "hold"  # the record carries the mode
    with pytest.warns(engine.RangeWarning):  # both extrapolations note the points outside the ranges
        direct = engine.solve_formulas(record.particulars, engine.Conditions(froude=fres_hold.froude, headings_deg=fres_hold.headings_deg,
                                                               wavelength_ratios=grid), rho=record.rho, extrapolation="hold")
    np.testing.assert_allclose(np.asarray(fres_hold.rao_heave), np.asarray(direct.rao_heave), rtol=1e-12)
    w.dirty = False
    w.close()
    w2 = make_window()
    assert w2.extrapolation == "hold" and w2.extrap.currentData() == "hold"


@pytest.mark.parametrize("bands", [None, (0.2, 0.5)])
def test_table_colours_use_the_engine_bands(monkeypatch, qtbot, bands):
    # issue 12 item 5: the table colours by engine.comparison's bands (the report's too:
    # tests/test_report_excel.py::test_deviation_colours_and_legends_follow_the_engine_bands); just inside
    # and just outside each band edge, on both signs (None: the shipped bands)
    from seasheet.engine import comparison
    from seasheet.gui.widgets import _BAND_COLOR, CompareTable, deviation_color

    if bands is not None:
        monkeypatch.setattr(comparison, "DEVIATION_BANDS", bands)
    green, amber = comparison.DEVIATION_BANDS
    eps = 1e-6
    want = {green - eps: "green", green + eps: "amber", amber - eps: "amber", amber + eps: "red", 0.0: "green"}
    for dev, band in want.items():
        for sign in (1, -1):
            assert deviation_color(sign * dev).getRgb()[:3] == _BAND_COLOR[band], (dev, band)
    assert deviation_color(math.nan).getRgb()[:3] == _BAND_COLOR["unknown"]
    table = CompareTable()
    qtbot.addWidget(table)
    assert f"green within ±{100 * green:g} %, amber ±{100 * green:g}-{100 * amber:g} %" in table.toolTip()


@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
def test_the_formula_waterline_is_shown_and_is_the_one_used(make_window, qtbot):
    # issue 20: the toolbar names the Froude-Krylov waterline of the formula side, and it is the one the
    # window's formula result carries (engine.solve_formulas' default, waterplane="power-law"); it stays in
    # the toolbar (not its overflow menu) at the 1280 × 720 of docs/window_1280x720.png
    w = make_window()
    w.show()
    w.resize(1280, 720)
    qtbot.waitUntil(lambda: w.width() == 1280 and w.height() == 720, timeout=5000)
    qtbot.wait(100)  # the toolbar lays out its widgets through the event loop
    _grid, fres, _ = w.formula
    assert fres.waterplane == "power-law"
    assert w.waterplane_label.text().strip() == "FK: power-law (2.4)"
    assert w.waterplane_label.isVisible() and w.extrap.isVisible()
    assert "rectangle (4.9)" in w.waterplane_label.toolTip()
