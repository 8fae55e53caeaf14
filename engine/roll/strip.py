"""The strip run's hook: the viscous roll damping added to b44 about G (engine/pipeline.py, one call).

:func:`apply` takes the synthesis' coefficients about G, builds the hull's component model (Ikeda's from
the run's own sections, or the simplified method from the particulars), linearises it at the options'
roll amplitude or in regular waves of ``wave_amplitude_m`` (linearise.py), and returns b with the viscous
B44 added at [3, 3] and the :class:`RollLinearisation` the result carries as ``roll_damping``. The wave
part is the strip's own b44 and is not added again. The exciting force of the EXACT method drives the
iteration; the same b44 serves the NSM and STF motions.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import RangeWarning
from ..strip import motions, to_g
from . import linearise
from .components import RollDamping, model_for
from .options import viscous_method

_LAT = [1, 3, 5]

NAMES = {"ikeda": "Ikeda's components (friction, eddy, lift, bilge keels; docs/roll.md)",
         "simplified": "the simplified Ikeda method from the particulars (Kawahara, Maekawa & Ikeda; docs/roll.md)"}


def plan_notes(options, headings_deg) -> list[str]:
    """What a run says about its roll damping before any solve: the undamped warning or the model used."""
    method = viscous_method(options)
    if method is None:
        return [motions.ROLL_UNDAMPED_NOTE] if motions.roll_undamped(options.roll_damping_ratio, headings_deg) else []
    how = (f"iterated per condition to the roll amplitude consistent with regular waves of amplitude "
           f"{options.wave_amplitude_m:g} m (tolerance {linearise.TOL:g} relative, at most {linearise.MAX_ITER} "
           f"roll solves)" if options.wave_amplitude_m > 0 else
           f"linearised at a roll amplitude of {options.roll_amplitude_deg:g}°")
    extra = (f", plus {options.roll_damping_ratio:g} of critical (roll_damping_ratio)"
             if options.roll_damping_ratio > 0 else "")
    return [f"viscous roll damping (roll_damping={method!r}): {NAMES[method]} added to the strip's own wave "
            f"damping, {how}{extra}; the roll RAO holds for that amplitude (result.roll_damping)"]


@dataclass(frozen=True, eq=False)
class RollLinearisation:
    """What a strip run with viscous roll damping used, per flat condition (n_c,) in C order.

    ``components`` holds the equivalent linear B44 by component (the wave part the strip's own);
    ``roll_amplitude`` the amplitude each condition was linearised at (rad); ``converged`` and
    ``iterations`` the iteration's outcome (all True / 1 at a fixed amplitude). ``rao_roll(extra)``
    recomputes the EXACT roll RAO with any viscous b44 (0: without viscous damping).
    """

    method: str
    mode: str  # 'roll amplitude' | 'regular waves'
    wave_amplitude_m: float  # nan at a fixed roll amplitude
    components: RollDamping
    roll_amplitude: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    shape: tuple
    notes: tuple
    _A: np.ndarray  # (n_c, 3, 3) lateral system without viscous b44
    _E: np.ndarray  # (n_c, 3) lateral EXACT exciting force about G
    _omega: np.ndarray  # (n_c,) signed encounter frequency

    def rao_roll(self, extra=None) -> np.ndarray:
        """Complex roll RAO (rad/m), grid-shaped, with the viscous b44 ``extra`` (n_c,) added (None: the
        run's own; 0: without viscous damping)."""
        b = self.components.viscous if extra is None else np.broadcast_to(np.asarray(extra, float), self._omega.shape)
        return _solve(self._A, self._E, self._omega, b)[:, 1].reshape(self.shape)

    def model(self):
        """The component model used (for decay curves and stochastic linearisation)."""
        return self._model

    def grid(self, name: str) -> np.ndarray:
        """A component (or ``viscous``, ``total``, ``bilge_keel``) on the grid (n_speed, n_heading, n_wavelength)."""
        return np.asarray(getattr(self.components, name)).reshape(self.shape)


def _solve(A, E, omega, b):
    """Lateral motions (n, 3) with b added to the roll diagonal: (A + iω b e44) X = E."""
    As = A.copy()
    As[:, 1, 1] += 1j * omega * b
    ok = np.all(np.isfinite(As), axis=(1, 2)) & np.all(np.isfinite(E), axis=1)
    X = np.full(E.shape, np.nan + 0j)
    if np.any(ok):
        X[ok] = np.linalg.solve(As[ok], E[ok][..., None])[..., 0]
    return X


def apply(plan, a_g, b_g, C_g, M, FK, SC, R):
    """(b_g with the viscous B44 added, RollLinearisation or None); ``b_g`` (n_c, 6, 6) is not changed in place."""
    options = plan.options
    method = viscous_method(options)
    if method is None:
        return b_g, None
    omega = np.asarray(plan.omega, float)
    U = np.asarray(plan.U, float)
    n = omega.size
    model = model_for(plan.hull, method, plan.panels, plan.sec, rho=plan.rho, g=plan.g)
    wave = np.array(b_g[:, 3, 3], float)
    ratio = motions.roll_damping(options.roll_damping_ratio, a_g[:, 3, 3], M[3, 3], C_g[3, 3])
    b_sys = b_g.copy()
    b_sys[:, 3, 3] += ratio
    A = motions.system_matrix(np.nan_to_num(a_g), np.nan_to_num(b_sys), C_g, M, omega)[:, _LAT][:, :, _LAT]
    E = to_g.forces_to_g(FK + SC["exact"], R)[:, _LAT]

    def damping(phi):
        return sum(model.viscous(omega, phi, U).values())

    def response(b):
        return np.abs(_solve(A, E, omega, b)[:, 1])

    notes = []
    if options.wave_amplitude_m > 0:
        fp = linearise.regular_waves(damping, response, options.wave_amplitude_m, n)
        phi = np.where(np.isfinite(fp.x), np.maximum(fp.x, linearise.PHI_MIN), linearise.PHI_MIN)
        converged, iterations, mode, zeta = fp.converged, fp.iterations, "regular waves", options.wave_amplitude_m
        live = np.all(np.isfinite(E), axis=1)
        bad = np.flatnonzero(live & ~converged)
        if bad.size:
            idx = [tuple(int(i) for i in np.unravel_index(c, plan.shape)) for c in bad[:10]]
            notes.append(f"roll-damping iteration did not converge to {linearise.TOL:g} in {linearise.MAX_ITER} roll "
                         f"solves at {bad.size} condition(s) (index (speed, heading, wavelength): {idx}"
                         f"{' …' if bad.size > 10 else ''}); their damping is that of the last iterate")
    else:
        phi = np.full(n, math.radians(options.roll_amplitude_deg))
        converged, iterations, mode, zeta = np.ones(n, bool), np.ones(n, int), "roll amplitude", math.nan
    comps = model.viscous(omega, phi, U)
    for note in getattr(model, "notes", ()):  # the simplified method outside its ranges (engine.RangeWarning)
        warnings.warn(note, RangeWarning, stacklevel=4)
        notes.append(note)
    rd = RollDamping(method=method, omega=np.abs(omega), roll_amplitude=phi, speed=U, wave=wave, rho=plan.rho,
                     volume=float(plan.hydrostatics.volume), B=float(plan.particulars.B), g=plan.g,
                     notes=tuple(getattr(model, "notes", ())), **comps)
    b_new = b_g.copy()
    b_new[:, 3, 3] += rd.viscous
    rec = RollLinearisation(method=method, mode=mode, wave_amplitude_m=zeta, components=rd, roll_amplitude=phi,
                            converged=converged, iterations=iterations, shape=tuple(plan.shape), notes=tuple(notes),
                            _A=A, _E=E, _omega=omega)
    object.__setattr__(rec, "_model", model)
    return b_new, rec


def concat(records) -> RollLinearisation:
    """One :class:`RollLinearisation` from runs that differ only in their wavelengths (engine.concat_results)."""
    first = records[0]

    def join(get, tail=()):
        return np.concatenate([np.asarray(get(r)).reshape(tuple(r.shape) + tail) for r in records], axis=2).reshape(
            (-1,) + tail)

    c0 = first.components
    comp = {k: join(lambda r, k=k: getattr(r.components, k)) for k in
            ("omega", "roll_amplitude", "speed", "friction", "eddy", "lift", "wave", "bilge_keel_normal",
             "bilge_keel_hull")}
    rd = RollDamping(method=c0.method, rho=c0.rho, volume=c0.volume, B=c0.B, g=c0.g, notes=c0.notes, **comp)
    shape = tuple(first.shape[:2]) + (sum(r.shape[2] for r in records),)
    notes = list(dict.fromkeys(n for r in records for n in r.notes))
    rec = RollLinearisation(method=first.method, mode=first.mode, wave_amplitude_m=first.wave_amplitude_m,
                            components=rd, roll_amplitude=join(lambda r: r.roll_amplitude),
                            converged=join(lambda r: r.converged), iterations=join(lambda r: r.iterations),
                            shape=shape, notes=tuple(notes), _A=join(lambda r: r._A, (3, 3)),
                            _E=join(lambda r: r._E, (3,)), _omega=join(lambda r: r._omega))
    object.__setattr__(rec, "_model", first._model)
    return rec
