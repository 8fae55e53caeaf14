"""Hulls from STL/OBJ meshes: sliced back to the analytic and offsets hydrostatics; bad meshes refused by name."""

import struct

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.hull import mesh_import as mi


def closed_mesh(xs, Y, Z):
    """A closed, outward-wound triangle mesh, built here (not by the engine), from starboard contours.

    ``Y``, ``Z`` (n_x, n_p): half-breadth and height (z up) of each station's contour, keel first, the last
    point on the waterline; the mesh has both halves (ship axes: y to port, so starboard points at −Y), a
    waterplane lid and flat end caps. Where Y = 0 the halves share their vertices.
    """
    nx, n_p = Y.shape
    V = np.zeros((nx, n_p, 2, 3))
    V[..., 0, :] = np.stack([np.broadcast_to(xs[:, None], Y.shape), -Y, Z], axis=-1)  # starboard
    V[..., 1, :] = np.stack([np.broadcast_to(xs[:, None], Y.shape), Y, Z], axis=-1)  # port

    def v(i, j, s):
        return (i * n_p + j) * 2 + s

    F = []
    for i in range(nx - 1):
        for j in range(n_p - 1):
            a, b, c, d = v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0)
            F += [(a, b, c), (a, c, d)]  # starboard: normal toward −y
            a, b, c, d = v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)
            F += [(a, c, b), (a, d, c)]  # port: reversed
        a, b, c, d = v(i, n_p - 1, 0), v(i + 1, n_p - 1, 0), v(i + 1, n_p - 1, 1), v(i, n_p - 1, 1)
        F += [(a, b, c), (a, c, d)]  # lid: normal up
    for i, fwd in ((0, False), (nx - 1, True)):
        for j in range(n_p - 1):
            a, b, c, d = v(i, j, 0), v(i, j + 1, 0), v(i, j + 1, 1), v(i, j, 1)
            F += [(a, c, b), (a, d, c)] if fwd else [(a, b, c), (a, c, d)]
    return V.reshape(-1, 3), np.array(F)


def wigley_mesh(L=2.0, B=0.3, d=0.125, n_x=121, n_z=31):
    """The modified Wigley hull, seed 001 (244) at c2 = 0.2, α = 1, up to its waterline."""
    xs = np.linspace(-L / 2, L / 2, n_x)
    zeta = np.linspace(1.0, 0.0, n_z)  # keel to waterline
    XI, ZE = np.meshgrid(2 * xs / L, zeta, indexing="ij")
    eta = (1 - ZE**2) * (1 - XI**2) * (1 + 0.2 * XI**2) + ZE**2 * (1 - ZE**8) * (1 - XI**2) ** 4
    return closed_mesh(xs, B / 2 * eta, -d * ZE)


def box_mesh(L, B, D, x0=0.0, z0=0.0):
    """A box [x0, x0+L] × [−B/2, B/2] × [z0, z0+D] as 12 outward triangles."""
    xs = np.array([x0, x0 + L])
    Y = np.full((2, 2), B / 2)
    Z = np.array([[z0, z0 + D]] * 2)
    V, F = closed_mesh(xs, Y, Z)
    # the bottom: closed_mesh's contours start on the centre plane; a box's bottom is its own two faces
    bottom = [(V.shape[0] + k) for k in range(4)]
    V = np.vstack([V, [[x0, -B / 2, z0], [x0 + L, -B / 2, z0], [x0 + L, B / 2, z0], [x0, B / 2, z0]]])
    a, b, c, d = bottom
    F = np.vstack([F, [(a, c, b), (a, d, c)]])
    return V, F


