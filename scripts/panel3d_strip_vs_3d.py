"""The strip-vs-3D table of issue 17 for the S-175 and the modified Wigley (docs/3d.md, "Strip vs 3D").

    nice -n 10 .venv/bin/python scripts/panel3d_strip_vs_3d.py

Fn = 0, head seas, λ/L 0.4-2.0 (9 values); the default 3D mesh (engine.panel3d.DEFAULT_SPEC) and the strip
defaults (the hull's sections, 30 panels per half section). Medians of |strip − 3D|/|3D| over the
wavelengths, and the strip/3D ratio of the roll wave damping B44 over λ/L ≥ 0.6. Prints Markdown.
The results go through the on-disk cache (a second run is instant).
"""

import numpy as np

from seasheet import engine
from seasheet.engine.report.panel3d import three_way

WL = np.round(np.linspace(0.4, 2.0, 9), 3)
ROWS = (("A33", "A33"), ("B33", "B33"), ("A55", "A55"), ("B55", "B55"), ("heave RAO", "|X3|"), ("pitch RAO", "|X5|"),
        ("heave exciting force amplitude", "|F3|"), ("pitch exciting moment amplitude", "|F5|"))


def table(name):
    hull = engine.example_hull(name)
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=WL)
    strip = engine.solve_strip(hull, cond)
    formula = engine.solve_formulas(hull.particulars, cond, rho=hull.rho)
    panel = engine.solve_3d(hull, cond)
    return three_way(panel, strip=strip, formula=formula), panel


def main():
    import warnings

    warnings.simplefilter("ignore", engine.RangeWarning)  # the formulas' range notes: not this table's subject
    out = {n: table(n) for n in ("s175", "modified-wigley")}
    print(f"Fn = 0, head seas, λ/L {WL[0]:g}-{WL[-1]:g} ({WL.size} values), default 3D mesh; median |strip − 3D|/|3D| "
          "(and |formula − 3D|/|3D|):\n")
    print("| quantity | S-175 strip | Wigley strip | S-175 formula | Wigley formula |")
    print("|---|---|---|---|---|")
    for label, sym in ROWS:
        cells = [f"{out[n][0].median_abs_deviation(sym, 'strip'):.1f} %" for n in out]
        cells += [(lambda v: "-" if np.isnan(v) else f"{v:.1f} %")(out[n][0].median_abs_deviation(sym, "formula"))
                  for n in out]
        print(f"| {label} | " + " | ".join(cells) + " |")
    cells = []
    for n in out:
        f, s, p = out[n][0].values["B44"]
        keep = WL >= 0.6
        ratio = s[0, keep] / p[0, keep]
        cells.append(f"{np.nanmin(ratio):.2g}-{np.nanmax(ratio):.2g}×")
    print("| roll B44 strip/3D at λ/L ≥ 0.6 | " + " | ".join(cells) + " | - | - |")
    for n, (_, panel) in out.items():
        print(f"\n{n}: {panel.info['n_hull']} + {panel.info['n_lid']} panels per half; Capytaine {panel.info['capytaine']}")


if __name__ == "__main__":
    main()
