"""The 3D column: Capytaine's panel method at zero speed on a mesh of the same Hull (docs/3d.md).

Optional: ``pip install 'seasheet[3d]'``. Importing this package does not import Capytaine; only a solve
does. :func:`available` says whether it is installed.
"""

from importlib import metadata

from .mesh import DEFAULT_SPEC, HullMesh, MeshSpec, build_mesh, memory_estimate, mesh_hydrostatics


def available() -> bool:
    """True when Capytaine is installed (checked without importing it)."""
    try:
        metadata.version("capytaine")
    except metadata.PackageNotFoundError:
        return False
    return True


__all__ = ["DEFAULT_SPEC", "HullMesh", "MeshSpec", "available", "build_mesh", "memory_estimate", "mesh_hydrostatics"]
