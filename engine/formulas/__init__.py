"""Seed 000's simplified formulas, completed (FK, restoring, RAO, empirical added resistance).

``solve_formulas(particulars, conditions)`` evaluates every closed form on the whole
(n_speed, n_heading, n_wavelength) grid at once (numpy, no loop over points) and converts from seed
000's frame (x from G, y port, z up, phase at G) to the engine's at the edge: see ``result.CONVENTION``
and docs/formulas.md. Modules: radiation (2.x, 3.x), scattering (4.x), froude_krylov, restoring, rao,
empirical.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .. import constants
from ..errors import InputError, Problems, RangeWarning
from ..model import Conditions
from . import froude_krylov as _fk
from . import radiation as _rad
from . import scattering as _sc
from .rao import heave_pitch_rao
from .restoring import moment_scale as _moment_scale
from .restoring import restoring as _restoring
from .result import CONVENTION, LABELS, FormulaResult, engine_phase

__all__ = ["solve_formulas", "FormulaResult", "LABELS", "CONVENTION", "EXTRAPOLATIONS", "WATERPLANES",
           "SCATTERING_LEVERS"]


def _range_note(what, symbol, values, lo, hi, where=""):
    """A plain note when ``values`` of ``symbol`` leave the fitted range [lo, hi] of ``what``, else None."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    bad = (v < lo - 1e-12) | (v > hi + 1e-12)
    if not np.any(bad):
        return None
    return (
        f"{what} were fitted for {symbol} from {lo:g} to {hi:g}{where}; at {int(bad.sum())} of {v.size} points "
        f"{symbol} is outside (from {v.min():.3g} to {v.max():.3g}), where they are extrapolated"
    )


def _full(a, shape):
    """``a`` as an owned array of ``shape`` (copies only when it is a broadcast or a shared view)."""
    a = np.asarray(a)
    if a.shape == shape and a.flags.owndata:
        return a
    return np.array(np.broadcast_to(a, shape))


EXTRAPOLATIONS = ("seed", "hold")
WATERPLANES = _fk.WATERPLANES  # ("power-law", "rectangle"): the FK forms' waterline
SCATTERING_LEVERS = _sc.SCATTERING_LEVERS  # ("heave", "printed"): the lever of E5S's heave-force part


