"""Hulls from triangle meshes (STL ASCII or binary, OBJ): read, check, slice into offsets at stations.

The steps, one function each:

1. :func:`read_mesh` (engine/hull/mesh_io.py): triangles from the file (STL soup vertices merged, OBJ
   polygons fanned), refused with ``engine.InputError`` naming the file and the fault when truncated,
   non-numeric or empty.
2. :func:`ship_axes`: the mesh turned into ship axes (x forward, y port, z up) from the user's
   ``forward_axis`` and ``up_axis`` (a proper rotation, so outward normals stay outward) and scaled from
   ``mesh_units`` to metres.
3. :func:`check_topology`: every edge of a closed 2-manifold belongs to exactly two faces with opposite
   directions. An edge of one face is open; of three or more, non-manifold. A mesh open only above the
   waterline (a wetted-surface mesh) is accepted: the waterplane closes it. A half hull open along the
   centre plane (a panel code's symmetric body) is mirrored first (:func:`mirror_half`).
4. :func:`check_units_and_axes`: the heuristics of the module notes, refusing a mesh that is likely in
   the wrong units or axes (``check=False`` skips them).
5. :func:`mesh_hydrostatics`: the submerged volume, its centroid and the waterplane figures from the
   mesh itself by the divergence theorem.
6. :func:`slice_sections`: the starboard half contour at each station (plane x = const), keel to deck,
   z above the keel, which the offsets reader cuts at the draught and fits between stations
   (engine/hull/offsets.py), so a mesh hull is an offsets hull and saves to a project as one.
7. :func:`import_mesh` joins them and compares the sliced hull's hydrostatics with the mesh's own.

Notes
-----
Divergence theorem with the waterline at z = z_w (z up, outward normals n, S the wetted surface):
F = (0, 0, z − z_w) gives ∇ = ∫_S (z − z_w) n_z dS; F = (0, 0, x (z − z_w)) gives ∇·x_B, and so on. Each
F vanishes on the waterplane, so the open top of a cut mesh contributes nothing. The waterplane
figures follow from ∮ g n_z dS = ∫ ∂g/∂z dV with g independent of z: A_W = −∫_S n_z dS,
A_W x_F = −∫_S x n_z dS, I_T = −∫_S y² n_z dS, I_L(O) = −∫_S x² n_z dS. On a flat triangle the
integrands are at most quadratic, and the mean of a quadratic over a triangle is the mean of its
values at the edge midpoints, so the sums are exact for the faceted mesh.

Unit heuristic: a ship or a model is between ``LENGTH_RANGE_M`` = 0.1 m and 1500 m long. A mesh whose
longest extent is outside that range in the stated units is refused, naming the units in which it would be in
range (a 175 m ship in millimetres reads 175 000 "m", 1000× too big). Axis heuristics: the length
(along ``forward_axis``) must be the mesh's longest extent; the submerged volume's centroid must lie on
the centre plane within 1 % of the breadth (a hull is port-starboard symmetric: when ``up_axis`` names
the transverse axis, the "centre plane" is a waterplane and the centroid is off it); and a closed
mesh's volume centroid must lie at least 0.45 of its height above its lowest point (a hull is fuller
near the deck than at the keel; upside down it is the reverse). A box, symmetric every way, passes
every check in any axes. ``check=False`` skips the heuristics, not the topology.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError, Problems
from .mesh_io import Mesh, _merge, read_mesh, write_obj, write_stl  # noqa: F401 (read and write here too)
from .validate import finite_number

LENGTH_RANGE_M = (0.1, 1500.0)
"""The length a hull mesh may have, m (the unit heuristic)."""
UNITS = {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "km": 1e3, "in": 0.0254, "ft": 0.3048}
"""Mesh units accepted by ``mesh_units`` and their size in metres."""
AXES = ("+x", "-x", "+y", "-y", "+z", "-z")
DEFAULT_STATIONS = 51
"""Stations sliced when the caller gives none: 50 intervals, finer than the strip default of 40."""
CHECK_TOL = 0.005
"""Relative difference (0.5 %) above which the sliced hydrostatics are noted as disagreeing with the mesh's."""


