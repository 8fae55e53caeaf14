"""Headless command line: ``seasheet run``, ``seasheet hydrostatics``, ``seasheet examples``, ``seasheet study``.

``seasheet run`` computes the formulas and/or the strip theory for a hull over speeds × headings ×
wavelengths and writes the Excel report, the JSON and the CSV exports (``docs/report.md``).
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
import warnings

from .cli_inputs import (  # noqa: F401  (re-exported: tests and the GUI reach some through engine.cli)
    AXES,
    DEFAULT_FROUDE,
    DEFAULT_HEADING,
    DEFAULT_WL_RANGE,
    MESH_OPTIONS,
    MESH_UNITS,
    _as_options,
    _check_interop,
    _check_outputs,
    _check_text,
    _conditions,
    _conditions_unnamed,
    _example,
    _keels,
    _load,
    _mesh_only,
    _must_exist,
    _offsets_only,
    _options,
    _roll_text,
    _say,
    _warn_reversed,
)

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT, EXIT_IO, EXIT_CANCELLED, EXIT_PARTIAL = 0, 1, 2, 3, 4, 5


EXIT_CODES_HELP = """\
exit codes:
  0  success: every requested output written, every condition solved
  1  internal error (a bug: please report the traceback)
  2  invalid input or usage (the message names the option or field, its value and what is allowed)
  3  a file (or stdout) could not be read or written (the message names it; no partial output is left behind)
  4  cancelled (Ctrl-C, SIGTERM or SIGHUP); outputs not yet written are not written
  5  outputs written, but some conditions could not be solved (left empty; listed on the Notes sheet)
"""

COMPILING = "compiling the solver (first run only, about 20 s)"

RUN_EPILOG = EXIT_CODES_HELP + """
conventions: SI units; axes x forward, y starboard, z down, origin at midship on the waterline;
forces, moments and motions about G, per unit wave amplitude; phases in degrees relative to the
incident wave at midship; headings 180 = head seas, 90 = waves from port.

examples:
  seasheet run --example modified-wigley --xlsx report.xlsx
  seasheet run --example modified-wigley --method formulas --froude 0 0.1 0.2 --headings 180 135 --csv -
  seasheet run --hull ../shared/data/s175_offsets.csv --x-positive aft --KG 9.55 --kyy 42 \\
               --wl-range 0.4 2.0 17 --xlsx s175.xlsx --json s175.json
  seasheet run --example s175 --method formulas --extrapolation hold --headings 0 --csv -
  seasheet run --hull hull.stl --draught 9.5 --forward-axis +x --up-axis +z --mesh-units mm --KG 9.55 \
               --method strip --froude 0 --headings 180 135 90 --wamit out/hull --orcaflex out/hull.yml

