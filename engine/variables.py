"""The one table of result names: long names, units, dimensions and seed non-dimensionalisations.

Every result kind (strip, formulas, and the ones that follow) labels its arrays from here: its
``to_xarray()`` sets ``long_name`` and ``units`` from :data:`VARIABLES`, and the GUI's plots, the
Excel/JSON/CSV writers and the docs read the same entries. A quantity named by a seed symbol (A33,
E3S, X5, R_AW, ...) is a selection of one variable, :data:`SYMBOLS`.

Definitions
-----------
Dimensions of the labelled arrays (``to_xarray()``), after the condition dimensions
``(froude, heading_deg, wavelength_ratio)`` (API.md: every array leads with them):

- ``influenced_dof``: the DOF a force acts in (row i of a 6 × 6 matrix; DOF order surge, sway, heave,
  roll, pitch, yaw);
- ``dof``: the DOF that moves (column j of a matrix, the motion of an RAO). ``added_mass[i, j]`` is the
  force in ``influenced_dof`` i per unit acceleration in ``dof`` j, seed 001 (57)-(63);
- ``exciting_method``: how the exciting force was found ("exact", "nsm", "stf", seed 001 §5); the steady
  forces of a method use its diffraction Kochin functions and its motions (STF has none of its own);
- ``resistance_method``: the formula side's empirical added resistance ("stawave2", "liu2020").
  (Not ``method``: xarray's ``.sel(method=...)`` is its own nearest-neighbour switch, so a dimension of
  that name would be selected silently wrong.)
- ``motion``: "free" (the ship moves with its RAOs) or "fixed" (restrained), for the steady forces.

Non-dimensional forms (:func:`nondim_factor`; K = ω_e²/g, k0 = ω0²/g, ζ_a the wave amplitude):

- seed 000 Figs. 2.5, 3.4: K·A33/(ρBL), K·A55/(ρBL³), K·B33/(ρBL|ω_e|), K·B55/(ρBL³|ω_e|); the
  couplings A35, B35 by K/(ρBL²) and K/(ρBL²|ω_e|), by analogy (the seed gives no form for them);
- seed 000 (4.10)-(4.11), Figs. 4.1-4.2: forces E/(ρgζ_aBL), moments E/(ρgζ_aBL²);
- seed 001 Fig. 6: translations X/ζ_a, rotations X/(k0ζ_a);
- seed 001 (243): R̄/(ρgζ_a²B²/L), Ȳ/(ρgζ_a²B²/L), N̄/(ρgζ_a²LB).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

DOF = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""DOF order everywhere (API.md): index 0..5."""

CONDITION_DIMS = ("froude", "heading_deg", "wavelength_ratio")
"""The leading dimensions of every result array, in this order."""

_TRANSLATION = (True, True, True, False, False, False)


@dataclass(frozen=True)
class Variable:
    """One labelled result array: its long name, its units and its trailing dimensions."""

    long_name: str
    units: str
    """One unit, or "DOF:<kind>" for units that depend on the DOF (see :func:`unit`)."""
    dims: tuple = ()
    """Dimensions after the condition dimensions (or all of them, when ``conditions`` is False)."""
    conditions: bool = True
    """True when the array leads with (froude, heading_deg, wavelength_ratio)."""
    nondim: str | None = None
    """Key of :func:`nondim_factor` giving the seed's non-dimensional form, if there is one."""


# Units that depend on the DOF: (translation kind, rotation kind) per influenced DOF, or per (i, j) pair
_DOF_UNITS = {
    "force": ("N/m", "N·m/m"),                    # per unit wave amplitude
    "motion": ("m/m", "rad/m"),
    "added_mass": ("kg", "kg·m", "kg·m²"),        # (t, t), mixed, (r, r)
    "damping": ("kg/s", "kg·m/s", "kg·m²/s"),
    "restoring": ("N/m", "N", "N·m"),
}

