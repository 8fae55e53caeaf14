"""Grab the real window with the example's results.

``xvfb-run -s "-screen 0 1600x1000x24" python3 -m seasheet.gui.screenshot docs/screenshot.png``.

Opens the main window as ``seasheet`` does (modified Wigley at first start, settings in a temporary
folder so the user's are untouched), optionally imports ``--offsets`` and types ``--cell`` values,
runs strip theory for the default conditions in the worker, waits for it, selects ``--tab``,
``--input-tab``, ``--speed`` and ``--heading`` and saves ``QWidget.grab()`` of the window to the path
given. The screenshots in docs/ and the commands that made them: docs/screenshots.md.
"""

from __future__ import annotations

import argparse
import os
import tempfile


def open_window(size: str):
    """The application and the main window as ``seasheet`` opens them, at ``size`` ("WxH"), with its settings in a
    temporary folder (the user's untouched) and every question answered "discard"; shown, events processed."""
    from PySide6.QtCore import QSettings

    from .app import application
    from .main_window import MainWindow

    app = application()
    s = QSettings(os.path.join(tempfile.mkdtemp(), "shot.ini"), QSettings.IniFormat)
    w = MainWindow(settings=s, confirm=lambda q: "discard")
    W, H = (int(v) for v in size.split("x"))
    w.resize(W, H)
    w.show()
    app.processEvents()
    return app, w


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--tab", default="Coefficients")
    ap.add_argument("--size", default="1600x1000")
    ap.add_argument("--offsets", help="an offsets file to import first (as File → Import offsets reads it)")
    ap.add_argument("--cell", action="append", default=[], metavar="TABLE:NAME=VALUE",
                    help="type VALUE into the input table's cell, e.g. mass:KG=9.55 (repeatable)")
    ap.add_argument("--input-tab", help="the input tab to show, e.g. Mass")
    ap.add_argument("--speed", type=float, help="the Froude number to show")
    ap.add_argument("--heading", type=float, help="the heading to show, degrees")
    ap.add_argument("--no-run", action="store_true", help="no strip run")
    ap.add_argument("--example", help="open this example hull first (e.g. wigley-I)")
    ap.add_argument("--run-3d", action="store_true", help="also run the 3D panel method (Fn 0) and wait for it")
    ap.add_argument("--mesh-3d", type=int, nargs=3, metavar=("N_LENGTH", "N_GIRTH", "N_LID"),
                    help="the 3D mesh (default: the engine's)")
    ap.add_argument("--keels", metavar="L,B[,X]", help="type a pair of bilge keels on the Roll damping tab, m")
    args = ap.parse_args(argv)

    from PySide6.QtCore import QEventLoop, QTimer

    app, w = open_window(args.size)
    if args.example:
        w.load_example(args.example)
    if args.offsets:
        w.import_offsets(args.offsets)
    tables = {"particulars": w.m_part, "mass": w.m_mass, "conditions": w.m_cond, "options": w.m_opt}
    for c in args.cell:
        table, _, rest = c.partition(":")
        name, _, value = rest.partition("=")
        m = tables[table.lower()]
        m.setData(m.index(m.names().index(name), 2), value)  # as the cell editor does
    if args.keels:
        for e, v in zip(w.roll_panel.edits.values(), args.keels.split(",")):
            e.setText(v)
        w.roll_panel.apply_keels()
    app.processEvents()
    loop = QEventLoop()
    w.run_controller().stopped.connect(loop.quit)
    QTimer.singleShot(600000, loop.quit)
    if not args.no_run and w.run_strip():
        loop.exec()
    if args.run_3d:
        if args.mesh_3d:
            from . import bridge

            n_length, n_girth, n_lid = args.mesh_3d
            w.panel3d_spec = bridge.mesh_spec(n_length=n_length, n_girth=n_girth, n_lid=n_lid)
        loop3 = QEventLoop()
        w.panel3d_controller().stopped.connect(loop3.quit)
        if w.run_3d():
            loop3.exec()
    names = [w.plot_tabs.tabText(i) for i in range(w.plot_tabs.count())]
    if args.tab in names:
        w.plot_tabs.setCurrentIndex(names.index(args.tab))
    if args.input_tab:
        w.input_tabs.setCurrentIndex([w.input_tabs.tabText(i) for i in range(w.input_tabs.count())].index(args.input_tab))
    for combo, v in ((w.speed, args.speed), (w.heading, args.heading)):
        if v is not None:
            combo.setCurrentIndex(next(i for i in range(combo.count()) if abs(combo.itemData(i) - v) < 1e-9))
    if names[w.plot_tabs.currentIndex()] == "Validation" and w.validation_tab.hull_name():
        loop4 = QEventLoop()  # the gallery is computed in its own worker when the tab is shown
        w.validation_tab._run.stopped.connect(loop4.quit)
        QTimer.singleShot(600000, loop4.quit)
        if w.validation_tab._run.running():
            loop4.exec()
    QTimer.singleShot(300, app.quit)
    app.exec()
    ok = w.grab().save(args.out)
    print(f"{'saved' if ok else 'FAILED to save'} {args.out}: {w.run_status.toolTip()}")
    w.dirty = False
    w.close()
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
