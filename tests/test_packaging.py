"""The distribution installs one top-level package, ``seasheet`` (issue 11, item 4).

The design card's folders ``engine/``, ``gui/`` and ``resources/`` are mapped onto ``seasheet.engine``,
``seasheet.gui`` and ``seasheet.resources`` by ``[tool.setuptools]`` in ``pyproject.toml``. Checked here:

- the ``packages`` list is exactly the folders that hold an ``__init__.py`` (a new subpackage cannot be
  left out of the wheel), and no folder of modules lacks one;
- the version is written once (``engine/version.py``) and ``pyproject.toml`` agrees;
- outside the repository, ``import engine``/``gui``/``resources`` fail and ``seasheet.*`` imports work;
- a wheel built from the repository holds only ``seasheet/`` and its dist-info, with the package data,
  and once installed in a fresh venv runs ``seasheet run --example modified-wigley --xlsx r.xlsx``
  from its own files, not the repository's;
- the editable install (the test environment is one) resolves ``seasheet.engine`` to this repository
  and its console script runs.

The wheel test builds from a copy of the tracked files (so a stale ``build/`` folder cannot leak into it)
with ``--no-build-isolation`` when the build requirements are installed, else with pip's isolated build
(which fetches them). The fresh venv uses ``--system-site-packages`` so numpy and the rest come from the
machine, and the wheel itself is installed ``--no-deps``. A clean venv that installs the dependencies
from the package index is a manual check (the issue's closing note records it), not run here.
"""

from __future__ import annotations

import ast
import importlib.metadata
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tomllib
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
FOLDERS = {"engine": "seasheet.engine", "gui": "seasheet.gui", "resources": "seasheet.resources"}
RUNTIME_IMPORTS = ("numpy", "scipy", "openpyxl", "numba", "xarray", "PySide6", "pyqtgraph")
TIME_LIMIT_S = 180


def _clean_env():
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP")}
    env["QT_QPA_PLATFORM"] = "offscreen"
    env["PYTHONNOUSERSITE"] = "1"
    return env


def _run(argv, cwd, timeout=TIME_LIMIT_S):
    return subprocess.run([str(a) for a in argv], cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          env=_clean_env())


def _package_dirs():
    """Dotted ``seasheet.`` names of the folders with an ``__init__.py`` under the mapped folders."""
    found = {"seasheet"}
    for folder, dotted in FOLDERS.items():
        for init in (REPO / folder).rglob("__init__.py"):
            rel = init.parent.relative_to(REPO / folder).parts
            if "__pycache__" in rel:
                continue
            found.add(".".join((dotted, *rel)))
    return found


# ---------------------------------------------------------------------------------------------- pyproject


def test_packages_list_is_every_folder_with_an_init():
    listed = PYPROJECT["tool"]["setuptools"]["packages"]
    assert len(listed) == len(set(listed)), "a package is listed twice"
    assert set(listed) == _package_dirs(), (
        f"missing from pyproject: {sorted(_package_dirs() - set(listed))}; "
        f"listed but no such folder: {sorted(set(listed) - _package_dirs())}")


def test_package_dir_maps_the_card_folders():
    mapping = PYPROJECT["tool"]["setuptools"]["package-dir"]
    assert mapping == {"seasheet": "seasheet", **{dotted: folder for folder, dotted in FOLDERS.items()}}
    for folder in mapping.values():
        assert (REPO / folder / "__init__.py").is_file(), folder


def test_no_folder_of_modules_lacks_an_init():
    # a folder of .py files without __init__.py imports in an editable install (namespace package)
    # but the explicit packages list leaves it out of the wheel
    for folder in FOLDERS:
        for py in (REPO / folder).rglob("*.py"):
            if "__pycache__" in py.parts:
                continue
            assert (py.parent / "__init__.py").is_file(), f"{py.relative_to(REPO)}: its folder has no __init__.py"


def test_version_is_written_once_and_pyproject_agrees():
    tree = ast.parse((REPO / "engine" / "version.py").read_text(encoding="utf-8"))
    versions = [node.value.value for node in tree.body
                if isinstance(node, ast.Assign) and [t.id for t in node.targets if isinstance(t, ast.Name)] == ["__version__"]]
    assert len(versions) == 1
    assert PYPROJECT["project"]["version"] == versions[0]
    assert "dynamic" not in PYPROJECT["project"] or "version" not in PYPROJECT["project"]["dynamic"]
    import seasheet
    assert seasheet.__version__ == versions[0]


def test_console_script_points_at_the_launcher():
    assert PYPROJECT["project"]["scripts"] == {"seasheet": "seasheet.gui.launcher:main"}
    assert importlib.util.find_spec("seasheet.gui.launcher") is not None