# --- axes, units, topology --------------------------------------------------------------------------

def _axis(name: str) -> np.ndarray:
    e = np.zeros(3)
    e["xyz".index(name[1])] = 1.0 if name[0] == "+" else -1.0
    return e


def ship_axes(mesh: Mesh, forward_axis="+x", up_axis="+z", mesh_units="m") -> np.ndarray:
    """(n, 3) vertices in ship axes x forward, y port, z up, in metres.

    The third axis is up × forward, so the map is a rotation (det +1) and outward normals stay outward.
    """
    p = Problems()
    if forward_axis not in AXES:
        p.add("forward_axis", forward_axis, "the mesh axis pointing to the bow: one of " + ", ".join(AXES))
    if up_axis not in AXES:
        p.add("up_axis", up_axis, "the mesh axis pointing up: one of " + ", ".join(AXES))
    if forward_axis in AXES and up_axis in AXES and forward_axis[1] == up_axis[1]:
        p.add("forward_axis, up_axis", (forward_axis, up_axis), "two different mesh axes")
    if mesh_units not in UNITS:
        p.add("mesh_units", mesh_units, "one of " + ", ".join(UNITS))
    p.raise_if_any()
    ef, eu = _axis(forward_axis), _axis(up_axis)
    R = np.stack([ef, np.cross(eu, ef), eu])  # rows: the ship axes in mesh coordinates
    return (mesh.vertices @ R.T) * UNITS[mesh_units]


