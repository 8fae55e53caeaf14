"""Cost of the stochastic roll linearisation in a sea state (issue 15 item 3; docs/seaway.md).

The benchmark grid of bench_seaway.py (S-175, 3 speeds × 13 headings × 40 wavelengths), here with bilge
keels and Ikeda's viscous roll damping at 10°: one ``engine.seaway`` with the run's linearisation and with
``roll_linearisation='stochastic'`` (long- and short-crested), and what a stochastic linearisation per
cell of the 17 × 18 scatter diagram would cost at that rate.

    .venv/bin/python benchmarks/bench_seaway_roll.py
"""

import statistics
import time
import warnings

import numpy as np


def main():
    from seasheet import engine

    hull = engine.example_hull("s175").with_bilge_keels(engine.BilgeKeels(length=43.75, breadth=0.45))
    cond = engine.Conditions(froude=[0.15, 0.20, 0.25], headings_deg=np.arange(0.0, 181.0, 15.0),
                             wavelength_ratios=np.geomspace(0.2, 5.0, 40))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        strip = engine.solve_strip(hull, cond, engine.StripOptions(roll_damping="ikeda", roll_amplitude_deg=10.0))
        strip.steady("exact", "free")
    sea = engine.Spectrum.jonswap(3.0, 10.0, 3.3)

    def timed(fn, repeat=5):
        fn()
        ts = []
        for _ in range(repeat):
            t = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t)
        return statistics.median(ts)

    t_run = timed(lambda: engine.seaway(strip, sea))
    t_st = timed(lambda: engine.seaway(strip, sea, roll_linearisation="stochastic"))
    t_sc = timed(lambda: engine.seaway(strip, sea, roll_linearisation="stochastic",
                                       spreading=engine.seaway.Spreading.cos2s(2)), repeat=3)
    s = engine.seaway(strip, sea, roll_linearisation="stochastic")
    it = s.roll_linearisation.iterations
    n_cells = 17 * 18
    print(f"seaway, run's linearisation:           {1e3 * t_run:8.1f} ms")
    print(f"seaway, stochastic, long-crested:      {1e3 * t_st:8.1f} ms  (iterations {it.min()}-{it.max()}, "
          f"{int(np.sum(~s.roll_linearisation.converged))} not converged)")
    print(f"seaway, stochastic, cos-2s s=2:        {1e3 * t_sc:8.1f} ms")
    print(f"stochastic per scatter cell (17 × 18): {n_cells * t_st:8.1f} s at the long-crested rate")


if __name__ == "__main__":
    main()
