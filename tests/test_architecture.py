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