@pytest.mark.parametrize("fmt", ["stl-binary", "stl-ascii", "obj"])
def test_wigley_mesh_sliced_back_gives_the_analytic_hydrostatics(tmp_path, fmt):
    # source: seed 001 (247): ∇ = 0.56073 LBd, A_W = 0.69333 LB, OB = 0.42990 d, BM_L = 0.25817 a²/d,
    # BM = 0.29088 b²/d (a = L/2, b = B/2); the brief's tolerance 0.5 % (the mesh's 120 × 30 facets
    # alone take 0.08 % off the volume)
    L, B, d = 2.0, 0.3, 0.125
    V, F = wigley_mesh(L, B, d)
    path = tmp_path / ("w.obj" if fmt == "obj" else "w.stl")
    if fmt == "obj":
        mi.write_obj(path, V, F)
    else:
        mi.write_stl(path, V, F, binary=fmt == "stl-binary")
    got = mi.import_mesh(path, draught=d, L=L, midship_x=0.0)
    hs = got.hull.hydrostatics()
    a, b = L / 2, B / 2
    ratios = [hs.volume / (L * B * d), hs.waterplane_area / (L * B), hs.ob / d, hs.bml * d / a**2, hs.bm * d / b**2]
    np.testing.assert_allclose(ratios, [0.56073, 0.69333, 0.42990, 0.25817, 0.29088], rtol=5e-3)
    assert abs(hs.lcb) < 1e-4 * L and hs.d == pytest.approx(d, rel=1e-12)
    # the mesh's own figures (divergence theorem) and the sliced ones agree far inside the 0.5 % check
    assert max(abs(v) for v in got.differences.values()) < 1e-3
    assert any(n.startswith("mesh check: volume, LCB") for n in got.hull.notes)


def test_s175_offsets_to_a_mesh_and_back(tmp_path, s175_path):
    # the S-175 offsets' fitted surface, meshed here at 241 stations × 41 points, sliced at the default 51
    offsets = engine.load_hull(s175_path, x_positive="aft", KG=9.55)
    sh, ref = offsets.shape, offsets.hydrostatics()
    xs = np.linspace(sh.x_aft, sh.x_fwd, 241)
    y, z, _, _ = sh.sections(xs, 40, "uniform")  # z down from the waterline, keel to waterline
    V, F = closed_mesh(xs, y, -z)
    path = mi.write_stl(tmp_path / "s175.stl", V, F)
    got = mi.import_mesh(path, draught=ref.d, L=ref.L, midship_x=0.0, KG=9.55).hull.hydrostatics()
    for name, scale in (("volume", ref.volume), ("waterplane_area", ref.waterplane_area), ("kb", ref.d),
                        ("bm", ref.bm), ("bml", ref.bml), ("lcb", ref.L), ("lcf", ref.L), ("Cb", ref.Cb),
                        ("Cm", ref.Cm), ("GM", ref.kb + ref.bm)):  # GM: a difference, scaled by KM
        assert abs(getattr(got, name) - getattr(ref, name)) <= 5e-3 * abs(scale), name


def test_the_divergence_theorem_on_a_box_is_exact():
    # a box 10 × 2 × 3 m with its keel at z = −1 and the waterline at z = 0.5 (draught 1.5 m): closed forms
    L, B, D = 10.0, 2.0, 3.0
    V, F = box_mesh(L, B, D, x0=-4.0, z0=-1.0)
    hs = mi.mesh_hydrostatics(V, F, 0.5)
    T = 1.5
    assert hs["volume"] == pytest.approx(L * B * T, rel=1e-12)
    assert (hs["x_b"], hs["y_b"], hs["z_b"]) == pytest.approx((1.0, 0.0, -1.0 + T / 2), abs=1e-12)
    assert hs["aw"] == pytest.approx(L * B, rel=1e-12) and hs["x_f"] == pytest.approx(1.0, abs=1e-12)
    assert hs["i_t"] == pytest.approx(L * B**3 / 12, rel=1e-12)
    assert hs["i_l"] == pytest.approx(B * L**3 / 12, rel=1e-12)


def test_a_mesh_the_sections_cannot_hold_is_noted(tmp_path):
    # a 10 m box with a separate 1 m³ submerged "bulb" ahead of it: the bulb's stations do not reach the
    # waterline, so the sliced hull lacks its volume, and the check says so (1 in 31 m³: 3 %)
    V1, F1 = box_mesh(10.0, 2.0, 2.0, x0=-5.0, z0=0.0)
    V2, F2 = box_mesh(1.0, 1.0, 1.0, x0=5.5, z0=0.0)
    V = np.vstack([V1, V2])
    F = np.vstack([F1, F2 + len(V1)])
    path = mi.write_stl(tmp_path / "bulb.stl", V, F)
    got = mi.import_mesh(path, draught=1.5)
    # at least the bulb is missing (and the box's bow wall lies between two stations, which loses a little more)
    assert -0.06 < got.differences["volume"] < -1.0 / 31.0 + 0.002
    check = [n for n in got.hull.notes if n.startswith("mesh check")]
    assert check and "disagrees" in check[0] and "volume" in check[0]
    assert any("separate contour(s) below the waterline" in n for n in got.hull.notes)


