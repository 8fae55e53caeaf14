"""Hulls: analytic forms, boxes, offset tables, particulars-only synthesis; hydrostatics; project files.

See docs/hulls.md for how each kind is built and discretised.
"""

from __future__ import annotations

import math

from .. import constants
from ..errors import InputError
from .analytic import BoxShape, WigleyShape
from .hull import Hull
from .hydrostatics import Hydrostatics
from .keels import BilgeKeels
from .particulars import hull_from_particulars
from .project import Project, load_project, save_project

__all__ = ["Hull", "Hydrostatics", "Project", "wigley_hull", "box_hull", "example_hull", "example_hulls",
           "load_hull", "load_project", "save_project", "hull_from_particulars", "BilgeKeels"]


def wigley_hull(L, B, d, c2=0.2, alpha=1.0, n_sections=60, KG=None, LCG=0.0, kxx=None, kyy=None,
                kzz=None, rho=1025.0, *, OG=None, GM=None, name=None) -> Hull:
    """A hull of the Wigley family, analytic sections on the exact contour.

    Parameters
    ----------
    L : float
        Length, m.
    B : float
        Breadth at the waterline, m.
    d : float
        Draught, m.
    c2 : float, default 0.2
        Coefficient of the ξ² term of the waterlines.
    alpha : float, default 1.0
        Weight of the modification term (0: the classic Wigley hull).
    n_sections : int, default 60
        Section intervals along the length (even: Simpson's rule).
    KG : float, optional
        Height of G above the keel, m.
    LCG : float, default 0.0
        Longitudinal position of G from midship, m, positive forward.
    kxx, kyy, kzz : float, optional
        Roll, pitch and yaw radii of gyration about G, m (defaults k_xx = 0.35 B, k_yy = k_zz = 0.25 L).
    rho : float, default 1025.0
        Water density, kg/m³.
    OG : float, optional
        Depth of G below the waterline, m (an extension over API.md).
    GM : float, optional
        Transverse metacentric height, m (an extension over API.md). Give at most one of KG, OG, GM;
        with none, GM = 0.05 B is assumed (and noted).
    name : str, optional
        The hull's name (default ``"modified Wigley"`` at c2 = 0.2, α = 1, else one naming c2 and α).

    Returns
    -------
    Hull
        With its defaults recorded in ``notes``.

    Raises
    ------
    engine.InputError
        Naming every invalid dimension, shape parameter (c2, α in [-0.5, 2], η ≥ 0) or mass property
        (two of KG, OG, GM that disagree name both).

    Notes
    -----
    η = (1−ζ²)(1−ξ²)(1+c2 ξ²) + α ζ²(1−ζ⁸)(1−ξ²)⁴ with ξ = 2x/L, ζ = z/d, half-breadth y = (B/2) η:
    seed 001 (244) at c2 = 0.2, α = 1 (the modified Wigley), the classic Wigley at c2 = 0, α = 0.
    Defaults (API.md): k_yy = k_zz = 0.25 L, k_xx = 0.35 B, and GM = 0.05 B when none of KG, OG, GM
    is given.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.wigley_hull(2.0, 0.3, 0.125, OG=0.0404).n_sections
    60
    """
    shape = WigleyShape(L, B, d, c2=c2, alpha=alpha)
    if name is None:
        name = "modified Wigley" if (c2, alpha) == (0.2, 1.0) else f"Wigley (c2={c2}, alpha={alpha})"
    return Hull(shape, name=name, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy, kzz=kzz,
                n_sections=n_sections)


