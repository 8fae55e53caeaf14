"""Limiting Hs and percentage operability over a scatter diagram (SEAWAY.md §4.3, eqs (38)-(42)).

1. For every period T_j of the scatter the responses are computed for Hs = 1 m with the scatter's
   spectrum shape (default: ITTC/Bretschneider in the scatter's period kind, as IACS Rec. 34 prescribes
   for its (Hs, Tz) table [U wording]) and the chosen spreading (default long-crested).
2. Linear scaling gives each criterion's limiting Hs: an RMS or significant value c: Hs = c/(k σ1) with
   k = 1, 2, 4 (38); a probability P of exceeding a depth: Hs = √(E1/(−ln P)) with E1 = depth²/(2 m0,1)
   (+ v_th²/(2 m2,1) for slamming) (39), (40); a rate N per hour: (41). The limiting Hs is the least of
   the criteria's (a criterion the side cannot evaluate, NaN, is left out and named in the notes).
3. Operability (42): OP = Σ p_ij 1[Hs_i ≤ Hs_lim(T_j)] / Σ p_ij, ``rule`` 'centre' (the cell centre Hs_i,
   SEAWAY.md's rule), or 'upper' (the cell's upper edge Hs_i + ΔHs/2 ≤ Hs_lim, more conservative).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from . import events
from .analysis import SeawayResult
from .criteria import CriteriaSet
from .responses import ResponseSet
from .scatter import ScatterDiagram
from .spectrum import Spectrum
from .spreading import Spreading, heading_weights
from .transfers import transfers_of

_K = {"rms": 1.0, "significant_amplitude": 2.0, "significant_double_amplitude": 4.0}


@dataclass(frozen=True, eq=False)
class OperabilityResult:
    """``percent`` (n_speed, n_heading); ``limiting_hs_m`` (n_speed, n_heading, n_T) the least over the
    criteria; ``criterion_hs_m`` (n_criteria, n_speed, n_heading, n_T); ``governing`` (n_speed, n_heading,
    n_T) the index of the criterion that sets the limit (−1 none)."""

    percent: np.ndarray
    limiting_hs_m: np.ndarray
    criterion_hs_m: np.ndarray
    governing: np.ndarray
    criteria: tuple
    scatter: ScatterDiagram
    froude: np.ndarray
    speed_m_s: np.ndarray
    headings_deg: np.ndarray
    side: str
    rule: str
    notes: tuple = field(default_factory=tuple)

    def __array__(self, dtype=None, copy=None):
        return np.asarray(self.percent, dtype=dtype)

    @property
    def overall_percent(self) -> np.ndarray:
        """(n_speed,) operability with every heading equally likely over the circle: the run's headings
        0…180° weighted by the mirrored circle's trapezoidal weights (SEAWAY.md §4.3 step 4)."""
        from .spreading import circle_weights, mirrored_headings

        ext, src, _ = mirrored_headings(self.headings_deg)
        w = circle_weights(ext)
        wh = np.bincount(src, weights=w, minlength=self.headings_deg.size)
        return (self.percent * wh[None, :]).sum(axis=1) / wh.sum()


def unit_spectra(scatter: ScatterDiagram, spectrum=None):
    """The Hs = 1 m spectra of the scatter's periods: a list of Spectrum (the shape of ``spectrum``,
    default ITTC/Bretschneider) with its ``scatter.period_kind`` period at each bin centre."""
    base = Spectrum.ittc(1.0, Tp=10.0) if spectrum is None else spectrum.scaled(1.0)
    return [base.with_period(t, scatter.period_kind) for t in scatter.periods_s]


def limiting_hs(rs: ResponseSet, criteria: CriteriaSet, spectra_t, W, v_th=None):
    """(n_criteria, n_speed, n_main, n_T) limiting Hs of each enabled criterion, m (module docstring)."""
    tr = rs.transfers
    S_t = np.stack([s.density(tr.omega) for s in spectra_t])  # (n_T, n_w)
    m = rs.moments_scatter(S_t, W)
    pts = {p.name: p for p in rs.points}
    out = []
    for c in criteria.enabled:
        lim = c.limit_si(tr.g)
        if c.is_event:
            kind, pname = c.response.split("@", 1)
            p = pts[pname]
            i = rs.index(f"relative_motion@{pname}")
            m0, m2 = m[0][i], m[2][i]
            depth = -p.z_m if kind == "deck_wetness" else p.z_m
            v = 0.0
            if kind == "slamming":
                v = events.ochi_threshold_velocity(tr.L, tr.g) if v_th is None else v_th
            E1 = events.exponent_unit(depth, m0, m2, v)
            hs = events.hs_limit_probability(E1, lim) if c.statistic == "probability" else \
                events.hs_limit_rate(E1, m0, m2, lim)
        else:
            i = rs.index(c.response)
            if c.statistic in _K:
                with np.errstate(divide="ignore", invalid="ignore"):
                    hs = lim / (_K[c.statistic] * np.sqrt(m[0][i]))
            elif c.statistic == "rate_per_hour":  # up-crossings of the level 'limit' (41): not a typical use
                raise InputError.single(f"criterion '{c.name}'.statistic", c.statistic,
                                        "rms or significant values for a response (rates are for events)")
            else:
                raise InputError.single(f"criterion '{c.name}'.statistic", c.statistic,
                                        "rms or significant values for a response (probabilities are for events)")
        out.append(np.where(np.isnan(hs), np.nan, np.maximum(hs, 0.0)))
    return np.stack(out) if out else np.full((0,) + rs.bad.shape[1:2] + (W.shape[0], S_t.shape[0]), np.nan)


