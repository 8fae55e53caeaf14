"""Steady forces of a StripResult: the pure function behind ``StripResult.steady`` (seed 001 (146)-(151)).

The record (engine/results.py) computes nothing itself: it hands itself here. The far field's own
cache (``steady_forces_all``, one per set of far-field inputs and options) is the only cache; what
this returns is built anew from it, so reading a steady force never changes the result.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..results import MOTIONS, STEADY_METHODS, SteadyResult
from .steady import LAMBDA_MIN, FarFieldOptions, steady_forces_all

_NAMES = ("added_resistance", "sway_force", "yaw_moment")


def strip_steady(result, method="exact", motion="free", options=None) -> SteadyResult:
    """Added resistance, sway force and yaw moment of ``result`` (a StripResult) for one (method, motion).

    A result joined by ``concat_results`` takes its runs' own steady forces, joined: each condition's
    value is independent of the other conditions (docs/farfield.md, Batch independence).
    """
    if method not in STEADY_METHODS:
        raise InputError.single("method", method, "one of " + ", ".join(repr(m) for m in STEADY_METHODS))
    if motion not in MOTIONS:
        raise InputError.single("motion", motion, "'free' or 'fixed'")
    if options is not None and not isinstance(options, FarFieldOptions):
        raise InputError.single("options", options, "an engine.farfield.FarFieldOptions or None")
    if result.parts:
        sub = [strip_steady(p, method, motion, options) for p in result.parts]
        vals = {n: np.concatenate([getattr(s, n) for s in sub], axis=2) for n in _NAMES}
        notes = tuple(dict.fromkeys(n for s in sub for n in s.notes))
    else:
        from . import steady_forces  # the package's name, looked up at call time (tests substitute it)

        out = steady_forces(result.kochin_inputs, method, motion, result.rho, options=options)
        vals = {n: np.asarray(getattr(out, n), float).reshape(result.shape).copy() for n in _NAMES}
        notes = tuple(f"steady forces ({method}, {motion}): {n}" for n in out.notes)
    # a port-starboard symmetric hull in head or following seas has no steady sway force or yaw moment
    # (the mirror y -> -y maps the flow onto itself); the quadrature leaves round-off there
    sym = np.abs(np.sin(np.radians(result.headings_deg)))[None, :, None] < 1e-12
    for n in ("sway_force", "yaw_moment"):
        vals[n] = np.where(sym & np.isfinite(vals[n]), 0.0, vals[n])
    return SteadyResult(method=method, motion=motion, notes=notes, failures=_failures(result, vals), **vals)


def evaluate_all(result, options=None) -> None:
    """Evaluate all four (method, motion) of ``result`` in one pass over the far field's k-nodes, ahead of a
    reader that takes them one by one (the labelled arrays, the report): :func:`strip_steady` alone evaluates
    only the combination asked for. Invalid options are left for :func:`strip_steady` to report."""
    if result.parts:
        for p in result.parts:
            evaluate_all(p, options)
    elif options is None or isinstance(options, FarFieldOptions):
        steady_forces_all(result.kochin_inputs, result.rho, options)


def _failures(result, vals) -> tuple:
    """(index, reason) of the conditions whose motions are solved but whose steady forces are NaN."""
    bad = np.zeros(result.shape, bool)
    for v in vals.values():
        bad |= ~np.isfinite(v)
    bad &= ~result.failed
    grid = result.grid
    tau = result.speed[:, None, None] * grid.omega_e / result.g  # τ = Uω/g, seed 001 (146)
    out = []
    for i in map(tuple, np.argwhere(bad)):
        if grid.omega_e[i] == 0:
            why = "encounter frequency ω = 0 (Note 1 (N.4)), where seed 001 (146)-(148) are singular"
        elif abs(abs(tau[i]) - 0.25) <= 1e-9:
            why = "|τ| = U|ω|/g = 1/4, where seed 001 (146)-(148) are singular"
        elif grid.wavelength_ratios[i[2]] < LAMBDA_MIN:
            why = (f"λ/L below {LAMBDA_MIN:g}: the far-field quadrature would need O(k0·L) nodes and no "
                   "strip discretisation resolves such a wave")
        else:
            why = "the far field returned no value"
        out.append((tuple(int(v) for v in i), f"steady forces only (motions are solved): {why}"))
    return tuple(out)
