"""The Hull: a shape (geometry) with density, mass properties and its section discretisation."""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from .. import constants
from ..errors import Problems
from ..geometry import PanelSet
from ..model import Particulars
from .hydrostatics import Hydrostatics, geometric, resolve_vertical_g
from .spacing import SPACINGS, stations
from .validate import check_n_sections, finite_number

LCG_LCB_TOL = 1e-3  # |LCG − LCB| / L above which the hull is noted as out of trim equilibrium
_DESIGN_PREFIXES = ("unstable in roll:", "unstable in pitch:", "not in trim equilibrium:")


def _design_notes(geo: dict, GM: float, GML: float, LCG: float, KG: float = math.nan) -> list[str]:
    """Notes a designer must see: negative GM / GM_L, G below the keel or far above it, and LCG off LCB
    (level trim is assumed regardless)."""
    out = []
    if KG < 0:
        out.append(f"KG = {KG:.4g} m: G lies below the keel (KG is measured up from the keel; the draught is "
                   f"{geo['d']:.4g} m); check the sign and the unit")
    elif KG > geo["L"]:
        out.append(f"KG = {KG:.4g} m is more than the length L = {geo['L']:.4g} m above the keel; check the unit")
    if GM < 0:
        out.append(f"unstable in roll: GM = {GM:.4g} m < 0 (G above the metacentre); the linear roll "
                   f"restoring is negative, so roll motions are not physical")
    if GML < 0:
        out.append(f"unstable in pitch: GM_L = {GML:.4g} m < 0; the pitch restoring is negative")
    dx = LCG - geo["lcb"]
    if math.isfinite(dx) and abs(dx) > LCG_LCB_TOL * geo["L"]:
        out.append(f"not in trim equilibrium: LCG = {LCG:.4g} m but LCB = {geo['lcb']:.4g} m "
                   f"(LCG − LCB = {dx:.4g} m, {100 * dx / geo['L']:.3g} % of L; tolerance "
                   f"{100 * LCG_LCB_TOL:g} %); the hull would trim, results assume level trim at this draught")
    return out


