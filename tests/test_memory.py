"""engine/memory.py: after a strip run, a freed large array's memory is reused instead of faulted in anew (issue 14).

Measured in fresh processes by the minor page faults of touching a 48 MB array a second time after freeing
the first: glibc's default maps a block above 32 MB (its largest moving threshold) from the system and
returns it on free, so the second array faults its pages in again (one fault per 2 MB huge page at least, as
numpy asks for huge pages); with the thresholds of engine.memory it takes the freed memory (none).
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

_CHILD = """
import resource, sys
import numpy as np
from seasheet import engine
hull = engine.example_hull("modified-wigley").with_sections(8)
engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1.0),
                   engine.StripOptions(n_panels=8))
from seasheet.engine import memory
a = np.ones(6 << 20)  # 48 MB, touched
del a
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
b = np.ones(6 << 20)
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before, memory.keep_freed_memory())
"""


def _faults(env_value):
    env = dict(os.environ)
    env.pop("SEASHEET_MALLOC", None)
    if env_value is not None:
        env["SEASHEET_MALLOC"] = env_value
    out = subprocess.run([sys.executable, "-c", _CHILD], env=env, capture_output=True, text=True, check=True,
                         timeout=300).stdout.split()
    return int(out[0]), out[1] == "True"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")
def test_a_strip_run_keeps_freed_memory_for_the_next_array():
    kept, applied = _faults(None)
    default, left = _faults("default")
    assert applied and not left
    # the check can fail: glibc's default faults the pages in again, at least one fault per 2 MB huge page
    # (numpy asks for huge pages; with 4 kB pages there are 12 288)
    assert default >= 0.8 * (48 // 2), default
    assert kept <= 2, (kept, default)
