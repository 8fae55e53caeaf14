"""The input limits: one set, used by the CLI, project files, offsets tables and the GUI's file loader.

Each limit is far above any real hull or sweep (the S-175 table has 24 stations of at most 22
points, 1,260 cells, 10 kB) and low enough that a hostile or mistaken file is refused in well under
a second and a few MB of memory instead of exhausting the machine. Past a limit the reader raises
:class:`engine.InputError` naming the file and the limit. The table is in docs/hulls.md ("Limits").
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

from .errors import InputError

MAX_VALUES_PER_AXIS = 2000
"""Froude numbers, headings or wavelengths in one sweep (each)."""
MAX_CONDITIONS = 200_000
"""Speeds × headings × wavelengths in one sweep."""
MAX_PROJECT_BYTES = 32 * 2**20
"""Size of a project file (.json), bytes (32 MiB)."""
MAX_JSON_DEPTH = 64
"""Nesting of arrays and objects in a project file (a project needs 5)."""
MAX_NUMBER_CHARS = 100
"""Characters in one number of a project file (a double needs at most 24)."""
MAX_TABLE_BYTES = 32 * 2**20
"""Size of a CSV offsets table, bytes (32 MiB)."""
MAX_XLSX_UNPACKED_BYTES = 64 * 2**20
"""Decompressed size of all parts of an XLSX offsets workbook, bytes (64 MiB)."""
MAX_TABLE_CELLS = 1_000_000
"""Non-empty cells read from an offsets table."""
MAX_POINTS_PER_SECTION = 5000
"""Points of one section in an offsets table or project."""
MAX_STATIONS = 2000
"""Stations in an offsets table or project."""


def mib(n_bytes: int) -> str:
    return f"{n_bytes / 2**20:.4g} MB"


def check_file_size(path, limit: int, what: str, field: str = "file") -> int:
    """The size of ``path`` in bytes; InputError when it is larger than ``limit``."""
    size = os.stat(path).st_size
    if size > limit:
        raise InputError.single(field, str(path), f"{what} of at most {mib(limit)} (this file is {mib(size)}; "
                                                  "engine/limits.py)")
    return size


_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.S)
_LONG_NUMBER = re.compile(rf"[-+0-9.eE]{{{MAX_NUMBER_CHARS + 1},}}")


def _where(text: str, pos: int) -> str:
    line = text.count("\n", 0, pos) + 1
    return f"line {line}, column {pos - (text.rfind(chr(10), 0, pos) + 1) + 1}"


def check_json_text(text: str, field: str = "file", source: str = "") -> None:
    """Refuse JSON nested deeper than MAX_JSON_DEPTH or with a number longer than MAX_NUMBER_CHARS.

    Runs before ``json.loads`` (whose recursion and big-integer conversion would otherwise raise
    RecursionError or ValueError): strings are blanked out, then brackets are counted.
    """
    bare = _STRING.sub(lambda m: '""' + " " * (len(m.group()) - 2), text)
    m = _LONG_NUMBER.search(bare)
    if m:
        raise InputError.single(field, source, f"numbers of at most {MAX_NUMBER_CHARS} characters (digits, sign, "
                                               f"point, exponent); one at {_where(text, m.start())} has "
                                               f"{len(m.group())}")
    import numpy as np

    b = np.frombuffer(bare.encode("utf-8", "replace"), np.uint8)  # strings are blank: ASCII positions
    step = (b == ord("[")).astype(np.int32) + (b == ord("{")) - (b == ord("]")) - (b == ord("}"))
    depth = np.cumsum(step)  # (n_bytes,)
    if depth.size and depth.max() > MAX_JSON_DEPTH:
        k = int(np.argmax(depth > MAX_JSON_DEPTH))
        raise InputError.single(field, source, f"arrays and objects nested at most {MAX_JSON_DEPTH} deep "
                                               f"(deeper at {_where(text, k)})")


def read_json(path, field: str = "file", what: str = "a project file"):
    """Parse a JSON file within the limits above; every defect is an InputError naming ``path``."""
    path = Path(path)
    try:
        check_file_size(path, MAX_PROJECT_BYTES, what, field)
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError.single(field, str(path), f"a readable {what.removeprefix('a ')} "
                                                  f"({exc.strerror or exc})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError.single(field, str(path), f"UTF-8 JSON text ({what}; this is not text)") from None
    check_json_text(text, field, str(path))
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError.single(field, str(path), f"complete JSON ({what}; corrupt or truncated at line "
                                                  f"{exc.lineno}, column {exc.colno}: {exc.msg})") from None
    except (RecursionError, ValueError) as exc:  # a limit above missed a shape; still a named error
        raise InputError.single(field, str(path), f"JSON within the limits of engine/limits.py ({exc})") from None


def check_axis_counts(counts: dict, p) -> None:
    """Add a problem to ``p`` for each sweep axis (name -> count) over the limits."""
    total = 1
    for name, n in counts.items():
        total *= max(1, n)
        if n > MAX_VALUES_PER_AXIS:
            p.add(name, f"{n} values", f"at most {MAX_VALUES_PER_AXIS} values (engine/limits.py)")
    if total > MAX_CONDITIONS and all(n <= MAX_VALUES_PER_AXIS for n in counts.values()):
        p.add(" × ".join(counts), " × ".join(str(n) for n in counts.values()),
              f"at most {MAX_CONDITIONS:,} conditions in one sweep (engine/limits.py)")
