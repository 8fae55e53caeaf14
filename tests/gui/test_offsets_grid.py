"""The offsets editor's two layouts: stations × waterlines grid and points per section."""

from pathlib import Path

import numpy as np
import pytest

from seasheet import engine
from seasheet.gui import bridge

RES = Path(__file__).resolve().parents[2] / "resources"


def _wigley_tsv() -> str:
    """resources/wigley_grid.csv (modified Wigley, seed 001 (244), tabulated) as Excel's TSV."""
    lines = [ln for ln in (RES / "wigley_grid.csv").read_text().splitlines() if ln and not ln.startswith("#")]
    return "\n".join(ln.replace(",", "\t") for ln in lines) + "\n"


def _select_all(view):
    view.selectAll()
    return view.selection_tsv()


def test_paste_wigley_grid_rebuilds_the_hull_and_copies_back(window, qtbot):
    tsv = _wigley_tsv()
    assert window.set_offsets_view("grid")
    window.v_grid.setCurrentIndex(window.m_grid.index(0, 0))
    window.v_grid.paste(tsv)
    # copy back: the whole grid, cell for cell as pasted
    assert _select_all(window.v_grid) == tsv
    # the body plan redraws from the grid (21 stations): midship (drawn with the fore body) 0.15 m wide
    # at the top waterline, the widest aft station (x = -0.1) 0.148797 m (the table's values)
    (fy, fz), (ay, _) = window.body_plan.curve_data()
    assert np.nanmax(fy) == 0.15 and np.nanmin(ay) == -0.148797
    assert len(window.offsets_sections()) == 21
    qtbot.waitUntil(lambda: window.hull_source.get("kind") == "offsets", timeout=10000)
    hs = window.hull.hydrostatics()
    ref = engine.wigley_hull(2.0, 0.3, 0.125).hydrostatics()  # the analytic modified Wigley (seed 001 (244))
    # 11 waterlines 15 mm apart: the chords of the tabulated contour lose about 1 % of the volume
    # (the same tolerances as tests/test_offsets_io.py::test_resources_tables for this table)
    assert hs.Cw == pytest.approx(ref.Cw, rel=1e-3)
    assert hs.Cb == pytest.approx(ref.Cb, rel=1.5e-2)
    assert hs.volume == pytest.approx(ref.volume, rel=1.5e-2)
    assert hs.B == pytest.approx(0.3, rel=1e-6) and hs.L == pytest.approx(2.0, rel=1e-6)
    # the same table read by engine.load_hull from the file gives the same hull
    hf = engine.load_hull(RES / "wigley_grid.csv", n_sections=window.hull.n_sections).hydrostatics()
    assert hs.volume == pytest.approx(hf.volume, rel=1e-9)


def test_switch_grid_to_points_and_back_is_lossless(window):
    tsv = _wigley_tsv()
    window.set_offsets_view("grid")
    window.v_grid.setCurrentIndex(window.m_grid.index(0, 0))
    window.v_grid.paste(tsv)
    before = window.offsets_sections()
    assert window.set_offsets_view("points")
    assert "without loss" in window.offsets_note
    after = window.offsets_sections()
    assert len(after) == len(before)
    for (xa, ya, za), (xb, yb, zb) in zip(before, after):
        assert xa == xb
        np.testing.assert_array_equal(ya, yb)
        np.testing.assert_array_equal(za, zb)
    # and back to the grid: the same numbers (the grid's own points lie on common waterlines)
    assert window.set_offsets_view("grid")
    assert "without loss" in window.offsets_note
    back = np.array([[float(c) for c in r[1:]] for r in window.m_grid.block()[1:]])
    orig = np.array([[float(c) for c in ln.split("\t")[1:]] for ln in tsv.splitlines()[1:]])
    np.testing.assert_allclose(back, orig, rtol=1e-6, atol=1e-9)  # re-formatted to 6 significant digits


def test_points_to_grid_interpolates_and_says_so(window):
    # the example's offsets are panel points at heights that differ between sections
    assert window.offsets_view == "points"
    assert window.set_offsets_view("grid")
    assert "interpolation" in window.offsets_note and "largest change" in window.offsets_note
    assert len(window.m_grid.block()) - 1 == len(window.m_off.sections())


def test_folded_section_cannot_become_a_grid(window):
    # a section whose contour comes back down (z not increasing from the keel)
    rows = []
    for st, x in enumerate((-1.0, 0.0, 1.0)):
        for y, z in ((0.0, 0.0), (0.1, 0.05), (0.12, 0.03), (0.15, 0.1)):
            rows.append(f"{st}\t{x}\t{y}\t{z}")
    window.v_off.setCurrentIndex(window.m_off.index(0, 0))
    window.v_off.paste("\n".join(rows) + "\n")
    assert not window.set_offsets_view("grid")
    assert window.offsets_view == "points" and window.offsets_switch.currentData() == "points"
    assert "fold back" in window.offsets_note


