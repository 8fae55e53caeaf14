"""FormulaResult: the labelled record of the simplified-formula side (engine convention, SI)."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, RangeWarning
from ..variables import nondim_factor
from . import empirical

# name -> (long name, unit): what plots, tables and Excel headers read (one place).
LABELS = {
    "A33": ("Heave added mass A33 (seed 000 (2.7))", "kg"),
    "A55": ("Pitch added moment of inertia A55 about G (seed 000 (2.8))", "kg·m²"),
    "B33": ("Heave wave damping B33 (seed 000 (3.9))", "kg/s"),
    "B55": ("Pitch wave damping B55 about G (seed 000 (3.10))", "kg·m²/s"),
    "A35": ("Heave-pitch added-mass coupling A35 = A53 about G (−x_f·A33, docs/formulas.md (M4))", "kg·m"),
    "B35": ("Heave-pitch damping coupling B35 = B53 about G (−x_f·B33, docs/formulas.md (M4))", "kg·m/s"),
    "E3S": ("Heave scattering force E3S per wave amplitude (seed 000 (4.10))", "N/m"),
    "E5S": ("Pitch scattering moment E5S about G per wave amplitude (seed 000 (4.11))", "N·m/m"),
    "E3S_beam": ("Beam-sea heave scattering force (seed 000 (4.15))", "N/m"),
    "E3FK": ("Heave Froude-Krylov force per wave amplitude (docs/formulas.md (F5) or (F12))", "N/m"),
    "E5FK": ("Pitch Froude-Krylov moment about G per wave amplitude (docs/formulas.md (F6) or (F12))", "N·m/m"),
    "E3": ("Heave exciting force E3FK + E3S", "N/m"),
    "E5": ("Pitch exciting moment E5FK + E5S about G", "N·m/m"),
    "rao_heave": ("Heave RAO (formula 2-DOF, + down)", "m/m"),
    "rao_pitch": ("Pitch RAO about G (formula 2-DOF, + bow up)", "rad/m"),
    "added_resistance": ("Added resistance per wave amplitude squared", "N/m²"),
    "omega": ("Wave frequency ω0", "rad/s"),
    "omega_e": ("Encounter frequency ω (signed, seed 001 Note 1)", "rad/s"),
    "KA33": ("K·A33/(ρBL) (seed 000 Fig. 2.5)", "-"),
    "KA55": ("K·A55/(ρBL³) (seed 000 Fig. 2.5)", "-"),
    "KB33": ("K·B33/(ρBLω_e) (seed 000 Fig. 3.4)", "-"),
    "KB55": ("K·B55/(ρBL³ω_e) (seed 000 Fig. 3.4)", "-"),
    "E3S/(ρgζBL)": ("E3S/(ρgζ_aBL) (seed 000 Fig. 4.1)", "-"),
    "E5S/(ρgζBL²)": ("E5S/(ρgζ_aBL²) (seed 000 Fig. 4.2)", "-"),
}

CONVENTION = (
    "SI; seed 001 axes (x forward, y starboard, z down, origin O at midship on the waterline); e^{+iωt}; "
    "complex amplitudes per unit ζ_a with phase reference ζ_a e^{iωt} at O (elevation positive down); "
    "heave + down, pitch + bow up, forces and moments about G; β = 180° head seas; "
    "ω_e = ω0 − k0 U cos β signed (negative where the ship overtakes the waves, seed 001 Note 1). "
    "Converted from seed 000 (x from G, y port, z up, phase at G) by the factor e^{-i k0 LCG cos β}."
)

def engine_phase(k0, LCG, beta):
    """The factor e^{−i k0 LCG cos β} taking a complex amplitude from seed 000's frame (phase at G, z up,
    heave and pitch both flipped) to the engine's (phase at O): docs/formulas.md (C2). Broadcasts."""
    return np.exp(-1j * k0 * LCG * np.cos(beta))


_NONDIM = ("KA33", "KA55", "KB33", "KB55", "E3S", "E5S", "E3FK", "E5FK")


