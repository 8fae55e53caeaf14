"""``engine.seaway(result, spectrum, ...)``: short-term statistics of a run in one sea state (API.md "Seaway").

The result's RAOs go to :class:`engine.seaway.transfers.Transfers` (strip or formula side), the responses
to a :class:`engine.seaway.responses.ResponseSet` (built once), and the spectrum's density on the ω grid
to moments by one contraction: changing Hs or Tp re-evaluates the density and the contraction only
(:meth:`SeawayResult.with_spectrum`), never the strip run.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from . import events, statistics
from .points import Point
from .responses import ResponseSet, unit_of
from .roll_stochastic import PerMainResponses, RollLinearisationInfo, StochasticRoll, check_mode, run_label
from .spectrum import Spectrum
from .spreading import Spreading, heading_weights
from .transfers import transfers_of


@dataclass(frozen=True, eq=False)
class SeawayResult:
    """Statistics of every response in one sea state, (n_speed, n_heading) per name (the run's headings are
    the main wave directions; β 180° head seas).

    ``moments[n]`` (n_resp, n_speed, n_heading) for n in 0, 1, 2, 4 (in encounter frequency, integrated in
    wave frequency, SEAWAY.md (18)); ``forces`` the mean steady forces (N, N, N·m); ``coverage`` the share
    of the wave spectrum's m0 inside the transfers' frequency range; ``spreading_coverage`` (n_heading,)
    Σ D w before the renormalisation (:mod:`engine.seaway.spreading`).
    """

    responses: ResponseSet
    spectrum: Spectrum
    spreading: Spreading
    W: np.ndarray
    S: np.ndarray
    """(n_omega,) the wave spectrum on the transfers' grid, m²·s/rad."""
    forces: dict
    coverage: float
    spreading_coverage: np.ndarray
    notes: tuple = field(default_factory=tuple)
    _rows: dict = field(default_factory=dict, repr=False)
    roll_linearisation: object = None
    """:class:`engine.seaway.roll_stochastic.RollLinearisationInfo`: the roll damping's linearisation the
    statistics hold (the run's, or stochastic in this sea state with σ_φ̇ and φ_eq per speed and heading)."""
    _roll: object = field(default=None, repr=False)

    @property
    def moments(self) -> dict:
        """{n: (n_resp, n_speed, n_heading)} of every response (computed on first use)."""
        if "all" not in self._rows:
            self._rows["all"] = self.responses.moments(self.S, self.W)
        return self._rows["all"]

    # --- the grid ------------------------------------------------------------------------------
    @property
    def transfers(self):
        """The :class:`engine.seaway.transfers.Transfers` behind the statistics."""
        return self.responses.transfers

    @property
    def side(self) -> str:
        """'strip' or 'formula'."""
        return self.transfers.side

    @property
    def froude(self) -> np.ndarray:
        """(n_speed,) Froude numbers."""
        return self.transfers.froude.copy()

    @property
    def speed(self) -> np.ndarray:
        """(n_speed,) ship speed, m/s."""
        return self.transfers.speed_m_s.copy()

    @property
    def headings_deg(self) -> np.ndarray:
        """(n_heading,) main wave headings, deg (180 head seas)."""
        return self.transfers.headings_deg.copy()

    @property
    def names(self) -> tuple:
        """Every response name (engine.seaway.responses)."""
        return self.responses.names

    @property
    def points(self) -> dict:
        """{name: Point} of the points given."""
        return {p.name: p for p in self.responses.points}

    def moment(self, name, n=0) -> np.ndarray:
        """m_n of response ``name``, (n_speed, n_heading), in (unit)²·(rad/s)ⁿ."""
        if n not in (0, 1, 2, 4):
            raise InputError.single("n", n, "0, 1, 2 or 4")
        if "all" in self._rows:
            return self._rows["all"][n][self.responses.index(name)].copy()
        if name not in self._rows:  # one response only: what an edit in the GUI needs
            self._rows[name] = self.responses.moments_of(self.responses.index(name), self.S, self.W)
        return self._rows[name][n].copy()

    def unit(self, name) -> str:
        """SI unit of response ``name``."""
        return unit_of(name)

    # --- statistics (SEAWAY.md (19)-(24)) -------------------------------------------------------
    def rms(self, name) -> np.ndarray:
        """RMS √m0 of ``name`` (its unit), (n_speed, n_heading)."""
        return statistics.rms(self.moment(name, 0))

    def significant(self, name) -> np.ndarray:
        """Significant double amplitude 4√m0 (API.md: for heave RAO 1 it is Hs)."""
        return statistics.significant_double_amplitude(self.moment(name, 0))

    def significant_amplitude(self, name) -> np.ndarray:
        """Significant single amplitude 2√m0."""
        return statistics.significant_amplitude(self.moment(name, 0))

    def zero_crossing_period(self, name) -> np.ndarray:
        """Mean zero-up-crossing period in encounter, 2π√(m0/m2), s."""
        return statistics.zero_crossing_period(self.moment(name, 0), self.moment(name, 2))

    def mean_period(self, name) -> np.ndarray:
        """Mean encounter period 2π m0/m1, s."""
        return statistics.mean_period(self.moment(name, 0), self.moment(name, 1))

    def crest_period(self, name) -> np.ndarray:
        """2π√(m2/m4), s, with the transfers' upper frequency as cut-off."""
        return statistics.crest_period(self.moment(name, 2), self.moment(name, 4))

    def most_probable_maximum(self, name, duration_s=3 * 3600.0) -> np.ndarray:
        """Most probable largest amplitude in ``duration_s`` (default 3 h): √(2 m0 ln N) (24)."""
        return statistics.most_probable_maximum(self.moment(name, 0), self.moment(name, 2), duration_s)

    def exceedance(self, name, level) -> np.ndarray:
        """Probability per cycle that the amplitude of ``name`` exceeds ``level`` (22)."""
        return statistics.exceedance(level, self.moment(name, 0))

    # --- events (SEAWAY.md (31)-(33)) -----------------------------------------------------------
    def _point(self, point) -> Point:
        name = point.name if isinstance(point, Point) else point
        try:
            return self.points[name]
        except KeyError:
            raise InputError.single("point", name, "one of the points given: " + (", ".join(self.points) or "none"))\
                from None

    def _event(self, point, depth, v_th=0.0):
        p = self._point(point)
        m0, m2 = self.moment(f"relative_motion@{p.name}", 0), self.moment(f"relative_motion@{p.name}", 2)
        prob = events.probability(depth, m0, m2, v_th)
        return prob, events.per_hour(prob, m0, m2)

    def slamming(self, point, v_th=None):
        """(probability per cycle, slams per hour) at a keel point (its z = local draught), Ochi (31);
        ``v_th`` m/s defaults to 0.093 √(gL)."""
        tr = self.transfers
        p = self._point(point)
        v = events.ochi_threshold_velocity(tr.L, tr.g) if v_th is None else float(v_th)
        return self._event(p, p.z_m, v)

    def deck_wetness(self, point):
        """(probability per cycle, wetnesses per hour) at a deck point (its −z = freeboard), (32)."""
        p = self._point(point)
        return self._event(p, -p.z_m)

    def propeller_emergence(self, point):
        """(probability per cycle, emergences per hour) at the propeller tip (its z = immersion), (33)."""
        p = self._point(point)
        return self._event(p, p.z_m)

    # --- mean steady forces (SEAWAY.md (34)-(36)) -----------------------------------------------
    @property
    def mean_added_resistance(self) -> np.ndarray:
        """Mean added resistance 2∫(R/ζa²) S dω (with spreading), N, (n_speed, n_heading); + opposing motion."""
        return self.forces["added_resistance"].copy()

    @property
    def mean_sway_force(self) -> np.ndarray:
        """Mean steady sway force, N, + toward starboard (strip side only)."""
        return self.forces["sway_force"].copy()

    @property
    def mean_yaw_moment(self) -> np.ndarray:
        """Mean steady yaw moment, N·m, + bow to starboard (strip side only)."""
        return self.forces["yaw_moment"].copy()

    def power_increase(self, eta_D=0.7) -> np.ndarray:
        """Effective power increase R̄_aw·V (W) over the propulsive efficiency ``eta_D`` (ΔP_D, (36) without
        the wind term); eta_D = 1 gives the effective (towing) power increase, (n_speed, n_heading)."""
        if not (isinstance(eta_D, (int, float)) and 0.0 < eta_D <= 1.0):
            raise InputError.single("eta_D", eta_D, "a propulsive efficiency in (0, 1]")
        return self.forces["added_resistance"] * self.transfers.speed_m_s[:, None] / eta_D

    # --- spectra for plots --------------------------------------------------------------------
    @property
    def omega(self) -> np.ndarray:
        """(n_omega,) wave frequency of the grid, rad/s."""
        return self.transfers.omega.copy()

    def wave_density(self) -> np.ndarray:
        """(n_omega,) S(ω) of the sea state on the grid, m²·s/rad."""
        return self.S.copy()

    def response_spectrum(self, name, speed=0) -> np.ndarray:
        """(n_heading, n_omega) response spectrum of ``name`` per unit wave frequency, (unit)²·s/rad."""
        return self.responses.spectrum_of(name, self.S, self.W, speed)

    def with_spectrum(self, spectrum) -> SeawayResult:
        """The same run, points and spreading in another sea state (no strip run, no new transfers; a
        stochastic roll linearisation is redone for the new sea state: lateral re-solves only)."""
        if self._roll is not None:
            return _stochastic(self._roll, spectrum, self.spreading, self.W, self.spreading_coverage, self.notes)
        return _evaluate(self.responses, spectrum, self.spreading, self.W, self.spreading_coverage, self.notes,
                         self.roll_linearisation)

    def to_xarray(self):
        """The statistics as an xarray.Dataset: ``seaway_rms``, ``seaway_significant``,
        ``seaway_zero_crossing_period`` over (response, froude, heading_deg) with the ``response_unit``
        coordinate, and the mean steady forces over (froude, heading_deg); long names and units from
        engine.variables; the notes and the sea state as attributes."""
        import xarray as xr

        from ..variables import attrs

        names = list(self.names)
        m0 = self.moments[0]
        m2 = self.moments[2]
        coords = {"response": names, "response_unit": ("response", [self.unit(n) for n in names]),
                  "froude": self.froude, "heading_deg": self.headings_deg,
                  "speed": ("froude", self.speed, {"units": "m/s", "long_name": "Ship speed U"})}
        dims = ("response", "froude", "heading_deg")
        data = {"seaway_rms": (dims, statistics.rms(m0)),
                "seaway_significant": (dims, statistics.significant_double_amplitude(m0)),
                "seaway_zero_crossing_period": (dims, statistics.zero_crossing_period(m0, m2))}
        for n in ("added_resistance", "sway_force", "yaw_moment"):
            data[f"mean_{n}"] = (("froude", "heading_deg"), self.forces[n])
        ds = xr.Dataset({k: (d, v, attrs(k)) for k, (d, v) in data.items()}, coords=coords)
        ds.attrs.update(side=self.side, sea_state=self.spectrum.describe(), spreading=self.spreading.describe(),
                        coverage=self.coverage, notes=list(self.notes))
        return ds

    def to_table(self, names=None):
        """Rows (name, unit, Fn, heading, RMS, significant 4√m0, Tz) of every finite response."""
        rows = []
        for n in names or self.names:
            r, s, tz = self.rms(n), self.significant(n), self.zero_crossing_period(n)
            for i, fn in enumerate(self.froude):
                for j, b in enumerate(self.headings_deg):
                    if np.isfinite(r[i, j]):
                        rows.append((n, self.unit(n), float(fn), float(b), float(r[i, j]), float(s[i, j]),
                                     float(tz[i, j])))
        return rows