seed 000 is Matsui, Shinomoto & Sugimoto's simplified formulas (the formula side); seed 001 is
Kashiwagi's Improved New Strip Method (the strip side). Its kernels are compiled at install; where
they could not be (no C compiler), the first strip run compiles numba's instead (about 20 s, said on
stderr) and later runs load them from numba's cache.
"""


def _parser() -> argparse.ArgumentParser:
    from seasheet import engine

    ap = argparse.ArgumentParser(prog="seasheet", description="SeaSheet: ship motions in waves (headless commands).",
                                 epilog=EXIT_CODES_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"seasheet {engine.__version__}")
    sub = ap.add_subparsers(dest="command", metavar="{run,hydrostatics,examples,study}")
    h = sub.add_parser("hydrostatics", help="print the hydrostatics of a hull")
    src = h.add_mutually_exclusive_group(required=True)
    src.add_argument("--example", help="an example hull name (see 'seasheet examples')")
    src.add_argument("--hull", help="a project file (.json) or offsets table (.csv, .xlsx)")
    h.add_argument("--x-positive", choices=("forward", "aft"), default=None,
                   help="direction of positive x in an offsets table (default forward; the S-175 file needs "
                        "'aft'); offsets tables only")
    sub.add_parser("examples", help="list the example hulls")
    _run_parser(sub)
    from .study.cli import add_parser as _study_parser  # seasheet study SPEC.json (docs/study.md)

    _study_parser(sub)
    return ap


def _run_parser(sub) -> None:
    r = sub.add_parser(
        "run", help="compute formulas and/or strip theory and write the Excel report, JSON and CSV",
        description="Compute the simplified formulas (seed 000) and/or the strip theory (seed 001) for one\n"
                    "hull over speeds × headings × wavelengths, and write the Excel report (--xlsx), the JSON\n"
                    "(--json) and the CSV (--csv) exports. Without an output option a short formula-vs-strip\n"
                    "table is printed.",
        epilog=RUN_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = r.add_argument_group("hull (give exactly one)",
                             "--x-positive, --x-origin, --draft and --length describe an offsets table (--hull "
                             "FILE.csv/.xlsx); an example or a project keeps its own geometry, so with --example or "
                             "--project they are refused (exit 2) rather than ignored.")
    src = g.add_mutually_exclusive_group(required=True)
    src.add_argument("--example", metavar="NAME", help="an example hull (list them with 'seasheet examples')")
    src.add_argument("--project", metavar="FILE", help="a SeaSheet project (.json): hull, conditions and strip "
                     "options; options given here override the project's")
    src.add_argument("--hull", metavar="OFFSETS", help="an offsets table (.csv or .xlsx; z above base), a "
                     "project file (.json, hull only), a mesh (.stl, .obj: sliced into sections, docs/interop.md) "
                     "or a PDStrip geometry file (.out)")
    g.add_argument("--x-positive", choices=("forward", "aft"), default=None,
                   help="direction of positive x in the offsets table (default forward; the S-175 file needs aft)")
    g.add_argument("--x-origin", choices=("midship", "ap", "fp"), default=None,
                   help="origin of x in the offsets table (default midship)")
    g.add_argument("--draft", "--draught", type=float, metavar="M", help="draught to cut the offsets or the mesh "
                   "at, m (default: the file's T= header; a mesh: above its lowest point, level trim)")
    g.add_argument("--length", type=float, metavar="M", help="length between perpendiculars of the offsets, m "
                   "(when the file has no Lpp= header)")
    for name, text in (("KG", "height of G above the keel, m"), ("GM", "transverse metacentric height, m "
                       "(instead of KG)"), ("LCG", "G from midship, positive forward, m"),
                       ("kxx", "roll radius of gyration, m"), ("kyy", "pitch radius of gyration, m"),
                       ("kzz", "yaw radius of gyration, m")):
        g.add_argument(f"--{name}", type=float, metavar="M", help=text)
    g.add_argument("--rho", type=float, metavar="KG/M3", help="water density, kg/m³ (default: the hull's; "
                   "sea water 1025)")
    g.add_argument("--stations", type=int, metavar="N", help="a mesh (--hull FILE.stl/.obj): stations to slice it "
                   "at, evenly over its wetted length (default 51)")
    g.add_argument("--forward-axis", choices=AXES, default=None, help="a mesh: its axis pointing to the bow "
                   "(default +x)")
    g.add_argument("--up-axis", choices=AXES, default=None, help="a mesh: its axis pointing up (default +z)")
    g.add_argument("--mesh-units", choices=MESH_UNITS, default=None, help="a mesh: the unit of its coordinates "
                   "(default m)")

    c = r.add_argument_group("conditions")
    c.add_argument("--froude", type=float, nargs="+", metavar="FN",
                   help=f"Froude numbers Fn = U/√(gL), dimensionless (default: the project's, else {DEFAULT_FROUDE})")
    c.add_argument("--headings", type=float, nargs="+", metavar="DEG",
                   help="wave headings β in degrees: 180 head seas, 90 waves from port, 0 following seas "
                        f"(default: the project's, else {DEFAULT_HEADING:g})")
    wl = c.add_mutually_exclusive_group()
    wl.add_argument("--wavelengths", type=float, nargs="+", metavar="RATIO",
                    help="wavelength over ship length λ/L, dimensionless, as a list")
    wl.add_argument("--wl-range", type=float, nargs=3, metavar=("START", "STOP", "N"),
                    help="λ/L from START to STOP in N evenly spaced values (default: the project's, else "
                         f"{DEFAULT_WL_RANGE[0]:g} {DEFAULT_WL_RANGE[1]:g} {DEFAULT_WL_RANGE[2]})")

    m = r.add_argument_group("methods")
    m.add_argument("--method", choices=("strip", "formulas", "both", "3d", "all"), default="both",
                   help="strip theory (seed 001, seconds), simplified formulas (seed 000, instant) or both "
                        "side by side (default both); '3d' adds the 3D panel method (Capytaine, zero speed, "
                        "minutes; the optional extra: pip install 'seasheet[3d]') to the formulas, 'all' to both")
    m.add_argument("--mesh-3d", type=int, nargs=3, metavar=("N_LENGTH", "N_GIRTH", "N_LID"),
                   help="the 3D mesh: station intervals, panels per half section, lid panels across the half "
                        "breadth (default 40 12 4; docs/3d.md)")
    m.add_argument("--sections", type=int, metavar="N", help="number of section intervals along the length "
                   "(even; default: the hull's, 60 for the modified Wigley)")
    m.add_argument("--panels", type=int, metavar="N", help="panels per half section (default: the project's, else 30)")
    m.add_argument("--frequency-grid", type=int, metavar="N", help="solve the 2D sections at N encounter frequencies "
                   "and interpolate (0: at every one, the direct solution; default 0, or 48 with a seaway option, "
                   "where dense wavelength lists pay; a run with at most N frequencies is solved directly; "
                   "docs/strip.md, Frequency grid)")
    m.add_argument("--roll-damping", metavar="MODEL", help="viscous roll damping: 'ikeda' (the default here), "
                   "'simplified', 'none', or a fraction of critical (a number); docs/roll.md")
    m.add_argument("--roll-amplitude", type=float, metavar="DEG", help="roll amplitude the viscous damping is "
                   "linearised at, deg (default 10)")
    m.add_argument("--wave-amplitude", type=float, metavar="M", help="iterate the roll damping to regular waves "
                   "of this amplitude, m (default: at the fixed roll amplitude)")
    m.add_argument("--bilge-keels", metavar="L,B[,X]", help="a pair of bilge keels: one keel's length, its breadth "
                   "and its middle from midship (+ forward), m")
    m.add_argument("--extrapolation", choices=("seed", "hold"), default="seed",
                   help="the formula corrections outside their fitted ranges (2π/(KL) and λ/L from 0.5 to 1.5): "
                        "'seed' evaluates them as printed (default), 'hold' holds each at the nearer range end, "
                        "which keeps the long-wave limits; identical inside the ranges (the GUI's toolbar switch)")
    m.add_argument("--waterplane", choices=("power-law", "rectangle"), default="power-law",
                   help="the waterline of the formula Froude-Krylov force and moment: 'power-law' (seed 000's "
                        "(2.4), the one its A33 and A55 use; its moment carries the restoring's GM_L, so the pitch "
                        "RAO tends to k cos β in long waves; default) or 'rectangle' (seed 000's (4.9)); E3S and "
                        "E5S keep the rectangle (4.9) either way (docs/formulas.md section 4)")

    o = r.add_argument_group("outputs")
    o.add_argument("--xlsx", metavar="FILE", help="write the Excel report (summary, tables, charts)")
    o.add_argument("--json", metavar="FILE", help="write the JSON export (schema seasheet.results 1); '-' for stdout")
    o.add_argument("--csv", metavar="FILE", help="write the CSV export (long format, one row per value); "
                   "'-' for stdout")
    o.add_argument("--title", help="report title (default 'SeaSheet report: <hull name>')")
    o.add_argument("--wamit", metavar="PREFIX", help="write WAMIT-style PREFIX.1, .3, .4 and PREFIX.conventions.txt "
                   "(zero speed: --froude must include 0; strip theory; docs/interop.md)")
    o.add_argument("--orcaflex", metavar="FILE", help="write an OrcaFlex vessel-type displacement RAO table (YAML; "
                   "zero speed: --froude must include 0; strip theory; docs/interop.md)")
    p = o.add_mutually_exclusive_group()
    p.add_argument("--progress", dest="progress", action="store_true", default=None,
                   help="show progress on stderr even when it is not a terminal (one line per stage)")
    p.add_argument("--no-progress", dest="progress", action="store_false", help="never show progress")
    o.add_argument("-q", "--quiet", action="store_true", help="print only errors")
    from .seaway import cli as seaway_cli  # sea state and scatter options (engine/seaway/cli.py)

    seaway_cli.add_arguments(r)


# ------------------------------------------------------------------------------------------- run

class _ProgressLine:
    """A progress line on stderr: overwritten in place on a terminal, one line per stage otherwise."""

    def __init__(self, enabled: bool, tty: bool, stream=None):
        self.enabled, self.tty = enabled, tty
        self.stream = stream or sys.stderr
        self.t0 = time.perf_counter()
        self.last_stage = None
        self.width = 0

    def __call__(self, done: int, total: int, stage: str) -> None:
        if not self.enabled:
            return
        frac = done / total if total else 1.0
        dt = time.perf_counter() - self.t0
        if self.tty:
            bar = "▓" * int(round(20 * frac)) + "░" * (20 - int(round(20 * frac)))
            text = f"strip: {stage} {done}/{total} {bar} {dt:.1f} s"
            pad = max(0, self.width - len(text))
            self.stream.write("\r" + text + " " * pad)
            self.width = len(text)
            self.stream.flush()
        elif stage != self.last_stage:
            self.stream.write(f"strip: {stage} {done}/{total} ({100 * frac:.0f} %) {dt:.1f} s\n")
            self.stream.flush()
        self.last_stage = stage

    def note(self, text: str) -> None:
        """A stage without counts (e.g. the far field computed while the report is gathered)."""
        if not self.enabled:
            return
        dt = time.perf_counter() - self.t0
        if self.tty:
            msg = f"strip: {text} … {dt:.1f} s"
            self.stream.write("\r" + msg + " " * max(0, self.width - len(msg)))
            self.width = len(msg)
        else:
            self.stream.write(f"strip: {text} {dt:.1f} s\n")
        self.stream.flush()

    def finish(self) -> None:
        """Clear the progress line (a terminal) before the results are printed."""
        if self.enabled and self.tty and self.width:
            self.stream.write("\r" + " " * self.width + "\r")
            self.stream.flush()


def _run(args, argv) -> int:
    from seasheet import engine
    from seasheet.engine import report

    _check_text(args)
    _check_outputs(args)  # before any long computation
    from .seaway import cli as seaway_cli

    seaway_cli.check(args)
    hull, pcond, popts, source = _load(args)
    hull = _keels(args, hull)
    _warn_reversed(args, hull)
    cond = _conditions(args, pcond)
    _check_interop(args, cond)
    opts = _options(args, popts)
    notes = []
    formula = strip = None
    if args.method in ("3d", "all"):
        _check_3d(args)  # before any long computation
    if args.method in ("formulas", "both", "3d", "all"):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            formula = engine.solve_formulas(hull.particulars, cond, rho=hull.rho, extrapolation=args.extrapolation,
                                            waterplane=args.waterplane)
        for w in caught:
            text = str(w.message).strip().splitlines()[0]
            if not any(text in n for n in notes):
                notes.append(f"formula: {text}")
    show = args.progress if args.progress is not None else (sys.stderr.isatty() and not args.quiet)
    line = _ProgressLine(bool(show) and args.method != "formulas", sys.stderr.isatty())
    if args.method in ("strip", "both", "all"):
        from seasheet.engine.bem2d.influence import solver_cache_cold
        from seasheet.engine.pipeline import drive

        if solver_cache_cold():
            _say(args, COMPILING)

        try:
            strip, caught = drive(engine.iter_strip(hull, cond, opts), lambda p: line(p.done, p.total, p.stage),
                                  record_warnings=True)
        except BaseException:
            line.finish()
            raise
        for w in caught:
            text = str(w.message).strip().splitlines()[0]
            if not any(text in n for n in notes):
                notes.append(f"strip: {text}")
    options = []
    if strip is not None:
        options = [("strip discretisation", f"{hull.n_sections} section intervals "
                    f"({getattr(hull, 'section_spacing', 'uniform')}), {opts.n_panels} panels per half section "
                    f"({opts.panel_spacing}); irregular frequencies: {opts.irregular_frequencies}; "
                    f"roll damping: {_roll_text(opts, hull)}")]
    table3d = _run_3d(args, hull, cond, opts, formula, strip, line, notes) if args.method in ("3d", "all") else None
    if strip is not None:  # the far field (steady forces) is computed while the report is gathered
        line.note("steady forces (far field) and report")
    try:
        content = report.build_content(hull, cond, formula=formula, strip=strip, hull_source=source,
                                       title=args.title, command="seasheet " + shlex.join(argv), options=options,
                                       notes=notes)
    finally:
        line.finish()
    if table3d is not None:
        from seasheet.engine.report import panel3d

        panel3d.attach(content, table3d)
    content = seaway_cli.attach(args, content, hull, formula, strip)
    written = seaway_cli.write_outputs(args, content)
    if args.xlsx:
        written.append(report.write_excel(args.xlsx, content))
    for opt, write, text in (("json", report.write_json, report.json_text), ("csv", report.write_csv, report.csv_text)):
        path = getattr(args, opt)
        if path == "-":
            _write_stdout(text(content))
        elif path:
            written.append(write(path, content))
    if args.wamit:
        written += engine.write_wamit(strip, args.wamit, name=hull.name)
    if args.orcaflex:
        written.append(engine.write_orcaflex(strip, args.orcaflex, name=hull.name))
    if not (args.xlsx or args.json or args.csv or args.wamit or args.orcaflex or args.seaway_json or args.seaway_csv):
        _print_table(content)
        if table3d is not None:
            from seasheet.engine.report import panel3d

            print("\n" + panel3d.text_table(table3d))
        seaway_cli.print_summary(content)
    for path in written:
        _say(args, f"wrote {path}")
    if content.notes:
        _say(args, f"{len(content.notes)} note(s):" + "".join(f"\n  - {n}" for n in content.notes))
    if content.failures:
        _say(args, f"{len(content.failures)} condition(s) could not be solved:" +
             "".join(f"\n  - {cnd}: {why}" for cnd, why in content.failures))
        return EXIT_PARTIAL
    return EXIT_OK


def _check_3d(args) -> None:
    """The 3D column needs the optional extra: say so, with the install command, before any work."""
    from seasheet.engine import InputError, panel3d

    if not panel3d.available():
        raise InputError.single("method", args.method, "a method whose solver is installed: the 3D column needs "
                                "Capytaine, " + panel3d.INSTALL_HINT)


def _run_3d(args, hull, cond, opts, formula, strip, line, notes):
    """The 3D run at Fn = 0 (in its own process, cached) and its three-way table; None without Fn = 0."""
    import numpy as np

    from seasheet import engine
    from seasheet.engine.panel3d import MeshSpec
    from seasheet.engine.pipeline import drive
    from seasheet.engine.report import panel3d

    if not np.any(np.asarray(cond.froude, float) == 0.0):
        notes.append("3d: the 3D column is absent: it runs at zero speed only and the conditions have no Fn = 0")
        return None
    spec = MeshSpec(*args.mesh_3d) if args.mesh_3d else None
    cond0 = engine.Conditions(froude=0.0, headings_deg=cond.headings_deg, wavelength_ratios=cond.wavelength_ratios)
    try:
        result, _ = drive(engine.iter_3d(hull, cond0, panels=spec, options=opts),
                          lambda p: line(p.done, p.total, p.stage))
    except BaseException:
        line.finish()
        raise
    notes.extend(f"3d: {n}" for n in result.notes if f"3d: {n}" not in notes)
    return panel3d.three_way(result, strip=strip, formula=formula)


def _write_stdout(text: str) -> None:
    """Write an export to stdout completely, or raise OSError naming stdout (exit 3).

    The bytes go to the file descriptor in a loop of ``os.write`` calls, so a short write or a
    failure on a full disk or a closed pipe is seen here, not lost in a buffer flushed at exit.
    """
    import io
    import os

    try:
        sys.stdout.flush()
        fd = sys.stdout.fileno()
    except (AttributeError, io.UnsupportedOperation):  # stdout replaced by an object without a descriptor
        fd = None
    except OSError as exc:
        raise OSError(exc.errno, f"could not write to stdout: {exc.strerror or exc}") from None
    try:
        if fd is None:
            sys.stdout.write(text)
            sys.stdout.flush()
            return
        view = memoryview(text.encode("utf-8"))
        while view:
            view = view[os.write(fd, view):]
    except OSError as exc:
        raise OSError(exc.errno, f"could not write to stdout: {exc.strerror or exc}; the export is incomplete") from None


def _print_table(c) -> None:
    """Formula beside strip per (Fn, β), one row per λ/L (the designer's quick answer)."""
    cmps = c.comparisons
    if not cmps:
        print("no results to show")
        return
    cols = []
    for cmp in cmps:
        if cmp.formula is not None:
            cols.append((f"{cmp.symbol} f", cmp.formula))
        if cmp.strip is not None:
            cols.append((f"{cmp.symbol} s", cmp.strip))
    print(f"{c.title} (formula f, strip s; SI, about G; X5 and R_AW non-dimensional as in the report)")
    for i, fn in enumerate(c.froude):
        for j, beta in enumerate(c.headings_deg):
            print(f"\nFn {fn:g}, β {beta:g}°")
            print(f"{'λ/L':>6} " + " ".join(f"{name:>10}" for name, _ in cols))
            for k, wl in enumerate(c.wavelength_ratios):
                print(f"{wl:6.3f} " + " ".join(f"{v[i, j, k]:10.4g}" for _, v in cols))


# ------------------------------------------------------------------------------------------- main

class Terminated(KeyboardInterrupt):
    """SIGTERM or SIGHUP: unwinds like Ctrl-C, so a file being written is cleaned up (exit 4)."""


def _raise_terminated(signum, _frame):
    import signal

    raise Terminated(signal.Signals(signum).name)


def _catch_termination():
    """Handle SIGTERM and SIGHUP as Ctrl-C is handled; return the previous handlers to restore.

    A SIGHUP that is ignored (``nohup seasheet …``) stays ignored. Only the main thread can set handlers.
    """
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return {}
    old = {}
    for name in ("SIGTERM", "SIGHUP"):
        sig = getattr(signal, name, None)
        if sig is None or signal.getsignal(sig) is signal.SIG_IGN:
            continue
        old[sig] = signal.signal(sig, _raise_terminated)
    return old


def main(argv=None) -> int:
    """The ``seasheet`` command: parse ``argv`` (default sys.argv[1:]), run, return the exit code."""
    import signal

    argv = list(sys.argv[1:] if argv is None else argv)
    args = _parser().parse_args(argv)
    old = _catch_termination()
    try:
        return _main(args, argv)
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)


