"""Triangle meshes in and out: STL (ASCII or binary) and OBJ readers and writers, no library needed.

:func:`read_mesh` merges the STL triangle soup's corners into shared vertices (closer than 1e-9 of the
mesh's size), fans OBJ polygons, and drops zero-area triangles and coincident opposite pairs; a truncated,
non-numeric or empty file is an ``engine.InputError`` on ``file`` naming the fault. A binary STL is
recognised by its size (84 + 50 bytes per triangle), whatever its header's first word.
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError

MAX_MESH_BYTES = 512 * 2**20
"""Size of a mesh file, bytes (512 MiB)."""
MAX_TRIANGLES = 5_000_000
"""Triangles in one mesh."""

@dataclass(frozen=True)
class Mesh:
    """A triangle mesh: ``vertices`` (n, 3) float, ``faces`` (m, 3) int indices into them."""

    vertices: np.ndarray
    faces: np.ndarray
    source: str = ""


# --- reading ------------------------------------------------------------------------------------

def _bad(path, allowed: str) -> InputError:
    return InputError.single("file", str(path), allowed)


def read_mesh(path) -> Mesh:
    """Triangles of an STL (ASCII or binary) or OBJ file, duplicate vertices merged.

    Raises
    ------
    engine.InputError
        An unknown suffix, a missing, oversized, truncated or non-numeric file, or one without triangles,
        naming the file and the fault.
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in (".stl", ".obj"):
        raise _bad(p, "a mesh file .stl (ASCII or binary) or .obj")
    if not p.is_file():
        raise _bad(p, "an existing .stl or .obj file")
    size = p.stat().st_size
    if size > MAX_MESH_BYTES:
        raise _bad(p, f"a mesh of at most {MAX_MESH_BYTES // 2**20} MiB (this one is {size / 2**20:.0f} MiB)")
    data = p.read_bytes()
    tri = _read_stl(data, p) if suffix == ".stl" else None
    if suffix == ".obj":
        v, f = _read_obj(data, p)
    else:
        v, f = _merge(tri)
    if f.shape[0] == 0:
        raise _bad(p, "a mesh with at least one triangle (none found)")
    if not np.all(np.isfinite(v)):
        raise _bad(p, "finite vertex coordinates (NaN or infinity found)")
    return Mesh(v, f, p.name)


def _read_stl(data: bytes, p: Path) -> np.ndarray:
    """(m, 3, 3) triangle corners of a binary or ASCII STL."""
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if len(data) == 84 + 50 * n:  # the size says binary, whatever the header's first word
            if n > MAX_TRIANGLES:
                raise _bad(p, f"at most {MAX_TRIANGLES:,} triangles (this one has {n:,})")
            rec = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
            return np.frombuffer(data, rec, count=n, offset=84)["v"].astype(float)
    head = data[:512].lstrip().lower()
    if not head.startswith(b"solid"):
        n = struct.unpack_from("<I", data, 80)[0] if len(data) >= 84 else None
        why = (f"its header counts {n:,} triangles, which need {84 + 50 * n:,} bytes, but the file has "
               f"{len(data):,}: truncated or corrupt") if n is not None else f"only {len(data)} bytes"
        raise _bad(p, f"an STL file: binary with 84 + 50 bytes per triangle, or ASCII starting 'solid' ({why})")
    text = data.decode("ascii", errors="replace")
    if "facet" not in text:
        n = struct.unpack_from("<I", data, 80)[0] if len(data) >= 84 else None
        why = (f"; read as binary, its header counts {n:,} triangles, which need {84 + 50 * n:,} bytes, but the "
               f"file has {len(data):,}: truncated or corrupt") if n is not None else ""
        raise _bad(p, f"an ASCII STL with 'facet ... vertex x y z ... endfacet' blocks (none found){why}")
    nums = re.findall(r"^\s*vertex\s+(\S+)\s+(\S+)\s+(\S+)\s*$", text, re.M | re.I)
    n_facets = len(re.findall(r"^\s*facet\b", text, re.M | re.I))
    if len(nums) != 3 * n_facets:
        raise _bad(p, f"an ASCII STL with three 'vertex x y z' lines per facet: {n_facets} facets but "
                      f"{len(nums)} well-formed vertex lines (truncated or corrupt)")
    if n_facets > MAX_TRIANGLES:
        raise _bad(p, f"at most {MAX_TRIANGLES:,} triangles (this one has {n_facets:,})")
    try:
        return np.array(nums, float).reshape(-1, 3, 3)
    except ValueError:
        bad = next(t for t in (c for row in nums for c in row) if not _is_float(t))
        raise _bad(p, f"numbers in the vertex lines ('{bad[:20]}' is not one)") from None


def _is_float(s) -> bool:
    try:
        float(s)
    except ValueError:
        return False
    return True


