"""Hulls from offset tables (CSV, XLSX) in two layouts, cut at the draught and fitted between sections.

Layouts (``#`` lines are comments; ``Lpp=…``, ``T=…`` in them are read as metadata):

* **points**: a header naming columns ``x``, ``y``, ``z`` (``x_m``, ``y_m``, ``z_m`` accepted) and
  optionally ``station``; one row per point, sections in any order of points (keel first or last).
  A section must start on the centre plane (y = 0) at its keel: otherwise it is open (an error).
* **grid** (stations × waterlines): the header's first cell is a label, the others the waterline
  heights z (m above base); each row holds x and the half-breadths at those heights. A flat bottom
  (y > 0 at the lowest waterline) is closed to the centre plane; leading zero half-breadths mark a
  rising keel; trailing blank cells mean "no data above".

Offsets give z above the base line; the hull uses seed 001's axes (x forward from midship, z down from
the waterline at the draught). Each section is cut at the waterline (the crossing interpolated), only
the submerged part is kept, resampled to ``_M`` points by arc length. Between stations the contour is
a PCHIP interpolant along x at equal fractions of the arc length; n_x on a panel is the x-component
of the normal r_x × r_s of that surface (r_x from the interpolant's x-derivative, r_s along the panel).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from .. import limits
from ..errors import InputError, Problems
from .analytic import Shape
from .offsets_files import _parse_grid, comment_metadata, parse_table, read_rows
from .spacing import interp_at, resample_polyline
from .validate import check_section, finite_number

_M = 101  # points per resampled native section


def PchipInterpolator(*args, **kwargs):  # noqa: N802  (the scipy class's name, imported on first use)
    """scipy.interpolate.PchipInterpolator, imported when an offsets hull is built (scipy.interpolate
    costs about 0.5 s to import; an analytic hull never needs it)."""
    from scipy.interpolate import PchipInterpolator as pchip

    return pchip(*args, **kwargs)


# --- geometry --------------------------------------------------------------------------------------

def _cut(y, z, T):
    """Submerged part of a keel-first section (z above base) at the waterline z = T.

    Returns (y, depth) keel -> waterline, or ``None`` when the keel is at or above the waterline, or
    ``"short"`` when the data end below the waterline; and whether the contour dips below again above
    the cut.
    """
    if z[0] >= T:
        return None, False
    above = np.nonzero(z >= T)[0]
    if above.size == 0:
        return "short", False
    k = int(above[0])
    w = (T - z[k - 1]) / (z[k] - z[k - 1])
    yc = np.append(y[:k], y[k - 1] + w * (y[k] - y[k - 1]))
    zc = np.append(z[:k], T)
    keep = np.concatenate([[True], np.hypot(np.diff(yc), np.diff(zc)) > 0])
    yc, zc = yc[keep], zc[keep]
    return (yc, T - zc), bool(np.any(z[k:] < T))


def _polygon_props(y, zd):
    """Half-section area and ∫z dA of the polygon keel -> waterline -> (0, 0) -> keel (z down)."""
    Y = np.append(y, 0.0)
    Z = np.append(zd, 0.0)
    Yn, Zn = np.roll(Y, -1), np.roll(Z, -1)  # the next vertex, closing the polygon
    cross = Y * Zn - Yn * Z
    area = 0.5 * np.sum(cross)
    mz = np.sum((Z + Zn) * cross) / 6.0
    return abs(area), (mz if area >= 0 else -mz)


# A note starting so says the hull is likely bow-to-stern reversed (engine.hull.reversed_note finds it).
REVERSED_NOTE_START = "this hull looks reversed (bow and stern swapped)"


def reversed_note(hull) -> str | None:
    """The hull's reversal warning (a note starting with ``REVERSED_NOTE_START``), or None."""
    return next((n for n in (getattr(hull, "notes", None) or ()) if str(n).startswith(REVERSED_NOTE_START)), None)