def _edges(faces: np.ndarray):
    """Directed edges (3m, 2) of the faces, and the undirected unique edges with their use counts."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    und = np.sort(e, axis=1)
    uniq, inv, counts = np.unique(und, axis=0, return_inverse=True, return_counts=True)
    return e, uniq, inv.reshape(-1), counts


def check_topology(V: np.ndarray, F: np.ndarray, z_water: float, source: str = "") -> tuple[list[str], bool]:
    """Refuse a mesh that is open below the waterline, non-manifold or inconsistently oriented.

    Returns (notes, closed): an open top above the waterline is accepted and noted.
    """
    e, uniq, inv, counts = _edges(F)
    field = f"mesh {source}".strip()
    tol = 1e-6 * float(np.ptp(V[:, 2]) or 1.0)
    notes = []
    many = np.nonzero(counts > 2)[0]
    if many.size:
        a, b = V[uniq[many[0]]]
        raise InputError.single(field, f"{many.size} edges shared by 3 or more triangles",
                                f"a 2-manifold mesh: every edge in exactly two triangles (non-manifold edge "
                                f"from {_pt(a)} to {_pt(b)}, mesh units)")
    open_ = np.nonzero(counts == 1)[0]
    if open_.size:
        ends = V[uniq[open_]]  # (k, 2, 3)
        low = ends[:, :, 2].min(axis=1) < z_water - tol
        if np.any(low):
            k = int(np.argmax(low))
            raise InputError.single(field, f"open: {int(low.sum())} boundary edges below the waterline",
                                    f"a closed (watertight) mesh, or one open only above the waterline "
                                    f"(first hole edge from {_pt(ends[k, 0])} to {_pt(ends[k, 1])} m, ship axes); "
                                    "if the mesh is upside down, give up_axis")
        notes.append(f"the mesh is open above the waterline ({open_.size} boundary edges); the waterplane "
                     "closes it")
    closed = not open_.size
    # orientation: the two uses of an interior edge run in opposite directions
    forward = e[:, 0] < e[:, 1]
    s = np.zeros(len(uniq), int)
    np.add.at(s, inv, np.where(forward, 1, -1))
    bad = np.nonzero((counts == 2) & (s != 0))[0]
    if bad.size:
        a, b = V[uniq[bad[0]]]
        raise InputError.single(field, f"{bad.size} edges with both triangles wound the same way",
                                f"consistently oriented triangles (outward normals); first at the edge from "
                                f"{_pt(a)} to {_pt(b)} m, ship axes")
    return notes, closed


def mirror_half(V: np.ndarray, F: np.ndarray, z_water: float):
    """A half-hull mesh (one side of y = 0, open along the centre plane, as panel codes store a symmetric
    body) with its mirror image added: ``(V, F, note)``; the mesh unchanged and None otherwise."""
    e, uniq, inv, counts = _edges(F)
    open_ = uniq[counts == 1]
    if not open_.size:
        return V, F, None
    size = float(np.ptp(V, axis=0).max()) or 1.0
    tol = 1e-6 * size
    ends = V[open_]  # (k, 2, 3)
    below = ends[:, :, 2].min(axis=1) < z_water - tol
    on_plane = np.all(np.abs(ends[:, :, 1]) <= tol, axis=1)
    one_side = bool(np.all(V[:, 1] >= -tol) or np.all(V[:, 1] <= tol))
    if not (one_side and below.any() and np.all(on_plane[below])):
        return V, F, None
    W = V.copy()
    W[np.abs(W[:, 1]) <= tol, 1] = 0.0  # the centre-plane vertices exactly on it: the halves share them
    M = W * np.array([1.0, -1.0, 1.0])
    tri = np.concatenate([W[F], M[F[:, ::-1]]])  # the mirror image reversed: its normals stay outward
    v, f = _merge(tri)
    return v, f, (f"a half-hull mesh (open along the centre plane y = 0 below the waterline): mirrored to the whole "
                  f"hull ({len(F)} → {len(f)} triangles)")


def _pt(a) -> str:
    return "(" + ", ".join(f"{c:.4g}" for c in a) + ")"


# --- hydrostatics by the divergence theorem ---------------------------------------------------------

def _clip_below(V: np.ndarray, F: np.ndarray, z_water: float) -> np.ndarray:
    """(k, 3, 3) corners of the triangles' parts below z = z_water, orientation kept."""
    tri = V[F]  # (m, 3, 3)
    below = tri[:, :, 2] < z_water
    nb = below.sum(axis=1)
    out = [tri[nb == 3]]
    for count in (1, 2):
        t = tri[nb == count]
        if not len(t):
            continue
        b = below[nb == count]
        odd = np.argmax(b if count == 1 else ~b, axis=1)  # the vertex alone on its side
        idx = (odd[:, None] + np.arange(3)[None, :]) % 3  # cyclic: keeps the orientation
        t = np.take_along_axis(t, idx[:, :, None], axis=1)
        A, B, C = t[:, 0], t[:, 1], t[:, 2]

        def cut(P, Q):
            w = (z_water - P[:, 2]) / (Q[:, 2] - P[:, 2])
            return P + w[:, None] * (Q - P)

        pab, pac = cut(A, B), cut(A, C)
        if count == 1:  # A below
            out.append(np.stack([A, pab, pac], axis=1))
        else:  # B, C below, A above
            out.append(np.stack([pab, B, C], axis=1))
            out.append(np.stack([pab, C, pac], axis=1))
    return np.concatenate(out) if out else np.zeros((0, 3, 3))


