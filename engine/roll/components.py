"""Ikeda's roll damping by component for a hull, and the simplified method in the same form.

    B44,eq = B_F + B_W + B_E + B_L + B_BKN + B_BKH        ROLL.md (2), equivalent linear, N·m·s/rad

Friction (friction.py) and lift (lift.py) for the whole ship; eddy (eddy.py) and bilge keels
(bilge_keel.py) per section, integrated along x over the hull (eddy) or over the keels' span (keels);
wave (wave.py) is the strip solution's own B44 about G. :class:`IkedaModel` and :class:`SimplifiedModel`
give the viscous components for arrays of (ω, φ_a, U); :func:`roll_damping` is the public call
(API.md: ``engine.roll_damping(hull, omega, roll_amplitude, froude=0.0, method="ikeda")``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import bilge_keel, eddy, friction, lift, nondim
from .geometry import RollSections, roll_sections
from .simplified import simplified

COMPONENTS = ("friction", "eddy", "lift", "wave", "bilge_keel_normal", "bilge_keel_hull")
VISCOUS = ("friction", "eddy", "lift", "bilge_keel_normal", "bilge_keel_hull")
LABELS = {
    "friction": "friction (Kato, speed factor 1 + 4.1 U/(ωL))",
    "eddy": "eddy (naked hull, speed factor (0.04K)²/(1+(0.04K)²))",
    "lift": "hull lift",
    "wave": "wave (the strip solution's B44)",
    "bilge_keel_normal": "bilge keels, normal force",
    "bilge_keel_hull": "bilge keels, hull pressure",
}


def keel_weights(x: np.ndarray, x1: float, x2: float, n: int = 401) -> np.ndarray:
    """(n_sec,) weights w with Σ w f(x_i) ≈ ∫_{x1}^{x2} f dx for f linear between the stations x."""
    xs = np.linspace(x1, x2, n)
    tw = np.full(n, (x2 - x1) / (n - 1))
    tw[[0, -1]] *= 0.5
    j = np.clip(np.searchsorted(x, xs) - 1, 0, x.size - 2)
    t = np.clip((xs - x[j]) / (x[j + 1] - x[j]), 0.0, 1.0)
    w = np.zeros(x.size)
    np.add.at(w, j, tw * (1 - t))
    np.add.at(w, j + 1, tw * t)
    return w


@dataclass(frozen=True, eq=False)
class RollDamping:
    """Equivalent linear roll damping by component, N·m·s/rad, over conditions (n,).

    ``wave`` is the strip solution's own B44 about G (or the simplified method's); ``b_hat(name)`` gives
    B̂ = B/(ρ∇B²)·√(B/2g) (ROLL.md (1)); ``viscous`` is everything but the wave part.
    """

    method: str  # 'ikeda' | 'simplified'
    omega: np.ndarray  # (n,) roll (encounter) frequency, rad/s
    roll_amplitude: np.ndarray  # (n,) rad: the amplitude each value is linearised at
    speed: np.ndarray  # (n,) ship speed, m/s
    friction: np.ndarray
    eddy: np.ndarray
    lift: np.ndarray
    wave: np.ndarray
    bilge_keel_normal: np.ndarray
    bilge_keel_hull: np.ndarray
    rho: float
    volume: float
    B: float
    g: float
    notes: tuple = ()

    @property
    def bilge_keel(self) -> np.ndarray:
        """B_BKN + B_BKH."""
        return self.bilge_keel_normal + self.bilge_keel_hull

    @property
    def viscous(self) -> np.ndarray:
        """B_F + B_E + B_L + B_BK: what is added to the strip's wave damping."""
        return self.friction + self.eddy + self.lift + self.bilge_keel

    @property
    def total(self) -> np.ndarray:
        """B44,eq, ROLL.md (2)."""
        return self.viscous + self.wave

    def b_hat(self, name: str = "total") -> np.ndarray:
        """Non-dimensional B̂ of a component (or ``bilge_keel``, ``viscous``, ``total``), ROLL.md (1)."""
        return nondim.b_hat(getattr(self, name), self.rho, self.volume, self.B, self.g)

    def as_dict(self) -> dict[str, np.ndarray]:
        """{component: B44} for the six components (N·m·s/rad)."""
        return {k: getattr(self, k) for k in COMPONENTS}


