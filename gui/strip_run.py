"""The strip run of the window: jobs for the worker, the run's signals, progress and status.

A run is split by wavelength into a few parts so curves fill in as parts finish; the previous results
stay on screen until the first part arrives, and a failed or cancelled run says so beside the progress bar.
"""

from __future__ import annotations

import time

import numpy as np
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QLabel, QProgressBar, QPushButton, QSizePolicy

from . import bridge
from .widgets import BlockMeter
from .worker import RunController


class StripRun:
    """Mixin of the window: the strip run (jobs split by wavelength, run in :class:`gui.worker.RunController`),
    its signals, the progress bar and the run status."""

    def _init_run(self):
        self._run = RunController(self)
        self._meter = BlockMeter(5, self)
        self._run_t0 = 0.0
        self._new_parts: list = []
        self._run_cond = None

    def _build_status(self):
        """The status bar: the general status line, the run status, progress and Cancel."""
        sb = self.statusBar()
        self.status = QLabel("")
        self.progress = QProgressBar()
        self.progress.setRange(0, 1000)
        self.progress.setMinimumWidth(420)
        self.progress.setFormat("strip: idle")
        self.progress.setValue(0)  # a bar never set (value −1) shows no text at all
        self.progress.setTextVisible(True)
        self.cancel_button = QPushButton("Cancel")
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.cancel_strip)
        self.run_status = QLabel("strip: not run")
        # long status texts give way instead of widening the window (the whole text is in the tooltip)
        self.status.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Preferred)
        self.status.setMinimumWidth(120)
        self.progress.setMinimumWidth(240)
        sb.addWidget(self.status, 1)
        sb.addPermanentWidget(self.run_status)
        sb.addPermanentWidget(self.progress)
        sb.addPermanentWidget(self.cancel_button)

    def _connect_run(self):
        r = self._run
        r.begun.connect(self._on_run_begun)
        r.progress.connect(self._on_run_progress)
        r.partial.connect(self._on_run_partial)
        r.finished.connect(self._on_run_finished)
        r.cancelled.connect(self._on_run_cancelled)
        r.failed.connect(self._on_run_failed)
        r.stopped.connect(self._on_run_stopped)

    def say_run(self, text: str):
        """The strip run's status (beside the progress bar)."""
        self.run_status.setText(text if len(text) < 60 else text[:57] + "…")  # whole in the tooltip
        self.run_status.setToolTip(text)

    def strip_jobs(self, hull, cond, opts, n_parts: int):
        wl = np.asarray(cond.wavelength_ratios, float)
        chunks = [c for c in np.array_split(wl, n_parts) if len(c)]
        C = bridge.Conditions()
        return [lambda ch=ch: self._strip_part(hull, C(froude=cond.froude, headings_deg=cond.headings_deg,
                                                        wavelength_ratios=tuple(ch)), opts)
                for ch in chunks]

    @staticmethod
    def _strip_part(hull, cond, opts):
        """One part of a run (runs in the worker thread): the engine's generator, then the steady
        forces and other lazily computed quantities, so the GUI thread never computes them."""
        result = yield from bridge.iter_strip(hull, cond, opts)
        yield bridge.Progress(1, 1, "steady forces")
        bridge.prepare_strip(result)  # a failure here fails the job, and the run says why
        return result

    def run_strip(self) -> bool:
        """Start a strip run for every condition of the table; False (with the reason shown) if it cannot."""
        if self._run.running():
            self.say_run("a strip run is already going")
            return False
        record, _problems = self.inputs()
        if record is None:
            self.say_run("strip: fix the red cells first")
            return False
        if self.hull is None:
            self.say_run("strip: no hull geometry (the hull module is not available yet)")
            return False
        if not bridge.strip_available():
            self.say_run("strip: not available in this installation")
            return False
        cond, opts = record.conditions, record.options
        try:
            hull = record.hull_for(self.hull)
        except bridge.InputError as exc:  # mass properties the hull refuses (LCG beyond L/2, …)
            problems = {pr.field: f"{pr.value!r}: allowed {pr.allowed}" for pr in exc.problems}
            for m in (self.m_mass, self.m_opt, self.m_cond):
                m.set_problems(problems)
            self.problem_label.setText("✗ " + "\n✗ ".join(f"{k}: {v}" for k, v in problems.items()))
            self.say_run("strip: the hull refuses these inputs (red cells)")
            return False
        n_wl = len(cond.wavelength_ratios)
        # parts let curves fill in; each costs a redraw on this thread and a setup in the engine, so at most 3
        n_parts = self.parts if self.parts is not None else max(1, min(3, n_wl // 8))
        self._new_parts = []  # the previous results stay on screen until the first part arrives
        self._run_cond = cond
        self._run_hull = hull
        self._run_t0 = time.perf_counter()
        self._meter.start()
        # the worker waits while this thread draws each part (gui.worker: wait_for_draw)
        self._run.start(self.strip_jobs(hull, cond, opts, max(1, n_parts)), wait_for_draw=True)
        self.actions["run"].setEnabled(False)
        self.actions["cancel"].setEnabled(True)
        self.cancel_button.setEnabled(True)
        self.say_run("strip run started")
        return True

    def cancel_strip(self):
        if self._run.running():
            self._run.cancel()
            self.say_run("cancelling the strip run at its next step…")

    def _on_run_begun(self, n):
        self.progress.setValue(0)
        self.progress.setFormat(f"strip: starting ({n} part{'s' if n > 1 else ''})")
        self.redraw()  # the plots' notes say "running"

    def _on_run_progress(self, frac, text):
        self.progress.setValue(int(1000 * frac))
        self.progress.setFormat(f"strip: {text}  %p%  {time.perf_counter() - self._run_t0:.1f} s")

    def _on_run_partial(self, k, result):
        self._new_parts.append(result)
        self.strip_parts = list(self._new_parts)
        self.strip = bridge.combine_strip(self.strip_parts)
        self.strip_conditions = self._run_cond
        self.redraw()
        self.strip_updated.emit()
        # the run goes on once the event loop has painted this part (a 0 ms timer fires after the paint
        # events the redraw posted)
        QTimer.singleShot(0, self._run.drawn)

    def _on_run_finished(self, results):
        drawn = len(results) == len(self._new_parts)  # every part already arrived (and was drawn)
        self.strip_parts = list(results)
        if not drawn:
            self.strip = bridge.combine_strip(self.strip_parts)
        self.last_run_seconds = time.perf_counter() - self._run_t0
        fails = list(getattr(self.strip, "failures", []) or [])
        self.say_run(f"strip run finished in {self.last_run_seconds:.1f} s"
                 + (f"; {len(fails)} condition(s) failed (NaN): {fails[0][1]}" if fails else ""))
        if not drawn:
            self.redraw()
        self.strip_updated.emit()

    def _on_run_cancelled(self):
        self.say_run("strip run cancelled" + ("; the parts finished are shown" if self._new_parts else
                                              "; the previous results stay on screen"))

    def _on_run_failed(self, message):
        self.say_run(f"strip run failed: {message}" + ("" if self._new_parts else "; the previous results stay on screen"))

    def _on_run_stopped(self):
        self.last_run_block_ms = self._meter.stop()
        self.actions["run"].setEnabled(True)
        self.actions["cancel"].setEnabled(False)
        self.cancel_button.setEnabled(False)
        self.progress.setFormat("strip: idle")  # the GUI-block figure is the benchmarks', not the user's
        if not self._new_parts:
            self.redraw()  # no part arrived: the plots' notes go back from "running"

    def run_controller(self) -> RunController:
        return self._run