def box_hull(L, B, d, n_sections=40, KG=None, LCG=0.0, kxx=None, kyy=None, kzz=None, rho=1025.0, *,
             OG=None, GM=None, name="box") -> Hull:
    """A rectangular barge L × B × d.

    Parameters
    ----------
    L : float
        Length, m.
    B : float
        Breadth, m.
    d : float
        Draught, m.
    n_sections : int, default 40
        Section intervals along the length (even: Simpson's rule).
    KG : float, optional
        Height of G above the keel, m.
    LCG : float, default 0.0
        Longitudinal position of G from midship, m, positive forward.
    kxx, kyy, kzz : float, optional
        Roll, pitch and yaw radii of gyration about G, m (defaults k_xx = 0.35 B, k_yy = k_zz = 0.25 L).
    rho : float, default 1025.0
        Water density, kg/m³.
    OG : float, optional
        Depth of G below the waterline, m (an extension over API.md).
    GM : float, optional
        Transverse metacentric height, m (an extension over API.md). Give at most one of KG, OG, GM;
        with none, GM = 0.05 B is assumed (and noted).
    name : str, default "box"
        The hull's name.

    Returns
    -------
    Hull
        With a note that the end walls are not strip sections.

    Raises
    ------
    engine.InputError
        Naming every invalid dimension or mass property.

    Notes
    -----
    Sections only: the end walls are not sections, so their forces are not in the
    strip sums unless ``StripOptions(end_terms=...)`` adds the end terms (docs/strip.md, "Ends").
    """
    return Hull(BoxShape(L, B, d), name=name, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy,
                kzz=kzz, n_sections=n_sections,
                notes=["box: the end walls are not strip sections; their forces are not in strip results"])


def _modified_wigley() -> Hull:
    # source: seed 001 Fig. 5 (L, B, d, OG, k/B, k/L; 60 sections); model basin: fresh water
    L, B = 2.0, 0.3
    return wigley_hull(L, B, 0.125, c2=0.2, alpha=1.0, n_sections=60, OG=0.0404, LCG=0.0, kxx=0.35 * B,
                       kyy=0.248 * L, kzz=0.248 * L, rho=constants.RHO_FRESH, name="modified-wigley")


def _box() -> Hull:
    # a 10 m × 2 m × 0.5 m barge with GM 0.5 m: every hydrostatic figure has a closed form
    return box_hull(10.0, 2.0, 0.5, n_sections=40, GM=0.5, kxx=0.35 * 2.0, kyy=2.5, kzz=2.5,
                    rho=constants.RHO_SEA, name="box")


def _s175() -> Hull:
    from .offsets import s175_hull

    return s175_hull()


def _journee(B: float, name: str) -> Hull:
    # source: Journée (1992), TU Delft report 0909: L 3 m, d 0.1875 m, c2 0.2, alpha 1 (I, II), k_yy 0.25 L,
    # fresh water (THEORY.md "Hulls used in the checks"). Their KG is not in the validation data here; the
    # hull's default GM = 0.05 B stands in (noted): it moves G vertically, which head-sea heave and pitch
    # barely feel (the tank restrained roll)
    L = 3.0
    h = wigley_hull(L, B, 0.1875, c2=0.2, alpha=1.0, n_sections=60, LCG=0.0, kyy=0.25 * L, kzz=0.25 * L,
                    rho=constants.RHO_FRESH, name=name)
    return h._with_notes([f"{name}: Journée's (1992) model; its KG is not in the validation data, so the default "
                          "GM = 0.05 B places G (head-sea heave and pitch barely depend on it)"])


_EXAMPLES = {"modified-wigley": _modified_wigley, "box": _box, "s175": _s175,
             "wigley-I": lambda: _journee(0.3, "wigley-I"), "wigley-II": lambda: _journee(0.6, "wigley-II")}


def example_hulls() -> list[str]:
    """Names accepted by :func:`example_hull`.

    Returns
    -------
    list of str
        ``["modified-wigley", "box", "s175", "wigley-I", "wigley-II"]``.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.example_hulls()
    ['modified-wigley', 'box', 's175', 'wigley-I', 'wigley-II']
    """
    return list(_EXAMPLES)


_BUILT: dict[str, Hull] = {}  # name -> the example, built once (Hulls are immutable)


