"""GUI responsiveness: formula redraw after an edit, and the longest GUI-thread block during strip runs.

    QT_QPA_PLATFORM=offscreen python3 benchmarks/bench_gui_latency.py [--reps 15] [--runs 3]

1. Edit → redrawn formula curves: the particular B is typed alternately 0.30/0.31 in the table (the
   model's setData, as the cell editor does); measured: until the visible tab's formula curves and the
   comparison table hold the new data (``last_formula_ms``), and until the event loop has painted what
   the edit changed (three ``processEvents`` rounds, so paints asked for by paints are counted).
   Target 50 ms. The first version of this script forced ``QWidget.repaint()`` of the whole window
   instead, which also painted the edit's pending changes; that repaint is now timed separately,
   after the event loop has painted (so it only shows the cost of an unchanged window).
2. Strip runs in the worker: the modified Wigley (60 sections, 30 panels), Fn 0.15, β 135°, 28 λ/L
   from 0.3 to 3.0, split into 3 parts (the window's default for 28 wavelengths) (curves fill in) and in 1 part; a 5 ms QTimer on the GUI thread
   measures the longest gap between its ticks (the event loop's longest block). Target 100 ms.
   The first run of a process also loads numba's cached kernels; it is reported separately.
3. The S-175 import (issue 12 item 8): File → Import offsets with resources/s175_offsets.csv (its header
   says x is positive aft), each time from the modified Wigley example; a 5 ms QTimer on the GUI thread
   (``gui.widgets.BlockMeter``) runs from the click until 0.5 s after the hull is on screen, so the
   paints and timers the import leaves behind are counted. Then strip runs of the S-175 at the window's
   default conditions (2 speeds × 2 headings × 28 λ/L), with the window's own meter. Target 100 ms.
   Both meters also report the GUI thread's own CPU time (``time.thread_time``) in the longest gap: on a
   machine shared by many processes the gap is mostly the wait for a core.
   ``--cases import`` runs this case only.
Results are printed as a markdown table (medians and maxima) for benchmarks/gui.md.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import tempfile
import time

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=15)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--imports", type=int, default=5, help="S-175 imports (case 3)")
    ap.add_argument("--cases", default="edit,strip,import", help="comma-separated: edit, strip, import")
    args = ap.parse_args(argv)
    cases = set(args.cases.split(","))

    from PySide6.QtCore import QEventLoop, QSettings, QTimer
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication([])
    from seasheet.gui.main_window import MainWindow

    tmp = tempfile.mkdtemp()
    t0 = time.perf_counter()
    w = MainWindow(settings=QSettings(os.path.join(tmp, "b.ini"), QSettings.IniFormat), confirm=lambda q: "discard")
    w.resize(1500, 920)
    w.show()
    app.processEvents()
    t_open = time.perf_counter() - t0

    def cell(model, name, text):
        model.setData(model.index(model.names().index(name), 2), text)

    def wait(signal, timeout_ms=600000):
        loop = QEventLoop()
        signal.connect(loop.quit)
        QTimer.singleShot(timeout_ms, loop.quit)
        loop.exec()
        signal.disconnect(loop.quit)

    # 1. formula latency
    lat, painted, full = [], [], []
    for k in range(args.reps if "edit" in cases else 0):
        t = time.perf_counter()
        cell(w.m_part, "B", "0.31" if k % 2 == 0 else "0.3")
        wait(w.formulas_updated, 10000)
        lat.append(w.last_formula_ms)
        for _ in range(3):  # the event loop paints what the edit invalidated (and what those paints ask for)
            app.processEvents()
        painted.append(1000 * (time.perf_counter() - t))
        t = time.perf_counter()
        w.repaint()  # every widget of the window, whether changed or not (an upper bound)
        full.append(1000 * (time.perf_counter() - t))
    # 2. strip runs
    cell(w.m_cond, "froude", "0.15")
    cell(w.m_cond, "headings_deg", "135")
    cell(w.m_cond, "wavelength_ratios", "0.3:3:28")
    app.processEvents()
    runs = []
    draws = []  # GUI-thread time spent drawing during the runs: the window's own share of any block
    real_redraw = w.redraw

    def timed_redraw(*a, **k):
        t = time.perf_counter()
        real_redraw(*a, **k)
        draws.append(1000 * (time.perf_counter() - t))

    w.redraw = timed_redraw
    for parts in (3, 1):
        for r in range(args.runs if "strip" in cases else 0):
            w.parts = parts
            w.run_strip()
            wait(w.run_controller().stopped)
            runs.append((parts, r, w.last_run_block_ms, w.last_run_seconds, w._meter.ticks))
    w.redraw = real_redraw
    imports = bench_import(app, w, wait, args.imports, args.runs) if "import" in cases else None
    w.dirty = False
    w.close()

    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
          f"{platform.system()} {platform.release()}; load average {os.getloadavg()[0]:.2f}")
    print(f"window open (example, formulas drawn): {1000 * t_open:.0f} ms\n")
    print("| measure | median | max | n | target |")
    print("|---|---|---|---|---|")
    row = "| {} | {:.1f} | {:.1f} | {} | {} |"
    if lat:
        print(row.format("edit → formula curves updated (setData, ms)", statistics.median(lat), max(lat), len(lat), 50))
        print(row.format("edit → window repainted through the event loop (ms)", statistics.median(painted), max(painted),
                         len(painted), 50))
        print(row.format("forced QWidget.repaint() of the whole window right after (nothing changed, caches warm; ms)",
                         statistics.median(full), max(full), len(full), "-"))
    if imports:
        blocks, secs, run_blocks, cpus, run_cpus = imports
        print(row.format("S-175 import: longest GUI block, click to 0.5 s after it is shown, first (ms)", blocks[0],
                         blocks[0], 1, 100))
        if len(blocks) > 1:
            print(row.format("S-175 import: longest GUI block, later imports (ms)", statistics.median(blocks[1:]),
                             max(blocks[1:]), len(blocks) - 1, 100))
        print(row.format("S-175 import: the GUI thread's CPU time in that longest block (ms)", statistics.median(cpus),
                         max(cpus), len(cpus), "-"))
        print(row.format("S-175 import: click to hull on screen (ms)", statistics.median(secs), max(secs), len(secs), "-"))
        if run_blocks:
            print(row.format("S-175 strip run after the import: longest GUI block, 3 parts (ms)",
                             statistics.median(run_blocks), max(run_blocks), len(run_blocks), 100))
            print(row.format("S-175 strip run: the GUI thread's CPU time in that longest block (ms)",
                             statistics.median(run_cpus), max(run_cpus), len(run_cpus), "-"))
    if not runs:
        return 0
    for parts in (3, 1):
        sel = [x for x in runs if x[0] == parts]
        later = [x for x in sel if x is not runs[0]]
        blocks = [x[2] for x in later] or [x[2] for x in sel]
        secs = [x[3] for x in sel]
        print(f"| longest GUI block, {parts} part(s), warm (ms) | {statistics.median(blocks):.0f} | {max(blocks):.0f} | "
              f"{len(blocks)} | 100 |")
        print(f"| strip run wall time, {parts} part(s) (s) | {statistics.median(secs):.2f} | {max(secs):.2f} | {len(secs)} | - |")
    print(f"| longest GUI block, first run of the process (ms) | {runs[0][2]:.0f} | | 1 | 100 |")
    print(f"| one redraw of the visible tab during a run (ms) | {statistics.median(draws):.1f} | {max(draws):.1f} | {len(draws)} | - |")
    return 0


def bench_import(app, w, wait, n_imports, n_runs):
    """Case 3: ``([longest block per import, ms], [click → hull shown, ms], [longest block per S-175 strip run, ms])``."""
    import importlib.resources

    from PySide6.QtCore import QEventLoop, QTimer

    from seasheet.gui.widgets import BlockMeter

    def settle(ms):
        loop = QEventLoop()
        QTimer.singleShot(ms, loop.quit)
        loop.exec()

    class CpuMeter(BlockMeter):
        """BlockMeter that also keeps the GUI thread's own CPU time in its longest gap (time.thread_time):
        on a loaded machine the wall-clock gap is mostly waiting for a core, the CPU time is the GUI's work."""

        def start(self):
            self.max_gap_cpu_ms, self._cpu = 0.0, time.thread_time()
            super().start()

        def _tick(self):
            now, cpu = time.perf_counter(), time.thread_time()
            if self._last is not None and 1000.0 * (now - self._last) > self.max_gap_ms:
                self.max_gap_cpu_ms = 1000.0 * (cpu - self._cpu)
            self._cpu = cpu
            super()._tick()

    path = str(importlib.resources.files("seasheet.resources") / "s175_offsets.csv")
    w.ask_path = lambda *a: path
    meter = CpuMeter(5)
    blocks, secs, cpus = [], [], []
    for _ in range(n_imports):
        w.load_example("modified-wigley")
        settle(300)
        meter.start()
        t0 = time.perf_counter()
        QTimer.singleShot(0, w.import_offsets_dialog)  # as the menu item does
        while w.hull_source.get("path") != path and time.perf_counter() - t0 < 60:
            settle(1)
        secs.append(1000 * (time.perf_counter() - t0))
        settle(500)
        blocks.append(meter.stop())
        cpus.append(meter.max_gap_cpu_ms)
    run_blocks, run_cpus = [], []
    w._meter = CpuMeter(5, w)  # the window's own meter, which also keeps the GUI thread's CPU time
    for _ in range(n_runs):
        w.parts = 3
        w.run_strip()
        wait(w.run_controller().stopped)
        run_blocks.append(w.last_run_block_ms)
        run_cpus.append(w._meter.max_gap_cpu_ms)
    return blocks, secs, run_blocks, cpus, run_cpus


if __name__ == "__main__":
    sys.exit(main())
