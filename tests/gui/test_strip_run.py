"""Strip runs in the worker: signals in order, parts combined, cancel, close during a run, export."""

import threading
import time

import numpy as np
import pytest

from seasheet import engine
from seasheet.gui import bridge
from seasheet.gui.worker import RunController

pytestmark = pytest.mark.gui

needs_strip = pytest.mark.skipif(not bridge.strip_available(), reason="engine.iter_strip not available yet")


def slow_job(n=400, dt=0.01, started=None):
    """A stand-in for engine.iter_strip: yields Progress every dt seconds, returns a marker."""
    def job():
        if started is not None:
            started.set()
        for k in range(n):
            time.sleep(dt)
            yield engine.Progress(k, n, "fake")
        return "done"
    return job


def record(ctrl):
    order = []
    ctrl.begun.connect(lambda n: order.append(("begun", n)))
    ctrl.progress.connect(lambda f, t: order.append(("progress", f)))
    ctrl.partial.connect(lambda k, r: order.append(("partial", k)))
    ctrl.finished.connect(lambda r: order.append(("finished", len(r))))
    ctrl.cancelled.connect(lambda: order.append(("cancelled",)))
    ctrl.failed.connect(lambda m: order.append(("failed", m)))
    ctrl.stopped.connect(lambda: order.append(("stopped",)))
    return order


@needs_strip
def test_small_strip_run_signals_in_order(make_window, qtbot, cell, small):
    w = make_window(parts=2)
    small(w)
    order = record(w.run_controller())
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    kinds = [o[0] for o in order]
    assert kinds[0] == "begun" and order[0][1] == 2
    assert kinds[-2:] == ["finished", "stopped"]
    assert kinds.index("partial") < len(kinds) - 2
    assert [o[1] for o in order if o[0] == "partial"] == [0, 1]
    first_partial = kinds.index("partial")
    assert "progress" in kinds[1:first_partial]  # progress arrives before the first part's results
    fr = [o[1] for o in order if o[0] == "progress"]
    assert fr == sorted(fr) and fr[-1] == pytest.approx(1.0)
    assert "failed" not in kinds and "cancelled" not in kinds
    # the curves are the engine's numbers for these conditions, parts joined in order
    res = w.strip
    assert isinstance(res, engine.StripResult)  # the parts joined by engine.concat_results
    np.testing.assert_allclose(res.wavelength_ratios, [0.5, 1.0, 1.5])
    x, y = w.tabs["Coefficients"].data("A33", "strip")
    np.testing.assert_allclose(x, [0.5, 1.0, 1.5])
    np.testing.assert_allclose(y, np.asarray(res.added_mass)[0, 0, :, 2, 2], rtol=1e-12)
    # the comparison table now has strip values and deviations at the check points it covers
    fv, sv, dv = w.compare.cells[(2, 0)]  # λ/L 1.0, A33
    assert sv == pytest.approx(float(y[1]), rel=1e-12) and dv == pytest.approx((fv - sv) / abs(sv), rel=1e-12)
    # the meter ran (a hang guard, not a speed test: 1 s failed twice at a load average of 10 on 2 cores, the
    # first run of a process loading numba's cache; the 100 ms target and its figures: benchmarks/gui.md)
    assert np.isfinite(w.last_run_block_ms) and w.last_run_block_ms < 10000.0
    assert "finished" in w.run_status.text()
    assert "of this run" in w.compare_label.text() and "engine." not in w.compare_label.text()
    # a tab not drawn yet is built and drawn when shown: the heave RAO magnitude of the run
    assert not w.tabs["Motions"].built
    w.plot_tabs.setCurrentWidget(w.tabs["Motions"])
    _x, heave = w.tabs["Motions"].data("heave", "strip EXACT")
    np.testing.assert_allclose(heave, np.abs(np.asarray(res.rao("exact"))[0, 0, :, 2]), rtol=1e-12)
    w.plot_tabs.setCurrentWidget(w.tabs["Coupling"])
    _x, a35 = w.tabs["Coupling"].data("A35", "strip")
    np.testing.assert_allclose(a35, np.asarray(res.added_mass)[0, 0, :, 2, 4], rtol=1e-12)


