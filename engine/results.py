"""Labelled results of the strip theory (API.md "Strip theory"): an immutable record.

Arrays lead with (n_speed, n_heading, n_wavelength); SI; axes of seed 001 (x forward, y starboard,
z down, origin O at midship on the waterline); time factor e^{iω_e t} with the SIGNED encounter
frequency ω_e (negative where the ship overtakes the waves, seed 001 Note 1 region III); complex
amplitudes per unit wave amplitude, phase referred to ζ_a e^{iω_e t} at O. Forces, coefficients and
motions are about G unless a name says ``_o`` / ``about="O"``.

A result never changes once built: its ``notes`` and ``failures`` are complete then, accessors return
copies, and the steady forces come from the pure function :func:`engine.farfield.of_strip.strip_steady`
over the far field's one cache (on the far-field inputs); :meth:`StripResult.steady` returns their notes
and failures beside the values. The record imports nothing that computes (tests/test_architecture.py).
``to_xarray()`` gives the labelled dataset (names, units and long names from :mod:`engine.variables`);
:func:`concat_results` joins runs that differ only in their wavelengths.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .errors import InputError
from .variables import DOF, VARIABLES
from .variables import unit as _unit

LABELS = {name: (v.long_name, v.units) for name, v in VARIABLES.items()}
"""{name: (long name, unit)} of :data:`engine.variables.VARIABLES` (kept for readers of the first step)."""

METHODS = ("exact", "nsm", "stf")
STEADY_METHODS = ("exact", "nsm")
MOTIONS = ("free", "fixed")


@dataclass(frozen=True, eq=False)
class ConditionGrid:
    """Speeds × headings × wavelengths of a run, and what follows from them (seed 001 (1), (3), Note 1).

    ``omega`` is the wave frequency ω0 (n_wavelength,); ``omega_e`` the signed encounter frequency on
    the grid. ``U``, ``beta``, ``k0`` are flat (n_cond,) in C order of (speed, heading, wavelength).
    """

    froude: np.ndarray
    headings_deg: np.ndarray
    wavelength_ratios: np.ndarray
    L: float
    g: float
    U: np.ndarray
    beta: np.ndarray
    k0: np.ndarray
    omega: np.ndarray
    omega_e: np.ndarray
    region: np.ndarray

    @classmethod
    def from_conditions(cls, conditions, L: float, g: float) -> ConditionGrid:
        """The grid of ``engine.Conditions`` for a ship of length ``L`` (m) in gravity ``g`` (m/s²)."""
        from .strip.encounter import encounter_frequency

        Fn = np.asarray(conditions.froude, float)
        hd = np.asarray(conditions.headings_deg, float)
        wl = np.asarray(conditions.wavelength_ratios, float)
        FF, BB, LL = np.meshgrid(Fn, np.radians(hd), wl * L, indexing="ij")
        U = (FF * math.sqrt(g * L)).ravel()
        beta = BB.ravel()
        k0 = (2.0 * np.pi / LL).ravel()
        omega0, omega_e, region = encounter_frequency(k0, U, beta, g)
        shape = FF.shape
        return cls(Fn, hd, wl, float(L), float(g), U, beta, k0, omega0.reshape(shape)[0, 0].copy(),
                   omega_e.reshape(shape), region.reshape(shape))

    @property
    def shape(self) -> tuple:
        """(n_speed, n_heading, n_wavelength)."""
        return (self.froude.size, self.headings_deg.size, self.wavelength_ratios.size)

    @property
    def n(self) -> int:
        """Number of conditions."""
        return int(np.prod(self.shape))

    def index(self, c) -> tuple[int, int, int]:
        """(i_speed, i_heading, i_wavelength) of flat condition ``c``, as plain ints."""
        return tuple(int(i) for i in np.unravel_index(int(c), self.shape))


# per-condition arrays of a StripResult: name -> trailing shape (the leading one is the grid's)
_ARRAYS = {
    "added_mass": (6, 6), "damping": (6, 6), "added_mass_o": (6, 6), "damping_o": (6, 6),
    "froude_krylov": (6,), "froude_krylov_o": (6,), "froude_krylov_ends": (6,), "froude_krylov_ends_o": (6,),
    "exciting": (3, 6), "exciting_o": (3, 6), "rao": (3, 6), "rao_o": (3, 6),
    "kochin": (None, 4), "kochin7": (None, 2), "kochin7_nsm": (None, 2), "failed": (),
}
"""Exciting forces and motions carry a method axis in the order of :data:`METHODS`; the Kochin arrays
(seed 001 (116)-(131)) one per section."""


@dataclass(frozen=True, eq=False)
class SteadyResult:
    """Steady wave forces of one (method, motion) on the result's grid, with their notes and failures."""

    added_resistance: np.ndarray
    """R̄/ζa², N/m², + opposing forward motion (seed 001 (146))."""
    sway_force: np.ndarray
    """Ȳ/ζa², N/m², + toward starboard (seed 001 (147) gives −Ȳ)."""
    yaw_moment: np.ndarray
    """N̄/ζa², N·m/m², + bow to starboard (seed 001 (148))."""
    method: str
    motion: str
    notes: tuple = ()
    """The far field's notes (end treatment, why conditions are NaN)."""
    failures: tuple = ()
    """(index tuple, reason) of the conditions whose motions are solved but whose steady forces are NaN."""