def _read_obj(data: bytes, p: Path):
    """Vertices and fanned faces of an OBJ (``v`` and ``f`` records; texture/normal indices ignored)."""
    verts, faces = [], []
    for k, raw in enumerate(data.decode("utf-8", errors="replace").splitlines(), start=1):
        parts = raw.split()
        if not parts:
            continue
        if parts[0] == "v":
            try:
                verts.append([float(t) for t in parts[1:4]])
            except ValueError:
                raise _bad(p, f"numbers after 'v' (line {k}: {raw.strip()[:40]!r})") from None
            if len(verts[-1]) != 3:
                raise _bad(p, f"three coordinates after 'v' (line {k})")
        elif parts[0] == "f":
            try:
                idx = [int(t.split("/")[0]) for t in parts[1:]]
            except ValueError:
                raise _bad(p, f"vertex indices after 'f' (line {k}: {raw.strip()[:40]!r})") from None
            if len(idx) < 3:
                raise _bad(p, f"at least three vertices per face (line {k})")
            n = len(verts)
            idx = [i - 1 if i > 0 else n + i for i in idx]  # 1-based; negative: relative to the end
            if any(not 0 <= i < n for i in idx):
                raise _bad(p, f"face indices within the {n} vertices read so far (line {k})")
            faces += [[idx[0], idx[j], idx[j + 1]] for j in range(1, len(idx) - 1)]
            if len(faces) > MAX_TRIANGLES:
                raise _bad(p, f"at most {MAX_TRIANGLES:,} triangles")
    if not faces:
        raise _bad(p, "an OBJ with 'v x y z' and 'f i j k' records (no faces found)")
    v = np.array(verts, float)
    tri = v[np.array(faces, int)]
    return _merge(tri)


def _merge(tri: np.ndarray):
    """Vertices and faces from triangle corners (m, 3, 3): corners closer than 1e-9 of the size merged,
    zero-area triangles dropped."""
    pts = tri.reshape(-1, 3) + 0.0  # + 0.0: -0.0 becomes 0.0
    if pts.size == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), int)
    scale = float(np.max(np.ptp(pts, axis=0))) or 1.0
    key = np.round(pts / (1e-9 * scale)).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    v = pts[first]
    f = inverse.reshape(-1, 3)
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    f = f[keep]
    # a triangle and its reverse on the same corners (a zero-thickness stem or keel where the two halves
    # meet) enclose nothing: both are dropped
    _, inv, counts = np.unique(np.sort(f, axis=1), axis=0, return_inverse=True, return_counts=True)
    inv = inv.reshape(-1)
    pair = counts[inv] == 2
    if np.any(pair):
        order = np.argsort(inv, kind="stable")
        dup = order[pair[order]].reshape(-1, 2)
        a, b = f[dup[:, 0]], f[dup[:, 1]]
        rolled = [np.roll(b[:, ::-1], k, axis=1) for k in range(3)]
        opposite = np.any([np.all(a == r, axis=1) for r in rolled], axis=0)
        drop = np.zeros(len(f), bool)
        drop[dup[opposite].reshape(-1)] = True
        f = f[~drop]
    return v, f


# --- writing (for round trips and exports) --------------------------------------------------------

def write_stl(path, vertices, faces, *, binary=True, name="seasheet") -> Path:
    """Write triangles as a binary (default) or ASCII STL; the facet normals from the corners' order."""
    v = np.asarray(vertices, float)
    tri = v[np.asarray(faces, int)]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    ln = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.divide(n, ln, out=np.zeros_like(n), where=ln > 0)
    path = Path(path)
    if binary:
        rec = np.zeros(len(tri), np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]))
        rec["n"], rec["v"] = n, tri
        path.write_bytes(name.encode("ascii", "replace")[:80].ljust(80, b" ") + struct.pack("<I", len(tri))
                         + rec.tobytes())
    else:
        lines = [f"solid {name}"]
        for nn, t in zip(n, tri):
            lines.append(f"  facet normal {nn[0]:.9e} {nn[1]:.9e} {nn[2]:.9e}\n    outer loop")
            lines += [f"      vertex {c[0]:.12e} {c[1]:.12e} {c[2]:.12e}" for c in t]
            lines.append("    endloop\n  endfacet")
        lines.append(f"endsolid {name}")
        path.write_text("\n".join(lines) + "\n", encoding="ascii")
    return path


def write_obj(path, vertices, faces) -> Path:
    """Write an OBJ with ``v`` and ``f`` (1-based) records."""
    v = np.asarray(vertices, float)
    f = np.asarray(faces, int) + 1
    text = "".join(f"v {a:.12e} {b:.12e} {c:.12e}\n" for a, b, c in v)
    text += "".join(f"f {a} {b} {c}\n" for a, b, c in f)
    path = Path(path)
    path.write_text(text, encoding="ascii")
    return path