def test_a_wetted_surface_mesh_open_at_the_waterline_is_closed_by_it(tmp_path):
    V, F = wigley_mesh()
    lid = np.all(np.isclose(V[F][:, :, 2], 0.0), axis=1)
    path = mi.write_stl(tmp_path / "wet.stl", V, F[~lid])
    got = mi.import_mesh(path)  # no draught: the waterline is the mesh's z = 0
    assert got.hull.hydrostatics().d == pytest.approx(0.125)
    assert any("open above the waterline" in n for n in got.hull.notes)
    assert abs(got.differences["volume"]) < 1e-3


def _problem(exc):
    return [(p.field, str(p.value), p.allowed) for p in exc.value.problems]


def test_corrupt_files_are_refused_naming_the_fault(tmp_path):
    V, F = wigley_mesh(n_x=21, n_z=7)
    good = mi.write_stl(tmp_path / "w.stl", V, F).read_bytes()
    cut = tmp_path / "cut.stl"
    cut.write_bytes(good[:1000])
    with pytest.raises(engine.InputError) as exc:
        mi.read_mesh(cut)
    (field, _, allowed), = _problem(exc)
    assert field == "file" and "truncated" in allowed and f"{struct.unpack_from('<I', good, 80)[0]:,}" in allowed
    text = tmp_path / "t.stl"
    mi.write_stl(text, V, F, binary=False)
    lines = text.read_text().splitlines()
    lines[5] = "      vertex 1.0 oops 2.0"
    text.write_text("\n".join(lines))
    with pytest.raises(engine.InputError) as exc:
        mi.read_mesh(text)
    assert "vertex" in _problem(exc)[0][2]
    obj = tmp_path / "e.obj"
    obj.write_text("# nothing\nv 0 0 0\n")
    with pytest.raises(engine.InputError) as exc:
        mi.read_mesh(obj)
    assert "no faces" in _problem(exc)[0][2]
    with pytest.raises(engine.InputError) as exc:
        mi.read_mesh(tmp_path / "w.ply")
    assert ".stl" in _problem(exc)[0][2]


def test_open_non_manifold_and_mis_wound_meshes_are_refused(tmp_path):
    V, F = wigley_mesh(n_x=41, n_z=11)
    below = np.nonzero(np.all(V[F][:, :, 2] < -0.05, axis=1))[0]
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(mi.write_stl(tmp_path / "hole.stl", V, np.delete(F, below[:3], axis=0)), draught=0.125)
    field, value, allowed = _problem(exc)[0]
    assert field == "mesh hole.stl" and value.startswith("open:") and "below the waterline" in value
    fin = np.vstack([V, [[0.0, 0.0, 0.3]]])
    e = F[below[0]][:2]
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(mi.write_stl(tmp_path / "fin.stl", fin, np.vstack([F, [[e[0], e[1], len(V)]]])), draught=0.125)
    assert "3 or more triangles" in _problem(exc)[0][1]
    flipped = F.copy()
    flipped[below[0]] = flipped[below[0]][::-1]
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(mi.write_stl(tmp_path / "flip.stl", V, flipped), draught=0.125)
    assert "wound the same way" in _problem(exc)[0][1]


def test_wrong_units_are_caught_and_the_option_fixes_them(tmp_path):
    # a 175 m ship written in millimetres reads 175 000 "m": outside 0.1-1500 m (module notes)
    V, F = wigley_mesh(175.0, 25.0, 9.5)
    path = mi.write_stl(tmp_path / "mm.stl", V * 1000.0, F)
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(path, draught=9.5)
    field, value, allowed = _problem(exc)[0]
    assert field == "mesh_units" and "'mm'" in allowed and "175000" in allowed
    got = mi.import_mesh(path, draught=9.5, mesh_units="mm").hull.hydrostatics()
    assert got.L == pytest.approx(175.0, rel=1e-3) and got.Cb == pytest.approx(0.56073, rel=5e-3)