def solve_formulas(particulars, conditions, rho=None, g=None, *, extrapolation="seed",
                   waterplane="power-law", lcb=None, scattering_lever="heave") -> FormulaResult:
    """Evaluate seed 000's closed forms and the derived pieces for ``particulars`` over ``conditions``.

    Every point of the (n_speed, n_heading, n_wavelength) grid is evaluated at once (numpy, no loop
    over points).

    Parameters
    ----------
    particulars : Particulars or Hull
        L, B, d, Cb, Cw, xf and the mass properties; an ``engine.Hull`` gives its particulars and its ρ.
    conditions : Conditions
        Speeds × headings × wavelengths.
    rho : float, optional
        Water density, kg/m³ (None: the hull's when ``particulars`` is a Hull, else
        ``engine.constants.RHO``).
    g : float, optional
        Gravity, m/s² (None: ``engine.constants.G``).
    extrapolation : {'seed', 'hold'}, default 'seed'
        Outside the fitted ranges (2π/(KL) and λ/L in 0.5-1.5) ``'seed'`` evaluates the corrections
        (2.9), (2.10), (3.11), (4.12) as printed; ``'hold'`` holds them at the nearer end of their
        range, which keeps the long-wave limits (heave RAO → 1) that the printed polynomials lose
        (docs/formulas.md section 8). Both warn outside the ranges.
    waterplane : {'power-law', 'rectangle'}, default 'power-law'
        The waterline breadth distribution of the Froude-Krylov force and moment: ``'power-law'`` the
        waterline (2.4) that seed 000 uses for A33 and A55, its moment scaled to the restoring's ∇·GM_L,
        so that the exciting moment and the restoring balance in long waves (docs/formulas.md (F7)-(F13));
        ``'rectangle'`` the rectangle (4.9) of area B·L·C_w (the first version's (F5), (F6)). E3S and E5S
        keep seed 000's rectangle (4.9) as printed either way. A box (C_w = 1) gives the same numbers
        with both when GM_L is its BM_L.
    lcb : float, optional
        Longitudinal centre of buoyancy, m from midship, positive forward: where the depth deficit of the
        Froude-Krylov heave force acts (docs/formulas.md (F14)). None: LCG, the hull at rest (buoyancy and
        weight on one vertical), the equilibrium the motion equation (M1)-(M2) is linearised about.
    scattering_lever : {'heave', 'printed'}, default 'heave'
        The lever part −x_f·(heave force) of the scattering moment E5S: ``'heave'`` takes it with the heave
        scattering force (4.10) and its corrections, so that E5S's heave force acts at the LCF as (4.9)
        assumes (docs/formulas.md (4.11')); ``'printed'`` is (4.11) as printed, f_Re5 and f_Im5 (4.12) on the
        whole moment. The same for x_f = 0.

    Returns
    -------
    FormulaResult
        A33, A55, B33, B55, E3S, E5S, the Froude-Krylov forces, restoring, the formula RAO and the
        empirical added resistance, SI, engine convention (seed 001 axes), about G, each with leading
        dimensions ``conditions.shape``.

    Raises
    ------
    engine.InputError
        Impossible inputs, every problem named: invalid particulars, ``conditions`` that is not an
        ``engine.Conditions``, an unknown ``extrapolation``, ``waterplane`` or ``scattering_lever``, ``rho``
        or ``g`` not finite and > 0, ``lcb`` not finite or more than L/2 from midship.

    Warns
    -----
    engine.RangeWarning
        Inputs outside a formula's fitted range; each is also listed in the result's ``notes``.

    Notes
    -----
    Seed 000 (Matsui, Shinomoto & Sugimoto): radiation (2.x, 3.x), scattering (4.x). Its frame (x from
    G, y port, z up, phase at G) is converted to the engine's at the edge (``result.CONVENTION``;
    docs/formulas.md). Forward speed enters only through the encounter frequency (seed 000's low-Froude
    assumption, noted in the result).

    Examples
    --------
    >>> import warnings
    >>> from seasheet import engine
    >>> hull = engine.example_hull("modified-wigley")
    >>> cond = engine.Conditions(froude=0.15, headings_deg=135, wavelength_ratios=[0.8, 1.2])
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", engine.RangeWarning)  # λ/L 0.8: 2π/(KL) below the fitted range
    ...     form = engine.solve_formulas(hull, cond)
    >>> form.A33.shape
    (1, 1, 2)
    """
    if not hasattr(particulars, "validate") and hasattr(particulars, "particulars"):
        # a Hull: its particulars, and its water unless rho is given
        rho = getattr(particulars, "rho", None) if rho is None else rho
        particulars = particulars.particulars
    problems = Problems()
    if not isinstance(conditions, Conditions):
        problems.add("conditions", type(conditions).__name__, "an engine.Conditions")
    if extrapolation not in EXTRAPOLATIONS:
        problems.add("extrapolation", extrapolation, "'seed' (as printed) or 'hold' (corrections held at the range ends)")
    if not (isinstance(waterplane, str) and waterplane in WATERPLANES):
        problems.add("waterplane", waterplane, "'power-law' (the waterline (2.4), the default) or 'rectangle' "
                     "(seed 000's (4.9)) for the Froude-Krylov forces")
    if not (isinstance(scattering_lever, str) and scattering_lever in SCATTERING_LEVERS):
        problems.add("scattering_lever", scattering_lever, "'heave' (E5S's heave force at the LCF with the corrections "
                     "of (4.10), the default) or 'printed' (seed 000's (4.11) as printed)")
    for name, val in (("rho", rho), ("g", g)):
        if val is not None and not (isinstance(val, (int, float)) and math.isfinite(val) and val > 0):
            problems.add(name, val, "a finite value > 0 (or None for the default)")
    if lcb is not None:
        half = getattr(particulars, "L", math.nan) / 2.0
        if not (isinstance(lcb, (int, float)) and math.isfinite(lcb) and not abs(lcb) > half):
            problems.add("lcb", lcb, "a finite distance in m from midship, |lcb| ≤ L/2 (or None for LCG, the hull "
                         "at rest)")
    try:
        particulars.validate()
    except InputError as err:
        problems.items.extend(err.problems)
    except AttributeError:
        problems.add("particulars", type(particulars).__name__, "an engine.Particulars")
    problems.raise_if_any()
    rho, g = constants.resolve(rho, g)
    with np.errstate(divide="ignore", invalid="ignore"):  # NaN only where ω_e = 0, reported in notes
        return _solve(particulars, conditions, rho, g, extrapolation, waterplane, lcb, scattering_lever)


