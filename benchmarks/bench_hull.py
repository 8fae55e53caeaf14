"""Timing of the hull side: building hulls, hydrostatics and panel sets (wall and process CPU).

    python3 benchmarks/bench_hull.py [--repeat 21]

Prints the median and minimum wall time and the median CPU time of each case (one warm-up call first).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from seasheet import engine
from seasheet.engine.model import Particulars

ROOT = Path(__file__).resolve().parents[1]


def _time(fn, repeat):
    fn()
    wall, cpu = [], []
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), min(wall), statistics.median(cpu)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=21)
    args = ap.parse_args(argv)
    wig = engine.example_hull("modified-wigley")
    s175 = engine.example_hull("s175")
    synth = engine.hull_from_particulars(Particulars(L=175.0, B=25.4, d=9.5, Cb=0.57, Cw=0.71, xf=-4.0, KG=9.55))
    csv = ROOT / "resources" / "s175_offsets.csv"
    cases = [
        ("example_hull('modified-wigley') (build + hydrostatics)", lambda: engine.example_hull("modified-wigley")),
        ("load_hull(S-175 csv) (parse, cut, fit, hydrostatics)", lambda: engine.load_hull(csv, x_positive="aft")),
        ("hull_from_particulars (solve + closed forms)", lambda: engine.hull_from_particulars(
            Particulars(L=175.0, B=25.4, d=9.5, Cb=0.57, Cw=0.71, xf=-4.0, KG=9.55))),
        ("Wigley panels 61 sections x 30 panels", lambda: wig.panels(30)),
        ("Wigley panels 121 sections x 60 panels", lambda: wig.with_sections(120).panels(60)),
        ("S-175 panels 41 sections x 30 panels", lambda: s175.panels(30)),
        ("S-175 panels 81 sections x 60 panels", lambda: s175.with_sections(80).panels(60)),
        ("synthesis panels 41 sections x 30 panels", lambda: synth.panels(30)),
    ]
    print(f"{'case':<58} {'wall med':>10} {'wall min':>10} {'cpu med':>10}")
    for name, fn in cases:
        med, mn, cpu = _time(fn, args.repeat)
        print(f"{name:<58} {med * 1e3:8.2f} ms {mn * 1e3:8.2f} ms {cpu * 1e3:8.2f} ms")


if __name__ == "__main__":
    main()
