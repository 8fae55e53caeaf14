"""The report's "Roll damping" sheet (issue 15; docs/roll.md): the viscous roll damping a strip run used.

Per condition: the roll amplitude the damping was linearised at, the iteration's outcome, Ikeda's
components (N·m·s/rad) and the total as B̂ = B/(ρ∇B²)·√(B/2g), the simplified Ikeda method's B̂ from the
particulars beside it (the formula side's roll damping), and the roll RAO with and without the viscous
part. Beside the table, a simulated roll-decay curve from the same damping model (engine/roll/decay.py)
with its chart. :func:`roll_content` gathers it (engine/report/content.py), :func:`write` writes it.
"""

from __future__ import annotations

import math

import numpy as np

from ..roll.components import COMPONENTS, LABELS

TITLE = "Roll damping"
DESCRIPTION = "viscous roll damping by component (Ikeda), the simplified method beside it, roll RAO with and without, decay"


def roll_content(hull, strip) -> dict | None:
    """What the sheet shows, from a strip run with viscous roll damping (None without one)."""
    rd = getattr(strip, "roll_damping", None)
    if rd is None:
        return None
    from ..roll.decay import decay_of_run
    from ..roll.simplified import simplified

    c = rd.components
    out = {"method": rd.method, "mode": rd.mode, "wave_amplitude_m": rd.wave_amplitude_m,
           "amplitude_deg": np.degrees(rd.roll_amplitude), "converged": rd.converged.astype(float),
           "iterations": rd.iterations.astype(float), "b_hat_total": c.b_hat("total"),
           "rao_with_deg": np.degrees(np.abs(rd.rao_roll())).ravel(),
           "rao_without_deg": np.degrees(np.abs(rd.rao_roll(0.0))).ravel(), "notes": list(rd.notes)}
    for k in COMPONENTS:
        out[k] = np.asarray(getattr(c, k), float)
    p = hull.particulars if hasattr(hull, "particulars") else hull
    keels = getattr(hull, "bilge_keels", None)
    s = simplified(p.L, p.B, p.d, p.Cb, p.Cm, p.OG, c.omega, c.roll_amplitude,
                   0.0 if keels is None else keels.length, 0.0 if keels is None else keels.breadth,
                   g=c.g, warn=False)
    out["simplified_b_hat"] = s.total
    out["notes"] += [f"{n} (simplified B̂ column)" for n in s.notes]
    beta = np.asarray(strip.headings_deg, float)
    rolling = np.flatnonzero(np.abs(np.sin(np.radians(beta))) > 1e-9)
    out["decay"] = decay_of_run(strip, 0, int(rolling[0])) if rolling.size else None
    out["decay_where"] = (float(strip.froude[0]), float(beta[rolling[0]])) if rolling.size else None
    return out


def write(ws, c) -> None:
    """Write the sheet from ``c.roll`` (a message when the run had no viscous roll damping)."""
    from . import excel

    r = getattr(c, "roll", None)
    if r is None:
        excel._title(ws, TITLE, "no viscous roll damping in this run (roll_damping 'none' or a fraction of critical; "
                                "docs/roll.md)")
        return
    how = (f"iterated in regular waves of amplitude {r['wave_amplitude_m']:g} m" if r["mode"] == "regular waves"
           else "linearised at a fixed roll amplitude")
    sub = (f"{r['method']} ({how}); components in N·m·s/rad, B̂ = B/(ρ∇B²)·√(B/2g); the wave part is the strip "
           "solution's own B44; the simplified method (Kawahara, Maekawa & Ikeda) from the particulars beside it.")
    col = excel._Col
    cols = [col("roll.amplitude", "linearisation", "roll amplitude φ_a (deg)", r["amplitude_deg"], "0.00"),
            col("roll.converged", "linearisation", "converged (1/0)", r["converged"], "0"),
            col("roll.iterations", "linearisation", "roll solves", r["iterations"], "0")]
    for k in COMPONENTS:
        cols.append(col(f"roll.B44.{k}", "B44 by component (N·m·s/rad)", LABELS[k], r[k], excel.number_format(r[k])))
    cols += [col("roll.bhat.total", "B̂44", "Ikeda total B̂", r["b_hat_total"], "0.00000"),
             col("roll.bhat.simplified", "B̂44", "simplified method B̂ (zero speed)", r["simplified_b_hat"], "0.00000"),
             col("roll.rao.with", "roll RAO (deg/m)", "with viscous damping", r["rao_with_deg"], "0.000"),
             col("roll.rao.without", "roll RAO (deg/m)", "without (wave damping only)", r["rao_without_deg"], "0.000")]
    excel._table(ws, c, TITLE, sub, cols)
    d = r["decay"]
    j0 = excel.N_COND_COLS + len(cols) + 2
    row = excel.HEADER_ROW
    if d is None:
        ws.cell(row, j0, "no roll-decay curve (no roll natural frequency within the run's frequencies)")
        return
    fn, beta = r["decay_where"]
    ws.cell(excel.GROUP_ROW, j0, f"roll decay (Fn {fn:g}, β {beta:g}°): ω_n {d.omega_n:.4g} rad/s, "
                                 f"B1 {d.B1:.4g} N·m·s, B2 {d.B2:.4g} N·m·s², ζ(φ0) {d.zeta_initial:.4f}").font = \
        excel._font(bold=True, size=10, color=excel._BLUE)
    ws.cell(row, j0, "t (s)").font = excel._font(bold=True)
    ws.cell(row, j0 + 1, "roll (deg)").font = excel._font(bold=True)
    step = max(1, d.t.size // 400)
    t, phi = d.t[::step], np.degrees(d.roll[::step])
    for i, (tt, pp) in enumerate(zip(t, phi)):
        ws.cell(excel.FIRST_DATA_ROW + i, j0, float(tt)).number_format = "0.00"
        ws.cell(excel.FIRST_DATA_ROW + i, j0 + 1, float(pp) if math.isfinite(pp) else None).number_format = "0.000"
    from openpyxl.chart import Reference, ScatterChart, Series
    from openpyxl.utils import get_column_letter

    ch = ScatterChart()
    ch.title = "Simulated roll decay (same damping model)"
    ch.x_axis.title, ch.y_axis.title = "t (s)", "roll (deg)"
    ch.style = 13
    n = t.size
    xs = Reference(ws, min_col=j0, min_row=excel.FIRST_DATA_ROW, max_row=excel.FIRST_DATA_ROW + n - 1)
    ys = Reference(ws, min_col=j0 + 1, min_row=excel.FIRST_DATA_ROW, max_row=excel.FIRST_DATA_ROW + n - 1)
    s = Series(ys, xs, title="roll")
    s.marker.symbol = "none"
    ch.series.append(s)
    ch.width, ch.height = 16, 8
    ws.add_chart(ch, f"{get_column_letter(j0 + 3)}{excel.HEADER_ROW}")
    for k, note in enumerate(r["notes"][:20]):
        ws.cell(excel.FIRST_DATA_ROW + n + 2 + k, j0, note)