def percent_operable(hs_lim_t, scatter: ScatterDiagram, rule="centre"):
    """OP (42) in %: hs_lim_t (…, n_T) against the scatter's cells."""
    if rule not in ("centre", "upper"):
        raise InputError.single("rule", rule, "'centre' (cell centre, SEAWAY.md (42)) or 'upper' (cell upper edge)")
    hs = scatter.hs_m + (0.5 * scatter.hs_step_m if rule == "upper" else 0.0)  # (n_H,)
    ok = hs[:, None] <= hs_lim_t[..., None, :]  # (…, n_H, n_T)
    return 100.0 * np.einsum("...ht,ht->...", ok.astype(float), scatter.counts) / scatter.total


def _roll_note(result) -> list:
    """Which roll linearisation the limiting Hs holds (a strip run with viscous roll damping only)."""
    info = getattr(result, "roll_linearisation", None)
    if isinstance(result, SeawayResult):
        if info is not None and info.mode == "stochastic":
            return [f"{info.describe()} in {result.spectrum.describe()}: those RAOs serve every cell (the limiting "
                    "Hs scales linearly; a linearisation per cell would not; docs/seaway.md)"]
        label = info.run_label if info is not None else None
    elif getattr(result, "roll_damping", None) is not None:
        from .roll_stochastic import run_label

        label = run_label(result)
    else:
        label = None
    if label is None or "no amplitude-dependent" in label:
        return []
    return [f"roll: the run's linearisation ({label}) for every cell (the limiting Hs scales linearly; "
            "docs/seaway.md)"]


def operability(result, scatter, criteria, *, spectrum=None, spreading=None, rule="centre", method="exact",
                ar_method="liu2020", n_omega=None) -> OperabilityResult:
    """Percentage operability per speed and heading (API.md "Seaway"; SEAWAY.md (38)-(42)).

    Parameters
    ----------
    result : engine.StripResult, engine.FormulaResult, Transfers or SeawayResult
        The run (a SeawayResult brings its transfers, points and spreading).
    scatter : engine.ScatterDiagram
        The (Hs, T) occurrences.
    criteria : engine.seaway.CriteriaSet
        The criteria and their points (:func:`engine.seaway.nordforsk_merchant` for the defaults).
    spectrum : engine.Spectrum, optional
        The shape for every cell (scaled to Hs 1 m and each period); ITTC/Bretschneider when None.
    spreading : Spreading, optional
        Long-crested when None.
    rule : {'centre', 'upper'}
        Cell-centre or upper-edge rule (module docstring).

    Returns
    -------
    OperabilityResult
        ``percent`` (n_speed, n_heading) and the limiting Hs per (speed, heading, period).
    """
    if not isinstance(scatter, ScatterDiagram):
        raise InputError.single("scatter", type(scatter).__name__, "an engine.ScatterDiagram")
    if not isinstance(criteria, CriteriaSet):
        raise InputError.single("criteria", type(criteria).__name__, "an engine.seaway.CriteriaSet")
    if isinstance(result, SeawayResult):
        tr = result.transfers
        spreading = result.spreading if spreading is None else spreading
        rs = result.responses
        if {p.name for p in criteria.points} - set(result.points):
            rs = ResponseSet.build(tr, criteria.points)
    else:
        kw = {"method": method, "ar_method": ar_method, "steady": False}  # no steady force is needed here
        if n_omega is not None:
            kw["n_omega"] = int(n_omega)
        tr = transfers_of(result, **kw)
        rs = ResponseSet.build(tr, criteria.points)
    spreading = Spreading() if spreading is None else spreading
    W, _ = heading_weights(tr.headings_deg, tr.headings_ext_deg, spreading)
    spectra_t = unit_spectra(scatter, spectrum)
    per = limiting_hs(rs, criteria, spectra_t, W, criteria.v_th_m_s)  # (n_q, n_s, n_h, n_T)
    finite = np.isfinite(per)
    lim = np.where(finite.any(axis=0), np.nanmin(np.where(finite, per, np.inf), axis=0), np.nan)
    gov = np.where(finite.any(axis=0), np.argmin(np.where(finite, per, np.inf), axis=0), -1)
    op = percent_operable(np.where(np.isnan(lim), np.inf, lim), scatter, rule)
    notes = [f"{tr.side}: operability over {scatter.label or 'the scatter diagram'} ({scatter.hs_m.size} Hs × "
             f"{scatter.periods_s.size} {scatter.period_kind}), {spectra_t[0].label} spectrum at Hs 1 m scaled "
             f"linearly; {spreading.describe()}; {rule} rule"]
    notes += _roll_note(result)
    skipped = [c.name for q, c in enumerate(criteria.enabled) if not finite[q].any()]
    if skipped:
        notes.append(f"{tr.side}: criteria not evaluated on this side (their responses are not computed): "
                     + "; ".join(skipped))
    return OperabilityResult(op, lim, per, gov, criteria.enabled, scatter, tr.froude, tr.speed_m_s, tr.headings_deg,
                             tr.side, rule, tuple(notes))
