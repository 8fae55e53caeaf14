"""Timing of the strip run (issue 4 "Speed"): python3 benchmarks/bench_strip.py [--repeat N]

Cases:
  wigley60x30  modified Wigley (Fig. 5), 60 sections × 30 panels, Fn 0.15, β 135°, 40 wavelengths
               λ/L 0.3-3: all three exciting forces and the motions (target < 1 s)
  classic312   classic Wigley wigley_hull(100, 10, 6.25, c2=0, alpha=0, n_sections=22, KG=4, kxx=3.5,
               kyy=25, kzz=25), 30 panels, Fn 0 and 0.16, β 0-180° by 15°, 12 wavelengths λ/L 0.3-3
               (312 conditions), forces and motions (target < 2 s)
  s175ends     S-175 offsets (transom and cut bulb), 30 panels, Fn 0 and 0.2, β 0-180° by 15°, 12 λ/L
               0.3-3 (312 conditions) with the end terms (default 'include'); s175seed the same with
               end_terms='seed': the difference is the cost of the end terms (no target)
Each case is run once to warm up (numba compilation, caches), then timed ``--repeat`` times; the
median, min and max wall times are printed with the share spent in the 2D solver and the process CPU
time (all threads; less sensitive to other users of a shared machine than wall time).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import numpy as np

import seasheet.engine.pipeline as pipeline
from seasheet import engine


def _cases():
    mw = engine.example_hull("modified-wigley")
    cw = engine.wigley_hull(100, 10, 6.25, c2=0, alpha=0, n_sections=22, KG=4.0, kxx=3.5, kyy=25, kzz=25)
    s175 = engine.example_hull("s175")
    c312 = dict(headings_deg=np.arange(0.0, 181.0, 15.0), wavelength_ratios=np.linspace(0.3, 3.0, 12))
    return {
        "wigley60x30": (mw, engine.Conditions(froude=0.15, headings_deg=135.0,
                                               wavelength_ratios=np.linspace(0.3, 3.0, 40)), None),
        "classic312": (cw, engine.Conditions(froude=[0.0, 0.16], **c312), None),
        "s175ends": (s175, engine.Conditions(froude=[0.0, 0.2], **c312), engine.StripOptions()),
        "s175seed": (s175, engine.Conditions(froude=[0.0, 0.2], **c312), engine.StripOptions(end_terms="seed")),
    }


def _timed_solver():
    """Wrap the 2D solver to measure its share of the run."""
    inner = pipeline._solve_batch()
    spent = [0.0]

    def solve(*a, **k):
        t = time.perf_counter()
        out = inner(*a, **k)
        spent[0] += time.perf_counter() - t
        return out

    return solve, spent


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.processor() or platform.machine()}, "
          f"python {platform.python_version()}, numpy {np.__version__}")
    orig = pipeline._solve_batch
    try:
        for name, (hull, cond, opt) in _cases().items():
            n = int(np.prod(cond.shape))
            engine.solve_strip(hull, cond, opt)  # warm-up
            times, solver, cpu = [], [], []
            for _ in range(args.repeat):
                solve, spent = _timed_solver()
                pipeline._solve_batch = lambda solve=solve: solve
                t, c = time.perf_counter(), time.process_time()
                res = engine.solve_strip(hull, cond, opt)
                times.append(time.perf_counter() - t)
                cpu.append(time.process_time() - c)
                solver.append(spent[0])
                pipeline._solve_batch = orig
            assert all("steady" in why for _, why in res.failures), res.failures
            print(f"{name:12s} {n:4d} conditions: median {statistics.median(times):.3f} s "
                  f"(min {min(times):.3f}, max {max(times):.3f}; 2D solver median {statistics.median(solver):.3f} s; "
                  f"process CPU median {statistics.median(cpu):.3f} s)")
    finally:
        pipeline._solve_batch = orig


if __name__ == "__main__":
    main()
