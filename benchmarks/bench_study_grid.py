"""A study on a dense grid, direct against the frequency-grid mode (issue 14 item 4; results in benchmarks/profile.md,
"Frequency grid in a study").

    python3 benchmarks/bench_study_grid.py [--variants 4] [--repeat 2]

The variants (a grid in C_b) run in this process (InProcess, one core) at 3 speeds × 13 headings × 40 λ/L
(0.3-3, log-even), 40 sections × 30 panels, outputs: coefficients at λ/L 1, the RAO peaks and one sea state.
Printed per mode: the wall time of the study (median, min over --repeat, after one warm-up variant), and the
largest deviation of the grid mode's outputs from the direct ones relative to each output's peak (for the λ/L
where a peak stands, how many moved to another point of the wavelength list).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
import warnings

import numpy as np


def spec(engine, n, grid):
    cb = list(np.round(np.linspace(0.55, 0.7, n), 4))
    return engine.StudySpec(
        variants={"kind": "table", "parameters": {"Cb": cb}},
        base={"particulars": {"L": 150.0, "B": 24.0, "d": 8.5, "Cb": 0.6, "Cw": 0.76, "KG": 9.0}, "n_sections": 40},
        conditions={"froude": [0.0, 0.1, 0.2], "headings_deg": list(np.arange(0.0, 181.0, 15.0)),
                    "wavelength_ratios": list(np.round(np.geomspace(0.3, 3.0, 40), 5))},
        strip_options={"frequency_grid": grid},
        outputs={"coefficients": {"wavelength_ratios": [1.0], "names": ["A33", "B33", "E3", "X3", "X5"]},
                 "rao_peaks": {"dofs": ["heave", "pitch"]}, "seastate": {"Hs_m": [3.0], "Tp_s": [10.0]}},
        methods=("strip",))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args(argv)
    from seasheet import engine
    from seasheet.engine.study import InProcess, run_study
    from seasheet.engine.study.outputs import all_variables

    warnings.simplefilter("ignore")
    run_study(spec(engine, 1, 48), InProcess())  # compiled kernels loaded before any timing
    times, results = {0: [], 48: []}, {}
    for _ in range(a.repeat):
        for grid in (0, 48):
            load = os.getloadavg()[0]
            t = time.perf_counter()
            results[grid] = run_study(spec(engine, a.variants, grid), InProcess())
            times[grid].append((time.perf_counter() - t, load))
    for grid in (0, 48):
        w = [t for t, _ in times[grid]]
        loads = [ld for _, ld in times[grid]]
        print(f"frequency_grid={grid:2d}: {statistics.median(w):.2f} s median, {min(w):.2f} s min "
              f"({a.variants} variants × 1560 conditions; load {min(loads):.2f}-{max(loads):.2f})")
    r0, r1 = results[0], results[48]
    worst = 0.0
    for name in all_variables(r0.spec):
        x, y = np.asarray(r0.values(name), float), np.asarray(r1.values(name), float)
        if name.endswith("_wavelength_ratio"):  # where a peak stands: a grid point, moved or not
            moved = int(np.sum((x != y) & np.isfinite(x)))
            print(f"  {name:28s} grid vs direct: {moved} of {int(np.sum(np.isfinite(x)))} peaks on another λ/L")
            continue
        peak = np.nanmax(np.abs(x)) if np.any(np.isfinite(x)) else 0.0
        if peak > 0:
            d = float(np.nanmax(np.abs(x - y)) / peak)
            worst = max(worst, d)
            print(f"  {name:28s} grid vs direct: {d:.1e} of its peak")
    speedup = min(t for t, _ in times[0]) / min(t for t, _ in times[48])
    print(f"largest: {worst:.1e}; speed-up {speedup:.2f}x (minima)")


if __name__ == "__main__":
    main()
