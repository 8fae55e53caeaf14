"""The Study tab (gui/study_tab.py): a tiny study run in the worker, the plots, and a point opening its variant."""

import numpy as np
import pytest

pytestmark = pytest.mark.gui

BASE = {"L": 100.0, "B": 15.0, "d": 6.0, "Cb": 0.6, "Cw": 0.75, "KG": 6.0}


def small(tab, n=3):
    tab.n_variants.setValue(n)
    tab.froude.setText("0.15")
    tab.wavelengths.setText("0.6, 1.0, 1.5")
    tab.n_panels.setValue(6)
    tab.n_sections.setValue(12)
    tab.where.setCurrentText("this process")  # no pool start in a test (the pool is tests/test_study.py's)


def test_a_study_runs_in_the_worker_and_plots_formula_and_strip(qtbot):
    from seasheet.gui.study_tab import StudyTab

    opened = []
    tab = StudyTab(base=lambda: dict(BASE), open_hull=lambda hull, name: opened.append((hull, name)))
    qtbot.addWidget(tab)
    small(tab)
    with qtbot.waitSignal(tab.finished, timeout=120000) as got:
        assert tab.run()
    result = got.args[0]
    assert len(result) == 3 and not result.failures
    assert tab.run_button.isEnabled() and not tab.cancel_button.isEnabled()
    tab.quantity.setCurrentText("heave_rao_peak")
    x, y = tab.strip_points.getData()
    assert len(x) == 3
    np.testing.assert_array_equal(np.sort(y), np.sort(result.values("heave_rao_peak")[:, 1, 0, 0]))
    fx, fy = tab.versus_points.getData()  # strip against formula: one point per variant
    np.testing.assert_array_equal(np.sort(fx), np.sort(result.values("heave_rao_peak")[:, 0, 0, 0]))
    # a click on a point: the variant it carries is shown and opens in the window
    point = tab.strip_points.points()[1]
    tab._on_clicked(tab.strip_points, [point])
    index = int(point.data())
    assert tab.selected == index and f"variant {index}" in tab.detail.text()
    tab.open_selected()
    (hull, name), = opened
    assert name == f"study variant {index}"
    assert hull.particulars.Cb == pytest.approx(result.variants[index].get("Cb"), rel=1e-9)


def test_bad_inputs_are_refused_with_the_field_named(qtbot):
    from seasheet.gui.study_tab import StudyTab

    tab = StudyTab(base=lambda: dict(BASE))
    qtbot.addWidget(tab)
    small(tab)
    tab.froude.setText("3")
    assert not tab.run()
    assert "conditions.froude" in tab.status.text()


def test_the_window_has_the_study_tab_and_opens_a_variant(make_window, qtbot):
    w = make_window()
    tabs = [w.plot_tabs.tabText(i) for i in range(w.plot_tabs.count())]
    assert "Study" in tabs
    tab = w.study_tab
    small(tab, n=2)
    assert tab.spec_dict()["base"]["particulars"]["L"] == pytest.approx(w.hull.particulars.L)
    with qtbot.waitSignal(tab.finished, timeout=120000):
        assert tab.run()
    tab.select(0)
    tab.open_selected()
    assert w.hull.name == "GUI study variant 0"
    assert w.hull.particulars.Cb == pytest.approx(tab.result.variants[0].get("Cb"), rel=1e-9)


def test_cancel_stops_the_study_between_variants(qtbot):
    from seasheet.gui.study_tab import StudyTab

    tab = StudyTab(base=lambda: dict(BASE))
    qtbot.addWidget(tab)
    small(tab, n=40)
    tab.controller.progress.connect(lambda *_: tab.controller.cancel())  # cancel at the first progress
    with qtbot.waitSignal(tab.controller.cancelled, timeout=120000):
        assert tab.run()
    qtbot.waitUntil(lambda: not tab.controller.running(), timeout=60000)
    assert tab.result is None and tab.status.text() == "cancelled" and tab.run_button.isEnabled()


def test_the_default_cb_range_stays_below_the_windows_cw_and_a_typed_one_is_kept(qtbot):
    # Cb ≥ Cw is an impossible hull (hull_from_particulars refuses it): the defaults must not ask for one
    from seasheet.gui.study_tab import RANGES, StudyTab

    tab = StudyTab(base=lambda: {**BASE, "Cw": 0.70})
    qtbot.addWidget(tab)
    tab.fit_cb_range()  # what showing the tab does (showEvent)
    _, lo, hi = tab.vary["Cb"]
    assert lo.value() == RANGES["Cb"][0] and hi.value() == pytest.approx(0.69)
    hi.setValue(0.72)  # typed: kept, and the study records the impossible variants itself
    tab.fit_cb_range()
    assert hi.value() == pytest.approx(0.72)
    roomy = StudyTab(base=lambda: dict(BASE))  # Cw 0.75: the default 0.75 is cut to 0.74
    qtbot.addWidget(roomy)
    roomy.fit_cb_range()
    assert roomy.vary["Cb"][2].value() == pytest.approx(0.74)