def mesh_hydrostatics(V: np.ndarray, F: np.ndarray, z_water: float) -> dict:
    """Submerged volume, centroid and waterplane figures of a mesh in ship axes (module notes).

    Returns ``volume`` (m³), ``x_b``, ``y_b``, ``z_b`` (centroid, m, z up), ``aw`` (m²), ``x_f`` (m),
    ``i_t`` (about the centre plane y = 0), ``i_l`` (about the transverse axis through x_f), m⁴, and
    ``x_min``, ``x_max`` of the wetted surface.
    """
    t = _clip_below(V, F, z_water)
    if not len(t):
        return {"volume": 0.0, "x_b": math.nan, "y_b": math.nan, "z_b": math.nan, "aw": 0.0, "x_f": math.nan,
                "i_t": 0.0, "i_l": 0.0, "x_min": math.nan, "x_max": math.nan}
    Sz = 0.5 * np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])[:, 2]  # n_z dS of each triangle: (k,)
    mid = 0.5 * (t + np.roll(t, -1, axis=1))  # edge midpoints: (k, 3, 3)
    x, y, h = mid[..., 0], mid[..., 1], mid[..., 2] - z_water

    def integral(f):  # ∫ f n_z dS over the clipped surface, exact for f quadratic
        return float(np.sum(Sz * f.mean(axis=1)))

    vol = integral(h)
    aw = -float(np.sum(Sz))
    x_f = -integral(x) / aw if aw else math.nan
    return {"volume": vol, "x_b": integral(x * h) / vol, "y_b": integral(y * h) / vol,
            "z_b": z_water + integral(0.5 * h * h) / vol, "aw": aw, "x_f": x_f, "i_t": -integral(y * y),
            "i_l": -integral(x * x) - aw * x_f**2,
            "x_min": float(t[..., 0].min()), "x_max": float(t[..., 0].max())}


def check_units_and_axes(V, F, *, z_water, forward_axis, up_axis, mesh_units, closed, hs) -> None:
    """The unit and axis heuristics of the module notes; raise engine.InputError naming the option."""
    ext = np.ptp(V, axis=0)
    L, size = float(ext[0]), float(ext.max())  # the size: the longest extent, whichever axis is forward
    lo, hi = LENGTH_RANGE_M
    p = Problems()
    if not lo <= size <= hi:
        fits = [f"{u!r} ({size / UNITS[mesh_units] * f:.4g} m)" for u, f in UNITS.items()
                if lo <= size / UNITS[mesh_units] * f <= hi]
        hint = f"; it is in range read in {' or '.join(fits)}" if fits else ""
        p.add("mesh_units", mesh_units, f"the units of the mesh's coordinates: its longest extent is {size:.6g} m "
              f"in {mesh_units!r}, outside the {lo:g}-{hi:g} m of a ship or a model{hint}")
    p.raise_if_any()
    names = {0: forward_axis, 1: "the transverse axis", 2: up_axis}
    longest = int(np.argmax(ext))
    if longest != 0:
        p.add("forward_axis", forward_axis, f"the mesh's length direction: the mesh is {L:.4g} m along "
              f"{forward_axis} but {ext[longest]:.4g} m along {names[longest]}; name that axis (with its sign "
              "toward the bow) as forward_axis")
    B, D = float(ext[1]), float(ext[2])
    if hs["volume"] > 0 and abs(hs["y_b"]) > 0.01 * B:
        p.add("up_axis", up_axis, f"the mesh axis pointing up: the submerged volume's centroid is "
              f"{hs['y_b']:.4g} m off the centre plane (more than 1 % of the breadth {B:.4g} m), so the mesh is "
              "not port-starboard symmetric in these axes; is the transverse axis the vertical one?")
    if closed and not p:
        whole = mesh_hydrostatics(V, F, float(V[:, 2].max()) + 1e-9 * D)
        rise = (whole["z_b"] - float(V[:, 2].min())) / D if D > 0 else 0.5
        if rise < 0.45:
            p.add("up_axis", up_axis, f"the mesh axis pointing up: the mesh's volume centroid is {rise:.2f} of its "
                  f"height above its lowest point (a hull's is 0.45 or more), so the mesh looks upside down; "
                  f"give the opposite sign ({'-' if up_axis[0] == '+' else '+'}{up_axis[1]}) or check=False")
    p.raise_if_any()


# --- slicing ------------------------------------------------------------------------------------------

