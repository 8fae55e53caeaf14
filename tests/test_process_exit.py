"""The exit handler of engine/gc_exit.py (issue 14): registered by every strip run and by the modules that import numba (the kernels
used without engine/_native.c, or where it is asked for: engine/native.py); at exit it
collects the garbage cycles first (their finalisers still run) and then freezes the survivors. Checked in
fresh interpreters; the exit time itself is measured in benchmarks/profile.md ("Round three")."""

from __future__ import annotations

import subprocess
import sys

_RUN = """
import gc
from seasheet.engine import gc_exit
before = gc_exit._registered
from seasheet.engine.bem2d import green_numba  # imports numba
class Cycle:
    def __del__(self):
        print("finalised", flush=True)
c = Cycle(); c.me = c; del c   # garbage held only by its own cycle: only a collection finalises it
print(before, gc_exit._registered, gc.get_freeze_count() == 0, flush=True)
"""


def test_numba_users_register_the_exit_handler_and_cycles_are_still_finalised():
    out = subprocess.run([sys.executable, "-c", _RUN], capture_output=True, text=True, check=True, timeout=600)
    # not registered before numba's users load, registered after, nothing frozen while the program runs;
    # then at exit the collection finalises the cycle before the freeze would have hidden it
    assert out.stdout.split() == ["False", "True", "True", "finalised"]


def test_the_handler_collects_then_freezes():
    code = ("import gc\nfrom seasheet.engine.gc_exit import collect_then_freeze\n"
            "gc.disable()\nclass C: pass\nc = C(); c.me = c; del c\n"
            "n = gc.get_count()[0]\ncollect_then_freeze()\n"
            "print(gc.get_freeze_count() > 0, gc.get_count()[0] < max(n, 1))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120)
    assert out.stdout.split() == ["True", "True"]


def test_a_strip_run_registers_the_exit_handler():
    # with the compiled C kernels (no numba) the exit still walked the run's objects (benchmarks/profile.md,
    # "Round four"): the first strip run registers the handler too
    code = ("from seasheet import engine\nfrom seasheet.engine import gc_exit\nbefore = gc_exit._registered\n"
            "hull = engine.example_hull('modified-wigley').with_sections(8)\n"
            "engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1.0),\n"
            "                   engine.StripOptions(n_panels=8))\n"
            "import sys\nprint(before, gc_exit._registered, 'numba' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=300)
    assert out.stdout.split() == ["False", "True", "False"]
