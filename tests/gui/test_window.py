"""The window: example at first start, live formula curves, validation, paste/copy, files, settings."""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.gui import bridge
from seasheet.gui.widgets import CONVENTIONS_HTML

pytestmark = pytest.mark.gui


def test_example_opens_at_first_start(window):
    # source: seed 001 Fig. 5 (L 2 m, B 0.3 m, d 0.125 m) and (247): Cb 0.56073, Cw 0.69333
    assert "modified-wigley" in window.windowTitle()
    vals, problems = window.m_part.values()
    assert problems == {}
    assert vals["L"] == pytest.approx(2.0) and vals["B"] == pytest.approx(0.3) and vals["d"] == pytest.approx(0.125)
    assert vals["Cb"] == pytest.approx(0.56073, abs=5e-6) and vals["Cw"] == pytest.approx(0.69333, abs=5e-6)
    # the geometry column agrees with the entered particulars (ticks, nothing flagged)
    assert window.m_part.flagged() == []
    assert "✓" in window.m_part.data(window.m_part.index(window.m_part.names().index("Cb"), 3))
    # formula curves are drawn, the body plan too
    x, y = window.tabs["Coefficients"].data("A33", "formula")
    assert len(x) > 100 and np.isfinite(y).all() and (y > 0).all()
    (fy, fz), (ay, az) = window.body_plan.curve_data()
    assert np.nanmax(fy) == pytest.approx(0.15, rel=1e-6)  # midship station (x = 0) drawn with the fore body
    # the aft body's fullest station is x = −L/60: half-breadth (B/2)(1 − ξ²)(1 + 0.2 ξ²) there, seed 001 (244)
    xi = -1.0 / 30.0
    assert np.nanmin(ay) == pytest.approx(-0.15 * (1 - xi ** 2) * (1 + 0.2 * xi ** 2), rel=1e-9)


def test_formula_curves_follow_an_edit(window, qtbot, cell):
    tab = window.tabs["Coefficients"]
    _, a33_before = tab.data("A33", "formula")
    with qtbot.waitSignal(window.formulas_updated, timeout=5000) as sig:
        assert cell(window.m_part, "B", "0.33")
    ms = sig.args[0]
    assert ms < 1000.0  # hang guard only; the 50 ms target is measured in benchmarks/gui.md
    _, a33_after = tab.data("A33", "formula")
    assert a33_after.shape == a33_before.shape
    assert not np.allclose(a33_after, a33_before)
    # the curve is the engine's own formula result at the new breadth (computed, not stored)
    grid, fres, _ctx = window.formula
    record = window.inputs()[0]
    assert record.particulars.B == 0.33
    part = record.on_hull(window.hull).particulars  # the particulars typed, the mass set of the strip run
    ref, _notes = bridge.solve_formulas(part, engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=grid),
                                        rho=record.rho)
    np.testing.assert_allclose(a33_after, np.asarray(ref.A33).reshape(-1), rtol=1e-12)
    # the geometry column now flags B as differing from the hull
    assert "B" in window.m_part.flagged()
    assert "B" in window.problem_label.text()


def test_invalid_value_is_marked_explained_and_kept_from_the_engine(window, monkeypatch, cell):
    calls = []
    real = bridge.solve_formulas
    monkeypatch.setattr(bridge, "solve_formulas", lambda *a, **k: (calls.append(a), real(*a, **k))[1])
    m = window.m_part
    assert cell(m, "Cw", "0.4")  # below Cb = 0.5607: the engine's validation refuses it
    window.update_formulas()
    assert "Cw" in m.problems()
    assert "Cw" in window.problem_label.text() and "Cb" in window.problem_label.text()
    row = m.names().index("Cw")
    assert m.data(m.index(row, 2), role=8) is not None  # Qt.BackgroundRole: marked
    assert "Cw" in m.data(m.index(row, 2), role=3)  # Qt.ToolTipRole: explained
    assert cell(m, "L", "two")
    window.update_formulas()
    assert "not a number" in window.problem_label.text()
    assert calls == []  # nothing invalid reached the engine
    assert window.run_strip() is False and "red cells" in window.run_status.text()
    assert cell(m, "L", "2") and cell(m, "Cw", "0.69333")
    window.update_formulas()
    assert m.problems() == {} and len(calls) == 1