@needs_strip
def test_parts_join_to_the_single_run(make_window, qtbot, cell, small):
    """Two parts joined by engine.concat_results equal one engine run over all wavelengths (the same numbers)."""
    w = make_window(parts=2)
    small(w)
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        w.run_strip()
    one = engine.solve_strip(w._run_hull, w.strip_conditions, w.inputs()[0].options)
    two = w.strip
    np.testing.assert_allclose(two.added_mass, one.added_mass, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(two.rao("exact"), one.rao("exact"), rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(two.omega_e, one.omega_e, rtol=1e-13)
    np.testing.assert_allclose(two.exciting("nsm"), one.exciting("nsm"), rtol=1e-10, atol=1e-12)
    assert bridge.combine_strip([one]) is one and bridge.combine_strip([None]) is None


def test_cancel_stops_at_the_next_yield(qtbot):
    ctrl = RunController()
    order = record(ctrl)
    started = threading.Event()
    ctrl.start([slow_job(started=started), slow_job()])
    assert started.wait(10)
    qtbot.waitUntil(lambda: any(o[0] == "progress" for o in order), timeout=10000)
    t0 = time.perf_counter()
    with qtbot.waitSignal(ctrl.stopped, timeout=10000):
        ctrl.cancel()
    assert time.perf_counter() - t0 < 2.0
    kinds = [o[0] for o in order]
    assert "cancelled" in kinds and "finished" not in kinds and "partial" not in kinds
    assert not ctrl.running()


@needs_strip
def test_cancel_a_real_run_keeps_the_window_usable(make_window, qtbot, cell, small):
    w = make_window(parts=3)
    small(w)
    cell(w.m_cond, "wavelength_ratios", "0.4:2:9")
    order = record(w.run_controller())
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip()
        # at once, on this thread: cancelling on the worker's "begun" signal raced a run that the faster
        # engine can finish before the GUI thread handles that signal
        w.cancel_strip()
    assert ("cancelled",) in order and not any(o[0] == "finished" for o in order)
    assert "cancelled" in w.run_status.text()
    assert w.actions["run"].isEnabled() and not w.actions["cancel"].isEnabled()


def test_close_during_a_run_leaves_no_thread(make_window, qtbot, monkeypatch):
    w = make_window()
    started = threading.Event()
    monkeypatch.setattr(bridge, "strip_available", lambda: True)
    monkeypatch.setattr(w, "strip_jobs", lambda *a: [slow_job(n=100000, dt=0.005, started=started)])
    assert w.run_strip() is True
    assert started.wait(10)
    thread = w.run_controller()._thread
    t0 = time.perf_counter()
    assert w.close() is True
    assert time.perf_counter() - t0 < 5.0
    assert not w.run_controller().running()
    assert thread is None or not thread.isRunning()
    qtbot.wait(50)  # queued signals of the stopped worker arrive without harm


def test_a_failing_run_keeps_the_previous_results(make_window, qtbot, monkeypatch):
    w = make_window()
    monkeypatch.setattr(bridge, "strip_available", lambda: True)

    def broken():
        yield engine.Progress(0, 1, "2D sections")
        raise engine.InputError.single("hull", "x", "something the engine refuses")

    w.strip = "previous"
    monkeypatch.setattr(w, "redraw", lambda: None)
    monkeypatch.setattr(w, "strip_jobs", lambda *a: [broken])
    with qtbot.waitSignal(w.run_controller().stopped, timeout=10000):
        w.run_strip()
    text = w.run_status.toolTip()
    assert "failed" in text and "engine refuses" in text and "previous results stay" in text
    assert w.strip == "previous"


@needs_strip
def test_export_workbook_and_read_back(make_window, qtbot, tmp_path, cell, small):
    openpyxl = pytest.importorskip("openpyxl")
    w = make_window(parts=1)
    small(w)
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        w.run_strip()
    out = w.export("xlsx", tmp_path / "report.xlsx")
    assert out.exists() and not list(tmp_path.glob(".*.tmp"))
    wb = openpyxl.load_workbook(out, data_only=True)
    numbers = []
    for ws in wb.worksheets:
        for row in ws.iter_rows(values_only=True):
            numbers.extend(v for v in row if isinstance(v, float))
    assert len(wb.sheetnames) >= 2
    # the strip heave added mass and the formula A33 at λ/L 1.0 are in the workbook as computed
    a33_strip = float(np.asarray(w.strip.added_mass)[0, 0, 1, 2, 2])
    assert any(abs(v - a33_strip) <= 1e-9 * abs(a33_strip) for v in numbers)
    record = w.formula_inputs(w.inputs()[0])
    fres, _ = bridge.solve_formulas(record.particulars, w.strip_conditions, rho=record.rho)
    a33_f = float(np.asarray(fres.A33).reshape(-1)[1])
    assert any(abs(v - a33_f) <= 1e-9 * abs(a33_f) for v in numbers)


def test_export_json_and_csv_formula_only(window, tmp_path):
    """Without a strip run the report carries the formula results; JSON read back equals them."""
    import json

    out = window.export("json", tmp_path / "r.json")
    doc = json.loads(out.read_text(encoding="utf-8"))
    record = window.formula_inputs(window.inputs()[0])
    fres, _ = bridge.solve_formulas(record.particulars, record.conditions, rho=record.rho)
    want = np.asarray(fres.A33).reshape(-1)

    def numbers(o):
        if isinstance(o, dict):
            for v in o.values():
                yield from numbers(v)
        elif isinstance(o, list):
            for v in o:
                yield from numbers(v)
        elif isinstance(o, float):
            yield o

    got = list(numbers(doc))
    assert all(any(abs(g - v) <= 1e-12 * abs(v) for g in got) for v in want[:3])
    csv_out = window.export("csv", tmp_path / "r.csv")
    assert csv_out.stat().st_size > 0 and not list(tmp_path.glob(".*.tmp"))


def test_import_s175_offsets(window, s175_path):
    # source: shared/data/README.md: Lpp 175 m, B 25.4 m, Cb 0.569, Cw 0.709 by trapezoidal integration
    hull = window.import_offsets(s175_path)
    vals, problems = window.m_part.values()
    assert problems == {}
    assert vals["L"] == pytest.approx(175.0, rel=1e-3) and vals["B"] == pytest.approx(25.4, rel=5e-3)
    assert vals["Cb"] == pytest.approx(0.569, rel=5e-3) and vals["Cw"] == pytest.approx(0.709, rel=5e-3)
    assert window.hull_source["x_positive"] == "aft"  # read from the file's own header
    assert window.m_part.flagged() == [] and hull is window.hull
    assert window.dirty


@needs_strip
def test_close_during_a_real_run(make_window, qtbot, cell, small):
    w = make_window(parts=3)
    small(w)
    cell(w.m_cond, "wavelength_ratios", "0.4:2:9")
    begun = []
    w.run_controller().begun.connect(lambda n: begun.append(n))
    assert w.run_strip() is True
    qtbot.waitUntil(lambda: bool(begun), timeout=30000)
    t0 = time.perf_counter()
    assert w.close() is True
    assert time.perf_counter() - t0 < 30.0  # waits at most for the batch in progress
    assert not w.run_controller().running()
    qtbot.wait(50)


@needs_strip
def test_head_seas_lateral_plots_say_zero_by_symmetry(make_window, qtbot, cell, small):
    # issue 12 item 2: sway, roll and yaw in head seas are 0 by symmetry and the plot says so
    w = make_window(parts=1)
    small(w)
    cell(w.m_cond, "headings_deg", "180")
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    w.plot_tabs.setCurrentWidget(w.tabs["Motions"])
    qtbot.waitUntil(lambda: w.tabs["Motions"].built, timeout=10000)
    w.redraw(all_tabs=True)
    notes = w.tabs["Motions"]._notes
    for key in ("sway", "roll", "yaw"):
        assert "0 by symmetry" in notes[key], (key, notes[key])
        _x, y = w.tabs["Motions"].data(key, "strip EXACT")
        assert np.all(np.asarray(y) == 0)
    assert "0 by symmetry" not in notes["heave"]


@needs_strip
def test_roll_plot_warns_without_viscous_roll_damping(make_window, qtbot, small):
    # issue 12 item 12: the run's undamped-roll note reaches the roll plot's title, and goes with damping
    from tests.gui.conftest import set_cell

    w = make_window(parts=1)
    small(w)  # β 135°: roll is excited
    set_cell(w.m_opt, "roll_damping", "none")  # the GUI's default is Ikeda (issue 15): the undamped case asked for
    w.plot_tabs.setCurrentWidget(w.tabs["Motions"])  # only the visible tab is drawn
    title = lambda: w.tabs["Motions"].plots["roll"].titleLabel.text  # noqa: E731
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    assert bridge.roll_undamped(w.strip)
    qtbot.waitUntil(lambda: bridge.ROLL_UNDAMPED_SHORT in title(), timeout=10000)
    assert "#b45309" in title()  # shown as a warning, not a grey aside
    assert bridge.ROLL_UNDAMPED_SHORT not in w.tabs["Motions"].plots["heave"].titleLabel.text
    set_cell(w.m_opt, "roll_damping_ratio", "0.05")
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    assert not bridge.roll_undamped(w.strip)
    qtbot.waitUntil(lambda: bridge.ROLL_UNDAMPED_SHORT not in title(), timeout=10000)


@needs_strip
def test_status_is_for_the_user_and_follows_a_new_hull(make_window, qtbot, small):
    # issue 12 item 7: the progress bar ended on "longest GUI block 485 ms" (a developer's metric), and the
    # status kept "strip run finished" after a new hull was loaded
    w = make_window(parts=1)
    small(w)
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    assert "finished" in w.run_status.text()
    assert "GUI block" not in w.progress.format() and "ms" not in w.progress.format()
    w.load_example("box")
    assert "finished" not in w.run_status.text() and "new hull" in w.run_status.text()


def test_the_next_part_waits_until_the_gui_thread_has_drawn_this_one(make_window, qtbot, monkeypatch):
    # issue 12 item 8: the GUI thread drew each part of an S-175 run while the worker already solved the next
    # one (both cores, the GIL): the event loop stood still for 130-450 ms. Now the worker waits for the
    # drawing; the redraw here takes 0.2 s, so a next part that did not wait would start before it ends
    w = make_window()
    monkeypatch.setattr(bridge, "strip_available", lambda: True)
    drawn, seen = threading.Event(), []
    real_redraw = w.redraw

    def slow_redraw(*a, **kw):
        if not w._new_parts:  # the "running" notes at the start
            return real_redraw(*a, **kw)
        time.sleep(0.2)  # a part arrived (a stand-in result: nothing to plot)
        drawn.set()

    def part(k):
        def job():
            seen.append((k, drawn.is_set()))
            yield engine.Progress(0, 1, "fake")
            return f"part {k}"
        return job

    monkeypatch.setattr(w, "redraw", slow_redraw)
    monkeypatch.setattr(w, "strip_jobs", lambda *a: [part(0), part(1)])
    monkeypatch.setattr(bridge, "combine_strip", lambda parts: parts[-1] if parts else None)
    with qtbot.waitSignal(w.run_controller().stopped, timeout=10000):
        assert w.run_strip()
    w.strip = w.strip_parts = None  # the stand-ins are not results
    assert seen == [(0, False), (1, True)]


def test_a_run_that_waits_for_drawing_never_stalls_without_it(qtbot, monkeypatch):
    # a wait_for_draw run whose parts nobody draws goes on after gui.worker.DRAW_WAIT_S per part
    from seasheet.gui import worker

    monkeypatch.setattr(worker, "DRAW_WAIT_S", 0.05)
    ctrl = RunController()
    order = record(ctrl)
    with qtbot.waitSignal(ctrl.stopped, timeout=10000):
        ctrl.start([slow_job(n=2, dt=0.001)] * 3, wait_for_draw=True)
    assert [o for o in order if o[0] in ("partial", "finished")] == [("partial", 0), ("partial", 1), ("partial", 2),
                                                                     ("finished", 3)]


@needs_strip
@pytest.mark.qt_log_ignore("does not support propagateSizeHints")  # the offscreen platform, on show()
def test_head_seas_motions_tab_at_1280_by_720_titles_whole_and_x_axes_aligned(make_window, qtbot, cell, small):
    # issue 12 item 2 and 7, seen in the S-175 screenshot under Xvfb: the "0 by symmetry" note cut the titles
    # ("sway RAO (strip: 0 by symmetry (head or followi"), and the plots below a narrower y-axis showed another
    # λ/L range (pyqtgraph lines linked x-axes up on screen); at 1280 × 720 every title fits its plot, its
    # explanation is in the plot's tooltip, and every plot of the tab shows the same x range
    w = make_window(parts=1)
    w.show()
    w.resize(1280, 720)
    small(w)
    cell(w.m_cond, "headings_deg", "180")
    w.plot_tabs.setCurrentWidget(w.tabs["Motions"])
    with qtbot.waitSignal(w.run_controller().stopped, timeout=120000):
        assert w.run_strip() is True
    qtbot.wait(200)
    tab = w.tabs["Motions"]
    assert "symmetric hull" in tab.widgets["sway"].toolTip()
    # a curve that is exactly 0 is drawn on ±1 of its unit, not on the range the 135° curves left
    assert all(tuple(tab.plots[k].vb.viewRange()[1]) == (-1.0, 1.0) for k in ("sway", "roll", "yaw"))
    assert tuple(tab.plots["heave"].vb.viewRange()[1]) != (-1.0, 1.0)
    ranges = set()
    for key, p in tab.plots.items():
        title = p.titleLabel.item.boundingRect().width()
        assert title <= p.vb.width() + p.getAxis("left").width(), (key, p.titleLabel.text)
        ranges.add(tuple(round(v, 9) for v in p.vb.viewRange()[0]))
    assert len(ranges) == 1, ranges
