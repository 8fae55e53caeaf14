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
    "load_mesh": ".hull.mesh_import",  # STL/OBJ hulls (docs/interop.md)
    "import_mesh": ".hull.mesh_import",
    "load_pdstrip_hull": ".hull.pdstrip_geometry",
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
    "write_wamit": ".export",  # WAMIT .1/.3/.4 and OrcaFlex RAOs (docs/interop.md)
    "write_orcaflex": ".export",
    # viscous roll damping (docs/roll.md)
    "BilgeKeels": ".hull",
    "roll_damping": ".roll",
    "RollDamping": ".roll",
    # the 3D column (optional extra seasheet[3d]; docs/3d.md): importing these does not import Capytaine
    "solve_3d": ".panel3d",
    "iter_3d": ".panel3d",
    "MeshSpec": ".panel3d",
    "PanelResult": ".panel3d",
    # seaway (docs/seaway.md); "seaway" is the package itself, callable as the function (engine/seaway/__init__.py)
    "seaway": ".seaway",
    "Spectrum": ".seaway",
    "Spreading": ".seaway",
    "ScatterDiagram": ".seaway",
    "operability": ".seaway",
    "CriteriaSet": ".seaway",
    "nordforsk_merchant": ".seaway",
    "SeawayPoint": ".seaway",
    # design-space studies (docs/study.md)
    "StudySpec": ".study",
    "load_study": ".study",
    "run_study": ".study",
}

_RENAMED = {"SeawayPoint": "Point"}  # public name -> the implementing module's name

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str):
    try:
        modname = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'seasheet.engine' has no attribute {name!r}") from None
    module = importlib.import_module(modname, __name__)
    value = module if name in ("constants", "variables", "seaway") else getattr(module, _RENAMED.get(name, name))
    globals()[name] = value
    return value


def __dir__():
    return __all__