def test_invalid_conditions_are_marked(window, cell):
    assert cell(window.m_cond, "froude", "0.1, 1.5")
    assert "froude" in window.m_cond.problems() and "Froude" in window.problem_label.text()
    assert cell(window.m_cond, "wavelength_ratios", "0.3:3")
    assert "start:stop:count" in window.problem_label.text()


def test_paste_grid_into_offsets_and_copy_back(window, qtbot):
    # a stations × waterlines block as Excel puts it on the clipboard (TSV)
    grid = "x\t0\t0.05\t0.1\n-1\t0\t0.01\t0.02\n0\t0.1\t0.14\t0.15\n1\t0\t0.01\t0.02\n"
    window.v_off.setCurrentIndex(window.m_off.index(0, 0))
    window.v_off.paste(grid)
    secs = window.m_off.sections()
    assert [s[0] for s in secs] == [-1.0, 0.0, 1.0]
    np.testing.assert_allclose(secs[1][1], [0.0, 0.1, 0.14, 0.15])  # closed at the keel
    np.testing.assert_allclose(secs[1][2], [0.0, 0.0, 0.05, 0.1])
    (fy, _), (ay, _) = window.body_plan.curve_data()
    assert np.nanmax(fy) == pytest.approx(0.15) and np.nanmin(ay) == pytest.approx(-0.02)
    assert window.dirty and window.offsets_edited
    # copy gives TSV back, cell for cell
    v = window.v_off
    from PySide6.QtCore import QItemSelectionModel

    v.selectionModel().select(window.m_off.index(3, 1), QItemSelectionModel.Select)
    v.selectionModel().select(window.m_off.index(3, 2), QItemSelectionModel.Select)
    assert v.selection_tsv() == "0\t0\n"
    # a bad cell is marked and named
    v.setCurrentIndex(window.m_off.index(0, 2))
    v.paste("abc\n")
    assert any("not a number" in p for p in window.offsets_problems())


def test_paste_name_value_pairs_into_particulars(window):
    window.v_part.setCurrentIndex(window.m_part.index(0, 2))
    n = window.v_part.paste("B\t0.31\nd\t0,13\n")  # a decimal comma as a European Excel copies it
    assert n == 2
    vals, problems = window.m_part.values()
    assert vals["B"] == pytest.approx(0.31) and vals["d"] == pytest.approx(0.13) and problems == {}
    assert window.dirty and window.windowTitle().endswith("*")
    window.v_cond.setCurrentIndex(window.m_cond.index(0, 2))
    window.v_cond.paste("froude\t0.1, 0.2\n")
    assert [window.speed.itemData(i) for i in range(window.speed.count())] == [0.1, 0.2]  # selectors follow


def test_seed_nondimensional_switch_matches_the_engine(window):
    tab = window.tabs["Coefficients"]
    _, si = tab.data("A33", "formula")
    window.units.setCurrentIndex(1)
    _, nd = tab.data("A33", "formula")
    grid, fres, ctx = window.formula
    # K·A33/(ρBL), K = ω_e²/g (seed 000 Fig. 2.5) computed here independently of gui.curves
    U = 0.15 * math.sqrt(ctx.g * 2.0)
    k0 = 2 * np.pi / (grid * 2.0)
    we = np.abs(np.sqrt(ctx.g * k0) - k0 * U * math.cos(math.radians(135.0)))
    np.testing.assert_allclose(nd, si * we ** 2 / ctx.g / (ctx.rho * 0.3 * 2.0), rtol=1e-12)
    if hasattr(fres, "nondim"):
        try:
            ka33 = np.asarray(fres.nondim("KA33")).reshape(-1)
        except Exception:  # noqa: BLE001 - the name set of nondim may differ
            ka33 = None
        if ka33 is not None:
            np.testing.assert_allclose(nd, ka33, rtol=1e-9)


