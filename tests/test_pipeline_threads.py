"""engine.pipeline.solve_sections hands a chunk's sectional forces to the helper thread while it solves the next
chunk (issue 14): the same computations wherever they run, so the same bits; a cancelled run waits for them."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import pipeline

_SECTION_COEFFICIENTS = pipeline.radiation.section_coefficients  # the real one, before any test wraps it
COND = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0, 60.0], wavelength_ratios=[0.5, 1.0, 1.6])


def _run(monkeypatch, threaded, chunk):
    monkeypatch.setattr(pipeline, "spare_core", lambda: threaded)
    where = []
    monkeypatch.setattr(pipeline.radiation, "section_coefficients",
                        lambda *a: where.append(threading.current_thread().name) or _SECTION_COEFFICIENTS(*a))
    hull = engine.example_hull("s175").with_sections(12)
    plan = pipeline.prepare(hull, COND, engine.StripOptions(n_panels=10))
    idx = np.arange(plan.omega.size)
    plan = pipeline.StripPlan(**{**vars(plan), "chunks": tuple(idx[i:i + chunk] for i in range(0, idx.size, chunk))})
    return pipeline.drive(pipeline.solve_sections(plan))[0], where


def test_chunk_forces_on_the_helper_give_the_same_bits(monkeypatch):
    one, w1 = _run(monkeypatch, False, 5)
    two, w2 = _run(monkeypatch, True, 5)
    assert all(w == threading.main_thread().name for w in w1)
    assert any(w.startswith("seasheet-helper") for w in w2) and w2[-1] == threading.main_thread().name
    for name in ("Q", "fk", "kochin", "kochin7", "kochin7_nsm", "failed"):
        assert np.array_equal(getattr(one, name), getattr(two, name), equal_nan=True), name
    for m in one.scattering:
        assert np.array_equal(one.scattering[m], two.scattering[m], equal_nan=True), m


def test_a_cancelled_run_leaves_no_chunk_writing(monkeypatch):
    monkeypatch.setattr(pipeline, "spare_core", lambda: True)
    started, release = threading.Event(), threading.Event()
    def slow(*a):
        started.set()
        release.wait(5.0)
        return _SECTION_COEFFICIENTS(*a)

    monkeypatch.setattr(pipeline.radiation, "section_coefficients", slow)
    hull = engine.example_hull("s175").with_sections(12)
    plan = pipeline.prepare(hull, COND, engine.StripOptions(n_panels=10))
    idx = np.arange(plan.omega.size)
    plan = pipeline.StripPlan(**{**vars(plan), "chunks": tuple(idx[i:i + 6] for i in range(0, idx.size, 6))})
    gen = pipeline.solve_sections(plan)
    next(gen)  # Progress 0
    next(gen)  # the first chunk solved, its forces handed over
    assert started.wait(5.0)
    threading.Timer(0.2, release.set).start()
    gen.close()  # waits for the helper's chunk before it returns
    assert release.is_set()


@pytest.fixture(autouse=True)
def _drain_helper():
    yield
    from seasheet.engine import native

    native.helper_thread().submit(lambda: None).result()
