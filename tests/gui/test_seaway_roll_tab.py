"""The Seaway tab's roll linearisation (gui/seaway_tab.py; docs/seaway.md): the choice re-linearises the
strip side in the sea state, the label names the linearisation and the amplitude, operability keeps the
run's linearisation."""

import math

import numpy as np
import pytest

from seasheet import engine


@pytest.fixture(scope="module")
def strip():
    hull = engine.example_hull("s175").with_sections(20).with_bilge_keels(engine.BilgeKeels(length=43.75,
                                                                                             breadth=0.45))
    w = np.linspace(0.25, 1.2, 16)
    cond = engine.Conditions([0.15], [90.0, 120.0], 2 * math.pi * 9.80665 / w**2 / float(hull.particulars.L))
    return engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12, roll_damping="ikeda"))


def test_roll_linearisation_choice_and_label(qtbot, strip):
    from seasheet.gui.seaway_tab import SeawayTab

    tab = SeawayTab()
    qtbot.addWidget(tab)
    tab.hs.setValue(3.0)
    tab.period.setValue(12.0)
    tab.set_strip(strip)
    assert "the strip run's (ikeda, roll amplitude 10°)" in tab.roll_label.text()
    run_roll = tab.results["strip"].significant("roll")
    op_run = tab.operability["strip"].percent.copy()
    tab.roll_lin.setCurrentIndex(tab.roll_lin.findData("stochastic"))
    r = tab.results["strip"]
    assert r.roll_linearisation.mode == "stochastic"
    assert "stochastic at σ_φ̇" in tab.roll_label.text() and "φ_eq" in tab.roll_label.text()
    assert np.all(r.significant("roll") > run_roll)  # less damping than at 10°: more roll
    np.testing.assert_array_equal(tab.operability["strip"].percent, op_run)  # operability: the run's
    tab.hs.setValue(4.0)  # an edit re-linearises in the new sea state
    r2 = tab.results["strip"]
    assert r2.roll_linearisation.mode == "stochastic"
    assert np.all(r2.roll_linearisation.sigma_roll_velocity > r.roll_linearisation.sigma_roll_velocity)