def _end_kind(c, T) -> str | None:
    """'bulb', 'transom' or None for an immersed end section ``c`` = (y, depth), keel → waterline.

    A bulb is widest deep down: its greatest half-breadth is at least twice the waterline's and lies in
    the lower half of the draught. A transom is shallow and widest at the waterline: its keel is less
    than half the draught deep.
    """
    y, dep = np.asarray(c[0], float), np.asarray(c[1], float)
    i = int(np.argmax(y))
    if y[i] >= 2.0 * y[-1] and dep[i] >= 0.5 * T and y[i] > 0:
        return "bulb"
    if dep.max() < 0.5 * T and y[-1] >= 0.95 * y[i]:
        return "transom"
    return None


def _reversed_note(xs, secs, half_area, labels, T, x_positive, integrals) -> str | None:
    """The reversal warning when a bulb sits at the aft end or a transom at the forward end (and the other
    end does not say the opposite), with the LCB (``integrals()['lcb']``) for the reader; None otherwise."""
    amax = half_area.max()
    kinds = [(_end_kind(secs[i], T) if secs[i] is not None and half_area[i] > 1e-3 * amax else None) for i in (0, -1)]
    aft, fwd = kinds
    why = []
    if aft == "bulb" and fwd != "bulb":
        y, dep = secs[0]
        k = int(np.argmax(y))
        why.append(f"a bulb-shaped section at the aft end (station {labels[0]}, x = {xs[0]:.6g} m: half-breadth "
                   f"{y[k]:.3g} m at {dep[k]:.3g} m below the waterline against {y[-1]:.3g} m at the waterline)")
    if fwd == "transom" and aft != "transom":
        why.append(f"a shallow transom-like section at the forward end (station {labels[1]}, x = {xs[-1]:.6g} m, "
                   f"{secs[-1][1].max():.3g} m deep)")
    if not why:
        return None
    with np.errstate(invalid="ignore", divide="ignore"):  # a degenerate table (no waterplane) is refused later
        lcb = float(integrals()["lcb"])  # the hydrostatics' LCB
    text = f"{REVERSED_NOTE_START}: {' and '.join(why)}"
    if np.isfinite(lcb):
        text += f"; the LCB is {abs(lcb):.3g} m {'forward' if lcb >= 0 else 'aft'} of midship"
    if x_positive in ("forward", "aft"):
        other = "aft" if x_positive == "forward" else "forward"
        text += (f". The table was read with x positive {x_positive}; if its x is positive {other}, read it with "
                 f"x_positive='{other}' (--x-positive {other} in seasheet run; the GUI asks on import)")
    return text


