"""Heave and pitch restoring about G for the formula side (derived: docs/formulas.md (R1)-(R5)).

Seed 001 (84)-(88), (103) moved to G: C33 = ρgA_W, C35 = C53 = −ρgA_W·x_f, C55 = ρg∇·GM_L + ρgA_W·x_f²,
with GM_L the usual metacentric height (waterplane inertia about the LCF). Seed 000's frame (z up,
pitch bow down) and the engine's (z down, pitch bow up) give the same matrix: both signs flip.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .radiation import power_law_exponent


class Restoring(NamedTuple):
    """Heave-pitch restoring about G (N/m, N, N·m), the volume and waterplane used, GM_L and the estimates made."""
    C33: float
    C35: float
    C53: float
    C55: float
    volume: float
    waterplane_area: float
    GML: float
    assumptions: tuple


def inertia_power_law(Cw) -> float:
    """I_L/(B L³) = 1/12 − 1/(4(n+3)), n = C_w/(1 − C_w): the power-law waterline (2.4), docs (R4)."""
    n = float(power_law_exponent(Cw))
    return 1.0 / 12.0 - (0.0 if math.isinf(n) else 1.0 / (4.0 * (n + 3.0)))


def moment_scale(rest: Restoring, p) -> float:
    """s = ∇·GM_L/I_L, I_L the power-law waterline's (R4): the FK moment's scale (docs (F13)).

    Multiplying the power-law distribution's odd moment by s gives the exciting moment in long waves the
    second moment ∇·GM_L that the restoring (R3) carries, so that both come from one waterplane model:
    s = 1 when GM_L is the waterline's own BM_L (GM_L not given and KG unknown, or a box with G at B).
    """
    return rest.volume * rest.GML / (inertia_power_law(p.Cw) * p.B * p.L**3)


def kb_morrish(d: float, Cb: float, Cw: float) -> float:
    """KB ≈ d(5/6 − C_b/(3C_w)) (Morrish's estimate; docs (R5)). Exact for a box (d/2)."""
    return d * (5.0 / 6.0 - Cb / (3.0 * Cw))


def restoring(p, rho: float, g: float) -> Restoring:
    """Restoring coefficients of heave and pitch about G from particulars ``p``.

    When ``p.GML`` is NaN, GM_L = KB + BM_L − KG with BM_L from the power-law waterline (2.4) and KB
    by Morrish; when KG/OG is also unknown, GM_L ≈ BM_L. Each estimate is listed in ``assumptions``.
    """
    vol = p.Cb * p.L * p.B * p.d
    aw = p.Cw * p.L * p.B
    notes = []
    gml = p.GML
    if not math.isfinite(gml):
        bml = inertia_power_law(p.Cw) * p.B * p.L**3 / vol
        kg = p.KG if math.isfinite(p.KG) else (p.d - p.OG if math.isfinite(p.OG) else math.nan)
        if math.isfinite(kg):
            gml = kb_morrish(p.d, p.Cb, p.Cw) + bml - kg
            notes.append(f"GM_L = {gml:.4g} m estimated: BM_L from the power-law waterline (2.4), KB by Morrish")
        else:
            gml = bml
            notes.append(f"GM_L ≈ BM_L = {gml:.4g} m (power-law waterline (2.4); KG unknown, BG neglected)")
    c33 = rho * g * aw
    c35 = -rho * g * aw * p.xf
    c55 = rho * g * vol * gml + rho * g * aw * p.xf**2
    return Restoring(c33, c35, c35, c55, vol, aw, gml, tuple(notes))
