"""Python's cyclic garbage collected on the GUI thread only, on a timer (the window's worker threads never collect).

The collector runs in whichever thread allocates when a generation's threshold is reached. When that is a
worker thread (a strip, 3D, seaway or study run) and the garbage holds Qt objects (a closed dialog, a
replaced widget in a reference cycle), their C++ destructors run in that thread: a QObject's destructor
takes Qt's signal-slot locks and then asks for the GIL (a Python override), while the GUI thread, holding
the GIL, waits for the same locks. Both wait for ever. This was seen in a test run: the "seasheet-strip"
worker deleting widgets of an earlier window from inside a collection, the GUI thread in ~QObject
(tests/gui/conftest.py keeps the test windows to the same rule).

So the window's process turns automatic collection off and collects on the GUI thread every second, by
generation, when the allocation counts pass the thresholds the collector had (the same schedule as
automatic collection, at most a second late): ``install(app)``; ``uninstall()`` turns automatic collection
back on. A full collection here is about 10-100 ms (benchmarks/gui.md): it runs only when the counts ask.
"""

from __future__ import annotations

import gc

from PySide6.QtCore import QObject, QTimer

INTERVAL_MS = 1000


class MainThreadCollector(QObject):
    """Automatic collection off; a timer on the GUI thread collects the generations whose counts are due."""

    def __init__(self, parent=None, interval_ms: int = INTERVAL_MS):
        super().__init__(parent)
        self.thresholds = gc.get_threshold()
        gc.disable()
        self.timer = QTimer(self)
        self.timer.timeout.connect(self.collect_due)
        self.timer.start(interval_ms)

    def collect_due(self) -> int:
        """Collect the oldest generation whose count passed its threshold (and the younger ones with it, as
        gc.collect(n) does); returns the generation collected, or -1."""
        counts = gc.get_count()
        due = -1
        for gen in range(3):
            if counts[gen] > self.thresholds[gen]:
                due = gen
            else:
                break
        if due >= 0:
            gc.collect(due)
        return due

    def stop(self) -> None:
        self.timer.stop()
        gc.enable()


_INSTALLED: list[MainThreadCollector] = []


def install(app) -> MainThreadCollector:
    """The process's collector on the application's (GUI) thread; once per process."""
    if not _INSTALLED:
        _INSTALLED.append(MainThreadCollector(app))
    return _INSTALLED[0]


def uninstall() -> None:
    """Automatic collection on again (the collector's timer stopped)."""
    while _INSTALLED:
        _INSTALLED.pop().stop()
