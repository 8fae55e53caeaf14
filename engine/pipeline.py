"""The strip-theory run over speeds × headings × wavelengths: the only loop over conditions.

``iter_strip`` is a generator: it yields :class:`engine.model.Progress` between batches of the 2D
solver and returns the :class:`engine.results.StripResult` as ``StopIteration.value``. It runs four
stages, each a function of the records before it:

1. :func:`prepare` checks the inputs and decides everything before any solve (:class:`StripPlan`);
2. :func:`solve_sections` runs the 2D solves, yielding Progress (:class:`SectionSolutions`);
3. :func:`synthesise` builds the 3D coefficients, forces and motions (:class:`Synthesis`);
4. :func:`assemble` labels them as the StripResult.

All conditions' encounter wavenumbers go to ``engine.bem2d.solve_batch`` together, in chunks sized
to bound memory; the synthesis (seed 001 §4-§5) is vectorised over all conditions. :func:`drive` runs a
generator of progress to its end, relaying progress, honouring cancel and collecting warnings; it is
the one such loop (``solve_strip``, the CLI and the GUI worker use it).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import constants
from .errors import Cancelled, InputError
from .gc_exit import register as register_exit_collect
from .memory import keep_freed_memory
from .model import Conditions, Progress, StripOptions
from .native import helper_thread, spare_core
from .results import ConditionGrid, StripResult
from .strip import exciting, radiation, restoring, to_g
from .strip.motions import mass_matrix, roll_damping, solve_motions, system_matrix
from .strip.sections import EndWalls, SectionData, end_walls, section_data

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


# --------------------------------------------------------------------------------------------------
# stage 1: prepare (everything decided before any solve)


@dataclass(frozen=True, eq=False)
class StripPlan:
    """What :func:`prepare` decides before any solve; arrays over conditions are flat (n_c,) in C order."""

    hull: Any  # the hull of the run (re-spaced when StripOptions.section_spacing asks for it)
    options: StripOptions
    rho: float  # water density, kg/m³
    g: float  # gravity, m/s²
    respaced: bool  # the hull's sections were re-spaced (cosine) for this run
    particulars: Any  # hull.particulars
    hydrostatics: Any  # hull.hydrostatics()
    L: float  # ship length, m
    panels: Any  # PanelSet of the run
    sec: SectionData  # section quadrature of the panels
    walls: EndWalls  # immersed end walls (transom, bulb cut), docs/strip.md 'Ends'
    include: bool  # end terms of (50), (69) included (an immersed end and end_terms != 'seed')
    ends: tuple | None  # (station index, outward sign) of the aft walls that carry the transom terms
    closed: bool  # Froude-Krylov n1 terms from the closed body (docs/strip.md "Ends")
    grid: ConditionGrid  # the conditions and their encounter frequencies (the result's grid)
    shape: tuple[int, int, int]  # (n_speed, n_heading, n_wavelength)
    froude: np.ndarray  # (n_s,) Froude numbers
    headings_deg: np.ndarray  # (n_h,) wave headings, deg
    wavelength_ratios: np.ndarray  # (n_w,) λ/L
    U: np.ndarray  # (n_c,) ship speed, m/s
    beta: np.ndarray  # (n_c,) heading, rad
    k0: np.ndarray  # (n_c,) wavenumber 2π/λ, 1/m
    omega0: np.ndarray  # (n_c,) wave frequency, rad/s
    omega: np.ndarray  # (n_c,) signed encounter frequency, rad/s (seed 001 (3))
    region: np.ndarray  # (n_c,) Note 1's region label
    failed: np.ndarray  # (n_c,) bool: cannot be solved at all (ω = 0, (N.4))
    failures: tuple  # ((i_speed, i_heading, i_wavelength), reason) of the failed conditions
    chunks: tuple  # index arrays into the flat conditions, one 2D batch each (memory-bounded)
    notes: tuple  # notes of the run that depend only on this plan
    k_grid: np.ndarray | None = None  # frequency-grid mode: the grid wavenumbers (engine.bem2d.grid), else None

    @property
    def steps(self) -> int:
        """Progress steps of the run: one per chunk, one for the synthesis."""
        return len(self.chunks) + 1


def prepare(hull, conditions, options=None, rho=None, g=None) -> StripPlan:
    """Check the inputs and decide everything before any solve: the :class:`StripPlan`.

    The hull (re-spaced when ``options.section_spacing == 'cosine'``), its panels and section quadrature;
    the immersed end walls and which end terms apply (seed 001 (50), (68), (69); docs/strip.md "Ends");
    the conditions flattened in C order over (speed, heading, wavelength) with k0 = 2π/λ and the signed
    encounter frequency ω = ω0 − k0 U cosβ of seed 001 (3); ω = 0 ((N.4)) fails here with its reason.
    Raises engine.InputError naming every bad field.
    """
    keep_freed_memory()  # issue 14: large freed arrays reused, not faulted in anew (engine/memory.py)
    register_exit_collect()  # issue 14: a cheap interpreter exit (engine/gc_exit.py)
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
    # immersed end sections (transom, bulb cut at the last station): docs/strip.md 'Ends'
    walls = end_walls(panels)
    include = options.end_terms != "seed" and walls.x.size > 0
    # transom terms of (50), (69) at the downstream (aft) end only, where the flow leaves the hull (STF 1970);
    # an immersed forward end (a bulb cut at the FP) is the truncation of a body that closes ahead of it
    aft = walls.sign < 0
    ends = (walls.index[aft], walls.sign[aft]) if include else None
    # n1 parts of the FK from the closed body wherever the strip sections do not close it (docs/strip.md "Ends")
    closed = options.end_terms == "closed" or (
        options.end_terms == "include" and (walls.x.size > 0 or not sections_close(sec)))

    # conditions (n_s, n_h, n_w) flattened in C order, seed 001 (1), (3): the result's own grid
    grid = ConditionGrid.from_conditions(conditions, L, g)
    shape, U, beta, k0 = grid.shape, grid.U, grid.beta, grid.k0
    omega0, omega, region = np.sqrt(g * k0), grid.omega_e.ravel(), grid.region.ravel()
    failed = region == "zero"
    failures = tuple((_index(c, shape), "encounter frequency ω = 0 (U cos β equals the phase speed, seed 001 (N.4))")
                     for c in np.flatnonzero(failed))

    # chunks of the 2D solves, sized to bound memory (one empty chunk when nothing is to be solved)
    todo = np.flatnonzero(~failed)
    chunk = max(1, _CHUNK_ELEMENTS // max(1, panels.n_sections * panels.n_panels**2))
    chunks = tuple(todo[ic * chunk:(ic + 1) * chunk] for ic in range(max(1, math.ceil(todo.size / chunk))))
    # frequency-grid mode: one log-even K grid over the whole run (every chunk interpolates on it)
    k_grid = _k_grid(omega[todo] ** 2 / g, options.frequency_grid) if options.frequency_grid else None
    notes = _plan_notes(hull, options, respaced, walls, include, closed, grid.headings_deg)
    if k_grid is not None:
        notes += (f"StripOptions.frequency_grid={options.frequency_grid}: the 2D sections were solved at "
                  f"{k_grid.size} encounter wavenumbers K = {k_grid[0]:.4g}…{k_grid[-1]:.4g} 1/m (log-even) and "
                  "interpolated in log K to every condition (docs/strip.md, Frequency grid)",)

    return StripPlan(
        hull=hull, options=options, rho=rho, g=g, respaced=respaced, particulars=part, hydrostatics=hs, L=L,
        panels=panels, sec=sec, walls=walls, include=include, ends=ends, closed=closed, grid=grid, shape=shape,
        froude=grid.froude, headings_deg=grid.headings_deg, wavelength_ratios=grid.wavelength_ratios, U=U,
        beta=beta, k0=k0,
        omega0=omega0, omega=omega, region=region, failed=failed, failures=failures, chunks=chunks,
        notes=notes, k_grid=k_grid)


def _k_grid(K, n):
    """The grid wavenumbers of StripOptions.frequency_grid = n for the run's encounter wavenumbers K."""
    from .bem2d.grid import wavenumber_grid  # engine.bem2d loads the compiled solver: only when asked

    return wavenumber_grid(K, n)