class GridViews:
    """The condition grid's read-only views, shared by the results laid on a :class:`ConditionGrid`
    (StripResult, the 3D column's PanelResult): they need ``_grid``, ``g``, ``L``, ``_notes``, ``_failures``
    and ``_a['failed']``."""

    @property
    def grid(self) -> ConditionGrid:
        """The run's :class:`ConditionGrid`."""
        return self._grid

    @property
    def shape(self) -> tuple:
        """(n_speed, n_heading, n_wavelength)."""
        return self._grid.shape

    @property
    def froude(self) -> np.ndarray:
        """(n_speed,) Froude numbers."""
        return self._grid.froude.copy()

    @property
    def headings_deg(self) -> np.ndarray:
        """(n_heading,) wave headings β, deg (180 head seas)."""
        return self._grid.headings_deg.copy()

    @property
    def wavelength_ratios(self) -> np.ndarray:
        """(n_wavelength,) λ/L."""
        return self._grid.wavelength_ratios.copy()

    @property
    def omega(self) -> np.ndarray:
        """(n_wavelength,) wave frequency ω0, rad/s."""
        return self._grid.omega.copy()

    @property
    def omega_e(self) -> np.ndarray:
        """Signed encounter frequency on the grid, rad/s (seed 001 (3), Note 1; ω0 at zero speed)."""
        return self._grid.omega_e.copy()

    @property
    def speed(self) -> np.ndarray:
        """(n_speed,) ship speed U = Fn √(gL), m/s."""
        return self._grid.froude * math.sqrt(self.g * self.L)

    @property
    def notes(self) -> list:
        """What the run assumed or adjusted (complete when the result is built)."""
        return list(self._notes)

    @property
    def failures(self) -> list:
        """(index tuple, reason) for every condition left NaN by the run; empty when all solved."""
        return list(self._failures)

    @property
    def failed(self) -> np.ndarray:
        """Bool on the grid: the conditions left NaN."""
        return self._a["failed"].copy()


class CoefficientViews(GridViews):
    """The coefficient arrays both results carry under the same names (StripResult, PanelResult): they need
    ``_a`` with 'added_mass', 'damping', 'froude_krylov' and ``_restoring`` besides GridViews' own."""

    @property
    def added_mass(self) -> np.ndarray:
        """Added mass about G, real (…, 6, 6): the strip sums of seed 001 (57)-(63) moved to G (to_g.py), or the
        3D solve's."""
        return self._a["added_mass"].copy()

    @property
    def damping(self) -> np.ndarray:
        """Wave damping about G, real (…, 6, 6)."""
        return self._a["damping"].copy()

    @property
    def restoring(self) -> np.ndarray:
        """Hydrostatic restoring about G, real (6, 6), seed 001 (84), (103) (the 3D column uses the strip's)."""
        return self._restoring.copy()

    @property
    def froude_krylov(self) -> np.ndarray:
        """Froude-Krylov force about G, complex (…, 6): seed 001 (65)-(68), (99) on the strips, or on the 3D mesh."""
        return self._a["froude_krylov"].copy()


