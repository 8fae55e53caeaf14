"""The strip run off the GUI thread: a QObject worker in a QThread wrapping engine generators.

STYLE.md habit 7: the long work is the engine's generator (``engine.iter_strip``); this worker only
re-emits its yields as signals and honours Cancel by a flag checked between yields. It touches no
widget. A thread is never terminated: closing the window asks it to stop and waits.

A run is a list of *jobs* (zero-argument callables returning a generator that yields progress and
returns a result); the window splits the wavelengths into a few jobs so results appear as they come.
Signals, in order: ``begun(n_jobs)``, then per job ``progress(fraction, text)``… ``partial(k, result)``,
then exactly one of ``finished(results)``, ``cancelled()``, ``failed(message)``; ``done`` last.

A run started with ``wait_for_draw=True`` pauses after each ``partial`` but the last until the GUI
thread calls :meth:`RunController.drawn` (at most ``DRAW_WAIT_S``): the GUI thread draws a part while the
worker holds neither the GIL nor the cores, instead of drawing against the next part's solver (issue 12
item 8: a 6-plot redraw of an S-175 part blocked the event loop for 130-450 ms that way).
"""

from __future__ import annotations

import threading
import time

from PySide6.QtCore import QObject, Qt, QThread, Signal, Slot

from . import bridge

DRAW_WAIT_S = 2.0
"""The longest a ``wait_for_draw`` run waits for the GUI thread to draw a part (a busy GUI delays, never stalls, a run)."""


class StripWorker(QObject):
    begun = Signal(int)
    progress = Signal(float, str)
    partial = Signal(int, object)
    finished = Signal(object)
    cancelled = Signal()
    failed = Signal(str)
    done = Signal()

    def __init__(self, jobs, min_interval_s: float = 0.03, wait_for_draw: bool = False):
        super().__init__()
        self._jobs = list(jobs)
        self._cancel = threading.Event()
        self._min_interval = min_interval_s  # progress signals are thinned so the GUI thread stays free
        self._wait_for_draw = wait_for_draw
        self._drawn = threading.Event()

    def drawn(self):
        """Thread-safe: the GUI thread has drawn the last part; the run goes on."""
        self._drawn.set()

    def _wait_drawn(self):
        t0 = time.perf_counter()
        while not self._drawn.wait(0.02):
            if self._cancel.is_set() or time.perf_counter() - t0 > DRAW_WAIT_S:
                break
        self._drawn.clear()

    def cancel(self):
        """Thread-safe: the run stops at the generator's next yield."""
        self._cancel.set()

    @property
    def is_cancelled(self) -> bool:
        return self._cancel.is_set()

    @Slot()
    def run(self):
        n = len(self._jobs)
        results = []
        try:
            self.begun.emit(n)
            last = 0.0
            for k, job in enumerate(self._jobs):
                if self._cancel.is_set():
                    self.cancelled.emit()
                    return

                def relay(p):
                    nonlocal last
                    now = time.perf_counter()
                    if now - last >= self._min_interval:
                        last = now
                        done, total, stage = (tuple(p) + (0, 0, ""))[:3]
                        frac = (k + (done / total if total else 0.0)) / n
                        self.progress.emit(frac, f"{stage} {done}/{total}" + (f" (part {k + 1}/{n})" if n > 1 else ""))

                # the engine's one driver loop: cancel between yields raises engine.Cancelled (handled below)
                result, _ = bridge.drive(job(), relay, self._cancel.is_set)
                results.append(result)
                self.progress.emit((k + 1) / n, f"part {k + 1}/{n} done")
                self._drawn.clear()
                self.partial.emit(k, result)
                if self._wait_for_draw and k < n - 1:
                    self._wait_drawn()
            self.finished.emit(results)
        except bridge.Cancelled:
            self.cancelled.emit()
        except bridge.InputError as exc:
            self.failed.emit(str(exc))
        except Exception as exc:  # noqa: BLE001 - any engine failure goes to the status bar, not a crash
            self.failed.emit(f"{type(exc).__name__}: {exc}")
        finally:
            self.done.emit()


RELAYED = ("begun", "progress", "partial", "finished", "cancelled", "failed")
"""StripWorker signals that RunController passes on under the same names."""


class RunController(QObject):
    """Owns at most one worker thread; start, cancel, and a clean shutdown that waits."""

    begun = Signal(int)
    progress = Signal(float, str)
    partial = Signal(int, object)
    finished = Signal(object)
    cancelled = Signal()
    failed = Signal(str)
    stopped = Signal()  # the thread has ended (after finished/cancelled/failed)

    def __init__(self, parent=None):
        super().__init__(parent)
        self._thread: QThread | None = None
        self._worker: StripWorker | None = None

    def running(self) -> bool:
        return self._thread is not None

    def start(self, jobs, wait_for_draw: bool = False) -> StripWorker:
        """Run ``jobs`` in a new thread; ``wait_for_draw``: pause after each part until :meth:`drawn`."""
        if self._thread is not None:
            raise RuntimeError("a run is already going")
        thread = QThread()
        thread.setObjectName("seasheet-strip")
        worker = StripWorker(jobs, wait_for_draw=wait_for_draw)
        worker.moveToThread(thread)
        for name in RELAYED:  # the controller re-emits the worker's signals on the GUI thread
            getattr(worker, name).connect(getattr(self, name))
        # direct: quit() is thread-safe, and a queued call would never arrive while shutdown() waits
        worker.done.connect(thread.quit, Qt.DirectConnection)
        thread.started.connect(worker.run)
        thread.finished.connect(self._on_thread_finished)
        self._thread, self._worker = thread, worker
        thread.start()
        return worker

    def cancel(self):
        if self._worker is not None:
            self._worker.cancel()

    def drawn(self):
        """The GUI thread has drawn the part last sent: a ``wait_for_draw`` run goes on."""
        if self._worker is not None:
            self._worker.drawn()

    def shutdown(self, timeout_ms: int = 30000) -> bool:
        """Ask the run to stop and wait for its thread; True when no thread is left."""
        if self._thread is None:
            return True
        self._worker.cancel()
        thread = self._thread
        ok = thread.wait(timeout_ms)
        if ok:
            self._on_thread_finished()
        return ok

    @Slot()
    def _on_thread_finished(self):
        if self._thread is None:
            return
        thread, worker = self._thread, self._worker
        self._thread = self._worker = None
        thread.wait()
        worker.deleteLater()
        thread.deleteLater()
        self.stopped.emit()
