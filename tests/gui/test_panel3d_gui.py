"""The 3D column and the validation gallery in the window (issue 17; gui/panel3d_run.py, gui/validation_tab.py).

The 3D runs use a tiny mesh (12 × 4 panels per half section, a 2-panel lid) and three wavelengths, so a
run takes seconds; the cache goes to a temporary folder.
"""

import threading

import numpy as np
import pytest

from seasheet.gui import bridge, curves

needs_3d = pytest.mark.skipif(not bridge.panel3d_available(), reason="Capytaine not installed (seasheet[3d])")
TINY = dict(n_length=12, n_girth=4, n_lid=2)


def _zero_speed(w, cell, froude="0"):
    cell(w.m_cond, "froude", froude)
    cell(w.m_cond, "headings_deg", "180")
    cell(w.m_cond, "wavelength_ratios", "0.6, 1.0, 1.5")
    cell(w.m_opt, "n_panels", "10")
    cell(w.m_opt, "n_sections", "20")


def _tiny_3d(w, tmp_path):
    w.panel3d_spec = bridge.mesh_spec(**TINY)
    w.panel3d_cache_dir = tmp_path / "cache3d"


def test_3d_option_disabled_without_capytaine(monkeypatch, make_window):
    """Without Capytaine the action is there, disabled, with the install command in its tooltip and the
    status; run_3d refuses."""
    monkeypatch.setattr(bridge, "panel3d_available", lambda: False)
    w = make_window()
    a = w.actions["run3d"]
    assert not a.isEnabled()
    assert "pip install 'seasheet[3d]'" in a.toolTip()
    assert "pip install 'seasheet[3d]'" in w.p3d_status.toolTip()
    assert any(a in m.menu().actions() for m in w.menuBar().actions() if m.menu() is not None)  # shown, in Run
    assert w.run_3d() is False
    assert w.panel3d is None


def test_3d_option_enabled_with_capytaine(monkeypatch, make_window):
    """The same window with the check answering True: the action is enabled (the check decides)."""
    monkeypatch.setattr(bridge, "panel3d_available", lambda: True)
    w = make_window()
    assert w.actions["run3d"].isEnabled()
    assert "zero speed" in w.actions["run3d"].toolTip()


@needs_3d
def test_tiny_3d_run_draws_the_third_curve_and_fills_the_table(qtbot, make_window, cell, tmp_path, monkeypatch):
    """A 3D run from the window: solved off the GUI thread, the third curve drawn in the Coefficients,
    Forces and Motions tabs with its own pen and legend entry, the three-way table filled, the cache
    written, and the '3D panel' sheet in the Excel report."""
    threads = []
    real = bridge.iter_3d

    def spy(*a, **kw):
        threads.append(threading.current_thread())
        return real(*a, **kw)

    monkeypatch.setattr(bridge, "iter_3d", spy)
    w = make_window()
    _zero_speed(w, cell, froude="0, 0.2")
    _tiny_3d(w, tmp_path)
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip()
    with qtbot.waitSignal(w.panel3d_controller().stopped, timeout=300000):
        assert w.run_3d()
        assert w.actions["cancel3d"].isEnabled()
    assert threads and all(t is not threading.main_thread() for t in threads)  # the solve is off the GUI thread
    assert w.panel3d is not None and w.panel3d.shape == (1, 1, 3)  # Fn 0 only
    assert "zero-speed only" in w.p3d_status.toolTip()  # Fn 0.2 was in the table: said plainly
    w.speed.setCurrentIndex(w.speed.findData(0.0))
    w.redraw(all_tabs=True)
    for tab, key in (("Coefficients", "A33"), ("Coefficients", "B55"), ("Forces", "E3"), ("Motions", "heave"),
                     ("Motions", "pitch")):
        d = w.tabs[tab].data(key, curves.P3D_LABEL)
        assert d is not None and np.all(np.isfinite(d[1])) and np.any(d[1] != 0), (tab, key)
        np.testing.assert_allclose(d[0], [0.6, 1.0, 1.5])
        c3, cs = w.tabs[tab].curves[(key, curves.P3D_LABEL)], w.tabs[tab].curves[(key, w.tabs[tab].specs[0].series[0].label)]
        assert (c3.opts["pen"].color().name(), c3.opts["pen"].style()) != (cs.opts["pen"].color().name(), cs.opts["pen"].style())
        legend = [lab.text for _s, lab in w.tabs[tab].plots[key].legend.items]
        assert curves.P3D_LABEL in legend
    a33 = w.tabs["Coefficients"].data("A33", curves.P3D_LABEL)[1]
    np.testing.assert_allclose(a33, w.panel3d.added_mass[0, 0, :, 2, 2])  # the 3D result's own numbers, SI
    # the three-way table: formula, strip and 3D at λ/L 0.7, 1.0 (inside the run's 0.6-1.5), both deviations
    assert w.three_way.isVisible() or not w.isVisible()
    col = w.three_way.symbols.index("A33")
    for r in (1, 2):
        f, s, p, df, ds = w.three_way.cells[(r, col)]
        assert all(np.isfinite(v) for v in (f, s, p, df, ds))
        assert ds == pytest.approx((s - p) / abs(p))
    assert np.isfinite(w.three_way.cells[(2, w.three_way.symbols.index("|X3|"))][4])
    # at Fn 0.2 the 3D curve is absent and the plot says why
    w.speed.setCurrentIndex(w.speed.findData(0.2))
    w.redraw(all_tabs=True)
    assert w.tabs["Coefficients"].data("A33", curves.P3D_LABEL) is None
    assert "3D: zero speed only" in w.tabs["Coefficients"].plots["A33"].titleLabel.text
    assert list((tmp_path / "cache3d").rglob("*.npz"))  # the finished run is cached
    w.load_example("s175")  # another hull: the 3D of the Wigley is no longer drawn on it
    w.speed.setCurrentIndex(w.speed.findData(0.0))
    w.redraw(all_tabs=True)
    assert w.tabs["Coefficients"].data("A33", curves.P3D_LABEL) is None and not w.three_way.isVisibleTo(w)
    w.load_example("modified-wigley")
    from openpyxl import load_workbook

    w.hull = w.panel3d_base  # the hull it was run on, open again
    out = w.export("xlsx", tmp_path / "r.xlsx")
    wb = load_workbook(out)
    assert "3D panel" in wb.sheetnames
    ws = wb["3D panel"]
    assert ws.cell(5, 2).value == pytest.approx(0.6) and isinstance(ws.cell(5, 6).value, float)