VARIABLES: dict[str, Variable] = {
    # coordinates
    "froude": Variable("Froude number U/√(gL)", "-", ("froude",), False),
    "heading_deg": Variable("Wave heading β (180° head seas, 90° waves from port)", "deg", ("heading_deg",), False),
    "wavelength_ratio": Variable("Wavelength over ship length λ/L", "-", ("wavelength_ratio",), False),
    "omega": Variable("Wave frequency ω0", "rad/s", ("wavelength_ratio",), False),
    "omega_e": Variable("Encounter frequency ω_e (signed: < 0 where the ship overtakes the waves, seed 001 Note 1)",
                        "rad/s"),
    "speed": Variable("Ship speed U", "m/s", ("froude",), False),
    "encounter_region": Variable("Encounter region of seed 001 Note 1 ('head', 'beam', 'I', 'II', 'III', 'zero')",
                                 "-"),
    # strip and formula coefficients, forces and motions (about G unless the name ends in _o)
    "added_mass": Variable("Added mass about G", "DOF:added_mass", ("influenced_dof", "dof"), nondim="A"),
    "damping": Variable("Wave damping about G", "DOF:damping", ("influenced_dof", "dof"), nondim="B"),
    "added_mass_o": Variable("Added mass about O (midship, waterline)", "DOF:added_mass", ("influenced_dof", "dof")),
    "damping_o": Variable("Wave damping about O (midship, waterline)", "DOF:damping", ("influenced_dof", "dof")),
    "restoring": Variable("Hydrostatic restoring about G", "DOF:restoring", ("influenced_dof", "dof"), False),
    "froude_krylov": Variable("Froude-Krylov force about G per wave amplitude", "DOF:force", ("influenced_dof",),
                              nondim="E"),
    "froude_krylov_ends": Variable("Froude-Krylov force on the immersed end walls alone, about G, per wave amplitude",
                                   "DOF:force", ("influenced_dof",), nondim="E"),
    "scattering": Variable("Scattering (diffraction) force about G per wave amplitude: exciting − Froude-Krylov",
                           "DOF:force", ("exciting_method", "influenced_dof"), nondim="E"),
    "exciting": Variable("Wave exciting force about G per wave amplitude", "DOF:force", ("exciting_method", "influenced_dof"),
                         nondim="E"),
    "rao": Variable("Motion amplitude about G per wave amplitude (RAO)", "DOF:motion", ("exciting_method", "dof"),
                    nondim="X"),
    "added_resistance": Variable("Added resistance per wave amplitude squared (+ opposing forward motion)", "N/m²",
                                 ("exciting_method", "motion"), nondim="R'"),
    "sway_force": Variable("Steady sway force per wave amplitude squared (+ toward starboard)", "N/m²",
                           ("exciting_method", "motion"), nondim="Y'"),
    "yaw_moment": Variable("Steady yaw moment per wave amplitude squared (+ bow to starboard)", "N·m/m²",
                           ("exciting_method", "motion"), nondim="N'"),
    "failed": Variable("Condition left NaN (the reason is in the result's failures)", "-"),
    # formula side only
    "scattering_beam": Variable("Beam-sea heave scattering force E3S (seed 000 (4.15)) per wave amplitude", "N/m",
                                nondim="E"),
    "formula_added_resistance": Variable(
        "Empirical added resistance per wave amplitude squared (+ opposing forward motion)", "N/m²", ("resistance_method",),
        nondim="R'"),
    # seaway (engine/seaway): statistics in a sea state, per (froude, heading_deg) main wave direction
    "seaway_rms": Variable("RMS √m0 of a response in the sea state (unit: the response's, response_unit)",
                           "per response", ("response", "froude", "heading_deg"), False),
    "seaway_significant": Variable("Significant double amplitude 4√m0 of a response in the sea state",
                                   "per response", ("response", "froude", "heading_deg"), False),
    "seaway_zero_crossing_period": Variable("Mean zero-up-crossing period in encounter 2π√(m0/m2)", "s",
                                            ("response", "froude", "heading_deg"), False),
    "mean_added_resistance": Variable("Mean added resistance in the sea state 2∫(R/ζa²)S dω (+ opposing forward motion)",
                                      "N", ("froude", "heading_deg"), False),
    "mean_sway_force": Variable("Mean steady sway force in the sea state (+ toward starboard)", "N",
                                ("froude", "heading_deg"), False),
    "mean_yaw_moment": Variable("Mean steady yaw moment in the sea state (+ bow to starboard)", "N·m",
                                ("froude", "heading_deg"), False),
    "power_increase": Variable("Power increase R̄_aw·V/η_D at the ship's speed", "W", ("froude", "heading_deg"), False),
    "operability": Variable("Percentage of time every criterion is met over the scatter diagram", "%",
                            ("froude", "heading_deg"), False),
    "limiting_hs": Variable("Limiting significant wave height (least over the criteria)", "m",
                            ("froude", "heading_deg", "period"), False),
    "wave_spectrum": Variable("Wave spectrum S(ω), one-sided", "m²·s/rad", ("omega_seaway",), False),
}
"""{name: Variable}: every labelled array a result's ``to_xarray()`` may carry."""