def test_x_axis_switch(window):
    tab = window.tabs["Coefficients"]
    x_lam, _ = tab.data("A33", "formula")
    window.x_axis.setCurrentIndex(1)  # ω0
    x_w, _ = tab.data("A33", "formula")
    np.testing.assert_allclose(x_w, np.sqrt(engine.constants.G * 2 * np.pi / (x_lam * 2.0)), rtol=1e-12)
    window.x_axis.setCurrentIndex(window.x_axis.findData("period"))
    x_t, _ = tab.data("A33", "formula")
    np.testing.assert_allclose(x_t, 2 * np.pi / x_w, rtol=1e-12)  # deep water: T = 2π/ω0


def test_crosshair_reads_all_curves(window):
    tab = window.tabs["Coefficients"]
    tab.show_crosshair(1.0)
    text = tab.readout.text()
    x, y = tab.data("A33", "formula")
    assert "x = 1" in text and f"formula {np.interp(1.0, x, y):.4g}" in text
    # a series hidden from its legend is left out
    tab.curves[("A33", "formula")].setVisible(False)
    assert "A33: formula" not in tab.read_at(1.0)


def test_legend_click_toggles_a_series(window):
    from PySide6.QtCore import Qt

    tab = window.tabs["Coefficients"]
    legend = tab.plots["A33"].legend
    sample = next(s for s, label in legend.items if label.text == "formula")

    class Click:  # the part of a pyqtgraph mouse-click event the legend sample reads
        def button(self):
            return Qt.MouseButton.LeftButton

        def accept(self):
            pass

    assert tab.curves[("A33", "formula")].isVisible()
    sample.mouseClickEvent(Click())
    assert not tab.curves[("A33", "formula")].isVisible()
    sample.mouseClickEvent(Click())
    assert tab.curves[("A33", "formula")].isVisible()


def test_context_menu_svg_exporter_is_registered(window, tmp_path):
    import pyqtgraph as pg

    from seasheet.gui.plots import QtSVGExporter

    assert QtSVGExporter in pg.exporters.listExporters()
    out = QtSVGExporter(window.tabs["Forces"].plots["E3S"]).export(str(tmp_path / "e3s.svg"))
    assert b"<svg" in out.read_bytes()[:2000]


def test_plot_export_png_svg(window, tmp_path):
    tab = window.tabs["Coefficients"]
    png = tab.export("A33", tmp_path / "a33.png")
    svg = tab.export("A33", tmp_path / "a33.svg")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in svg.read_bytes()[:2000]


def test_save_reopen_compare(window, make_window, tmp_path, cell):
    cell(window.m_part, "Cm", "0.92")
    cell(window.m_mass, "kyy", "0.5")
    cell(window.m_cond, "wavelength_ratios", "0.4:2.4:11")
    assert window.dirty and window.windowTitle().endswith("*")
    path = window.save_project(tmp_path / "wigley")
    assert path.name == "wigley.json"
    assert not window.dirty and not window.windowTitle().endswith("*")
    assert not list(tmp_path.glob(".*.tmp"))  # atomic: no temporary left behind
    window.update_formulas()
    other = make_window(open_example=False)
    other.open_project(path)
    for a, b in ((window.m_part, other.m_part), (window.m_mass, other.m_mass), (window.m_cond, other.m_cond),
                 (window.m_opt, other.m_opt)):
        assert {n: a.text(n) for n in a.names()} == {n: b.text(n) for n in b.names()}
    np.testing.assert_allclose(other.tabs["Coefficients"].data("A33", "formula")[1],
                               window.tabs["Coefficients"].data("A33", "formula")[1], rtol=1e-12)
    assert str(path) in other.recent_files()
    # the file is an engine project: the engine reads the hull with the mass properties typed
    hull = engine.load_hull(path)
    assert hull.particulars.kyy == pytest.approx(0.5)