def _evaluate(rs: ResponseSet, spectrum, spreading, W, cov_d, notes=(), roll=None, ctx=None) -> SeawayResult:
    tr = rs.transfers
    S = spectrum.density(tr.omega)
    forces = rs.mean_forces(S, W)
    m0_in = float(np.sum(S * tr.weights))
    total = spectrum.Hs_m**2 / 16.0
    cov = m0_in / total if total > 0 else float("nan")
    n = [x for x in notes if not x.startswith("sea state:")]
    n.append(f"sea state: {spectrum.describe()}; {spreading.describe()}; {100 * cov:.1f} % of the wave "
             f"spectrum's m0 lies in the transfers' range {tr.omega[0]:.3g}-{tr.omega[-1]:.3g} rad/s")
    if roll is not None and roll.mode == "run":
        n = [x for x in n if not x.startswith("roll linearisation:")] + [roll.describe()]
    return SeawayResult(rs, spectrum, spreading, W, S, forces, cov, cov_d, tuple(n), roll_linearisation=roll,
                        _roll=ctx)


def _stochastic(ctx, spectrum, spreading, W, cov_d, notes=()) -> SeawayResult:
    """The statistics with the roll damping linearised stochastically in ``spectrum`` (roll_stochastic.py)."""
    S = spectrum.density(ctx.tr.omega)
    X, same, h_of, info, extra = ctx.linearise(S, W, spreading.long_crested)
    n_h = ctx.shape[1]
    if np.all(same):  # nothing amplitude-dependent: the run's transfers and contraction, bit for bit
        rs = ResponseSet.build(ctx.tr, ctx.points)
    elif spreading.long_crested:
        rs = ResponseSet.build(ctx.transfers_for(X, same, h_of, range(n_h)), ctx.points)
    else:
        rs = PerMainResponses([ResponseSet.build(ctx.transfers_for(X, same, h_of, [j]), ctx.points)
                               for j in range(n_h)])
    kept = [x for x in notes if not x.startswith(("roll linearisation:", "stochastic roll linearisation"))]
    return _evaluate(rs, spectrum, spreading, W, cov_d, tuple(kept) + tuple(extra), info, ctx)


