"""GUI responsiveness during a 3D run (issue 17): the longest GUI-thread block from the click to the third curve.

    QT_QPA_PLATFORM=offscreen python3 benchmarks/bench_gui_3d.py [--runs 3] [--mesh 40 12 4] [--wavelengths 6]

The window opens the modified-Wigley example at Fn 0, β 180°, with N wavelengths from λ/L 0.4 to 2; a strip
run first (so the 3D result has a strip result beside it), then the 3D run of the window's Run menu with the
given mesh (default: the engine's default mesh), its cache in a fresh temporary folder each run, so every run
solves. A 5 ms QTimer on the GUI thread (``gui.widgets.BlockMeter``) measures the longest gap between its
ticks from the click until 0.5 s after the run has stopped (so the drawing of the third curve and the
three-way table is counted). Target 100 ms. Beside it the GUI thread's own CPU time (``time.thread_time``)
within that longest gap: the rest of the gap is the wait for a core (or for the GIL) on a machine shared by
many processes; read both with the load average printed beside them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--mesh", type=int, nargs=3, metavar=("N_LENGTH", "N_GIRTH", "N_LID"))
    ap.add_argument("--wavelengths", type=int, default=6)
    args = ap.parse_args(argv)

    import numpy as np
    from PySide6.QtCore import QEventLoop, QSettings, QTimer
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication([])
    from seasheet.gui import bridge
    from seasheet.gui.main_window import MainWindow
    from seasheet.gui.widgets import BlockMeter

    class CpuBlockMeter(BlockMeter):
        """BlockMeter that also keeps the GUI thread's CPU time within its longest gap."""

        def start(self):
            self.cpu_ms, self._cpu = 0.0, time.thread_time()
            super().start()

        def _tick(self):
            gap0, cpu = self.max_gap_ms, time.thread_time()
            super()._tick()
            if self.max_gap_ms > gap0:
                self.cpu_ms = 1000.0 * (cpu - self._cpu)
            self._cpu = cpu

    if not bridge.panel3d_available():
        raise SystemExit("Capytaine is not installed: pip install 'seasheet[3d]'")
    tmp = tempfile.mkdtemp()
    w = MainWindow(settings=QSettings(os.path.join(tmp, "b.ini"), QSettings.IniFormat), confirm=lambda q: "discard")
    w.resize(1500, 920)
    w.show()
    app.processEvents()

    def cell(model, name, text):
        model.setData(model.index(model.names().index(name), 2), text)

    def wait(signal, timeout_ms=1800000):
        loop = QEventLoop()
        signal.connect(loop.quit)
        QTimer.singleShot(timeout_ms, loop.quit)
        return loop

    def settle(ms):
        loop = QEventLoop()
        QTimer.singleShot(ms, loop.quit)
        loop.exec()

    wl = ", ".join(f"{x:.3g}" for x in np.linspace(0.4, 2.0, args.wavelengths))
    cell(w.m_cond, "froude", "0")
    cell(w.m_cond, "headings_deg", "180")
    cell(w.m_cond, "wavelength_ratios", wl)
    loop = wait(w.run_controller().stopped)
    assert w.run_strip()
    loop.exec()
    if args.mesh:
        w.panel3d_spec = bridge.mesh_spec(n_length=args.mesh[0], n_girth=args.mesh[1], n_lid=args.mesh[2])
    blocks, cpus, secs = [], [], []
    for _ in range(args.runs):
        w.panel3d_cache_dir = tempfile.mkdtemp()
        meter = CpuBlockMeter(5)
        meter.start()
        t0 = time.perf_counter()
        loop = wait(w.panel3d_controller().stopped)
        assert w.run_3d()
        loop.exec()
        secs.append(time.perf_counter() - t0)
        settle(500)
        blocks.append(meter.stop())
        cpus.append(meter.cpu_ms)
        assert w.panel3d is not None, "the 3D run did not finish"
    with open("/proc/loadavg") as f:
        load = f.read().split()[:3]
    print(f"load average {' '.join(load)}; mesh {args.mesh or 'default'}; {args.wavelengths} wavelengths; {args.runs} runs")
    print("| quantity | median | max | n | target |")
    print("|---|---|---|---|---|")
    print(f"| longest GUI block during a 3D run (ms) | {statistics.median(blocks):.0f} | {max(blocks):.0f} | "
          f"{len(blocks)} | 100 |")
    print(f"| GUI thread's CPU time in that block (ms) | {statistics.median(cpus):.0f} | {max(cpus):.0f} | "
          f"{len(cpus)} | |")
    print(f"| 3D run, click to curves (s) | {statistics.median(secs):.1f} | {max(secs):.1f} | {len(secs)} | |")
    w.shutdown_workers()
    w.close()


if __name__ == "__main__":
    main()