def _plan_notes(hull, options, respaced, walls, include, closed, headings_deg=()) -> tuple[str, ...]:
    """The notes a run carries whatever its solves give: the hull's own, re-spacing, ends, undamped roll."""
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
    from .roll.strip import plan_notes as roll_notes  # issue 15: the undamped warning or the viscous model used

    notes += roll_notes(options, headings_deg)
    return tuple(notes)


# --------------------------------------------------------------------------------------------------
# stage 2: the section solves (the generator part)


@dataclass(frozen=True, eq=False)
class SectionSolutions:
    """Per-condition results of the 2D section solves (NaN where a condition has none); n_c flat conditions."""

    Q: np.ndarray  # (n_c, n_sec, 4, 4) section coefficients A + B/(iω), seed 001 (61)
    fk: np.ndarray  # (n_c, 6) Froude-Krylov force about O, (65)-(68) (closed-body n1 terms where plan.closed)
    scattering: dict  # {method: (n_c, 6)} scattering force about O, (69)-(82)
    kochin: np.ndarray  # (n_c, n_sec, 4) radiation Kochin functions of the sections
    kochin7: np.ndarray  # (n_c, n_sec, 2) diffraction Kochin functions
    kochin7_nsm: np.ndarray  # (n_c, n_sec, 2) NSM diffraction Kochin functions
    failed: np.ndarray  # (n_c,) bool: no section solution (the plan's failures and the solver's)
    failures: tuple  # ((i_speed, i_heading, i_wavelength), reason) for every failed condition so far


