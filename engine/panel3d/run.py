"""The 3D run as a long job: a generator of progress around a separate solver process.

Capytaine's Fortran kernels hold the GIL, so the solves run in a child process: a fresh interpreter
running engine/panel3d/worker.py, which inherits no Qt or thread state. The child solves one frequency at
a time and sends each one's arrays back; the generator yields ``Progress(done, total, "3d: …")`` after
each, and every 0.2 s while it waits, so a caller's cancel (engine.pipeline.drive, the GUI's worker) is
seen promptly. Closing the generator (a cancel) ends the child, and nothing is written: the cache entry is
written whole, once, after the last frequency (cache.py). Stages: :func:`plan` → solve (cache or child)
→ :func:`assemble`.
"""

from __future__ import annotations

import functools
import queue as queue_mod
import subprocess
import sys
import threading
from dataclasses import asdict, dataclass

import numpy as np

from .. import constants
from ..errors import InputError
from ..model import Conditions, Progress, StripOptions
from . import cache as cache_mod
from .mesh import DEFAULT_SPEC, HullMesh, MeshSpec, build_mesh, check_memory

ZERO_SPEED_NOTE = ("3D panel method (Capytaine) at zero speed only: no forward-speed terms; the 3D column is "
                   "absent at Fn > 0 (docs/3d.md)")
_POLL_S = 0.2


@dataclass(frozen=True, eq=False)
class Plan3D:
    """Everything decided before a solve: mesh, frequencies, the strip side's mass and restoring."""

    hull: object
    spec: MeshSpec
    mesh: HullMesh
    grid: object
    omega: np.ndarray  # (n_w,) rad/s
    headings_rad: np.ndarray  # (n_h,)
    cog: tuple  # G in SeaSheet's axes (LCG, 0, OG)
    rho: float
    g: float
    mass_matrix: np.ndarray
    restoring: np.ndarray
    roll_damping_ratio: float
    key: str
    notes: tuple


@functools.lru_cache(maxsize=1)
def capytaine_version() -> str | None:
    """Capytaine's version, or None when it is not installed (without importing it).

    Read once per process (the package metadata costs ~2 ms, and the window asks at every 3D run's start
    and end on its GUI thread); installing Capytaine takes effect at the next start."""
    from importlib import metadata

    try:
        return metadata.version("capytaine")
    except metadata.PackageNotFoundError:
        return None


def strip_mass_restoring(hull, options: StripOptions, rho: float, g: float):
    """(M, C) about G exactly as the strip synthesis builds them (engine.pipeline.synthesise)."""
    from ..pipeline import prepare
    from ..strip import restoring
    from ..strip.motions import mass_matrix

    p = prepare(hull, Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=1.0), options, rho, g)
    part, hs = p.particulars, p.hydrostatics
    aw, lcf = float(hs.waterplane_area), float(hs.lcf)
    if p.options.end_terms != "seed":
        aw, lcf = restoring.waterplane_of_sections(p.sec)
    C = restoring.restoring_about_g(p.rho, p.g, hs.volume, aw, lcf, float(part.LCG), part.GM, part.GML)
    M = mass_matrix(p.rho * hs.volume, part.kxx, part.kyy, part.kzz)
    return M, C


