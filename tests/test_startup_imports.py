"""Start-up cost (issue 14): building an analytic hull loads neither scipy nor numba; a strip run with its
steady forces loads no scipy of the engine's own, and numba only when the kernels compiled at install
(engine/_native.c) are not there or numba's are asked for (SEASHEET_KERNELS=numba, engine/native.py); with
them, not even scipy.linalg (which numba imports for its BLAS check). Checked in fresh interpreters, since
this test process has imported both long ago. (Speed itself lives in benchmarks/profile.md.)"""

from __future__ import annotations

import os
import subprocess
import sys

_HULL = """
import sys
from seasheet import engine
h = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=22, KG=4.0, kxx=3.5, kyy=25.0, kzz=25.0)
h.panels(30, "uniform"); h.hydrostatics()
print(sorted(m for m in ("scipy", "numba") if m in sys.modules))
"""

_RUN = """
import sys
from seasheet import engine
import numpy as np
h = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=12, KG=4.0, kxx=3.5, kyy=25.0, kzz=25.0)
r = engine.solve_strip(h, engine.Conditions(froude=0.1, headings_deg=180.0, wavelength_ratios=[1.0]),
                       engine.StripOptions(n_panels=8))
r.added_resistance()
# numba itself imports scipy.linalg (its BLAS check in numba.np.arraymath); the engine's own uses are
# scipy.fft, scipy.optimize, scipy.special and scipy.interpolate
print(sorted(m for m in ("scipy.fft", "scipy.optimize", "scipy.special", "scipy.interpolate", "numba", "scipy.linalg")
             if m in sys.modules))
"""


def _fresh(code, kernels=""):
    env = dict(os.environ, SEASHEET_KERNELS=kernels)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=600,
                         env=env)
    return out.stdout.strip().splitlines()[-1]


def test_building_an_analytic_hull_loads_neither_scipy_nor_numba():
    assert _fresh(_HULL) == "[]"


def test_a_strip_run_with_its_steady_forces_loads_no_scipy_module_of_the_engine():
    from seasheet.engine import native

    assert _fresh(_RUN) == ("[]" if native.available() else "['numba', 'scipy.linalg']")
    assert _fresh(_RUN, kernels="numba") == "['numba', 'scipy.linalg']"


def test_the_command_line_parser_loads_no_scipy():
    # issue 14: `seasheet run` builds its parser first, with the seaway options of engine/seaway/cli.py; the
    # seaway package imports scipy.integrate and scipy.special only where a spectrum needs them (0.4 s)
    code = ("import sys\nfrom seasheet.engine import cli\ncli._parser()\n"
            "print(sorted(m for m in ('scipy', 'scipy.integrate', 'scipy.special') if m in sys.modules))")
    assert _fresh(code) == "[]"