class OffsetShape(Shape):
    """A hull from sections of (y, z) points (z above base), cut at ``draft``; see the module docstring."""

    kind = "offsets"

    def __init__(self, sections, draft, L, *, source="", notes=(), x_positive=None):
        """``sections``: list of (label, x, y, z) with x forward from midship, z above base (m);
        ``x_positive``: how the table's x was read, for the advice of a reversal warning (None: not a table)."""
        p = Problems()
        if not (finite_number(draft) and draft > 0):
            p.add("draft", draft, "a draught > 0 m (above the base line)")
        if not (finite_number(L) and 0 < L <= 1e4):
            p.add("L", L, "a length between perpendiculars > 0 m and ≤ 1e4 m")
        if finite_number(draft) and draft > 1e5:
            p.add("draft", draft, "a draught ≤ 1e5 m")
        p.raise_if_any()
        self.raw = [(str(lab), float(x), np.asarray(y, float), np.asarray(z, float)) for lab, x, y, z in sections]
        self.L, self.d, self.source = float(L), float(draft), str(source)
        notes = list(notes)
        T = self.d
        ys = [y[np.isfinite(y)] for _, _, y, _ in self.raw]
        scale = max([float(np.max(np.abs(v))) for v in ys if v.size] + [1e-3 * self.L])
        usable = []
        for lab, x, y, z in self.raw:
            label = f"station {lab}"
            if not (math.isfinite(x) and abs(x) <= 1e5):
                p.add(f"{label}: x", x, "a finite station position in m (within ±1e5 m)")
                continue
            if y.shape != z.shape or y.ndim != 1:
                p.add(label, (y.shape, z.shape), "as many y values as z values")
                continue
            if y.size > limits.MAX_POINTS_PER_SECTION:
                p.add(label, f"{y.size} points", f"at most {limits.MAX_POINTS_PER_SECTION} points per section "
                      "(engine/limits.py; resample the section)")
                continue
            if y.size >= 2 and np.all(np.isfinite(z)) and z[0] > z[-1]:
                y, z = y[::-1], z[::-1]
            if y.size:  # drop repeated consecutive points (NaN points are kept for the check)
                with np.errstate(invalid="ignore"):
                    step = np.hypot(np.diff(y), np.diff(z))
                keep = np.concatenate([[True], ~(step == 0)])
                y, z = y[keep], z[keep]
            if check_section(p, label, y, z, scale):
                usable.append((lab, x, y, z))
        if len(self.raw) < 2:
            p.add("sections", len(self.raw), "at least 2 stations")
        if len(self.raw) > limits.MAX_STATIONS:
            p.add("sections", len(self.raw), f"at most {limits.MAX_STATIONS} stations (engine/limits.py)")
        placed = sorted((x, lab) for lab, x, _, _ in self.raw if math.isfinite(x) and abs(x) <= 1e5)
        for (xa, la), (xb, lb) in zip(placed[:-1], placed[1:]):
            if xb - xa <= 1e-9 * self.L:
                p.add(f"station {la}, station {lb}: x", xa, "distinct station positions (a station is repeated)")
        usable.sort(key=lambda s: s[1])
        # cut at the waterline
        cut = []
        for lab, x, y, z in usable:
            c, dips = _cut(y, z, T)
            if isinstance(c, str):
                p.add(f"station {lab}: draft", T, f"a draught within the data (this section ends at z = {z.max():.6g} m)")
                continue
            if dips:
                notes.append(f"station {lab}: the contour comes back below the waterline above the cut; that part is ignored")
            cut.append((lab, x, c, float(z[0])))
        p.raise_if_any()
        wet = [c[2] is not None for c in cut]
        if not any(wet):
            raise InputError.single("draft", T, "a draught above the keel of at least one section")
        i0, i1 = wet.index(True), len(wet) - 1 - wet[::-1].index(True)
        for lab, _x, c, keel in cut[i0:i1 + 1]:
            if c is None:
                p.add(f"station {lab}: draft", T,
                      f"an interior section with a submerged part (its keel is at z = {keel:.6g} m above base)")
        p.raise_if_any()
        xs, secs = [], []

        def dry_end(dry, wetc):
            # the keel line meets the waterline between a dry end station and its wet neighbour
            (_, xd, _, kd), (_, xw, _, kw) = dry, wetc
            return xw + (xd - xw) * (T - kw) / (kd - kw)

        if i0 > 0:
            xs.append(dry_end(cut[i0 - 1], cut[i0]))
            secs.append(None)
            notes.append(f"stations aft of {cut[i0][0]} are dry at this draught; the hull ends at x = {xs[-1]:.6g} m")
        for _lab, x, c, _ in cut[i0:i1 + 1]:
            xs.append(x)
            secs.append(c)
        if i1 < len(cut) - 1:
            xs.append(dry_end(cut[i1 + 1], cut[i1]))
            secs.append(None)
            notes.append(f"stations forward of {cut[i1][0]} are dry at this draught; the hull ends at x = {xs[-1]:.6g} m")
        xs = np.asarray(xs)
        if len(xs) < 2 or np.any(np.diff(xs) <= 0):
            raise InputError.single("sections", len(xs), "at least 2 stations with distinct positions")
        # resample every section to _M points at equal arc-length fractions
        t = np.linspace(0.0, 1.0, _M)
        Y = np.zeros((len(xs), _M))
        Z = np.zeros((len(xs), _M))
        half_area = np.zeros(len(xs))
        mz = np.zeros(len(xs))
        for i, c in enumerate(secs):
            if c is None:
                continue
            yy, zz, _ = resample_polyline(c[0][None, :], c[1][None, :], t)
            Y[i], Z[i] = yy[0], zz[0]
            half_area[i], mz[i] = _polygon_props(*c)
        if not half_area.max() > 0:
            raise InputError.single("file" if self.source else "sections", self.source or len(xs),
                                    f"sections with a submerged area: every section has zero area at the draught "
                                    f"{T:.6g} m (all half-breadths zero?)")
        Z[:, -1] = 0.0
        Y[:, 0] = 0.0
        self.x_stations = xs
        self.x_aft, self.x_fwd = float(xs[0]), float(xs[-1])
        self._Y = PchipInterpolator(xs, Y, axis=0)  # (n_st, M) along x
        self._Z = PchipInterpolator(xs, Z, axis=0)
        self._dY, self._dZ = self._Y.derivative(), self._Z.derivative()
        self._half_area, self._mz, self._b = half_area, mz, Y[:, -1].copy()
        amax = half_area.max()
        for end, i in (("aft", 0), ("forward", -1)):
            if half_area[i] > 1e-3 * amax:
                lab = cut[i0 if i == 0 else i1][0]
                kind = "transom stern" if end == "aft" else "immersed bow section (e.g. a bulb cut at the last station)"
                notes.append(f"{kind} at the {end} end (station {lab}, x = {xs[i]:.6g} m): immersed area "
                             f"{2 * half_area[i]:.4g} m², not a strip section "
                             "(end wall: StripOptions.end_terms, docs/strip.md 'Ends')")
        labels = (cut[i0][0] if i0 == 0 else None, cut[i1][0] if i1 == len(cut) - 1 else None)
        rev = _reversed_note(xs, secs, half_area, labels, T, x_positive, self.integrals)
        if rev:
            notes.insert(0, rev)  # first: it changes how every other note and result reads
        self.notes = tuple(notes)

    def _contours(self, x):
        x = np.clip(np.asarray(x, float), self.x_aft, self.x_fwd)
        return self._Y(x), self._Z(x), self._dY(x), self._dZ(x)  # each (n_sec, M)

    def sections(self, x, n_panels, spacing):
        from .spacing import fractions

        Yf, Zf, dY, dZ = self._contours(x)
        Yf = np.clip(Yf, 0.0, None)
        t = fractions(n_panels, spacing)
        y, z, u = resample_polyline(Yf, Zf, t)  # (n_sec, N+1)
        y[:, 0], z[:, -1] = 0.0, 0.0
        um = 0.5 * (u[:, 1:] + u[:, :-1])  # (n_sec, N) midpoints in point-index units
        yx, zx = interp_at(dY, um), interp_at(dZ, um)  # r_x = (1, y_x, z_x)
        dy, dz = np.diff(y, axis=1), np.diff(z, axis=1)  # r_s along the panel
        n1, n2, n3 = yx * dz - zx * dy, -dz, dy  # r_x × r_s (outward on the starboard half)
        norm = np.sqrt(n1**2 + n2**2 + n3**2)
        with np.errstate(invalid="ignore", divide="ignore"):
            nx = np.where(norm > 0, n1 / norm, 0.0)
        half = 0.5 * np.abs(np.sum(y[:, :-1] * z[:, 1:] - y[:, 1:] * z[:, :-1], axis=1))
        degenerate = half <= 1e-10 * self.L * self.d
        return y, z, nx, degenerate

    def integrals(self):
        xs = self.x_stations
        xf = np.linspace(self.x_aft, self.x_fwd, 4001)
        A = 2.0 * PchipInterpolator(xs, self._half_area)(xf)  # full section area
        Mz = 2.0 * PchipInterpolator(xs, self._mz)(xf)
        b = np.clip(PchipInterpolator(xs, self._b)(xf), 0.0, None)
        V = np.trapezoid(A, xf)
        aw = 2.0 * np.trapezoid(b, xf)
        return {
            "volume": V, "lcb": np.trapezoid(xf * A, xf) / V, "ob": np.trapezoid(Mz, xf) / V,
            "aw": aw, "lcf": 2.0 * np.trapezoid(xf * b, xf) / aw,
            "it": (2.0 / 3.0) * np.trapezoid(b**3, xf), "il_o": 2.0 * np.trapezoid(xf**2 * b, xf),
            "am": 2.0 * float(PchipInterpolator(xs, self._half_area)(np.clip(0.0, self.x_aft, self.x_fwd))),
            "bwl": 2.0 * float(b.max()),
        }

    def station_properties(self) -> dict[str, np.ndarray]:
        """Native stations after the cut: x, full area, waterline half-breadth (for checks and plots)."""
        return {"x": self.x_stations.copy(), "area": 2.0 * self._half_area, "half_breadth": self._b.copy()}

    def to_dict(self):
        return {"kind": self.kind, "L": self.L, "draft": self.d, "source": self.source,
                "sections": [{"station": lab, "x": x, "y": y.tolist(), "z": z.tolist()} for lab, x, y, z in self.raw]}


