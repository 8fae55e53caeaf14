"""The validation gallery: published tank measurements beside formula, strip and 3D (docs/3d.md, "Validation gallery").

First set: Journée (1992), TU Delft Ship Hydromechanics Laboratory report 0909, Wigley I and II in head
seas at Fn 0.2, 0.3, 0.4 (the table resources/journee1992_wigley_I_II_head_seas.csv, a copy of the shared
validation data with its source header). Heave is |z_a|/ζ_a; pitch the table's θ_a/(2πζ_a/L) (so
θ/(kζ_a) = pitch · λ/L). Nothing here is fitted to the measurements: they are drawn and the deviations
reported as they are.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

RESOURCES = Path(__file__).resolve().parents[1] / "resources"
JOURNEE = "journee1992_wigley_I_II_head_seas.csv"
HULLS = {"wigley-I": "I", "wigley-II": "II"}
"""Example hull name -> the table's hull label."""


@dataclass(frozen=True)
class Measurement:
    """One row of the tank table: hull label, Fn, λ/L, heave |z|/ζ, pitch θ/(2πζ/L), phases (deg)."""

    hull: str
    froude: float
    wavelength_ratio: float
    heave: float
    pitch: float
    heave_deg: float
    pitch_deg: float


def _num(text: str) -> float:
    text = text.strip()
    return float(text) if text else math.nan


def journee(hull: str | None = None, path=None) -> list[Measurement]:
    """The Wigley I and II rows of Journée (1992); ``hull`` an example name ('wigley-I', 'wigley-II'), a
    table label ('I', 'II'), or None for all."""
    label = HULLS.get(hull, hull)
    p = Path(path) if path is not None else RESOURCES / JOURNEE
    with open(p, newline="", encoding="utf-8") as f:
        rows = [line for line in f if not line.startswith("#")]
    out = []
    for r in csv.DictReader(rows):
        if label is not None and r["hull"] != label:
            continue
        out.append(Measurement(r["hull"], _num(r["Fn"]), _num(r["lambda_L"]), _num(r["heave"]), _num(r["pitch"]),
                               _num(r["heave_deg"]), _num(r["pitch_deg"])))
    return out


def pitch_per_2pi_zeta_over_L(rao_pitch, L: float) -> np.ndarray:
    """|θ|/(2πζ_a/L) of a pitch RAO θ/ζ_a in rad/m: the table's pitch."""
    return np.abs(np.asarray(rao_pitch)) * L / (2.0 * math.pi)


@dataclass(frozen=True, eq=False)
class Gallery:
    """Measured points and computed curves of one hull: per Froude number ``fn`` in ``froude``,
    ``measured[fn]`` = (λ/L, heave, pitch) arrays; ``curves[(method, fn)]`` = (λ/L, heave, pitch) for
    method 'formula', 'strip' and '3d' (the 3D at Fn = 0 only: a zero-speed reference, docs/3d.md)."""

    hull: str
    froude: tuple
    measured: dict
    curves: dict

    def deviations(self, method: str) -> dict:
        """{fn: (λ/L, 100 (computed − measured)/measured for heave, for pitch)} at the measured λ/L, by
        linear interpolation of the computed curve; only where the method has a curve at that Fn."""
        out = {}
        for fn, (wl, h, p) in self.measured.items():
            c = self.curves.get((method, fn))
            if c is None:
                continue
            ch, cp = np.interp(wl, c[0], c[1]), np.interp(wl, c[0], c[2])
            with np.errstate(divide="ignore", invalid="ignore"):
                out[fn] = (wl, 100.0 * (ch - h) / h, 100.0 * (cp - p) / p)
        return out


def gallery(name: str, wavelength_ratios=None, *, with_3d: bool = True, panels=None) -> Gallery:
    """Compute the gallery of example hull ``name`` ('wigley-I' or 'wigley-II'): formula and strip at
    each measured Fn, the 3D at Fn = 0 when Capytaine is installed and ``with_3d``."""
    import warnings

    from . import Conditions, RangeWarning, example_hull, solve_formulas, solve_strip

    hull = example_hull(name)
    L = float(hull.particulars.L)
    rows = journee(name)
    fns = tuple(sorted({r.froude for r in rows}))
    measured = {}
    for fn in fns:
        sel = sorted((r for r in rows if r.froude == fn), key=lambda r: r.wavelength_ratio)
        measured[fn] = tuple(np.array([getattr(r, a) for r in sel]) for a in ("wavelength_ratio", "heave", "pitch"))
    wl = np.linspace(0.4, 2.4, 41) if wavelength_ratios is None else np.asarray(wavelength_ratios, float)
    cond = Conditions(froude=list(fns), headings_deg=180.0, wavelength_ratios=wl)
    curves = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RangeWarning)  # the formulas' range notes are in their result's notes
        f = solve_formulas(hull.particulars, cond, rho=hull.rho)
    s = solve_strip(hull, cond)
    for i, fn in enumerate(fns):
        curves[("formula", fn)] = (wl, np.abs(f.rao_heave[i, 0]), pitch_per_2pi_zeta_over_L(f.rao_pitch[i, 0], L))
        curves[("strip", fn)] = (wl, np.abs(s.rao()[i, 0, :, 2]), pitch_per_2pi_zeta_over_L(s.rao()[i, 0, :, 4], L))
    from .panel3d import available, solve_3d

    if with_3d and available():
        r = solve_3d(hull, Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=wl), panels=panels)
        curves[("3d", 0.0)] = (wl, np.abs(r.rao()[0, 0, :, 2]), pitch_per_2pi_zeta_over_L(r.rao()[0, 0, :, 4], L))
    return Gallery(name, fns, measured, curves)
