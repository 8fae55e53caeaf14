"""Checks on offset sections: every problem is collected with its field, value and what is allowed."""

from __future__ import annotations

import math

import numpy as np

from ..errors import Problems


def finite_number(v) -> bool:
    """True for a finite real number (int or float, numpy included; bool is not a number here)."""
    return isinstance(v, (int, float, np.floating, np.integer)) and not isinstance(v, bool) and math.isfinite(v)


N_SECTIONS_RANGE = (2, 2000)  # section intervals along the length (seed 001's NX)


def check_n_sections(p: Problems, n, field: str = "n_sections") -> bool:
    """Add a problem unless ``n`` is an even whole number of intervals in :data:`N_SECTIONS_RANGE`.

    Even, because the strip sums integrate along the length by Simpson's rule, which takes the
    intervals in pairs; the message names the nearest valid counts.
    """
    lo, hi = N_SECTIONS_RANGE
    if finite_number(n) and float(n).is_integer() and lo <= n <= hi and int(n) % 2 == 0:
        return True
    near = ""
    if finite_number(n):
        k = min(max(float(n), lo), hi)
        below, above = 2 * math.floor(k / 2), 2 * math.ceil(k / 2)
        cands = sorted({c for c in (below, above) if lo <= c <= hi})
        if cands:
            near = ": nearest " + " or ".join(str(int(c)) for c in cands)
    p.add(field, n, f"an even whole number of intervals from {lo} to {hi} (Simpson's rule along the length "
                    f"takes them in pairs){near}")
    return False


_PAIRS_PER_BLOCK = 1 << 20  # segment pairs tested at once: bounds the memory of the check


def self_intersects(y: np.ndarray, z: np.ndarray):
    """The first pair (i, j) of non-adjacent segments of the polyline (y, z) that cross, or None.

    Vectorised over blocks of segment pairs (at most ``_PAIRS_PER_BLOCK`` at once, so the memory is
    bounded for any number of points); pairs whose bounding boxes do not overlap are skipped before
    the orientation test.
    """
    p = np.stack([y, z], axis=1)
    a, b = p[:-1], p[1:]  # segments: (n_seg, 2)
    n = a.shape[0]
    if n < 3:
        return None
    lo, hi = np.minimum(a, b), np.maximum(a, b)  # bounding boxes: (n_seg, 2)
    scale = max(float(np.ptp(y)), float(np.ptp(z)), 1e-300)
    eps = 1e-12 * scale * scale  # orientation areas below this count as collinear

    def orient(P, Q, R):
        return (Q[:, 0] - P[:, 0]) * (R[:, 1] - P[:, 1]) - (Q[:, 1] - P[:, 1]) * (R[:, 0] - P[:, 0])

    rows = max(1, _PAIRS_PER_BLOCK // n)
    for i0 in range(0, n - 2, rows):
        i1 = min(n - 2, i0 + rows)
        ii, jj = np.meshgrid(np.arange(i0, i1), np.arange(n), indexing="ij")  # (rows, n)
        keep = jj >= ii + 2  # non-adjacent pairs, each once
        i, j = ii[keep], jj[keep]
        near = np.all((lo[i] <= hi[j] + eps) & (lo[j] <= hi[i] + eps), axis=1)
        i, j = i[near], j[near]
        if i.size == 0:
            continue
        A, Bp, C, D = a[i], b[i], a[j], b[j]
        s1, s2, s3, s4 = (np.where(np.abs(o) < eps, 0.0, np.sign(o))
                          for o in (orient(A, Bp, C), orient(A, Bp, D), orient(C, D, A), orient(C, D, Bp)))
        hit = np.nonzero((s1 * s2 < 0) & (s3 * s4 < 0))[0]
        if hit.size:
            return int(i[hit[0]]), int(j[hit[0]])
    return None


def check_section(p: Problems, label: str, y: np.ndarray, z: np.ndarray, breadth_scale: float) -> bool:
    """Basic checks of one raw section (y half-breadth, z above base, keel first). True when usable."""
    ok = True
    if y.size < 2:
        p.add(f"{label}", int(y.size), "a section needs at least 2 points")
        return False
    bad = ~np.isfinite(y) | ~np.isfinite(z)
    if bad.any():
        k = int(np.argmax(bad))
        p.add(f"{label}: point {k}", (float(y[k]), float(z[k])), "finite numbers (no NaN or blank)")
        return False
    big = np.maximum(np.abs(y), np.abs(z)) > 1e5
    if big.any():
        k = int(np.argmax(big))
        p.add(f"{label}: point {k}", (float(y[k]), float(z[k])), "coordinates within ±1e5 m")
        return False
    if np.any(y < 0):
        k = int(np.argmax(y < 0))
        p.add(f"{label}: y", float(y[k]), "half-breadths y ≥ 0 (starboard half)")
        ok = False
    if y[0] > 1e-6 * breadth_scale:
        p.add(f"{label}: keel", (float(y[0]), float(z[0])),
              "an open section: the lowest point must lie on the centre plane (y = 0)")
        ok = False
    cross = self_intersects(y, z) if ok else None
    if cross is not None:
        p.add(f"{label}", f"segments {cross[0]}-{cross[0] + 1} and {cross[1]}-{cross[1] + 1} cross",
              "a section contour that does not cross itself")
        ok = False
    return ok
