"""Whether two trees give the same results, bit for bit (issue 14's "no result changes").

    python3 scripts/compare_results.py --dump FILE.npz        # with the interpreter of each tree
    python3 scripts/compare_results.py --compare OLD.npz NEW.npz

``--dump`` runs a few cases through the public API and saves every array of their labelled results
(``StripResult.to_xarray(steady=True)``: coefficients, forces, RAOs, Kochin-derived steady forces of the four
far-field combinations). PDStrip's Wigley work reads ``added_resistance("exact", "free")`` first, as
benchmarks/bench_pdstrip.py does, then the labelled arrays. ``--compare`` prints, per case, "identical" or
each differing array with its largest difference relative to its largest magnitude.

Cases: PDStrip's Wigley work (312 conditions); the S-175 (16 sections × 10 panels, transom and cut bulb,
viscous roll by Ikeda) at Fn 0 and 0.2, four headings, four wavelengths; the same S-175 with
``frequency_grid=24`` over nine wavelengths; the box (open ends: the far field's cut-off treatment).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def _cases():
    from seasheet import engine

    wig = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=22, KG=4.0, kxx=3.5, kyy=25.0,
                             kzz=25.0)
    lam12 = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0]
    yield "pdstrip-wigley", wig, engine.Conditions(froude=[0.0, 5.0 / np.sqrt(9.81 * 100.0)],
                                                   headings_deg=np.arange(0.0, 181.0, 15.0),
                                                   wavelength_ratios=lam12), None, True
    s175 = engine.example_hull("s175").with_sections(16)
    four = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0, 90.0, 60.0],
                             wavelength_ratios=[0.5, 0.8, 1.0, 1.6])
    yield "s175-ikeda", s175, four, engine.StripOptions(n_panels=10, roll_damping="ikeda"), False
    nine = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0, 90.0, 60.0],
                             wavelength_ratios=np.geomspace(0.4, 2.5, 9))
    yield "s175-grid24", s175, nine, engine.StripOptions(n_panels=10, frequency_grid=24), False
    box = engine.example_hull("box").with_sections(12)
    yield "box", box, four, engine.StripOptions(n_panels=10), False


def dump(path):
    from seasheet import engine

    out = {}
    for name, hull, cond, opts, exact_first in _cases():
        r = engine.solve_strip(hull, cond, opts)
        if exact_first:
            r.added_resistance("exact", "free")
        ds = r.to_xarray(steady=True)
        for var, da in ds.data_vars.items():
            v = np.asarray(da.values)
            if v.dtype.kind in "fcb":
                out[f"{name}/{var}"] = v
    np.savez(path, **out)
    print(f"{len(out)} arrays in {path}")


def compare(old_path, new_path):
    old, new = dict(np.load(old_path)), dict(np.load(new_path))
    cases = sorted({k.split("/")[0] for k in old} | {k.split("/")[0] for k in new})
    same = True
    for case in cases:
        keys = sorted({k for k in old if k.startswith(case + "/")} | {k for k in new if k.startswith(case + "/")})
        diffs = []
        for k in keys:
            if k not in old or k not in new:
                diffs.append(f"{k.split('/', 1)[1]} only in {'new' if k in new else 'old'}")
                continue
            a, b = old[k], new[k]
            if a.shape != b.shape:
                diffs.append(f"{k.split('/', 1)[1]} shape {a.shape} -> {b.shape}")
            elif not np.array_equal(a, b, equal_nan=True):
                peak = np.nanmax(np.abs(a)) if a.size else 0.0
                rel = np.nanmax(np.abs(a - b)) / peak if peak > 0 else np.inf
                diffs.append(f"{k.split('/', 1)[1]} {rel:.2e} of its peak")
        same &= not diffs
        print(f"{case}: " + ("identical" if not diffs else "; ".join(diffs)))
    return 0 if same else 1


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--dump", metavar="FILE.npz")
    g.add_argument("--compare", nargs=2, metavar=("OLD.npz", "NEW.npz"))
    args = ap.parse_args(argv)
    if args.dump:
        dump(args.dump)
        return 0
    return compare(*args.compare)


if __name__ == "__main__":
    sys.exit(main())
