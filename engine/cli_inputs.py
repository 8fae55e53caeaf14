"""``seasheet run``'s arguments turned into inputs: the hull, the conditions, the options and the output
paths, each checked with an error naming the option (engine/cli.py runs them; docs/report.md lists them)."""

from __future__ import annotations

import math
import sys

DEFAULT_FROUDE = 0.15
DEFAULT_HEADING = 180.0
DEFAULT_WL_RANGE = (0.3, 3.0, 28)
AXES = ("+x", "-x", "+y", "-y", "+z", "-z")  # a mesh's axes (engine/hull/mesh_import.py)
MESH_UNITS = ("m", "mm", "cm", "km", "in", "ft")
MESH_OPTIONS = {"stations": "stations", "forward_axis": "forward_axis", "up_axis": "up_axis", "mesh_units": "mesh_units"}


def _say(args, text: str) -> None:
    if not args.quiet:
        print(text, file=sys.stderr)


def _load(args):
    """(hull, project conditions or None, project options or None, source text)."""
    from seasheet import engine
    from seasheet.engine.hull import load_project

    mass = {k: getattr(args, k) for k in ("KG", "GM", "LCG", "kxx", "kyy", "kzz", "rho") if getattr(args, k) is not None}
    _offsets_only(args, ("x_positive", "x_origin", "draft", "length"))
    _mesh_only(args)
    if args.example is not None:
        hull = _example(args.example)
        if mass:
            hull = hull.with_mass(**mass)
        cond = opts = None
        source = f"example '{args.example}'"
    elif args.project:
        _must_exist(args.project, "--project")
        proj = load_project(args.project)
        hull, cond, opts = proj.hull, proj.conditions, proj.options
        opts = _project_options(args.project, opts)
        if mass:
            hull = hull.with_mass(**mass)
        source = f"project {args.project}"
    else:
        _must_exist(args.hull, "--hull")
        x_positive, x_origin = args.x_positive or "forward", args.x_origin or "midship"
        mesh = {k: getattr(args, k) for k in MESH_OPTIONS if getattr(args, k, None) is not None}
        with _as_options(args, {"L": ("--length", "length"), "draft": ("--draft", "draft"),
                                "draught": ("--draft", "draft"), "x_positive": ("--x-positive", "x_positive"),
                                "x_origin": ("--x-origin", "x_origin"), **{k: (f"--{k.replace('_', '-')}", k)
                                                                           for k in MESH_OPTIONS}}):
            hull = engine.load_hull(args.hull, draft=args.draft, L=args.length, x_positive=x_positive,
                                    x_origin=x_origin, **mass, **mesh)
        cond = opts = None
        source = f"offsets {args.hull}" + (f" (x positive {x_positive})" if x_positive != "forward" else "")
    if args.sections is not None:
        with _as_options(args, {"n_sections": ("--sections", "sections")}):
            hull = hull.with_sections(args.sections, getattr(hull, "section_spacing", "uniform"))
    return hull, cond, opts, source


def _warn_reversed(args, hull) -> None:
    """A hull that looks bow-to-stern reversed: one warning line on stderr before anything is computed."""
    from seasheet.engine.hull.offsets import reversed_note

    note = reversed_note(hull)
    if note and not getattr(args, "quiet", False):
        print(f"seasheet: WARNING: {note}", file=sys.stderr)


def _example(name):
    from seasheet import engine

    try:
        return engine.example_hull(name)
    except engine.InputError:
        raise engine.InputError.single("--example", name, f"one of {', '.join(engine.example_hulls())} "
                                       "(list them with 'seasheet examples')") from None


def _offsets_only(args, dests) -> None:
    """Refuse the offsets-table options with a hull that is not an offsets table (they would be ignored)."""
    from seasheet.engine.errors import Problems

    hull = getattr(args, "hull", None)
    if getattr(args, "example", None) is not None:
        source = "--example"
    elif getattr(args, "project", None) is not None:
        source = "--project"
    elif hull is not None and str(hull).lower().endswith(".json"):
        source = "a project file (--hull .json)"
    else:
        return
    prob = Problems()
    for dest in dests:
        value = getattr(args, dest, None)
        if value is not None:
            prob.add("--" + dest.replace("_", "-"), value,
                     f"only with an offsets table (--hull FILE.csv or .xlsx); {source} keeps its own geometry")
    prob.raise_if_any()


