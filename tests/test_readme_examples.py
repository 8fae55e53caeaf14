"""The README's examples run as written (issue 10, item 2; STYLE.md "Examples in the README run").

Every headless `seasheet ...` (or `python3 -m seasheet ...`) command in README.md's ```bash blocks runs in a temporary directory
with a time limit and must exit 0 and leave the outputs it names; `pip install` steps and the bare
GUI command are skipped. The ```python block runs in a subprocess (RangeWarnings are expected there:
the example hull is a 2 m model, outside STAwave-2's range, and pytest would turn them into errors).
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
HEADLESS = {"run", "hydrostatics", "examples"}  # `seasheet --help` lists these subcommands
TIME_LIMIT_S = 180  # the full-resolution report of the example hull takes ~15 s on a loaded machine


def _blocks(lang):
    text = README.read_text(encoding="utf-8")
    return re.findall(rf"^```{lang}\n(.*?)^```", text, flags=re.S | re.M)


def readme_commands():
    """Headless seasheet commands (argument lists) from the README's bash blocks, in order, unique."""
    out = []
    for block in _blocks("bash"):
        for line in block.splitlines():
            # compound lines (install && (gui || headless)): take each simple command
            for part in re.split(r"&&|\|\||[()]", line):
                try:
                    argv = shlex.split(part, comments=True)
                except ValueError:
                    continue
                if argv[:3] in (["python3", "-m", "seasheet"], ["python", "-m", "seasheet"]):
                    argv = ["python3 -m seasheet", *argv[3:]]  # the module form of the same command
                if not argv or argv[0] not in ("seasheet", "python3 -m seasheet") or "install" in argv:
                    continue
                if len(argv) < 2 or argv[1] not in HEADLESS:
                    continue  # the bare `seasheet` opens the GUI
                if argv not in out:
                    out.append(argv)
    return out


def _script():
    """This environment's ``seasheet`` script (PATH may hold another install's first), else PATH's."""
    here = Path(sysconfig.get_path("scripts")) / ("seasheet.exe" if os.name == "nt" else "seasheet")
    return str(here) if here.is_file() else shutil.which("seasheet")


def _runnable(argv):
    """The argument list to run: the console script, or this interpreter for ``python3 -m seasheet``."""
    if argv[0] == "python3 -m seasheet":
        return [sys.executable, "-m", "seasheet", *argv[1:]]
    return [_script(), *argv[1:]]


def test_readme_has_headless_examples():
    cmds = readme_commands()
    assert len(cmds) >= 3, cmds
    assert any(c[1] == "run" for c in cmds) and _script()
    assert any(c[0] == "python3 -m seasheet" for c in cmds)  # the module form is shown and run too


@pytest.mark.parametrize("argv", readme_commands(), ids=lambda a: " ".join(a))
def test_readme_command_runs(argv, tmp_path):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    proc = subprocess.run(_runnable(argv), cwd=tmp_path, capture_output=True, text=True, timeout=TIME_LIMIT_S, env=env)
    assert proc.returncode == 0, f"{' '.join(argv)} exited {proc.returncode}\n{proc.stderr[-2000:]}"
    # every output the command names exists and is not empty
    for opt in ("--xlsx", "--json", "--csv"):
        if opt in argv:
            target = argv[argv.index(opt) + 1]
            if target == "-":
                assert proc.stdout.strip(), f"{opt} - printed nothing"
                if opt == "--csv":
                    rows = proc.stdout.strip().splitlines()
                    assert len(rows) > 2 and rows[0].count(",") >= 2
                continue
            path = tmp_path / target
            assert path.is_file() and path.stat().st_size > 0, f"{target} not written"
            if opt == "--xlsx":
                assert zipfile.is_zipfile(path)
                import openpyxl
                wb = openpyxl.load_workbook(path, read_only=True)
                assert len(wb.sheetnames) >= 2
                wb.close()
    sub = argv[1]
    if sub == "examples":
        assert "modified-wigley" in proc.stdout and "box" in proc.stdout
    if sub == "hydrostatics":
        assert re.search(r"\d", proc.stdout) and "olume" in proc.stdout
    if "--help" in argv:
        assert "usage" in proc.stdout.lower()


def test_readme_python_block_runs(tmp_path):
    blocks = _blocks("python")
    assert blocks, "README has a python example"
    code = blocks[0] + (
        "\nassert strip.rao().shape == (1, 1, 3, 6)\n"
        "assert strip.exciting('exact').shape == (1, 1, 3, 6)\n"
        "assert strip.added_resistance().shape == (1, 1, 3)\n"
        "assert form.nondim('KA33') is not None and form.E3S.shape == (1, 1, 3)\n"
        "assert table is not None\n"
        "print('ok')\n")
    script = tmp_path / "readme_example.py"
    script.write_text(code, encoding="utf-8")
    proc = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True,
                          timeout=TIME_LIMIT_S)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip().endswith("ok")


def test_readme_main_job_falls_back_without_a_display(tmp_path):
    # README's main job is `seasheet || seasheet run …`: without a display the GUI command must fail
    # fast with a clear message so that the headless fallback runs
    block = next(b for b in _blocks("bash") if "seasheet ||" in b)
    assert "seasheet run" in block.split("seasheet ||", 1)[1]
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    proc = subprocess.run([_script()], cwd=tmp_path, capture_output=True, text=True, timeout=60, env=env)
    assert proc.returncode != 0
    assert "display" in (proc.stderr + proc.stdout).lower()