def plan(hull, conditions, *, panels=None, options=None, rho=None, g=None, memory_limit=None) -> Plan3D:
    """Check the inputs, build the mesh, refuse one that would not fit in memory, and key the cache.

    Raises engine.InputError: a Froude number other than 0 (the 3D is zero-speed), bad panel counts, or a
    mesh whose estimated memory exceeds what is available (``memory_limit`` bytes, else MemAvailable).
    """
    from ..results import ConditionGrid

    if not isinstance(conditions, Conditions):
        raise InputError.single("conditions", type(conditions).__name__, "an engine.Conditions")
    fr = np.asarray(conditions.froude, float)
    if np.any(fr != 0.0):
        raise InputError.single("froude", fr.tolist(), "0 only: the 3D panel method runs at zero speed (docs/3d.md)")
    spec = DEFAULT_SPEC if panels is None else panels
    if not isinstance(spec, MeshSpec):
        raise InputError.single("panels", spec, "an engine.panel3d.MeshSpec or None (the default mesh)")
    options = StripOptions() if options is None else options
    rho, g = constants.resolve(hull.rho if rho is None else rho, g)
    mesh = build_mesh(hull, spec)
    check_memory(mesh, memory_limit)
    part = hull.particulars
    grid = ConditionGrid.from_conditions(conditions, float(part.L), g)
    omega = np.asarray(grid.omega, float)
    headings = np.radians(np.asarray(grid.headings_deg, float))
    cog = (float(part.LCG), 0.0, float(part.OG))
    M, C = strip_mass_restoring(hull, options, rho, g)
    k = cache_mod.key(hull.to_dict(), mesh.digest(), omega, headings, rho, g, cog, capytaine_version())
    notes = (ZERO_SPEED_NOTE,
             f"3D mesh: {mesh.n_hull} hull + {mesh.n_lid} lid panels per half (MeshSpec {asdict(spec)}); "
             "port/starboard symmetry" + ("; waterline lid for irregular frequencies" if mesh.n_lid else
                                          "; no lid: irregular frequencies are not removed"),
             "3D added resistance at Fn = 0: the far-field (Maruo) mean drift force of Capytaine from the Kochin "
             "functions of the free body (docs/3d.md)")
    return Plan3D(hull, spec, mesh, grid, omega, headings, cog, rho, g, M, C, float(options.roll_damping_ratio), k,
                  notes)


def solve_all(mesh_arrays, cog, omega, headings_rad, rho, g, send) -> None:
    """Solve every frequency on one mesh, calling ``send(("freq", i, arrays))`` after each (or
    ``("fail", i, reason)``) and ``send(("done",))`` at the end. The body of the child process."""
    from .solve import capytaine_body, make_solver, solve_frequency

    mesh = HullMesh(*mesh_arrays)
    body = capytaine_body(mesh, cog)
    solver = make_solver()
    for i, w in enumerate(omega):
        try:
            send(("freq", i, solve_frequency(body, solver, float(w), headings_rad, rho, g)))
        except Exception as exc:  # a failed frequency does not kill the sweep (STYLE.md)
            send(("fail", i, f"{type(exc).__name__}: {exc}"))
    send(("done",))


def _empty(n_w: int, n_h: int) -> dict:
    from .solve import THETA

    n_t = THETA.size
    return {"added_mass": np.full((n_w, 6, 6), np.nan), "damping": np.full((n_w, 6, 6), np.nan),
            "froude_krylov": np.full((n_w, n_h, 6), np.nan + 0j), "diffraction": np.full((n_w, n_h, 6), np.nan + 0j),
            "kochin_radiation": np.full((n_w, 6, n_t), np.nan + 0j),
            "kochin_diffraction": np.full((n_w, n_h, n_t), np.nan + 0j), "failed": np.zeros(n_w, bool)}


def _put(store: dict, msg, reasons: dict) -> None:
    if msg[0] == "freq":
        _, i, out = msg
        for name in ("added_mass", "damping", "froude_krylov", "diffraction", "kochin_radiation",
                     "kochin_diffraction"):
            store[name][i] = out[name]
    elif msg[0] == "fail":
        _, i, reason = msg
        store["failed"][i] = True
        reasons[i] = reason


