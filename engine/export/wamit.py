"""WAMIT-style numeric output files .1 (added mass, damping), .3 (exciting forces), .4 (motions), zero speed.

Columns and non-dimensional forms as the WAMIT User Manual defines them (ch. 3 "Definition of quantities",
ch. 5 "Output files", numeric files): with ρ the water density, g gravity, A the incident-wave amplitude,
ω the frequency and L the length scale ULEN,

* ``.1``: ``PER  I  J  Ā_ij  B̄_ij`` with Ā_ij = A_ij / (ρ L^k), B̄_ij = B_ij / (ρ L^k ω), k = 3 for i, j both
  translations, 4 for one translation and one rotation, 5 for both rotations;
* ``.3``: ``PER  BETA  I  Mod(X̄_i)  Pha(X̄_i)  Re(X̄_i)  Im(X̄_i)`` with X̄_i = X_i / (ρ g A L^m), m = 2 for
  forces (i = 1, 2, 3), 3 for moments (i = 4, 5, 6);
* ``.4``: the same columns for the motions, ξ̄_i = ξ_i / (A / L^n), n = 0 for translations, 1 for rotations;

PER the wave period 2π/ω (s), BETA the heading (deg), Pha in degrees, I, J the modes 1..6 (surge, sway,
heave, roll, pitch, yaw). WAMIT's outputs are Re{(U + iV) e^{iωt}} = W cos(ωt + δ): δ is a phase *lead*
relative to the incident-wave elevation Re{A e^{iωt}} at the origin, z up. The conversion from SeaSheet's
conventions (engine/export/conventions.py) is X_WAMIT,i = −s_i X_SeaSheet,i, Ā_ij = s_i s_j A_ij with
s = (+1, −1, −1, +1, −1, −1), and BETA = (−β) mod 360°. Everything is about O (midship on the waterline),
WAMIT's body origin here. The numeric files carry numbers only (WAMIT's readers expect no header); the
conventions go to a sidecar ``PREFIX.conventions.txt``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError, Problems
from ..results import METHODS
from .conventions import amplitude_to_z_up, heading_to_z_up, matrix_to_z_up, text_lines, zero_speed

_ROT = np.array([0, 0, 0, 1, 1, 1])
K_MATRIX = 3 + _ROT[:, None] + _ROT[None, :]
"""The power k of L in Ā_ij = A_ij/(ρ L^k): 3, 4 or 5 (WAMIT manual ch. 3)."""
M_FORCE = 2 + _ROT
"""The power m of L in X̄_i = X_i/(ρ g A L^m): 2 for forces, 3 for moments."""
N_MOTION = _ROT
"""The power n of L in ξ̄_i = ξ_i/(A/L^n): 0 for translations, 1 for rotations."""
FMT_E = "{:14.6E}"
"""WAMIT's numeric files print 7 significant figures; so do these."""


@dataclass(frozen=True)
class WamitTables:
    """The non-dimensional arrays the files print, before formatting (WAMIT's axes, about O).

    ``period`` (n_w,) s; ``beta_deg`` (n_h,); ``added_mass``, ``damping`` (n_w, 6, 6) Ā, B̄;
    ``exciting``, ``motion`` (n_h, n_w, 6) complex X̄, ξ̄; ``ulen`` m, ``rho``, ``g``.
    """

    period: np.ndarray
    beta_deg: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    exciting: np.ndarray
    motion: np.ndarray
    ulen: float
    rho: float
    g: float


