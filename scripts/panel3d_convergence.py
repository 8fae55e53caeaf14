"""Mesh convergence of the 3D heave added mass and damping (docs/3d.md, "Convergence").

    nice -n 10 .venv/bin/python scripts/panel3d_convergence.py [--factors 0.5 0.75 1 1.5]

For the S-175 and the modified Wigley at Fn = 0, head seas, λ/L 0.5, 0.75, 1, 1.5, 2: A33 and B33 on the
default mesh scaled by each factor (engine.panel3d.MeshSpec.scaled), and the largest change against the
finest mesh. Prints a Markdown table. No cache (every mesh is solved).
"""

import argparse
import time

import numpy as np

from seasheet import engine
from seasheet.engine.panel3d import DEFAULT_SPEC, build_mesh

WL = [0.5, 0.75, 1.0, 1.5, 2.0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--factors", type=float, nargs="+", default=[0.5, 0.75, 1.0, 1.5])
    args = ap.parse_args()
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=WL)
    print("| hull | mesh (n_length × n_girth, lid) | panels per half (hull + lid) | A33 change | B33 change | s |")
    print("|---|---|---|---|---|---|")
    for name in ("s175", "modified-wigley"):
        hull = engine.example_hull(name)
        rows = []
        for f in args.factors:
            spec = DEFAULT_SPEC.scaled(f)
            m = build_mesh(hull, spec)
            t = time.perf_counter()
            r = engine.solve_3d(hull, cond, panels=spec, cache=False, process=False)
            rows.append((f, spec, m, r.added_mass[0, 0, :, 2, 2], r.damping[0, 0, :, 2, 2], time.perf_counter() - t))
        a_ref, b_ref = rows[-1][3], rows[-1][4]
        for f, spec, m, a, b, dt in rows:
            da = np.max(np.abs(a / a_ref - 1)) * 100
            db = np.max(np.abs(b / b_ref - 1)) * 100
            tag = " (default)" if f == 1.0 else (" (reference)" if (a is a_ref) else "")
            print(f"| {name} | {spec.n_length} × {spec.n_girth}, {spec.n_lid}{tag} | {m.n_hull} + {m.n_lid} | "
                  f"{da:.2f} % | {db:.2f} % | {dt:.0f} |", flush=True)


if __name__ == "__main__":
    main()