# ----------------------------------------------------------------------------------- imports from outside


def test_only_seasheet_imports_from_outside_the_repository(tmp_path):
    code = (
        "import importlib, sys\n"
        "for name in ('engine', 'gui', 'resources'):\n"
        "    try:\n"
        "        importlib.import_module(name)\n"
        "    except ModuleNotFoundError:\n"
        "        print('absent', name)\n"
        "    else:\n"
        "        print('PRESENT', name)\n"
        "import seasheet.engine, seasheet.gui, seasheet.resources\n"
        "print('file', seasheet.engine.__file__)\n"
        "print('file', seasheet.gui.__file__)\n"
        "print('file', seasheet.resources.__file__)\n"
    )
    proc = _run([sys.executable, "-c", code], cwd=tmp_path, timeout=60)
    assert proc.returncode == 0, proc.stderr[-2000:]
    lines = proc.stdout.splitlines()
    assert [ln for ln in lines if ln.startswith(("absent", "PRESENT"))] == [
        "absent engine", "absent gui", "absent resources"]
    files = [Path(ln.split(" ", 1)[1]) for ln in lines if ln.startswith("file ")]
    assert files == [REPO / folder / "__init__.py" for folder in FOLDERS]


# -------------------------------------------------------------------------------------------- editable


def test_editable_install_resolves_to_this_repository():
    import seasheet.engine
    import seasheet.gui
    import seasheet.resources

    assert Path(seasheet.engine.__file__).resolve() == REPO / "engine" / "__init__.py"
    assert Path(seasheet.gui.__file__).resolve() == REPO / "gui" / "__init__.py"
    assert Path(seasheet.resources.__file__).resolve() == REPO / "resources" / "__init__.py"
    dist = importlib.metadata.distribution("seasheet")
    assert dist.version == PYPROJECT["project"]["version"]


def _console_script():
    script = Path(sysconfig.get_path("scripts")) / ("seasheet.exe" if os.name == "nt" else "seasheet")
    if not script.is_file():
        pytest.fail(f"the editable install's console script is missing: {script} (pip install -e .)")
    return script


@pytest.mark.slow
def test_editable_console_script_runs(tmp_path):
    proc = _run([_console_script(), "examples"], cwd=tmp_path, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "modified-wigley" in proc.stdout
    # the script's own interpreter (its #! line) imports seasheet from this checkout, not another install
    first = _console_script().read_text(encoding="utf-8", errors="replace").splitlines()[0]
    if os.name != "nt":  # pip writes a #! line on POSIX; Windows launchers embed it instead
        assert first.startswith("#!"), first
        interpreter = first[2:].strip()
        proc = _run([interpreter, "-c", "import seasheet.engine as e; print(e.__file__)"], cwd=tmp_path, timeout=60)
        assert proc.returncode == 0, proc.stderr[-2000:]
        assert Path(proc.stdout.strip()).resolve() == REPO / "engine" / "__init__.py"


# ----------------------------------------------------------------------------------------------- wheel


def _source_copy(dest: Path) -> Path:
    """The repository's tracked and untracked-but-not-ignored files, copied to ``dest``."""
    try:
        out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=REPO,
                             capture_output=True, check=True, timeout=60).stdout
        names = [n for n in out.decode().split("\0") if n]
    except (OSError, subprocess.CalledProcessError):
        names = None
    if not names:
        shutil.copytree(REPO, dest, ignore=shutil.ignore_patterns(".git", ".venv", "build", "dist", "*.egg-info",
                                                                  "__pycache__", ".pytest_cache", ".hypothesis"))
        return dest
    for name in names:
        src = REPO / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    return dest