def example_hull(name: str = "modified-wigley") -> Hull:
    """An example hull, built once per process.

    Parameters
    ----------
    name : {'modified-wigley', 'box', 's175', 'wigley-I', 'wigley-II'}, default 'modified-wigley'
        ``modified-wigley``: seed 001 Fig. 5 (L 2 m, B 0.3 m, d 0.125 m, OG 0.0404 m, fresh water,
        60 sections); ``box``: a 10 m × 2 m × 0.5 m barge with GM 0.5 m (closed-form hydrostatics);
        ``s175``: the ITTC S-175 offsets in resources/ at its design draught 9.5 m; ``wigley-I``,
        ``wigley-II``: Journée's (1992) tank models, L 3 m, d 0.1875 m, B 0.3 m and 0.6 m (docs/3d.md).

    Returns
    -------
    Hull
        Shared between calls (a Hull is immutable), so its panels and the 2D solver's per-PanelSet
        parts are reused by every run on it, and the S-175 file is read once.

    Raises
    ------
    engine.InputError
        If ``name`` is not one of :func:`example_hulls`.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.example_hull("modified-wigley").name
    'modified-wigley'
    """
    try:
        make = _EXAMPLES[name]
    except (KeyError, TypeError):
        raise InputError.single("name", name, f"one of {', '.join(_EXAMPLES)}") from None
    if name not in _BUILT:
        _BUILT[name] = make()
    return _BUILT[name]


def _override_notes(stored: Hull, given: dict, source: str) -> list[str]:
    """Notes for keywords of :func:`load_hull` that replace a value the project file holds."""
    m = dict(stored.mass_properties(), rho=stored.rho)
    units = {"rho": "kg/m³"}
    out = []
    for k, v in given.items():
        old = m[k]
        if isinstance(v, (int, float)) and math.isclose(float(v), old, rel_tol=1e-12, abs_tol=1e-15):
            continue
        was = f"{k} = {old:.6g} {units.get(k, 'm')}"
        if k in ("OG", "GM"):
            was += f", from its KG = {m['KG']:.6g} m"
        out.append(f"{k} = {v!r} {units.get(k, 'm')} from load_hull overrides the value in {source} ({was})")
    return out