def slice_sections(V: np.ndarray, F: np.ndarray, x_stations, z_water: float, z_keel: float):
    """Starboard half contours at the stations: a list of (x, y, z above ``z_keel``, note or None).

    Each contour runs from the centre plane at its lowest point to where it meets the centre plane again
    (the deck) or ends (an open top). A station whose contours all stay below the waterline (a bulb
    forward of the stem) or that cuts nothing gives ``None`` arrays and a note.
    """
    e, uniq, inv, counts = _edges(F)
    face_edges = inv.reshape(3, -1).T  # (m, 3): edge ids of (v0v1, v1v2, v2v0)
    out = []
    for xs in np.asarray(x_stations, float):
        d = V[:, 0] - xs
        side = d >= 0  # a vertex on the plane counts as forward of it, the same for every face
        sa, sb = side[uniq[:, 0]], side[uniq[:, 1]]
        cross = sa != sb
        ids = np.nonzero(cross)[0]
        if ids.size == 0:
            out.append((xs, None, None, "the station cuts nothing"))
            continue
        a, b = uniq[ids, 0], uniq[ids, 1]
        w = d[a] / (d[a] - d[b])
        pts = V[a] + w[:, None] * (V[b] - V[a])  # crossing point per crossing edge
        where = -np.ones(len(uniq), int)
        where[ids] = np.arange(ids.size)
        fc = cross[face_edges]  # (m, 3)
        segs = face_edges[fc.sum(axis=1) == 2]
        fcs = fc[fc.sum(axis=1) == 2]
        pairs = np.array([where[row[m]] for row, m in zip(segs, fcs)]).reshape(-1, 2)
        loops = _chain(pairs, ids.size)
        out.append(_starboard(xs, pts, loops, z_water, z_keel))
    return out


def _chain(pairs: np.ndarray, n: int) -> list[list[int]]:
    """Polylines (lists of point ids) from segments between point ids; closed ones repeat their first id."""
    nbr = [[] for _ in range(n)]
    for i, j in pairs:
        nbr[i].append(j)
        nbr[j].append(i)
    seen = np.zeros(n, bool)
    lines = []
    starts = [i for i in range(n) if len(nbr[i]) == 1] + list(range(n))  # open chains first from an end
    for s in starts:
        if seen[s] or not nbr[s]:
            continue
        line, prev, cur = [s], -1, s
        seen[s] = True
        while True:
            nxt = [k for k in nbr[cur] if k != prev]
            if not nxt:
                break
            k = nxt[0]
            if k == s:
                line.append(s)
                break
            if seen[k]:
                break
            line.append(k)
            seen[k] = True
            prev, cur = cur, k
        lines.append(line)
    return lines


def _starboard(xs, pts, loops, z_water, z_keel):
    """The starboard arc of the polyline reaching the waterline, keel first (y ≥ 0 toward starboard)."""
    best, note = None, None
    others = 0
    for line in loops:
        P = pts[line]
        y_st, z = -P[:, 1], P[:, 2]  # ship axes have y to port: starboard is −y
        closed = len(line) > 2 and line[0] == line[-1]
        arc = _arc_y_positive(y_st, z, closed)
        if arc is None:
            continue
        ya, za = arc
        if za.max() < z_water - 1e-9 * max(1.0, abs(z_water)):
            if za.min() < z_water:
                others += 1
            continue
        if best is None or ya.max() > best[0].max():
            if best is not None:
                others += 1
            best = (ya, za)
        else:
            others += 1
    if others:
        note = (f"x = {xs:.6g} m: {others} separate contour(s) below the waterline (a bulb ahead of the stem, "
                "an appendage or a second hull) not in the strip section; the mesh check shows the volume lost")
    if best is None:
        return xs, None, None, note or f"x = {xs:.6g} m: no contour reaches the waterline"
    ya, za = best
    if za[0] > za[-1]:
        ya, za = ya[::-1], za[::-1]
    ya = np.clip(ya, 0.0, None)
    ya[0] = 0.0
    za = za.copy()
    za[-1] = max(za[-1], z_water)  # an open top on the waterline, within round-off, reaches it
    return xs, ya, za - z_keel, note


