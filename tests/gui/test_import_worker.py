"""File → Import offsets reads the file in the worker; the GUI thread only takes the hull (issue 12 item 8).

The S-175 import ran engine.load_hull twice (its header says x is positive aft), the hull's sections and
the redraw on the GUI thread: the event loop stood still for 150-700 ms (benchmarks/gui.md). These tests
check where the work runs, not how long it takes (speed lives in benchmarks/bench_gui_latency.py).
"""

import threading
from pathlib import Path

import pytest

from seasheet.gui import bridge, import_job

RES = Path(__file__).resolve().parents[2] / "resources"


def _import_through_the_menu(window, qtbot, path):
    window.ask_path = lambda *a: str(path)
    with qtbot.waitSignal(window.import_signals.import_stopped, timeout=60000):
        window.import_offsets_dialog()


def test_the_s175_file_is_read_in_the_worker_and_taken_on_the_gui_thread(window, qtbot, monkeypatch, spy_threads, s175_path):
    loads, takes, ready = [], [], []
    spy_threads(bridge, "load_hull", loads)
    real_take = window._take_import

    def take(imp, reread):
        takes.append(threading.current_thread())
        # what the window draws from the hull was built before the hull reached this thread
        ready.append({n for n, _spacing in imp.hull._panel_sets} >= set(import_job.SECTION_PANELS))
        return real_take(imp, reread)

    monkeypatch.setattr(window, "_take_import", take)
    before = window.hull
    _import_through_the_menu(window, qtbot, s175_path)
    main = threading.main_thread()
    # the S-175 header says x is positive aft: two reads, both in the worker
    assert len(loads) == 2 and all(t is not main for t in loads)
    assert takes == [main] and ready == [True]
    assert window.hull is not before and window.hull_source["x_positive"] == "aft"
    assert window.hull_source["path"] == str(Path(s175_path).absolute())
    vals, problems = window.m_part.values()
    # source: shared/data/README.md, Lpp 175 m
    assert problems == {} and vals["L"] == pytest.approx(175.0, rel=1e-3)
    assert window.dirty and "imported s175_offsets.csv" in window.status.toolTip()


def test_the_menu_import_emits_the_hull_it_took(window, qtbot):
    got = []
    window.import_signals.imported.connect(got.append)
    _import_through_the_menu(window, qtbot, RES / "wigley_grid.csv")
    assert got == [window.hull] and window.offsets_view == "grid"
    assert not window.import_running()


@pytest.mark.parametrize("answer, x_positive", [("reverse", "aft"), ("keep", "forward"), ("cancel", None)])
def test_a_reversed_hull_is_asked_about_and_read_again_in_the_worker(window, qtbot, monkeypatch, spy_threads, answers, tmp_path,
                                                                     answer, x_positive):
    # resources/s175_offsets.csv without its "POSITIVE AFT" header line: read forward, the bulb is at the
    # stern, so the import asks (issue 12 item 9); "reverse" reads the file again, in the worker
    rows = [ln for ln in (RES / "s175_offsets.csv").read_text(encoding="utf-8").splitlines()
            if ln and not ln.startswith("#")]
    path = tmp_path / "ship.csv"
    path.write_text("# Lpp=175 m, T=9.5 m\n" + "\n".join(rows) + "\n", encoding="utf-8")
    loads = []
    spy_threads(bridge, "load_hull", loads)
    answers.queue.append(answer)
    before = window.hull
    stopped = []
    window.import_signals.import_stopped.connect(lambda: stopped.append(1))
    window.ask_path = lambda *a: str(path)
    window.import_offsets_dialog()
    qtbot.waitUntil(lambda: bool(stopped), timeout=60000)
    assert "looks reversed" in answers.asked[0]
    assert all(t is not threading.main_thread() for t in loads)
    assert len(loads) == (2 if answer == "reverse" else 1) and stopped == [1]
    if x_positive is None:
        assert window.hull is before
    else:
        assert window.hull is not before and window.hull_source["x_positive"] == x_positive


def test_a_file_the_engine_refuses_is_reported_and_changes_nothing(window, qtbot, tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("station,x_m,y_m,z_m\n1,0,not a number,0\n", encoding="utf-8")
    before = window.hull
    _import_through_the_menu(window, qtbot, path)
    assert window.hull is before and window.status.toolTip().startswith("import offsets:")


def test_a_second_import_waits_for_the_first(window, qtbot, s175_path):
    window.ask_path = lambda *a: str(s175_path)
    with qtbot.waitSignal(window.import_signals.import_stopped, timeout=60000):
        assert window.start_import(s175_path) is True
        assert window.start_import(s175_path) is False  # one import at a time
        assert window.status.text() == "an import is already going"
