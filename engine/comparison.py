"""Formula vs strip for one hull and its conditions: every quantity from both sides with the deviation.

``compare(hull, conditions)`` runs (or takes) ``engine.solve_formulas`` on ``hull.particulars`` and
``engine.solve_strip`` on the hull, pairs the quantities of seed 000 with the strip ones (engine
convention, about G, per unit wave amplitude) and reports deviations in seed 000's non-dimensional
forms, the way its Figs. 2.5, 3.4, 4.1 and 4.2 compare the formulas with a panel code.
The strip scattering force is exciting − Froude-Krylov (EXACT method unless ``method`` says otherwise).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from .errors import InputError, RangeWarning
from .variables import nondim_factor

# name -> (seed 000 non-dimensional form, how to scale): quantities compared on both sides
_QUANTITIES = ("A33", "A55", "B33", "B55", "E3S", "E5S", "E3FK", "E5FK", "E3S_beam", "rao_heave", "rao_pitch",
               "added_resistance")
NONDIM_LABELS = {
    "A33": "K·A33/(ρBL)", "A55": "K·A55/(ρBL³)", "B33": "K·B33/(ρBLω_e)", "B55": "K·B55/(ρBL³ω_e)",
    "E3S": "E3S/(ρgζ_aBL)", "E5S": "E5S/(ρgζ_aBL²)", "E3FK": "E3FK/(ρgζ_aBL)", "E5FK": "E5FK/(ρgζ_aBL²)",
    "E3S_beam": "E3S/(ρgζ_aBL) (4.15) fed by strip A33, B33 vs strip E3S",
    "rao_heave": "X3/ζ_a", "rao_pitch": "X5/(k0ζ_a)", "added_resistance": "R_AW/(ρgζ_a²B²/L)",
}

# The deviation bands, |formula − strip|/|strip| as a fraction: green up to the first, amber up to the second,
# red beyond. The one definition the GUI's comparison table (gui/widgets.py, through gui/bridge.py) and the
# Excel report's colours and legends (engine/report/excel.py) read.
DEVIATION_BANDS = (0.10, 0.30)


def deviation_band(dev) -> str:
    """'green', 'amber' or 'red' for a deviation ``dev`` (a fraction, either sign); 'unknown' for NaN or None."""
    if dev is None or not math.isfinite(dev):
        return "unknown"
    green, amber = DEVIATION_BANDS
    a = abs(dev)
    return "green" if a <= green else "amber" if a <= amber else "red"


def deviation_legend() -> str:
    """The bands in words, e.g. 'green within ±10 %, amber ±10-30 %, red beyond'."""
    green, amber = (f"{100 * b:g}" for b in DEVIATION_BANDS)
    return f"green within ±{green} %, amber ±{green}-{amber} %, red beyond"


@dataclass(frozen=True)
class Quantity:
    """One quantity from both sides: SI values (engine convention) and seed 000's non-dimensional form."""

    name: str
    unit: str
    formula: np.ndarray
    strip: np.ndarray
    formula_nd: np.ndarray
    strip_nd: np.ndarray
    nondim_label: str

    @property
    def deviation(self) -> np.ndarray:
        """formula − strip (SI)."""
        return self.formula - self.strip

    @property
    def deviation_nd(self) -> np.ndarray:
        """formula − strip in seed 000's non-dimensional form."""
        return self.formula_nd - self.strip_nd

    def rms(self, mask=None) -> float:
        """RMS of the non-dimensional deviation (|·| for complex) over the grid (or ``mask``), NaN skipped."""
        dev = np.abs(self.deviation_nd)
        if mask is not None:
            dev = dev[np.broadcast_to(mask, dev.shape)]
        dev = dev[np.isfinite(dev)]
        return float(np.sqrt(np.mean(dev**2))) if dev.size else math.nan

    def rms_relative(self, mask=None) -> float:
        """RMS deviation over the RMS strip magnitude (non-dimensional)."""
        s = np.abs(self.strip_nd)
        if mask is not None:
            s = s[np.broadcast_to(mask, s.shape)]
        s = s[np.isfinite(s)]
        ref = float(np.sqrt(np.mean(s**2))) if s.size else math.nan
        return self.rms(mask) / ref if ref > 0 else math.nan