class StripResult(CoefficientViews):
    """The result of :func:`engine.solve_strip`; see the module docstring for conventions.

    Parameters
    ----------
    grid : ConditionGrid
        The conditions of the run.
    arrays : dict
        {name: array} for every name of ``_ARRAYS``, shaped grid.shape + trailing shape.
    restoring : ndarray (6, 6)
        Hydrostatic restoring about G.
    constants : dict
        rho (kg/m³), B (m), mass (kg), volume (m³), waterplane_area (m²), section_x ((n_sec,) m).
    particulars, options
        The hull's particulars and the run's engine.StripOptions.
    notes, failures
        Complete at construction: what the run assumed, and (index tuple, reason) of conditions left NaN.
    roll_damping : RollLinearisation, optional
        The viscous roll damping used (engine/roll/strip.py), or None.
    """

    labels = LABELS
    dof_names = DOF

    def __init__(self, grid: ConditionGrid, arrays: dict, restoring, constants: dict, *, particulars=None,
                 options=None, notes=(), failures=(), roll_damping=None):
        missing = set(_ARRAYS) - set(arrays)
        if missing:
            raise InputError.single("arrays", sorted(missing), "every per-condition array of a StripResult")
        self._grid = grid
        self._a = {}
        for name, tail in _ARRAYS.items():
            a = np.array(arrays[name], copy=True)
            a = a.reshape(grid.shape + (a.shape[-len(tail):] if tail else ()))
            a.flags.writeable = False
            self._a[name] = a
        self._restoring = np.array(restoring, float)
        self._restoring.flags.writeable = False
        c = dict(constants)
        self.rho, self.g, self.L, self.B = float(c["rho"]), grid.g, grid.L, float(c["B"])
        self.mass, self.volume, self.waterplane_area = float(c["mass"]), float(c["volume"]), float(c["waterplane_area"])
        self._section_x = np.asarray(c["section_x"], float)
        self.particulars = particulars
        self.options = options
        """The engine.StripOptions of the run (end_terms says how immersed ends were treated)."""
        self._notes = tuple(notes)
        self.roll_damping = roll_damping
        """The viscous roll damping the run used (engine/roll/strip.py RollLinearisation: components, the roll
        amplitude each condition was linearised at, convergence), or None without one (docs/roll.md)."""
        self._failures = tuple(sorted((tuple(int(v) for v in i), str(r)) for i, r in failures))
        self._kochin_inputs = None
        self._parts = ()  # the runs a concat_results joined: their steady forces are joined, not recomputed

    # --- the grid (GridViews gives grid, shape, froude, headings, wavelengths, ω, ω_e, speed, notes, failures;
    # CoefficientViews added_mass, damping, restoring, froude_krylov)
    @property
    def encounter_region(self) -> np.ndarray:
        """Note 1's region per condition: 'head', 'beam', 'I', 'II', 'III' or 'zero'."""
        return self._grid.region.copy()

    # --- coefficients, forces and motions -----------------------------------------------------
    @staticmethod
    def _method(method, allowed=METHODS):
        if method not in allowed:
            raise InputError.single("method", method, "one of " + ", ".join(repr(m) for m in allowed))
        return allowed.index(method)

    @staticmethod
    def _about(about):
        if about not in ("G", "O"):
            raise InputError.single("about", about, "'G' (centre of gravity) or 'O' (midship, waterline)")
        return "" if about == "G" else "_o"

    @property
    def added_mass_o(self) -> np.ndarray:
        """Added mass about O (midship, waterline)."""
        return self._a["added_mass_o"].copy()

    @property
    def damping_o(self) -> np.ndarray:
        """Wave damping about O."""
        return self._a["damping_o"].copy()

    def froude_krylov_about(self, about="G") -> np.ndarray:
        """Froude-Krylov force about G or O (midship, waterline)."""
        return self._a["froude_krylov" + self._about(about)].copy()

    @property
    def froude_krylov_ends(self) -> np.ndarray:
        """Froude-Krylov force on the flat immersed end walls alone (transom, cut bulb) about G, complex (…, 6).

        With ``StripOptions.end_terms`` 'include' (default) or 'closed' it is part of ``froude_krylov``,
        ``exciting`` and ``rao`` (through the closed-body n1 terms); with 'seed' it is not (seed 001's strip
        sum; docs/strip.md, Ends). Zero for a hull whose end stations have no immersed area.
        """
        return self._a["froude_krylov_ends"].copy()

    def exciting(self, method="exact", about="G") -> np.ndarray:
        """Total wave exciting force, complex (…, 6): ``method`` in 'exact', 'nsm', 'stf'."""
        m = self._method(method)
        return self._a["exciting" + self._about(about)][..., m, :].copy()

    def rao(self, method="exact", about="G") -> np.ndarray:
        """Motions per unit wave amplitude, complex (…, 6), m/m and rad/m, with that method's force."""
        m = self._method(method)
        return self._a["rao" + self._about(about)][..., m, :].copy()

    # --- far field ----------------------------------------------------------------------------
    @property
    def kochin_inputs(self):
        """The far-field inputs (engine.farfield.KochinInputs): 2D Kochin functions, motions about O."""
        if self._kochin_inputs is None:  # derived once from the immutable arrays
            from .farfield.inputs import KochinInputs

            gr, n = self._grid, self._grid.n
            rao_o = self._a["rao_o"].reshape(n, 3, 6)
            self._kochin_inputs = KochinInputs(
                x=self._section_x, L=self.L, B=self.B, g=self.g, U=gr.U, omega0=np.sqrt(self.g * gr.k0),
                omega=gr.omega_e.reshape(n), beta=gr.beta, kochin_rad=self._a["kochin"].reshape(n, -1, 4),
                kochin_dif_exact=self._a["kochin7"].reshape(n, -1, 2),
                kochin_dif_nsm=self._a["kochin7_nsm"].reshape(n, -1, 2), motions_exact=rao_o[:, 0],
                motions_nsm=rao_o[:, 1], failed=self._a["failed"].reshape(n),
            )
        return self._kochin_inputs

    def steady(self, method="exact", motion="free", options=None) -> SteadyResult:
        """Added resistance, steady sway force and yaw moment of one (method, motion), with their notes.

        Parameters
        ----------
        method : {"exact", "nsm"}
            The diffraction Kochin functions and the free body's motions of that method.
        motion : {"free", "fixed"}
            The ship moving with its RAOs, or restrained.
        options : engine.FarFieldOptions, optional
            The far field's numerical choices (end treatment, cut-off); the defaults when None.

        Returns
        -------
        SteadyResult
            The three forces per ζa² on the grid, the far field's notes, and the conditions they leave NaN.

        Raises
        ------
        engine.InputError
            A method, motion or options value outside those allowed.

        Notes
        -----
        Seed 001 (146)-(151), through the pure function engine.farfield.steady_forces, which caches once on
        the far-field inputs. The result itself does not change.
        """
        from .farfield.of_strip import strip_steady  # the far field computes; this record only delegates

        return strip_steady(self, method, motion, options)

    @property
    def parts(self) -> tuple:
        """The runs :func:`concat_results` joined into this one (empty for a single run)."""
        return self._parts

    def added_resistance(self, method="exact", motion="free", options=None) -> np.ndarray:
        """Added resistance per ζ_a², N/m², positive opposing forward motion, seed 001 (146)-(151).
        ``options``: engine.farfield.FarFieldOptions (e.g. ``end_treatment="cutoff"``)."""
        return self.steady(method, motion, options).added_resistance

    def sway_force(self, method="exact", motion="free", options=None) -> np.ndarray:
        """Steady sway force per ζ_a², N/m², positive toward +y (starboard); ``options`` as above."""
        return self.steady(method, motion, options).sway_force

    def yaw_moment(self, method="exact", motion="free", options=None) -> np.ndarray:
        """Steady yaw moment per ζ_a², N·m/m², positive about +z (bow to starboard); ``options`` as above."""
        return self.steady(method, motion, options).yaw_moment

    # --- labels and the labelled dataset ------------------------------------------------------
    def unit(self, name, dof=None) -> str:
        """Unit of a result name (per DOF where it depends on the DOF index 0..5)."""
        u = VARIABLES[name].units
        if u.startswith("DOF:") and dof is None:
            return "per DOF pair" if u in ("DOF:added_mass", "DOF:damping", "DOF:restoring") else "per DOF"
        if u in ("DOF:added_mass", "DOF:damping", "DOF:restoring"):
            return _unit(name, dof[0], dof[1]) if isinstance(dof, tuple) else "per DOF pair"
        return _unit(name, dof, dof)

    def to_xarray(self, steady: bool = True, options=None):
        """The labelled dataset of this result, in Capytaine's manner.

        Parameters
        ----------
        steady : bool
            Add the steady forces of every (method, motion) (NaN for 'stf', which has none of its own).
        options : engine.FarFieldOptions, optional
            The far field's options for those steady forces.

        Returns
        -------
        xarray.Dataset
            Coordinates ``froude``, ``heading_deg``, ``wavelength_ratio`` (with ``omega``, ``omega_e``),
            ``influenced_dof``, ``dof``, ``exciting_method`` ('exact', 'nsm', 'stf'), ``motion``; every
            variable with ``long_name`` and ``units`` from engine.variables; complex values complex.

        Notes
        -----
        Conventions in the ``convention`` attribute (docs/results.md); ``notes`` and ``failures`` attributes
        list the run's and the steady forces'. :meth:`labelled` gives the same arrays without xarray.

        Examples
        --------
        >>> from seasheet import engine
        >>> hull = engine.example_hull("box")
        >>> r = engine.solve_strip(hull, engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=[1, 2]),
        ...                        engine.StripOptions(n_panels=8))
        >>> ds = r.to_xarray()
        >>> a33 = ds["added_mass"].sel(influenced_dof="heave", dof="heave", wavelength_ratio=2.0)
        >>> a33.dims, bool(a33.values.item() > 0)
        (('froude', 'heading_deg'), True)
        """
        return self.labelled(steady, options).to_xarray()

    def labelled(self, steady: bool = True, options=None):
        """The labelled arrays of :meth:`to_xarray` without building a Dataset (engine.dataset.Labelled:
        ``.sel(name, **labels)``), for callers that read often and fast."""
        from .dataset import condition_coords, label

        gr, a = self._grid, self._a
        arrays = {n: a[n] for n in ("added_mass", "damping", "added_mass_o", "damping_o", "froude_krylov",
                                    "froude_krylov_ends", "exciting", "rao")}
        arrays["scattering"] = a["exciting"] - a["froude_krylov"][..., None, :]
        arrays["restoring"] = self._restoring
        arrays["failed"] = a["failed"]
        arrays["encounter_region"] = gr.region
        notes = list(self._notes)
        failures = [f"{i}: {r}" for i, r in self._failures]
        if steady:
            from .farfield.of_strip import evaluate_all

            evaluate_all(self, options)  # the four together: one pass over the k-nodes
            for name in ("added_resistance", "sway_force", "yaw_moment"):
                arrays[name] = np.full(self.shape + (3, 2), np.nan)
            for im, m in enumerate(STEADY_METHODS):
                for jm, mo in enumerate(MOTIONS):
                    s = self.steady(m, mo, options)
                    for name in ("added_resistance", "sway_force", "yaw_moment"):
                        arrays[name][..., im, jm] = getattr(s, name)
                    notes += [n for n in s.notes if n not in notes]
                    failures += [f"{i}: {r}" for i, r in s.failures]
        coords = condition_coords(gr.froude, gr.headings_deg, gr.wavelength_ratios, gr.omega, gr.omega_e)
        coords["speed"] = ("froude", self.speed, {"long_name": VARIABLES["speed"].long_name, "units": "m/s"})
        attributes = {"result": "strip theory (Kashiwagi's INSM, seed 001)", "rho": self.rho, "g": self.g,
                      "L": self.L, "B": self.B, "mass": self.mass, "volume": self.volume,
                      "waterplane_area": self.waterplane_area, "notes": notes, "failures": failures}
        if self.options is not None:
            attributes["options"] = repr(self.options)
        return label(arrays, coords, methods=METHODS, motions=MOTIONS if steady else None, attributes=attributes)

    def to_netcdf(self, path, steady: bool = True) -> None:
        """Write :meth:`to_xarray` to a NetCDF file (complex values split as Capytaine does), atomically."""
        from .dataset import write_netcdf

        write_netcdf(self.to_xarray(steady), path)

    def to_dataframe(self, steady: bool = True):
        """The long table (pandas.DataFrame) of :meth:`to_xarray`, complex values as re/im columns."""
        from .dataset import to_dataframe

        return to_dataframe(self.to_xarray(steady))

    def __repr__(self) -> str:
        return (f"StripResult(shape={self.shape}, froude={self._grid.froude.tolist()}, "
                f"failures={len(self._failures)})")


