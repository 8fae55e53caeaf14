"""The public API keeps its numpydoc docstrings (issue 11, item 5).

For each name listed below, the docstring has a one-line summary and the numpydoc sections its kind
needs: a function or method lists every parameter of its signature under Parameters (and nothing that is
not one) and has Returns; a class lists its constructor's parameters; Raises, Notes and Examples where
the tables below ask for them. The Examples sections run as doctests, so they stay true.
A later edit cannot drop a section silently: add new public names here when they get their docstring.
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import re

import pytest

# name: (module, qualified name, kind) with kind "function", "class" or "exception"
API = {
    "field_info": ("seasheet.engine.model", "field_info", "function"),
    "Particulars": ("seasheet.engine.model", "Particulars", "class"),
    "Particulars.validate": ("seasheet.engine.model", "Particulars.validate", "function"),
    "Conditions": ("seasheet.engine.model", "Conditions", "class"),
    "StripOptions": ("seasheet.engine.model", "StripOptions", "class"),
    "Progress": ("seasheet.engine.model", "Progress", "class"),
    "Problem": ("seasheet.engine.errors", "Problem", "class"),
    "InputError": ("seasheet.engine.errors", "InputError", "exception"),
    "RangeWarning": ("seasheet.engine.errors", "RangeWarning", "exception"),
    "Cancelled": ("seasheet.engine.errors", "Cancelled", "exception"),
    "Section": ("seasheet.engine.bem2d.section", "Section", "class"),
    "Section.from_points": ("seasheet.engine.bem2d.section", "Section.from_points", "function"),
    "Section.semicircle": ("seasheet.engine.bem2d.section", "Section.semicircle", "function"),
    "SectionResult": ("seasheet.engine.bem2d.section", "SectionResult", "class"),
    "solve_section": ("seasheet.engine.bem2d.section", "solve_section", "function"),
    "FarFieldOptions": ("seasheet.engine.farfield.steady", "FarFieldOptions", "class"),
    "FarFieldOptions.validate": ("seasheet.engine.farfield.steady", "FarFieldOptions.validate", "function"),
    "SteadyForces": ("seasheet.engine.farfield.steady", "SteadyForces", "class"),
    "SteadyForces.nondim": ("seasheet.engine.farfield.steady", "SteadyForces.nondim", "function"),
    "steady_forces": ("seasheet.engine.farfield.steady", "steady_forces", "function"),
    "solve_formulas": ("seasheet.engine.formulas", "solve_formulas", "function"),
    "wigley_hull": ("seasheet.engine.hull", "wigley_hull", "function"),
    "box_hull": ("seasheet.engine.hull", "box_hull", "function"),
    "example_hulls": ("seasheet.engine.hull", "example_hulls", "function"),
    "example_hull": ("seasheet.engine.hull", "example_hull", "function"),
    "load_hull": ("seasheet.engine.hull", "load_hull", "function"),
    "hull_from_particulars": ("seasheet.engine.hull.particulars", "hull_from_particulars", "function"),
    "Project": ("seasheet.engine.hull.project", "Project", "class"),
    "save_project": ("seasheet.engine.hull.project", "save_project", "function"),
    "load_project": ("seasheet.engine.hull.project", "load_project", "function"),
    "Hull": ("seasheet.engine.hull.hull", "Hull", "class"),
    "Hull.panels": ("seasheet.engine.hull.hull", "Hull.panels", "function"),
    "Hull.with_sections": ("seasheet.engine.hull.hull", "Hull.with_sections", "function"),
    "Hull.with_mass": ("seasheet.engine.hull.hull", "Hull.with_mass", "function"),
    "Hull.hydrostatics": ("seasheet.engine.hull.hull", "Hull.hydrostatics", "function"),
    "Hull.mass_properties": ("seasheet.engine.hull.hull", "Hull.mass_properties", "function"),
    "Hull.to_dict": ("seasheet.engine.hull.hull", "Hull.to_dict", "function"),
    "Hydrostatics": ("seasheet.engine.hull.hydrostatics", "Hydrostatics", "class"),
    "solve_strip": ("seasheet.engine.pipeline", "solve_strip", "function"),
    "iter_strip": ("seasheet.engine.pipeline", "iter_strip", "function"),
    "StripResult": ("seasheet.engine.results", "StripResult", "class"),
    "StripResult.to_xarray": ("seasheet.engine.results", "StripResult.to_xarray", "function"),
    "StripResult.steady": ("seasheet.engine.results", "StripResult.steady", "function"),
    "concat_results": ("seasheet.engine.results", "concat_results", "function"),
    "FormulaResult.to_xarray": ("seasheet.engine.formulas.result", "FormulaResult.to_xarray", "function"),
    "compare": ("seasheet.engine.comparison", "compare", "function"),
    "read_netcdf": ("seasheet.engine.dataset", "read_netcdf", "function"),
    "StudySpec": ("seasheet.engine.study.spec", "StudySpec", "class"),
    "load_study": ("seasheet.engine.study.spec", "load_study", "function"),
    "run_study": ("seasheet.engine.study.run", "run_study", "function"),
}

# the names that raise engine.InputError (or another error) on bad input: their docstring says so
RAISES = {
    "Particulars.validate", "Conditions", "StripOptions", "Section.from_points", "Section.semicircle",
    "solve_section", "FarFieldOptions.validate", "SteadyForces.nondim", "steady_forces", "solve_formulas",
    "wigley_hull", "box_hull", "example_hull", "load_hull", "hull_from_particulars", "save_project",
    "load_project", "Hull", "Hull.panels", "Hull.with_sections", "Hull.with_mass",
    "solve_strip", "iter_strip", "concat_results", "StripResult.steady", "compare",
    "StudySpec", "load_study", "run_study",
}
# where the seed's equations or a convention apply: a Notes section
NOTES = {
    "Particulars", "RangeWarning", "Cancelled", "Section", "Section.semicircle", "solve_section",
    "FarFieldOptions", "steady_forces", "solve_formulas", "wigley_hull", "box_hull", "load_hull",
    "hull_from_particulars", "save_project", "Hull", "Hull.panels", "Hydrostatics",
    "iter_strip", "StripResult.steady", "StripResult.to_xarray",
}
EXAMPLES = {
    "field_info", "Particulars", "Conditions", "InputError", "Section.from_points", "Section.semicircle",
    "solve_section", "FarFieldOptions", "steady_forces", "solve_formulas", "wigley_hull", "example_hulls",
    "example_hull", "load_hull", "hull_from_particulars", "save_project", "load_project", "Hull",
    "Hydrostatics", "solve_strip", "StripResult.to_xarray", "compare",
    "StudySpec", "run_study",
}
# the constructor does not take parameters of its own (an exception's message only)
NO_PARAMETERS = {"RangeWarning", "Cancelled"}

SECTION_NAMES = ("Parameters", "Attributes", "Returns", "Yields", "Raises", "Warns", "See Also", "Notes",
                 "References", "Examples")


def resolve(name):
    module, qualname, _ = API[name]
    obj = importlib.import_module(module)
    for part in qualname.split("."):
        obj = getattr(obj, part)
    return obj


def sections(doc: str) -> dict[str, list[str]]:
    """numpydoc sections of a docstring: {title: body lines}; the text before the first is "summary"."""
    lines = inspect.cleandoc(doc).splitlines()
    out, title, body = {}, "summary", []
    i = 0
    while i < len(lines):
        if i + 1 < len(lines) and lines[i].strip() in SECTION_NAMES and re.fullmatch(r"-{3,}", lines[i + 1].strip()):
            out[title] = body
            title, body = lines[i].strip(), []
            i += 2
            continue
        body.append(lines[i])
        i += 1
    out[title] = body
    return out


def documented_parameters(body: list[str]) -> list[str]:
    """Names of the entries of a Parameters section (``a, b : float`` gives a and b)."""
    names = []
    for line in body:
        if not line or line[0].isspace():
            continue  # descriptions are indented under their entry
        head = line.split(" : ", 1)[0].strip()
        names += [n.strip() for n in head.split(",") if n.strip()]
    return names


def signature_parameters(obj) -> list[str]:
    """Parameter names of a callable (a class: its constructor), without self/cls; ``*args``, ``**kw`` marked."""
    sig = inspect.signature(obj)
    out = []
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        prefix = {inspect.Parameter.VAR_KEYWORD: "**", inspect.Parameter.VAR_POSITIONAL: "*"}.get(p.kind, "")
        out.append(prefix + p.name)
    return out


# ------------------------------------------------------------------------------------- the checker itself

SAMPLE = '''Do one thing.

    Parameters
    ----------
    a, b : float
        Lengths, m.
    **extra : float
        More.

    Returns
    -------
    float
        The sum, m.
    '''


def test_section_parser():
    s = sections(SAMPLE)
    assert s["summary"][0] == "Do one thing." and set(s) == {"summary", "Parameters", "Returns"}
    assert documented_parameters(s["Parameters"]) == ["a", "b", "**extra"]
    assert sections("One line.") == {"summary": ["One line."]}


def test_checker_rejects_a_dropped_section():
    def f(a, b, **extra):
        pass

    f.__doc__ = SAMPLE.replace("Returns\n    -------", "Result\n    ------")
    with pytest.raises(AssertionError, match="Returns"):
        check(f, "function", "f")
    f.__doc__ = SAMPLE.replace("    a, b : float", "    a : float")
    with pytest.raises(AssertionError, match="b"):
        check(f, "function", "f")
    f.__doc__ = SAMPLE
    check(f, "function", "f")


# ------------------------------------------------------------------------------------------- the checks

def check(obj, kind: str, name: str) -> None:
    doc = obj.__dict__.get("__doc__") if isinstance(obj, type) else obj.__doc__  # not inherited
    assert doc, f"{name}: no docstring"
    s = sections(doc)
    summary = s["summary"]
    assert summary and summary[0].strip(), f"{name}: the docstring starts with a one-line summary"
    assert len(summary) == 1 or not summary[1].strip(), f"{name}: the summary is one line, then a blank line"
    assert summary[0].rstrip().endswith("."), f"{name}: the summary is a sentence ending with a period"
    if kind == "function":
        params = signature_parameters(obj)
        if params:
            assert "Parameters" in s, f"{name}: no Parameters section"
        assert "Returns" in s or "Yields" in s, f"{name}: no Returns section"
    elif name not in NO_PARAMETERS:
        params = signature_parameters(obj)
        assert params, f"{name}: a class without constructor parameters belongs in NO_PARAMETERS"
        assert "Parameters" in s, f"{name}: no Parameters section for the constructor"
    else:
        params = []
    if "Parameters" in s:
        listed = documented_parameters(s["Parameters"])
        missing = [p for p in params if p not in listed]
        extra = [p for p in listed if p not in params]
        assert not missing, f"{name}: parameters not documented: {missing}"
        assert not extra, f"{name}: documented but not parameters: {extra}"
    for title, wanted in (("Raises", RAISES), ("Notes", NOTES), ("Examples", EXAMPLES)):
        if name in wanted:
            assert title in s, f"{name}: no {title} section"
            assert any(line.strip() for line in s[title]), f"{name}: an empty {title} section"


@pytest.mark.parametrize("name", sorted(API))
def test_public_name_has_its_numpydoc_sections(name):
    check(resolve(name), API[name][2], name)


def test_tables_name_only_listed_names():
    assert (RAISES | NOTES | EXAMPLES | NO_PARAMETERS) <= set(API)


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_run(name, tmp_path):
    obj = resolve(name)
    tests = doctest.DocTestFinder(recurse=False).find(obj, name, globs={"tmp_path": tmp_path})
    examples = [t for t in tests if t.examples]
    assert examples, f"{name}: no doctest examples found"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for t in examples:
        runner.run(t)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed (output above)"
