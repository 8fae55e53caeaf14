"""An OrcaFlex vessel-type displacement RAO table (YAML text), zero speed, conventions converted.

OrcaFlex's conventions as its documentation states them ("Vessel theory: RAOs and phases", "Vessel
types: Conventions", "Vessel types: RAOs"): vessel axes x forward, y port, z up; a displacement RAO is
an amplitude and a phase per DOF, wave direction and period; the translational amplitude is per unit
wave amplitude, the rotational one here in degrees per unit wave amplitude; the phase is a *lag* in
degrees after the wave crest passes the RAO phase origin (response R cos(ωt − φ) for the wave
a cos(ωt) at the phase origin); the wave direction is the direction of travel relative to the vessel,
0° travelling bow-ward (following seas), 90° travelling toward port, 180° head seas. The conventions
page of the vessel type must say so (the YAML's comments list it).

Conversion from SeaSheet (engine/export/conventions.py): Z = −s_i X_i (z-up axes, the phase referred to the
upward elevation at O) with s = (+1, −1, −1, +1, −1, −1); then amplitude |Z| (rotations × 180/π) and lag
φ = −arg Z mod 360°; direction (−β) mod 360°. The RAO origin is G (SeaSheet's RAOs are about G), at
(LCG, 0, −OG) in vessel axes whose origin is O (midship on the waterline); the phase origin is O.

The YAML holds the vessel type's draught with ``DisplacementRAOs`` (``RAOOrigin``, ``PhaseOrigin``,
``RAOs``: per ``RAODirection`` a table under the header ``RAOPeriodOrFrequency, RAOSurgeAmp,
RAOSurgePhase, …, RAOYawPhase`` with the period in seconds), the layout of OrcaFlex text data files.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from ..results import METHODS
from .conventions import amplitude_to_z_up, heading_to_z_up, text_lines, zero_speed

COLUMNS = ("RAOPeriodOrFrequency, RAOSurgeAmp, RAOSurgePhase, RAOSwayAmp, RAOSwayPhase, RAOHeaveAmp, "
           "RAOHeavePhase, RAORollAmp, RAORollPhase, RAOPitchAmp, RAOPitchPhase, RAOYawAmp, RAOYawPhase")
"""The header of OrcaFlex's displacement RAO table in a text data file."""


def to_orcaflex(rao, beta_deg):
    """SeaSheet RAOs (complex (…, 6) per ζ_a, about G) → (direction deg, amplitude (…, 6), phase lag deg (…, 6)).

    Amplitudes in m/m for translations and deg/m for rotations; lags in [0, 360).
    """
    z = amplitude_to_z_up(rao)
    amp = np.abs(z)
    amp[..., 3:] = np.degrees(amp[..., 3:])
    lag = np.mod(-np.degrees(np.angle(z)), 360.0)
    lag = np.where((amp == 0) | np.isclose(lag, 360.0, rtol=0, atol=1e-9), 0.0, lag)  # no phase without amplitude
    return heading_to_z_up(beta_deg), amp, lag


def orcaflex_tables(result, *, method="exact") -> dict[float, np.ndarray]:
    """{direction: rows (n_period, 13)} of period (s) and amplitude/lag pairs, periods ascending."""
    if method not in METHODS:
        raise InputError.single("method", method, "one of " + ", ".join(repr(m) for m in METHODS))
    i = zero_speed(result, "an OrcaFlex RAO table")
    rao = result.rao(method)[i]  # (n_h, n_w, 6) about G
    period = 2.0 * np.pi / np.asarray(result.omega, float)
    order = np.argsort(period, kind="stable")
    out = {}
    for h, beta in enumerate(np.asarray(result.headings_deg, float)):
        direction, amp, lag = to_orcaflex(rao[h], beta)
        rows = np.column_stack([period] + [c for k in range(6) for c in (amp[:, k], lag[:, k])])[order]
        out[float(direction)] = rows[np.all(np.isfinite(rows), axis=1)]
    return dict(sorted(out.items()))


def _num(v: float) -> str:
    return "0" if v == 0 else f"{v:.10g}"  # 10 figures: the table converts back to the result's values


def orcaflex_text(result, *, method="exact", name="SeaSheet vessel") -> str:
    """The YAML text of :func:`write_orcaflex`."""
    from ..version import __version__

    tables = orcaflex_tables(result, method=method)
    part = result.particulars
    if part is None:
        raise InputError.single("result", "no particulars", "a StripResult that records its hull's particulars "
                                "(G's position is the RAO origin)")
    origin = [float(part.LCG), 0.0, -float(part.OG)]
    safe = str(name).replace("'", "''")
    head = [
        "%YAML 1.1",
        f"# OrcaFlex vessel-type displacement RAOs written by SeaSheet {__version__}: zero speed, '{method}' method",
        "# (strip theory, Kashiwagi's INSM). Set the vessel type's Conventions page to match these data:",
        "#   vessel axes x forward, y port, z up, origin at midship on the still waterline;",
        "#   rotations positive by the right-hand rule about those axes (roll starboard up, pitch bow down,",
        "#   yaw bow to port);",
        "#   RAO response units: degrees (rotational amplitudes in deg per m of wave amplitude); RAO wave unit:",
        "#   amplitude; waves referred to by period (s);",
        "#   phases in degrees, LAGS, relative to the wave CREST at the phase origin: response = amp cos(wt - phase)",
        "#   when the elevation at the phase origin is a cos(wt);",
        "#   RAODirection = direction of wave travel relative to the vessel: 0 travelling bow-ward (following",
        "#   seas), 90 travelling toward port, 180 head seas.",
        "# RAOOrigin is G (SeaSheet's RAOs are about G); PhaseOrigin is midship on the waterline.",
        "# From SeaSheet (x forward, y starboard, z down; amplitudes per zeta_a referred to the DOWNWARD elevation",
        "# at midship; beta toward starboard, 180 head seas): Z = -s X with s = (+1, -1, -1, +1, -1, -1);",
        "# amplitude |Z| (rotations x 180/pi), phase = -arg(Z) mod 360, RAODirection = (-beta) mod 360.",
        "---",
        "VesselTypes:",
        f"  - Name: '{safe}'",
        "    Draughts:",
        f"      - Name: 'draught {result.particulars.d:g} m'",
        "        DisplacementRAOs:",
        f"          RAOOrigin: [{', '.join(_num(v) for v in origin)}]",
        "          PhaseOrigin: [0, 0, 0]",
        "          RAOs:",
    ]
    body = []
    for direction, rows in tables.items():
        body.append(f"            - RAODirection: {_num(direction)}")
        body.append(f"              {COLUMNS}:")
        body += [f"                - [{', '.join(_num(v) for v in row)}]" for row in rows]
    return text_lines(head, body, ["..."])


def write_orcaflex(result, path, *, method="exact", name=None) -> Path:
    """Write the OrcaFlex RAO table (YAML text) atomically; see the module notes for the conventions.

    Parameters
    ----------
    result : engine.StripResult
        With Froude number 0 among its speeds.
    path : str or path-like
        The file to write (``.yml`` by OrcaFlex's custom).
    method : {'exact', 'nsm', 'stf'}
        The exciting-force method whose motions are written.
    name : str, optional
        The vessel type's name (default: the file's stem).

    Returns
    -------
    Path
        The file written.

    Raises
    ------
    engine.InputError
        No zero speed, an unknown method, or a path that cannot be written.
    """
    from ..report.atomic import atomic_write_text, check_target

    check_target(path, "path")
    text = orcaflex_text(result, method=method, name=name or Path(str(path)).stem)
    return atomic_write_text(path, text, "path")