def concat_results(results, dim: str = "wavelength_ratio") -> StripResult:
    """One StripResult from runs that differ only in their wavelengths.

    Parameters
    ----------
    results : sequence of StripResult
        Runs of the same hull and options over the same speeds × headings (None entries are skipped).
    dim : str
        The dimension to join along; only "wavelength_ratio".

    Returns
    -------
    StripResult
        The runs joined in the order given; the one run itself when there is one. Its steady forces are
        the runs' own, joined (each condition's is independent of the others, docs/farfield.md).

    Raises
    ------
    engine.InputError
        No run, or runs on different hulls, speeds or headings.
    """
    parts = [r for r in results if r is not None]
    if dim != "wavelength_ratio":
        raise InputError.single("dim", dim, "'wavelength_ratio' (runs split along the wavelengths)")
    if not parts:
        raise InputError.single("results", results, "at least one StripResult")
    if len(parts) == 1:
        return parts[0]
    first = parts[0]
    for p in parts[1:]:
        if not (np.array_equal(p._grid.froude, first._grid.froude)
                and np.array_equal(p._grid.headings_deg, first._grid.headings_deg)
                and np.array_equal(p._section_x, first._section_x) and p.rho == first.rho and p.L == first.L):
            raise InputError.single("results", "runs on different hulls, speeds or headings",
                                    "runs that differ only in their wavelengths")
    grids = [p._grid for p in parts]
    n_w = np.cumsum([0] + [gr.wavelength_ratios.size for gr in grids])

    def flat(name):  # a flat (n_cond,) array of each grid, joined along the wavelength axis
        return np.concatenate([getattr(gr, name).reshape(gr.shape) for gr in grids], axis=2).ravel()

    g0 = first._grid
    grid = replace(g0, wavelength_ratios=np.concatenate([gr.wavelength_ratios for gr in grids]),
                   omega=np.concatenate([gr.omega for gr in grids]), U=flat("U"), beta=flat("beta"), k0=flat("k0"),
                   omega_e=np.concatenate([gr.omega_e for gr in grids], axis=2),
                   region=np.concatenate([gr.region for gr in grids], axis=2))
    arrays = {n: np.concatenate([p._a[n] for p in parts], axis=2) for n in _ARRAYS}
    notes, failures = [], []
    for k, p in enumerate(parts):
        notes += [n for n in p._notes if n not in notes]
        failures += [((i, j, w + int(n_w[k])), r) for (i, j, w), r in p._failures]
    constants = dict(rho=first.rho, B=first.B, mass=first.mass, volume=first.volume,
                     waterplane_area=first.waterplane_area, section_x=first._section_x)
    rolls = [p.roll_damping for p in parts]
    roll = None
    if all(r is not None for r in rolls):  # issue 15: the viscous roll damping, joined the same way
        from .roll.strip import concat as concat_roll

        roll = concat_roll(rolls)
    out = StripResult(grid, arrays, first._restoring, constants, particulars=first.particulars,
                      options=first.options, notes=notes, failures=failures, roll_damping=roll)
    out._parts = tuple(parts)
    return out