def load_hull(path, *, draft=None, KG=None, LCG=None, kxx=None, kyy=None, kzz=None, rho=None,
              x_positive="forward", x_origin="midship", OG=None, GM=None, L=None, n_sections=None,
              section_spacing=None, name=None, forward_axis="+x", up_axis="+z", mesh_units="m",
              stations=None) -> Hull:
    """A hull from a project (.json), offsets (.csv, .xlsx), a mesh (.stl, .obj) or PDStrip geometry (.out).

    Keywords supply what the file lacks; for a project file they replace the stored values, and each
    replaced value is named in the hull's ``notes`` (as are a ``draft`` or ``L`` that differ from an
    offsets file's header).

    Parameters
    ----------
    path : str or path-like
        A project file (``.json``) or an offsets table (``.csv``, ``.xlsx``; layouts in docs/hulls.md).
    draft : float, optional
        Draught, m, at which the offsets are cut (default: the file's ``T=`` header). Offsets only.
    KG, LCG, kxx, kyy, kzz : float, optional
        Mass properties, m: height of G above the keel, G from midship (positive forward), radii of
        gyration about G. Missing ones take the :class:`Hull` defaults (noted).
    rho : float, optional
        Water density, kg/m³.
    x_positive : {'forward', 'aft'}, default 'forward'
        Direction of the table's x (the S-175 file needs ``"aft"``). Offsets only.
    x_origin : {'midship', 'ap', 'fp'}, default 'midship'
        Origin of the table's x: midship, or a perpendicular. Offsets only.
    OG, GM : float, optional
        Depth of G below the waterline or the transverse metacentric height, m, instead of KG (give at
        most one of the three).
    L : float, optional
        Length between perpendiculars, m (default: the header's ``Lpp=``, else the stations' extent,
        noted). Offsets only.
    n_sections : int, optional
        Section intervals along the length (offsets default 40; a project keeps its own).
    section_spacing : {'uniform', 'cosine'}, optional
        Station spacing (offsets default ``'uniform'``; a project keeps its own).
    name : str, optional
        The hull's name (offsets default: the file's stem).
    forward_axis, up_axis, mesh_units, stations
        A mesh's axes toward the bow and upward ('+x', '-x', '+y', '-y', '+z', '-z'), its unit ('m', 'mm',
        'cm', 'km', 'in', 'ft') and the stations it is sliced at (engine/hull/mesh_import.py). Meshes only.

    Returns
    -------
    Hull
        With the file, the defaults used and any overrides recorded in ``notes``.

    Raises
    ------
    engine.InputError
        For a missing, unreadable or corrupt file, an unknown suffix or layout, invalid offsets
        (every problem of the table named) or invalid keywords.

    Notes
    -----
    Offsets give z above the base line, cut at ``draft``; the hull is then in seed 001's axes (x
    forward from midship, z down from the waterline). Extensions over API.md: ``OG``, ``GM``, ``L``,
    ``n_sections``, ``section_spacing``, ``name``.

    Examples
    --------
    >>> from importlib.resources import files
    >>> from seasheet import engine
    >>> csv = files("seasheet.resources") / "s175_offsets.csv"  # its header gives Lpp= and T=
    >>> engine.load_hull(csv, x_positive="aft", KG=9.55).n_sections
    40
    """
    from pathlib import Path

    from .offsets import load_offsets

    p = Path(path)
    mass = {k: v for k, v in (("KG", KG), ("OG", OG), ("GM", GM), ("LCG", LCG), ("kxx", kxx), ("kyy", kyy),
                              ("kzz", kzz), ("rho", rho)) if v is not None}
    if p.suffix.lower() == ".json":
        hull = load_project(p).hull
        if mass:
            stored = hull
            hull = hull.with_mass(**mass)
            hull = hull._with_notes(_override_notes(stored, mass, p.name))
        if n_sections is not None or section_spacing is not None:
            hull = hull.with_sections(hull.n_sections if n_sections is None else n_sections,
                                      section_spacing or hull.section_spacing)
        return hull
    if not p.is_file():
        raise InputError.single("path", str(path), "an existing .json, .csv, .xlsx, .stl, .obj or PDStrip .out file")
    if p.suffix.lower() in (".stl", ".obj", ".out"):  # a mesh or PDStrip's geometry: docs/interop.md
        if x_positive != "forward":
            raise InputError.single("x_positive", x_positive, "'forward' for a mesh or a PDStrip file (a mesh "
                                    "takes forward_axis; PDStrip's x is forward)")
        kw = dict(name=name, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy, kzz=kzz,
                  n_sections=40 if n_sections is None else n_sections, section_spacing=section_spacing or "uniform")
        if p.suffix.lower() == ".out":
            from .pdstrip_geometry import load_pdstrip_hull

            return load_pdstrip_hull(p, draft=draft, L=L, x_origin=x_origin, **kw)
        from .mesh_import import load_mesh

        if x_origin != "midship":
            raise InputError.single("x_origin", x_origin, "'midship' for a mesh (midship: the middle of its "
                                    "wetted length)")
        return load_mesh(p, draught=draft, L=L, forward_axis=forward_axis, up_axis=up_axis, mesh_units=mesh_units,
                         stations=stations, **kw)
    shape = load_offsets(p, draft=draft, L=L, x_positive=x_positive, x_origin=x_origin)
    return Hull(shape, name=name or p.stem, rho=rho, KG=KG, OG=OG, GM=GM, LCG=LCG, kxx=kxx, kyy=kyy, kzz=kzz,
                n_sections=40 if n_sections is None else n_sections, section_spacing=section_spacing or "uniform")