def _solve(p, conditions, rho, g, extrapolation="seed", waterplane="power-law", lcb=None,
           scattering_lever="heave") -> FormulaResult:
    """The grid evaluation behind :func:`solve_formulas` (inputs already validated)."""
    L, B, d, Cb, Cw, xf = p.L, p.B, p.d, p.Cb, p.Cw, p.xf
    Cvp = Cb / Cw
    notes, assumptions = [], []

    lam_L = np.asarray(conditions.wavelength_ratios, dtype=float)
    k0 = 2.0 * np.pi / (lam_L * L)  # (n_wl,) wave number, seed 000's k
    omega = np.sqrt(g * k0)  # (n_wl,) wave frequency, seed 000's ω
    U = np.asarray(conditions.froude, dtype=float) * math.sqrt(g * L)  # (n_speed,)
    beta = np.deg2rad(np.asarray(conditions.headings_deg, dtype=float))  # (n_heading,)
    # grid: (n_speed, n_heading, n_wavelength)
    k = k0[None, None, :]
    b3 = beta[None, :, None]
    # seed 001 (3), kept SIGNED as the strip engine keeps it: ω_e < 0 where the ship overtakes the waves
    # (region III, seed 001 Note 1); the time factor is e^{iω_e t} with this ω_e (docs/formulas.md (C1))
    omega_es = omega[None, None, :] - k * U[:, None, None] * np.cos(b3)
    omega_es = np.broadcast_to(omega_es, (U.size, beta.size, k0.size)).copy()
    zero = np.abs(omega_es) <= 1e-9 * omega[None, None, :]
    if np.any(zero):
        notes.append(f"encounter frequency zero at {int(zero.sum())} points: results NaN there")
        omega_es[zero] = np.nan
    omega_e = np.abs(omega_es)  # |ω_e|: the frequency of the coefficients A(|ω_e|), B(|ω_e|) ≥ 0
    K = omega_e**2 / g  # seed 000's K
    lam3 = lam_L[None, None, :]

    msg = _range_note("the simplified formulas' added mass and damping corrections f_A33 (2.9), f_A55 (2.10), "
                      "f_B55 (3.11)", "2π/(KL)", 2 * np.pi / (K * L), *_rad.FIT_RANGE_2PI_KL,
                      where=" (K = ω_e²/g, the encounter wave number)")
    if msg:
        notes.append(msg)
    msg = _range_note("the simplified formulas' scattering corrections f_Re/Im[ES3], f_Re/Im[ES5] (4.12)", "λ/L",
                      lam_L, *_sc.FIT_RANGE_LAMBDA_L)
    if msg:
        notes.append(msg)
    if np.any(U > 0):
        assumptions.append("forward speed enters the simplified formulas only through the encounter frequency ω_e "
                           "(the Doppler shift): Matsui et al. (seed 000) assume a low Froude number, since the "
                           "classification societies' Common Structural Rules take the ship speed as 5 knots; "
                           "the other speed terms of strip theory are left out (docs/formulas.md, section 2)")

    # radiation (2.7), (2.8), (3.9), (3.10)
    hold = extrapolation == "hold"
    if hold and notes:
        assumptions.append("outside the fitted ranges the corrections (2.9), (2.10), (3.11), (4.12) are held at "
                           "the nearer end of 0.5-1.5 (extrapolation='hold')")
    A33, A55, B33, B55 = _rad.radiation_coefficients(L, B, d, Cb, Cw, K, omega_e, rho, hold=hold)

    # restoring (R1)-(R5); its ∇·GM_L also scales the power-law FK moment (F13)
    rest = _restoring(p, rho, g)
    assumptions.extend(rest.assumptions)

    # scattering (4.10), (4.11) on the rectangle (4.9) as printed, and Froude-Krylov on the chosen
    # waterline: (F5), (F6) or (F12) with (F13); seed 000's frame, per unit ζ' at G
    ratio = omega_es / omega[None, None, :]  # signed ω_e/ω of (4.5): the a33 part ∝ ω_e, the b33 part ∝ |ω_e|
    factors = _fk.waterplane_factors(k, b3, L, B, d, Cb, Cw, xf)  # (1, n_heading, n_wavelength)
    s3, s5 = _sc.scattering(k, ratio, b3, lam3, L, B, d, Cb, Cw, xf, factors=factors, hold=hold,
                            lever=scattering_lever)
    if scattering_lever == "heave" and xf != 0.0:
        assumptions.append(
            f"the scattering moment E5S carries the heave scattering force (4.10) at the LCF, lever x_f = "
            f"{xf:.4g} m, with f_Re5, f_Im5 (4.12) on its moment about the LCF (docs/formulas.md (4.11'); "
            "scattering_lever='printed' is (4.11) as printed)")
    lcb_used = p.LCG if lcb is None else float(lcb)
    x_bg = lcb_used - p.LCG  # LCB − LCG: 0 for a hull at rest
    if xf != x_bg:
        assumptions.append(
            f"the depth deficit of the Froude-Krylov heave force (the Smith factor of (F1)) acts at the LCB, "
            f"{lcb_used:.4g} m from midship" + (" (= LCG: the hull at rest)" if lcb is None else "") +
            ", not at the LCF (docs/formulas.md (F14))")
    if waterplane == "power-law":
        scale = _moment_scale(rest, p)
        fk_factors = _fk.waterplane_factors(k, b3, L, B, d, Cb, Cw, xf, waterplane, scale)
        assumptions.append(
            f"Froude-Krylov force and moment on the power-law waterline (2.4), n = C_w/(1 − C_w) = "
            f"{Cw / (1.0 - Cw):.4g}, its moment scaled by ∇·GM_L/I_L = {scale:.4g} to the restoring's GM_L "
            f"(docs/formulas.md (F12), (F13)); E3S, E5S on seed 000's rectangle (4.9)"
            if Cw < 1.0 else
            f"Froude-Krylov force and moment on the power-law waterline (2.4), here (C_w = 1) the rectangle, its "
            f"moment scaled by ∇·GM_L/I_L = {scale:.4g} to the restoring's GM_L (docs/formulas.md (F13))")
    else:
        scale = 1.0
        fk_factors = factors
        assumptions.append("Froude-Krylov force and moment on seed 000's rectangle (4.9) (waterplane='rectangle'): "
                           "in long waves the pitch moment carries the rectangle's inertia B(C_w L)³/12, not the "
                           "restoring's (docs/formulas.md section 6)")
    f3, f5 = _fk.froude_krylov(k, b3, L, B, d, Cb, Cw, xf, factors=fk_factors, x_bg=x_bg)  # (F14)
    f1, f2 = rho * g * B * L, rho * g * B * L**2
    seed = {"E3S": s3 * f1, "E5S": s5 * f2, "E3FK": f3 * f1, "E5FK": f5 * f2}
    # beam sea (4.15) fed by the formula A33, B33 (ω_e = ω at β = 90°)
    KA33 = K * A33 / (rho * B * L)
    KB33 = K * B33 / (rho * B * L * omega_e)
    seed["E3S_beam"] = _sc.scattering_beam_sea(k, KA33, KB33, B, d, Cvp) * f1

    # mass, RAO (M1)-(M4)
    mass = rho * rest.volume
    if math.isfinite(p.kyy):
        kyy = p.kyy
    else:
        kyy = 0.25 * L
        assumptions.append("k_yy unknown: 0.25 L used for the pitch inertia")
    inertia = mass * kyy**2
    # radiation coupling (M4): the heave force acts at the LCF, as (4.9) assumes for E3S and the FK forms
    A35, B35 = -xf * A33, -xf * B33
    x3, x5 = heave_pitch_rao(
        omega_es, mass, inertia, A33, A55, B33, B55, rest.C33, rest.C35, rest.C53, rest.C55,
        seed["E3FK"] + seed["E3S"], seed["E5FK"] + seed["E5S"], A35=A35, B35=B35,
    )
    seed["rao_heave"], seed["rao_pitch"] = x3, x5

    # seed 000 -> engine: heave and pitch both change sign, and the wave at G is -ζ_a e^{-ik LCG cosβ}
    # relative to the engine's reference at O: net factor e^{-i k LCG cos β} (docs/formulas.md (C2)).
    if p.LCG != 0.0:
        phase = engine_phase(k, p.LCG, b3)
        seed_eng = {name: val * phase for name, val in seed.items()}
    else:
        seed_eng = seed
    eng = {name: _full(val, omega_e.shape) for name, val in seed_eng.items()}

    for m in notes:
        warnings.warn(m, RangeWarning, stacklevel=3)  # at the caller of solve_formulas
    return FormulaResult(
        particulars=p, conditions=conditions, rho=rho, g=g, omega=omega, omega_e=omega_es,
        A33=A33, A55=A55, B33=B33, B55=B55, A35=A35, B35=B35,
        E3S=eng["E3S"], E5S=eng["E5S"], E3FK=eng["E3FK"], E5FK=eng["E5FK"], E3S_beam=eng["E3S_beam"],
        rao_heave=eng["rao_heave"], rao_pitch=eng["rao_pitch"],
        restoring=rest, mass=mass, inertia55=inertia, kyy=kyy,
        notes=notes, assumptions=assumptions, seed_frame=seed, waterplane=waterplane, fk_moment_scale=scale,
        lcb=lcb_used, scattering_lever=scattering_lever,
    )
