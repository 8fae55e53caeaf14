"""The notes a user reads stand on their own (issue 12 item 10): plain sentences with units, and no citation
of a document outside the repository; the docs sections they cite exist."""

from __future__ import annotations

import ast
import re
import warnings
from pathlib import Path

from seasheet import engine

REPO = Path(__file__).resolve().parents[1]


def _strings(folder):
    """(file, text) of every string constant (notes, messages, docstrings) in the folder's Python files."""
    for path in sorted((REPO / folder).rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                yield path.relative_to(REPO).as_posix(), node.value


def test_no_string_in_engine_or_gui_cites_theory_notes():
    # THEORY.md lives beside the repository (../shared), not in it: a user cannot open it
    bad = [(f, s[:80]) for folder in ("engine", "gui") for f, s in _strings(folder)
           if "THEORY.md" in s or re.search(r"\btrap \d", s)]
    assert not bad


def test_cited_docs_sections_exist():
    # 'docs/strip.md, "Ends"', "docs/strip.md 'Ends'", 'docs/formulas.md, section 2': the file and the heading
    cite = re.compile(r"docs/([\w-]+\.md)(?:,? (?:section (\d+)|[\"'“]([^\"'”]+)[\"'”]))?")
    seen = 0
    for folder in ("engine", "gui"):
        for f, s in _strings(folder):
            for name, number, title in cite.findall(s):
                doc = REPO / "docs" / name
                assert doc.is_file(), (f, name)
                heads = [ln.lstrip("#").strip() for ln in doc.read_text(encoding="utf-8").splitlines()
                         if ln.startswith("#")]
                if number:
                    assert any(h.startswith(f"{number}.") for h in heads), (f, name, number)
                if title:
                    assert any(h.startswith(title) for h in heads), (f, name, title)
                seen += bool(number or title)
    assert seen >= 5  # the citations are found at all


def _formula_notes(**kw):
    p = engine.example_hull("modified-wigley").particulars  # a 2 m model: L outside STAwave-2's range
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        r = engine.solve_formulas(p, engine.Conditions(froude=0.2, headings_deg=[180.0, 60.0],
                                                       wavelength_ratios=[0.3, 1.0, 3.0]))
    ds = r.to_xarray()
    return list(ds.attrs["notes"]), list(r.assumptions)


def test_formula_notes_are_plain_sentences_with_units():
    notes, assumptions = _formula_notes()
    text = "\n".join(notes)
    # source: STAwave-2's length range L ≥ 75 m (engine/formulas/empirical.py STAWAVE2_RANGE); the model is 2 m
    assert ("STAwave-2 was fitted for ships with L ≥ 75 m; this hull's L = 2 m is outside, so its added "
            "resistance is an extrapolation") in notes
    assert "stawave2:" not in text and "liu2020:" not in text and ".." not in text  # no code names, no a..b
    assert not re.search(r"outside \[", text)
    # β = 60° is following-quartering seas for Liu & Papanikolaou and off STAwave-2's ±45° sector
    assert any(n.startswith("Liu & Papanikolaou (2020) was fitted for head to beam seas") for n in notes)
    assert any(n.startswith("STAwave-2 covers head waves within 45° of the bow") for n in notes)
    # the fitted ranges of seed 000's corrections say what was fitted and what happens outside
    assert any("were fitted for λ/L from 0.5 to 1.5" in n and "extrapolated" in n for n in notes)
    assert any("2π/(KL)" in n and "K = ω_e²/g" in n for n in notes)
    low = [a for a in assumptions if "low Froude number" in a]
    assert len(low) == 1 and "5 knots" in low[0] and "encounter frequency" in low[0] and "docs/formulas.md" in low[0]
