"""The Seaway tab (gui/seaway_tab.py): an edit of the sea state redraws from the kept response sets, criteria
edits recompute operability, bad input is named, the project entry round-trips, and the window wires it."""

import numpy as np
import pytest

from seasheet import engine


@pytest.fixture(scope="module")
def strip():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.1, 0.2], headings_deg=[0, 45, 90, 135, 180],
                             wavelength_ratios=np.linspace(0.3, 3, 12))
    return engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))


@pytest.fixture
def tab(qtbot, strip):
    from seasheet.gui.seaway_tab import SeawayTab

    t = SeawayTab()
    qtbot.addWidget(t)
    t.hs.setValue(0.05)
    t.period.setValue(1.5)
    t.set_strip(strip)
    return t


def test_sea_state_edit_redraws_without_a_new_strip_run(tab, strip):
    rs = tab.results["strip"].responses
    with_hs = tab.results["strip"].significant("heave")
    tab.hs.setValue(0.10)
    assert tab.results["strip"].responses is rs  # the response set is kept: no strip run, no new transfers
    np.testing.assert_allclose(tab.results["strip"].significant("heave"), 2 * with_hs, rtol=1e-12)  # linear in Hs
    tab.response.setCurrentIndex(tab.response.findData("heave"))
    x, y = tab._curves["sig strip 0"].getData()
    np.testing.assert_allclose(y, tab.results["strip"].significant("heave")[0])
    _, s = tab._curves["wave"].getData()
    np.testing.assert_allclose(s, tab.results["strip"].spectrum.density(tab.results["strip"].omega))
    assert np.isfinite(tab.last_redraw_ms)


def test_criteria_edit_recomputes_operability_and_bad_limits_are_named(tab):
    before = tab.operability["strip"].percent.copy()
    row = [c.name for c in tab.criteria.criteria].index("RMS vertical acceleration at bridge")
    tab.table.item(row, 4).setText("0.001")
    assert tab.criteria.criteria[row].limit == 0.001
    assert np.all(tab.operability["strip"].percent <= before + 1e-12)
    assert np.any(tab.operability["strip"].percent < before)
    tab.table.item(row, 4).setText("abc")
    assert "RMS vertical acceleration at bridge" in tab.note.text()
    assert tab.criteria.criteria[row].limit == 0.001


def test_project_entry_round_trips_and_scatter_errors_name_the_cell(tab, qtbot, tmp_path, strip):
    from seasheet.gui.seaway_tab import SeawayTab

    row = [c.name for c in tab.criteria.criteria].index("RMS roll")
    tab.table.item(row, 4).setText("3.5")
    d = tab.project_seaway()
    other = SeawayTab()
    qtbot.addWidget(other)
    other.load_project_seaway(d)
    other.set_strip(strip)
    assert other.criteria == tab.criteria and other.hs.value() == pytest.approx(0.05)
    bad = tmp_path / "bad.csv"
    bad.write_text("Hs_m\\Tz_s,5.5\n0.5,-2\n", encoding="utf-8")
    assert not tab.load_scatter(bad)
    assert "bad.csv cell B2" in tab.note.text()
    png = tab.export_polar(tmp_path / "polar.png")
    assert png.stat().st_size > 1000


def test_window_has_the_tab_and_it_follows_the_strip(window, strip):
    tab = window.seaway_tab
    assert window.plot_tabs.indexOf(tab) >= 0
    window.strip = strip
    window.strip_updated.emit()
    assert tab.strip is None  # hidden: nothing computed yet
    window.plot_tabs.setCurrentWidget(tab)
    assert tab.strip is strip and "strip" in tab.results


def test_window_saves_and_reopens_the_criteria(make_window, strip, tmp_path):
    import json

    w = make_window()
    w.seaway_tab.set_strip(strip)
    row = [c.name for c in w.seaway_tab.criteria.criteria].index("RMS roll")
    w.seaway_tab.table.item(row, 4).setText("4.5")
    path = w.save_project(tmp_path / "p.json")
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert doc["seaway"]["criteria"]["criteria"][row]["limit"] == 4.5
    w2 = make_window()
    w2.open_project(path)
    assert w2.seaway_tab.criteria.criteria[row].limit == 4.5
