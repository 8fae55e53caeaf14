"""The strip-theory run over speeds × headings × wavelengths: the only loop over conditions.

``iter_strip`` is a generator: it yields :class:`engine.model.Progress` between batches of the 2D
solver and returns the :class:`engine.results.StripResult` as ``StopIteration.value``;
``solve_strip`` wraps it with a ``progress(done, total, stage)`` callback that may cancel.

All conditions' encounter wavenumbers go to ``engine.bem2d.solve_batch`` together, in chunks sized
to bound memory; the synthesis (seed 001 §4-§5) is vectorised over each chunk.
"""

from __future__ import annotations

import math

import numpy as np

from . import constants
from .errors import Cancelled, InputError
from .model import Conditions, Progress, StripOptions
from .results import ConditionGrid, StripResult
from .strip import exciting, radiation, restoring, to_g
from .strip.motions import mass_matrix, roll_damping, solve_motions, system_matrix
from .strip.sections import end_walls, section_data

# DOFs that carry n1 in the Froude-Krylov force: surge, the z·n1 part of pitch, the −y·n1 part of yaw (68)
_N1_DOF = [0, 4, 5]

# complex elements of one influence matrix per chunk (n_cond · n_sec · N²): about 64 MB
_CHUNK_ELEMENTS = 4_000_000


def _solve_batch():
    from .bem2d import solve_batch  # the 2D solver (lazy: engine.bem2d may be heavy)

    return solve_batch


def _index(c, shape) -> tuple[int, int, int]:
    """(i_speed, i_heading, i_wavelength) of flat condition c, as plain ints."""
    return tuple(int(i) for i in np.unravel_index(int(c), shape))


def _one_by_one(solve_batch, panels, K, k0, beta, irregular, first_exc):
    """Solve entries singly after a batch failure; a failing entry is NaN with ``failed`` set."""
    import types

    n, S, N = K.size, panels.n_sections, panels.n_panels
    out = {"phi": np.full((n, S, 4, N), np.nan + 0j), "phi7c": np.full((n, S, N), np.nan + 0j),
           "phi7s": np.full((n, S, N), np.nan + 0j), "kochin": np.full((n, S, 4), np.nan + 0j),
           "kochin7": np.full((n, S, 2), np.nan + 0j), "kochin7_nsm": np.full((n, S, 2), np.nan + 0j)}
    failed = np.zeros(n, bool)
    for i in range(n):
        try:
            one = solve_batch(panels, K[i:i + 1], k0=k0[i:i + 1], beta=beta[i:i + 1], irregular=irregular)
        except (np.linalg.LinAlgError, FloatingPointError, ValueError):
            failed[i] = True
            continue
        for key in out:
            out[key][i] = getattr(one, key)[0]
        failed[i] = bool(np.asarray(getattr(one, "failed", [False]))[0])
    return types.SimpleNamespace(failed=failed, reason=f"2D solver: {first_exc}", **out)


def sections_close(sec, rtol: float = 1e-6) -> bool:
    """True when the strip sections alone close the body: ∬ n1 dS of the strip sum (seed 001's measure,
    n_x ds dx) vanishes to ``rtol`` of the largest section area (a fore-aft symmetric hull with zero-area
    ends, e.g. the Wigley family). Otherwise uniform pressure would push the hull along x."""
    net = abs(float(np.sum(2.0 * np.sum(sec.nx * sec.ds, -1) * sec.wx)))
    return net <= rtol * max(float(np.max(sec.area, initial=0.0)), 1e-300)


def _check(hull, conditions, options):
    probs = []
    if not isinstance(conditions, Conditions):
        probs.append(("conditions", type(conditions).__name__, "an engine.Conditions"))
    if options is not None and not isinstance(options, StripOptions):
        probs.append(("options", type(options).__name__, "an engine.StripOptions or None"))
    for name in ("particulars", "panels", "hydrostatics"):
        if not hasattr(hull, name):
            probs.append(("hull", type(hull).__name__, f"an engine.Hull (it has no .{name})"))
            break
    if not probs:
        part = hull.particulars
        for name in ("GM", "GML", "OG", "LCG", "kxx", "kyy", "kzz"):
            v = getattr(part, name, math.nan)
            if not (isinstance(v, (int, float)) and math.isfinite(v)):
                probs.append((f"hull.{name}", v, "a finite mass property (the motion equations need it)"))
            elif name.startswith("k") and v <= 0:
                probs.append((f"hull.{name}", v, "a radius of gyration > 0 m"))
    if probs:
        raise InputError(probs)


