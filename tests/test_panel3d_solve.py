"""Capytaine as SeaSheet drives it (engine/panel3d/solve.py): a known exact answer (Hulme's hemisphere),
a long box against the 2D solver, and the conventions through the Froude-Krylov force. Small meshes."""

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.panel3d.mesh import MeshSpec, build_mesh, mesh_from_sections

pytest.importorskip("capytaine")
from seasheet.engine.panel3d.solve import capytaine_body, froude_krylov_only, make_solver, solve_frequency  # noqa: E402

G = 9.80665

# source: Hulme (1982) J. Fluid Mech. 121, 443-463, heave table, as reproduced in the LHEEA repository
# Hulme_Heaving_Sphere (comparison/HulmeResult.dat): ka, A33/(ρV), B33/(ρVω), V = 2/3 π a³
HULME_HEAVE = [(0.5, 0.5861, 0.3391), (1.0, 0.4284, 0.2484), (2.0, 0.3884, 0.1031)]


def hemisphere_mesh(a, n_length, n_girth, n_lid):
    """A hemisphere of radius a as SeaSheet sections: stations x = −a cos θ, circular sections keel → waterline."""
    th = np.linspace(0.0, np.pi, n_length + 1)
    x = -a * np.cos(th)
    r = np.sqrt(np.maximum(a * a - x * x, 0.0))
    ph = np.linspace(0.0, np.pi / 2, n_girth + 1)
    y, z = r[:, None] * np.sin(ph)[None, :], r[:, None] * np.cos(ph)[None, :]
    return mesh_from_sections(x, y, z, r < 1e-12, MeshSpec(n_length, n_girth, n_lid, "uniform"))


def hemisphere_errors(n_length, n_girth, n_lid):
    a, rho = 1.0, 1000.0
    V = 2.0 / 3.0 * np.pi * a**3
    body, solver = capytaine_body(hemisphere_mesh(a, n_length, n_girth, n_lid), (0.0, 0.0, 0.0)), make_solver()
    out = []
    for ka, mu, nu in HULME_HEAVE:
        w = np.sqrt(G * ka / a)
        r = solve_frequency(body, solver, w, [np.pi], rho, G)
        out.append((r["added_mass"][2, 2] / (rho * V) / mu - 1.0, r["damping"][2, 2] / (rho * V * w) / nu - 1.0))
    return np.array(out)


def test_floating_hemisphere_heave_against_hulme():
    # 288 + 144 lid panels per half: the faceted volume is 0.7 % short of the sphere's, and Capytaine's
    # added mass on such a mesh is 2.6-3.7 % high (3 % at 512 panels, docs/3d.md): 4.5 % and 2.5 % allow that
    coarse = hemisphere_errors(16, 8, 4)
    fine = hemisphere_errors(24, 12, 6)
    assert np.all(np.abs(fine[:, 0]) < 0.045), fine
    assert np.all(np.abs(fine[:, 1]) < 0.025), fine
    assert np.all(np.abs(fine[:, 0]) < np.abs(coarse[:, 0]))  # and it converges toward Hulme's values


