"""The window's mesh import and WAMIT / OrcaFlex export: menus, injected dialogs, the engine's files.

The menu's import and exports run in workers (gui/interop_actions.py); these tests check where the work
runs and what a failure leaves, not how long it takes (speed lives in benchmarks/).
"""

import threading

import pytest
from test_export import read_orcaflex, read_wamit_34
from test_mesh_import import wigley_mesh

from seasheet import engine
from seasheet.engine.hull import mesh_import as mi
from seasheet.gui import bridge, import_job


@pytest.fixture
def wigley_stl(tmp_path):
    V, F = wigley_mesh()  # seed 001 (244), L 2 m, z = 0 on the waterline
    return mi.write_stl(tmp_path / "wigley.stl", V, F)


def test_the_file_menu_offers_the_interop_actions(window):
    texts = [a.text() for a in window.menuBar().actions()[0].menu().actions()]
    for key in ("import_mesh", "wamit", "orcaflex"):
        assert window.actions[key].text() in texts


def _mesh_through_the_menu(window, qtbot, path, options):
    window.ask_path = lambda *a: str(path)
    window.ask_mesh_options = lambda p: options
    with qtbot.waitSignal(window.import_signals.import_stopped, timeout=60000):
        window.import_mesh_dialog()


def test_import_a_mesh_through_the_dialogs_reads_it_in_the_worker(window, qtbot, monkeypatch, spy_threads, wigley_stl):
    loads, takes, ready = [], [], []
    spy_threads(bridge, "load_hull", loads)
    real_take = window._take_mesh

    def take(imp):
        takes.append(threading.current_thread())
        # the sections the window draws were built before the hull reached this thread
        ready.append({n for n, _spacing in imp.hull._panel_sets} >= set(import_job.SECTION_PANELS))
        return real_take(imp)

    monkeypatch.setattr(window, "_take_mesh", take)
    got = []
    window.import_signals.imported.connect(got.append)
    _mesh_through_the_menu(window, qtbot, wigley_stl, {"draft": 0.125, "stations": 31})
    main = threading.main_thread()
    assert len(loads) == 1 and loads[0] is not main  # read and sliced in the worker
    assert takes == [main] and ready == [True] and got == [window.hull]
    hs = window.hull.hydrostatics()
    assert hs.Cb == pytest.approx(0.56073, rel=5e-3)  # seed 001 (247), as tests/test_mesh_import.py
    assert window.hull_source["kind"] == "mesh" and window.dirty
    assert "mesh check: volume, LCB" in window.status.toolTip()
    window.ask_mesh_options = lambda path: None  # cancelled: nothing changes, nothing starts
    before = window.hull
    window.import_mesh_dialog()
    assert window.hull is before and not window.import_running()


def test_a_bad_mesh_is_reported_and_changes_nothing(window, qtbot, tmp_path):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"\0" * 100)
    before, source = window.hull, dict(window.hull_source)
    _mesh_through_the_menu(window, qtbot, bad, {"draft": 1.0})
    assert window.hull is before and window.hull_source == source
    assert window.status.toolTip().startswith("import mesh:") and "truncated" in window.status.toolTip()


def test_one_import_at_a_time_offsets_or_mesh(window, qtbot, wigley_stl, s175_path):
    with qtbot.waitSignal(window.import_signals.import_stopped, timeout=60000):
        assert window.start_mesh_import(wigley_stl, draft=0.125) is True
        assert window.start_import(s175_path) is False  # the mesh import holds the import worker
        assert window.start_mesh_import(wigley_stl) is False
        assert window.status.text() == "an import is already going"
    assert window.hull_source["kind"] == "mesh"


def _small_run(window):
    hull = engine.example_hull("modified-wigley").with_sections(10)
    window.strip = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=[180, 90],
                                                              wavelength_ratios=[1.0, 2.0]),
                                      engine.StripOptions(n_panels=6))


def _export_through_the_menu(window, qtbot, kind, path):
    window.ask_path = lambda *a: str(path)
    with qtbot.waitSignal(window.interop_signals.export_stopped, timeout=60000):
        window.export_interop_dialog(kind)


def test_export_wamit_and_orcaflex_from_the_last_run_in_the_worker(window, qtbot, monkeypatch, spy_threads, tmp_path):
    window.ask_path = lambda *a: str(tmp_path / "none.yml")
    window.export_interop_dialog("orcaflex")  # no run yet: said, nothing written, nothing started
    assert not (tmp_path / "none.yml").exists() and "a finished strip run" in window.status.toolTip()
    _small_run(window)
    writes = []
    spy_threads(bridge, "write_wamit", writes)
    spy_threads(bridge, "write_orcaflex", writes)
    _export_through_the_menu(window, qtbot, "wamit", tmp_path / "w.1")  # a chosen .1 file names the prefix
    assert sorted(p.name for p in tmp_path.glob("w.*")) == ["w.1", "w.3", "w.4", "w.conventions.txt"]
    assert {r[1] for r in read_wamit_34(tmp_path / "w.4")} == {180.0, 270.0}
    _export_through_the_menu(window, qtbot, "orcaflex", tmp_path / "w.yml")
    assert sorted(read_orcaflex(tmp_path / "w.yml")[1]) == [180.0, 270.0]
    assert len(writes) == 2 and all(t is not threading.main_thread() for t in writes)
    assert window.status.text() == "exported w.yml"


def test_a_failed_export_is_reported_and_leaves_the_old_file(window, qtbot, tmp_path):
    _small_run(window)
    target = tmp_path / "w.yml"
    target.write_text("the previous export\n", encoding="utf-8")
    _export_through_the_menu(window, qtbot, "orcaflex", target)
    good = target.read_text(encoding="utf-8")
    assert good != "the previous export\n"
    _export_through_the_menu(window, qtbot, "orcaflex", tmp_path / "no such folder" / "w.yml")
    assert window.status.toolTip().startswith("export orcaflex:")
    assert target.read_text(encoding="utf-8") == good


def test_one_export_at_a_time(window, qtbot, tmp_path):
    _small_run(window)
    with qtbot.waitSignal(window.interop_signals.export_stopped, timeout=60000):
        assert window.start_export("wamit", tmp_path / "a") is True
        assert window.start_export("orcaflex", tmp_path / "b.yml") is False
        assert window.status.text() == "an export is already going"
    assert (tmp_path / "a.4").exists() and not (tmp_path / "b.yml").exists()
