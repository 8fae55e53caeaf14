"""Writes the comparison tables of docs/farfield_check.md: engine.farfield against the independent brute
force of tests/test_farfield_independent.py (run: python3 tests/reference/farfield_check_table.py)."""

import importlib.util
import pathlib
import sys
import time

import numpy as np

from seasheet import engine

HERE = pathlib.Path(__file__).resolve().parent
spec = importlib.util.spec_from_file_location("tfi", HERE.parent / "test_farfield_independent.py")
tfi = importlib.util.module_from_spec(spec)
spec.loader.exec_module(tfi)


def main(out=sys.stdout):
    hull = engine.example_hull("modified-wigley")
    fr, hd, lam = [0.0, 0.05, 0.15, 0.2], [180.0, 135.0], [0.5, 0.8, 1.2, 2.0]
    res = engine.solve_strip(hull, engine.Conditions(froude=fr, headings_deg=hd, wavelength_ratios=lam))
    ki = res.kochin_inputs
    sc = tfi.scales(res)
    worst = {}
    t0 = time.perf_counter()
    for method, motion in tfi.COMBOS:
        eng = tfi.engine_nd(res, method, motion)
        print(f"\n### {method}, {motion}\n", file=out)
        print("| Fn | β | λ/L | τ | R' engine | R' brute | ratio | Y' engine | Y' brute | ratio | N' engine | N' brute | ratio |",
              file=out)
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|", file=out)
        for i in range(ki.U.size):
            s, rem = divmod(i, len(hd) * len(lam))
            h, l = divmod(rem, len(lam))
            bf = tfi.BruteForce(ki, i, method, motion)
            b = bf.steady() * res.rho * res.g / sc
            cells = []
            for j in range(3):
                e = eng[j, i]
                small = abs(b[j]) < 1e-9 * max(1.0, np.nanmax(np.abs(eng[j])))
                ratio = "—" if small else f"{e / b[j]:.4f}"
                if not small:
                    key = (method, motion, "RYN"[j], "U=0" if fr[s] == 0 else "U>0")
                    worst[key] = max(worst.get(key, 0.0), abs(e / b[j] - 1))
                cells += [f"{e:.4g}", f"{b[j]:.4g}", ratio]
            print(f"| {fr[s]} | {hd[h]:.0f} | {lam[l]} | {bf.tau:.3f} | " + " | ".join(cells) + " |", file=out)
    print(f"\nbrute force for {4 * ki.U.size} cases: {time.perf_counter() - t0:.0f} s", file=out)
    print("\n| method, motion, component, speed | worst abs(ratio − 1) |\n|---|---|", file=out)
    for k, v in sorted(worst.items()):
        print(f"| {', '.join(k)} | {v:.4f} |", file=out)


if __name__ == "__main__":
    main()
