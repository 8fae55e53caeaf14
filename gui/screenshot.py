"""Grab the real window with the example's results.

``xvfb-run -s "-screen 0 1600x1000x24" python3 -m seasheet.gui.screenshot docs/screenshot.png``.

Opens the main window as ``seasheet`` does (modified Wigley at first start, settings in a temporary
folder so the user's are untouched), runs strip theory for the default conditions in the worker, waits
for it, selects ``--tab`` and saves ``QWidget.grab()`` of the window to the path given.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--tab", default="Coefficients")
    ap.add_argument("--size", default="1600x1000")
    args = ap.parse_args(argv)

    from PySide6.QtCore import QEventLoop, QSettings, QTimer
    from PySide6.QtWidgets import QApplication

    from .main_window import MainWindow

    app = QApplication.instance() or QApplication([sys.argv[0]])
    s = QSettings(os.path.join(tempfile.mkdtemp(), "shot.ini"), QSettings.IniFormat)
    w = MainWindow(settings=s, confirm=lambda q: "discard")
    W, H = (int(v) for v in args.size.split("x"))
    w.resize(W, H)
    w.show()
    app.processEvents()
    loop = QEventLoop()
    w.run_controller().stopped.connect(loop.quit)
    QTimer.singleShot(600000, loop.quit)
    if w.run_strip():
        loop.exec()
    names = [w.plot_tabs.tabText(i) for i in range(w.plot_tabs.count())]
    if args.tab in names:
        w.plot_tabs.setCurrentIndex(names.index(args.tab))
    QTimer.singleShot(300, app.quit)
    app.exec()
    ok = w.grab().save(args.out)
    print(f"{'saved' if ok else 'FAILED to save'} {args.out}: {w.run_status.toolTip()}")
    w.dirty = False
    w.close()
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