def test_corrupt_project_changes_nothing(window, tmp_path):
    bad = tmp_path / "bad.seasheet"
    bad.write_text('{"format": "seasheet-project", "schema_ver', encoding="utf-8")
    before = {n: window.m_part.text(n) for n in window.m_part.names()}
    from seasheet.gui.files import ProjectError

    with pytest.raises(ProjectError, match="corrupt or truncated"):
        window.open_project(bad)
    bad.write_text('{"format": "seasheet-project", "schema_version": 99}', encoding="utf-8")
    with pytest.raises(ProjectError, match="update SeaSheet"):
        window.open_project(bad)
    assert {n: window.m_part.text(n) for n in window.m_part.names()} == before


def test_prompt_before_discarding(window, answers, cell):
    cell(window.m_part, "B", "0.31")
    answers.queue = ["cancel"]
    assert window.close() is False and window.isVisible() is not None
    assert len(answers.asked) == 1 and "unsaved" in answers.asked[0]
    answers.queue = ["discard"]
    assert window.close() is True


def test_settings_remembered(make_window, settings):
    w = make_window()
    w.x_axis.setCurrentIndex(2)
    w.units.setCurrentIndex(1)
    w.plot_tabs.setCurrentIndex(2)
    w.close()
    w2 = make_window()
    assert w2.x_axis.currentData() == "omega_e" and w2.units.currentData() is True
    assert w2.plot_tabs.currentIndex() == 2
    assert settings.fileName().endswith("seasheet-test.ini")  # never the user's settings


def test_conventions_dialog(window):
    d = window.conventions_dialog()  # not shown: the offscreen platform warns on show()
    assert "x forward, y starboard, z down" in d.text.toPlainText()
    for phrase in ("x forward, y starboard, z down", "180° head seas", "K·A33/(ρBL)", "e<sup>+iωt</sup>"):
        assert phrase in CONVENTIONS_HTML


def test_missing_strip_shows_not_available(window, monkeypatch):
    monkeypatch.setattr(bridge, "strip_available", lambda: False)
    window.redraw()
    assert "not available yet" in window.tabs["Coefficients"].plots["A33"].titleLabel.text
    assert window.run_strip() is False and "not available in this installation" in window.run_status.text()


def test_compare_table_colours_formula_only_until_strip(window):
    cells = window.compare.cells
    fv, sv, dv = cells[(2, 0)]  # λ/L 1.0, A33
    grid, fres, _ = window.formula
    k = int(np.flatnonzero(np.isclose(grid, 1.0))[0])
    assert fv == pytest.approx(float(np.asarray(fres.A33).reshape(-1)[k]), rel=1e-12)
    assert math.isnan(sv) and math.isnan(dv)


def test_hull_tab_sectional_area_integrates_to_the_volume(window):
    """∫A(x)dx over the body plan's sections equals the geometry's volume (trapezoid, 61 stations)."""
    x, area = window.hull_view._area.getData()
    hs = bridge.hydrostatics_of(window.hull)
    # source: seed 001 (247): ∇ = Cb L B d with Cb 0.56073. Tolerance: 20-panel polygons inscribed in the
    # sections (about −0.15 %) and the trapezoid rule on 60 intervals
    assert np.trapezoid(area, x) == pytest.approx(hs["volume"], rel=3e-3)
    assert hs["volume"] == pytest.approx(0.56073 * 2.0 * 0.3 * 0.125, rel=1e-4)
    assert window.hull_view.table.rowCount() >= 10