def _main(args, argv) -> int:
    from seasheet import engine

    try:
        if args.command == "examples":
            for name in engine.example_hulls():
                print(name)
            return EXIT_OK
        if args.command == "hydrostatics":
            _offsets_only(args, ("x_positive",))
            hull = _example(args.example) if args.example is not None else engine.load_hull(
                args.hull, x_positive=args.x_positive or "forward")
            _warn_reversed(args, hull)
            hs = hull.hydrostatics().as_dict()
            units = {k: u for k, (u, _doc) in engine.field_info(engine.Hydrostatics).items()}
            width = max(len(k) for k in hs)
            print(f"hydrostatics of {args.example or args.hull} (SI; x forward from midship, z down):")
            for k, v in hs.items():
                unit = units.get(k, "")
                unit = "" if unit in ("", "-") else f" {unit}"
                print(f"  {k:<{width}}  {v:.6g}{unit}" if isinstance(v, float) else f"  {k:<{width}}  {v}{unit}")
            return EXIT_OK
        if args.command == "run":
            return _run(args, argv)
        if args.command == "study":
            from .study.cli import run_command

            return run_command(args)
        _parser().print_help()
        return EXIT_OK
    except engine.InputError as exc:
        print(f"seasheet: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except OSError as exc:
        print(f"seasheet: {exc}", file=sys.stderr)
        return EXIT_IO
    except (KeyboardInterrupt, engine.Cancelled) as exc:
        why = f" ({exc.args[0]})" if isinstance(exc, Terminated) and exc.args else ""
        print(f"\nseasheet: cancelled{why}; no output was left half-written", file=sys.stderr)
        return EXIT_CANCELLED


if __name__ == "__main__":
    raise SystemExit(main())