@dataclass(frozen=True, eq=False)
class FormulaResult:
    """Seed 000's closed forms, completed, on a (n_speed, n_heading, n_wavelength) grid.

    Complex forces and RAOs follow the engine's convention (``CONVENTION``); ``nondim`` gives seed
    000's own non-dimensional forms in its own frame (phase at G, z up) by name.
    """

    particulars: object
    conditions: object
    rho: float
    g: float
    omega: np.ndarray  # (n_wavelength,) wave frequency
    omega_e: np.ndarray  # (n_speed, n_heading, n_wavelength) encounter frequency, signed (< 0 in region III)
    A33: np.ndarray
    A55: np.ndarray
    B33: np.ndarray
    B55: np.ndarray
    E3S: np.ndarray
    E5S: np.ndarray
    E3FK: np.ndarray
    E5FK: np.ndarray
    E3S_beam: np.ndarray
    rao_heave: np.ndarray
    rao_pitch: np.ndarray
    restoring: object
    mass: float
    inertia55: float
    kyy: float  # pitch radius of gyration used (m): the particulars' or 0.25 L
    notes: list = field(default_factory=list)
    assumptions: list = field(default_factory=list)
    seed_frame: dict = field(default_factory=dict)  # seed 000's frame: complex values per unit ζ' at G
    A35: np.ndarray = None  # heave-pitch added-mass coupling about G, −x_f·A33 (docs/formulas.md (M4)); = A53
    B35: np.ndarray = None  # heave-pitch damping coupling about G, −x_f·B33 (M4); = B53
    labels: dict = field(default_factory=lambda: dict(LABELS))
    waterplane: str = "power-law"  # the FK forms' waterline: 'power-law' (2.4) or 'rectangle' (4.9)
    fk_moment_scale: float = 1.0  # s = ∇·GM_L/I_L of the power-law FK moment (docs/formulas.md (F13)); 1 for 'rectangle'
    lcb: float = float("nan")  # m from midship: where the FK depth deficit acts (docs/formulas.md (F14)); LCG unless given
    scattering_lever: str = "heave"  # E5S's heave-force lever: 'heave' (4.11') or 'printed' (4.11)
    convention: str = CONVENTION

    @property
    def froude(self):
        """(n_speed,) Froude numbers of the conditions."""
        return np.asarray(self.conditions.froude)

    @property
    def headings_deg(self):
        """(n_heading,) headings, deg (180 head seas)."""
        return np.asarray(self.conditions.headings_deg)

    @property
    def wavelength_ratios(self):
        """(n_wavelength,) λ/L of the conditions."""
        return np.asarray(self.conditions.wavelength_ratios)

    @property
    def shape(self):
        """(n_speed, n_heading, n_wavelength), the leading dimensions of every result."""
        return self.omega_e.shape

    @property
    def E3(self):
        """Total heave exciting force E3FK + E3S, complex, N/m."""
        return self.E3FK + self.E3S

    @property
    def E5(self):
        """Total pitch exciting moment E5FK + E5S, complex, N·m/m."""
        return self.E5FK + self.E5S

    @property
    def K(self):
        """Encounter wave number ω_e²/g (seed 000's K), (n_speed, n_heading, n_wavelength)."""
        return self.omega_e**2 / self.g

    def nondim_scale(self, name: str):
        """The factor taking an SI array of ``name`` on this grid to seed 000's non-dimensional form.

        KA33, KA55, KB33, KB55 (or A33, A55, B33, B55): K/(ρBL), K/(ρBL³), K/(ρBLω_e), K/(ρBL³ω_e);
        E3S, E3FK, E3S_beam: 1/(ρgζ_aBL); E5S, E5FK: 1/(ρgζ_aBL²).
        """
        keys = {"A33": "KA33", "A55": "KA55", "B33": "KB33", "B55": "KB55", "E3S": "F", "E3FK": "F",
                "E3S_beam": "F", "E5S": "M", "E5FK": "M"}
        keys.update({"K" + n: keys[n] for n in ("A33", "A55", "B33", "B55")})
        if name not in keys:
            raise InputError.single("name", name, "one of " + ", ".join(keys))
        p = self.particulars  # the one table of the seed forms: engine.variables.nondim_factor
        return nondim_factor(keys[name], L=p.L, B=p.B, rho=self.rho, g=self.g, omega_e=self.omega_e)

    def nondim(self, name: str, frame: str = "seed000"):
        """Seed 000's non-dimensional form by name: KA33 = K·A33/(ρBL), KA55 = K·A55/(ρBL³),
        KB33 = K·B33/(ρBLω_e), KB55 = K·B55/(ρBL³ω_e), E3S = E3S/(ρgζ_aBL), E5S = E5S/(ρgζ_aBL²)
        (also E3FK, E5FK). Complex ones are in seed 000's frame unless ``frame="engine"``.
        """
        if name not in _NONDIM:
            raise InputError.single("name", name, f"one of {', '.join(_NONDIM)}")
        if frame not in ("seed000", "engine"):
            raise InputError.single("frame", frame, "'seed000' or 'engine'")
        scale = self.nondim_scale(name)
        if name.startswith("K"):
            return getattr(self, name[1:]) * scale
        if frame == "seed000":
            return self.seed_frame[name] * scale
        return getattr(self, name) * scale

    def added_resistance_with_notes(self, method: str = "stawave2", *, L_E=None, L_R=None, T_A=None, T_F=None):
        """Empirical added resistance R_AW/ζ_a² (N/m², + opposing forward motion) and its range notes.

        Returns ``(values, notes)``: values on the result's grid and a tuple of the method's range notes
        (returned beside the value: the result itself does not change). ``method`` and the keywords as
        :meth:`added_resistance`.
        """
        p = self.particulars
        k_yy = self.kyy
        U = (self.froude * math.sqrt(self.g * p.L))[:, None, None]
        beta = np.deg2rad(self.headings_deg)[None, :, None]
        omega = self.omega[None, None, :]
        if method == "stawave2":
            r, problems = empirical.stawave2(omega, U, p.L, p.B, p.d, p.Cb, k_yy / p.L, beta, self.rho, self.g)
        elif method == "liu2020":
            le_default = empirical.entrance_run_power_law(p.L, p.Cw)
            r, problems = empirical.liu2020(
                omega, U, p.L, p.B, p.d, p.Cb, k_yy / p.L, beta, self.rho, self.g,
                L_E=le_default if L_E is None else L_E, L_R=le_default if L_R is None else L_R,
                T_A=T_A, T_F=T_F,
            )
        else:
            raise InputError.single("method", method, "'stawave2' or 'liu2020'")
        return np.broadcast_to(r, self.shape).copy(), tuple(problems)

    def added_resistance(self, method: str = "stawave2", *, L_E=None, L_R=None, T_A=None, T_F=None):
        """Empirical added resistance R_AW/ζ_a² (N/m²), + opposing forward motion.

        ``method``: "stawave2" (ITTC 7.5-04-01-01.1 / ISO 15016; NaN beyond ±45° off the bow) or
        "liu2020" (Liu & Papanikolaou 2020, head to beam). L_E, L_R (entrance and run, m) default
        from the power-law waterline (2.4); T_A, T_F (trim) default to level keel. Out-of-range
        inputs warn (RangeWarning); :meth:`added_resistance_with_notes` returns them beside the values.
        """
        r, problems = self.added_resistance_with_notes(method, L_E=L_E, L_R=L_R, T_A=T_A, T_F=T_F)
        for msg in problems:
            warnings.warn(msg, RangeWarning, stacklevel=2)
        return r

    def to_xarray(self, added_resistance: bool = True):
        """The labelled dataset, with the strip result's names (engine.variables).

        Parameters
        ----------
        added_resistance : bool
            Add the empirical added resistance of both methods as ``formula_added_resistance``.

        Returns
        -------
        xarray.Dataset
            :meth:`labelled` as a Dataset.

        Notes
        -----
        DOFs heave and pitch; ``added_mass``, ``damping`` (influenced_dof, dof) with the couplings A35 = A53,
        B35 = B53 (docs/formulas.md (M4)); ``froude_krylov``, ``scattering``, ``exciting`` (influenced_dof);
        ``rao`` (dof); ``scattering_beam`` (seed 000 (4.15)); ``formula_added_resistance`` (resistance_method
        'stawave2', 'liu2020') when ``added_resistance``; its range notes go to the ``notes`` attribute
        (no warning is raised here). Complex values stay complex; engine convention (``convention``).
        """
        return self.labelled(added_resistance).to_xarray()

    def labelled(self, added_resistance: bool = True):
        """The labelled arrays of :meth:`to_xarray` without building a Dataset (engine.dataset.Labelled)."""
        from ..dataset import condition_coords, label

        def pair(a, b, c, d):  # [[a, b], [c, d]] on the grid
            return np.stack([np.stack([a, b], -1), np.stack([c, d], -1)], -2)

        g = self.shape
        full = lambda a: np.broadcast_to(np.asarray(a), g)  # noqa: E731
        A35 = full(self.A35 if self.A35 is not None else np.full(g, np.nan))
        B35 = full(self.B35 if self.B35 is not None else np.full(g, np.nan))
        cdims = ("froude", "heading_deg", "wavelength_ratio")
        arrays = {
            "added_mass": pair(full(self.A33), A35, A35, full(self.A55)),
            "damping": pair(full(self.B33), B35, B35, full(self.B55)),
            "froude_krylov": np.stack([full(self.E3FK), full(self.E5FK)], -1),
            "scattering": (cdims + ("influenced_dof",), np.stack([full(self.E3S), full(self.E5S)], -1)),
            "exciting": (cdims + ("influenced_dof",), np.stack([full(self.E3), full(self.E5)], -1)),
            "rao": (cdims + ("dof",), np.stack([full(self.rao_heave), full(self.rao_pitch)], -1)),
            "scattering_beam": full(self.E3S_beam),
        }
        notes = list(self.notes)
        methods = None
        if added_resistance:
            methods = ("stawave2", "liu2020")
            vals = []
            for m in methods:
                v, extra = self.added_resistance_with_notes(m)
                vals.append(v)
                notes += [n for n in extra if n not in notes]  # each names its method
            arrays["formula_added_resistance"] = np.stack(vals, -1)
        coords = condition_coords(self.froude, self.headings_deg, self.wavelength_ratios, self.omega, self.omega_e)
        r = self.restoring
        attributes = {"result": "simplified formulas (Matsui et al., seed 000, completed)", "rho": self.rho,
                      "g": self.g, "L": float(self.particulars.L), "B": float(self.particulars.B),
                      "mass": float(self.mass), "inertia55": float(self.inertia55), "kyy": float(self.kyy),
                      "C33": float(r.C33), "C35": float(r.C35), "C53": float(r.C53), "C55": float(r.C55),
                      "notes": notes, "assumptions": list(self.assumptions), "waterplane": self.waterplane,
                      "fk_moment_scale": float(self.fk_moment_scale), "lcb": float(self.lcb),
                      "scattering_lever": self.scattering_lever}
        return label(arrays, coords, dofs={"influenced_dof": ("heave", "pitch"), "dof": ("heave", "pitch")},
                     resistance_methods=methods, attributes=attributes)

    def to_netcdf(self, path) -> None:
        """Write :meth:`to_xarray` to a NetCDF file (complex values split as Capytaine does), atomically."""
        from ..dataset import write_netcdf

        write_netcdf(self.to_xarray(), path)

    def to_dataframe(self):
        """The long table (pandas.DataFrame) of :meth:`to_xarray`, complex values as re/im columns."""
        from ..dataset import to_dataframe

        return to_dataframe(self.to_xarray())