@dataclass(frozen=True)
class Comparison:
    """The result of :func:`compare`: ``quantities[name]`` for every name of ``names``."""

    hull_name: str
    conditions: object
    formulas: object
    strip: object
    quantities: dict
    method: str
    ar_method: str
    notes: list = field(default_factory=list)

    @property
    def names(self):
        """The quantity names, in table order."""
        return tuple(self.quantities)

    def __getitem__(self, name) -> Quantity:
        try:
            return self.quantities[name]
        except KeyError:
            raise InputError.single("name", name, "one of " + ", ".join(self.quantities)) from None

    def rms(self) -> dict:
        """{name: RMS non-dimensional deviation over the whole grid}."""
        return {n: q.rms() for n, q in self.quantities.items()}

    def __repr__(self) -> str:
        """A few lines: the hull, the grid and the RMS deviations (the arrays: ``quantities``, ``to_markdown()``)."""
        from .formulas.empirical import METHOD_NAMES

        c = self.conditions
        ar = METHOD_NAMES.get(self.ar_method, self.ar_method)

        def span(values, fmt):
            v = np.atleast_1d(np.asarray(values, float))
            return fmt(v[0]) if v.size == 1 else f"{fmt(v.min())}-{fmt(v.max())}"

        fn, beta, wl = (np.atleast_1d(np.asarray(a, float)) for a in (c.froude, c.headings_deg, c.wavelength_ratios))
        rms = [f"{n} {q.rms():.3g}" for n, q in self.quantities.items()]
        lines = [f"Comparison of {self.hull_name}: formula vs strip ({self.method.upper()} exciting forces; added "
                 f"resistance {ar} vs strip, free body)",
                 f"  grid: {fn.size} Fn ({span(fn, '{:g}'.format)}) × {beta.size} β ({span(beta, '{:g}°'.format)}) × "
                 f"{wl.size} λ/L ({span(wl, '{:g}'.format)})",
                 "  RMS deviation, formula − strip in seed 000's non-dimensional forms:"]
        for i in range(0, len(rms), 6):
            lines.append("    " + ", ".join(rms[i:i + 6]))
        lines.append(f"  {len(self.notes)} note(s) in .notes; a table: .to_markdown(); one quantity: ['A33']")
        return "\n".join(lines)

    def table(self, names=("A33", "A55", "B33", "B55", "E3S", "E5S"), speed=0, heading=0):
        """Rows (λ/L, name, formula, strip, formula − strip) in SI at one speed and heading index."""
        rows = []
        for iw, lam in enumerate(self.conditions.wavelength_ratios):
            for n in names:
                q = self.quantities[n]
                f, s = q.formula[speed, heading, iw], q.strip[speed, heading, iw]
                rows.append((float(lam), n, f, s, f - s))
        return rows

    def to_markdown(self, names=("A33", "A55", "B33", "B55", "E3S", "E5S"), speed=0, heading=0) -> str:
        """A markdown table, one line per wavelength, formula | strip per quantity (SI, engine convention)."""
        fn = self.conditions.froude[speed]
        beta = self.conditions.headings_deg[heading]
        head = "| λ/L | " + " | ".join(f"{n} formula | {n} strip" for n in names) + " |"
        sep = "|" + "---|" * (1 + 2 * len(names))
        lines = [f"{self.hull_name}, Fn {fn:g}, β {beta:g}° (SI, engine convention, about G)", "", head, sep]

        def fmt(v):
            if np.iscomplexobj(v):
                return f"{v.real:.4g}{v.imag:+.4g}i"
            return f"{float(v):.4g}"

        for iw, lam in enumerate(self.conditions.wavelength_ratios):
            cells = []
            for n in names:
                q = self.quantities[n]
                cells += [fmt(q.formula[speed, heading, iw]), fmt(q.strip[speed, heading, iw])]
            lines.append(f"| {lam:g} | " + " | ".join(cells) + " |")
        return "\n".join(lines)


