"""Project files: one JSON document with a schema version holding a whole session.

Layout (schema 1)::

    {"format": "seasheet-project", "schema_version": 1, "saved_by": "seasheet 0.1.0",
     "name": "...", "notes": "...",
     "hull": {"name", "shape": {"kind": "wigley" | "box" | "offsets" | "particulars", ...},
              "rho", "mass": {"KG", "LCG", "kxx", "kyy", "kzz"}, "n_sections", "section_spacing",
              "bilge_keels": {"length", "breadth", "x_center"} (optional)},
     "conditions": {"froude": [...], "headings_deg": [...], "wavelength_ratios": [...]},
     "options": {StripOptions fields},
     "seaway": {...}}   (optional: criteria, sea state, spreading, scatter file; engine/seaway/project_io.py)

Saving is atomic (a temporary file in the same folder, flushed and fsynced, then ``os.replace``), so
a failed save leaves the previous file intact. Loading a corrupt, truncated or future-version file
raises :class:`engine.InputError` and changes nothing.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, fields
from pathlib import Path

from ..errors import InputError, Problems
from ..model import Conditions, StripOptions

FORMAT = "seasheet-project"
SCHEMA_VERSION = 1


@dataclass(frozen=True, eq=False)
class Project:
    """A whole session: the hull, the sweep of conditions and the strip options.

    What :func:`save_project` writes and :func:`load_project` reads (layout in this module's docstring).

    Parameters
    ----------
    hull : Hull
        The :class:`engine.Hull`.
    conditions : Conditions, default Conditions()
        Speeds × headings × wavelengths.
    options : StripOptions, default StripOptions()
        Numerical options of the strip run.
    name : str, default ""
        A title for the session.
    notes : str, default ""
        Free text kept with the project.
    seaway : dict, default {}
        The seaway entry: criteria, sea state, spreading, scatter file (engine/seaway/project_io.py).
    """

    hull: object
    """The :class:`engine.Hull`."""
    conditions: Conditions = field(default_factory=Conditions)
    """Speeds × headings × wavelengths."""
    options: StripOptions = field(default_factory=StripOptions)
    """Numerical options of the strip run."""
    name: str = ""
    """A title for the session."""
    notes: str = ""
    """Free text kept with the project."""
    seaway: dict = field(default_factory=dict)
    """The seaway entry (criteria, sea state, spreading, scatter file): engine/seaway/project_io.py's layout."""

    def to_dict(self) -> dict:
        """The project as the JSON-ready dict of the project file."""
        from ..version import __version__

        return {
            "format": FORMAT, "schema_version": SCHEMA_VERSION, "saved_by": f"seasheet {__version__}",
            "name": self.name, "notes": self.notes, "hull": self.hull.to_dict(),
            "conditions": {f.name: list(getattr(self.conditions, f.name)) for f in fields(Conditions)},
            "options": {f.name: getattr(self.options, f.name) for f in fields(StripOptions)},
        } | ({"seaway": self.seaway} if self.seaway else {})


def save_project(hull_or_project, path) -> Path:
    """Write a project file atomically.

    Parameters
    ----------
    hull_or_project : Hull or Project
        A whole :class:`Project`, or a bare hull (saved with default conditions and options).
    path : str or path-like
        The file to write (``.json`` by convention); an existing file is replaced.

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    engine.InputError
        If ``hull_or_project`` is neither a Hull nor a Project, or holds values JSON cannot store
        (non-finite numbers).
    OSError
        If the folder cannot be written; the previous file, if any, is then left intact.

    Notes
    -----
    A temporary file in the same folder is written, flushed and fsynced, then moved over ``path`` with
    ``os.replace``, so a failed save never leaves a partial file. The file records the schema version
    and the program version that saved it.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.save_project(engine.example_hull("box"), tmp_path / "box.json").name  # tmp_path: a folder
    'box.json'
    """
    from .hull import Hull

    if isinstance(hull_or_project, Hull):
        project = Project(hull=hull_or_project)
    elif isinstance(hull_or_project, Project):
        project = hull_or_project
    else:
        raise InputError.single("hull_or_project", type(hull_or_project).__name__, "an engine.Hull or engine.Project")
    try:
        text = json.dumps(project.to_dict(), indent=1, allow_nan=False, ensure_ascii=False)
    except (TypeError, ValueError) as exc:
        raise InputError.single("project", str(exc), "finite numbers and plain values only") from None
    from ..report.atomic import atomic_write_text

    # atomic: a temporary file beside the target, fsync, rename (a symlink is written through)
    return Path(atomic_write_text(path, text + "\n", "path"))


def load_project(path) -> Project:
    """Read a project file.

    Parameters
    ----------
    path : str or path-like
        A file written by :func:`save_project` (schema 1).

    Returns
    -------
    Project
        The hull, conditions, options, name and notes it holds.

    Raises
    ------
    engine.InputError
        For any defect, naming what is wrong: an unreadable, non-UTF-8, corrupt or truncated file, a
        wrong format or future schema version, a missing or invalid field. Nothing is changed.

    Examples
    --------
    >>> from seasheet import engine
    >>> path = engine.save_project(engine.example_hull("box"), tmp_path / "box.json")
    >>> engine.load_project(path).hull.name
    'box'

    The file must lie within the limits of ``engine/limits.py`` (size, nesting depth, number length).
    """
    from ..limits import read_json

    path = Path(path)
    return project_from_dict(read_json(path, "file", "a SeaSheet project file"), source=str(path))


def project_from_dict(doc, source="project") -> Project:
    """Build a :class:`Project` from a parsed document (see the module docstring for the layout)."""
    if not isinstance(doc, dict):
        raise InputError.single("file", source, "a JSON object (a SeaSheet project)")
    if doc.get("format") != FORMAT:
        raise InputError.single("format", doc.get("format"), f"'{FORMAT}' (this is not a SeaSheet project)")
    ver = doc.get("schema_version")
    if not (isinstance(ver, int) and not isinstance(ver, bool) and ver >= 1):
        raise InputError.single("schema_version", ver, f"a whole number 1..{SCHEMA_VERSION}")
    if ver > SCHEMA_VERSION:
        raise InputError.single("schema_version", ver,
                                f"at most {SCHEMA_VERSION}: the file was written by a newer SeaSheet; update to open it")
    p = Problems()
    hull = None
    try:
        hull = hull_from_dict(_get(doc, "hull", dict))
    except InputError as exc:
        p.items.extend(exc.problems)
    conditions = _record(doc, "conditions", Conditions, p, "lists of numbers for froude, headings_deg, wavelength_ratios")
    options = _record(doc, "options", StripOptions, p, "the StripOptions fields")
    name, notes = doc.get("name", ""), doc.get("notes", "")
    if not isinstance(name, str):
        p.add("name", name, "text")
    if not isinstance(notes, str):
        p.add("notes", notes, "text")
    seaway = doc.get("seaway", {})  # optional: files without it load as before
    if seaway:
        from ..seaway.project_io import from_project_dict

        try:
            from_project_dict(seaway)
        except InputError as exc:
            p.items.extend(exc.problems)
    p.raise_if_any()
    return Project(hull=hull, conditions=conditions, options=options, name=name, notes=notes, seaway=seaway)


def _record(doc: dict, key: str, record, p: Problems, allowed: str):
    """``record(**doc[key])`` (its defaults when the key is absent), or None with the problems added to ``p``."""
    try:
        d = doc.get(key, {})
        if not isinstance(d, dict):
            raise InputError.single(key, type(d).__name__, f"an object of {record.__name__} fields")
        _only(d, record, key)
        return record(**d)
    except InputError as exc:
        p.items.extend(exc.problems)
    except (TypeError, ValueError) as exc:
        p.add(key, str(exc), allowed)
    return None


def _only(d: dict, record, where: str):
    known = {f.name for f in fields(record)}
    extra = sorted(set(d) - known)
    if extra:
        raise InputError.single(f"{where}.{extra[0]}", d[extra[0]], f"one of {', '.join(sorted(known))}")


def _get(d: dict, key: str, kind, where: str = ""):
    name = f"{where}{key}"
    if key not in d:
        raise InputError.single(name, None, "present (the file is incomplete)")
    v = d[key]
    if kind is float:
        if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)):
            raise InputError.single(name, v, "a finite number")
        return float(v)
    if not isinstance(v, kind):
        raise InputError.single(name, v, f"a {kind.__name__ if isinstance(kind, type) else kind}")
    return v


