"""The 3D column: Capytaine's panel method at zero speed on a mesh of the same Hull (docs/3d.md).

Optional: ``pip install 'seasheet[3d]'``. Importing this package does not import Capytaine; only a solve
does (in its own process). :func:`available` says whether it is installed, :data:`INSTALL_HINT` how.
"""

from .mesh import DEFAULT_SPEC, HullMesh, MeshSpec, build_mesh, memory_estimate, mesh_hydrostatics
from .result import PanelResult
from .run import INSTALL_HINT, capytaine_version, iter_3d, solve_3d


def available() -> bool:
    """True when Capytaine is installed (checked without importing it)."""
    return capytaine_version() is not None


__all__ = ["DEFAULT_SPEC", "HullMesh", "INSTALL_HINT", "MeshSpec", "PanelResult", "available", "build_mesh",
           "capytaine_version", "iter_3d", "memory_estimate", "mesh_hydrostatics", "solve_3d"]