def test_long_box_far_from_its_ends_matches_the_2d_section_per_unit_length():
    # a 40 m × 2 m × 1 m box; the pressure on the two station intervals at midship, per metre, against
    # engine.solve_section on the same rectangle (40 panels) at K b = 1 (λ = 6.3 m, L/λ = 6.4). The added
    # mass is local (0.5 % off); the damping still carries the waves the ends radiate, which reach midship
    # and decay slowly with L (10 % at L = 20 m, 2.8 % at 40 m; docs/3d.md): 4 % allows that
    import capytaine as cpt

    L, B, d, rho = 40.0, 2.0, 1.0, 1025.0
    mesh = build_mesh(engine.box_hull(L, B, d, GM=0.5), MeshSpec(80, 12, 3, "uniform"))
    body = capytaine_body(mesh, (0.0, 0.0, 0.5 * d))
    c, n, area = body.mesh.faces_centers, body.mesh.faces_normals, body.mesh.faces_areas
    dx = 2.0 * L / 80
    mid = np.abs(c[:, 0]) < dx / 2
    yy = np.r_[np.linspace(0.0, B / 2, 21), np.full(20, B / 2)]
    zz = np.r_[np.full(21, d), np.linspace(d, 0.0, 21)[1:]]
    section = engine.Section.from_points(yy, zz)
    w = np.sqrt(G * 1.0 / (B / 2))
    pb = cpt.RadiationProblem(body=body, radiating_dof="Heave", omega=w, rho=rho, g=G, water_depth=np.inf)
    res = make_solver().solve(pb, keep_details=True, _check_wavelength=False)
    f = np.sum(res.pressure[body.hull_mask] * (-n[:, 2]) * area * mid) / dx  # Capytaine's integrate_pressure, per metre
    two_d = engine.solve_section(section, w, rho=rho, g=G)
    assert f.real / w**2 == pytest.approx(two_d.added_mass[1, 1], rel=0.015)
    assert f.imag / w == pytest.approx(two_d.damping[1, 1], rel=0.04)


@pytest.mark.parametrize("name, spec", [("modified-wigley", MeshSpec(40, 12, 0)), ("s175", MeshSpec(80, 24, 0))])
def test_conventions_froude_krylov_3d_equals_the_strip_within_one_percent(name, spec):
    # the strip's Froude-Krylov force of the closed body (StripOptions end_terms="closed": the n1 terms by
    # Gauss's theorem, so surge is the closed body's as on the 3D mesh); per DOF, the complex difference
    # within 1 % of that DOF's largest amplitude over the headings: amplitude and phase together
    hull = engine.example_hull(name)
    p = hull.particulars
    body = capytaine_body(build_mesh(hull, spec), (p.LCG, 0.0, p.OG))
    hd = [180.0, 135.0, 90.0]
    wl = np.array([0.5, 1.0, 2.0])
    sr = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=hd, wavelength_ratios=wl),
                            engine.StripOptions(end_terms="closed"))
    for i in range(wl.size):
        f3 = froude_krylov_only(body, sr.omega[i], np.radians(hd), hull.rho, sr.g)
        fs = sr.froude_krylov[0, :, i]
        scale = np.abs(fs).max(axis=0)
        for j in range(6):
            if scale[j] > 1e-6 * np.abs(fs).max():
                assert np.abs(f3[:, j] - fs[:, j]).max() <= 0.01 * scale[j], (name, wl[i], j)
            else:  # zero by symmetry on the strip side (sway, roll, yaw in head seas): small on the mesh
                assert np.abs(f3[:, j]).max() <= 1e-3 * np.abs(fs).max(), (name, wl[i], j)


def test_numpy_far_field_drift_equals_capytaines_own_function():
    # engine/panel3d/drift.py re-states the k = l term of Capytaine's far_field_mean_drift_force in numpy;
    # on one solve and arbitrary motions (head, oblique and following seas) the two must agree to round-off
    from seasheet.engine.panel3d.drift import added_resistance, added_resistance_capytaine

    hull = engine.example_hull("modified-wigley")
    p = hull.particulars
    body = capytaine_body(build_mesh(hull, MeshSpec(12, 4, 2)), (p.LCG, 0.0, p.OG))
    beta = np.radians([180.0, 135.0, 0.0])
    out = solve_frequency(body, make_solver(), 5.0, beta, 1000.0, G)
    rng = np.random.default_rng(17)
    X = rng.normal(size=(3, 6)) + 1j * rng.normal(size=(3, 6))
    args = (5.0, beta, out["kochin_radiation"], out["kochin_diffraction"], X, 1000.0, G)
    np.testing.assert_allclose(added_resistance(*args), added_resistance_capytaine(*args), rtol=1e-10)