def test_wrong_axes_are_caught_and_the_options_fix_them(tmp_path):
    V, F = wigley_mesh()
    ref = mi.import_mesh(mi.write_stl(tmp_path / "w.stl", V, F), draught=0.125).hull.hydrostatics()
    # the same hull with its length along the mesh's +y and up along its −x: mesh (x, y, z) = (−z, x, −y)
    Vr = np.stack([-V[:, 2], V[:, 0], -V[:, 1]], axis=1)
    path = mi.write_obj(tmp_path / "r.obj", Vr, F)
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(path, draught=0.125)
    assert _problem(exc)[0][0] in ("forward_axis", "draught")
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(path, draught=0.125, forward_axis="+y", up_axis="+z")  # z is transverse here
    assert _problem(exc)[0][0] == "up_axis"
    got = mi.import_mesh(path, draught=0.125, forward_axis="+y", up_axis="-x").hull.hydrostatics()
    assert (got.volume, got.bm, got.bml) == pytest.approx((ref.volume, ref.bm, ref.bml), rel=1e-6)  # STL: float32
    with pytest.raises(engine.InputError) as exc:  # upside down
        mi.import_mesh(path, draught=0.125, forward_axis="+y", up_axis="+x")
    assert _problem(exc)[0][0] in ("up_axis", "draught")
    with pytest.raises(engine.InputError) as exc:
        mi.import_mesh(path, draught=0.125, forward_axis="+y", up_axis="+y")
    assert _problem(exc)[0][0] == "forward_axis, up_axis"


def test_load_hull_reads_meshes_as_import_mesh_does(tmp_path):
    V, F = wigley_mesh()
    path = mi.write_stl(tmp_path / "w.stl", V, F)
    a = engine.load_hull(path, draft=0.125, KG=0.1, stations=31)
    b = engine.import_mesh(path, draught=0.125, KG=0.1, stations=31).hull
    assert a.hydrostatics() == b.hydrostatics() and a.name == "w"
    assert isinstance(engine.load_mesh(path, draught=0.125), engine.Hull)
    with pytest.raises(engine.InputError) as exc:
        engine.load_hull(path, draft=0.125, x_positive="aft")
    assert _problem(exc)[0][0] == "x_positive"


def test_an_inside_out_mesh_is_turned_round(tmp_path):
    V, F = wigley_mesh(n_x=41, n_z=11)
    ref = mi.import_mesh(mi.write_stl(tmp_path / "w.stl", V, F), draught=0.125).hull.hydrostatics()
    got = mi.import_mesh(mi.write_stl(tmp_path / "in.stl", V, F[:, ::-1]), draught=0.125)
    assert got.hull.hydrostatics().volume == pytest.approx(ref.volume, rel=1e-12)
    assert any("inside out" in n for n in got.hull.notes)


def test_a_mesh_hull_saves_and_loads_as_offsets(tmp_path):
    V, F = wigley_mesh(n_x=61, n_z=16)
    hull = engine.load_hull(mi.write_stl(tmp_path / "w.stl", V, F), draft=0.125, KG=0.1, stations=25)
    back = engine.load_project(engine.save_project(hull, tmp_path / "w.json")).hull
    assert back.shape.kind == "offsets"
    a, b = hull.hydrostatics(), back.hydrostatics()
    assert (b.volume, b.bm, b.bml, b.lcb, b.GM) == pytest.approx((a.volume, a.bm, a.bml, a.lcb, a.GM), rel=1e-9, abs=1e-12)


def test_a_half_hull_mesh_is_mirrored(tmp_path):
    # the port half of the wetted Wigley surface (faces with y ≥ 0: no lid, no caps): open along the centre
    # plane and at the waterline, as a panel code stores a symmetric body
    V, F = wigley_mesh()
    port = np.all(V[F][:, :, 1] >= 0.0, axis=1) & ~np.all(np.isclose(V[F][:, :, 2], 0.0), axis=1)
    ref = mi.import_mesh(mi.write_stl(tmp_path / "w.stl", V, F), draught=0.125)
    got = mi.import_mesh(mi.write_obj(tmp_path / "half.obj", V, F[port]), draught=0.125)
    assert any("half-hull mesh" in n for n in got.hull.notes)
    assert got.mesh_hydrostatics["volume"] == pytest.approx(ref.mesh_hydrostatics["volume"], rel=1e-6)
    assert got.hull.hydrostatics().bm == pytest.approx(ref.hull.hydrostatics().bm, rel=1e-6)
