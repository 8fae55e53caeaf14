"""The engine stays free of the UI (STYLE.md habit 1)."""

import re
import subprocess
import sys
from pathlib import Path

ENGINE = Path(__file__).resolve().parents[1] / "engine"
_QT_IMPORT = re.compile(r"^\s*(import|from)\s+(PySide6|PyQt5|PyQt6|pyqtgraph|gui)\b", re.M)


def test_no_gui_import_in_engine_sources():
    offenders = [str(p) for p in ENGINE.rglob("*.py") if _QT_IMPORT.search(p.read_text(encoding="utf-8"))]
    assert offenders == []


def test_importing_engine_loads_no_qt():
    code = "import sys; from seasheet import engine; import seasheet.engine.model, seasheet.engine.errors; print(any(m.startswith(('PySide6','pyqtgraph','seasheet.gui')) for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_unknown_public_name_is_an_attribute_error():
    import pytest

    from seasheet import engine

    with pytest.raises(AttributeError):
        engine.no_such_name  # noqa: B018


GUI = Path(__file__).resolve().parents[1] / "gui"


def _engine_imports(path: Path) -> list[str]:
    """Every import of the engine in one module: ``import seasheet.engine…``, ``from seasheet import engine``,
    ``from seasheet.engine… import …``, a top-level ``engine``, ``from .. import engine`` / ``from ..engine``,
    and ``importlib.import_module("seasheet.engine…")``."""
    import ast

    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found = []

    def is_engine(mod: str) -> bool:
        return mod in ("engine", "seasheet.engine") or mod.startswith(("engine.", "seasheet.engine."))

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [f"import {a.name}" for a in node.names if is_engine(a.name)]
        elif isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            if node.level == 0 and (is_engine(mod) or (mod == "seasheet" and any(a.name == "engine" for a in node.names))):
                found.append(f"from {mod} import …")
            elif node.level >= 2 and (mod == "engine" or mod.startswith("engine.") or
                                      (not mod and any(a.name == "engine" for a in node.names))):
                found.append(f"from {'.' * node.level}{mod} import …")
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", "")) == "import_module":
            args = [a.value for a in node.args if isinstance(a, ast.Constant) and isinstance(a.value, str)]
            found += [f"import_module({a!r})" for a in args if is_engine(a)]
    return [f"{path.name}: {f}" for f in found]


def test_bridge_is_the_gui_s_only_door_into_the_engine():
    """Only gui/bridge.py imports the engine (issue 11: one door, enforced)."""
    modules = sorted(GUI.glob("*.py"))
    assert len(modules) > 5
    offenders = [f for p in modules if p.name != "bridge.py" for f in _engine_imports(p)]
    assert offenders == []
    assert _engine_imports(GUI / "bridge.py")  # the door itself does import it (the test sees imports)


def test_the_door_check_sees_every_form_of_import(tmp_path):
    forms = ["from seasheet import engine", "import seasheet.engine.model", "from seasheet.engine.hull import Hull",
             "import engine", "from .. import engine", "from ..engine import model",
             "import importlib\nimportlib.import_module('seasheet.engine.report')"]
    for k, code in enumerate(forms):
        p = tmp_path / f"m{k}.py"
        p.write_text(code + "\n", encoding="utf-8")
        assert _engine_imports(p), code
    clean = tmp_path / "clean.py"
    clean.write_text("from . import bridge\nfrom seasheet.gui import curves\nimport seasheet\n", encoding="utf-8")
    assert _engine_imports(clean) == []


def test_records_load_nothing_that_computes():
    # issue 11: a result record imports no solver, far field or formula module; it delegates its steady
    # forces to engine.farfield.of_strip when asked (docs/results.md, Immutability)
    code = ("import sys; import seasheet.engine.results, seasheet.engine.formulas.result, seasheet.engine.model, "
            "seasheet.engine.variables, seasheet.engine.dataset, seasheet.engine.hull.project; "
            "print(sorted(m for m in sys.modules if m.startswith(('seasheet.engine.farfield', "
            "'seasheet.engine.bem2d', 'seasheet.engine.strip', 'seasheet.engine.pipeline'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout
