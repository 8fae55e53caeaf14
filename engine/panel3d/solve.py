"""Zero-speed radiation and diffraction by Capytaine on a :class:`HullMesh`, in SeaSheet's conventions.

Capytaine's axes are x forward, y to port, z up, time factor e^{−iωt}, wave direction β_c the direction
the waves travel to (0: toward +x), the incident elevation (upward) A e^{i k (x cos β_c + y sin β_c)}.
SeaSheet's (API.md; seed 001 (2)-(4)) are x forward, y starboard, z down, e^{+iωt}, β = 180° head seas,
and the phase reference ζ_a e^{iωt} at O is the elevation positive DOWNWARD. So:

- axes: a half-turn about x, y_c = −y, z_c = −z, which maps the six components by
  ``S = diag(1, −1, −1, 1, −1, −1)`` (forces and moments, motions and rotations alike);
- headings: a wave travelling toward (cos β, sin β) in SeaSheet's axes travels toward (cos β, −sin β)
  in Capytaine's: β_c = −β;
- complex amplitudes per unit wave: SeaSheet's wave is the negative of Capytaine's at the same instant
  (downward vs upward elevation, both cos ωt at O), and e^{+iωt} is the conjugate of e^{−iωt}, so
  ``E = −S · conj(F_c)``;
- added mass and damping are real: ``a = S a_c S``, ``b = S b_c S``.

The rotations are defined about G (Capytaine's rotation centre), so every coefficient and force is about G
directly. The check of all this is the Froude-Krylov force against the strip's (tests/test_panel3d_solve.py).
Capytaine is imported here, lazily by the callers (engine.panel3d.available).
"""

from __future__ import annotations

import logging

import numpy as np

from .mesh import HullMesh

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
SIGN = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
"""S of the module docstring: SeaSheet's components from Capytaine's, component by component."""


def _quiet():
    """Capytaine logs its mesh checks and warnings at INFO/WARNING; SeaSheet reports its own notes."""
    logging.getLogger("capytaine").setLevel(logging.ERROR)


def to_capytaine_axes(points: np.ndarray) -> np.ndarray:
    """(…, 3) points from SeaSheet's axes to Capytaine's (y, z negated)."""
    return np.asarray(points, float) * np.array([1.0, -1.0, -1.0])


def capytaine_body(mesh: HullMesh, cog: tuple[float, float, float], name: str = "hull"):
    """A Capytaine FloatingBody with the port/starboard symmetry, a lid, and rigid-body dofs about G.

    ``cog`` is G in SeaSheet's axes: (LCG, 0, OG) with OG the depth below the waterline.
    Negating y and z is a proper rotation, so the faces keep their order and their outward normals.
    """
    import capytaine as cpt

    _quiet()
    V, F = mesh.part("hull")
    hull = cpt.ReflectionSymmetricMesh(cpt.Mesh(to_capytaine_axes(V), F, name=f"{name}_half"), plane="xOz")
    lid = None
    if mesh.n_lid:
        Vl, Fl = mesh.part("lid")
        lid = cpt.ReflectionSymmetricMesh(cpt.Mesh(to_capytaine_axes(Vl), Fl, name=f"{name}_lid_half"), plane="xOz")
    centre = to_capytaine_axes(np.asarray(cog, float))
    return cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=centre),
                            center_of_mass=centre, name=name)


def make_solver():
    """Capytaine's BEM solver with its defaults (Delhommeau's Green function, LU cached per frequency)."""
    import capytaine as cpt

    _quiet()
    return cpt.BEMSolver()


N_THETA = 240
THETA = np.arange(-4, N_THETA + 5) * (2.0 * np.pi / N_THETA)
"""Directions (Capytaine's, rad) of the Kochin functions: a uniform grid through 0 and 2π (every 1.5°) with
four points beyond each end, as the far-field drift formula needs (a wave direction strictly inside)."""


def solve_frequency(body, solver, omega: float, headings_rad, rho: float, g: float, kochin: bool = True) -> dict:
    """Radiation (6 dofs) and diffraction (each heading) at wave frequency ``omega`` (rad/s), deep water.

    Returns
    -------
    dict
        ``added_mass``, ``damping``: real (6, 6) about G [row: force, column: motion]; ``froude_krylov``,
        ``diffraction``: complex (n_heading, 6) per unit wave amplitude about G; all in SeaSheet's conventions
        (module docstring). With ``kochin``: ``kochin_radiation`` (6, n_θ) and ``kochin_diffraction``
        (n_heading, n_θ), complex, Capytaine's own conventions on :data:`THETA` (for the drift force, drift.py).
    """
    import capytaine as cpt
    from capytaine.bem.airy_waves import froude_krylov_force
    from capytaine.post_pro.kochin import compute_kochin

    a = np.zeros((6, 6))
    b = np.zeros((6, 6))
    headings = np.atleast_1d(np.asarray(headings_rad, float))
    krad = np.zeros((6, THETA.size), complex)
    kdif = np.zeros((headings.size, THETA.size), complex)
    for j, dof in enumerate(DOFS):
        pb = cpt.RadiationProblem(body=body, radiating_dof=dof, omega=omega, rho=rho, g=g, water_depth=np.inf)
        res = solver.solve(pb, keep_details=kochin, _check_wavelength=False)
        if kochin:
            krad[j] = compute_kochin(res, THETA)
        am, dm = res.added_mass, res.radiation_damping
        a[:, j] = [am[d] for d in DOFS]
        b[:, j] = [dm[d] for d in DOFS]
    S = SIGN
    a, b = S[:, None] * a * S[None, :], S[:, None] * b * S[None, :]
    fk = np.zeros((headings.size, 6), complex)
    dif = np.zeros((headings.size, 6), complex)
    for h, beta in enumerate(headings):
        beta_c = float(np.mod(-beta, 2.0 * np.pi))
        pb = cpt.DiffractionProblem(body=body, wave_direction=beta_c, omega=omega, rho=rho, g=g, water_depth=np.inf)
        res = solver.solve(pb, keep_details=kochin, _check_wavelength=False)
        if kochin:
            kdif[h] = compute_kochin(res, THETA)
        f_fk = froude_krylov_force(pb)
        fk[h] = -S * np.conj([f_fk[d] for d in DOFS])
        dif[h] = -S * np.conj([res.forces[d] for d in DOFS])
    out = {"added_mass": a, "damping": b, "froude_krylov": fk, "diffraction": dif}
    if kochin:
        out.update(kochin_radiation=krad, kochin_diffraction=kdif)
    return out


def froude_krylov_only(body, omega: float, headings_rad, rho: float, g: float) -> np.ndarray:
    """The Froude-Krylov force alone (no solve), complex (n_heading, 6) about G in SeaSheet's conventions."""
    import capytaine as cpt
    from capytaine.bem.airy_waves import froude_krylov_force

    out = []
    for beta in np.atleast_1d(np.asarray(headings_rad, float)):
        pb = cpt.DiffractionProblem(body=body, wave_direction=float(np.mod(-beta, 2.0 * np.pi)), omega=omega,
                                    rho=rho, g=g, water_depth=np.inf)
        f = froude_krylov_force(pb)
        out.append(-SIGN * np.conj([f[d] for d in DOFS]))
    return np.array(out)