class IkedaModel:
    """Ikeda's viscous components of one hull: geometry decided once, evaluated for arrays (ω, φ_a, U).

    Parameters: the hull's :class:`RollSections`, particulars (L, B, d, Cb, Cm, OG with OG + down), the
    bilge keels or None and the hull's ends (x_aft, x_fwd); rho, nu (kinematic viscosity).
    """

    method = "ikeda"

    def __init__(self, sections: RollSections, L, B, d, Cb, Cm, OG, keels, rho, nu):
        self.sections, self.L, self.B, self.d, self.Cb, self.Cm, self.OG = sections, L, B, d, Cb, Cm, OG
        self.keels, self.rho, self.nu = keels, rho, nu
        self.S_f = sections.wetted_surface if sections.wetted_surface > 0 else friction.wetted_surface(L, B, d, Cb)
        self.r_f = friction.mean_radius(self.S_f, L, Cb, OG)
        s = sections
        self.w_keel = None if keels is None else keel_weights(s.x, *keels.span())

    def viscous(self, omega, phi_a, U) -> dict[str, np.ndarray]:
        """{friction, eddy, lift, bilge_keel_normal, bilge_keel_hull} (n,) for ω, φ_a (rad), U broadcast to (n,)."""
        omega, phi_a, U = (np.asarray(a, float) for a in np.broadcast_arrays(np.abs(omega), np.abs(phi_a), U))
        phi_a = np.maximum(phi_a, 1e-9)
        s, rho = self.sections, self.rho
        w, ph = omega[..., None], phi_a[..., None]  # (n, 1) against sections (n_sec,)
        out = {"friction": friction.friction(rho, self.S_f, self.r_f, omega, phi_a, U, self.L, self.nu)}
        be0 = eddy.sectional_eddy(rho, s.breadth, s.draught, s.sigma, s.bilge_radius, self.OG, w, ph, s.circular)
        out["eddy"] = (be0 @ s.wx) * eddy.speed_factor(omega, U, self.L)
        out["lift"] = lift.lift(rho, self.L, self.B, self.d, self.Cm, self.OG, U) * np.ones_like(omega)
        if self.keels is None:
            out["bilge_keel_normal"] = out["bilge_keel_hull"] = np.zeros_like(omega)
        else:
            bn, bh = bilge_keel.sectional_bilge_keel(rho, s.breadth, s.draught, s.sigma, s.bilge_radius, self.OG,
                                                     self.keels.breadth, w, ph)
            out["bilge_keel_normal"], out["bilge_keel_hull"] = bn @ self.w_keel, bh @ self.w_keel
        return out


class SimplifiedModel:
    """The simplified Ikeda method (simplified.py) in the interface of :class:`IkedaModel`.

    Zero speed by KMI; at speed (ROLL.md §3 'Speed extension') the hull lift (15) is added and the
    friction and eddy parts take the speed factors (12) and (28). ``wave`` gives its own B̂_W (used on the
    formula side only: a strip run keeps its own wave damping).
    """

    method = "simplified"

    def __init__(self, L, B, d, Cb, Cm, OG, keels, rho, nu, g):
        self.L, self.B, self.d, self.Cb, self.Cm, self.OG, self.keels = L, B, d, Cb, Cm, OG, keels
        self.rho, self.nu, self.g = rho, nu, g
        self.volume = L * B * d * Cb  # the method's own ∇ (its B̂ is referred to ρ L B³ d Cb)
        self.notes = ()

    def _run(self, omega, phi_a):
        lk, bk = (0.0, 0.0) if self.keels is None else (self.keels.length, self.keels.breadth)
        r = simplified(self.L, self.B, self.d, self.Cb, self.Cm, self.OG, omega, phi_a, lk, bk, self.nu, self.g,
                       warn=False)
        self.notes = r.notes
        return r

    def _dim(self, b):
        return nondim.b_dim(b, self.rho, self.volume, self.B, self.g)

    def viscous(self, omega, phi_a, U) -> dict[str, np.ndarray]:
        """As :meth:`IkedaModel.viscous`, from the particulars."""
        omega, phi_a, U = (np.asarray(a, float) for a in np.broadcast_arrays(np.abs(omega), np.abs(phi_a), U))
        r = self._run(omega, phi_a)
        bk = self._dim(r.bilge_keel)
        return {"friction": self._dim(r.friction) * friction.speed_factor(omega, U, self.L),
                "eddy": self._dim(r.eddy) * eddy.speed_factor(omega, U, self.L),
                "lift": lift.lift(self.rho, self.L, self.B, self.d, self.Cm, self.OG, U) * np.ones_like(omega),
                "bilge_keel_normal": bk, "bilge_keel_hull": np.zeros_like(bk)}

    def wave(self, omega, U):
        """The method's B_W (N·m·s/rad) with Ikeda's speed factor (14) (wave.py)."""
        from .wave import speed_factor

        omega, U = np.broadcast_arrays(np.abs(np.asarray(omega, float)), np.asarray(U, float))
        return self._dim(self._run(omega, np.full(omega.shape, 0.1)).wave) * speed_factor(omega, U, self.d, self.g)


def model_for(hull, method: str, panels=None, sec=None, rho=None, nu=None, g=None):
    """The :class:`IkedaModel` or :class:`SimplifiedModel` of a hull (its panels and sections for Ikeda)."""
    from .. import constants

    part = hull.particulars
    rho = hull.rho if rho is None else rho
    nu = constants.NU if nu is None else nu
    g = constants.G if g is None else g
    keels = getattr(hull, "bilge_keels", None)
    if method == "simplified":
        return SimplifiedModel(part.L, part.B, part.d, part.Cb, part.Cm, part.OG, keels, rho, nu, g)
    if panels is None:
        from ..strip.sections import section_data

        panels = hull.panels(30)
        sec = section_data(panels)
    return IkedaModel(roll_sections(panels, sec, float(part.OG)), part.L, part.B, part.d, part.Cb, part.Cm,
                      float(part.OG), keels, rho, nu)