# --- tables ----------------------------------------------------------------------------------------

def _check_axes(x_positive, x_origin) -> None:
    p = Problems()
    if x_positive not in ("forward", "aft"):
        p.add("x_positive", x_positive, "'forward' or 'aft'")
    if x_origin not in ("midship", "ap", "fp"):
        p.add("x_origin", x_origin, "'midship' (x from L/2), 'ap' or 'fp' (x from a perpendicular)")
    p.raise_if_any()


def load_offsets(path, *, draft=None, L=None, x_positive="forward", x_origin="midship"):
    """An :class:`OffsetShape` from a CSV/XLSX table (see the module docstring for the layouts)."""
    path = Path(path)
    _check_axes(x_positive, x_origin)
    rows, comments = read_rows(path)
    meta = comment_metadata(comments)
    p = Problems()
    layout, secs = parse_table(rows, p)
    notes = []
    if x_positive == "forward" and any(re.search(r"positive\s+aft", c, re.I) for c in comments):
        notes.append("the file's header says x is positive aft, but x_positive='forward' was used")
    return _shape(secs, p, layout=layout, source=path.name, draft=draft, L=L, x_positive=x_positive,
                  x_origin=x_origin, meta=meta, notes=notes)


def _shape(secs, p: Problems, *, layout, source, draft, L, x_positive, x_origin, meta=None, notes=()):
    """The readers' common tail: parsed sections (label, x, y, z) in the given axes -> OffsetShape.

    Applies the x direction and origin, takes ``draft`` and ``L`` from the keywords or else the table's
    header ``meta`` (L: else the extent of the stations), and reports the parse problems ``p`` together
    with the geometry's.
    """
    notes = list(notes)
    where = "the file" if meta is not None else "the data"
    meta = meta or {}
    sign = 1.0 if x_positive == "forward" else -1.0
    secs = [(lab, sign * x, y, z) for lab, x, y, z in secs]
    for key, given, unit in (("T", draft, "draft"), ("L", L, "L")):
        if given is not None and key in meta and not (finite_number(given) and math.isclose(given, meta[key])):
            notes.append(f"{unit} = {given!r} m given overrides the file's {key}= {meta[key]:.6g} m")
    if draft is None:
        draft = meta.get("T")
        if draft is None:
            p.add("draft", None, f"a draught in m (not in {where}: pass draft=...)")
    if L is None:
        L = meta.get("L")
        if L is None and secs:
            xs = [x for _, x, _, _ in secs]
            L = max(xs) - min(xs)
            notes.append(f"L not in {where}: L = extent of the stations = {L:.6g} m")
    if draft is None:
        p.raise_if_any()
    if not p:  # with rows already refused, the span says nothing more
        _check_span(secs, L, "Lpp= header" if "L" in meta and L == meta["L"] else "L", p)
    if x_origin != "midship" and finite_number(L):
        shift = -0.5 * L if x_origin == "ap" else 0.5 * L
        secs = [(lab, x + shift, y, z) for lab, x, y, z in secs]
    notes.insert(0, f"offsets ({layout} layout) from {source}")
    try:
        shape = OffsetShape(secs, draft, L, source=source, notes=notes, x_positive=x_positive)
    except InputError as exc:  # report the table's problems and the geometry's together
        if not p:
            raise
        p.items.extend(exc.problems)
    p.raise_if_any()
    return shape


