"""GUI test fixtures: a window with settings in a temporary folder and every dialog bypassed."""

import gc

import pytest

pytest.importorskip("PySide6")
pytest.importorskip("pytestqt")

from PySide6.QtCore import QSettings  # noqa: E402

SMALL = {"froude": "0.15", "headings_deg": "135", "wavelength_ratios": "0.5, 1.0, 1.5"}
"""A small strip case: 3 wavelengths (so runs take about a second)."""


@pytest.fixture(autouse=True)
def collect_on_the_gui_thread():
    """As the application does (gui/main_thread_gc.py): no automatic collection while a test's windows and
    workers run, so a worker thread never collects (and destroys) Qt objects; everything left is collected
    here, on the GUI thread, after the windows are shut down and closed (this fixture's teardown runs last)."""
    gc.collect()
    gc.disable()
    try:
        yield
    finally:
        gc.collect()
        gc.enable()


@pytest.fixture
def spy_threads(monkeypatch):
    """``spy(obj, name, calls)``: replace ``obj.name`` by a wrapper that appends the calling thread to ``calls``."""
    import threading

    def spy(obj, name, calls):
        real = getattr(obj, name)

        def wrapper(*a, **kw):
            calls.append(threading.current_thread())
            return real(*a, **kw)

        monkeypatch.setattr(obj, name, wrapper)

    return spy


@pytest.fixture
def settings(tmp_path):
    s = QSettings(str(tmp_path / "seasheet-test.ini"), QSettings.IniFormat)
    yield s
    s.sync()


class Answers:
    """Injected confirm callback: records the questions, answers from a queue (default 'discard')."""

    def __init__(self):
        self.asked, self.queue = [], []

    def __call__(self, question):
        self.asked.append(question)
        return self.queue.pop(0) if self.queue else "discard"


@pytest.fixture
def answers():
    return Answers()


@pytest.fixture
def make_window(qtbot, settings, answers):
    from seasheet.gui.main_window import MainWindow

    made = []

    def make(**kw):
        kw.setdefault("settings", settings)
        kw.setdefault("confirm", answers)
        kw.setdefault("ask_path", lambda *a: None)
        w = MainWindow(**kw)
        qtbot.addWidget(w)
        made.append(w)
        return w

    yield make
    for w in made:
        w.dirty = False
        w.shutdown_workers(60000)


@pytest.fixture
def window(make_window):
    return make_window()


@pytest.fixture
def cell():
    """``cell(model, name, text)``: type into a value cell."""
    return set_cell


@pytest.fixture
def small():
    """``small(window)``: set up the small strip case."""
    return small_case


def set_cell(model, name, text):
    """Type ``text`` into the value cell of field ``name`` as the delegate would."""
    row = model.names().index(name)
    return model.setData(model.index(row, 2), text)


def small_case(w, n_panels=10, n_sections=20):
    for k, v in SMALL.items():
        set_cell(w.m_cond, k, v)
    set_cell(w.m_opt, "n_panels", str(n_panels))
    set_cell(w.m_opt, "n_sections", str(n_sections))