def _build_requirements_installed() -> bool:
    try:
        import setuptools
    except ImportError:
        return False
    major, minor = (int(p) for p in re.findall(r"\d+", setuptools.__version__)[:2])
    if (major, minor) >= (70, 1):  # bdist_wheel moved into setuptools
        return True
    return major >= 68 and importlib.util.find_spec("wheel") is not None


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    src = _source_copy(tmp_path_factory.mktemp("src"))
    out = tmp_path_factory.mktemp("wheel")
    argv = [sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-q", "-w", str(out)]
    if _build_requirements_installed():
        argv.append("--no-build-isolation")
    proc = _run(argv, cwd=out, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    wheels = list(out.glob("seasheet-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


@pytest.mark.slow
def test_wheel_holds_only_the_seasheet_package(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    version = PYPROJECT["project"]["version"]
    tops = {n.split("/", 1)[0] for n in names}
    assert tops == {"seasheet", f"seasheet-{version}.dist-info"}, tops
    # every module and data file of the mapped folders is in the wheel under its seasheet. name
    for folder, dotted in FOLDERS.items():
        prefix = dotted.replace(".", "/")
        for path in (REPO / folder).rglob("*"):
            if not path.is_file() or "__pycache__" in path.parts or path.suffix == ".pyc":
                continue
            rel = path.relative_to(REPO / folder).as_posix()
            if path.suffix in (".py", ".json", ".csv"):
                assert f"{prefix}/{rel}" in names, f"{folder}/{rel} is not in the wheel"
    for py in (REPO / "seasheet").glob("*.py"):  # the package root: __init__ and __main__
        assert f"seasheet/{py.name}" in names, f"seasheet/{py.name} is not in the wheel"
    data = [n for n in names if n.startswith("seasheet/resources/") and n.endswith((".json", ".csv"))]
    assert any(n.endswith("modified-wigley.json") for n in data) and any(n.endswith(".csv") for n in data), data
    entry_points = zipfile.ZipFile(wheel).read(f"seasheet-{version}.dist-info/entry_points.txt").decode()
    assert re.search(r"^seasheet\s*=\s*seasheet\.gui\.launcher:main$", entry_points, flags=re.M), entry_points


def _runtime_dirs():
    """Folders the test interpreter imports the runtime dependencies from (found, not imported)."""
    dirs = []
    for name in RUNTIME_IMPORTS:
        spec = importlib.util.find_spec(name)
        assert spec is not None and spec.origin, f"{name} is not installed in the test environment"
        origin = Path(spec.origin)
        top = origin.parent.parent if origin.name == "__init__.py" else origin.parent
        if str(top) not in dirs:
            dirs.append(str(top))
    return dirs


@pytest.mark.slow
def test_wheel_installs_and_runs_in_a_fresh_venv(wheel, tmp_path):
    venv = tmp_path / "venv"
    proc = _run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", venv], cwd=tmp_path, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    bindir = venv / ("Scripts" if os.name == "nt" else "bin")
    python = bindir / ("python.exe" if os.name == "nt" else "python")
    # numpy and the rest come from the machine; where the test environment is itself an isolated venv,
    # point the fresh venv at its dependency folders (a plain .pth path: no editable hooks run from it)
    proc = _run([python, "-c", "import sys; print('\\n'.join(sys.path))"], cwd=tmp_path, timeout=60)
    visible = {str(Path(p).resolve()) for p in proc.stdout.splitlines() if p}
    extra = [d for d in _runtime_dirs() if str(Path(d).resolve()) not in visible]
    if extra:
        site_dir = _run([python, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], cwd=tmp_path).stdout.strip()
        Path(site_dir, "_test_runtime_deps.pth").write_text("\n".join(extra) + "\n", encoding="utf-8")
    proc = _run([sys.executable, "-m", "pip", "--python", python, "install", "-q", "--no-deps", wheel], cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]

    work = tmp_path / "work"
    work.mkdir()
    script = bindir / ("seasheet.exe" if os.name == "nt" else "seasheet")
    proc = _run([script, "run", "--example", "modified-wigley", "--xlsx", "r.xlsx"], cwd=work)
    assert proc.returncode == 0, proc.stderr[-3000:]
    import openpyxl

    wb = openpyxl.load_workbook(work / "r.xlsx", read_only=True)
    try:
        assert len(wb.sheetnames) >= 2, wb.sheetnames
        first = wb[wb.sheetnames[0]]
        assert any(cell is not None for row in first.iter_rows(max_row=5, values_only=True) for cell in row)
    finally:
        wb.close()

    code = (
        "import importlib.util, seasheet, seasheet.engine, seasheet.gui, seasheet.resources\n"
        "print(seasheet.engine.__file__)\n"
        "print(seasheet.__version__)\n"
        "print([n for n in ('engine', 'gui', 'resources') if importlib.util.find_spec(n) is not None])\n"
    )
    proc = _run([python, "-c", code], cwd=work, timeout=60)
    assert proc.returncode == 0, proc.stderr[-2000:]
    engine_file, version, tops = proc.stdout.splitlines()
    engine_file = Path(engine_file).resolve()
    assert engine_file.is_relative_to(venv.resolve()), engine_file
    assert not engine_file.is_relative_to(REPO), engine_file
    assert engine_file.parts[-3:] == ("seasheet", "engine", "__init__.py")
    assert version == PYPROJECT["project"]["version"]
    assert tops == "[]", f"top-level packages installed beside seasheet: {tops}"