def wamit_tables(result, *, method="exact", ulen=1.0) -> WamitTables:
    """The zero-speed results of ``result`` (a StripResult) as WAMIT's non-dimensional arrays (module notes)."""
    p = Problems()
    if method not in METHODS:
        p.add("method", method, "one of " + ", ".join(repr(m) for m in METHODS))
    if not (isinstance(ulen, (int, float)) and not isinstance(ulen, bool) and math.isfinite(ulen) and ulen > 0):
        p.add("ulen", ulen, "WAMIT's length scale ULEN in m, > 0 (1 gives dimensional values over ρ, ρg)")
    p.raise_if_any()
    i = zero_speed(result, "a WAMIT file")
    rho, g, L = float(result.rho), float(result.g), float(ulen)
    omega = np.asarray(result.omega, float)  # at zero speed ω_e = ω0
    A = matrix_to_z_up(result.added_mass_o[i, 0])  # (n_w, 6, 6): independent of the heading at zero speed
    B = matrix_to_z_up(result.damping_o[i, 0])
    X = amplitude_to_z_up(result.exciting(method, about="O")[i])  # (n_h, n_w, 6)
    xi = amplitude_to_z_up(result.rao(method, about="O")[i])
    return WamitTables(
        period=2.0 * np.pi / omega, beta_deg=heading_to_z_up(result.headings_deg),
        added_mass=A / (rho * L**K_MATRIX), damping=B / (rho * L**K_MATRIX * omega[:, None, None]),
        exciting=X / (rho * g * L**M_FORCE), motion=xi * L**N_MOTION, ulen=L, rho=rho, g=g)


def _complex_rows(per, beta, values):
    """Rows PER BETA I Mod Pha Re Im over (n_h, n_w, 6), period-major as WAMIT writes them."""
    rows, skipped = [], 0
    for k in np.argsort(per, kind="stable"):
        for h in np.argsort(beta, kind="stable"):
            v = values[h, k]
            if not np.all(np.isfinite(v)):
                skipped += 1
                continue
            for m in range(6):
                z = complex(v[m].real + 0.0, v[m].imag + 0.0)  # + 0.0: no "-0.000000E+00"
                pha = math.degrees(math.atan2(z.imag, z.real)) if z != 0 else 0.0
                rows.append(FMT_E.format(per[k]) + FMT_E.format(beta[h]) + f"{m + 1:6d}" + FMT_E.format(abs(z))
                            + FMT_E.format(pha) + FMT_E.format(z.real) + FMT_E.format(z.imag))
    return rows, skipped


def wamit_texts(result, *, method="exact", ulen=1.0, name="seasheet") -> dict[str, str]:
    """{suffix: text} of the files: ``"1"``, ``"3"``, ``"4"`` and ``"conventions.txt"``."""
    t = wamit_tables(result, method=method, ulen=ulen)
    one, skipped1 = [], 0
    for k in np.argsort(t.period, kind="stable"):
        a, b = t.added_mass[k], t.damping[k]
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            skipped1 += 1
            continue
        one += [FMT_E.format(t.period[k]) + f"{i + 1:6d}{j + 1:6d}" + FMT_E.format(a[i, j] + 0.0)
                + FMT_E.format(b[i, j] + 0.0) for i in range(6) for j in range(6)]
    three, skipped3 = _complex_rows(t.period, t.beta_deg, t.exciting)
    four, skipped4 = _complex_rows(t.period, t.beta_deg, t.motion)
    return {"1": text_lines(one), "3": text_lines(three), "4": text_lines(four),
            "conventions.txt": _sidecar(result, t, method, name, (skipped1, skipped3, skipped4))}


