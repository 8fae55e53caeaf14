"""Exit cost (issue 14): after a strip run and its far field, numba's long-lived objects are frozen out of
the cyclic collector (engine/gc_freeze.py; the collector is on again after the first loads) and, unless the threaded assembly ran, numba's thread pool was
never started (influence.use_parallel asks numba's configured thread count instead of launching the pool).
Checked in a fresh interpreter; the exit time itself lives in benchmarks/profile.md."""

from __future__ import annotations

import subprocess
import sys

_RUN = """
import gc, os
os.environ["NUMBA_NUM_THREADS"] = "1"
from seasheet import engine
from seasheet.engine.bem2d import influence
h = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=12, KG=4.0, kxx=3.5, kyy=25.0, kzz=25.0)
assert gc.get_freeze_count() == 0
r = engine.solve_strip(h, engine.Conditions(froude=0.1, headings_deg=180.0, wavelength_ratios=[1.0]),
                       engine.StripOptions(n_panels=8))
after_strip = gc.get_freeze_count()
r.added_resistance()
after_far = gc.get_freeze_count()
from numba.np.ufunc import parallel
print(influence.use_parallel(), parallel._is_initialized, after_strip > 0, after_far > after_strip, gc.isenabled())
"""


def test_a_run_freezes_numbas_objects_and_starts_no_thread_pool_it_does_not_use():
    out = subprocess.run([sys.executable, "-c", _RUN], capture_output=True, text=True, check=True, timeout=600)
    assert out.stdout.strip().splitlines()[-1] == "False False True True True"
