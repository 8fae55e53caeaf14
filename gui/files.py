"""The window's project file: the engine's project JSON plus a ``gui`` entry (no Qt).

The file is an engine project (``engine.Project.to_dict()``: ``"format": "seasheet-project"``,
``schema_version`` 1, hull, conditions, options), so ``engine.load_project``, ``engine.load_hull`` and
``seasheet run --hull`` read it. The window adds, under ``"gui"`` (ignored by the engine)::

    {"schema": 1, "hull_source": {"kind": "example" | "file" | "offsets", …},
     "tables": {"particulars": {field: text}, "mass": {…}, "conditions": {…}, "options": {…}},
     "offsets": [[station, x, y, z], …] | null,
     "offsets_grid": [[label, z1, z2, …], [x, y1, y2, …], …] | null (the grid view's cells as typed),
     "view": {"froude": …, "heading_deg": …}}

Saves are atomic (temporary file beside the target, fsync, rename). A corrupt, truncated or
future-version file raises ``ProjectError`` and changes nothing.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

FORMAT, ENGINE_SCHEMA, SCHEMA = "seasheet-project", 1, 1


class ProjectError(ValueError):
    """A project file that cannot be read or written; the message says why."""


def _clean(v):
    """JSON without NaN: unset numbers become null."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    return v


def project_doc(project, gui: dict) -> dict:
    """The file's document: ``engine.Project.to_dict()`` (the engine's layout) plus ``gui``."""
    doc = project.to_dict()
    doc["saved_by"] = f"{doc.get('saved_by', 'seasheet')} (GUI)"
    doc["gui"] = {"schema": SCHEMA, **gui}
    return _clean(doc)


def save_project(path, doc: dict) -> Path:
    """Atomic write through engine.report.atomic_write_text (temporary file, fsync, rename)."""
    from . import bridge

    try:
        return Path(bridge.atomic_write_text(path, json.dumps(doc, indent=1, ensure_ascii=False, allow_nan=False) + "\n",
                                             field="project"))
    except bridge.InputError as exc:
        raise ProjectError("; ".join(str(p) for p in exc.problems)) from None


def load_project(path):
    """``(document, engine.Project)``; any defect raises ProjectError and nothing is changed."""
    from . import bridge

    p = Path(path)
    try:  # the engine's limits on size, nesting and number length (engine/limits.py)
        doc = bridge.read_project_json(p)
    except bridge.InputError as exc:
        raise ProjectError(f"{p.name} is not a SeaSheet project: {exc.problems[0].allowed}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ProjectError(f"{p.name} is not a SeaSheet project (no 'format': '{FORMAT}')")
    ver = doc.get("schema_version")
    if not isinstance(ver, int) or ver > ENGINE_SCHEMA:
        raise ProjectError(f"{p.name} has schema_version {ver!r}; this SeaSheet reads ≤ {ENGINE_SCHEMA}: update SeaSheet")
    gui = doc.get("gui")
    if gui is not None:
        if not isinstance(gui, dict) or not isinstance(gui.get("tables", {}), dict):
            raise ProjectError(f"{p.name}: its 'gui' entry is damaged")
        if not isinstance(gui.get("schema"), int) or gui["schema"] > SCHEMA:
            raise ProjectError(f"{p.name}: gui schema {gui.get('schema')!r}; this SeaSheet reads ≤ {SCHEMA}")
    try:
        project = bridge.load_project(p)
    except bridge.InputError as exc:
        raise ProjectError(f"{p.name}: " + "; ".join(str(x) for x in exc.problems)) from None
    return doc, project


def grid_rows(path) -> list[list[str]] | None:
    """The cells of an offsets file (CSV or the first sheet of an XLSX) when it is in the stations ×
    waterlines layout, as text (``#`` comment lines skipped); None for a points table or another file.

    The layout test is the engine's (engine/hull/offsets.py): a header naming x, y and z columns is a
    points table, anything else a grid."""
    import csv

    path = Path(path)
    rows: list[list[str]] = []
    try:
        if path.suffix.lower() == ".csv":
            for line in path.read_text(encoding="utf-8-sig").splitlines():
                if line.strip() and not line.lstrip().startswith("#"):
                    rows.append([c.strip() for c in next(csv.reader([line]))])
        elif path.suffix.lower() in (".xlsx", ".xlsm"):
            import openpyxl

            wb = openpyxl.load_workbook(path, read_only=True, data_only=True)
            try:
                for r in wb.worksheets[0].iter_rows(values_only=True):
                    cells = ["" if v is None else (repr(v) if isinstance(v, float) else str(v)) for v in r]
                    while cells and cells[-1] == "":
                        cells.pop()
                    if cells and not cells[0].lstrip().startswith("#"):
                        rows.append(cells)
            finally:
                wb.close()
        else:
            return None
    except Exception:  # noqa: BLE001 - the engine has read the file already; no grid view then
        return None
    if len(rows) < 3:
        return None
    names = {c.strip().lower().split("_")[0].split(" ")[0].split("(")[0] for c in rows[0]}
    if {"x", "y", "z"} <= names:
        return None
    return rows
