"""The on-disk cache of 3D solves: one file per (hull, mesh, frequencies, headings, water, Capytaine version).

Only the hydrodynamic arrays are stored (added mass, damping, Froude-Krylov and diffraction forces and the
Kochin functions per frequency); the motions are re-solved from them in microseconds, so a changed roll damping ratio reuses a
solve. A file is written once, whole, by :func:`engine.report.atomic.atomic_write_bytes` (a temporary file
beside it, then one rename), so a cancelled or killed run leaves no entry and a reader never sees half of one.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
from pathlib import Path

import numpy as np

FORMAT = 2  # bump when the stored arrays or their conventions change
FIELDS = ("added_mass", "damping", "froude_krylov", "diffraction", "kochin_radiation", "kochin_diffraction", "failed")


def default_dir() -> Path:
    """``$SEASHEET_CACHE`` or the user's cache folder (``$XDG_CACHE_HOME`` or ~/.cache) / seasheet / panel3d."""
    env = os.environ.get("SEASHEET_CACHE")
    if env:
        return Path(env) / "panel3d"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "seasheet" / "panel3d"


def key(hull_dict: dict, mesh_digest: str, omega, headings_rad, rho: float, g: float, cog, version: str) -> str:
    """SHA-256 over everything the stored arrays depend on (the rotation centre G included)."""
    payload = {"format": FORMAT, "hull": hull_dict, "mesh": mesh_digest,
               "omega": np.asarray(omega, float).tolist(), "headings_rad": np.asarray(headings_rad, float).tolist(),
               "rho": float(rho), "g": float(g), "cog": [float(c) for c in cog], "capytaine": str(version)}
    text = json.dumps(payload, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def path_of(folder, k: str) -> Path:
    """The file of key ``k`` in ``folder``."""
    return Path(folder) / f"{k}.npz"


def load(folder, k: str) -> dict | None:
    """The stored arrays of key ``k``, or None (absent or unreadable: then it is solved again)."""
    p = path_of(folder, k)
    if not p.is_file():
        return None
    try:
        with np.load(p, allow_pickle=False) as z:
            out = {f: z[f].copy() for f in FIELDS}
    except (OSError, ValueError, KeyError):
        return None
    return out


def store(folder, k: str, arrays: dict) -> Path:
    """Write the arrays of key ``k`` atomically; returns the file."""
    from ..report.atomic import atomic_write_bytes

    Path(folder).mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    np.savez(buf, **{f: np.asarray(arrays[f]) for f in FIELDS})
    return atomic_write_bytes(path_of(folder, k), buf.getvalue(), field="cache_dir")
