"""PDStrip's geometry file (``geomet.out`` style) read as offsets.

The layout, from PDStrip's reader (shared/peers/pdstrip/pdstrip.f90, the loop after
``read(9,*)nse,sym,tg``) and its Wigley example (shared/peers/pdstrip/wigley/geomet.out); each Fortran
``read`` starts a new line, list-directed:

* line 1: ``nse sym tg``: the number of sections, whether only one half is given (logical ``t``/``f``),
  the reference draught (m);
* per section, one line ``x nof ngap [gap(1:ngap)]``: the station's x (m, forward), the number of
  offset points, the number of gaps; then ``y(1:nof)`` followed by ``z(1:nof)`` on as many lines as
  they take.

PDStrip's input axes are x forward, z up (it negates y and z into its computing axes, z down). With
``sym`` true the points run from the keel (first y = 0) to the waterline, one half; otherwise from one
waterline round the keel to the other. Every section ends at the still waterline (PDStrip stops
otherwise), so the draught defaults to the sections' top above their lowest point. Sections with gaps
(``ngap`` > 0) are not offsets of one hull and are refused.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import InputError, Problems


def _logical(tok: str):
    """A Fortran logical (t, f, .true., .false., any case), or None."""
    t = tok.strip().lower().strip(".")
    return True if t in ("t", "true") else False if t in ("f", "false") else None


def read_pdstrip_geometry(path):
    """``(sections, sym, tg)`` of a PDStrip geometry file: sections as (label, x, y, z) in the file's axes.

    Raises
    ------
    engine.InputError
        A missing or malformed file, naming the line and what was expected there.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError.single("file", str(p), "an existing PDStrip geometry file (geomet.out style)")
    if p.stat().st_size > 32 * 2**20:
        raise InputError.single("file", str(p), "a PDStrip geometry file of at most 32 MiB")
    lines = [ln.replace(",", " ").split() for ln in p.read_text(encoding="utf-8", errors="replace").splitlines()]
    pos = [0]

    def take(n, what):  # n values from whole lines, as a Fortran list-directed read does
        out = []
        start = pos[0] + 1
        while len(out) < n:
            if pos[0] >= len(lines):
                raise InputError.single("file", p.name, f"{what} ({n} values from line {start}; the file ends "
                                        f"after {len(out)})")
            out += lines[pos[0]]
            pos[0] += 1
        return out[:n], start

    head, ln = take(3, "a first line 'nse sym tg'")
    try:
        nse, sym, tg = int(head[0]), _logical(head[1]), float(head[2])
    except ValueError:
        raise InputError.single("file", p.name, f"a first line 'nse sym tg' (number of sections, t/f, reference "
                                f"draught); line {ln} reads {' '.join(head)!r}") from None
    if sym is None or not 2 <= nse <= 2000 or not (math.isfinite(tg) and tg > 0):
        raise InputError.single("file", p.name, f"a first line 'nse sym tg' with 2 ≤ nse ≤ 2000, sym t or f and "
                                f"tg > 0; line {ln} reads {' '.join(head)!r}")
    secs = []
    for k in range(1, nse + 1):
        hdr, ln = take(3, f"section {k}: a line 'x nof ngap'")
        try:
            x, nof, ngap = float(hdr[0]), int(hdr[1]), int(hdr[2])
        except ValueError:
            raise InputError.single("file", p.name, f"section {k}: a line 'x nof ngap' (line {ln} reads "
                                    f"{' '.join(hdr)!r})") from None
        if ngap != 0:
            raise InputError.single(f"section {k}: ngap", ngap, "0: sections with gaps (a multi-hull or a "
                                    "section in parts) are not offsets of one hull")
        if not 2 <= nof <= 5000:
            raise InputError.single(f"section {k}: nof", nof, "from 2 to 5000 offset points")
        vals, ln = take(2 * nof, f"section {k}: {nof} y then {nof} z values")
        try:
            yz = np.array(vals, float)
        except ValueError:
            raise InputError.single("file", p.name, f"section {k}: numbers for y and z (from line {ln})") from None
        secs.append((str(k), x, yz[:nof], yz[nof:]))
    return secs, sym, tg


