"""SeaSheet engine: the public API of ``shared/API.md`` (re-exports only).

Names are resolved lazily from the module that implements them, so ``from seasheet import engine`` is cheap and a
subpackage that is still being built does not break the others. ``engine`` never imports Qt.
"""

from __future__ import annotations

import importlib

from .version import __version__

# public name -> implementing module (relative to this package)
_EXPORTS = {
    # errors and records
    "InputError": ".errors",
    "RangeWarning": ".errors",
    "Cancelled": ".errors",
    "Problem": ".errors",
    "Particulars": ".model",
    "Conditions": ".model",
    "StripOptions": ".model",
    "Progress": ".model",
    "field_info": ".model",
    "RunInputs": ".inputs",
    "follow_mass": ".inputs",
    "constants": ".constants",
    # hulls
    "Hull": ".hull",
    "Hydrostatics": ".hull",
    "example_hull": ".hull",
    "example_hulls": ".hull",
    "wigley_hull": ".hull",
    "box_hull": ".hull",
    "load_hull": ".hull",
    "save_project": ".hull",
    "load_project": ".hull",
    "Project": ".hull",
    "hull_from_particulars": ".hull",
    # one section (2D)
    "Section": ".bem2d",
    "SectionResult": ".bem2d",
    "solve_section": ".bem2d",
    # strip theory
    "StripResult": ".results",
    "SteadyResult": ".results",
    "ConditionGrid": ".results",
    "concat_results": ".results",
    "solve_strip": ".pipeline",
    "iter_strip": ".pipeline",
    # simplified formulas
    "FormulaResult": ".formulas",
    "solve_formulas": ".formulas",
    "compare": ".comparison",  # module renamed: a submodule named compare would shadow the function
    "Comparison": ".comparison",
    # far field (docs/farfield.md)
    "steady_forces": ".farfield",
    "SteadyForces": ".farfield",
    "FarFieldOptions": ".farfield",
    # the labelled result model (engine/variables.py, engine/dataset.py)
    "variables": ".variables",
    "read_netcdf": ".dataset",
    # reports and exports (docs/report.md)
    "write_excel": ".report",
    "write_json": ".report",
    "write_csv": ".report",
    # design-space studies (docs/study.md)
    "StudySpec": ".study",
    "load_study": ".study",
    "run_study": ".study",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str):
    try:
        modname = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'seasheet.engine' has no attribute {name!r}") from None
    module = importlib.import_module(modname, __name__)
    value = module if name in ("constants", "variables") else getattr(module, name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