def _arc_y_positive(y, z, closed):
    """The longest run of points with y ≥ 0, with the crossings of y = 0 at its ends; None if none."""
    if closed:
        y, z = y[:-1], z[:-1]
        if np.all(y >= 0):
            return None  # a loop wholly on one side of the centre plane: not a hull section
        k = int(np.argmax(y < 0))  # start the cycle at a port point, so a run never wraps
        y, z = np.roll(y, -k), np.roll(z, -k)
        y, z = np.append(y, y[0]), np.append(z, z[0])
    pos = y >= 0
    best = None
    i, n = 0, len(y)
    while i < n:
        if not pos[i]:
            i += 1
            continue
        j = i
        while j + 1 < n and pos[j + 1]:
            j += 1
        if best is None or j - i > best[1] - best[0]:
            best = (i, j)
        i = j + 1
    if best is None:
        return None
    i, j = best
    ya, za = list(y[i:j + 1]), list(z[i:j + 1])
    for end, k, inside in ((0, i - 1, i), (1, j + 1, j)):
        if 0 <= k < n and not pos[k]:  # the crossing of y = 0 between a port point and this run
            w = y[inside] / (y[inside] - y[k])
            zc = z[inside] + w * (z[k] - z[inside])
            if end == 0:
                ya.insert(0, 0.0)
                za.insert(0, zc)
            else:
                ya.append(0.0)
                za.append(zc)
    ya, za = np.array(ya), np.array(za)
    if ya.size < 2:
        return None
    # a contour must start (keel) on the centre plane: the lower end; an open top may end off it
    if za[-1] < za[0]:
        ya, za = ya[::-1], za[::-1]
    if ya[0] > 1e-9 * max(1.0, float(np.ptp(za))):
        return None  # the lower end is off the centre plane: no keel point on this run
    return ya, za


# --- the hull -------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class MeshImport:
    """What :func:`import_mesh` found: the hull, the mesh's own hydrostatics and the comparison."""

    hull: object
    mesh_hydrostatics: dict
    """The mesh's volume, centroid, waterplane area, LCF and moments (divergence theorem), SI, ship axes."""
    differences: dict
    """{quantity: relative difference of the sliced hull from the mesh}: volume, lcb, kb, waterplane_area,
    lcf, bm, bml (lcb and lcf relative to L, kb to the draught)."""
    notes: tuple = ()