def _conj(a, neg):
    """Copy of ``a`` (complex) with the entries of the ω < 0 conditions conjugated (encounter.py)."""
    a = np.array(a, dtype=complex, copy=True)
    a[neg] = np.conj(a[neg])
    return a


def solve_sections(plan: StripPlan):
    """The 2D section solves of every condition, chunk by chunk: a generator of Progress.

    Returns (as StopIteration.value) the :class:`SectionSolutions`: per condition the section coefficients
    Q of seed 001 (61), the Froude-Krylov force (65)-(68) and the scattering forces by EXACT (69)-(71),
    NSM (72)-(76) and STF (77)-(82), all about O, and the sections' Kochin functions. A condition with
    ω < 0 (region III) is solved at |ω| for the conjugate incident wave β + π and conjugated (Note 1,
    encounter.py). A batch the solver rejects is retried one condition at a time, so one bad entry costs
    only itself.
    """
    sec, rho, g, options, ends = plan.sec, plan.rho, plan.g, plan.options, plan.ends
    omega, omega0, k0, beta, U, shape = plan.omega, plan.omega0, plan.k0, plan.beta, plan.U, plan.shape
    n_cond, n_sec = omega.size, plan.panels.n_sections
    failures = list(plan.failures)
    failed = plan.failed.copy()
    Q = np.full((n_cond, n_sec, 4, 4), np.nan + 0j)
    FK = np.full((n_cond, 6), np.nan + 0j)
    SC = {m: np.full((n_cond, 6), np.nan + 0j) for m in exciting.METHODS}
    koch = np.full((n_cond, n_sec, 4), np.nan + 0j)
    koch7 = np.full((n_cond, n_sec, 2), np.nan + 0j)
    koch7n = np.full((n_cond, n_sec, 2), np.nan + 0j)

    total = plan.steps
    yield Progress(0, total, "2D sections")
    solve_batch = _solve_batch() if np.any(~plan.failed) else None
    # each distinct incident wave once (all speeds), on the helper thread while the first chunk is assembled
    waves_later = helper_thread().submit(exciting.wave_integrals_by_condition, sec, k0, beta) if spare_core() else None
    if waves_later is not None:
        waves = lambda idx: waves_later.result()(idx)  # noqa: E731
    else:
        waves = exciting.wave_integrals_by_condition(sec, k0, beta)

    def forces(idx, sol, neg):  # one chunk's sectional forces and Kochin functions: writes its rows
        phi, phi7c, phi7s = _conj(sol.phi, neg), _conj(sol.phi7c, neg), _conj(sol.phi7s, neg)
        om, om0, kk, bb, uu = omega[idx], omega0[idx], k0[idx], beta[idx], U[idx]
        Qc = radiation.section_coefficients(phi, sec, rho)
        Q[idx] = Qc
        wave = waves(idx)
        FK[idx] = exciting.froude_krylov(sec, kk, bb, rho, g, wave=wave)
        if plan.closed:  # n1 parts from the closed body (sections + end walls), Gauss's theorem
            FK[np.ix_(idx, _N1_DOF)] += (exciting.froude_krylov_n1_closed(sec, kk, bb, rho, g)
                                         - exciting.froude_krylov_n1_sections(sec, kk, bb, rho, g, wave=wave))
        SC["exact"][idx] = exciting.scattering_exact(sec, phi7c, phi7s, kk, bb, om, om0, uu, rho, g, ends=ends)
        SC["nsm"][idx] = exciting.scattering_nsm(sec, -Qc / rho, kk, bb, om, om0, uu, rho, g, ends=ends)
        SC["stf"][idx] = exciting.scattering_stf(sec, phi, kk, bb, om, om0, uu, rho, g, wave=wave, ends=ends)
        koch[idx] = _conj(sol.kochin, neg)
        koch7[idx] = _conj(sol.kochin7, neg)
        koch7n[idx] = _conj(sol.kochin7_nsm, neg)

    # a chunk's forces go to the helper thread while this one assembles the next chunk's matrices (each chunk
    # writes its own rows, the same computation wherever it runs: the same bits)
    pending = [] if waves_later is None else [waves_later]
    try:
        for ic, idx in enumerate(plan.chunks):
            if idx.size == 0:
                continue
            neg = omega[idx] < 0
            # ω < 0: solve at |ω| for the conjugate incident wave (β + π) and conjugate (encounter.py)
            beta_solve = np.where(neg, beta[idx] + np.pi, beta[idx])
            K = omega[idx] ** 2 / g
            try:
                sol = solve_batch(plan.panels, K, k0=k0[idx], beta=beta_solve, irregular=options.irregular_frequencies,
                                  **({} if plan.k_grid is None else {"k_grid": plan.k_grid}))
            except InputError:
                raise
            except (np.linalg.LinAlgError, FloatingPointError, ValueError) as exc:
                # the batch failed as a whole: retry its conditions one by one so one bad entry costs only itself
                sol = _one_by_one(solve_batch, plan.panels, K, k0[idx], beta_solve, options.irregular_frequencies, exc)
            if ic < len(plan.chunks) - 1 and spare_core():
                pending.append(helper_thread().submit(forces, idx, sol, neg))
            else:
                forces(idx, sol, neg)
            bad = np.asarray(getattr(sol, "failed", np.zeros(idx.size, bool)), bool)
            reason = getattr(sol, "reason", "2D solver reported no solution at this encounter frequency")
            for c in idx[bad]:
                failures.append((_index(c, shape), reason))
            failed[idx[bad]] = True
            yield Progress(ic + 1, total, "2D sections")
        for f in pending:
            f.result()  # raises what a chunk's forces raised
    finally:
        if pending:
            from concurrent import futures

            futures.wait(pending)  # a cancelled run leaves nothing writing behind it
    return SectionSolutions(Q=Q, fk=FK, scattering=SC, kochin=koch, kochin7=koch7, kochin7_nsm=koch7n,
                            failed=failed, failures=tuple(failures))