def iter_solve(p: Plan3D, *, process: bool = True):
    """The hydrodynamic arrays of the plan, per frequency (generator; returns (arrays, reasons)).

    ``process=False`` solves in this process (tests, scripts that want no child); cancel is then seen
    between frequencies only.
    """
    n_w, n_h = p.omega.size, p.headings_rad.size
    store, reasons = _empty(n_w, n_h), {}
    mesh_arrays = (np.array(p.mesh.vertices), np.array(p.mesh.faces), np.array(p.mesh.kind), p.spec)
    done = 0
    if not process:
        msgs = []
        from .solve import capytaine_body, make_solver, solve_frequency

        body, solver = capytaine_body(p.mesh, p.cog), make_solver()
        for i, w in enumerate(p.omega):
            try:
                msgs = [("freq", i, solve_frequency(body, solver, float(w), p.headings_rad, p.rho, p.g))]
            except Exception as exc:
                msgs = [("fail", i, f"{type(exc).__name__}: {exc}")]
            _put(store, msgs[0], reasons)
            yield Progress(i + 1, n_w, f"3d: frequency {i + 1} of {n_w}")
        return store, reasons
    from .worker import read_message, write_message

    child = subprocess.Popen([sys.executable, "-m", f"{__package__}.worker"], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    msgs: queue_mod.Queue = queue_mod.Queue()
    errors: list = []

    def pump():  # frames of the child's stdout into the queue, None at its end
        while (m := read_message(child.stdout)) is not None:
            msgs.put(m)
        msgs.put(None)

    reader = threading.Thread(target=pump, daemon=True)
    err = threading.Thread(target=lambda: errors.append(child.stderr.read()), daemon=True)
    reader.start()
    err.start()
    try:
        write_message(child.stdin, (mesh_arrays, p.cog, p.omega, p.headings_rad, p.rho, p.g))
        child.stdin.close()
        yield Progress(0, n_w, "3d: starting the solver process")
        while True:
            try:
                msg = msgs.get(timeout=_POLL_S)
            except queue_mod.Empty:
                yield Progress(done, n_w, f"3d: frequency {min(done + 1, n_w)} of {n_w}")
                continue
            if msg is None:
                child.wait(timeout=30)
                err.join(timeout=5)
                tail = (errors[0] if errors else b"").decode(errors="replace").strip().splitlines()[-3:]
                raise RuntimeError(f"the 3D solver process ended before its last frequency (exit code "
                                   f"{child.returncode}): " + " | ".join(tail))
            if msg[0] == "done":
                break
            _put(store, msg, reasons)
            done += 1
            yield Progress(done, n_w, f"3d: frequency {done} of {n_w} solved")
    finally:
        if child.poll() is None:
            child.terminate()  # our own child, by its handle; the cache is untouched (module docstring)
        try:
            child.wait(timeout=10)
        except subprocess.TimeoutExpired:
            child.kill()
            child.wait()
        for s in (child.stdout, child.stderr):
            s.close()
    return store, reasons


def assemble(p: Plan3D, store: dict, reasons: dict, cached: bool):
    """The :class:`PanelResult` from the per-frequency arrays: exciting = FK + diffraction, motions from
    the strip side's M and C with the 3D a, b (seed 001 (111)-(115)), roll damping as the strip's option."""
    from ..strip.motions import roll_damping, solve_motions, system_matrix
    from .drift import added_resistance
    from .result import PanelResult

    gr = p.grid
    n_h, n_w = p.headings_rad.size, p.omega.size
    a = np.broadcast_to(store["added_mass"][None], (n_h, n_w, 6, 6)).reshape(-1, 6, 6)
    b = np.broadcast_to(store["damping"][None], (n_h, n_w, 6, 6)).reshape(-1, 6, 6).copy()
    fk = np.swapaxes(store["froude_krylov"], 0, 1).reshape(-1, 6)  # (n_h·n_w, 6), heading-major (the grid's C order)
    dif = np.swapaxes(store["diffraction"], 0, 1).reshape(-1, 6)
    omega = np.tile(p.omega, n_h)
    if p.roll_damping_ratio > 0:
        b[:, 3, 3] += roll_damping(p.roll_damping_ratio, a[:, 3, 3], p.mass_matrix[3, 3], p.restoring[3, 3])
    E = fk + dif
    X = solve_motions(system_matrix(a, b, p.restoring, p.mass_matrix, omega), E)
    failed = np.tile(store["failed"], n_h)
    drift = np.full(failed.shape, np.nan)
    for i in np.flatnonzero(~store["failed"]):  # the far-field mean drift force per frequency, every heading
        rows = np.arange(n_h) * n_w + i
        drift[rows] = added_resistance(float(p.omega[i]), p.headings_rad, store["kochin_radiation"][i],
                                       store["kochin_diffraction"][i], X[rows], p.rho, p.g)
    arrays = {"added_mass": a.copy(), "damping": b, "froude_krylov": fk.copy(), "scattering": dif.copy(),
              "exciting": E, "rao": X, "failed": failed, "drift_surge": drift}
    beta = np.repeat(p.headings_rad, n_w)
    sym = (np.abs(np.sin(beta)) < 1e-12) & ~failed
    for name in ("froude_krylov", "scattering", "exciting", "rao"):  # engine.pipeline.zero_by_symmetry's rule
        arrays[name][np.ix_(np.flatnonzero(sym), [1, 3, 5])] = 0.0
    failures = [((0, h, i), reasons[i]) for h in range(n_h) for i in sorted(reasons)]
    part = p.hull.particulars
    info = {"rho": p.rho, "B": float(part.B), "mass": float(p.mass_matrix[0, 0]), "n_hull": p.mesh.n_hull,
            "n_lid": p.mesh.n_lid, "capytaine": capytaine_version(), "mesh": asdict(p.spec), "cached": cached}
    notes = p.notes + (("3D coefficients read from the cache (same hull, mesh, frequencies, Capytaine version)",)
                       if cached else ())
    if np.any(sym):
        notes += ("sway, roll and yaw are 0 by symmetry in head and following seas",)
    return PanelResult(gr, arrays, p.restoring, p.mass_matrix, info, notes=notes, failures=failures)


def iter_3d(hull, conditions, *, panels=None, options=None, rho=None, g=None, cache=True, cache_dir=None,
            process=True, memory_limit=None):
    """The 3D run as a generator of engine.Progress; returns the PanelResult (StopIteration.value).

    Parameters
    ----------
    hull : engine.Hull
    conditions : engine.Conditions
        Fn = 0 only; headings (deg) × wavelengths (λ/L).
    panels : MeshSpec, optional
        The mesh (:data:`DEFAULT_SPEC` when None).
    options : engine.StripOptions, optional
        Only ``roll_damping_ratio`` and the restoring's end-term choice are used (as the strip side's).
    cache : bool
        Read and write the on-disk cache (``cache_dir``, default :func:`cache.default_dir`).
    process : bool
        Solve in a child process (default; see the module docstring).
    memory_limit : int, optional
        Bytes a solve may use (default: MemAvailable now); a mesh estimated above it is refused.
    """
    if capytaine_version() is None:
        raise InputError.single("method", "3d", "an installed Capytaine: " + INSTALL_HINT)
    p = plan(hull, conditions, panels=panels, options=options, rho=rho, g=g, memory_limit=memory_limit)
    folder = cache_mod.default_dir() if cache_dir is None else cache_dir
    stored = cache_mod.load(folder, p.key) if cache else None
    if stored is not None:
        yield Progress(p.omega.size, p.omega.size, "3d: from the cache")
        return assemble(p, stored, {}, cached=True)
    store, reasons = yield from iter_solve(p, process=process)
    if cache and not store["failed"].any():
        cache_mod.store(folder, p.key, store)
    yield Progress(p.omega.size, p.omega.size, "3d: done")
    return assemble(p, store, reasons, cached=False)


INSTALL_HINT = "pip install 'seasheet[3d]' (Capytaine from PyPI)"


def solve_3d(hull, conditions, *, panels=None, options=None, progress=None, rho=None, g=None, cache=True,
             cache_dir=None, process=True, memory_limit=None):
    """The 3D panel result (zero speed) of ``hull`` over ``conditions``; see :func:`iter_3d`.

    ``progress(p)`` is called with each engine.Progress; returning False cancels (engine.Cancelled).
    """
    from ..pipeline import drive

    gen = iter_3d(hull, conditions, panels=panels, options=options, rho=rho, g=g, cache=cache, cache_dir=cache_dir,
                  process=process, memory_limit=memory_limit)
    value, _ = drive(gen, progress, what="3D run")
    return value

