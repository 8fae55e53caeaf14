"""Labelled results as ``xarray.Dataset``: building them, NetCDF files and long tables.

Every result's ``to_xarray()`` is its :func:`label` arrays as a Dataset, labelled from
:mod:`engine.variables`. Complex values stay complex in memory; in a NetCDF file they are split along
a dimension ``complex`` with coordinates ``"re"``, ``"im"``, as Capytaine does
(``capytaine.io.xarray.separate_complex_values``), and :func:`read_netcdf` joins them again. The files
are NetCDF-3 (written by scipy, no further dependency), which every NetCDF reader opens, xarray's and
Capytaine's included.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np

from .variables import CONDITION_DIMS, DOF, VARIABLES, attrs

CONVENTION = (
    "SI; seed 001 axes (x forward, y starboard, z down, origin O at midship on the waterline); time factor "
    "exp(+iω_e t); complex amplitudes per unit wave amplitude ζ_a, phase referred to ζ_a e^{iω_e t} at O; "
    "forces, coefficients and motions about G unless a name ends in _o; β = 180° head seas; "
    "added_mass[influenced_dof=i, dof=j] is the force in DOF i per unit acceleration in DOF j"
)
"""The conventions every result dataset states in its ``convention`` attribute (API.md)."""


def _xr():
    import xarray  # lazy: importing the engine stays cheap

    return xarray


def condition_coords(froude, headings_deg, wavelength_ratios, omega, omega_e) -> dict:
    """The coordinates every result dataset carries: the three condition dimensions, ω0 and ω_e."""
    c = {"froude": np.asarray(froude, float), "heading_deg": np.asarray(headings_deg, float),
         "wavelength_ratio": np.asarray(wavelength_ratios, float)}
    out = {k: (k, v, attrs(k)) for k, v in c.items()}
    out["omega"] = ("wavelength_ratio", np.asarray(omega, float), attrs("omega"))
    out["omega_e"] = (CONDITION_DIMS, np.asarray(omega_e, float), attrs("omega_e"))
    return out


@dataclass(frozen=True, eq=False)
class Labelled:
    """A result's labelled arrays without xarray: what ``to_xarray()`` turns into a Dataset, and what a
    caller that needs speed (the GUI's plots) reads directly.

    ``arrays`` {variable: (dims, values)}; ``index`` {dimension: labels} of the labelled dimensions
    (DOFs, methods, motions, and the condition values); ``coords`` {name: (dims, values, attrs)} of
    every coordinate; ``attrs`` the dataset's attributes.
    """

    arrays: dict
    index: dict
    coords: dict
    attrs: dict

    def sel(self, name: str, **labels) -> np.ndarray:
        """The values of variable ``name`` at the given dimension labels (e.g. ``influenced_dof="heave"``),
        as ``Dataset[name].sel(**labels).values`` would give them."""
        dims, values = self.arrays[name]
        key = []
        for d in dims:
            if d in labels:
                key.append(list(self.index[d]).index(labels[d]))
            else:
                key.append(slice(None))
        unknown = set(labels) - set(dims)
        if unknown:
            raise KeyError(f"{name} has no dimension {sorted(unknown)}; its dimensions are {dims}")
        return np.asarray(values)[tuple(key)]

    def to_xarray(self):
        """The xarray.Dataset, every variable with ``long_name`` and ``units`` (engine.variables)."""
        xr = _xr()
        data = {n: (dims, np.asarray(v), attrs(n)) for n, (dims, v) in self.arrays.items()}
        ds = xr.Dataset(data, coords=dict(self.coords))
        ds.attrs.update(self.attrs)
        return ds


def label(arrays: dict, coords: dict, *, dofs: dict | None = None, methods=None, motions=None,
          resistance_methods=None, attributes: dict | None = None) -> Labelled:
    """The :class:`Labelled` arrays of a result: ``arrays`` {variable name: array} shaped as
    :data:`engine.variables.VARIABLES` says, on ``coords`` (from :func:`condition_coords`); ``dofs``
    {dimension: DOF names} where a result carries only some DOFs (the formula side: heave and pitch);
    ``methods``, ``motions``, ``resistance_methods`` the labels of those dimensions. A value given as
    (dims, array) overrides the table's dimensions (a result with one method has no method dimension)."""
    coords = dict(coords)
    dofs = dofs or {}
    index = {d: tuple(coords[d][1]) for d in CONDITION_DIMS}
    for dim in ("influenced_dof", "dof"):
        index[dim] = tuple(dofs.get(dim, DOF))
    for dim, labels in (("exciting_method", methods), ("motion", motions), ("resistance_method", resistance_methods)):
        if labels is not None:
            index[dim] = tuple(labels)
    for dim in ("influenced_dof", "dof", "exciting_method", "motion", "resistance_method"):
        if dim in index:
            coords[dim] = (dim, list(index[dim]))
    out = {}
    for name, value in arrays.items():
        v = VARIABLES[name]
        dims = (CONDITION_DIMS if v.conditions else ()) + tuple(v.dims)
        if isinstance(value, tuple):
            dims, value = value
        out[name] = (tuple(dims), value)
    return Labelled(out, index, coords, {"convention": CONVENTION, **(attributes or {})})


def split_complex(ds):
    """The dataset with every complex variable split along a ``complex`` dimension ("re", "im")."""
    out = ds.copy()
    for name, var in ds.data_vars.items():
        if np.iscomplexobj(var.values):
            parts = np.stack([var.values.real, var.values.imag], axis=-1)
            out[name] = (var.dims + ("complex",), parts, var.attrs)
    if "complex" in out.dims:
        out = out.assign_coords(complex=("complex", ["re", "im"]))
    return out


def merge_complex(ds):
    """Inverse of :func:`split_complex`: variables with a ``complex`` dimension become complex again."""
    if "complex" not in ds.dims:
        return ds
    out = ds.copy()
    for name, var in ds.data_vars.items():
        if "complex" in var.dims:
            re = var.sel(complex="re", drop=True)
            im = var.sel(complex="im", drop=True)
            out[name] = (re.dims, re.values + 1j * im.values, var.attrs)
    return out.drop_dims("complex", errors="ignore").drop_vars("complex", errors="ignore")


_LIST_ATTRS = ("notes", "failures", "assumptions")
"""Attributes that hold a list of lines: JSON text in a NetCDF file, a list again when read."""


def _plain_attrs(ds):
    """NetCDF attributes hold numbers and text only: lists become text, None is dropped, bools become ints."""
    def clean(a):
        out = {}
        for k, v in a.items():
            if v is None:
                continue
            if isinstance(v, bool):
                v = int(v)
            elif isinstance(v, (list, tuple)):
                v = json.dumps([str(x) for x in v], ensure_ascii=False)
            out[k] = v
        return out

    ds = ds.copy()
    ds.attrs = clean(ds.attrs)
    for name in list(ds.variables):
        ds[name].attrs = clean(ds[name].attrs)
    return ds


def write_netcdf(ds, path) -> None:
    """Write a result dataset to NetCDF (complex values split, Capytaine's layout), atomically."""
    from .report.atomic import atomic_write_bytes

    data = _plain_attrs(split_complex(ds)).to_netcdf(engine="scipy")  # NetCDF-3 bytes
    atomic_write_bytes(path, bytes(data), "path")


def read_netcdf(path):
    """Read a result dataset from a NetCDF file, complex values joined.

    Parameters
    ----------
    path : str or path-like
        A file written by a result's ``to_netcdf`` (or any NetCDF-3 file with Capytaine's complex layout).

    Returns
    -------
    xarray.Dataset
        The dataset as ``to_xarray()`` gave it: complex variables complex again, text coordinates as str,
        the ``notes``, ``failures`` and ``assumptions`` attributes as lists.
    """
    xr = _xr()
    with xr.open_dataset(path, engine="scipy") as ds:
        out = merge_complex(ds.load())
    for k in _LIST_ATTRS:
        if isinstance(out.attrs.get(k), str) and out.attrs[k].startswith("["):
            out.attrs[k] = json.loads(out.attrs[k])
    for name in list(out.variables):  # NetCDF-3 text comes back as objects: str arrays again
        v = out[name]
        if v.dtype == object and all(isinstance(x, str) for x in v.values.ravel()):
            out[name] = v.astype(str)
    return out


def to_dataframe(ds):
    """The long table of a dataset: one row per coordinate combination, complex values as real and
    imaginary columns (``name_re``, ``name_im``), so it writes to CSV and reads in any tool."""
    return split_complex(ds).to_dataframe()