def strip_wave_b44(hull, omega, froude: float, n_panels: int = 30, rho=None, g=None) -> np.ndarray:
    """The strip solution's own roll damping about G at roll frequencies ω and Froude number Fn.

    A beam-sea run (β = 90°, where the encounter frequency is the wave frequency) at λ = 2πg/ω²; the
    strip radiation coefficients depend on (ω, U) only (seed 001 (57)-(63)). (n,) N·m·s/rad.
    """
    from .. import constants
    from ..model import Conditions, StripOptions
    from ..pipeline import solve_strip

    g = constants.G if g is None else g
    omega = np.atleast_1d(np.abs(np.asarray(omega, float)))
    L = float(hull.particulars.L)
    lam = 2.0 * math.pi * g / omega**2 / L
    r = solve_strip(hull, Conditions(froude=froude, headings_deg=90.0, wavelength_ratios=lam),
                    StripOptions(n_panels=n_panels), rho=rho, g=g)
    return np.asarray(r.damping[0, 0, :, 3, 3], float)


def roll_damping(hull, omega, roll_amplitude, froude=0.0, method="ikeda", *, n_panels=30, rho=None, g=None,
                 nu=None) -> RollDamping:
    """Roll damping by component of a hull at roll frequencies ω and roll amplitudes φ_a.

    Parameters
    ----------
    hull : engine.Hull
        With its bilge keels (``hull.with_bilge_keels``) if it has any.
    omega : float or array
        Roll (encounter) frequency, rad/s, > 0.
    roll_amplitude : float or array
        Roll amplitude φ_a, rad, > 0; broadcasts with ω.
    froude : float, default 0.0
        Froude number of the ship speed.
    method : {'ikeda', 'simplified'}, default 'ikeda'
        Ikeda's components from the hull's sections (the wave part from a strip run of the hull), or the
        simplified Ikeda method from the particulars (every part from its regressions; an
        engine.RangeWarning outside their ranges).
    n_panels, rho, g, nu
        Panels per half section of the strip run; water density, gravity, kinematic viscosity (None:
        the hull's and ``engine.constants``').

    Returns
    -------
    RollDamping
        ``friction``, ``eddy``, ``lift``, ``wave``, ``bilge_keel_normal``, ``bilge_keel_hull``
        (``.bilge_keel``, ``.viscous``, ``.total``) in N·m·s/rad, flattened to (n,), and ``b_hat(name)``.

    Raises
    ------
    engine.InputError
        Naming a bad ω, φ_a, Froude number or method.

    Examples
    --------
    >>> from seasheet import engine
    >>> hull = engine.example_hull("modified-wigley").with_sections(20)
    >>> r = engine.roll_damping(hull, omega=[5.0, 6.0], roll_amplitude=0.1, n_panels=10)
    >>> r.total.shape, bool(r.eddy[0] > 0), float(r.lift[0])
    ((2,), True, 0.0)
    """
    import warnings

    from .. import constants
    from ..errors import Problems, RangeWarning

    p = Problems()
    try:
        w, ph = (np.ravel(a).astype(float) for a in np.broadcast_arrays(omega, roll_amplitude))
    except (TypeError, ValueError):
        raise_ = True
        w = ph = np.array([])
    else:
        raise_ = False
    if raise_ or w.size == 0 or not np.all(np.isfinite(w) & (w > 0)):
        p.add("omega", omega, "roll frequencies > 0 rad/s (finite numbers broadcasting with roll_amplitude)")
    if raise_ or not np.all(np.isfinite(ph) & (ph > 0)):
        p.add("roll_amplitude", roll_amplitude, "roll amplitudes > 0 rad")
    if not (isinstance(froude, (int, float)) and math.isfinite(froude) and 0 <= froude <= 1):
        p.add("froude", froude, "a Froude number in [0, 1]")
    if method not in ("ikeda", "simplified"):
        p.add("method", method, "'ikeda' or 'simplified'")
    p.raise_if_any()
    rho_, g_ = constants.resolve(hull.rho if rho is None else rho, g)
    part = hull.particulars
    U = froude * math.sqrt(g_ * part.L)
    model = model_for(hull, method, rho=rho_, nu=nu, g=g_)
    visc = model.viscous(w, ph, U)
    if method == "simplified":
        wave = model.wave(w, U)
        for n in model.notes:
            warnings.warn(n, RangeWarning, stacklevel=2)
        volume = model.volume
    else:
        wave = strip_wave_b44(hull, w, froude, n_panels, rho=rho_, g=g_)
        volume = float(hull.hydrostatics().volume)
    return RollDamping(method=method, omega=w, roll_amplitude=ph, speed=np.full(w.shape, U), wave=wave,
                       rho=rho_, volume=volume, B=float(part.B), g=g_, notes=tuple(getattr(model, "notes", ())),
                       **visc)
