"""A quadrilateral panel mesh of the hull's wetted surface, from the same Hull the strip method uses.

Axes are SeaSheet's (seed 001: x forward from midship, y starboard, z down from the waterline); only the
starboard half is stored (port/starboard symmetry). Three parts, each a set of quadrilaterals whose
vertices run so that the normal (a × b over the diagonals) points out of the hull into the water:

- the hull: stations ``hull.with_sections(n_length)`` × nodes ``panels(n_girth)`` keel → waterline, one
  quadrilateral between neighbouring stations and neighbouring nodes (a quadrilateral with two vertices in
  one point, at a zero-breadth end or on the keel, is a triangle);
- flat end walls where an end station has immersed area (a transom, a bulb cut at the last station):
  horizontal strips between the section's nodes and the centre plane, each cut in ``n_lid`` across;
- the lid on the waterplane z = 0 inside the waterline (``n_lid`` across the half breadth per station
  interval), for the removal of irregular frequencies; no degree of freedom lives on it.

:func:`mesh_hydrostatics` integrates the hull part alone by the divergence theorem (the waterplane closes
it at z = 0, where every integrand vanishes), so it checks the mesh against ``Hull.hydrostatics()``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from ..errors import Problems
from ..hull.validate import finite_number


@dataclass(frozen=True)
class MeshSpec:
    """How finely the 3D mesh is cut: panels per half hull = ``n_length × n_girth`` (+ walls, + lid)."""

    n_length: int = 40
    """Station intervals along the length (even, 4 to 400)."""
    n_girth: int = 12
    """Panels per half section, keel to waterline (2 to 100)."""
    n_lid: int = 4
    """Lid panels across the half breadth per station interval (0: no lid, irregular frequencies stay)."""
    spacing: str = "cosine"
    """Station spacing along the length: 'uniform' or 'cosine' (finer at the bow and stern)."""

    def __post_init__(self):
        p = Problems()
        for name, lo, hi in (("n_length", 4, 400), ("n_girth", 2, 100), ("n_lid", 0, 100)):
            v = getattr(self, name)
            if not (finite_number(v) and float(v).is_integer() and lo <= v <= hi):
                p.add(name, v, f"a whole number from {lo} to {hi}")
        if finite_number(self.n_length) and int(self.n_length) % 2:
            p.add("n_length", self.n_length, "an even number (Simpson's rule on the hull's stations)")
        if self.spacing not in ("uniform", "cosine"):
            p.add("spacing", self.spacing, "'uniform' or 'cosine'")
        p.raise_if_any()

    def scaled(self, factor: float) -> MeshSpec:
        """The spec with its panel counts scaled by ``factor`` (the convergence study's steps)."""
        n = max(4, 2 * round(self.n_length * factor / 2))
        return MeshSpec(n, max(2, round(self.n_girth * factor)), max(0, round(self.n_lid * factor)) if self.n_lid else 0,
                        self.spacing)


DEFAULT_SPEC = MeshSpec()
"""The default mesh: A33 and B33 within 2 % of the next finer mesh on the S-175 and the Wigley (docs/3d.md)."""


@dataclass(frozen=True, eq=False)
class HullMesh:
    """The starboard half of the mesh in SeaSheet's axes: vertices (n_v, 3) m, quadrilaterals as vertex
    indices (n_f, 4) with outward normals; ``kind`` (n_f,) 0 hull, 1 end wall, 2 lid."""

    vertices: np.ndarray
    faces: np.ndarray
    kind: np.ndarray
    spec: MeshSpec

    @property
    def n_hull(self) -> int:
        """Panels on the wetted surface of the half hull (hull and end walls)."""
        return int(np.count_nonzero(self.kind < 2))

    @property
    def n_lid(self) -> int:
        """Panels on the half lid."""
        return int(np.count_nonzero(self.kind == 2))

    @property
    def n_panels(self) -> int:
        """All panels of the half mesh (what the solver's matrices are sized by)."""
        return int(self.faces.shape[0])

    def part(self, which: str):
        """(vertices, faces) of 'hull' (hull and end walls) or 'lid'."""
        mask = self.kind < 2 if which == "hull" else self.kind == 2
        return self.vertices, self.faces[mask]

    def digest(self) -> str:
        """SHA-256 of the vertices and faces: the mesh's identity for the cache."""
        h = hashlib.sha256()
        for a in (self.vertices, self.faces, self.kind):
            h.update(np.ascontiguousarray(a).tobytes())
        return h.hexdigest()


def _grid_quads(index: np.ndarray) -> np.ndarray:
    """Quadrilaterals of a (n_i, n_j) grid of vertex indices: (i, j), (i+1, j), (i+1, j+1), (i, j+1); (n, 4)."""
    a, b = index[:-1, :-1], index[1:, :-1]
    c, d = index[1:, 1:], index[:-1, 1:]
    return np.stack([a, b, c, d], -1).reshape(-1, 4)


def build_mesh(hull, spec: MeshSpec | None = None) -> HullMesh:
    """The half mesh of ``hull`` (module docstring): hull panels, end walls, lid.

    Parameters
    ----------
    hull : engine.Hull
        The hull; its shape is re-cut at ``spec.n_length`` stations (its own ``n_sections`` is untouched).
    spec : MeshSpec, optional
        Panel counts (:data:`DEFAULT_SPEC` when None).

    Returns
    -------
    HullMesh
    """
    spec = DEFAULT_SPEC if spec is None else spec
    ps = hull.with_sections(spec.n_length, spec.spacing).panels(spec.n_girth, "uniform")
    return mesh_from_sections(ps.x, ps.y, ps.z, ps.degenerate, spec)


def mesh_from_sections(x, y, z, degenerate, spec: MeshSpec) -> HullMesh:
    """The half mesh through given sections: stations ``x`` (n_st,) aft → fore, nodes ``y``, ``z``
    (n_st, n_node) keel → waterline (starboard, z down), ``degenerate`` (n_st,) for stations without area."""
    x, y, z = np.asarray(x, float), np.asarray(y, float), np.asarray(z, float)
    ps_degenerate = np.asarray(degenerate, bool)
    n_st, n_node = y.shape
    verts = [np.stack([np.broadcast_to(x[:, None], y.shape), y, z], -1).reshape(-1, 3)]
    idx = np.arange(n_st * n_node).reshape(n_st, n_node)
    # stations run aft → fore, nodes keel → waterline: (i,j),(i+1,j),(i+1,j+1),(i,j+1) turns outward
    # to starboard below the waterline (tests/test_panel3d_mesh.py checks the volume's sign)
    faces, kinds = [_grid_quads(idx)], [0]
    base = n_st * n_node
    deg = ps_degenerate
    m = max(spec.n_lid, 1)
    t = np.linspace(0.0, 1.0, m + 1)
    for i, sign in ((0, -1.0), (n_st - 1, 1.0)):
        if deg[i]:
            continue
        # end wall: rows at the section's node depths, from the centre plane to the contour
        wy = y[i][:, None] * t[None, :]  # (n_node, m+1)
        wz = np.broadcast_to(z[i][:, None], wy.shape)
        wv = np.stack([np.full(wy.shape, x[i]), wy, wz], -1).reshape(-1, 3)
        widx = base + np.arange(wv.shape[0]).reshape(wy.shape)
        q = _grid_quads(widx)  # this order turns the normal to +x: kept at the bow, reversed at the stern
        faces.append(q if sign > 0 else q[:, ::-1])
        kinds.append(1)
        verts.append(wv)
        base += wv.shape[0]
    if spec.n_lid:
        b = y[:, -1]  # waterline half breadth per station
        ly = b[:, None] * t[None, :]  # (n_st, m+1)
        lv = np.stack([np.broadcast_to(x[:, None], ly.shape), ly, np.zeros(ly.shape)], -1).reshape(-1, 3)
        lidx = base + np.arange(lv.shape[0]).reshape(ly.shape)
        faces.append(_grid_quads(lidx))  # normal +z (down, into the hull's interior water): as Capytaine wants
        kinds.append(2)
        verts.append(lv)
    fa = [np.asarray(f, np.int64) for f in faces]
    kind = np.concatenate([np.full(f.shape[0], k, np.int8) for f, k in zip(fa, kinds)])
    V = np.concatenate(verts)
    F = np.concatenate(fa)
    area = _areas(V, F)
    keep = area > 1e-12 * max(float(area.max()), 1e-300)  # drop panels of zero area (both ends in one point)
    out = HullMesh(np.ascontiguousarray(V), np.ascontiguousarray(F[keep]), kind[keep], spec)
    for a in (out.vertices, out.faces, out.kind):
        a.flags.writeable = False
    return out


def _triangles(V: np.ndarray, F: np.ndarray):
    """Each quadrilateral as two triangles (0,1,2), (0,2,3): vertices (n_f, 2, 3, 3)."""
    P = V[F]  # (n_f, 4, 3)
    return np.stack([P[:, [0, 1, 2]], P[:, [0, 2, 3]]], 1)


def _areas(V, F) -> np.ndarray:
    T = _triangles(V, F)
    cr = np.cross(T[..., 1, :] - T[..., 0, :], T[..., 2, :] - T[..., 0, :])  # (n_f, 2, 3)
    return 0.5 * np.linalg.norm(cr, axis=-1).sum(-1)


def surface_integrals(V: np.ndarray, F: np.ndarray, funcs) -> np.ndarray:
    """∬ f(x, y, z) n dS over the faceted quadrilaterals for each f of ``funcs`` (callables on (…, 3)
    points): (n_f, 3) vectors. Exact for f of degree ≤ 2 (the edge-midpoint rule on each triangle)."""
    T = _triangles(V, F)  # (n_f, 2, 3, 3)
    nA = 0.5 * np.cross(T[..., 1, :] - T[..., 0, :], T[..., 2, :] - T[..., 0, :])  # (n_f, 2, 3): n dA
    mids = 0.5 * (T + np.roll(T, -1, axis=-2))  # (n_f, 2, 3 points, 3)
    out = []
    for f in funcs:
        fm = f(mids).mean(-1)  # (n_f, 2)
        out.append(np.einsum("ft,ftk->k", fm, nA))
    return np.array(out)


def mesh_hydrostatics(mesh: HullMesh) -> dict:
    """Volume, waterplane area and centres of the half mesh doubled, by the divergence theorem (module note).

    Returns
    -------
    dict
        ``volume`` (m³), ``waterplane_area`` (m²), ``lcb``, ``lcf`` (m from midship, + forward), ``ob``
        (depth of B, m), ``i_t``, ``i_l`` (waterplane second moments about the centre line and about the
        centre of flotation, m⁴); ``bm``, ``bml`` (m).
    """
    V, F = mesh.part("hull")
    # outward n, z down: ∬ z n_z = ∇, ∬ n_z = A_W, ∬ x z n_z = ∇·x_B, ∬ z²/2 n_z = ∇·z_B, ∬ x n_z = A_W x_F,
    # ∬ y² n_z = ∬_{A_W} y² (half), ∬ x² n_z = ∬_{A_W} x²
    s = surface_integrals(V, F, [
        lambda p: p[..., 2], lambda p: np.ones(p.shape[:-1]), lambda p: p[..., 0] * p[..., 2],
        lambda p: 0.5 * p[..., 2] ** 2, lambda p: p[..., 0], lambda p: p[..., 1] ** 2, lambda p: p[..., 0] ** 2])
    vol, aw, mx, mz, ax, iy, ix = 2.0 * s[:, 2]
    lcf = ax / aw
    i_t = iy  # both halves: ∬ y² over the full waterplane
    i_l = ix - aw * lcf**2
    return {"volume": vol, "waterplane_area": aw, "lcb": mx / vol, "lcf": lcf, "ob": mz / vol,
            "i_t": i_t, "i_l": i_l, "bm": i_t / vol, "bml": i_l / vol}


def memory_estimate(mesh: HullMesh) -> int:
    """Peak bytes of one Capytaine solve on this mesh, from its panel count (benchmarks/bench_panel3d.py).

    With the port/starboard symmetry Capytaine keeps two (n, n) complex blocks of each of S and K for the
    half mesh of n panels (hull + lid), their LU factors and its Green-function work arrays: about
    ``BYTES_PER_PANEL2 · n²`` plus the interpreter's base.
    """
    n = mesh.n_panels
    return int(BASE_BYTES + BYTES_PER_PANEL2 * n * n)


BYTES_PER_PANEL2 = 160.0  # measured: benchmarks/bench_panel3d.py --memory (peak RSS over n², with margin)
BASE_BYTES = 300e6  # Python, numpy, Capytaine and SeaSheet imported


def available_memory() -> int | None:
    """Bytes the system can give now (MemAvailable of /proc/meminfo), or None where that is unknown."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


def check_memory(mesh: HullMesh, limit_bytes: int | None = None) -> None:
    """Refuse a mesh whose solve would not fit: ``engine.InputError`` naming the panel count, the estimate
    and the limit (``limit_bytes``, else the memory available now)."""
    need = memory_estimate(mesh)
    limit = available_memory() if limit_bytes is None else int(limit_bytes)
    if limit is not None and need > limit:
        p = Problems()
        p.add("panels", mesh.n_panels,
              f"a mesh whose solve fits in memory: {mesh.n_panels} panels per half need about "
              f"{need / 1e9:.2g} GB, {limit / 1e9:.2g} GB are available; use fewer panels "
              f"(MeshSpec n_length × n_girth, n_lid)")
        p.raise_if_any()


def n_panels_of(spec: MeshSpec) -> int:
    """An upper bound on the panels of the half mesh of ``spec`` (before zero-area panels are dropped)."""
    m = max(spec.n_lid, 1)
    return spec.n_length * spec.n_girth + 2 * spec.n_girth * m + spec.n_length * spec.n_lid
