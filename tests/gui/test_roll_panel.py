"""The Roll damping tab (issue 15): Ikeda by default, keels on the hull, RAO with/without, components, decay."""

from __future__ import annotations

import numpy as np
import pytest

from seasheet.gui import bridge
from tests.gui.conftest import set_cell

needs_strip = pytest.mark.skipif(not bridge.strip_available(), reason="engine.iter_strip not available")


@needs_strip
def test_roll_tab_shows_the_damping_of_the_run(make_window, qtbot, small):
    w = make_window(parts=2)
    small(w)  # β 135°: roll is excited
    set_cell(w.m_cond, "wavelength_ratios", "1:6:8")  # past the roll natural frequency, for the decay curve
    assert w.m_opt.text("roll_damping") == "ikeda"  # the user-facing default (docs/roll.md)
    panel = w.roll_panel
    w.plot_tabs.setCurrentWidget(panel)
    panel.edits["length"].setText("0.5")
    panel.edits["breadth"].setText("0.01")
    assert panel.apply_keels() and w.bilge_keels.length == 0.5 and w.dirty
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    rd = w.strip.roll_damping
    assert rd is not None and rd.method == "ikeda"  # the parts were joined with their roll damping
    assert np.all(rd.components.bilge_keel_normal > 0)  # the keels reached the run
    qtbot.waitUntil(lambda: panel.c_with.getData()[0] is not None and len(panel.c_with.getData()[0]) > 0,
                    timeout=10000)
    _x, y_with = panel.c_with.getData()
    _x, y_without = panel.c_without.getData()
    assert np.nanmax(y_with) < np.nanmax(y_without)  # viscous damping lowers the roll peak
    assert "linearised at 10°" in panel.p_rao.titleLabel.text
    assert len(panel.c_decay.getData()[0]) > 10
    _x, bk = panel.c_comp["bilge_keel_hull"].getData()
    assert np.all(np.asarray(bk) > 0)
    panel.edits["length"].setText("-1")
    assert not panel.apply_keels() and "keel length -1 m: allowed a finite length > 0 m" in panel.keel_label.text()
    assert w.bilge_keels.length == 0.5  # a refused entry changes nothing
    set_cell(w.m_opt, "roll_damping", "none")
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    panel.refresh()
    assert "no viscous roll damping" in panel.info.text()


@needs_strip
@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
def test_roll_tab_at_1280_by_720_reads_whole_with_units(make_window, qtbot, small):
    # what docs/roll_tab.png shows: every axis with its unit, no label or title cut, the component legend
    # beside its plot (over it, it hid half the curves) in words, not the engine's keys
    w = make_window()
    small(w)
    set_cell(w.m_cond, "wavelength_ratios", "1:6:8")  # past the roll natural frequency, for the decay curve
    w.show()
    w.resize(1280, 720)
    qtbot.waitUntil(lambda: w.width() == 1280 and w.height() == 720, timeout=5000)
    panel = w.roll_panel
    w.plot_tabs.setCurrentWidget(panel)
    panel.edits["length"].setText("0.5")
    panel.edits["breadth"].setText("0.01")
    assert panel.apply_keels()
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    qtbot.waitUntil(lambda: len(panel.c_decay.getData()[0] if panel.c_decay.getData()[0] is not None else []) > 0,
                    timeout=10000)
    qtbot.wait(100)  # the layouts follow the new size and the new titles through the event loop
    for p, units in ((panel.p_rao, ("deg/m", None)), (panel.p_comp, (None, "rad/s")), (panel.p_decay, ("deg", "s"))):
        for side, unit in zip(("left", "bottom"), units):
            ax = p.getAxis(side)
            if unit is not None:
                assert f"({unit})" in ax.label.toPlainText()
            room = ax.geometry().height() if side == "left" else ax.geometry().width()
            assert ax.label.boundingRect().width() <= room, ax.label.toPlainText()
        assert p.titleLabel.item.boundingRect().width() <= p.geometry().width(), p.titleLabel.text
    assert panel.comp_legend.parentItem() is not panel.p_comp.vb
    names = [label.text for _sample, label in panel.comp_legend.items]
    assert "bilge keels: normal force" in names and not any("_" in n for n in names)
    assert "Ikeda's method" in panel.info.text() and "bilge keels" in panel.info.text()