def test_points_view_copy_back_equals_paste(window):
    text = "0\t-1\t0\t0\n0\t-1\t0.0125\t0.05\n1\t0\t0\t0\n1\t0\t0.15\t0.05\n2\t1\t0\t0\n2\t1\t0.0125\t0.05\n"
    window.v_off.setCurrentIndex(window.m_off.index(0, 0))
    window.v_off.paste(text)
    assert _select_all(window.v_off).startswith(text)


def test_grid_bad_cell_is_marked(window):
    window.set_offsets_view("grid")
    window.v_grid.setCurrentIndex(window.m_grid.index(2, 3))
    window.v_grid.paste("abc\n")
    assert any("not a number" in p for p in window.offsets_problems())
    from PySide6.QtCore import Qt

    from seasheet.gui.models import INVALID

    assert window.m_grid.data(window.m_grid.index(2, 3), Qt.BackgroundRole).color() == INVALID


def test_grid_view_saved_and_reopened(window, make_window, tmp_path):
    window.set_offsets_view("grid")
    window.v_grid.setCurrentIndex(window.m_grid.index(0, 0))
    window.v_grid.paste(_wigley_tsv())
    window._offsets_to_hull()
    p = window.save_project(tmp_path / "g.json")
    w2 = make_window(open_example=False)
    w2.open_project(p)
    assert w2.offsets_view == "grid" and w2.m_grid.block() == window.m_grid.block()


def test_body_plan_follows_a_grid_cell_edit(window):
    window.set_offsets_view("grid")
    window.v_grid.setCurrentIndex(window.m_grid.index(0, 0))
    window.v_grid.paste(_wigley_tsv())
    m = window.m_grid
    row = next(r for r in range(1, m.rowCount()) if m.block()[r][0] == "0")  # midship
    assert m.setData(m.index(row, m.columnCount() - 1), "0.2")
    (fy, _), _a = window.body_plan.curve_data()
    assert np.nanmax(fy) == 0.2
    assert window.dirty and window.offsets_edited


def test_grid_column_without_a_height_is_named(window):
    window.set_offsets_view("grid")
    window.v_grid.setCurrentIndex(window.m_grid.index(0, 0))
    window.v_grid.paste("x\t0\t\t0.1\n-1\t0\t0.01\t0.02\n0\t0.1\t0.14\t0.15\n1\t0\t0.01\t0.02\n")
    assert any("without a height" in p for p in window.offsets_problems())
    window._offsets_to_hull()
    assert "without a height" in window.problem_label.text()


def test_import_a_grid_file_shows_its_cells(window):
    path = RES / "wigley_grid.csv"
    hull = window.import_offsets(path)
    assert window.offsets_view == "grid"
    assert _select_all(window.v_grid) == _wigley_tsv()  # the file's cells, comments left out
    assert window.hull is hull and window.hull_source["kind"] == "file"
    assert len(window.offsets_sections()) == 21


def test_import_a_points_file_into_the_grid_view(window, s175_path):
    window.set_offsets_view("grid")
    window.import_offsets(s175_path)  # the S-175 table is in the points layout, x positive aft
    assert window.hull_source["x_positive"] == "aft"
    # the hull's sections (panel points at heights that differ between sections) stay in the grid view,
    # interpolated onto waterlines, and the note says so
    assert window.offsets_view == "grid", window.offsets_note
    assert "interpolation" in window.offsets_note
    assert window.m_grid.rowCount() - 1 == len(window.m_off.sections())


@pytest.mark.parametrize("answer, x_positive", [("reverse", "aft"), ("discard", "forward"), ("cancel", None)])
def test_import_asks_when_the_hull_looks_reversed(window, answers, tmp_path, answer, x_positive):
    # issue 12 item 9: resources/s175_offsets.csv without the header line that says "POSITIVE AFT", so
    # nothing flips it: read forward, its bulb is at the stern, and the import asks through confirm
    from seasheet.gui.project_actions import Question

    rows = [ln for ln in (RES / "s175_offsets.csv").read_text(encoding="utf-8").splitlines()
            if ln and not ln.startswith("#")]
    path = tmp_path / "ship.csv"
    path.write_text("# Lpp=175 m, T=9.5 m\n" + "\n".join(rows) + "\n", encoding="utf-8")
    before = window.hull
    answers.queue.append(answer)  # 'discard' (any other answer): keep the table as read
    hull = window.import_offsets(path)
    question = answers.asked[-1]
    assert isinstance(question, Question) and "looks reversed" in question and "x positive aft" in question
    assert set(question.choices) == {"reverse", "keep", "cancel"}
    if x_positive is None:
        assert hull is None and window.hull is before  # cancelled: the window keeps its hull
        return
    assert window.hull is hull and window.hull_source["x_positive"] == x_positive
    assert (bridge.reversed_note(hull) is None) == (x_positive == "aft")


def test_a_header_saying_positive_aft_is_followed_without_asking(window, answers):
    # resources/s175_offsets.csv says "POSITIVE AFT" in its header: read so, the hull is the right way round
    hull = window.import_offsets(RES / "s175_offsets.csv")
    assert window.hull_source["x_positive"] == "aft" and bridge.reversed_note(hull) is None
    assert answers.asked == []