def shape_from_dict(s: dict):
    """The geometry of a ``hull.shape`` entry."""
    from .analytic import BoxShape, WigleyShape
    from .offsets import OffsetShape

    kind = s.get("kind")
    w = "hull.shape."
    if kind == "wigley":
        return WigleyShape(*(_get(s, k, float, w) for k in ("L", "B", "d", "c2", "alpha")))
    if kind == "box":
        return BoxShape(*(_get(s, k, float, w) for k in ("L", "B", "d")))
    if kind == "offsets":
        secs = []
        for i, sec in enumerate(_get(s, "sections", list, w)):
            ws = f"{w}sections[{i}]."
            if not isinstance(sec, dict):
                raise InputError.single(f"{w}sections[{i}]", sec, "an object with station, x, y, z")
            y, z = _get(sec, "y", list, ws), _get(sec, "z", list, ws)
            try:
                yv = [float(v) for v in y]
                zv = [float(v) for v in z]
            except (TypeError, ValueError):
                raise InputError.single(f"{ws}y/z", (y, z), "lists of numbers") from None
            secs.append((str(sec.get("station", i)), _get(sec, "x", float, ws), yv, zv))
        return OffsetShape(secs, _get(s, "draft", float, w), _get(s, "L", float, w),
                           source=str(s.get("source", "")))
    if kind == "particulars":
        from .particulars import shape_from_particulars_dict

        return shape_from_particulars_dict(_get(s, "particulars", dict, w))
    raise InputError.single(f"{w}kind", kind, "'wigley', 'box', 'offsets' or 'particulars'")


def hull_from_dict(h: dict):
    """A :class:`engine.Hull` from the project file's ``hull`` entry."""
    from .hull import Hull

    shape = shape_from_dict(_get(h, "shape", dict, "hull."))
    mass = _get(h, "mass", dict, "hull.")
    kw = {k: _get(mass, k, float, "hull.mass.") for k in ("KG", "LCG", "kxx", "kyy", "kzz")}
    n = h.get("n_sections", 40)
    keels = None
    if h.get("bilge_keels") is not None:  # optional (issue 15): files without it load as before
        from .keels import BilgeKeels

        bk = _get(h, "bilge_keels", dict, "hull.")
        _only(bk, BilgeKeels, "hull.bilge_keels")
        keels = BilgeKeels(**{k: _get(bk, k, float, "hull.bilge_keels.") for k in bk})
    return Hull(shape, name=str(h.get("name", "hull")), rho=_get(h, "rho", float, "hull."),
                n_sections=n, section_spacing=h.get("section_spacing", "uniform"), bilge_keels=keels, **kw)