def _mesh_only(args) -> None:
    """Refuse the mesh options unless --hull names a mesh (.stl, .obj): elsewhere they would be ignored."""
    from seasheet.engine.errors import Problems

    hull = getattr(args, "hull", None)
    if hull is not None and str(hull).lower().endswith((".stl", ".obj")):
        return
    prob = Problems()
    for dest in MESH_OPTIONS:
        value = getattr(args, dest, None)
        if value is not None:
            prob.add("--" + dest.replace("_", "-"), value, "only with a mesh (--hull FILE.stl or .obj)")
    prob.raise_if_any()


def _check_interop(args, cond) -> None:
    """--wamit and --orcaflex need the strip theory at zero speed: refused before anything is computed."""
    from seasheet import engine
    from seasheet.engine.report import check_target

    prob = engine.errors.Problems()
    for opt in ("wamit", "orcaflex"):
        if getattr(args, opt, None) is None:
            continue
        if args.method == "formulas":
            prob.add(f"--{opt}", getattr(args, opt), "with --method strip or both (the export is of strip results)")
        if 0.0 not in [float(f) for f in cond.froude]:
            prob.add(f"--{opt}", getattr(args, opt), f"with Froude number 0 among --froude (it is a zero-speed "
                     f"export; the run has {list(cond.froude)})")
    if args.wamit is not None:
        for suffix in ("1", "3", "4", "conventions.txt"):
            try:
                check_target(f"{args.wamit}.{suffix}", "--wamit")
            except engine.InputError as exc:
                prob.items.extend(exc.problems)
                break
    if args.orcaflex is not None:
        try:
            check_target(args.orcaflex, "--orcaflex")
        except engine.InputError as exc:
            prob.items.extend(exc.problems)
    prob.raise_if_any()


def _must_exist(path, option):
    from pathlib import Path

    from seasheet import engine

    if not Path(path).is_file():
        raise engine.InputError.single(option, path, "an existing file" + (" (it is a folder)" if Path(path).is_dir() else ""))


def _as_options(args, pairs):
    """Re-raise an engine InputError with its fields named by the options given (``field -> option``)."""
    import contextlib

    from seasheet import engine
    from seasheet.engine.errors import Problem

    @contextlib.contextmanager
    def renamed():
        try:
            yield
        except engine.InputError as exc:
            given = {f: opt for f, (opt, dest) in pairs.items() if getattr(args, dest, None) is not None}
            raise engine.InputError([Problem(given.get(p.field, p.field), p.value, p.allowed)
                                     for p in exc.problems]) from None
    return renamed()


def _conditions(args, project_cond):
    with _as_options(args, {"froude": ("--froude", "froude"), "headings_deg": ("--headings", "headings"),
                            "wavelength_ratios": ("--wavelengths" if args.wavelengths is not None else "--wl-range",
                                                  "wavelengths" if args.wavelengths is not None else "wl_range")}):
        return _conditions_unnamed(args, project_cond)


def _conditions_unnamed(args, project_cond):
    import numpy as np

    from seasheet import engine

    prob = engine.errors.Problems()
    froude = args.froude if args.froude is not None else (project_cond.froude if project_cond else (DEFAULT_FROUDE,))
    headings = args.headings if args.headings is not None else (
        project_cond.headings_deg if project_cond else (DEFAULT_HEADING,))
    if args.wavelengths is not None:
        wl = args.wavelengths
    elif args.wl_range is not None:
        start, stop, n = args.wl_range
        if not (math.isfinite(n) and n == int(n) and 1 <= n <= 2000):
            prob.add("--wl-range N", n, "a whole number of wavelengths from 1 to 2000")
        if not (math.isfinite(start) and math.isfinite(stop) and 0 < start <= stop):
            prob.add("--wl-range START STOP", (start, stop), "λ/L values with 0 < START ≤ STOP")
        prob.raise_if_any()
        wl = np.linspace(start, stop, int(n))
    elif project_cond is not None:
        wl = project_cond.wavelength_ratios
    else:
        wl = np.linspace(*DEFAULT_WL_RANGE[:2], DEFAULT_WL_RANGE[2])
    return engine.Conditions(froude=froude, headings_deg=headings, wavelength_ratios=np.round(wl, 12))


SEAWAY_FREQUENCY_GRID = 48
"""``seasheet run``'s frequency grid when a seaway option is given and neither --frequency-grid nor a project sets
one: the study's default (engine/study/spec.py STUDY_FREQUENCY_GRID, within 4.4e-4 of each quantity's peak)."""