@needs_3d
def test_cancel_leaves_no_cache_entry(qtbot, make_window, cell, tmp_path):
    """Cancel at the run's first progress: the run ends cancelled, no 3D result, no cache file."""
    w = make_window()
    _zero_speed(w, cell)
    _tiny_3d(w, tmp_path)
    got = []
    ctl = w.panel3d_controller()
    ctl.progress.connect(lambda *_: (got.append(1), w.cancel_3d()))
    ctl.cancelled.connect(lambda: got.append("cancelled"))
    ctl.finished.connect(lambda _r: got.append("finished"))
    with qtbot.waitSignal(ctl.stopped, timeout=120000):
        assert w.run_3d()
    assert "cancelled" in got and "finished" not in got
    assert w.panel3d is None
    assert "cancelled" in w.p3d_status.text()
    assert not list(tmp_path.rglob("*.npz"))


@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
def test_gallery_points_drawn_for_wigley_I(qtbot, make_window, tmp_path):
    """Wigley I open, Validation tab shown: the tank points of each Fn drawn (Journée 1992, the engine's
    table) beside the strip and formula curves; the Excel report gains the 'Validation' sheet."""
    from seasheet.engine import validation

    w = make_window()
    w.load_example("wigley-I")
    w.validation_tab.wavelength_ratios = (0.5, 1.0, 1.5, 2.0)
    w.show()
    with qtbot.waitSignal(w.validation_tab._run.stopped, timeout=120000):
        w.plot_tabs.setCurrentWidget(w.validation_tab)
    rows = validation.journee("wigley-I")
    for fn in sorted({r.froude for r in rows}):
        sel = sorted((r for r in rows if r.froude == fn), key=lambda r: r.wavelength_ratio)
        x, y = w.validation_tab.items[("heave", f"tank Fn {fn:g}")].getData()
        np.testing.assert_array_equal(x, [r.wavelength_ratio for r in sel])
        np.testing.assert_array_equal(y, [r.heave for r in sel])
        _x, yp = w.validation_tab.items[("pitch", f"tank Fn {fn:g}")].getData()
        np.testing.assert_array_equal(yp, [r.pitch for r in sel])
        for method in ("strip", "formula"):
            xs, ys = w.validation_tab.items[("heave", f"{method} Fn {fn:g}")].getData()
            assert len(xs) == 4 and np.all(np.isfinite(ys)) and np.all(ys > 0)
    assert "median" in w.validation_tab.deviations.text().lower()
    from openpyxl import load_workbook

    wb = load_workbook(w.export("xlsx", tmp_path / "g.xlsx"))
    assert "Validation" in wb.sheetnames
    ws = wb["Validation"]
    assert ws.cell(5, 1).value == pytest.approx(rows[0].froude) and ws.cell(5, 3).value is not None


@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
def test_no_gallery_for_a_hull_without_tank_data(make_window, qtbot):
    """The modified Wigley has no tank data here: the tab says which hulls have, and starts no job."""
    w = make_window()
    w.show()
    w.plot_tabs.setCurrentWidget(w.validation_tab)
    assert not w.validation_tab._run.running()
    assert "wigley-I" in w.validation_tab.info.text()
    assert not w.validation_tab.items
