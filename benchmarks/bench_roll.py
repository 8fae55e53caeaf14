"""Cost of the viscous roll damping in a strip run (issue 15 "Speed": under 50 ms on a 40-wavelength run).

    python3 benchmarks/bench_roll.py [--repeat N]

The 2D section solves are done once; the synthesis stage (engine.pipeline.synthesise, where the hook
engine/roll/strip.py runs) is then timed with roll_damping 'none', 'ikeda' at a fixed 10°,
'ikeda' iterated in regular waves and 'simplified'. The difference to 'none' is what the damping adds.
Cases: the modified Wigley (Fig. 5, 60 sections × 30 panels, Fn 0.15, β 135°, 40 λ/L 0.3-3) and the
S-175 with bilge keels (L/4 × 0.4 m; Fn 0.2, β 90°, 40 λ/L 0.4-4).
"""

from __future__ import annotations

import argparse
import dataclasses
import platform
import statistics
import time
import warnings

import numpy as np

import seasheet.engine.pipeline as pipeline
from seasheet import engine


def _time(f, repeat):
    """(median, min, max) wall time and the median process CPU time (less sensitive to a shared machine)."""
    f()
    ts, cs = [], []
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        f()
        ts.append(time.perf_counter() - t)
        cs.append(time.process_time() - c)
    return statistics.median(ts), min(ts), max(ts), statistics.median(cs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=15)
    a = ap.parse_args()
    warnings.simplefilter("ignore", engine.RangeWarning)
    s175 = engine.example_hull("s175")
    cases = {
        "wigley40": (engine.example_hull("modified-wigley"),
                     engine.Conditions(0.15, 135.0, np.linspace(0.3, 3.0, 40))),
        "s175keels40": (s175.with_bilge_keels(engine.BilgeKeels(s175.particulars.L / 4, 0.4)),
                        engine.Conditions(0.2, 90.0, np.linspace(0.4, 4.0, 40))),
    }
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}")
    for name, (hull, cond) in cases.items():
        plan = pipeline.prepare(hull, cond, engine.StripOptions())
        sections = pipeline.drive(pipeline.solve_sections(plan))[0]
        base = None
        for label, opts in (("none", engine.StripOptions()), ("ikeda 10 deg", engine.StripOptions(roll_damping="ikeda")),
                            ("ikeda waves 1 m", engine.StripOptions(roll_damping="ikeda", wave_amplitude_m=1.0)),
                            ("simplified", engine.StripOptions(roll_damping="simplified"))):
            p = dataclasses.replace(plan, options=opts)
            med, lo, hi, cpu = _time(lambda p=p: pipeline.synthesise(p, sections), a.repeat)
            base = (lo, cpu) if base is None else base
            print(f"{name:12s} {label:16s} synthesis median {1e3 * med:7.2f} ms (min {1e3 * lo:6.2f}, max {1e3 * hi:6.2f}; "
                  f"CPU median {1e3 * cpu:6.2f}) added: min {1e3 * (lo - base[0]):6.2f} ms, CPU {1e3 * (cpu - base[1]):6.2f} ms")


if __name__ == "__main__":
    main()
