"""The same work in one process, old and new code alternating (issue 11's no-regression check).

``python3 benchmarks/interleaved_old_new.py CASE REPS OLD_CHECKOUT`` with CASE one of ``s175``, ``wig``,
``wigff``, ``form``: the S-175 and the classic Wigley (22 sections) over 312 conditions, the Wigley's
12 steady forces, and 50 formula solves of a 200-point curve. OLD_CHECKOUT is a checkout from before
the namespace move (a top-level ``engine/``). One process shares the machine's state between both
sides, so the ratio is steadier than that of two processes.
"""

import importlib
import statistics
import sys
import time
import warnings

import numpy as np

from seasheet import engine as new


def cases(E):
    s175 = E.example_hull("s175")
    wig = E.wigley_hull(2.0, 0.2, 0.125, c2=0.0, alpha=0.0, n_sections=22)
    c312 = E.Conditions(froude=[0.2, 0.3], headings_deg=np.linspace(0, 180, 13),
                        wavelength_ratios=np.linspace(0.3, 2.5, 12))
    return s175, wig, c312


def work(which, E, s175, wig, c):
    """Seconds of one piece of work."""
    t = time.perf_counter()
    if which == "s175":
        E.solve_strip(s175, c)
    elif which == "wig":
        E.solve_strip(wig, c)
    elif which == "wigff":
        r = E.solve_strip(wig, c)
        t = time.perf_counter()
        for m in ("exact", "nsm"):
            for mo in ("free", "fixed"):
                r.added_resistance(m, mo)
                r.sway_force(m, mo)
                r.yaw_moment(m, mo)
    else:
        cc = E.Conditions(0.15, 180.0, np.linspace(0.3, 3.0, 200))
        p = s175.particulars
        t = time.perf_counter()
        for _ in range(50):
            E.solve_formulas(p, cc)
    return time.perf_counter() - t


def main():
    which, reps, old_path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    warnings.simplefilter("ignore")
    sys.path.insert(0, old_path)
    old = importlib.import_module("engine")
    sides = {"old": (old, cases(old)), "new": (new, cases(new))}
    res = {"old": [], "new": []}
    for rep in range(reps):
        for lab in (("old", "new") if rep % 2 == 0 else ("new", "old")):
            E, c = sides[lab]
            res[lab].append(work(which, E, *c))
    for k, v in res.items():
        print(f"{which} {k} median {statistics.median(v):.4f} s, min {min(v):.4f} s")
    print(f"{which} new/old median {statistics.median(res['new']) / statistics.median(res['old']):.3f}, "
          f"min {min(res['new']) / min(res['old']):.3f}")


if __name__ == "__main__":
    main()
