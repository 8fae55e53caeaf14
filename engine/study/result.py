"""A study's results: one labelled dataset over a ``variant`` dimension, NetCDF and a tidy CSV table.

``StudyResult.to_xarray()`` has the dimensions ``variant``, ``side`` ("formula", "strip"), ``froude``,
``heading_deg`` and, where an output has them, ``wavelength_ratio`` (the coefficients' λ/L) and
``seastate``. Per variant it carries the parameters as given (coordinates, ``L/B`` as ``L_over_B``),
``status``, ``reason`` and ``notes`` (text), and the hull's figures (``hull_L``, ``hull_Cb``, ...).
Every variable has ``long_name`` and ``units``. A failed variant is NaN, with its reason.
"""

from __future__ import annotations

import csv
import io
import json

import numpy as np

from .outputs import SIDES, all_variables
from .run_one import FAILED, OK
from .spec import PARAMETER_UNITS, parameter_key
from .variants import PARTICULAR_UNITS


class StudyResult:
    """The result of :func:`engine.run_study` (see the module docstring)."""

    def __init__(self, spec, variants, results: dict, *, resumed=0, computed=0, seconds=0.0, notes=()):
        self.spec = spec
        self.variants = list(variants)
        self.results = [results.get(v.index) for v in self.variants]
        self.resumed, self.computed, self.seconds = int(resumed), int(computed), float(seconds)
        self.notes = list(notes)

    def __len__(self) -> int:
        return len(self.variants)

    @property
    def failures(self) -> list:
        """(variant index, reason) of every variant that gave nothing."""
        return [(v.index, r.reason if r else "not run") for v, r in zip(self.variants, self.results)
                if r is None or r.status == FAILED]

    @property
    def status(self) -> list:
        return [r.status if r else "not run" for r in self.results]

    def values(self, name: str) -> np.ndarray:
        """(n_variant, ...) of output variable ``name``, NaN for the variants that gave nothing."""
        dims, shape, _, _ = all_variables(self.spec)[name]
        out = np.full((len(self),) + tuple(shape), np.nan)
        for i, r in enumerate(self.results):
            if r is not None and name in r.values:
                out[i] = r.values[name]
        return out

    def parameter(self, name: str) -> np.ndarray:
        """(n_variant,) of a parameter as given (``'Cb'``, ``'L/B'``)."""
        return np.array([v.get(name, np.nan) for v in self.variants], float)

    def hull_value(self, name: str) -> np.ndarray:
        """(n_variant,) of a figure of each variant's hull (variants.PARTICULAR_UNITS), NaN where it failed."""
        return np.array([r.particulars.get(name, np.nan) if r else np.nan for r in self.results], float)

    def hull(self, index: int):
        """The hull of variant ``index``, built again (what 'open this variant' shows)."""
        from .variants import build_hull

        return build_hull(self.spec, self.variants[index])

    def to_xarray(self):
        """The labelled dataset (see the module docstring)."""
        import xarray as xr

        spec = self.spec
        c = spec.conditions
        n = len(self)
        coords = {"variant": ("variant", np.arange(n), {"long_name": "Variant index", "units": "-"}),
                  "side": ("side", list(SIDES), {"long_name": "Formula (seed 000) or strip (seed 001) side",
                                                 "units": "-"}),
                  "froude": ("froude", np.asarray(c.froude, float), {"long_name": "Froude number U/√(gL)", "units": "-"}),
                  "heading_deg": ("heading_deg", np.asarray(c.headings_deg, float),
                                  {"long_name": "Wave heading β (180° head seas)", "units": "deg"})}
        for name in spec.variants.names:
            coords[parameter_key(name)] = ("variant", self.parameter(name),
                                           {"long_name": f"Parameter {name} as given", "units": PARAMETER_UNITS[name]})
        data = {}
        for name, (dims, _shape, long_name, units) in all_variables(spec).items():
            data[name] = (("variant",) + tuple(dims), self.values(name), {"long_name": long_name, "units": units})
            if "wavelength_ratio" in dims and "wavelength_ratio" not in coords:
                wl = sorted(set(spec.output("coefficients").wavelength_ratios))
                coords["wavelength_ratio"] = ("wavelength_ratio", np.asarray(wl, float),
                                              {"long_name": "Wavelength over ship length λ/L of the coefficients",
                                               "units": "-"})
            if "seastate" in dims and "seastate" not in coords:
                ss = spec.output("seastate")
                coords["seastate"] = ("seastate", np.arange(len(ss.Hs_m)), {"long_name": "Sea state index", "units": "-"})
                coords["Hs"] = ("seastate", np.asarray(ss.Hs_m, float), {"long_name": "Significant wave height", "units": "m"})
                per = "Tp" if ss.Tp_s is not None else "T1"
                coords[per] = ("seastate", np.asarray(ss.periods, float),
                               {"long_name": "Peak period" if per == "Tp" else "Mean period T1", "units": "s"})
        for k, u in PARTICULAR_UNITS.items():
            data[f"hull_{parameter_key(k)}"] = ("variant", self.hull_value(k),
                                                {"long_name": f"Variant hull's {k}", "units": u})
        text = {"status": ("Variant status ('ok', 'failed', 'not run')", self.status),
                "reason": ("Why the variant (or one side of it) failed", [r.reason if r else "" for r in self.results]),
                "notes": ("The variant's notes and warnings", ["\n".join(r.notes) if r else "" for r in self.results]),
                "worker": ("Where the variant ran (host:pid)", [r.worker if r else "" for r in self.results])}
        for k, (ln, vals) in text.items():
            data[k] = ("variant", np.array(vals, dtype=str), {"long_name": ln, "units": "-"})
        data["seconds"] = ("variant", np.array([r.seconds if r else np.nan for r in self.results]),
                           {"long_name": "Compute time of the variant", "units": "s"})
        ds = xr.Dataset(data, coords=coords)
        ds.attrs.update({"result": "design-space study (engine.study)", "name": spec.name,
                         "spec": spec.to_json(), "fingerprint": spec.fingerprint(),
                         "parameters": [parameter_key(k) for k in spec.variants.names],
                         "methods": list(spec.methods), "resumed": self.resumed, "computed": self.computed,
                         "failures": [f"variant {i}: {r}" for i, r in self.failures], "notes": list(self.notes),
                         "convention": "SI; amplitudes per unit wave amplitude; forces and motions about G; "
                                       "β = 180° head seas; docs/study.md"})
        return ds

    def to_netcdf(self, path) -> None:
        """Write :meth:`to_xarray` to NetCDF (engine/dataset.py's writer: NetCDF-3, atomic)."""
        from ..dataset import write_netcdf

        write_netcdf(self.to_xarray(), path)

    def rows(self):
        """The tidy table: one row per (variant, quantity, side, condition[, λ/L][, sea state]) value."""
        spec = self.spec
        c = spec.conditions
        params = spec.variants.names
        head = ["variant", "status"] + [parameter_key(p) for p in params] + [
            "quantity", "side", "froude", "heading_deg", "wavelength_ratio", "seastate", "value", "units"]
        yield head
        wl = sorted(set(spec.output("coefficients").wavelength_ratios)) if spec.output("coefficients") else []
        variables = all_variables(spec)
        for i, (v, r) in enumerate(zip(self.variants, self.results)):
            lead = [v.index, r.status if r else "not run"] + [v.get(p) for p in params]
            for name, (dims, shape, _ln, units) in variables.items():
                vals = self.values(name)[i]
                for idx in np.ndindex(*shape):
                    at = dict(zip(dims, idx))
                    row = [name, SIDES[at["side"]] if "side" in at else "",
                           c.froude[at["froude"]] if "froude" in at else "",
                           c.headings_deg[at["heading_deg"]] if "heading_deg" in at else "",
                           wl[at["wavelength_ratio"]] if "wavelength_ratio" in at else "",
                           at.get("seastate", ""), _num(vals[idx]), units]
                    yield lead + row

    def to_csv(self, path=None) -> str | None:
        """Write the tidy table as CSV (atomically) to ``path``, or return its text when ``path`` is None."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        for row in self.rows():
            w.writerow(row)
        if path is None:
            return buf.getvalue()
        from ..report.atomic import atomic_write_text

        atomic_write_text(path, buf.getvalue(), "path")
        return None

    def summary(self) -> str:
        """A one-line account: variants ok, failed, resumed, computed, time."""
        ok = sum(1 for r in self.results if r is not None and r.status == OK)
        return (f"{len(self)} variant(s): {ok} ok, {len(self.failures)} failed; {self.resumed} resumed, "
                f"{self.computed} computed in {self.seconds:.1f} s")

    def to_json_table(self) -> str:
        """The variant table (parameters, status, reason, hull figures) as JSON text."""
        return json.dumps([{"variant": v.index, **dict(v.parameters), "status": s, "reason": r.reason if r else ""}
                           for v, r, s in zip(self.variants, self.results, self.status)], ensure_ascii=False)


def _num(x):
    x = float(x)
    return "" if np.isnan(x) else repr(x)