def iter_strip(hull, conditions, options=None, rho=None, g=None):
    """Run the strip theory as a generator of Progress; returns the StripResult (StopIteration.value).

    hull: engine.Hull; conditions: engine.Conditions; options: engine.StripOptions (defaults if None);
    rho, g: None means the hull's density and the default gravity of engine.constants.
    """
    _check(hull, conditions, options)
    options = StripOptions() if options is None else options
    rho, g = constants.resolve(hull.rho if rho is None else rho, g)
    respaced = options.section_spacing == "cosine" and getattr(hull, "section_spacing", "uniform") != "cosine"
    if respaced:  # 'uniform' (the default) keeps the hull's own sections, whatever their spacing
        hull = hull.with_sections(hull.n_sections, "cosine")
    part = hull.particulars
    hs = hull.hydrostatics()
    L = float(part.L)
    panels = hull.panels(options.n_panels, options.panel_spacing)
    sec = section_data(panels)
    # immersed end sections (transom, bulb cut at the last station): THEORY.md trap 9
    walls = end_walls(panels)
    include = options.end_terms != "seed" and walls.x.size > 0
    # transom terms of (50), (69) at the downstream (aft) end only, where the flow leaves the hull (STF 1970);
    # an immersed forward end (a bulb cut at the FP) is the truncation of a body that closes ahead of it
    aft = walls.sign < 0
    ends = (walls.index[aft], walls.sign[aft]) if include else None
    # n1 parts of the FK from the closed body wherever the strip sections do not close it (docs/strip.md "Ends")
    closed = options.end_terms == "closed" or (
        options.end_terms == "include" and (walls.x.size > 0 or not sections_close(sec)))

    # conditions (n_s, n_h, n_w) flattened in C order
    grid = ConditionGrid.from_conditions(conditions, L, g)
    shape, U, beta, k0 = grid.shape, grid.U, grid.beta, grid.k0
    omega, region = grid.omega_e.ravel(), grid.region.ravel()
    omega0 = np.sqrt(g * k0)
    n_cond = omega.size

    failures: list[tuple[tuple[int, int, int], str]] = []
    failed = np.zeros(n_cond, bool)
    zero = region == "zero"
    for c in np.flatnonzero(zero):
        failures.append((_index(c, shape), "encounter frequency ω = 0 (U cos β equals the phase speed, seed 001 (N.4))"))
    failed |= zero

    N, n_sec = panels.n_panels, panels.n_sections
    Q = np.full((n_cond, n_sec, 4, 4), np.nan + 0j)
    FK = np.full((n_cond, 6), np.nan + 0j)
    SC = {m: np.full((n_cond, 6), np.nan + 0j) for m in exciting.METHODS}
    koch = np.full((n_cond, n_sec, 4), np.nan + 0j)
    koch7 = np.full((n_cond, n_sec, 2), np.nan + 0j)
    koch7n = np.full((n_cond, n_sec, 2), np.nan + 0j)

    todo = np.flatnonzero(~failed)
    chunk = max(1, _CHUNK_ELEMENTS // max(1, n_sec * N * N))
    n_chunks = max(1, math.ceil(todo.size / chunk))
    total = n_chunks + 1
    yield Progress(0, total, "2D sections")
    solve_batch = _solve_batch() if todo.size else None
    for ic in range(n_chunks):
        idx = todo[ic * chunk:(ic + 1) * chunk]
        if idx.size == 0:
            continue
        neg = omega[idx] < 0
        # ω < 0: solve at |ω| for the conjugate incident wave (β + π) and conjugate (encounter.py)
        beta_solve = np.where(neg, beta[idx] + np.pi, beta[idx])
        K = omega[idx] ** 2 / g
        try:
            sol = solve_batch(panels, K, k0=k0[idx], beta=beta_solve, irregular=options.irregular_frequencies)
        except InputError:
            raise
        except (np.linalg.LinAlgError, FloatingPointError, ValueError) as exc:
            # the batch failed as a whole: retry its conditions one by one so one bad entry costs only itself
            sol = _one_by_one(solve_batch, panels, K, k0[idx], beta_solve, options.irregular_frequencies, exc)

        def conj(a):
            a = np.array(a, dtype=complex, copy=True)
            a[neg] = np.conj(a[neg])
            return a

        phi, phi7c, phi7s = conj(sol.phi), conj(sol.phi7c), conj(sol.phi7s)
        om, om0, kk, bb, uu = omega[idx], omega0[idx], k0[idx], beta[idx], U[idx]
        Qc = radiation.section_coefficients(phi, sec, rho)
        Q[idx] = Qc
        wave = exciting._wave_panel_integrals(sec, kk, bb)
        FK[idx] = exciting.froude_krylov(sec, kk, bb, rho, g, wave=wave)
        if closed:  # n1 parts from the closed body (sections + end walls), Gauss's theorem
            FK[np.ix_(idx, _N1_DOF)] += (exciting.froude_krylov_n1_closed(sec, kk, bb, rho, g)
                                         - exciting.froude_krylov_n1_sections(sec, kk, bb, rho, g, wave=wave))
        SC["exact"][idx] = exciting.scattering_exact(sec, phi7c, phi7s, kk, bb, om, om0, uu, rho, g, ends=ends)
        SC["nsm"][idx] = exciting.scattering_nsm(sec, -Qc / rho, kk, bb, om, om0, uu, rho, g, ends=ends)
        SC["stf"][idx] = exciting.scattering_stf(sec, phi, kk, bb, om, om0, uu, rho, g, wave=wave, ends=ends)
        koch[idx] = conj(sol.kochin)
        koch7[idx] = conj(sol.kochin7)
        koch7n[idx] = conj(sol.kochin7_nsm)
        bad = np.asarray(getattr(sol, "failed", np.zeros(idx.size, bool)), bool)
        reason = getattr(sol, "reason", "2D solver reported no solution at this encounter frequency")
        for c in idx[bad]:
            failures.append((_index(c, shape), reason))
        failed[idx[bad]] = True
        yield Progress(ic + 1, total, "2D sections")

    # FK on the immersed end walls alone (transom, bulb cut), reported on its own; with end terms
    # included it is already part of FK through the closed-body n1 terms above
    FK_ends = exciting.froude_krylov_end_walls(walls, k0, beta, rho, g)

    # synthesis over all conditions (seed 001 (57)-(63), (99)-(115))
    H = radiation.radiation_3d(np.nan_to_num(Q), sec, omega, U)
    if include:  # end terms of the integration by parts (50) at the immersed ends
        H = H + radiation.end_terms(np.nan_to_num(Q), sec, omega, U, *ends)
    a_o, b_o = radiation.split(H, omega)
    lx, lz = float(part.LCG), float(part.OG)
    R = to_g.transfer_matrix(lx, lz)
    a_g, b_g = to_g.coefficients_to_g(a_o, R), to_g.coefficients_to_g(b_o, R)
    aw, lcf = float(hs.waterplane_area), float(hs.lcf)
    if options.end_terms != "seed":
        # c33, c35 from the same sections as the Froude-Krylov force, seed 001 (84), (103): the zero-order
        # long-wave balance of heave and pitch is then exact (GM, GM_L stay the hull's)
        aw, lcf = restoring.waterplane_of_sections(sec)
    C_g = restoring.restoring_about_g(rho, g, hs.volume, aw, lcf, lx, part.GM, part.GML)
    mass = rho * hs.volume
    M = mass_matrix(mass, part.kxx, part.kyy, part.kzz)
    if options.roll_damping_ratio > 0:
        b_g = b_g.copy()
        b_g[:, 3, 3] += roll_damping(options.roll_damping_ratio, a_g[:, 3, 3], M[3, 3], C_g[3, 3])
    A = system_matrix(a_g, b_g, C_g, M, omega)
    E_o = {m: FK + SC[m] for m in exciting.METHODS}
    E_g = {m: to_g.forces_to_g(E_o[m], R) for m in exciting.METHODS}
    X_g = {m: solve_motions(A, E_g[m]) for m in exciting.METHODS}
    X_o = {m: to_g.motions_to_o(X_g[m], R) for m in exciting.METHODS}

    # anything still not finite is a failure with a reason
    singular = ~failed & ~(np.all(np.isfinite(X_g["exact"]), axis=-1) & np.all(np.isfinite(a_g), axis=(-2, -1)))
    failures += [(_index(c, shape), "motion equations singular or not finite") for c in np.flatnonzero(singular)]
    failed |= singular
    for arr in (a_o, b_o, a_g, b_g):
        arr[failed] = np.nan
    for d in (E_o, E_g, X_g, X_o):
        for m in d:
            d[m][failed] = np.nan
    FK[failed] = np.nan
    FK_ends[failed] = np.nan
    failures.sort(key=lambda f: f[0])

    notes = list(getattr(hull, "notes", ()) or ())
    if respaced:
        notes.append(f"StripOptions.section_spacing='cosine': the hull's {hull.n_sections} sections were re-spaced "
                     "(cosine) for this run")
    if walls.x.size:
        if include:
            notes.append("an end station has an immersed section (transom or cut bulb), so the closed-end assumption "
                         "of seed 001 (50) does not hold: end terms included "
                         f"(end_terms={options.end_terms!r}): the Froude-Krylov "
                         "n1 terms of the closed body (sections and end walls; the walls alone are froude_krylov_ends) "
                         "and the transom terms of (50), (69) at the aft end")
        else:
            notes.append("an end station has an immersed section (transom or cut bulb): the closed-end assumption "
                         "of seed 001 (50) does not hold there; end_terms='seed': the strip sums carry no end terms, "
                         "and the Froude-Krylov force on the flat end walls is reported separately as froude_krylov_ends")
    elif closed and options.end_terms == "closed":
        notes.append("end_terms='closed': the Froude-Krylov n1 terms are those of the closed body, not seed 001's "
                     "n_x ds dx sums (docs/strip.md, Ends; Fig. 6's surge force moves by 4 % with it)")
    elif closed:
        notes.append("the strip sections do not close the body (their n_x ds dx do not integrate to zero): the "
                     "Froude-Krylov n1 terms are those of the closed body (docs/strip.md, Ends)")
    arrays = dict(added_mass=a_g, damping=b_g, added_mass_o=a_o, damping_o=b_o,
                  froude_krylov=FK @ R.T, froude_krylov_o=FK, froude_krylov_ends=FK_ends @ R.T,
                  froude_krylov_ends_o=FK_ends,
                  exciting=np.stack([E_g[m] for m in exciting.METHODS], axis=-2),
                  exciting_o=np.stack([E_o[m] for m in exciting.METHODS], axis=-2),
                  rao=np.stack([X_g[m] for m in exciting.METHODS], axis=-2),
                  rao_o=np.stack([X_o[m] for m in exciting.METHODS], axis=-2),
                  kochin=koch, kochin7=koch7, kochin7_nsm=koch7n, failed=failed)
    scalars = dict(rho=rho, B=float(part.B), mass=mass, volume=float(hs.volume),
                     waterplane_area=float(hs.waterplane_area), section_x=sec.x)
    result = StripResult(grid, arrays, C_g, scalars, particulars=part, options=options, notes=notes,
                         failures=failures)
    yield Progress(total, total, "done")
    return result


def solve_strip(hull, conditions, options=None, progress=None, rho=None, g=None):
    """Strip theory over speeds × headings × wavelengths (API.md): returns a StripResult.

    progress(done, total, stage) is called between batches; returning False cancels the run and
    raises engine.Cancelled.
    """
    gen = iter_strip(hull, conditions, options, rho=rho, g=g)
    while True:
        try:
            p = next(gen)
        except StopIteration as stop:
            return stop.value
        if progress is not None and progress(p.done, p.total, p.stage) is False:
            gen.close()
            raise Cancelled("strip run cancelled by the progress callback")
