"""Small immutable input records.

Each field carries its unit and a one-line description in ``metadata`` (``unit``, ``doc``); the GUI
uses the description as the tooltip and the unit in table headers (see :func:`field_info`).
Validation collects every problem and raises :class:`engine.InputError` naming each field.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable
from dataclasses import dataclass, field, fields
from typing import NamedTuple

import numpy as np

from .errors import Problems
from .limits import check_axis_counts


def _f(unit: str, doc: str, default=None, **kw):
    """A dataclass field with its unit and description."""
    md = {"unit": unit, "doc": doc}
    if default is None and "default_factory" not in kw:
        return field(metadata=md, **kw)
    if "default_factory" in kw:
        return field(metadata=md, **kw)
    return field(default=default, metadata=md, **kw)


def field_info(record_type) -> dict[str, tuple[str, str]]:
    """Units and one-line descriptions of a record type's fields.

    Parameters
    ----------
    record_type : type
        A dataclass of this module (:class:`Particulars`, :class:`Conditions`, :class:`StripOptions`)
        or another record built with the same field helper (``engine.Hydrostatics``).

    Returns
    -------
    dict of str to (str, str)
        ``{field name: (unit, description)}`` in field order; the unit is ``"-"`` for a pure number and
        ``""`` for a field without metadata. The GUI shows the description as the tooltip and the unit
        in table headers.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.field_info(engine.Particulars)["L"]
    ('m', 'Length between perpendiculars L_pp')
    """
    return {f.name: (f.metadata.get("unit", ""), f.metadata.get("doc", "")) for f in fields(record_type)}


_NUMBERS = "a real number or an iterable of real numbers (not a boolean, text or complex)"


def _is_real(v) -> bool:
    """A real number that is not a boolean (numpy scalars included)."""
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _flatten(values, name: str, p: Problems, out: list, depth: int = 0) -> None:
    """Append the real numbers of ``values`` (a number or nested iterables) to ``out``; else add problems."""
    if isinstance(values, np.ndarray) and values.dtype.kind in "iuf":
        out.extend(float(v) for v in values.ravel())
        return
    if isinstance(values, np.ndarray) and values.ndim == 0:
        values = values.item()
    if _is_real(values):
        try:
            out.append(float(values))
        except (OverflowError, ValueError, TypeError):  # an int beyond float range, say
            p.add(name, values, _NUMBERS + " within float range")
        return
    if depth < 4 and not isinstance(values, (str, bytes, dict, np.ndarray)) and isinstance(values, Iterable):
        try:
            items = list(values)  # a generator is read once, here
        except Exception as exc:  # an iterator that fails while read
            p.add(name, repr(values), f"{_NUMBERS}; reading it failed: {exc}")
            return
        for v in items:
            _flatten(v, name, p, out, depth + 1)
        return
    if isinstance(values, np.ndarray):  # bool, complex, object or text arrays: element by element
        for v in values.ravel():
            _flatten(v, name, p, out, depth + 1)
        return
    p.add(name, values, _NUMBERS)


def _as_tuple(values, name: str, p: Problems) -> tuple[float, ...] | None:
    """The numbers of ``values`` as a tuple of floats, or None (problems added) when any is not a number."""
    out: list[float] = []
    n = len(p.items)
    _flatten(values, name, p, out)
    return None if len(p.items) > n else tuple(out)


@dataclass(frozen=True)
class Particulars:
    """Principal particulars and mass properties (seed 000's inputs plus what motions need).

    A frozen record; :meth:`validate` checks it. Axes are seed 001's: x forward from midship, z down
    from the waterline. Each field's unit and description are also in :func:`field_info`.

    Parameters
    ----------
    L : float
        Length between perpendiculars L_pp, m.
    B : float
        Moulded breadth at the waterline, m.
    d : float
        Draught (level keel), m.
    Cb : float
        Block coefficient ∇/(L B d), -.
    Cw : float
        Waterplane-area coefficient A_W/(L B), -.
    Cm : float, default 0.98
        Midship-section coefficient A_M/(B d), -.
    xf : float, default 0.0
        LCF − LCG, positive forward (seed 000's x_f), m.
    KG : float, default nan
        Height of G above the keel, m.
    OG : float, default nan
        Depth of G below the waterline (d − KG), m.
    LCG : float, default 0.0
        Longitudinal position of G from midship, positive forward, m.
    GM : float, default nan
        Transverse metacentric height, m.
    GML : float, default nan
        Longitudinal metacentric height, m.
    kxx, kyy, kzz : float, default nan
        Roll, pitch and yaw radii of gyration about G, m (NaN: unset).

    Notes
    -----
    Seed 000's closed forms read L, B, d, Cb, Cw and x_f (its section 2); the mass properties are what
    the RAOs need. NaN marks a value not given; ``engine.Hull`` fills such defaults and notes them.

    Examples
    --------
    >>> from seasheet import engine
    >>> p = engine.Particulars(L=175.0, B=25.4, d=9.5, Cb=0.572, Cw=0.706).validate()
    >>> p.Cm
    0.98
    """

    L: float = _f("m", "Length between perpendiculars L_pp")
    B: float = _f("m", "Moulded breadth at the waterline")
    d: float = _f("m", "Draught (level keel)")
    Cb: float = _f("-", "Block coefficient ∇/(L B d)")
    Cw: float = _f("-", "Waterplane-area coefficient A_W/(L B)")
    Cm: float = _f("-", "Midship-section coefficient A_M/(B d)", 0.98)
    xf: float = _f("m", "LCF − LCG, positive forward (seed 000's x_f)", 0.0)
    KG: float = _f("m", "Height of G above the keel", math.nan)
    OG: float = _f("m", "Depth of G below the waterline (d − KG)", math.nan)
    LCG: float = _f("m", "Longitudinal position of G from midship, positive forward", 0.0)
    GM: float = _f("m", "Transverse metacentric height", math.nan)
    GML: float = _f("m", "Longitudinal metacentric height", math.nan)
    kxx: float = _f("m", "Roll radius of gyration about G", math.nan)
    kyy: float = _f("m", "Pitch radius of gyration about G", math.nan)
    kzz: float = _f("m", "Yaw radius of gyration about G", math.nan)

    def validate(self) -> Particulars:
        """Check every field and report all problems together.

        Returns
        -------
        Particulars
            ``self``, when every field is valid (so ``Particulars(...).validate()`` chains).

        Raises
        ------
        engine.InputError
            Listing every problem found (field, value, what is allowed): lengths that are not finite
            and > 0, coefficients outside (0, 1], Cw < Cb, |xf| > L/2, radii of gyration ≤ 0.
        """
        p = Problems()
        ok = set()  # fields that passed: a rule across fields runs only on valid ones (one cause, one error)
        for name in ("L", "B", "d"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                p.add(name, v, "a finite length > 0 m")
            else:
                ok.add(name)
        for name in ("Cb", "Cw", "Cm"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and 0 < v <= 1):
                p.add(name, v, "a coefficient in (0, 1]")
            else:
                ok.add(name)
        if {"Cb", "Cw"} <= ok and self.Cw < self.Cb:
            p.add("Cw", self.Cw, f"Cw ≥ Cb (= {self.Cb}): the waterplane is at least as full as the block")
        if not math.isfinite(self.xf):
            p.add("xf", self.xf, "a finite distance in m")
        elif "L" in ok and abs(self.xf) > 0.5 * self.L:
            p.add("xf", self.xf, f"|xf| ≤ L/2 = {0.5 * self.L} m")
        for name in ("kxx", "kyy", "kzz"):
            v = getattr(self, name)
            if not math.isnan(v) and not (math.isfinite(v) and v > 0):
                p.add(name, v, "a radius of gyration > 0 m (or unset)")
        p.raise_if_any()
        return self

    def as_dict(self) -> dict[str, float]:
        """{field name: value} of every field."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class Conditions:
    """The sweep: speeds × headings × wavelengths (scalars accepted).

    Every result has the leading dimensions ``shape`` = (n_speed, n_heading, n_wavelength), in the
    order given here. Each argument is a number or an iterable of numbers (a numpy array, a list, a
    generator read once); it is stored as a tuple of floats.

    Parameters
    ----------
    froude : float or iterable of float, default (0.0,)
        Froude numbers Fn = U/√(g L), -, each in [0, 1].
    headings_deg : float or iterable of float, default (180.0,)
        Wave headings β, deg, each in [-360, 360]: 180 head seas, 90 waves from port travelling to
        starboard, 0 following seas.
    wavelength_ratios : float or iterable of float, default (1.0,)
        Wavelength over ship length λ/L, -, each > 0.

    Raises
    ------
    engine.InputError
        Naming every field that holds something other than real numbers (booleans, text, complex), is
        empty, or has a value out of its range.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.Conditions(froude=0.15, headings_deg=[180, 135], wavelength_ratios=[0.8, 1.2, 1.6]).shape
    (1, 2, 3)
    """

    froude: tuple = _f("-", "Froude numbers Fn = U/√(g L)", default_factory=lambda: (0.0,))
    headings_deg: tuple = _f("deg", "Wave headings β: 180 head seas, 90 waves from port", default_factory=lambda: (180.0,))
    wavelength_ratios: tuple = _f("-", "Wavelength over ship length λ/L", default_factory=lambda: (1.0,))

    def __post_init__(self):
        p = Problems()
        for name in ("froude", "headings_deg", "wavelength_ratios"):
            vals = _as_tuple(getattr(self, name), name, p)
            object.__setattr__(self, name, () if vals is None else vals)  # None: not numbers, problem added
        bad = {pr.field for pr in p.items}  # fields already reported are not range-checked
        check_axis_counts({"froude": len(self.froude), "headings_deg": len(self.headings_deg),
                           "wavelength_ratios": len(self.wavelength_ratios)}, p)
        if not self.froude and "froude" not in bad:
            p.add("froude", self.froude, "at least one Froude number")
        for v in self.froude:
            if not (math.isfinite(v) and 0.0 <= v <= 1.0):
                p.add("froude", v, "a Froude number in [0, 1]")
        if not self.headings_deg and "headings_deg" not in bad:
            p.add("headings_deg", self.headings_deg, "at least one heading")
        for v in self.headings_deg:
            if not (math.isfinite(v) and -360.0 <= v <= 360.0):
                p.add("headings_deg", v, "a heading in degrees within [-360, 360]")
        if not self.wavelength_ratios and "wavelength_ratios" not in bad:
            p.add("wavelength_ratios", self.wavelength_ratios, "at least one λ/L")
        for v in self.wavelength_ratios:
            if not (math.isfinite(v) and v > 0):
                p.add("wavelength_ratios", v, "a wavelength ratio λ/L > 0")
        p.raise_if_any()

    @property
    def shape(self) -> tuple[int, int, int]:
        """(n_speed, n_heading, n_wavelength): the leading dimensions of every result."""
        return len(self.froude), len(self.headings_deg), len(self.wavelength_ratios)


END_TERMS = ("include", "closed", "seed")  # StripOptions.end_terms (docs/strip.md "Ends")


@dataclass(frozen=True)
class StripOptions:
    """Numerical options of the strip run (the number of sections belongs to the hull).

    Parameters
    ----------
    n_panels : int, default 30
        Panels per half section, keel to waterline, from 4 to 400.
    panel_spacing : {'uniform', 'cosine'}, default 'uniform'
        Panel spacing on the section contour.
    section_spacing : {'uniform', 'cosine'}, default 'uniform'
        Section spacing along the length: ``'cosine'`` re-spaces the hull's sections; ``'uniform'``
        keeps the hull's own (``Hull.with_sections`` sets them).
    irregular_frequencies : {'remove', 'keep'}, default 'remove'
        ``'remove'`` adds interior free-surface points to suppress the irregular frequencies of the 2D
        problems; ``'keep'`` solves the plain integral equation.
    roll_damping_ratio : float, default 0.0
        Linear viscous roll damping as a fraction of critical damping, in [0, 1) (0: off).
    end_terms : {'include', 'closed', 'seed'}, default 'include'
        Hull ends: ``'include'`` adds end-wall and transom terms where an end is immersed;
        ``'closed'`` also closes symmetric hulls with zero-area ends; ``'seed'`` gives seed 001's
        closed-end sums exactly (docs/strip.md, "Ends").
    roll_damping : {'none', 'ikeda', 'simplified'} or float, default 'none'
        Viscous roll damping (docs/roll.md): ``'ikeda'`` Ikeda's components from the hull's sections and
        bilge keels, ``'simplified'`` the simplified Ikeda method from the particulars, both added to the
        strip's own wave damping; a number is a fraction of critical (as ``roll_damping_ratio``, which it
        sets). The user-facing runs (GUI, CLI, report) default to ``'ikeda'``.
    roll_amplitude_deg : float, default 10.0
        Roll amplitude the viscous damping is linearised at, deg, in (0, 90) (the starting amplitude when
        ``wave_amplitude_m`` > 0).
    wave_amplitude_m : float, default 0.0
        Regular-wave amplitude, m: > 0 iterates each condition's roll amplitude to consistency with its
        RAO in waves of this amplitude; 0 linearises at ``roll_amplitude_deg``.
    frequency_grid : int, default 0
        0: the 2D sections are solved at every encounter frequency of the run (direct). N (8 to 2000):
        they are solved at N encounter wavenumbers evenly spaced in log K over the run's range and
        interpolated (cubic in log K) to every condition, as PDStrip does: faster for dense grids, with
        the small error measured in docs/strip.md ("Frequency grid"). A run with at most N distinct
        encounter frequencies is solved directly.

    Raises
    ------
    engine.InputError
        Naming every option out of its range or not one of its choices.
    """

    n_panels: int = _f("-", "Panels per half section, keel to waterline", 30)
    panel_spacing: str = _f("-", "Panel spacing on the contour: 'uniform' or 'cosine'", "uniform")
    section_spacing: str = _f("-", "Section spacing along the length: 'cosine' re-spaces the hull's sections; "
                              "'uniform' keeps the hull's own (Hull.with_sections sets them)", "uniform")
    irregular_frequencies: str = _f("-", "'remove' (extra interior free-surface points) or 'keep'", "remove")
    roll_damping_ratio: float = _f("-", "Linear viscous roll damping as a fraction of critical (0: off)", 0.0)
    end_terms: str = _f("-", "Hull ends: 'include' end walls and transom terms where an end is immersed; "
                        "'closed' also closes symmetric zero-area-ended hulls; 'seed': seed 001's sums", "include")
    roll_damping: str = _f("-", "Viscous roll damping: 'none', 'ikeda', 'simplified' or a fraction of critical", "none")
    roll_amplitude_deg: float = _f("deg", "Roll amplitude the viscous roll damping is linearised at", 10.0)
    wave_amplitude_m: float = _f("m", "Wave amplitude for the roll-damping iteration (0: at roll_amplitude_deg)", 0.0)
    frequency_grid: int = _f("-", "0: solve the sections at every encounter frequency (direct); N: at N frequencies, "
                             "interpolated in between (docs/strip.md, Frequency grid)", 0)

    def __post_init__(self):
        p = Problems()
        if not (isinstance(self.n_panels, (int, np.integer)) and 4 <= self.n_panels <= 400):
            p.add("n_panels", self.n_panels, "a whole number of panels from 4 to 400")
        if self.panel_spacing not in ("uniform", "cosine"):
            p.add("panel_spacing", self.panel_spacing, "'uniform' or 'cosine'")
        if self.section_spacing not in ("uniform", "cosine"):
            p.add("section_spacing", self.section_spacing, "'uniform' or 'cosine'")
        if self.irregular_frequencies not in ("remove", "keep"):
            p.add("irregular_frequencies", self.irregular_frequencies, "'remove' or 'keep'")
        if self.end_terms not in END_TERMS:
            p.add("end_terms", self.end_terms, "'include', 'closed' or 'seed'")
        r = self.roll_damping_ratio
        if not (isinstance(r, (int, float)) and math.isfinite(r) and 0.0 <= r < 1.0):
            p.add("roll_damping_ratio", r, "a fraction of critical damping in [0, 1)")
        from .roll.options import check_options

        check_options(self, p)  # roll_damping, roll_amplitude_deg, wave_amplitude_m (engine/roll/options.py)
        n = self.frequency_grid
        if not (isinstance(n, (int, np.integer)) and not isinstance(n, bool) and (n == 0 or 8 <= n <= 2000)):
            p.add("frequency_grid", n, "0 (direct, the default) or a whole number of grid frequencies from 8 to 2000")
        p.raise_if_any()


class Progress(NamedTuple):
    """What a long run reports between batches (the value its generator yields).

    Parameters
    ----------
    done : int
        Units of work finished so far.
    total : int
        Units of work in the whole run (``done == total`` at the end).
    stage : str
        What the run is doing, for a status line (``"2D sections"``, ``"done"``).
    """

    done: int
    total: int
    stage: str