# --------------------------------------------------------------------------------------------------
# stage 3: synthesis


@dataclass(frozen=True, eq=False)
class Synthesis:
    """3D coefficients, forces and motions over the flat conditions (n_c); NaN at every failed condition."""

    added_mass_o: np.ndarray  # (n_c, 6, 6) about O
    damping_o: np.ndarray  # (n_c, 6, 6) about O
    added_mass: np.ndarray  # (n_c, 6, 6) about G
    damping: np.ndarray  # (n_c, 6, 6) about G (with the optional viscous roll damping)
    transfer: np.ndarray  # (6, 6) R of engine.strip.to_g: F^G = R F, X = Rᵀ X^G
    restoring: np.ndarray  # (6, 6) about G, seed 001 (103)
    mass: float  # ρ∇, kg
    mass_matrix: np.ndarray  # (6, 6) about G, seed 001 (112)
    system: np.ndarray  # (n_c, 6, 6) −ω²(M + a) + iω b + C of (111) (not NaN-masked)
    fk_o: np.ndarray  # (n_c, 6) Froude-Krylov force about O
    fk_ends_o: np.ndarray  # (n_c, 6) Froude-Krylov force on the immersed end walls alone, about O
    exciting_o: dict  # {method: (n_c, 6)} exciting force about O, (64)
    exciting_g: dict  # {method: (n_c, 6)} about G, (99)
    rao_g: dict  # {method: (n_c, 6)} motions about G, (111)-(115)
    rao_o: dict  # {method: (n_c, 6)} displacements of O, (90)
    failed: np.ndarray  # (n_c,) bool: every failed condition
    failures: tuple  # ((i_speed, i_heading, i_wavelength), reason) of every failed condition, in index order
    roll: Any = None  # the viscous roll damping used (engine/roll/strip.py RollLinearisation), or None


