"""``seasheet run`` options for a sea state and a scatter diagram (registered by engine/cli.py).

    --sea-state HS PERIOD     significant wave height (m) and period (s) of the sea state
    --spectrum KIND           jonswap (default), ittc, pm
    --period-kind {Tp,Tz,T1}  what PERIOD is (default Tp)
    --gamma G                 JONSWAP peak enhancement (default 3.3)
    --spreading SPEC          long (default), cos2, cos-n:N or cos-2s:S
    --scatter FILE|example    a scatter diagram (.csv, .xlsx) for operability; 'example' is the IACS
                              Rec. 34 table shipped in resources/ (transcribed, not yet verified)
    --roll-linearisation run|stochastic     the roll damping's linearisation in the sea state
    --seaway-json FILE, --seaway-csv FILE   the seaway exports ('-' for stdout)

The criteria are the project's (``seaway.criteria``) or NORDFORSK 1987's merchant defaults. With an
--xlsx report the seaway sheets are added to it. A scatter without --sea-state uses Hs 3 m, Tp 10 s
(JONSWAP) for the statistics sheets.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..errors import InputError, Problems


def add_arguments(run_parser) -> None:
    """Append the seaway group to the ``run`` sub-parser."""
    g = run_parser.add_argument_group("seaway (irregular seas, docs/seaway.md)")
    g.add_argument("--sea-state", type=float, nargs=2, metavar=("HS_M", "PERIOD_S"),
                   help="a sea state: significant wave height (m) and period (s); adds the seaway sheets")
    g.add_argument("--spectrum", choices=("jonswap", "ittc", "pm"), default="jonswap",
                   help="spectrum of the sea state (default jonswap; ittc = Bretschneider two-parameter)")
    g.add_argument("--period-kind", choices=("Tp", "Tz", "T1"), default="Tp", help="what PERIOD_S is (default Tp)")
    g.add_argument("--gamma", type=float, default=3.3, help="JONSWAP peak enhancement γ (default 3.3)")
    g.add_argument("--spreading", default="long", metavar="SPEC",
                   help="long (default), cos2, cos-n:N or cos-2s:S (summed over the run's headings)")
    g.add_argument("--scatter", metavar="FILE", help="scatter diagram (.csv/.xlsx, layout in docs/seaway.md) for "
                   "operability; 'example' = the IACS Rec. 34 table (transcribed, not yet verified)")
    g.add_argument("--roll-linearisation", choices=("run", "stochastic"), default="run",
                   help="roll damping in the sea state: the run's linearisation (default) or stochastic on the RMS "
                        "roll velocity in --sea-state (needs --roll-damping ikeda/simplified; docs/seaway.md)")
    g.add_argument("--seaway-json", metavar="FILE", help="write the seaway statistics as JSON; '-' for stdout")
    g.add_argument("--seaway-csv", metavar="FILE", help="write the seaway statistics as CSV; '-' for stdout")


def requested(args) -> bool:
    """True when any seaway option asks for output."""
    return bool(getattr(args, "sea_state", None) or getattr(args, "scatter", None)
                or getattr(args, "seaway_json", None) or getattr(args, "seaway_csv", None))


def spreading_of(text):
    """--spreading SPEC -> Spreading."""
    from .spreading import Spreading

    t = str(text).strip().lower()
    if t in ("long", "long-crested", "none"):
        return Spreading()
    if t == "cos2":
        return Spreading.cosn(2)
    for prefix, kind in (("cos-n:", "cos-n"), ("cos-2s:", "cos-2s")):
        if t.startswith(prefix):
            try:
                return Spreading(kind, float(t[len(prefix):]))
            except ValueError:
                break
    raise InputError.single("--spreading", text, "long, cos2, cos-n:N or cos-2s:S (N, S numbers > 0)")


def sea_state_of(args):
    """The Spectrum of --sea-state (Hs 3 m, Tp 10 s JONSWAP when only --scatter is given)."""
    from .spectrum import Spectrum

    hs, t = args.sea_state if args.sea_state else (3.0, 10.0)
    kw = {args.period_kind: t}
    try:
        if args.spectrum == "jonswap":
            return Spectrum.jonswap(hs, gamma=args.gamma, **kw)
        if args.spectrum == "pm":
            return Spectrum.pierson_moskowitz(hs).with_period(t, args.period_kind) if args.sea_state else \
                Spectrum.pierson_moskowitz(hs)
        return Spectrum.ittc(hs, **kw)
    except InputError as exc:  # name the options
        names = {"Hs": "--sea-state HS_M", "Tp": "--sea-state PERIOD_S", "Tz": "--sea-state PERIOD_S",
                 "T1": "--sea-state PERIOD_S", "gamma": "--gamma"}
        raise InputError([(names.get(p.field, p.field), p.value, p.allowed) for p in exc.problems]) from None


def check(args) -> None:
    """Validate the seaway options before any long computation (names the option)."""
    if not requested(args):
        return
    p = Problems()
    for fn in (sea_state_of, lambda a: spreading_of(a.spreading)):
        try:
            fn(args)
        except InputError as exc:
            p.items.extend(exc.problems)
    outs = [o for o in ("seaway_json", "seaway_csv") if getattr(args, o) == "-"]
    if len(outs) + sum(getattr(args, o, None) == "-" for o in ("json", "csv")) > 1:
        p.add("--seaway-json/--seaway-csv", "-", "at most one export to stdout ('-')")
    if args.scatter and args.scatter != "example":
        from pathlib import Path

        if not Path(args.scatter).is_file():
            p.add("--scatter", args.scatter, "an existing .csv or .xlsx file, or 'example'")
    p.raise_if_any()


def attach(args, content, hull, formula, strip, project_seaway=None):
    """The report content with its ``seaway`` part when the options ask for it (else unchanged)."""
    if not requested(args):
        return content
    from .criteria import nordforsk_merchant
    from .project_io import from_project_dict
    from .report import build_report
    from .scatter import ScatterDiagram

    if project_seaway is None and getattr(args, "project", None):
        from ..hull.project import load_project

        project_seaway = load_project(args.project).seaway
    saved = from_project_dict(project_seaway) if project_seaway else {}
    p = hull.particulars
    criteria = saved.get("criteria") or nordforsk_merchant(p.L, p.B, p.d)
    scatter = None
    if args.scatter:
        scatter = ScatterDiagram.example() if args.scatter == "example" else ScatterDiagram.read(args.scatter)
    rep = build_report(sea_state_of(args), strip=strip, formula=formula, criteria=criteria, scatter=scatter,
                       spreading=spreading_of(args.spreading),
                       roll_linearisation=getattr(args, "roll_linearisation", "run"))
    return dataclasses.replace(content, seaway=rep)


def write_outputs(args, content) -> list:
    """Write --seaway-json / --seaway-csv; return the paths written (stdout: none)."""
    rep = getattr(content, "seaway", None)
    if rep is None:
        return []
    from . import report

    written = []
    for opt, write, text in (("seaway_json", report.write_json, report.json_text),
                             ("seaway_csv", report.write_csv, report.csv_text)):
        path = getattr(args, opt, None)
        if path == "-":
            from ..cli import _write_stdout

            _write_stdout(text(rep))
        elif path:
            written.append(write(path, rep))
    return written


def print_summary(content) -> None:
    """A short table on stdout: significant heave, mean added resistance and operability per side."""
    rep = getattr(content, "seaway", None)
    if rep is None:
        return
    print(f"\nseaway: {rep.spectrum.describe()}; {rep.spreading.describe()}")
    rl = getattr(rep.strip, "roll_linearisation", None) if rep.strip is not None else None
    if rl is not None:
        print(f"strip {rl.describe()}")
        print("strip: Fn, β (deg), significant roll 4√m0 (deg), linearised at")
        sr = np.degrees(rep.strip.significant("roll"))
        for i, fn in enumerate(rep.strip.froude):
            for j, b in enumerate(rep.strip.headings_deg):
                print(f"  {fn:5.3g} {b:6.1f} {sr[i, j]:9.4g}  {rl.label(i, j)}")
    for side, r, op in rep.sides:
        print(f"\n{side}: Fn, β (deg), significant heave 4√m0 (m), mean added resistance (kN)"
              + (", operability (%)" if op is not None else ""))
        for i, fn in enumerate(r.froude):
            for j, b in enumerate(r.headings_deg):
                extra = f" {op.percent[i, j]:8.2f}" if op is not None else ""
                print(f"  {fn:5.3g} {b:6.1f} {r.significant('heave')[i, j]:9.4g} "
                      f"{r.mean_added_resistance[i, j] / 1e3:10.4g}{extra}")