# name -> how each side reads it (SI, engine convention, about G); compare() and the report's
# "Formula vs strip" sheets both pair the two sides through these, so they cannot drift apart.
_STRIP_GET = {
    "A33": lambda s, m: s.added_mass[..., 2, 2], "A55": lambda s, m: s.added_mass[..., 4, 4],
    "B33": lambda s, m: s.damping[..., 2, 2], "B55": lambda s, m: s.damping[..., 4, 4],
    # scattering = total exciting − Froude-Krylov (seed 001 (69))
    "E3S": lambda s, m: s.exciting(m)[..., 2] - s.froude_krylov[..., 2],
    "E5S": lambda s, m: s.exciting(m)[..., 4] - s.froude_krylov[..., 4],
    "E3FK": lambda s, m: s.froude_krylov[..., 2], "E5FK": lambda s, m: s.froude_krylov[..., 4],
    "rao_heave": lambda s, m: s.rao(m)[..., 2], "rao_pitch": lambda s, m: s.rao(m)[..., 4],
    # the free body's, moving with that method's RAOs; STF has no steady force of its own: EXACT
    "added_resistance": lambda s, m: s.added_resistance(m if m in ("exact", "nsm") else "exact", "free"),
}


def formula_value(formulas, name, ar_method="liu2020") -> np.ndarray:
    """The formula side of quantity ``name`` (a FormulaResult attribute, or its added resistance by ``ar_method``)."""
    if name == "added_resistance":
        return np.asarray(formulas.added_resistance(ar_method))
    return np.asarray(getattr(formulas, name))


def strip_value(strip, name, method="exact") -> np.ndarray:
    """The strip side paired with the formula's ``name``, exciting forces and motions by ``method``."""
    return np.asarray(_STRIP_GET[name](strip, method))


def plain_scale(name, *, L, B, rho, g, k0):
    """Non-dimensional factor of the quantities scaled without the formula's K: X3/ζ_a, X5/(k0ζ_a),
    R_AW/(ρgζ_a²B²/L) (engine.variables.nondim_factor). ``k0`` broadcasts against the grid."""
    key = {"rao_heave": "T", "rao_pitch": "R", "added_resistance": "R'"}[name]
    return nondim_factor(key, L=L, B=B, rho=rho, g=g, k0=k0)


