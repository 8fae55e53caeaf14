"""The bilge keels are the user's input, and old projects open with the default roll damping (issue 15).

The keels typed on the Roll damping tab live in the window's input state (``window.bilge_keels``, given
to engine.RunInputs), not on its hull: a hull rebuilt from the tables gets them back, a project keeps
them, a new ship starts without. A project saved before roll damping was an option opens with Ikeda at
10°, as the CLI runs it (tests/test_inputs_keels_and_old_projects.py), and the window says so once.
"""

from __future__ import annotations

import json

import pytest

from seasheet import engine

KEELS = engine.BilgeKeels(0.5, 0.01, 0.1)  # on the 2 m modified Wigley (seed 001 Fig. 5), within its ends


def _type_keels(window, length, breadth, x_center=""):
    panel = window.roll_panel
    for key, text in (("length", length), ("breadth", breadth), ("x_center", x_center)):
        panel.edits[key].setText(text)
    return panel.apply_keels()


def _runs_keels(window):
    """The keels the next strip run's hull carries (gui/strip_run.py: record.hull_for(window.hull))."""
    record, problems = window.inputs()
    assert problems == {}
    return record.hull_for(window.hull).bilge_keels


def test_keels_survive_a_hull_rebuilt_from_the_particulars_and_from_the_offsets(window):
    assert _type_keels(window, "0.5", "0.01", "0.1") and window.bilge_keels == KEELS
    assert window.hull.bilge_keels is None and _runs_keels(window) == KEELS  # the input, not the hull's
    assert window.hull_from_particulars() is not None
    assert window.bilge_keels == KEELS and _runs_keels(window) == KEELS
    # an offsets cell edited and the edit undone (typed back): the hull is rebuilt twice, the keels stay
    m = window.m_off
    old = m.data(m.index(3, 2))
    m.setData(m.index(3, 2), "0.031")
    window._offsets_to_hull()
    assert window.hull_source["kind"] == "offsets" and _runs_keels(window) == KEELS
    m.setData(m.index(3, 2), old)
    window._offsets_to_hull()
    assert window.bilge_keels == KEELS and _runs_keels(window) == KEELS
    window.roll_panel.remove_keels()
    assert window.bilge_keels is None and _runs_keels(window) is None


def test_keels_go_through_a_project_and_a_new_ship_starts_without(window, make_window, tmp_path):
    assert _type_keels(window, "0.5", "0.01", "0.1")
    path = window.save_project(tmp_path / "keels")
    assert engine.load_hull(path).bilge_keels == KEELS  # the engine reads them from the file
    other = make_window(open_example=False)
    other.open_project(path)
    assert other.bilge_keels == KEELS and _runs_keels(other) == KEELS
    other.roll_panel.show_keels()
    assert [other.roll_panel.edits[k].text() for k in ("length", "breadth", "x_center")] == ["0.5", "0.01", "0.1"]
    other.roll_panel.remove_keels()
    assert other.dirty and engine.load_hull(other.save_project(tmp_path / "none")).bilge_keels is None
    other.load_example("box")  # another ship: the keels typed for this one do not follow
    assert other.bilge_keels is None and other.roll_panel.keel_label.text() != ""


def test_keels_a_rebuilt_hull_cannot_carry_are_said_and_the_rest_is_saved(window, cell, tmp_path):
    assert _type_keels(window, "0.5", "0.01")
    cell(window.m_part, "L", "0.45")  # shorter than one keel
    cell(window.m_cond, "wavelength_ratios", "0.5, 1.25")
    assert window.hull_from_particulars() is not None
    window.roll_panel.show_keels()
    assert "do not fit the hull as it is now" in window.roll_panel.keel_label.text()
    assert window.run_strip() is False and "bilge_keels.x_center" in window.problem_label.text()
    path = window.save_project(tmp_path / "short")
    project = engine.load_project(path)
    assert project.hull.bilge_keels is None and list(project.conditions.wavelength_ratios) == [0.5, 1.25]
    assert window.bilge_keels == KEELS.__class__(0.5, 0.01)  # still the user's, to change or take off


@pytest.mark.parametrize("length, breadth, x_center, field, said", [
    ("abc", "0.01", "", "length", "keel length: 'abc' is not a number"),
    ("", "0.01", "", "length", "keel length: a value is needed"),
    ("-1", "0.01", "", "length", "keel length -1 m: allowed a finite length > 0 m"),
    ("0.5", "0.2", "", "breadth", "keel breadth 0.2 m: allowed a keel breadth below min(B/2, d)"),
    ("1.5", "0.01", "0.5", "x_center", "keels' middle x 0.5 m: allowed keels within the hull"),
])
def test_a_keel_field_refuses_nonsense_by_name_and_keeps_the_keels(window, length, breadth, x_center, field, said):
    assert _type_keels(window, "0.5", "0.01", "0.1")
    window.dirty = False
    assert not _type_keels(window, length, breadth, x_center)
    panel = window.roll_panel
    assert said in panel.keel_label.text()
    assert panel.edits[field].styleSheet() != "" and all(e.styleSheet() == "" for k, e in panel.edits.items()
                                                          if k != field)
    assert window.bilge_keels == KEELS and not window.dirty


def _old_project(tmp_path, **opts):
    """A project file as SeaSheet wrote it before roll damping was an option (no roll_damping fields)."""
    path = engine.save_project(engine.Project(hull=engine.example_hull("modified-wigley"),
                                              options=engine.StripOptions(**opts)), tmp_path / "old.json")
    doc = json.loads(path.read_text(encoding="utf-8"))
    for k in ("roll_damping", "roll_amplitude_deg", "wave_amplitude_m"):
        doc["options"].pop(k)
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def test_an_old_project_opens_with_ikeda_at_10_degrees_and_says_so_once(window, tmp_path):
    path = _old_project(tmp_path)
    window.ask_path = lambda *a: str(path)
    window.open_project_dialog()
    assert window.m_opt.text("roll_damping") == "ikeda" and float(window.m_opt.text("roll_amplitude_deg")) == 10.0
    assert "saved before roll damping was an option" in window.status.toolTip()
    assert window.inputs()[0].options.roll_damping == "ikeda"  # what the next run uses
    again = window.save_project(tmp_path / "again.json")  # saved now: the file names its damping
    window.ask_path = lambda *a: str(again)
    window.open_project_dialog()
    assert window.m_opt.text("roll_damping") == "ikeda" and "roll damping" not in window.status.toolTip()


def test_a_project_that_chose_no_viscous_damping_keeps_it(window, tmp_path, cell):
    cell(window.m_opt, "roll_damping", "none")
    path = window.save_project(tmp_path / "none.json")
    window.ask_path = lambda *a: str(path)
    window.open_project_dialog()
    assert window.m_opt.text("roll_damping") == "none" and "roll damping" not in window.status.toolTip()