def _memory_sections(sections, p: Problems) -> list:
    """(label, x, y, z) per station from ``[(x, y, z)]`` or ``[(label, x, y, z)]`` (labels: 1, 2, …)."""
    out = []
    try:
        items = list(sections)
    except TypeError:
        p.add("sections", sections, "a list of (x, y, z) or (station, x, y, z) per station")
        return out
    for i, s in enumerate(items):
        try:
            parts = tuple(s)
            lab, x, y, z = parts if len(parts) == 4 else (i + 1,) + parts
            out.append((str(lab), float(x), np.asarray(y, float).reshape(-1), np.asarray(z, float).reshape(-1)))
        except (TypeError, ValueError) as exc:
            p.add(f"sections[{i}]", repr(s)[:80], f"(x, y, z) or (station, x, y, z): x a number, y and z "
                  f"arrays of numbers ({exc})")
    return out


def _memory_grid(grid, p: Problems) -> list:
    """Table rows of the grid layout from ``(x (n_x,), z (n_z,), y (n_x, n_z))``, NaN for "no data above"."""
    try:
        x, z, y = grid
        x, z = np.asarray(x, float).reshape(-1), np.asarray(z, float).reshape(-1)
        y = np.asarray(y, float).reshape(len(x), len(z))
    except (TypeError, ValueError) as exc:
        p.add("grid", repr(grid)[:80], f"(x (n_x,), z (n_z,), y (n_x, n_z)) arrays of numbers ({exc})")
        return []
    rows = [["x"] + [float(v) for v in z]]
    rows += [[float(xi)] + ["" if np.isnan(v) else float(v) for v in yi] for xi, yi in zip(x, y)]
    return _parse_grid(rows, p)