def _half(y, z, sym, label, p: Problems, notes: list):
    """The starboard half (y ≥ 0), keel first, of a section in the file's axes."""
    if sym:
        return np.abs(y), z
    # the keel: the lowest point where the contour meets the centre plane (a point on it, or a crossing)
    on = [(float(z[i]), i, None) for i in range(y.size) if y[i] == 0.0]
    on += [(float(z[i] + (z[i + 1] - z[i]) * y[i] / (y[i] - y[i + 1])), i, True)
           for i in range(y.size - 1) if y[i] * y[i + 1] < 0]
    if on:
        zk, k, between = min(on)
        if between:  # insert the crossing as a point of its own
            y, z = np.insert(y, k + 1, 0.0), np.insert(z, k + 1, zk)
            k += 1
    else:
        k = int(np.argmin(np.abs(y)))
    a = (np.abs(y[k::-1]), z[k::-1])  # keel back to the first waterline point
    b = (np.abs(y[k:]), z[k:])  # keel on to the last
    if not (np.all(y[:k + 1] <= 1e-9) or np.all(y[:k + 1] >= -1e-9)):
        p.add(f"section {label}", "points on both sides before the keel", "a section from one waterline "
              "round the keel to the other (sym = f)")
    zz = np.linspace(max(a[1].min(), b[1].min()), min(a[1].max(), b[1].max()), 21)
    try:
        ya = np.interp(zz, *_monotone(a[1], a[0]))
        yb = np.interp(zz, *_monotone(b[1], b[0]))
        gap = float(np.max(np.abs(ya - yb)))
        scale = max(float(np.abs(y).max()), 1e-12)
        if gap > 0.01 * scale:
            notes.append(f"section {label}: its two halves differ by up to {gap:.4g} m; the half after the keel "
                         "is used")
    except ValueError:
        pass
    return b


def _monotone(z, y):
    order = np.argsort(z, kind="stable")
    return z[order], y[order]


def load_pdstrip_hull(path, *, draft=None, L=None, x_origin="midship", name=None, rho=None, KG=None, OG=None,
                      GM=None, LCG=None, kxx=None, kyy=None, kzz=None, n_sections=40, section_spacing="uniform"):
    """A hull from a PDStrip geometry file, through the offsets reader's cut and fit.

    ``draft`` (m above the lowest offset point) defaults to the sections' top, where PDStrip requires them
    to end (its still waterline); ``L`` to the stations' extent (noted: PDStrip's file has no length);
    ``x_origin`` as for :func:`engine.load_hull` ('midship': the file's x = 0 is midship). The mass
    keywords as for :class:`engine.Hull`.
    """
    from .hull import Hull
    from .offsets import _check_axes, _shape

    _check_axes("forward", x_origin)
    secs, sym, tg = read_pdstrip_geometry(path)
    p = Problems()
    notes = [f"PDStrip geometry ({'one half' if sym else 'both halves'} per section, reference draught "
             f"tg = {tg:g} m)"]
    halves = []
    for lab, x, y, z in secs:
        if y.size and np.all(np.isfinite(y)) and np.all(np.isfinite(z)):
            yy, zz = _half(y, z, sym, lab, p, notes)
        else:
            yy, zz = y, z
        halves.append((lab, x, yy, zz))
    base = min(float(np.nanmin(z)) for _, _, _, z in halves)
    top = min(float(np.nanmax(z)) for _, _, _, z in halves)
    halves = [(lab, x, y, z - base) for lab, x, y, z in halves]
    if base != 0.0:
        notes.append(f"z measured from the lowest offset point, z = {base:g} m in the file")
    meta = {"T": top - base if draft is None else float(draft)}
    if draft is None:
        notes.append(f"draught = the sections' top above the lowest point, {top - base:.6g} m (PDStrip's "
                     "sections end at its still waterline)")
    shape = _shape(halves, p, layout="pdstrip", source=Path(path).name, draft=draft, L=L, x_positive="forward",
                   x_origin=x_origin, meta=meta, notes=notes)
    return Hull(shape, name=name or Path(path).stem, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy,
                kzz=kzz, n_sections=n_sections, section_spacing=section_spacing)