def synthesise(plan: StripPlan, sections: SectionSolutions) -> Synthesis:
    """The strip synthesis over all conditions: the :class:`Synthesis` (seed 001 §4-§5).

    Radiation coefficients about O by seed 001 (57)-(63) (plus the end terms of (50) where the plan includes
    them), moved to G by (107)-(109); restoring about G by (84), (103); the mass matrix (112); exciting
    forces E = FK + SC (64) moved to G by (99); the motion equations (111)-(115) solved about G and the
    displacements of O by (90). A condition whose motions or coefficients are not finite becomes a
    failure ("motion equations singular or not finite"); every failed condition is NaN throughout.
    """
    sec, rho, g, options, part, hs = plan.sec, plan.rho, plan.g, plan.options, plan.particulars, plan.hydrostatics
    omega, U, shape = plan.omega, plan.U, plan.shape
    FK, SC = sections.fk.copy(), sections.scattering
    # FK on the immersed end walls alone (transom, bulb cut), reported on its own; with end terms
    # included it is already part of FK through the closed-body n1 terms of the section stage
    FK_ends = exciting.froude_krylov_end_walls(plan.walls, plan.k0, plan.beta, rho, g)

    H = radiation.radiation_3d(np.nan_to_num(sections.Q), sec, omega, U)
    if plan.include:  # end terms of the integration by parts (50) at the immersed ends
        H = H + radiation.end_terms(np.nan_to_num(sections.Q), sec, omega, U, *plan.ends)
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
    from .roll.strip import apply as viscous_roll  # issue 15: viscous roll damping (docs/roll.md)

    b_g, roll = viscous_roll(plan, a_g, b_g, C_g, M, FK, SC, R)
    if options.roll_damping_ratio > 0:
        b_g = b_g.copy()
        b_g[:, 3, 3] += roll_damping(options.roll_damping_ratio, a_g[:, 3, 3], M[3, 3], C_g[3, 3])
    A = system_matrix(a_g, b_g, C_g, M, omega)
    E_o = {m: FK + SC[m] for m in exciting.METHODS}
    E_g = {m: to_g.forces_to_g(E_o[m], R) for m in exciting.METHODS}
    X_g = {m: solve_motions(A, E_g[m]) for m in exciting.METHODS}
    X_o = {m: to_g.motions_to_o(X_g[m], R) for m in exciting.METHODS}

    # anything still not finite is a failure with a reason
    failed = sections.failed.copy()
    singular = ~failed & ~(np.all(np.isfinite(X_g["exact"]), axis=-1) & np.all(np.isfinite(a_g), axis=(-2, -1)))
    failures = list(sections.failures)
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
    return Synthesis(added_mass_o=a_o, damping_o=b_o, added_mass=a_g, damping=b_g, transfer=R, restoring=C_g,
                     mass=mass, mass_matrix=M, system=A, fk_o=FK, fk_ends_o=FK_ends, exciting_o=E_o,
                     exciting_g=E_g, rao_g=X_g, rao_o=X_o, failed=failed, failures=tuple(failures), roll=roll)