def _options(args, project_opts):
    import dataclasses

    from seasheet import engine
    from seasheet.engine.roll.options import USER_DEFAULT
    from seasheet.engine.seaway.cli import requested as seaway_requested

    opts = project_opts or engine.StripOptions()
    changes = {}
    if args.panels is not None:
        changes["n_panels"] = args.panels
    rd = args.roll_damping
    try:
        ratio = None if rd is None else float(rd)
    except ValueError:
        ratio = None
    if ratio is not None:  # a number: the linear fraction of critical, as before (and no viscous model)
        changes["roll_damping_ratio"] = ratio
        changes["roll_damping"] = ratio if ratio > 0 else "none"
    elif rd is not None:
        changes["roll_damping"] = rd
    elif project_opts is None and opts.roll_damping == "none" and opts.roll_damping_ratio == 0:
        # user-facing default (docs/roll.md); a project's own choice is kept (an old one: _project_options)
        changes["roll_damping"] = USER_DEFAULT
    if args.roll_amplitude is not None:
        changes["roll_amplitude_deg"] = args.roll_amplitude
    if args.wave_amplitude is not None:
        changes["wave_amplitude_m"] = args.wave_amplitude
    grid = getattr(args, "frequency_grid", None)
    if grid is not None:
        changes["frequency_grid"] = grid
    elif seaway_requested(args) and opts.frequency_grid == 0 and project_opts is None:
        changes["frequency_grid"] = SEAWAY_FREQUENCY_GRID  # a seaway's dense wavelength lists (issue 14)
    with _as_options(args, {"n_panels": ("--panels", "panels"), "frequency_grid": ("--frequency-grid", "frequency_grid"),
                            "roll_damping_ratio": ("--roll-damping", "roll_damping"),
                            "roll_damping": ("--roll-damping", "roll_damping"),
                            "roll_amplitude_deg": ("--roll-amplitude", "roll_amplitude"),
                            "wave_amplitude_m": ("--wave-amplitude", "wave_amplitude")}):
        return dataclasses.replace(opts, **changes) if changes else opts


def _project_options(path, opts):
    """A project's strip options as the GUI opens them (engine.inputs.project_options): a file saved
    before roll damping was an option runs with the default, and stderr says so once."""
    from pathlib import Path

    from seasheet.engine.inputs import project_options
    from seasheet.engine.limits import read_json

    opts, note = project_options(read_json(Path(path), "file", "a SeaSheet project file"), opts)
    if note:
        print(f"note: {path}: {note}", file=sys.stderr)
    return opts


def _keels(args, hull):
    """The hull with the --bilge-keels pair, if given."""
    from seasheet import engine

    if args.bilge_keels is None:
        return hull
    try:
        vals = [float(v) for v in args.bilge_keels.split(",")]
        if len(vals) not in (2, 3):
            raise ValueError
    except ValueError:
        raise engine.InputError.single("--bilge-keels", args.bilge_keels,
                                       "length,breadth[,x_center] in m (numbers separated by commas)") from None
    return hull.with_bilge_keels(engine.BilgeKeels(*vals))


def _roll_text(opts, hull) -> str:
    """The roll damping of a run in words (the report's options line)."""
    keels = getattr(hull, "bilge_keels", None)
    k = ("no bilge keels" if keels is None else
         f"bilge keels {keels.length:g} m × {keels.breadth:g} m at x = {keels.x_center:g} m")
    if opts.roll_damping in ("ikeda", "simplified"):
        at = (f"iterated in regular waves of {opts.wave_amplitude_m:g} m" if opts.wave_amplitude_m > 0
              else f"linearised at {opts.roll_amplitude_deg:g}°")
        extra = f" + {opts.roll_damping_ratio:g} of critical" if opts.roll_damping_ratio > 0 else ""
        return f"{opts.roll_damping} ({k}), {at}{extra}"
    return f"{opts.roll_damping_ratio:g} of critical (no viscous model)"


def _check_outputs(args):
    from seasheet import engine
    from seasheet.engine.report import check_target

    prob = engine.errors.Problems()
    seen = {}
    stdout = [opt for opt in ("json", "csv") if getattr(args, opt) == "-"]
    if len(stdout) > 1:
        prob.add("--json/--csv", "-", "at most one export to stdout ('-')")
    for opt in ("xlsx", "json", "csv"):
        path = getattr(args, opt)
        if path is None or path == "-":
            continue
        try:
            target = check_target(path, f"--{opt}")
        except engine.InputError as exc:
            prob.items.extend(exc.problems)
            continue
        if target in seen:
            prob.add(f"--{opt}", path, f"a file different from --{seen[target]}")
        seen[target] = opt
    prob.raise_if_any()


def _check_text(args) -> None:
    """The report title: text without control characters (a workbook cannot hold them)."""
    import re

    from seasheet import engine

    if args.title is not None and re.search(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]", args.title):
        raise engine.InputError.single("--title", args.title, "text without control characters (tab and newline "
                                       "are allowed)")
