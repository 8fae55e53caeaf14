"""The 3D panel result: an immutable record with the strip result's names, shapes and labels.

Arrays lead with (n_speed = 1, n_heading, n_wavelength) at Fn = 0 (the 3D column is zero-speed only,
docs/3d.md); conventions are API.md's (seed 001 axes, e^{iωt}, about G). One exciting method: the
diffraction problem is solved directly, so ``exciting()`` and ``rao()`` take ``method="exact"`` alone and
the labelled dataset's ``exciting_method`` dimension has that one label. The record computes nothing.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..results import CoefficientViews
from ..variables import DOF

METHODS = ("exact",)
_ARRAYS = {"added_mass": (6, 6), "damping": (6, 6), "froude_krylov": (6,), "scattering": (6,), "exciting": (6,),
           "rao": (6,), "drift_surge": (), "failed": ()}


class PanelResult(CoefficientViews):
    """The result of :func:`engine.solve_3d` (module docstring).

    Parameters
    ----------
    grid : engine.ConditionGrid
        The run's conditions (Fn = 0 only).
    arrays : dict
        {name: array} for every name of ``_ARRAYS``, shaped grid.shape + trailing shape.
    restoring, mass_matrix : ndarray (6, 6)
        About G: the strip side's own (same hull, same options).
    info : dict
        rho, B, mass, volume, waterplane_area, n_hull, n_lid (panels of the half mesh), capytaine
        (version), mesh (the MeshSpec as a dict), cached (bool).
    notes, failures
        What the run assumed; (index tuple, reason) of the conditions left NaN.
    """

    dof_names = DOF

    def __init__(self, grid, arrays: dict, restoring, mass_matrix, info: dict, *, notes=(), failures=()):
        missing = set(_ARRAYS) - set(arrays)
        if missing:
            raise InputError.single("arrays", sorted(missing), "every per-condition array of a PanelResult")
        self._grid = grid
        self._a = {}
        for name, tail in _ARRAYS.items():
            a = np.array(arrays[name], copy=True).reshape(grid.shape + tail)
            a.flags.writeable = False
            self._a[name] = a
        self._restoring = np.array(restoring, float)
        self._mass_matrix = np.array(mass_matrix, float)
        for a in (self._restoring, self._mass_matrix):
            a.flags.writeable = False
        self.info = dict(info)
        self.rho, self.g, self.L, self.B = float(info["rho"]), grid.g, grid.L, float(info["B"])
        self._notes = tuple(notes)
        self._failures = tuple(sorted((tuple(int(v) for v in i), str(r)) for i, r in failures))

    # --- the grid and added_mass, damping, restoring, froude_krylov: CoefficientViews (engine/results.py) ---

    # --- the rest of the forces and motions (StripResult's names) ---------------------------------
    @staticmethod
    def _method(method):
        if method not in METHODS:
            raise InputError.single("method", method, "'exact' (the 3D solves the diffraction problem directly)")

    @property
    def mass_matrix(self) -> np.ndarray:
        """Rigid-body mass matrix about G, (6, 6), seed 001 (112)."""
        return self._mass_matrix.copy()

    def exciting(self, method="exact") -> np.ndarray:
        """Total wave exciting force about G (Froude-Krylov + diffraction), complex (…, 6)."""
        self._method(method)
        return self._a["exciting"].copy()

    def rao(self, method="exact") -> np.ndarray:
        """Motions about G per unit wave amplitude, complex (…, 6), m/m and rad/m."""
        self._method(method)
        return self._a["rao"].copy()

    def added_resistance(self, method="exact", motion="free") -> np.ndarray:
        """Mean drift force opposing +x per ζ_a², N/m², at Fn = 0 (the added resistance at zero speed):
        Capytaine's far-field (Maruo) formula on the free body's Kochin functions; ``motion`` 'free' only."""
        self._method(method)
        if motion != "free":
            raise InputError.single("motion", motion, "'free' (the 3D far field is computed for the free body)")
        return self._a["drift_surge"].copy()

    # --- labels ----------------------------------------------------------------------------------
    def labelled(self):
        """The labelled arrays (engine.dataset.Labelled), the strip result's names and dimensions."""
        from ..dataset import condition_coords, label
        from ..variables import VARIABLES

        gr, a = self._grid, self._a
        one = lambda x: x[..., None, :]  # the exciting_method dimension with its one label
        arrays = {"added_mass": a["added_mass"], "damping": a["damping"], "froude_krylov": a["froude_krylov"],
                  "exciting": one(a["exciting"]), "scattering": one(a["scattering"]), "rao": one(a["rao"]),
                  "restoring": self._restoring, "failed": a["failed"],
                  "added_resistance": a["drift_surge"][..., None, None]}
        coords = condition_coords(gr.froude, gr.headings_deg, gr.wavelength_ratios, gr.omega, gr.omega_e)
        coords["speed"] = ("froude", self.speed, {"long_name": VARIABLES["speed"].long_name, "units": "m/s"})
        attributes = {"result": "3D panel method at zero speed (Capytaine " + str(self.info.get("capytaine")) + ")",
                      "rho": self.rho, "g": self.g, "L": self.L, "B": self.B, "mass": float(self.info["mass"]),
                      "n_hull_panels_half": int(self.info["n_hull"]), "n_lid_panels_half": int(self.info["n_lid"]),
                      "mesh": repr(self.info.get("mesh")), "notes": list(self._notes),
                      "failures": [f"{i}: {r}" for i, r in self._failures]}
        return label(arrays, coords, methods=METHODS, motions=("free",), attributes=attributes)

    def to_xarray(self):
        """The labelled xarray.Dataset (units and long names from engine.variables), as StripResult's."""
        return self.labelled().to_xarray()

    def to_netcdf(self, path) -> None:
        """Write :meth:`to_xarray` to a NetCDF file, atomically."""
        from ..dataset import write_netcdf

        write_netcdf(self.to_xarray(), path)

    def __repr__(self) -> str:
        return (f"PanelResult(shape={self.shape}, panels={self.info['n_hull']}+{self.info['n_lid']} per half, "
                f"failures={len(self._failures)})")
