"""gui/main_thread_gc.py: with the collector installed, cyclic garbage made in a worker thread is not collected
there (so no Qt object is ever destroyed off the GUI thread) and is collected by the GUI thread's timer."""

from __future__ import annotations

import gc
import threading

from seasheet.gui import main_thread_gc


class Cycle:
    finalised_in: list = []

    def __init__(self):
        self.me = self

    def __del__(self):
        Cycle.finalised_in.append(threading.get_ident())


def test_worker_garbage_is_collected_on_the_gui_thread_only(qtbot):
    Cycle.finalised_in = []
    collector = main_thread_gc.MainThreadCollector(interval_ms=20)
    try:
        assert not gc.isenabled()

        def work():
            for _ in range(20_000):  # far past every threshold: automatic collection would have run here
                Cycle()
                _ = [[] for _ in range(3)]

        t = threading.Thread(target=work)
        t.start()
        t.join()
        assert Cycle.finalised_in == []  # nothing collected in the worker
        gui = threading.get_ident()
        qtbot.waitUntil(lambda: len(Cycle.finalised_in) == 20_000, timeout=10_000)  # the timer collects
        assert set(Cycle.finalised_in) == {gui}
        assert collector.collect_due() == -1  # nothing due right after
    finally:
        collector.stop()
    assert gc.isenabled()
    gc.disable()  # as the GUI tests' fixture keeps it (tests/gui/conftest.py)


def test_install_is_once_per_process(qtbot):
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance()
    try:
        first = main_thread_gc.install(app)
        assert main_thread_gc.install(app) is first and not gc.isenabled()
        # every window process gets it through gui.app.application (run_gui, the screenshot scripts)
        from seasheet.gui.app import application

        assert application() is app and main_thread_gc._INSTALLED == [first]
    finally:
        main_thread_gc.uninstall()
    assert gc.isenabled()
    gc.disable()