def _sidecar(result, t: WamitTables, method, name, skipped) -> str:
    from ..version import __version__

    part = result.particulars
    g_pos = "" if part is None else (f"G in these axes: x = {part.LCG:.6g} m, y = 0, z = {-part.OG:.6g} m "
                                     "(SeaSheet's LCG and OG)")
    lines = [
        f"WAMIT-style numeric files written by SeaSheet {__version__} for '{name}': zero speed (Fn = 0), exciting",
        f"forces and motions from SeaSheet's '{method}' method (strip theory, Kashiwagi's INSM, seed 001).",
        "",
        "Files and columns (WAMIT User Manual, ch. 3 and ch. 5, numeric output files):",
        "  .1  PER  I  J  Abar(I,J)  Bbar(I,J)      Abar = A/(rho ULEN^k), Bbar = B/(rho ULEN^k omega),",
        "                                            k = 3 (I,J <= 3), 4 (one of I,J >= 4), 5 (I,J >= 4)",
        "  .3  PER  BETA  I  Mod  Pha  Re  Im       Xbar = X/(rho g A ULEN^m), m = 2 (I <= 3), 3 (I >= 4)",
        "  .4  PER  BETA  I  Mod  Pha  Re  Im       xibar = xi/(A/ULEN^n), n = 0 (I <= 3), 1 (I >= 4)",
        "  PER wave period 2 pi/omega, s; BETA wave heading, deg; Pha phase, deg; I, J modes 1..6 = surge, sway,",
        "  heave, roll, pitch, yaw. Periods ascending; rows of a failed condition are left out.",
        "",
        f"Constants: rho = {t.rho:.6g} kg/m^3, g = {t.g:.6g} m/s^2, ULEN = {t.ulen:.6g} m; ship length L = "
        f"{result.L:.6g} m, beam B = {result.B:.6g} m, mass {result.mass:.6g} kg.",
        "",
        "Conventions of these files (WAMIT's):",
        "  axes x forward, y to port, z up; origin O at midship on the still waterline; every quantity about O;",
        f"  {g_pos}" if g_pos else "  G: not recorded in the result",
        "  output = Re{(Re + i Im) exp(i omega t)} = Mod cos(omega t + Pha): Pha is a phase LEAD relative to the",
        "  incident-wave elevation Re{A exp(i omega t)} at O (the elevation measured upward);",
        "  BETA: direction of wave travel measured from +x toward +y (port): 180 head seas, 0 following seas,",
        "  90 waves travelling toward port (coming from starboard).",
        "",
        "SeaSheet's conventions and the conversion:",
        "  SeaSheet: x forward, y starboard, z down; time factor exp(i omega t); amplitudes per wave amplitude",
        "  zeta_a with the phase referred to zeta_a exp(i omega t) at O, the elevation measured DOWNWARD;",
        "  beta = direction of travel from +x toward +y (starboard), 180 head seas, 90 waves from port.",
        "  The axes differ by a half turn about x: component signs s = (+1, -1, -1, +1, -1, -1); the upward",
        "  elevation is minus the downward one. Hence",
        "    X_WAMIT(i) = -s(i) X_SeaSheet(i) (forces, moments, motions), A_WAMIT(i,j) = s(i) s(j) A_SeaSheet(i,j),",
        "    BETA = (-beta) mod 360, Pha_WAMIT = arg(X_WAMIT) in degrees.",
        "  Example: heave in long waves follows the surface: X_SeaSheet(3) = +1 (down with the downward",
        "  elevation), so X_WAMIT(3) = -(-1)(+1) = +1, Mod 1, Pha 0 (up with the crest).",
    ]
    if any(skipped):
        lines += ["", f"Left out (NaN, a failed condition): {skipped[0]} period(s) in .1, {skipped[1]} (period, "
                      f"heading) pair(s) in .3, {skipped[2]} in .4; the result's failures say why."]
    notes = list(getattr(result, "notes", ()))
    if notes:
        lines += ["", "Notes of the run:"] + [f"  - {n}" for n in notes]
    return text_lines(lines)


def write_wamit(result, prefix, *, method="exact", ulen=1.0, name=None) -> list[Path]:
    """Write ``PREFIX.1``, ``PREFIX.3``, ``PREFIX.4`` and ``PREFIX.conventions.txt`` (each atomically).

    Parameters
    ----------
    result : engine.StripResult
        With Froude number 0 among its speeds (WAMIT's files are for zero speed).
    prefix : str or path-like
        The files' path without the suffix.
    method : {'exact', 'nsm', 'stf'}
        The exciting-force method of the .3 forces and the .4 motions.
    ulen : float, default 1.0
        WAMIT's length scale ULEN, m.
    name : str, optional
        What the sidecar calls the hull (default: the prefix's name).

    Returns
    -------
    list of Path
        The four files written.

    Raises
    ------
    engine.InputError
        No zero speed in the result, an unknown method, ULEN ≤ 0, or a path that cannot be written.
    """
    from ..report.atomic import atomic_write_text, check_target

    if prefix is None or str(prefix).strip() == "":
        raise InputError.single("prefix", prefix, "a path without suffix for the WAMIT files")
    base = str(prefix)
    targets = {s: f"{base}.{s}" for s in ("1", "3", "4", "conventions.txt")}
    for t in targets.values():
        check_target(t, "prefix")
    texts = wamit_texts(result, method=method, ulen=ulen, name=name or Path(base).name)
    return [atomic_write_text(targets[s], texts[s], "prefix") for s in targets]