def test_edited_offsets_rebuild_the_hull(window, qtbot, cell):
    """A box pasted as a grid becomes the hull: the geometry column then shows its B and Cb."""
    cell(window.m_part, "d", "1.0")
    rows = ["x\t0\t0.5\t1\t1.5"] + [f"{x}\t1\t1\t1\t1" for x in (-5, -2.5, 0, 2.5, 5)]
    window.v_off.paste("\n".join(rows) + "\n")
    qtbot.waitUntil(lambda: window.hull_source.get("kind") == "offsets", timeout=10000)
    geo = window.m_part._geometry
    # a 10 m × 2 m box cut at the entered draught 1.0 m: B 2, d 1, Cb = Cw = 1
    assert geo["B"] == pytest.approx(2.0, rel=1e-9) and geo["d"] == pytest.approx(1.0, rel=1e-9)
    assert geo["Cb"] == pytest.approx(1.0, rel=1e-6) and geo["Cw"] == pytest.approx(1.0, rel=1e-6)
    assert {"B", "Cb", "Cw"} <= set(window.m_part.flagged())  # the Wigley's particulars differ: flagged


def test_import_xlsx_offsets(window, tmp_path):
    openpyxl = pytest.importorskip("openpyxl")
    wb = openpyxl.Workbook()
    ws = wb.active
    ws.append(["x", 0.0, 0.5, 1.0])
    for x in (-5.0, 0.0, 5.0):
        ws.append([x, 1.0, 1.0, 1.0])
    path = tmp_path / "box.xlsx"
    wb.save(path)
    window.import_offsets(path, draft=0.8)
    vals, problems = window.m_part.values()
    assert problems == {}
    assert vals["B"] == pytest.approx(2.0) and vals["d"] == pytest.approx(0.8) and vals["Cb"] == pytest.approx(1.0)
    secs = window.m_off.sections()  # the hull's own stations (its n_sections), spanning the file's
    assert secs[0][0] == pytest.approx(-5.0) and secs[-1][0] == pytest.approx(5.0)
    # a flat bottom stays in contour order (keel, bilge corner, side): no zig-zag in the body plan
    y, z = secs[len(secs) // 2][1], secs[len(secs) // 2][2]
    assert np.all(np.diff(np.hypot(y, 0.8 - z)) != 0)


def test_mass_properties_the_hull_refuses_are_marked(window, cell):
    cell(window.m_mass, "LCG", "5")  # beyond L/2 = 1 m
    assert "LCG" in window.m_mass.problems() or "LCG" in window.problem_label.text()
    assert window.run_strip() is False
    assert "red cells" in window.run_status.text()


def test_sections_tab_computes_in_the_worker(window, qtbot):
    """The Sections tab: 2D coefficients along the length at the chosen λ/L, from engine.solve_section."""
    if not bridge.available("solve_section"):
        pytest.skip("engine.solve_section not available yet")
    with qtbot.waitSignal(window._sec_run.finished, timeout=120000):
        window.plot_tabs.setCurrentWidget(window.sections_tab)
    x, a33 = window.sections_tab.data("a33")
    assert len(x) == window.hull.n_sections - 1  # the two zero-breadth end stations have no section
    # the midship section's value is the engine's own for that contour and frequency
    ps = window.hull.panels(30)
    mid = int(np.argmin(np.abs(ps.x)))
    key, _hull, omega, n, rho = window.sections_request()
    ref = engine.solve_section(engine.Section.from_points(ps.y[mid], ps.z[mid]), omega, rho=rho)
    k = int(np.argmin(np.abs(x)))
    assert a33[k] == pytest.approx(float(np.asarray(ref.added_mass)[1, 1]), rel=1e-12)
    assert np.all(np.isfinite(a33)) and np.all(a33 > 0)


def test_keyboard_copy_and_paste_through_the_clipboard(window, qtbot):
    from PySide6.QtCore import QItemSelectionModel, Qt
    from PySide6.QtGui import QGuiApplication

    v, m = window.v_part, window.m_part
    v.selectionModel().select(m.index(0, 0), QItemSelectionModel.Select)
    v.selectionModel().select(m.index(0, 2), QItemSelectionModel.Select)
    v.selectionModel().select(m.index(1, 0), QItemSelectionModel.Select)
    v.selectionModel().select(m.index(1, 2), QItemSelectionModel.Select)
    qtbot.keyClick(v, Qt.Key_C, Qt.ControlModifier)
    assert QGuiApplication.clipboard().text() == "L\t2\nB\t0.3\n"  # TSV of the selected cells
    QGuiApplication.clipboard().setText("B\t0.32\n")
    v.setCurrentIndex(m.index(0, 2))
    qtbot.keyClick(v, Qt.Key_V, Qt.ControlModifier)
    assert window.m_part.values()[0]["B"] == pytest.approx(0.32)


def test_open_a_project_the_engine_wrote(window, tmp_path):
    """A project saved by engine.save_project (no 'gui' entry) opens with the hull's own particulars."""
    box = engine.example_hull("box")
    path = engine.save_project(engine.Project(hull=box, conditions=engine.Conditions(froude=0.1, headings_deg=150.0,
                                                                                       wavelength_ratios=[0.5, 1.0])),
                               tmp_path / "box.json")
    window.open_project(path)
    vals, problems = window.m_part.values()
    assert problems == {} and vals["L"] == pytest.approx(box.particulars.L) and vals["B"] == pytest.approx(box.particulars.B)
    assert window.m_cond.text("wavelength_ratios") == "0.5, 1"
    assert window.selected() == (0.1, 150.0)
    assert window.m_part.flagged() == []


def test_synthesize_hull_from_particulars(window, cell):
    # issue 2: the synthesis reproduces Cb and Cw within 0.5 % and LCF within 0.1 % of L
    cell(window.m_part, "Cb", "0.6")
    cell(window.m_part, "Cw", "0.75")
    hull = window.hull_from_particulars()
    assert hull is not None and window.hull is hull and window.hull_source["kind"] == "particulars"
    geo = window.m_part._geometry
    assert geo["Cb"] == pytest.approx(0.6, rel=5e-3) and geo["Cw"] == pytest.approx(0.75, rel=5e-3)
    assert not {"Cb", "Cw", "L", "B", "d"} & set(window.m_part.flagged())
    assert window.m_off.rowCount() > 0 and window.dirty


def test_forces_tab_total_is_froude_krylov_plus_scattering(window):
    """The formula's total heave force drawn equals E3FK + E3S of the same result (the force decomposition)."""
    window.plot_tabs.setCurrentWidget(window.tabs["Forces"])
    _, total = window.tabs["Forces"].data("E3", "formula")
    grid, fres, _ = window.formula
    np.testing.assert_allclose(total, np.abs(np.asarray(fres.E3FK) + np.asarray(fres.E3S)).reshape(-1), rtol=1e-12)
    window.cplx.setCurrentIndex(window.cplx.findData("phase"))
    _, ph = window.tabs["Forces"].data("E3S", "formula")
    np.testing.assert_allclose(ph, np.degrees(np.angle(np.asarray(fres.E3S).reshape(-1))), atol=1e-9)


def test_strip_options_table_carries_every_engine_field(window, cell):
    """Every StripOptions field appears with the engine's default, typed as the record declares it."""
    import dataclasses

    record, problems = window.inputs()
    assert problems == {}
    # defaults round-trip through the table; roll damping starts at the user-facing Ikeda (issue 15, docs/roll.md)
    assert record.options == engine.StripOptions(roll_damping="ikeda")
    for f in dataclasses.fields(engine.StripOptions):
        assert f.name in window.m_opt.names()
    strs = [f.name for f in dataclasses.fields(engine.StripOptions) if f.type in ("str", str)]
    assert cell(window.m_opt, strs[0], "nonsense")
    assert strs[0] in window.m_opt.problems()  # the engine's own validation names the field


def test_kg_edit_moves_og_and_gm_and_both_sides_read_one_mass_set(window, cell):
    """One mass record: OG, GM, GM_L follow an edited KG, and the formulas get the strip run's mass set."""
    assert cell(window.m_mass, "KG", "0.09")
    vals, problems = window.m_mass.values()
    assert problems == {}
    hs = window.hull.hydrostatics()  # source: OG = d − KG, GM = KB + BM − KG (engine.follow_mass)
    assert vals["OG"] == pytest.approx(hs.d - 0.09, rel=1e-5) and vals["GM"] == pytest.approx(hs.kb + hs.bm - 0.09, rel=1e-5)
    assert not {"OG", "GM", "GML"} & set(window.m_mass.flagged())  # the geometry column agrees
    window.update_formulas()  # (edits are coalesced to one recompute per event-loop turn)
    record, _ = window.inputs()
    formula_side = window.formula[1].particulars
    strip_side = record.hull_for(window.hull).particulars
    for k in ("KG", "OG", "GM", "GML", "LCG", "kxx", "kyy", "kzz"):
        assert getattr(formula_side, k) == getattr(strip_side, k), k


def test_an_invalid_length_is_one_error(window, cell):
    assert cell(window.m_part, "L", "-2")
    _record, problems = window.inputs()
    assert set(problems) == {"L"}  # no knock-on on xf or LCG, which are checked against L
    assert cell(window.m_opt, "n_sections", "61")
    assert "Simpson" in window.m_opt.problems()["n_sections"] and "60 or 62" in window.m_opt.problems()["n_sections"]


def test_hull_tab_area_axis_keeps_square_metres(make_window):
    # issue 12 item 7: the Wigley midship area 0.0341 m² was labelled "34 mm²" (pyqtgraph's SI prefix
    # scales by 1000, a square metre by 10⁶): the area axis shows m² as they are
    w = make_window()
    axis = w.hull_view.area.getAxis("left")
    assert axis.autoSIPrefix is False
    axis.setRange(0.0, 0.0341)
    assert "mm" not in axis.labelString() and "m²" in axis.labelString()


def test_input_names_are_not_clipped(make_window):
    # issue 12 item 7: input names were cut ("headings_…", "waveleng…", "roll_damp…") by a fixed 80 px column
    w = make_window()
    for v, m in ((w.v_part, w.m_part), (w.v_mass, w.m_mass), (w.v_cond, w.m_cond), (w.v_opt, w.m_opt)):
        fm = v.fontMetrics()
        for row in range(m.rowCount()):
            text = str(m.index(row, 0).data())
            assert v.columnWidth(0) >= fm.horizontalAdvance(text), (text, v.columnWidth(0))


@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
def test_window_fits_1280_by_720(make_window, qtbot):
    # issue 12 item 6: the window could not shrink below 1414 px, so on a 1366 × 768 screen the status bar and
    # the comparison table fell off; at 1280 × 720 both are inside the window
    w = make_window()
    assert w.minimumSizeHint().width() <= 1280 and w.minimumSizeHint().height() <= 720
    w.show()
    w.resize(1280, 720)
    qtbot.waitUntil(lambda: w.width() == 1280 and w.height() == 720, timeout=5000)
    qtbot.wait(100)  # the layouts follow the new size through the event loop
    bar = w.statusBar().geometry()
    assert bar.bottom() < w.height() and bar.right() < w.width()
    table = w.compare.mapTo(w, w.compare.rect().bottomRight())
    assert table.x() <= w.width() and table.y() <= w.height()
    # and every row of the comparison table is in view (it showed 2 of its 4 rows and a scroll bar)
    port = w.compare.viewport().rect()
    for row in range(w.compare.rowCount()):
        assert port.contains(w.compare.visualItemRect(w.compare.item(row, 0))), row


@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
@pytest.mark.parametrize("size", [None, (1280, 720), (1500, 920)])
def test_every_input_row_is_in_view(make_window, qtbot, size):
    # issue 12 item 7: the Mass tab's kzz row was half hidden under the table's bottom edge (the tables got a
    # fixed 200 px); at the window's first size (None: the size it picks for the screen), at 1280 × 720 and at
    # 1500 × 920, the last row of every input table lies inside its viewport, with no scroll bar needed
    w = make_window()
    w.show()
    if size is not None:
        w.resize(*size)
        qtbot.waitUntil(lambda: (w.width(), w.height()) == size, timeout=5000)
    qtbot.wait(100)  # the splitter and the tabs follow the size through the event loop
    for k, v in enumerate((w.v_part, w.v_mass, w.v_cond, w.v_opt)):
        w.input_tabs.setCurrentIndex(k)
        qtbot.wait(20)
        m = v.model()
        port = v.viewport().rect()
        for row in range(m.rowCount()):
            for col in range(m.columnCount()):
                r = v.visualRect(m.index(row, col))
                assert port.contains(r), (m.names()[row], col, r, port)
        assert not v.verticalScrollBar().isVisible() and not v.horizontalScrollBar().isVisible()


def test_what_the_window_says_names_no_engine_function(window):
    # issue 12 item 7: a new user read "engine.compare of this run", "(engine.hull_from_particulars)" and
    # "the two layouts engine.load_hull reads": every label, action, tooltip and status the window shows
    # speaks of the ship, not of the Python API (the Conventions dialog documents the API on purpose)
    from PySide6.QtGui import QAction
    from PySide6.QtWidgets import QComboBox, QLabel

    window.hull_from_particulars()
    texts = [window.status.toolTip(), window.run_status.toolTip(), window.compare_label.text()]
    for w in window.findChildren(QLabel) + window.findChildren(QComboBox):
        texts += [w.toolTip()] + ([w.text()] if isinstance(w, QLabel) else [])
    for a in window.findChildren(QAction):
        texts += [a.text(), a.toolTip()]
    assert len(texts) > 40
    assert [t for t in texts if "engine." in t] == []


def test_hull_tab_hydrostatics_show_units_and_say_what_each_is(window):
    # issue 12 item 7: the Hull tab listed "volume 0.0262", "lcb", "i_t" without units or meaning
    t = window.hull_view.table
    rows = {t.item(r, 0).text(): r for r in range(t.rowCount())}
    assert t.item(rows["volume"], 2).text() == "m³" and "volume" in t.item(rows["volume"], 0).toolTip().lower()
    assert t.item(rows["i_t"], 2).text() == "m⁴" and t.item(rows["lcb"], 0).toolTip().endswith("+ forward")
    assert t.item(rows["Cb"], 2).text() == ""  # a coefficient has no unit (engine.field_info's "-")


def test_kg_edit_on_the_s175_reaches_the_warning_line_and_the_hull_tab(window, cell, s175_path):
    # issue 12 item 3, seen in the Xvfb screenshot of the Mass tab: after KG 9.55 on the imported S-175 the
    # geometry column agreed (✓) while the line below still said "differs from the geometry …: OG, GM"
    # (flagged against the old KG), the Hull tab still listed KG 9.27049, and the progress bar showed no text
    window.import_offsets(s175_path)
    assert cell(window.m_mass, "KG", "9.55")  # source: shared/data/README.md, KG 9.55 m
    vals, _ = window.m_mass.values()
    assert window.m_mass.flagged() == [] and "differs" not in window.problem_label.text()
    t = window.hull_view.table
    hull_tab = {t.item(r, 0).text(): float(t.item(r, 1).text()) for r in range(t.rowCount())}
    for k in ("KG", "OG", "GM", "GML"):
        assert hull_tab[k] == pytest.approx(vals[k], rel=1e-5), k
    assert hull_tab["KG"] == pytest.approx(9.55)
    assert window.progress.text() == "strip: idle"