def seaway(result, spectrum, *, spreading=None, points=None, method="exact", ar_method="liu2020",
           n_omega=None, roll_linearisation="run") -> SeawayResult:
    """Statistics of ``result`` in the sea state ``spectrum`` (API.md "Seaway").

    Parameters
    ----------
    result : engine.StripResult, engine.FormulaResult or engine.seaway Transfers
        The run; strip RAOs of ``method`` ('exact', 'nsm', 'stf'), formula RAOs (heave, pitch) with the
        added resistance of ``ar_method`` ('stawave2', 'liu2020').
    spectrum : engine.Spectrum
        The sea state.
    spreading : engine.seaway.Spreading, optional
        Long-crested when None; short-crested spreading sums over the run's headings mirrored to the circle.
    points : sequence of engine.seaway.Point, optional
        Named points for the point responses (``"vertical_acceleration@bridge"``) and the events.
    n_omega : int, optional
        Points of the fine ω grid (default 240).
    roll_linearisation : {'run', 'stochastic'}, default 'run'
        'run': the strip RAOs as the run linearised its viscous roll damping (fixed roll amplitude or
        regular waves). 'stochastic': for a strip run with ``roll_damping='ikeda'``/``'simplified'``, the
        damping is re-linearised in this sea state on the RMS roll velocity, B_eq = B1 + √(8/π) σ_φ̇ B2,
        per speed and main heading (roll_stochastic.py; sway, roll, yaw re-solved, no 2D solve).
        ``.roll_linearisation`` says which, with σ_φ̇ and the equivalent amplitude.

    Returns
    -------
    SeawayResult
        ``.significant(name)``, ``.rms(name)``, ``.mean_added_resistance`` (N, (n_speed, n_heading)), ...

    Raises
    ------
    engine.InputError
        A spectrum, spreading or point of the wrong kind, or spreading over a run of one heading.
    """
    if not isinstance(spectrum, Spectrum):
        raise InputError.single("spectrum", type(spectrum).__name__, "an engine.Spectrum")
    spreading = Spreading() if spreading is None else spreading
    if not isinstance(spreading, Spreading):
        raise InputError.single("spreading", type(spreading).__name__, "an engine.seaway.Spreading or None")
    pts = tuple(points or ())
    for p in pts:
        if not isinstance(p, Point):
            raise InputError.single("points", type(p).__name__, "engine.seaway.Point records")
    if len({p.name for p in pts}) != len(pts):
        raise InputError.single("points", [p.name for p in pts], "points with distinct names")
    kw = {"method": method, "ar_method": ar_method}
    if n_omega is not None:
        kw["n_omega"] = int(n_omega)
    mode = check_mode(roll_linearisation)
    if mode == "stochastic" and not hasattr(result, "kochin_inputs"):
        raise InputError.single("roll_linearisation", mode, "'run' for a formula result or Transfers (the "
                                "stochastic linearisation re-solves a strip run's roll equations)")
    tr = transfers_of(result, **kw)
    W, cov_d = heading_weights(tr.headings_deg, tr.headings_ext_deg, spreading)
    ctx = StochasticRoll(result, tr, method) if mode == "stochastic" else None
    if ctx is not None and ctx.rl is not None:
        ctx.points = pts
        return _stochastic(ctx, spectrum, spreading, W, cov_d, tr.notes)
    rs = ResponseSet.build(tr, pts)
    notes = tr.notes
    if ctx is not None:
        notes += ("stochastic roll linearisation: nothing to linearise (the run has no amplitude-dependent roll "
                  "damping, " + ctx.label + "); the run's RAOs are used unchanged",)
    info = RollLinearisationInfo("run", run_label(result)) if hasattr(result, "kochin_inputs") else None
    return _evaluate(rs, spectrum, spreading, W, cov_d, notes, info)