class Hull:
    """A hull ready for the engine: geometry, density, mass properties and ``n_sections``.

    Build one with :func:`engine.wigley_hull`, :func:`engine.box_hull`, :func:`engine.load_hull`,
    :func:`engine.hull_from_particulars` or :func:`engine.example_hull`. Immutable: ``with_sections``
    and ``with_mass`` return new hulls.

    Parameters
    ----------
    shape : object
        The geometry: an analytic, box, offsets or particulars shape of ``engine.hull``.
    name : str, default "hull"
        The hull's name, as reports and plots show it.
    rho : float, optional
        Water density, kg/m³, > 0 and ≤ 1e4 (None: ``engine.constants.RHO``).
    KG : float, optional
        Height of G above the keel, m.
    OG : float, optional
        Depth of G below the waterline, m.
    GM : float, optional
        Transverse metacentric height, m.
    LCG : float, optional
        Longitudinal position of G from midship, m, positive forward, within ±L/2 (None: LCB).
    kxx, kyy, kzz : float, optional
        Roll, pitch and yaw radii of gyration about G, m, > 0.
    n_sections : int, default 60
        Section intervals along the length: even (Simpson's rule), from 2 to 2000.
    section_spacing : {'uniform', 'cosine'}, default 'uniform'
        Station spacing along the length (``'cosine'``: finer at the ends).
    notes : iterable of str, default ()
        Notes to keep with the hull, before the ones it adds itself.
    bilge_keels : engine.BilgeKeels, optional
        A pair of bilge keels (read by the roll damping only; :meth:`with_bilge_keels`).

    Raises
    ------
    engine.InputError
        Naming every invalid value; two of KG, OG, GM that disagree are one problem naming both.

    Notes
    -----
    Mass properties: give at most one of KG, OG, GM; when none is given GM = 0.05 B is assumed.
    Missing radii of gyration default to k_xx = 0.35 B, k_yy = k_zz = 0.25 L, a missing LCG to LCB
    (level trim). Every default is recorded in ``notes``, and so are a negative GM or GM_L and an LCG
    more than 0.1 % of L off LCB (level trim assumed). Axes are seed 001's: x forward from midship,
    z down from the waterline.

    Examples
    --------
    >>> from seasheet import engine
    >>> hull = engine.example_hull("box")
    >>> hull.with_sections(20).n_sections, hull.n_sections
    (20, 40)
    """

    def __init__(self, shape, *, name="hull", rho=None, KG=None, OG=None, GM=None, LCG=None, kxx=None,
                 kyy=None, kzz=None, n_sections=60, section_spacing="uniform", notes=(), bilge_keels=None):
        p = Problems()
        if rho is None:
            rho = constants.RHO
        if not (finite_number(rho) and 0 < rho <= 1e4):
            p.add("rho", rho, "a water density > 0 and ≤ 1e4 kg/m³")
        check_n_sections(p, n_sections)
        if section_spacing not in SPACINGS:
            p.add("section_spacing", section_spacing, "'uniform' or 'cosine'")
        self._shape = shape
        self._name = str(name)
        notes = list(notes)
        geo = geometric(shape)
        if all(v is None for v in (KG, OG, GM)):
            GM = 0.05 * geo["B"]
            notes.append(f"GM not given: GM = 0.05 B = {GM:.4g} m assumed")
        KGv, OGv, GMv, GMLv = resolve_vertical_g(geo, KG=KG, OG=OG, GM=GM, problems=p)
        defaults = {"kxx": 0.35 * geo["B"], "kyy": 0.25 * geo["L"], "kzz": 0.25 * geo["L"]}
        radii = {}
        for key, v in (("kxx", kxx), ("kyy", kyy), ("kzz", kzz)):
            if v is None:
                radii[key] = defaults[key]
                notes.append(f"{key} not given: {key} = {defaults[key]:.4g} m assumed")
            elif finite_number(v) and v > 0:
                radii[key] = float(v)
            else:
                p.add(key, v, "a radius of gyration > 0 m")
                radii[key] = math.nan
        if LCG is None:
            LCG = geo["lcb"]
            if abs(LCG) > 1e-9 * geo["L"]:
                notes.append(f"LCG not given: LCG = LCB = {LCG:.4g} m assumed (level trim)")
        elif not (finite_number(LCG) and abs(LCG) <= 0.5 * geo["L"]):
            p.add("LCG", LCG, f"a distance from midship within ±L/2 = ±{0.5 * geo['L']:.6g} m")
            LCG = math.nan
        p.raise_if_any()
        notes += _design_notes(geo, GMv, GMLv, float(LCG), KGv)
        self._rho = float(rho)
        self._n_sections = int(n_sections)
        self._section_spacing = section_spacing
        self._geo = geo
        self._mass_props = {"KG": KGv, "OG": OGv, "GM": GMv, "GML": GMLv, "LCG": float(LCG), **radii}
        from .offsets import REVERSED_NOTE_START

        every = dict.fromkeys(notes + list(getattr(shape, "notes", ())))
        # a likely reversed hull first: it changes how every other note and result reads
        self._notes = tuple(sorted(every, key=lambda n: not n.startswith(REVERSED_NOTE_START)))
        self._panel_sets = {}  # (n_panels, spacing) -> PanelSet: one per discretisation (module note)
        self._bilge_keels = None if bilge_keels is None else self._checked_keels(bilge_keels)

    @classmethod
    def from_offsets(cls, sections=None, *, grid=None, draft=None, L=None, x_positive="forward",
                     x_origin="midship", name="offsets", rho=None, KG=None, OG=None, GM=None, LCG=None,
                     kxx=None, kyy=None, kzz=None, n_sections=40, section_spacing="uniform") -> Hull:
        """A hull from offsets in memory: what :func:`engine.load_hull` builds from the same table.

        ``sections``: per station ``(x, y, z)`` or ``(station, x, y, z)``, y the half-breadths and z the
        heights above base of its points, keel first or last (the points layout); or ``grid = (x, z, y)``:
        stations x (n_x,), waterline heights z (n_z,), half-breadths y (n_x, n_z) with NaN for "no data
        above" (the stations × waterlines layout). The parsing, the cut at ``draft`` and the fit between
        stations are the file readers' own (engine/hull/offsets.py). ``x_positive``, ``x_origin``, ``L``
        as for :func:`engine.load_hull`; the mass keywords, ``rho`` and ``n_sections`` as for :class:`Hull`.
        """
        from .offsets import offsets_shape

        shape = offsets_shape(sections, grid=grid, draft=draft, L=L, x_positive=x_positive, x_origin=x_origin,
                              source=f"{name} (in memory)")
        return cls(shape, name=name, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy, kzz=kzz,
                   n_sections=n_sections, section_spacing=section_spacing)

    # --- identity -------------------------------------------------------------------------------
    @property
    def name(self) -> str:
        """The hull's name, as reports and plots show it."""
        return self._name

    @property
    def shape(self):
        """The geometry (``kind``, ``to_dict()``)."""
        return self._shape

    @property
    def rho(self) -> float:
        """Water density, kg/m³."""
        return self._rho

    @property
    def n_sections(self) -> int:
        """Number of intervals along the length (stations at n_sections + 1 points)."""
        return self._n_sections

    @property
    def section_spacing(self) -> str:
        """How the stations are spaced along the length: 'uniform' or 'cosine'."""
        return self._section_spacing

    @property
    def notes(self) -> tuple[str, ...]:
        """Assumptions and warnings about this hull (defaults used, transom stern, …)."""
        return self._notes

    @property
    def mass(self) -> float:
        """Displacement mass ρ∇, kg."""
        return self._rho * self._geo["volume"]

    def mass_properties(self) -> dict[str, float]:
        """The resolved mass properties, defaults included.

        Returns
        -------
        dict of str to float
            ``KG``, ``OG``, ``GM``, ``GML``, ``LCG``, ``kxx``, ``kyy``, ``kzz``, all in m (a copy).
        """
        return dict(self._mass_props)

    # --- derived records ------------------------------------------------------------------------
    @cached_property
    def particulars(self) -> Particulars:
        """Main particulars and mass properties (engine.Particulars)."""
        g, m = self._geo, self._mass_props
        return Particulars(L=g["L"], B=g["B"], d=g["d"], Cb=g["Cb"], Cw=g["Cw"], Cm=g["Cm"],
                           xf=g["lcf"] - m["LCG"], KG=m["KG"], OG=m["OG"], LCG=m["LCG"], GM=m["GM"],
                           GML=m["GML"], kxx=m["kxx"], kyy=m["kyy"], kzz=m["kzz"])

    def hydrostatics(self) -> Hydrostatics:
        """Hydrostatics of the hull at its draught with its mass properties.

        Returns
        -------
        Hydrostatics
            A frozen record: volume, areas, centres, metacentric radii, form coefficients, mass and the
            position of G (units in ``engine.field_info(engine.Hydrostatics)``).
        """
        m = self._mass_props
        return Hydrostatics(**self._geo, rho=self._rho, mass=self.mass, KG=m["KG"], OG=m["OG"],
                            LCG=m["LCG"], GM=m["GM"], GML=m["GML"])

    # --- discretisation -------------------------------------------------------------------------
    @property
    def x_sections(self) -> np.ndarray:
        """(n_sections+1,) station positions, m, stern to bow."""
        return stations(self._shape.x_aft, self._shape.x_fwd, self._n_sections, self._section_spacing)

    def panels(self, n_panels: int = 30, spacing: str = "uniform") -> PanelSet:
        """Sections × panels for the 2D solver at :attr:`x_sections`.

        Parameters
        ----------
        n_panels : int, default 30
            Panels per half section, keel to waterline, from 4 to 400.
        spacing : {'uniform', 'cosine'}, default 'uniform'
            Node spacing along each section's arc length.

        Returns
        -------
        engine.geometry.PanelSet
            Read-only arrays ``x`` (n_sections+1,), ``y``, ``z`` (n_sections+1, n_panels+1) in m,
            ``nx`` (n_sections+1, n_panels) and ``degenerate`` (n_sections+1,).

        Raises
        ------
        engine.InputError
            If ``n_panels`` or ``spacing`` is invalid.

        Notes
        -----
        Nodes keel → waterline at ``uniform`` or ``cosine`` fractions of each section's arc length
        (analytic hulls: on the exact contour, every node on the surface; the box: the bilge corner is a
        node). n_x at the panel midpoints: analytic ∇F/|∇F| (seed 001 (246)) for the Wigley and the
        particulars synthesis, 0 for the box, the fitted surface's normal for offsets (docs/hulls.md).
        Built once per (n_panels, spacing) and returned read-only thereafter, so the 2D solver's
        K-independent parts (cached per PanelSet) serve every later run on this hull.
        """
        p = Problems()
        if not (finite_number(n_panels) and float(n_panels).is_integer() and 4 <= n_panels <= 400):
            p.add("n_panels", n_panels, "a whole number of panels from 4 to 400")
        if spacing not in SPACINGS:
            p.add("spacing", spacing, "'uniform' or 'cosine'")
        p.raise_if_any()
        key = (int(n_panels), spacing)
        if key not in self._panel_sets:
            x = self.x_sections
            y, z, nx, degenerate = self._shape.sections(x, int(n_panels), spacing)
            arrays = {"x": x, "y": y, "z": z, "nx": nx, "degenerate": degenerate}
            for k, a in arrays.items():
                arrays[k] = a = np.array(a)  # an own copy, then frozen: the PanelSet is shared
                a.flags.writeable = False
            self._panel_sets[key] = PanelSet(**arrays)
        return self._panel_sets[key]

    def with_sections(self, n: int, spacing: str = "uniform") -> Hull:
        """The same hull with another section discretisation.

        Parameters
        ----------
        n : int
            Section intervals along the length: even (Simpson's rule), from 2 to 2000.
        spacing : {'uniform', 'cosine'}, default 'uniform'
            Station spacing (``'cosine'``: finer at the ends).

        Returns
        -------
        Hull
            A new hull; the geometry and mass properties are those of this one.

        Raises
        ------
        engine.InputError
            If ``n`` or ``spacing`` is invalid.
        """
        return self._copy(n_sections=n, section_spacing=spacing)

    @property
    def bilge_keels(self):
        """The pair of :class:`engine.BilgeKeels`, or None (a naked hull); read by the roll damping only."""
        return self._bilge_keels

    def _checked_keels(self, keels):
        from .keels import BilgeKeels

        if not isinstance(keels, BilgeKeels):
            from ..errors import InputError

            raise InputError.single("bilge_keels", type(keels).__name__, "an engine.BilgeKeels or None")
        g = self._geo
        return keels.check_on(self._shape.x_aft, self._shape.x_fwd, g["B"], g["d"])

    def with_bilge_keels(self, keels) -> Hull:
        """The same hull with a pair of bilge keels (``None``: without).

        Parameters
        ----------
        keels : engine.BilgeKeels or None
            Length of one keel, breadth and middle from midship (m).

        Returns
        -------
        Hull
            A new hull sharing this one's geometry, mass properties and panels.

        Raises
        ------
        engine.InputError
            Keels reaching beyond the hull's ends, or a breadth not below min(B/2, d), naming the field.
        """
        import copy

        h = copy.copy(self)
        h._bilge_keels = None if keels is None else self._checked_keels(keels)
        return h

    def with_mass(self, **mass) -> Hull:
        """The same hull with other mass properties or density.

        Parameters
        ----------
        **mass : float
            Any of ``KG`` | ``OG`` | ``GM`` (one of the three, m), ``LCG``, ``kxx``, ``kyy``, ``kzz`` (m)
            and ``rho`` (kg/m³); the others keep this hull's values.

        Returns
        -------
        Hull
            A new hull; the "… not given" notes of the keys given are dropped, the design notes
            (negative GM, trim) recomputed.

        Raises
        ------
        engine.InputError
            Naming every invalid value.
        """
        kw = {"KG": self._mass_props["KG"], "LCG": self._mass_props["LCG"], "kxx": self._mass_props["kxx"],
              "kyy": self._mass_props["kyy"], "kzz": self._mass_props["kzz"]}
        if any(k in mass for k in ("KG", "OG", "GM")):
            kw.pop("KG")
        kw.update(mass)
        return self._copy(_given=set(mass), **kw)

    def _copy(self, _given=None, **kw) -> Hull:
        """A new Hull with ``kw`` replaced; "… not given" notes are dropped for the keys in ``_given``
        (default: all of ``kw``), so a default carried over unchanged keeps its note."""
        m = self._mass_props
        given = set(kw) if _given is None else _given
        base = {"name": self._name, "rho": self._rho, "KG": m["KG"], "LCG": m["LCG"], "kxx": m["kxx"],
                "kyy": m["kyy"], "kzz": m["kzz"], "n_sections": self._n_sections,
                "section_spacing": self._section_spacing, "bilge_keels": self._bilge_keels,
                "notes": [n for n in self._notes if not any(n.startswith(f"{k} not given") for k in given)
                          and not (n.startswith("GM not given") and given & {"KG", "OG", "GM"})
                          and not n.startswith(_DESIGN_PREFIXES)]}  # design notes: recomputed
        if any(k in kw for k in ("OG", "GM")):
            base.pop("KG")
        base.update(kw)
        return Hull(self._shape, **base)

    def _with_notes(self, extra) -> Hull:
        """The same hull (shared geometry and panels) with ``extra`` notes appended."""
        import copy

        h = copy.copy(self)
        h._notes = tuple(dict.fromkeys(list(self._notes) + list(extra)))
        return h

    def to_dict(self) -> dict:
        """The hull as the JSON-ready dict of a project file's ``hull`` entry.

        Returns
        -------
        dict
            ``name``, ``shape`` (its ``kind`` and parameters), ``rho`` (kg/m³), ``mass`` (``KG``,
            ``LCG``, ``kxx``, ``kyy``, ``kzz`` in m), ``n_sections`` and ``section_spacing``.
        """
        m = self._mass_props
        out = {"name": self._name, "shape": self._shape.to_dict(), "rho": self._rho,
               "mass": {k: m[k] for k in ("KG", "LCG", "kxx", "kyy", "kzz")},
               "n_sections": self._n_sections, "section_spacing": self._section_spacing}
        if self._bilge_keels is not None:  # only when present: a naked hull's entry is as before
            out["bilge_keels"] = self._bilge_keels.to_dict()
        return out

    def __repr__(self) -> str:
        g = self._geo
        return (f"Hull({self._name!r}, {self._shape.kind}, L={g['L']:.4g} m, B={g['B']:.4g} m, "
                f"d={g['d']:.4g} m, n_sections={self._n_sections})")

