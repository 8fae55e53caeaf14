"""The 3D mesh from a Hull (engine/panel3d/mesh.py): hydrostatics, orientation, counts, memory refusal,
and the optional extra's lazy import. None of these needs Capytaine."""

import subprocess
import sys

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.panel3d import DEFAULT_SPEC, MeshSpec, build_mesh, memory_estimate, mesh_hydrostatics
from seasheet.engine.panel3d.mesh import check_memory


@pytest.mark.parametrize("name", ["s175", "modified-wigley", "box"])
def test_default_mesh_hydrostatics_equal_the_hull_within_half_a_percent(name):
    # source: the Hull's own hydrostatics (engine/hull/hydrostatics.py); issue 17 item 2 asks 0.5 %
    hull = engine.example_hull(name)
    hs = hull.hydrostatics()
    mh = mesh_hydrostatics(build_mesh(hull))
    L = hull.particulars.L
    for key in ("volume", "waterplane_area", "bm", "bml", "i_t", "i_l"):
        assert mh[key] == pytest.approx(getattr(hs, key), rel=5e-3), key
    for key in ("lcb", "lcf"):  # positions: 0.5 % of L (they are near 0 on symmetric hulls)
        assert abs(mh[key] - getattr(hs, key)) <= 5e-3 * L, key
    assert mh["ob"] == pytest.approx(hs.ob, rel=5e-3)


def test_normals_point_out_and_the_box_is_exact():
    # a box's faceted surface is the box: volume, waterplane and centres to round-off (closed forms)
    hull = engine.box_hull(10.0, 2.0, 0.5, GM=0.5)
    m = build_mesh(hull, MeshSpec(8, 4, 2, "uniform"))
    mh = mesh_hydrostatics(m)
    assert mh["volume"] == pytest.approx(10.0 * 2.0 * 0.5, rel=1e-12)  # positive: normals out of the hull
    assert mh["waterplane_area"] == pytest.approx(20.0, rel=1e-12)
    assert mh["ob"] == pytest.approx(0.25, rel=1e-12)
    assert mh["i_l"] == pytest.approx(2.0 * 10.0**3 / 12, rel=1e-12)
    # end walls (kind 1) close both ends of the box; the lid (kind 2) covers the waterplane, normals down (+z)
    V, F = m.vertices, m.faces
    W = V[F[m.kind == 1]]
    wall_area = 0.5 * np.linalg.norm(np.cross(W[:, 2] - W[:, 0], W[:, 3] - W[:, 1]), axis=-1)
    assert wall_area.sum() == pytest.approx(2 * 1.0 * 0.5, rel=1e-12)  # two half walls of B/2 × d
    assert set(np.unique(W[..., 0])) == {-5.0, 5.0}
    lid = F[m.kind == 2]
    P = V[lid]
    n = np.cross(P[:, 2] - P[:, 0], P[:, 3] - P[:, 1])
    assert np.all(n[:, 2] > 0) and np.allclose(P[..., 2], 0.0)
    assert m.n_lid == 8 * 2 and m.n_hull == 8 * 4 + np.count_nonzero(m.kind == 1)


def test_a_transom_gets_a_wall_and_a_pointed_end_none():
    s175 = build_mesh(engine.example_hull("s175"))
    wig = build_mesh(engine.example_hull("modified-wigley"))
    assert np.count_nonzero(s175.kind == 1) > 0  # the S-175's immersed transom and cut bulb
    assert np.count_nonzero(wig.kind == 1) == 0  # the Wigley closes to zero breadth at both ends


def test_panel_counts_follow_the_spec_and_bad_specs_name_their_field():
    hull = engine.example_hull("modified-wigley")
    a, b = build_mesh(hull, MeshSpec(20, 6, 2)), build_mesh(hull, MeshSpec(40, 12, 4))
    assert b.n_hull > 3.5 * a.n_hull
    with pytest.raises(engine.InputError) as e:
        MeshSpec(21, 1, -1, "random")
    assert {p.field for p in e.value.problems} == {"n_length", "n_girth", "n_lid", "spacing"}
    assert DEFAULT_SPEC.scaled(2.0).n_length == 2 * DEFAULT_SPEC.n_length


def test_a_mesh_that_would_not_fit_is_refused_with_its_estimate():
    m = build_mesh(engine.example_hull("modified-wigley"))
    need = memory_estimate(m)
    assert need < 2e9  # the default mesh stays under 2 GB (issue 17 item 5)
    check_memory(m, limit_bytes=need + 1)
    with pytest.raises(engine.InputError) as e:
        check_memory(m, limit_bytes=need // 2)
    assert e.value.problems[0].field == "panels" and "GB" in str(e.value)


def test_importing_the_engine_and_panel3d_does_not_import_capytaine():
    code = ("import sys; from seasheet import engine; import seasheet.engine.panel3d as p; "
            "p.MeshSpec; p.available(); "
            "assert 'capytaine' not in sys.modules, 'capytaine imported'")
    subprocess.run([sys.executable, "-c", code], check=True)


@pytest.mark.parametrize("name", ["s175", "modified-wigley", "box"])
def test_hull_and_end_walls_close_on_the_waterplane(name):
    # Gauss: ∬ n dS over a closed surface is 0; the waterplane (n = −z) is the only part not meshed, so the
    # hull and walls give (0, ·, A_W) and, per half, n_y sums to the centre-plane projection (not checked)
    from seasheet.engine.panel3d.mesh import surface_integrals

    m = build_mesh(engine.example_hull(name))
    s = surface_integrals(m.vertices, m.faces[m.kind < 2], [lambda p: np.ones(p.shape[:-1])])[0]
    aw = mesh_hydrostatics(m)["waterplane_area"]
    assert abs(s[0]) <= 1e-9 * aw
    assert 2.0 * s[2] == pytest.approx(aw, rel=1e-12)