@dataclass(frozen=True)
class Symbol:
    """A quantity named by a seed symbol: one variable at one selection."""

    variable: str
    sel: dict = field(default_factory=dict)
    long_name: str = ""
    nondim: str | None = None
    nondim_label: str = ""


def _s(variable, nondim, nondim_label, long_name, **sel):
    return Symbol(variable, sel, long_name, nondim, nondim_label)


SYMBOLS: dict[str, Symbol] = {
    "A33": _s("added_mass", "KA33", "K·A33/(ρBL)", "Heave added mass A33", influenced_dof="heave", dof="heave"),
    "A55": _s("added_mass", "KA55", "K·A55/(ρBL³)", "Pitch added moment of inertia A55 about G",
              influenced_dof="pitch", dof="pitch"),
    "A35": _s("added_mass", "KA35", "K·A35/(ρBL²)", "Heave-pitch added-mass coupling A35 about G",
              influenced_dof="heave", dof="pitch"),
    "A53": _s("added_mass", "KA35", "K·A53/(ρBL²)", "Pitch-heave added-mass coupling A53 about G",
              influenced_dof="pitch", dof="heave"),
    "B33": _s("damping", "KB33", "K·B33/(ρBL|ω_e|)", "Heave wave damping B33", influenced_dof="heave", dof="heave"),
    "B55": _s("damping", "KB55", "K·B55/(ρBL³|ω_e|)", "Pitch wave damping B55 about G",
              influenced_dof="pitch", dof="pitch"),
    "B35": _s("damping", "KB35", "K·B35/(ρBL²|ω_e|)", "Heave-pitch damping coupling B35 about G",
              influenced_dof="heave", dof="pitch"),
    "B53": _s("damping", "KB35", "K·B53/(ρBL²|ω_e|)", "Pitch-heave damping coupling B53 about G",
              influenced_dof="pitch", dof="heave"),
    "E3FK": _s("froude_krylov", "F", "E3FK/(ρgζ_aBL)", "Heave Froude-Krylov force", influenced_dof="heave"),
    "E5FK": _s("froude_krylov", "M", "E5FK/(ρgζ_aBL²)", "Pitch Froude-Krylov moment about G", influenced_dof="pitch"),
    "E3S": _s("scattering", "F", "E3S/(ρgζ_aBL)", "Heave scattering force", influenced_dof="heave"),
    "E5S": _s("scattering", "M", "E5S/(ρgζ_aBL²)", "Pitch scattering moment about G", influenced_dof="pitch"),
    "E3": _s("exciting", "F", "E3/(ρgζ_aBL)", "Heave exciting force", influenced_dof="heave"),
    "E5": _s("exciting", "M", "E5/(ρgζ_aBL²)", "Pitch exciting moment about G", influenced_dof="pitch"),
    "X3": _s("rao", "T", "X3/ζ_a", "Heave RAO (+ down)", dof="heave"),
    "X5": _s("rao", "R", "X5/(k0ζ_a)", "Pitch RAO about G (+ bow up)", dof="pitch"),
    "R_AW": _s("added_resistance", "R'", "R_AW/(ρgζ_a²B²/L)", "Added resistance"),
}
"""{seed symbol: Symbol}: the quantities that formula and strip both give, by their seed names."""