def import_mesh(path, *, draught=None, waterline_z=None, stations=None, forward_axis="+x", up_axis="+z",
                mesh_units="m", L=None, midship_x=None, check=True, name=None, rho=None, KG=None, OG=None,
                GM=None, LCG=None, kxx=None, kyy=None, kzz=None, n_sections=40,
                section_spacing="uniform") -> MeshImport:
    """A hull from an STL or OBJ mesh, sliced at ``stations``, with the mesh check (module notes).

    Parameters
    ----------
    path : str or path-like
        A ``.stl`` (ASCII or binary) or ``.obj`` triangle mesh of the hull, closed or open only above the
        waterline, outward normals.
    draught : float, optional
        Draught, m, above the mesh's lowest point (trim 0: the waterline is level).
    waterline_z : float, optional
        Instead of ``draught``: the waterline's height in the mesh's up coordinate, m. With neither, a mesh
        that reaches z = 0 from below has its waterline there (hydrodynamic meshes), noted.
    stations : int, optional
        Stations sliced along the wetted length, at least 5 (default ``DEFAULT_STATIONS`` = 51), evenly
        spaced, the end ones 0.01 % of the length inside the ends.
    forward_axis, up_axis : {'+x', '-x', '+y', '-y', '+z', '-z'}
        The mesh axes pointing to the bow and upward (default +x, +z).
    mesh_units : {'m', 'mm', 'cm', 'km', 'in', 'ft'}
        The unit of the mesh's coordinates (default m).
    L : float, optional
        Length between perpendiculars, m (default: the wetted length, noted).
    midship_x : float, optional
        Midship's position along the forward axis, m in ship axes (default: the middle of the wetted length).
    check : bool, default True
        Apply the unit and axis heuristics (the topology is always checked).
    name, rho, KG, OG, GM, LCG, kxx, kyy, kzz, n_sections, section_spacing
        As for :class:`engine.Hull`.

    Returns
    -------
    MeshImport
        ``hull`` (an offsets hull whose notes include the mesh check), ``mesh_hydrostatics``,
        ``differences``.

    Raises
    ------
    engine.InputError
        A corrupt, open or non-manifold mesh, wrong units or axes (by the heuristics), a draught outside
        the mesh, or invalid keywords, each naming the problem.
    """
    from .hull import Hull
    from .offsets import offsets_shape

    mesh = read_mesh(path)
    V = ship_axes(mesh, forward_axis, up_axis, mesh_units)
    notes = [f"mesh {mesh.source}: {len(mesh.faces)} triangles, forward {forward_axis}, up {up_axis}, "
             f"units {mesh_units}; sliced at level trim"]
    z_lo, z_hi = float(V[:, 2].min()), float(V[:, 2].max())
    p = Problems()
    if draught is not None and waterline_z is not None:
        p.add("draught, waterline_z", (draught, waterline_z), "one of the two")
    elif draught is not None:
        if not (finite_number(draught) and 0 < draught):
            p.add("draught", draught, "a draught > 0 m above the mesh's lowest point")
        else:
            z_w = z_lo + float(draught)
    elif waterline_z is not None:
        if not finite_number(waterline_z):
            p.add("waterline_z", waterline_z, "the waterline's height in the mesh's up coordinate, in its units")
        else:
            z_w = float(waterline_z) * UNITS.get(mesh_units, 1.0)
    elif z_lo < 0 <= z_hi + 1e-9 * (z_hi - z_lo):
        z_w = 0.0
        notes.append("no draught given: the waterline is the mesh's z = 0 (a hydrodynamic mesh's convention), "
                     f"draught {-z_lo:.6g} m")
    else:
        p.add("draught", None, f"a draught in m (the mesh spans {z_lo:.6g} to {z_hi:.6g} m in its up axis and "
              "does not cross z = 0)")
    n_st = DEFAULT_STATIONS if stations is None else stations
    if not (finite_number(n_st) and float(n_st).is_integer() and 5 <= n_st <= 2000):
        p.add("stations", stations, "a whole number of stations from 5 to 2000")
    p.raise_if_any()
    if not z_lo < z_w <= z_hi + 1e-9 * (z_hi - z_lo):
        raise InputError.single("draught", z_w - z_lo, f"a draught within the mesh's height {z_hi - z_lo:.6g} m "
                                "(above its lowest point, in its up axis); check up_axis and mesh_units")
    faces = mesh.faces
    V, faces, half = mirror_half(V, faces, z_w)
    if half:
        notes.append(half)
    # the centre plane: the middle of the mesh's transverse extent
    yc = 0.5 * (float(V[:, 1].min()) + float(V[:, 1].max()))
    if abs(yc) > 1e-6 * float(np.ptp(V[:, 0])):
        notes.append(f"the mesh's centre plane is at y = {yc:.6g} m (middle of its breadth), taken as y = 0")
        V = V - np.array([0.0, yc, 0.0])
    topo_notes, closed = check_topology(V, faces, z_w, mesh.source)
    notes += topo_notes
    hs = mesh_hydrostatics(V, faces, z_w)
    if hs["volume"] < 0:  # consistently wound, but inside out: every normal inward
        faces = faces[:, ::-1]
        hs = mesh_hydrostatics(V, faces, z_w)
        notes.append("the mesh's triangles were wound inside out (normals inward); they are reversed")
    if not hs["volume"] > 0:
        raise InputError.single(f"mesh {mesh.source}", f"submerged volume {hs['volume']:.4g} m³",
                                "a positive volume below the waterline: outward normals (a mesh wound "
                                "inside out has them inward) and a draught above the keel")
    if check:
        check_units_and_axes(V, faces, z_water=z_w, forward_axis=forward_axis, up_axis=up_axis,
                             mesh_units=mesh_units, closed=closed, hs=hs)
    x0, x1 = hs["x_min"], hs["x_max"]
    inset = 1e-4 * (x1 - x0)
    xs = np.linspace(x0 + inset, x1 - inset, n_st)
    secs = []
    for x, y, z, note in slice_sections(V, faces, xs, z_w, z_lo):
        if note:
            notes.append(note)
        if y is not None:
            secs.append((f"x={x:.6g}", x, y, z))
    if len(secs) < 2:
        raise InputError.single(f"mesh {mesh.source}", f"{len(secs)} usable sections",
                                "a hull whose sections reach the waterline at 2 or more stations")
    xm = 0.5 * (x0 + x1) if midship_x is None else float(midship_x)
    secs = [(lab, x - xm, y, z) for lab, x, y, z in secs]
    if L is None:
        L = x1 - x0
        notes.append(f"L not given: L = the wetted length {L:.6g} m, midship at its middle"
                     if midship_x is None else f"L not given: L = the wetted length {L:.6g} m")
    shape = offsets_shape(secs, draft=z_w - z_lo, L=L, source=mesh.source)
    shape.notes = tuple(notes) + tuple(n for n in shape.notes if n not in notes)
    hs = dict(hs, x_b=hs["x_b"] - xm, x_f=hs["x_f"] - xm, z_keel=z_lo, z_water=z_w)
    hull = Hull(shape, name=name or Path(path).stem, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy,
                kzz=kzz, n_sections=n_sections, section_spacing=section_spacing)
    diff, check_notes = compare(hull, hs)
    hull = hull._with_notes(check_notes)
    return MeshImport(hull, hs, diff, tuple(hull.notes))


