"""Time engine.solve_formulas on 10^5 (speed, heading, wavelength) points; median of repeats.

Run: python3 benchmarks/bench_formulas.py [--repeat 15]
Target (issue 6): 10^5 points in under 50 ms, so formula curves redraw while the user types.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
import warnings

import numpy as np

from seasheet import engine


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=15)
    args = ap.parse_args()
    p = engine.Particulars(L=175.0, B=25.4, d=9.5, Cb=0.572, Cw=0.70, xf=-2.0, OG=0.0, GML=200.0, kyy=43.75)
    cases = {
        "1e5 = 10 Fn x 25 β x 400 λ/L": engine.Conditions(
            np.linspace(0.0, 0.3, 10), np.linspace(90.0, 180.0, 25), np.linspace(0.3, 3.0, 400)),
        "1e5 = 50 Fn x 1 β x 2000 λ/L": engine.Conditions(np.linspace(0.0, 0.3, 50), 180.0, np.linspace(0.3, 3.0, 2000)),
        "GUI curve: 1 x 1 x 200": engine.Conditions(0.15, 180.0, np.linspace(0.3, 3.0, 200)),
    }
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.processor() or platform.machine()}")
    for name, c in cases.items():
        times, times_ar, cpu = [], [], []
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", engine.RangeWarning)
            engine.solve_formulas(p, c)  # warm-up
            for _ in range(args.repeat):
                c0 = time.process_time()
                t0 = time.perf_counter()
                r = engine.solve_formulas(p, c)
                t1 = time.perf_counter()
                cpu.append(time.process_time() - c0)
                r.added_resistance("stawave2")
                r.added_resistance("liu2020")
                t2 = time.perf_counter()
                times.append(t1 - t0)
                times_ar.append(t2 - t1)
        n = int(np.prod(c.shape))
        print(f"{name:34s} points {n:7d}  solve_formulas median {1e3 * statistics.median(times):7.2f} ms "
              f"(min {1e3 * min(times):6.2f}, CPU median {1e3 * statistics.median(cpu):6.2f})  + both added resistances {1e3 * statistics.median(times_ar):6.2f} ms")


if __name__ == "__main__":
    main()
