"""Start the SeaSheet window: ``run_gui(argv)`` (called by ``seasheet.gui.launcher``)."""

from __future__ import annotations

import sys

from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication


def make_window(settings: QSettings | None = None, **kw):
    """The main window (the application must exist)."""
    from .main_window import MainWindow

    return MainWindow(settings=settings, **kw)


def application(argv=()) -> QApplication:
    """The QApplication (made when there is none) with cyclic garbage collected on its thread only, as every
    process with a window and its workers needs (main_thread_gc.py)."""
    from .main_thread_gc import install

    app = QApplication.instance() or QApplication([sys.argv[0]] + list(argv))
    install(app)
    return app


def run_gui(argv=None) -> int:
    """Open the window with the example hull (or the project file named in ``argv``) and run the event loop."""
    argv = list(sys.argv[1:] if argv is None else argv)
    app = application(argv)
    app.setApplicationName("SeaSheet")
    app.setOrganizationName("SeaSheet")
    win = make_window()
    projects = [a for a in argv if not a.startswith("-")]
    if projects:
        win._open_reporting(projects[0])
    win.show()
    return app.exec()