def compare(hull, conditions, strip=None, formulas=None, *, method="exact", ar_method="liu2020",
            options=None, rho=None, g=None) -> Comparison:
    """Formula vs strip for ``hull`` over ``conditions``: every quantity from both sides with the deviation.

    Parameters
    ----------
    hull : engine.Hull or engine.Particulars
        The hull; bare particulars get a synthesised hull for the strip side (engine.hull_from_particulars).
    conditions : engine.Conditions
        Speeds × headings × wavelengths.
    strip, formulas : StripResult, FormulaResult, optional
        Results already computed for the same hull and conditions; solved here when None.
    method : {"exact", "nsm", "stf"}
        The strip exciting-force method (the added resistance: EXACT for STF, which has none of its own).
    ar_method : {"stawave2", "liu2020"}
        The formula side's empirical added resistance, against the strip's free-body one.
    options : engine.StripOptions, optional
        For the strip run made here.
    rho, g : float, optional
        Water density (kg/m³) and gravity (m/s²); None means the hull's and engine.constants'.

    Returns
    -------
    Comparison
        ``quantities[name]`` for A33, A55, B33, B55, E3S, E5S, E3FK, E5FK, E3S_beam, rao_heave, rao_pitch,
        added_resistance: SI values of both sides and seed 000's non-dimensional forms.

    Raises
    ------
    engine.InputError
        A hull of the wrong type, or a strip result on another grid.

    Notes
    -----
    RangeWarnings of the formula side are collected in ``notes`` (not re-raised), so a comparison outside
    the fitted ranges still completes. The strip scattering force is exciting − Froude-Krylov
    (seed 001 (69)); the non-dimensional forms are engine.variables' (seed 000 Figs. 2.5, 3.4, 4.1, 4.2).

    Examples
    --------
    >>> import warnings
    >>> from seasheet import engine
    >>> hull = engine.example_hull("modified-wigley").with_sections(20)
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", engine.RangeWarning)
    ...     cmp = engine.compare(hull, engine.Conditions(froude=0.2, headings_deg=180, wavelength_ratios=1.0),
    ...                          options=engine.StripOptions(n_panels=10))
    >>> cmp["A33"].strip.shape
    (1, 1, 1)
    """
    from . import solve_formulas  # lazy: engine's public map
    from .model import Particulars

    notes = []
    if isinstance(hull, Particulars):
        from . import hull_from_particulars

        hull = hull_from_particulars(hull, rho=rho)
        notes.append("strip side: hull synthesised from the particulars (engine.hull_from_particulars; "
                     "docs/hulls.md), since strip theory needs geometry")
    elif not (hasattr(hull, "particulars") and hasattr(hull, "panels")):
        raise InputError.single("hull", type(hull).__name__,
                                "an engine.Hull, or engine.Particulars (a hull is then synthesised)")
    rho = hull.rho if rho is None else rho
    if formulas is None:
        with warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always", RangeWarning)
            formulas = solve_formulas(hull.particulars, conditions, rho=rho, g=g)
        notes += [str(w.message) for w in rec if issubclass(w.category, RangeWarning)]
    if strip is None:
        from . import solve_strip

        strip = solve_strip(hull, conditions, options=options, rho=rho, g=g)
    if tuple(np.shape(strip.omega_e)) != tuple(formulas.omega_e.shape):
        raise InputError.single("strip", np.shape(strip.omega_e), f"a result on the grid {formulas.omega_e.shape}")
    p = formulas.particulars
    rho, gg, L, B = formulas.rho, formulas.g, p.L, p.B
    paired = [n for n in _STRIP_GET if n != "added_resistance"]  # added resistance below, with its warnings
    s = {n: strip_value(strip, n, method) for n in paired}
    f = {n: formula_value(formulas, n) for n in paired}
    k0 = (formulas.omega**2 / gg)[None, None, :]
    scale = {n: formulas.nondim_scale(n) for n in ("A33", "A55", "B33", "B55", "E3S", "E5S", "E3FK", "E5FK",
                                                    "E3S_beam")}
    scale.update({n: plain_scale(n, L=L, B=B, rho=rho, g=gg, k0=k0)
                  for n in ("rao_heave", "rao_pitch", "added_resistance")})
    # (4.15) fed by the strip KA33, KB33 (seed 000's scales) against the strip E3S: seed 000 Fig. 4.3 (beam seas)
    from .formulas.result import engine_phase
    from .formulas.scattering import scattering_beam_sea

    beta = np.deg2rad(np.asarray(conditions.headings_deg, float))[None, :, None]
    s_beam = scattering_beam_sea(k0, s["A33"] * scale["A33"], s["B33"] * scale["B33"], B, p.d,
                                 p.Cb / p.Cw) / scale["E3S_beam"] * engine_phase(k0, p.LCG, beta)
    f["E3S_beam"], s["E3S_beam"] = s_beam, s["E3S"]
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always", RangeWarning)
        f["added_resistance"] = formula_value(formulas, "added_resistance", ar_method)
    notes += [str(w.message) for w in rec if issubclass(w.category, RangeWarning)]
    s["added_resistance"] = strip_value(strip, "added_resistance", method)
    units = {n: formulas.labels.get(n, ("", ""))[1] for n in _QUANTITIES}
    units["E3S_beam"] = "N/m"
    quantities = {}
    with np.errstate(divide="ignore", invalid="ignore"):
        for n in _QUANTITIES:
            fv, sv = np.asarray(f[n]), np.asarray(s[n])
            quantities[n] = Quantity(n, units[n], fv, sv, fv * scale[n], sv * scale[n], NONDIM_LABELS[n])
    notes += [f"strip: {m}" for m in getattr(strip, "notes", [])]
    name = getattr(hull, "name", "hull")
    return Comparison(name, conditions, formulas, strip, quantities, method, ar_method, notes)
