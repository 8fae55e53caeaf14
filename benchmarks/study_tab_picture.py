"""The Study tab as a new user sees it after a small run (docs/study_tab.png, docs/study.md "The Study tab").

    env -u QT_QPA_PLATFORM xvfb-run -a -s "-screen 0 1280x720x24" python3 benchmarks/study_tab_picture.py docs/study_tab.png

The window at 1280 × 720 on Qt's xcb platform, settings in a temporary folder, the Study tab's defaults
but ``--variants`` variants (default 12), run on the tab's default executor, then a point selected.
"""

from __future__ import annotations

import argparse


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--variants", type=int, default=12)
    ap.add_argument("--size", default="1280x720")
    args = ap.parse_args(argv)

    from PySide6.QtCore import QEventLoop, QTimer

    from seasheet.gui.screenshot import open_window

    app, w = open_window(args.size)
    tab = w.study_tab
    names = [w.plot_tabs.tabText(i) for i in range(w.plot_tabs.count())]
    w.plot_tabs.setCurrentIndex(names.index("Study"))
    tab.n_variants.setValue(args.variants)
    loop = QEventLoop()
    tab.finished.connect(lambda _r: loop.quit())
    tab.controller.failed.connect(lambda _m: loop.quit())
    QTimer.singleShot(900000, loop.quit)
    if tab.run():
        loop.exec()
    if tab.result is not None and len(tab.result):
        tab.select(0)
    QTimer.singleShot(300, app.quit)
    app.exec()
    ok = w.grab().save(args.out)
    print(f"{'saved' if ok else 'FAILED to save'} {args.out}: {tab.status.text()}")
    w.dirty = False
    w.shutdown_workers(30000)
    w.close()
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