# --------------------------------------------------------------------------------------------------
# stage 4: assemble


# sway, roll, yaw: the DOFs that change sign under the port-starboard mirror y -> -y
_ANTISYMMETRIC = [1, 3, 5]
SYMMETRY_NOTE = ("sway, roll and yaw are 0 by symmetry in head and following seas (β = 0°, 180°): the hull is "
                 "port-starboard symmetric and so is the wave, so these forces and motions vanish; they are set to "
                 "exactly 0 there (the solver leaves round-off near 1e-16 of the heave values)")


def zero_by_symmetry(arrays: dict, beta: np.ndarray, failed: np.ndarray) -> bool:
    """Set the antisymmetric DOFs (sway, roll, yaw) of the wave forces and motions to exactly 0 where
    sin β = 0 (head and following seas) and the condition is solved, in place; True when any is such.

    A strip hull is port-starboard symmetric (each section is a mirrored half contour), and at β = 0°,
    180° the incident wave is symmetric too, so the antisymmetric forces vanish and the antisymmetric
    motion equations, uncoupled from the symmetric ones, have the zero solution (seed 001 (111)-(115)).
    """
    sym = (np.abs(np.sin(beta)) < 1e-12) & ~failed  # (n_c,): a failed condition stays NaN
    if not np.any(sym):
        return False
    for name in ("froude_krylov", "froude_krylov_o", "froude_krylov_ends", "froude_krylov_ends_o", "exciting",
                 "exciting_o", "rao", "rao_o"):
        a = arrays[name]
        a[np.ix_(np.flatnonzero(sym), *[range(n) for n in a.shape[1:-1]], _ANTISYMMETRIC)] = 0.0
    return True


def assemble(plan: StripPlan, sections: SectionSolutions, synthesis: Synthesis) -> StripResult:
    """The :class:`engine.results.StripResult` of a run from its three stages: the per-condition arrays
    about G and O, methods stacked in the order of ``exciting.METHODS``, the antisymmetric DOFs that vanish
    by symmetry set to 0 (:func:`zero_by_symmetry`), and the notes and failures, complete."""
    hs, syn, R = plan.hydrostatics, synthesis, synthesis.transfer
    stack = lambda d: np.stack([d[m] for m in exciting.METHODS], axis=-2)  # noqa: E731  (n_c, 3, 6)
    arrays = dict(added_mass=syn.added_mass, damping=syn.damping, added_mass_o=syn.added_mass_o,
                  damping_o=syn.damping_o, froude_krylov=syn.fk_o @ R.T, froude_krylov_o=syn.fk_o,
                  froude_krylov_ends=syn.fk_ends_o @ R.T, froude_krylov_ends_o=syn.fk_ends_o,
                  exciting=stack(syn.exciting_g), exciting_o=stack(syn.exciting_o), rao=stack(syn.rao_g),
                  rao_o=stack(syn.rao_o), kochin=sections.kochin, kochin7=sections.kochin7,
                  kochin7_nsm=sections.kochin7_nsm, failed=syn.failed)
    notes = plan.notes + ((SYMMETRY_NOTE,) if zero_by_symmetry(arrays, plan.beta, syn.failed) else ())
    notes += () if syn.roll is None else syn.roll.notes  # the roll-damping iteration's misses (issue 15)
    scalars = dict(rho=plan.rho, B=float(plan.particulars.B), mass=syn.mass, volume=float(hs.volume),
                   waterplane_area=float(hs.waterplane_area), section_x=plan.sec.x)
    return StripResult(plan.grid, arrays, syn.restoring, scalars, particulars=plan.particulars,
                       options=plan.options, notes=notes, failures=syn.failures, roll_damping=syn.roll)


# --------------------------------------------------------------------------------------------------
# the run