def compare(hull, hs: dict):
    """({quantity: relative difference}, notes) of the sliced hull against the mesh's own hydrostatics."""
    h = hull.hydrostatics()
    d = h.d
    mesh_kb = hs["z_b"] - hs["z_keel"]
    pairs = {
        "volume": (h.volume, hs["volume"], hs["volume"], "m³"),
        "lcb": (h.lcb, hs["x_b"], h.L, "m"),
        "kb": (h.kb, mesh_kb, d, "m"),
        "waterplane_area": (h.waterplane_area, hs["aw"], hs["aw"], "m²"),
        "lcf": (h.lcf, hs["x_f"], h.L, "m"),
        "bm": (h.bm, hs["i_t"] / hs["volume"], hs["i_t"] / hs["volume"], "m"),
        "bml": (h.bml, hs["i_l"] / hs["volume"], hs["i_l"] / hs["volume"], "m"),
    }
    diff, worst = {}, []
    for k, (sliced, mesh, scale, unit) in pairs.items():
        diff[k] = (sliced - mesh) / scale
        if abs(diff[k]) > CHECK_TOL:
            worst.append(f"{k} {sliced:.6g} {unit} sliced vs {mesh:.6g} {unit} from the mesh "
                         f"({100 * diff[k]:+.2f} %{' of L' if k in ('lcb', 'lcf') else ' of d' if k == 'kb' else ''})")
    if worst:
        notes = ["mesh check: the sliced hull disagrees with the mesh's own hydrostatics (divergence theorem) "
                 f"by more than {100 * CHECK_TOL:g} %: " + "; ".join(worst) + ". Slice at more stations, or the "
                 "mesh has parts strip sections cannot hold (a bulb ahead of the stem, appendages, twin hulls)"]
    else:
        notes = [f"mesh check: volume, LCB, KB, A_W, LCF, BM and BM_L of the sliced hull agree with the mesh's own "
                 f"(divergence theorem) within {100 * CHECK_TOL:g} % (volume {100 * diff['volume']:+.3f} %)"]
    return diff, notes


def load_mesh(path, **kw):
    """A hull from an STL or OBJ mesh: :func:`import_mesh` ``(...).hull`` (the same keywords)."""
    return import_mesh(path, **kw).hull
