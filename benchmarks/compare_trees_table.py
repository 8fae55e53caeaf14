"""Table of benchmarks/compare_trees.sh outputs: ``python3 benchmarks/compare_trees_table.py OUT_FOLDER``.

For each case, the median over the repetitions of each run's own median, before and after.
"""

import glob
import re
import statistics
import sys


def main(D):
    pat = {
     "bem": [("2D solver, mod. Wigley 60×30, 40 λ", r"solve_batch wall: median ([\d.]+) s")],
     "strip": [(n, rf"{n}\s+\d+ conditions: median ([\d.]+) s") for n in ("wigley60x30", "classic312", "s175ends", "s175seed")],
     "ff": [(n, rf"{n}\s+\d+ conditions .*?steady forces median ([\d.]+) s") for n in ("wigley40", "classic312", "following40", "s175_40")],
     "ff1": [(n, rf"{n}\s+\d+ conditions .*?steady forces median ([\d.]+) s") for n in ("wigley40", "classic312", "following40", "s175_40")],
     "formulas": [(n, rf"{re.escape(n)}\s+points\s+\d+\s+solve_formulas median\s+([\d.]+) ms") for n in ("1e5 = 10 Fn x 25 β x 400 λ/L", "1e5 = 50 Fn x 1 β x 2000 λ/L", "GUI curve: 1 x 1 x 200")]
                + [(n + " +AR", rf"{re.escape(n)}.*both added resistances\s+([\d.]+) ms") for n in ("1e5 = 10 Fn x 25 β x 400 λ/L", "1e5 = 50 Fn x 1 β x 2000 λ/L")],
     "gui": [("edit → formula curves (ms)", r"\| edit → formula curves updated[^|]*\| ([\d.]+)"),
             ("edit → repainted (ms)", r"\| edit → window repainted[^|]*\| ([\d.]+)"),
             ("GUI block 3 parts (ms)", r"\| longest GUI block, 3 part\(s\), warm \(ms\) \| ([\d.]+)"),
             ("GUI block 1 part (ms)", r"\| longest GUI block, 1 part\(s\), warm \(ms\) \| ([\d.]+)"),
             ("GUI block first run (ms)", r"\| longest GUI block, first run of the process \(ms\) \| ([\d.]+)")],
    }
    print("| benchmark | case | before: median of the runs' medians (each run's) | after | change |")
    print("|---|---|---|---|---|")
    for b, items in pat.items():
        for name, rx in items:
            vals = {}
            for side in ("before", "after"):
                v = []
                for f in sorted(glob.glob(f"{D}/{b}.{side}.*.txt")):
                    m = re.search(rx, open(f, encoding="utf-8").read())
                    if m:
                        v.append(float(m.group(1)))
                vals[side] = v
            if vals["before"] and vals["after"]:
                mb, ma = statistics.median(vals["before"]), statistics.median(vals["after"])
                print(f"| {b} | {name} | {mb:g} ({', '.join(f'{x:g}' for x in vals['before'])}) | {ma:g} ({', '.join(f'{x:g}' for x in vals['after'])}) | {100*(ma/mb-1):+.0f} % |")
            else:
                print(f"| {b} | {name} | {vals['before']} | {vals['after']} | ? |")


if __name__ == "__main__":
    main(sys.argv[1])