def unit(name: str, influenced_dof=None, dof=None) -> str:
    """The unit of variable ``name``, exact where it depends on the DOF (index 0..5 or a DOF name).

    A matrix entry (i, j) needs both ``influenced_dof`` and ``dof``; a force needs ``influenced_dof``,
    a motion ``dof``. Without them the unit text lists the kinds.
    """
    u = VARIABLES[name].units
    if not u.startswith("DOF:"):
        return u
    kind = u[4:]
    units = _DOF_UNITS[kind]
    t = [None if d is None else _TRANSLATION[d if isinstance(d, int) else DOF.index(d)] for d in (influenced_dof, dof)]
    if kind == "force":
        return units[0] if t[0] else units[1] if t[0] is False else f"{units[0]} (surge, sway, heave); {units[1]}"
    if kind == "motion":
        return units[0] if t[1] else units[1] if t[1] is False else f"{units[0]} (surge, sway, heave); {units[1]}"
    if None in t:
        return ", ".join(units) + " (translation-translation, mixed, rotation-rotation)"
    return units[0] if t[0] and t[1] else units[2] if not (t[0] or t[1]) else units[1]


def attrs(name: str) -> dict:
    """The ``long_name`` and ``units`` attributes of variable ``name`` (as xarray and NetCDF carry them)."""
    v = VARIABLES[name]
    return {"long_name": v.long_name, "units": unit(name)}


def nondim_factor(key: str, *, L, B, rho, g, k0=None, omega_e=None):
    """The factor taking an SI value to the seed's non-dimensional form ``key`` (see the module docstring).

    ``key``: "KA33", "KA55", "KA35", "KB33", "KB55", "KB35" (need ``omega_e``), "F", "M" (forces and
    moments per ζ_a), "T", "R" (translations, rotations per ζ_a; "R" needs ``k0``), "R'", "Y'", "N'"
    (steady forces per ζ_a², seed 001 (243)). ``k0`` and ``omega_e`` broadcast against the result grid.
    """
    if key.startswith("K"):
        we = np.abs(np.asarray(omega_e, float))
        K = we**2 / g
        base = {"A33": rho * B * L, "A55": rho * B * L**3, "A35": rho * B * L**2,
                "B33": rho * B * L, "B55": rho * B * L**3, "B35": rho * B * L**2}[key[1:]]
        with np.errstate(divide="ignore", invalid="ignore"):
            return K / base if key[1] == "A" else K / (base * we)
    if key == "R":
        return 1.0 / np.asarray(k0, float)
    return {"F": 1.0 / (rho * g * B * L), "M": 1.0 / (rho * g * B * L**2), "T": 1.0,
            "R'": L / (rho * g * B**2), "Y'": L / (rho * g * B**2), "N'": 1.0 / (rho * g * L * B)}[key]


def markdown_table() -> str:
    """The table of :data:`VARIABLES` and :data:`SYMBOLS` as docs/results.md shows it (a test keeps the
    two equal): ``python3 -m seasheet.engine.variables`` prints it."""
    lines = ["| variable | dimensions after (froude, heading_deg, wavelength_ratio) | units | long name |",
             "|---|---|---|---|"]
    for name, v in VARIABLES.items():
        dims = ", ".join(v.dims) if v.conditions else "(" + ", ".join(v.dims) + ") only"
        lines.append(f"| `{name}` | {dims or '-'} | {unit(name)} | {v.long_name} |")
    lines += ["", "| seed symbol | variable | selection | non-dimensional form |", "|---|---|---|---|"]
    for name, s in SYMBOLS.items():
        sel = ", ".join(f"{k}={v}" for k, v in s.sel.items()) or "-"
        lines.append(f"| {name} | `{s.variable}` | {sel} | {s.nondim_label} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown_table())
