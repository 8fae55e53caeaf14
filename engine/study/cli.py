"""``seasheet study SPEC.json [--scheduler ADDRESS] [--out DIR]``: a design-space study from the command line.

The subcommand registered by engine/cli.py (``add_parser``, ``run_command``). It runs the study on a
local process pool (one worker per core, or ``--workers N``), in this process (``--in-process``) or on
the Dask scheduler at ``--scheduler``; saves every variant under ``--out`` as it finishes (a second run
with the same folder resumes); and writes ``study.nc`` (NetCDF), ``study.csv`` (the tidy table) and
``study.xlsx`` (the variant table and trend charts) there.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

EPILOG = """\
outputs (in --out, default SPEC's file name + '-study' in the current folder):
  study.json, variants/   the spec and one file per finished variant: run again to resume
  study.nc                the labelled dataset over 'variant' (NetCDF-3; engine.read_netcdf reads it)
  study.csv               the tidy table: one row per value
  study.xlsx              the variant table and trend charts (formula against strip)

exit codes: 0 every variant solved; 2 invalid spec or option (the field is named); 3 a file could not be
written; 4 cancelled (what was saved stays for a resume); 5 outputs written, some variants failed.

examples:
  seasheet study study.json
  seasheet study study.json --out runs/cb --workers 2
  seasheet study study.json --scheduler tcp://10.0.0.5:8786     # needs pip install 'seasheet[cluster]'
(docs/study.md describes the spec)
"""


def add_parser(sub) -> None:
    """Register ``study`` on the ``seasheet`` command's subparsers."""
    import argparse

    s = sub.add_parser("study", help="run a design-space study (variants × conditions, formula and strip)",
                       description="Run the design-space study of SPEC.json (docs/study.md) and write its "
                                   "results (NetCDF, CSV, Excel) to --out.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("spec", metavar="SPEC.json", help="the study specification (JSON)")
    s.add_argument("--out", metavar="DIR", help="folder of the partial and final results (default: ./SPEC-study)")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler's address (tcp://host:8786): run "
                       "the variants on that cluster")
    where.add_argument("--workers", type=int, metavar="N", help="local worker processes (default: one per core)")
    where.add_argument("--in-process", action="store_true", help="run every variant in this process (no pool)")
    s.add_argument("--no-xlsx", action="store_true", help="do not write study.xlsx")
    s.add_argument("-q", "--quiet", action="store_true", help="print only errors")


class _Lines:
    """One progress line per finished variant on stderr (none with --quiet)."""

    def __init__(self, quiet: bool):
        self.quiet, self.t0 = quiet, time.perf_counter()

    def __call__(self, done, total, stage):
        if not self.quiet and stage != "running":
            print(f"study: {done}/{total} {stage} ({time.perf_counter() - self.t0:.1f} s)", file=sys.stderr, flush=True)


def run_command(args) -> int:
    """Run ``seasheet study``; returns the exit code (engine/cli.py maps the errors)."""
    from . import excel
    from .executors import executor_for
    from .run import run_study
    from .spec import load_study

    spec = load_study(args.spec)
    out = Path(args.out) if args.out else Path.cwd() / (Path(args.spec).stem + "-study")
    if args.scheduler:
        kind, kw = "dask", {"scheduler": args.scheduler}
    elif args.in_process:
        kind, kw = "inprocess", {}
    else:
        kind, kw = "pool", {"workers": args.workers}
    where = {"dask": f"the Dask scheduler at {args.scheduler}", "inprocess": "this process",
             "pool": f"{args.workers or 'one per core'} local worker(s)"}[kind]
    if not args.quiet:
        print(f"study {spec.name!r}: {spec.n_variants} variant(s) on {where}; results in {out}", file=sys.stderr)
    with executor_for(kind, **kw) as ex:
        result = run_study(spec, ex, out=out, progress=_Lines(args.quiet))
    result.to_netcdf(out / "study.nc")
    result.to_csv(out / "study.csv")
    written = ["study.nc", "study.csv"]
    if not args.no_xlsx:
        excel.write_study_excel(result, out / "study.xlsx")
        written.append("study.xlsx")
    if not args.quiet:
        print(f"study: {result.summary()}; wrote {', '.join(written)} in {out}", file=sys.stderr)
        for index, reason in result.failures[:20]:
            print(f"  variant {index} failed: {reason}", file=sys.stderr)
    return 5 if result.failures else 0