def offsets_shape(sections=None, *, grid=None, draft=None, L=None, x_positive="forward", x_origin="midship",
                  source="memory"):
    """An :class:`OffsetShape` from offsets in memory, through the same parsing and fit as the files.

    ``sections``: per station ``(x, y, z)`` or ``(station, x, y, z)`` with y the half-breadths and z the
    heights above base of its points (the points layout, what :func:`parse_table` gives for a file);
    or ``grid = (x, z, y)``: stations x (n_x,), waterline heights z (n_z,) and half-breadths y
    (n_x, n_z), NaN meaning "no data above" (the grid layout, closed and trimmed as a file's is).
    ``draft`` is required (no header to read it from); ``L`` defaults to the extent of the stations.
    """
    _check_axes(x_positive, x_origin)
    p = Problems()
    if (sections is None) == (grid is None):
        raise InputError.single("sections", "both" if grid is not None else None,
                                "either sections (points layout) or grid (stations × waterlines), one of them")
    if grid is not None:
        layout, secs = "grid", _memory_grid(grid, p)
    else:
        layout, secs = "points", _memory_sections(sections, p)
    return _shape(secs, p, layout=layout, source=source, draft=draft, L=L, x_positive=x_positive,
                  x_origin=x_origin)


SPAN_MIN, SPAN_MAX = 0.75, 1.5  # the stations' span over L accepted (S-175: 176.66 m over 175 m)


def _check_span(secs, L, where: str, p: Problems) -> None:
    """The stations must cover about L: a span well short of it means rows are missing (a cut file, a
    stale XLSX size header) or L is wrong; far beyond it, L is too small (a unit slip)."""
    xs = [x for _, x, _, _ in secs if math.isfinite(x)]
    if len(xs) < 2 or not (finite_number(L) and L > 0):
        return
    span = max(xs) - min(xs)
    if not SPAN_MIN * L <= span <= SPAN_MAX * L:
        p.add("L", float(L), f"a length between perpendiculars the stations cover: they span {span:.6g} m "
              f"(x {min(xs):.6g} to {max(xs):.6g} m), {span / L:.3g} × L, outside {SPAN_MIN:g}-{SPAN_MAX:g} × L; "
              f"{'rows are missing (a cut file?) or ' if span < L else ''}L is wrong (from the {where}; "
              "give --length / L=)")


# --- hulls -----------------------------------------------------------------------------------------

RESOURCES = Path(__file__).resolve().parents[2] / "resources"


def s175_path() -> Path:
    """The S-175 offsets shipped in resources/ (a copy of shared/data/s175_offsets.csv)."""
    return RESOURCES / "s175_offsets.csv"


def s175_hull():
    """ITTC S-175 at its design draught 9.5 m with the source project's mass properties.

    source: shared/data/README.md (MSS ShipX S-175): KG 9.55 m, k_xx 8.331 m, k_yy = k_zz 42.0 m,
    ρ 1025 kg/m³; LCG = LCB (level trim).
    """
    from .. import constants
    from .hull import Hull

    shape = load_offsets(s175_path(), draft=9.5, x_positive="aft")
    return Hull(shape, name="s175", rho=constants.RHO_SEA, KG=9.55, kxx=8.331, kyy=42.0, kzz=42.0,
                n_sections=40)
