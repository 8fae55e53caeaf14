"""Error of the frequency-grid mode against the direct solution (issue 14): python3 benchmarks/grid_error.py

Sweeps (the two hulls of the strip validation):
  modified Wigley (seed 001 Fig. 5, 60 sections × 30 panels): Fn 0, 0.1, 0.2 × β 0-180° by 30° × 40 λ/L
      log-spaced over 0.3-3 (840 conditions)
  S-175 (offsets, transom and cut bulb, 30 panels): Fn 0, 0.2 × β 0-180° by 30° × 40 λ/L over 0.3-3 (560)
For N = 16, 24, 32, 48, 64 grid wavenumbers: each quantity's largest deviation from the direct run over the
sweep, relative to the largest magnitude of that quantity over the sweep (per DOF, then the worst DOF):
RAOs (EXACT method, about G), exciting forces (EXACT), added mass and damping (6×6 diagonal), and the
added resistance (EXACT, free body). Also the strip run's wall time of each mode.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from seasheet import engine


def _sweeps():
    lam = np.geomspace(0.3, 3.0, 40)
    mw = engine.example_hull("modified-wigley")
    s175 = engine.example_hull("s175")
    h = np.arange(0.0, 181.0, 30.0)
    return {"modified Wigley": (mw, engine.Conditions(froude=[0.0, 0.1, 0.2], headings_deg=h, wavelength_ratios=lam)),
            "S-175": (s175, engine.Conditions(froude=[0.0, 0.2], headings_deg=h, wavelength_ratios=lam))}


def _peak_error(a, b, dof_axes):
    """max |b − a| / max |a| per DOF (the trailing axes in ``dof_axes``), then the worst DOF."""
    a, b = np.asarray(a), np.asarray(b)
    lead = tuple(range(a.ndim - dof_axes))
    num = np.nanmax(np.abs(b - a), axis=lead)
    den = np.nanmax(np.abs(a), axis=lead)
    ok = den > 1e-9 * np.nanmax(den)  # DOFs that vanish by symmetry (sway etc. in head seas) are left out
    return float(np.max(num[ok] / den[ok]))


def _quantities(r):
    diag = lambda m: np.diagonal(m, axis1=-2, axis2=-1)  # noqa: E731
    return {"RAO": (r.rao(), 1), "exciting": (r.exciting(), 1), "added mass": (diag(r.added_mass), 1),
            "damping": (diag(r.damping), 1), "added resistance": (r.added_resistance()[..., None], 1)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grids", type=int, nargs="*", default=[16, 24, 32, 48, 64])
    args = ap.parse_args(argv)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    for name, (hull, cond) in _sweeps().items():
        engine.solve_strip(hull, engine.Conditions(froude=0.1, headings_deg=180.0, wavelength_ratios=1.0))  # warm
        t = time.perf_counter()
        ref = engine.solve_strip(hull, cond)
        t_ref = time.perf_counter() - t
        q_ref = _quantities(ref)
        print(f"\n{name}: {int(np.prod(cond.shape))} conditions, direct strip run {t_ref:.2f} s")
        print("| N | " + " | ".join(q_ref) + " | strip run |")
        print("|---" * (len(q_ref) + 2) + "|")
        for n in args.grids:
            t = time.perf_counter()
            res = engine.solve_strip(hull, cond, engine.StripOptions(frequency_grid=n))
            dt = time.perf_counter() - t
            q = _quantities(res)
            cells = [f"{_peak_error(q_ref[k][0], q[k][0], q_ref[k][1]):.1e}" for k in q_ref]
            print(f"| {n} | " + " | ".join(cells) + f" | {dt:.2f} s |")


if __name__ == "__main__":
    main()