def iter_strip(hull, conditions, options=None, rho=None, g=None):
    """Run the strip theory as a generator of progress; it returns the StripResult.

    Parameters
    ----------
    hull : engine.Hull
        The hull, its sections and mass properties.
    conditions : engine.Conditions
        Speeds (Froude numbers) × headings (deg) × wavelengths (λ/L).
    options : engine.StripOptions, optional
        Panels, spacing, irregular frequencies, end terms; the defaults when None.
    rho, g : float, optional
        Water density (kg/m³) and gravity (m/s²); None means the hull's density and
        ``engine.constants``' gravity.

    Yields
    ------
    engine.Progress
        ``(done, total, stage)`` between the batches of the 2D solver, and once at the end.

    Returns
    -------
    engine.StripResult
        As ``StopIteration.value``.

    Raises
    ------
    engine.InputError
        Every bad input, named.

    Notes
    -----
    The stages: :func:`prepare` -> :func:`solve_sections` (the yields) -> :func:`synthesise` ->
    :func:`assemble` (docs/strip.md); seed 001 §2-§5.
    """
    plan = prepare(hull, conditions, options, rho, g)
    sections = yield from solve_sections(plan)
    synthesis = synthesise(plan, sections)
    result = assemble(plan, sections, synthesis)
    yield Progress(plan.steps, plan.steps, "done")
    return result


def drive(gen, progress=None, cancelled=None, *, record_warnings=False, what="run"):
    """Run a generator of progress to its end: returns ``(value, warnings)``.

    gen: a generator that yields progress (e.g. :class:`engine.model.Progress`) and returns its value
    (``StopIteration.value``), such as :func:`iter_strip`.
    progress: ``progress(p)`` is called with each yield; returning ``False`` (exactly) cancels.
    cancelled: ``cancelled()`` is asked before each step; true cancels (e.g. ``threading.Event.is_set``).
    record_warnings: collect the warnings raised while the generator runs and return them (a list of
    ``warnings.WarningMessage``); otherwise they propagate as usual and the list is empty. Recording uses
    ``warnings.catch_warnings``, which changes process-wide state: leave it off in a worker thread.
    what: the run's name in the message of engine.Cancelled.

    A cancelled run raises engine.Cancelled. The generator is closed whatever ends the run.
    """
    try:
        if not record_warnings:
            return _step_through(gen, progress, cancelled, what), []
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            value = _step_through(gen, progress, cancelled, what)
        return value, list(caught)
    finally:
        gen.close()


def _step_through(gen, progress, cancelled, what):
    """The loop of :func:`drive`: next() until StopIteration, relaying each yield and checking cancel."""
    while True:
        if cancelled is not None and cancelled():
            raise Cancelled(f"{what} cancelled")
        try:
            p = next(gen)
        except StopIteration as stop:
            return stop.value
        if progress is not None and progress(p) is False:
            raise Cancelled(f"{what} cancelled by the progress callback")


def solve_strip(hull, conditions, options=None, progress=None, rho=None, g=None):
    """Strip theory (Kashiwagi's INSM, seed 001) over speeds × headings × wavelengths.

    Parameters
    ----------
    hull : engine.Hull
        The hull, its sections and mass properties.
    conditions : engine.Conditions
        Speeds (Froude numbers) × headings (deg) × wavelengths (λ/L).
    options : engine.StripOptions, optional
        Panels, spacing, irregular frequencies, end terms; the defaults when None.
    progress : callable, optional
        ``progress(done, total, stage)`` is called between batches; returning False cancels.
    rho, g : float, optional
        Water density (kg/m³) and gravity (m/s²); None means the hull's and ``engine.constants``'.

    Returns
    -------
    engine.StripResult
        Coefficients, forces and motions on the (n_speed, n_heading, n_wavelength) grid, about G.

    Raises
    ------
    engine.InputError
        Every bad input, named.
    engine.Cancelled
        When ``progress`` returns False.

    Examples
    --------
    >>> from seasheet import engine
    >>> hull = engine.example_hull("modified-wigley").with_sections(20)
    >>> r = engine.solve_strip(hull, engine.Conditions(froude=0.2, headings_deg=180, wavelength_ratios=1.0),
    ...                        engine.StripOptions(n_panels=10))
    >>> r.rao().shape
    (1, 1, 1, 6)
    """
    relay = None if progress is None else (lambda p: progress(p.done, p.total, p.stage))
    return drive(iter_strip(hull, conditions, options, rho=rho, g=g), relay, what="strip run")[0]
