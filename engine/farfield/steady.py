"""Wave-induced steady forces from the 3D Kochin functions: seed 001 §7, (146)-(243).

Added resistance R̄, steady sway force Ȳ and steady yaw moment N̄ per wave amplitude squared, for the
fixed body (diffraction only) and the free body (diffraction + radiation with the motions, (137)-(140)),
with the EXACT (direct diffraction) or NSM Kochin functions.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import numpy as np

from ..constants import resolve
from ..errors import InputError, Problems
from ..native import helper_thread
from ..native import spare_core as use_parallel
from .inputs import KochinInputs
from .kochin3d import METHODS, MOTIONS, KochinEvaluator, check_choice, end_window, length_scale, strength_parts
from .nodes import _layout, _Waves
from .tails import _TAIL_KEYS, _theta_interpolation, fourier_coefficients, tail_grid, tail_sums, tail_terms

END_TREATMENTS = ("auto", "none", "taper", "cutoff")
OPEN_END = 1e-3
"""An end is open (transom, cut bulb, end wall) where |Q| or |M| at an end station exceeds this fraction of
the condition's peak strength (closed ends give exactly 0 there; the S-175 and the box 0.14-1)."""
COMBOS = tuple((m, mo) for m in METHODS for mo in MOTIONS)
K_FAR_PER_SPACING = 32.0
"""A semi-infinite range starting beyond |k|·a = 32π/h (h the smallest station spacing / a) is dropped."""
K_FAR_MAX = 4096.0
"""… and in any case beyond |k|·a = 4096 (bounds the Fourier terms as U → 0)."""
LAMBDA_MIN = 1e-3
"""Shortest λ/L the far field evaluates: its k-quadrature needs O(k0·L) nodes (λ/L 1e-4 asks for ~0.6 GB a
condition at U = 0), and no strip discretisation resolves such a wave; shorter conditions are NaN with a reason."""
_CHUNK = 24  # conditions per vectorised batch (bounds memory: (chunk, 48, n_k) complex and the like)


@dataclass(frozen=True)
class FarFieldOptions:
    """Numerical settings of the k-integrals; the defaults give 3 significant figures.

    A frozen record (hashable: results cache their steady forces per options); :meth:`validate`
    checks it. Lengths in k are non-dimensional, k·a with a = L/2.

    Parameters
    ----------
    n_theta : int, default 8
        Least number of Gauss panels (6 points each) in θ on the finite range k2 < k < k3, seed 001
        (158), (213); ≥ 4.
    theta_phase : float, default 3.0
        Largest phase, rad, of the Kochin functions' oscillation across one θ-panel: sets the panel
        count on long ranges (short waves at low speed, where k3 − k2 ≈ 2K).
    n_fourier : int, default 256
        Fourier (Glauert) terms of the semi-infinite tails, seed 001 (234)-(242); ≥ 4.
    panel_dk : float, default 2.0
        Width in k·a of the first Gauss panel on the semi-infinite ranges (the Kochin functions
        oscillate with period ≈ π); the next ones grow by 8 % each up to 1.5 × this.
    n_gauss_panel : int, default 4
        Gauss-Legendre points per panel on the semi-infinite ranges, (159), (205), (218), (226); ≥ 2.
    k_span : float, default 160.0
        Length in k·a of the numerically integrated part of each semi-infinite range (the Fourier
        tails carry the rest).
    end_treatment : {'auto', 'none', 'taper', 'cutoff'}, default 'auto'
        ``'auto'``: seed 001's method (``'none'``) for every condition whose Q and M vanish at the end
        stations (closed ends), ``'cutoff'`` for those with an open end, where the tails' closed-end
        assumption fails and their value would depend on ``n_fourier``; ``'none'``: seed 001 at the
        hull's sections for every condition; ``'taper'``: Q, M brought smoothly to zero at the ends over
        ``taper_length`` so that the tails' assumption Q(±1) = 0 holds; ``'cutoff'``: the
        semi-infinite ranges end at |k| = ``cutoff_kL``/L, without Fourier tails.
    taper_length : float, default 0.05
        Taper length as a fraction of L, in (0, 0.5) (only with ``end_treatment="taper"``).
    cutoff_kL : float, default 40π
        Cut-off wave number times L, > 0 (only with ``end_treatment="cutoff"``): 40π is a longitudinal
        wavelength of L/20.

    Notes
    -----
    docs/farfield.md gives the equations, the choices the seed leaves open, the measured convergence
    and the open-end study behind ``end_treatment="auto"``.

    Examples
    --------
    >>> from seasheet import engine
    >>> engine.FarFieldOptions(end_treatment="none").validate().n_fourier
    256
    """

    n_theta: int = 8
    """Least number of Gauss panels (6 points each) in θ on the finite range k2 < k < k3, seed 001 (158), (213)."""
    theta_phase: float = 3.0
    """Largest phase (rad) of the Kochin functions' oscillation across one θ-panel: sets the panel count
    on long ranges (short waves at low speed, where k3 − k2 ≈ 2K)."""
    n_fourier: int = 256
    """Fourier (Glauert) terms of the semi-infinite tails, seed 001 (234)-(242)."""
    panel_dk: float = 2.0
    """Width in k·a of the first Gauss panel on the semi-infinite ranges (the Kochin functions oscillate
    with period ≈ π); the next ones grow by 8 % each up to 1.5 × this."""
    n_gauss_panel: int = 4
    """Gauss-Legendre points per panel on the semi-infinite ranges, (159), (205), (218), (226)."""
    k_span: float = 160.0
    """Length in k·a of the numerically integrated part of each semi-infinite range (the Fourier tails carry the rest)."""
    end_treatment: str = "auto"
    """"auto" (default): seed 001's method ("none") for every condition whose Q and M vanish at the end
    stations (closed ends), "cutoff" for those with an open end, where the tails' closed-end assumption
    fails and their value would depend on ``n_fourier``; "none": seed 001 at the hull's sections for
    every condition; "taper": Q, M brought smoothly to zero at the ends over ``taper_length`` so that the
    tails' assumption Q(±1) = 0 holds; "cutoff": the semi-infinite ranges end at |k| = ``cutoff_kL``/L,
    without Fourier tails (see docs/farfield.md)."""
    taper_length: float = 0.05
    """Taper length as a fraction of L (only with ``end_treatment="taper"``)."""
    cutoff_kL: float = 40.0 * math.pi
    """Cut-off wave number times L (only with ``end_treatment="cutoff"``): 40π is a longitudinal wavelength of L/20."""

    def validate(self) -> FarFieldOptions:
        """Check every option and report all problems together.

        Returns
        -------
        FarFieldOptions
            ``self``, when every option is valid.

        Raises
        ------
        engine.InputError
            Naming every option out of its range or not one of its choices.
        """
        p = Problems()
        for name, lo in (("n_theta", 4), ("n_fourier", 4), ("n_gauss_panel", 2)):
            v = getattr(self, name)
            if not (isinstance(v, (int, np.integer)) and v >= lo):
                p.add(name, v, f"an integer ≥ {lo}")
        for name in ("panel_dk", "k_span", "theta_phase"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                p.add(name, v, "a number > 0")
        if self.end_treatment not in END_TREATMENTS:
            p.add("end_treatment", self.end_treatment, f"one of {END_TREATMENTS}")
        if not (np.isfinite(self.taper_length) and 0 < self.taper_length < 0.5):
            p.add("taper_length", self.taper_length, "a fraction of L in (0, 0.5)")
        if not (np.isfinite(self.cutoff_kL) and self.cutoff_kL > 0):
            p.add("cutoff_kL", self.cutoff_kL, "a wave number × L > 0")
        p.raise_if_any()
        return self


@dataclass(frozen=True, eq=False)
class SteadyForces:
    """Steady forces per wave amplitude squared, each (n_cond,), NaN where the condition failed.

    Returned by :func:`steady_forces`; conditions are flattened in C order of (speed, heading,
    wavelength), as in ``engine.farfield.KochinInputs``.

    Parameters
    ----------
    added_resistance : numpy.ndarray
        R̄/ζa², N/m²: positive opposing forward motion (a force toward −x), seed 001 (146).
    sway_force : numpy.ndarray
        Ȳ/ζa², N/m²: positive toward +y (starboard); seed 001 (147) gives −Ȳ.
    yaw_moment : numpy.ndarray
        N̄/ζa², N·m/m²: positive about +z (bow to starboard), seed 001 (148).
    method : {'exact', 'nsm'}
        The diffraction Kochin functions used.
    motion : {'free', 'fixed'}
        ``'free'``: with the radiation of the motions; ``'fixed'``: diffraction only.
    rho : float
        Water density, kg/m³.
    g : float
        Gravity, m/s².
    L : float
        Ship length, m (for :meth:`nondim`).
    B : float
        Breadth, m (for :meth:`nondim`).
    notes : tuple of str, default ()
        Why conditions are NaN (condition indices and reason), and the end treatment used.
    """

    added_resistance: np.ndarray
    """R̄/ζa², N/m²: positive opposing forward motion (a force toward −x), seed 001 (146)."""
    sway_force: np.ndarray
    """Ȳ/ζa², N/m²: positive toward +y (starboard); seed 001 (147) gives −Ȳ."""
    yaw_moment: np.ndarray
    """N̄/ζa², N·m/m²: positive about +z (bow to starboard), seed 001 (148)."""
    method: str
    motion: str
    rho: float
    g: float
    L: float
    B: float
    notes: tuple = ()
    """Why conditions are NaN (condition indices and reason), and the end treatment used."""

    def nondim(self, name: str) -> np.ndarray:
        """The non-dimensional form of one steady force, seed 001 (243).

        Parameters
        ----------
        name : {"R'", "Y'", "N'"}
            "R'" = R̄/(ρgζa² B²/L), "Y'" = Ȳ/(ρgζa² B²/L), "N'" = N̄/(ρgζa² L B).

        Returns
        -------
        numpy.ndarray
            (n_cond,) non-dimensional values.

        Raises
        ------
        engine.InputError
            If ``name`` is not one of the three.
        """
        return nondimensional(self, name)


def nondimensional(forces: SteadyForces, name: str) -> np.ndarray:
    """Seed 001 (243) forms of a :class:`SteadyForces`; ``name`` in "R'", "Y'", "N'"."""
    rg = forces.rho * forces.g
    scale = {"R'": rg * forces.B**2 / forces.L, "Y'": rg * forces.B**2 / forces.L, "N'": rg * forces.L * forces.B}
    attr = {"R'": "added_resistance", "Y'": "sway_force", "N'": "yaw_moment"}
    if name not in scale:
        p = Problems()
        p.add("name", name, "one of \"R'\", \"Y'\", \"N'\" (seed 001 (243))")
        p.raise_if_any()
    return getattr(forces, attr[name]) / scale[name]


# ----------------------------------------------------------------------------------------------------
# the integrals (146)-(148) over all ranges, (205)-(233)


def _brackets(kf, w: _Waves, k, s, wt, sub, tails_lo, tails_hi, use_tail):
    """The three brackets of (146)-(148) (without 1/(4πk0)) for stacked functions.

    kf: [C, Ŝ, C', Ŝ'] (n, F, 4, n_k) at the nodes k (n, n_k); tails_* dicts of (n, F) arrays.
    """
    C, S, Cp, Sp = kf[:, :, 0], kf[:, :, 1], kf[:, :, 2], kf[:, :, 3]  # (n, F, n_k)
    kap = w.kappa(k)[:, None, :]
    s_ = s[:, None, :]
    kk = k[:, None, :]
    cb = (w.k0 * np.cos(w.beta))[:, None, None]
    sb = (w.k0 * np.sin(w.beta))[:, None, None]
    c2, s2 = np.abs(C) ** 2, np.abs(S) ** 2
    ims = np.imag(C * np.conj(S))
    ren = np.real(Cp * np.conj(S) - Sp * np.conj(C))
    sub = sub[:, None, :] if np.ndim(sub) == 2 else sub[None, None, :]
    km = kk**2 / (kap + s_)  # κ − √(κ²−k²), without cancellation
    # (215)-(217) on the finite range; (207), (209), (211), (220)-(224), (228)-(232) on the others
    sym = np.where(sub, (c2 - s_ / kap * s2) * km, (c2 + s_**2 / kap**2 * s2) * kap)
    FR = sym * (kk - cb)
    FY = np.where(sub, -2.0 * ims * km * s_, 2.0 * ims * s_**2) + sym * (-sb)
    FN = np.where(sub, -ren * km * s_, ren * s_**2)
    wq = wt[:, None, :]
    IR = np.sum(wq * FR, -1)
    IY = np.sum(wq * FY, -1)
    IN = np.sum(wq * FN, -1)
    K, tau, eps = (v[:, None] for v in (w.K, w.tau, w.eps))
    cb, sb = cb[..., 0], sb[..., 0]
    for t, on in ((tails_lo, use_tail[:, 0]), (tails_hi, use_tail[:, 1])):
        on = on[:, None]
        IR = IR + np.where(on, t["R"] + t["Rh"] - (t["T"] + t["Th"]) * cb, 0.0)  # (208), (221), (229)
        IY = IY + np.where(on, 2.0 * (K * t["Y0"] + 2 * tau * t["Y1"] + eps * t["Y2"]) - (t["T"] + t["Th"]) * sb, 0.0)
        IN = IN + np.where(on, K * t["dN0"] + 2 * tau * t["dN1"] + eps * t["dN2"], 0.0)  # (212), (225), (233)
    return IR, IY, IN


def _compute(inputs: KochinInputs, opts: FarFieldOptions):
    """The far field of one set of inputs and options, up to its k-nodes and tails: a :class:`_Plan`, which
    evaluates (146)-(148) for the (method, motion) combinations asked of it (:meth:`_Plan.fill`)."""
    a = length_scale(inputs)
    x_nd = np.asarray(inputs.x, dtype=float) / a
    n = np.asarray(inputs.omega).size
    parts = [strength_parts(inputs, m) for m in METHODS]
    # D: diffraction σ7, μ7 without e^{iℓx}; R: radiation part of the free body; (n, 2 methods, n_x)
    Dq, Dm, Rq, Rm = (np.stack([pt[j] for pt in parts], axis=1) for j in range(4))
    ell = parts[0][4] * a  # ℓ·a, (n,)
    omega = np.asarray(inputs.omega, dtype=float)
    beta = np.asarray(inputs.beta, dtype=float)
    # ω < 0 (Note 1 region III): the same flow at |ω| with every amplitude conjugated, heading β + π
    # (ℓ → −ℓ, ω0 → −ω0, ωω0 unchanged); (146)-(148) then apply as written (docs/farfield.md, ω < 0)
    neg = omega < 0
    if np.any(neg):
        cj = lambda v: np.where(neg[:, None, None], np.conj(v), v)  # noqa: E731
        Dq, Dm, Rq, Rm = cj(Dq), cj(Dm), cj(Rq), cj(Rm)
        ell = np.where(neg, -ell, ell)
        beta = np.where(neg, beta + np.pi, beta)
        omega = np.abs(omega)
    if opts.end_treatment == "taper":
        win = end_window(inputs.x, opts.taper_length * inputs.L)
        Dq, Dm, Rq, Rm = Dq * win, Dm * win, Rq * win, Rm * win
    phase = np.exp(1j * ell[:, None, None] * x_nd)  # e^{iℓx} (136), (n, 1, n_x)
    free = np.array([mo == "free" for _, mo in COMBOS])
    meth = np.array([METHODS.index(m) for m, _ in COMBOS])
    Q = Dq[:, meth] * phase + np.where(free[None, :, None], Rq[:, meth], 0.0)  # (n, 4 combos, n_x)
    M = Dm[:, meth] * phase + np.where(free[None, :, None], Rm[:, meth], 0.0)
    U = np.asarray(inputs.U, dtype=float)
    g = inputs.g
    with np.errstate(invalid="ignore"):
        finite = np.all(np.isfinite(Q), axis=(1, 2)) & np.all(np.isfinite(M), axis=(1, 2))
    ok = ~np.asarray(inputs.failed, dtype=bool) & (omega > 0) & finite
    ok &= np.abs(U * omega / g - 0.25) > 1e-9  # τ = 1/4 itself is singular (τ = −1/4 before the mapping)
    too_short = np.asarray(inputs.k0, dtype=float) * float(inputs.L) > 2 * np.pi / LAMBDA_MIN
    ok &= ~too_short
    w_all = _Waves(K=omega**2 / g * a, tau=U * omega / g, eps=U**2 / (g * a), k0=inputs.k0 * a, beta=beta)
    out = {key: np.full((n, len(COMBOS)), np.nan) for key in ("R", "Y", "N")}
    notes = []
    for mask, why in ((np.asarray(inputs.failed, dtype=bool), "failed in the strip run"),
                      (~np.asarray(inputs.failed, dtype=bool) & (omega == 0),
                       "encounter frequency ω = 0 (Note 1 (N.4)): the 2D problems and (146)-(148) are singular"),
                      (np.abs(U * omega / g - 0.25) <= 1e-9,
                       "|τ| = U|ω|/g = 1/4: (146)-(148) are singular there (κ² = k² has a double root)"),
                      (too_short & ~np.asarray(inputs.failed, dtype=bool),
                       f"λ/L below {LAMBDA_MIN:g}: the far-field quadrature would need O(k0·L) nodes and no strip "
                       "discretisation resolves such a wave")):
        if np.any(mask):
            notes.append(f"conditions {np.flatnonzero(mask).tolist()} left NaN: {why}")
    if np.any(neg & ok):
        notes.append(f"conditions {np.flatnonzero(neg & ok).tolist()} have ω < 0 (Note 1 region III, the ship "
                     "overtakes the waves): computed as the same flow at |ω|, amplitudes conjugated, heading β + π "
                     "(docs/farfield.md)")
    qa, ma = np.abs(np.where(ok[:, None, None], Q, 0.0)), np.abs(np.where(ok[:, None, None], M, 0.0))
    peak = np.maximum(qa.max(axis=-1), ma.max(axis=-1))  # (n, 4 combos)
    ends = np.maximum(qa[..., [0, -1]].max(axis=-1), ma[..., [0, -1]].max(axis=-1))
    open_end = ok & np.any(ends > OPEN_END * peak, axis=1)  # (n,): a transom, cut bulb or end wall
    cut = open_end if opts.end_treatment == "auto" else np.full(n, opts.end_treatment == "cutoff")
    speed = ok & (U > 0)  # at U = 0 the semi-infinite ranges carry nothing: every treatment but taper agrees
    notes.extend(_end_notes(opts, open_end & speed, cut & speed, ok))
    out["notes"] = tuple(notes)
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        return _Plan(out=out, a=a, done=set(COMBOS))
    w_ok = _Waves(*(getattr(w_all, f)[idx] for f in ("K", "tau", "eps", "k0", "beta")))
    k_far = min(K_FAR_PER_SPACING * np.pi / float(np.min(np.diff(x_nd))), K_FAR_MAX)
    # all nodes once; conditions sorted by their number of used nodes and the used nodes gathered to
    # the front, so that a batch evaluates (almost) only nodes that carry weight
    k_all, wt_all, s_all, sub_all, nu_all = _layout(w_ok, opts, k_far, cut[idx])
    used = wt_all != 0.0
    return _Plan(out=out, a=a, done=set(), opts=opts, ev=KochinEvaluator(x_nd), idx=idx, w_all=w_all, ell=ell,
                 strengths=(Dq, Dm, Rq, Rm), nodes=(k_all, wt_all, s_all, np.broadcast_to(sub_all, k_all.shape), nu_all),
                 used=used, order=np.argsort(used.sum(axis=1), kind="stable"))


@dataclass(eq=False)
class _Plan:
    """One far field's state, shared by its four (method, motion) combinations; :meth:`fill` evaluates
    the combinations not yet in ``out`` (columns in the order of COMBOS).

    A combination evaluated alone agrees with its value among all four to round-off (measured ≤ 1e-15 of
    its peak): every step is elementwise in the combination or sums over nodes, Fourier terms or stations
    only, and the evaluator's small-|k| switch is taken over both methods' strengths as when all four are
    evaluated together; but numpy's complex products take a vectorised or a scalar loop by array size and
    aliasing, so the last bits can differ (tests/test_farfield_batch.py;
    docs/farfield.md, "Batch independence"). What is evaluated first is kept: values never change later.
    """

    out: dict  # "R", "Y", "N": (n_cond, 4 combos) non-dimensional (146)-(148), NaN until filled; "notes"
    a: float  # the length scale of x (length_scale)
    done: set  # the combinations in out
    opts: FarFieldOptions | None = None  # the rest: None when no condition is computable
    ev: KochinEvaluator | None = None
    idx: np.ndarray | None = None  # the computable conditions
    w_all: _Waves | None = None
    ell: np.ndarray | None = None  # ℓ·a, (n_cond,)
    strengths: tuple | None = None  # Dq, Dm, Rq, Rm: (n_cond, 2 methods, n_x)
    nodes: tuple | None = None  # k, weights, √(κ²−k²), sub-range flags, ν of the idx conditions (_layout)
    used: np.ndarray | None = None  # nodes that carry weight
    order: np.ndarray | None = None  # idx positions sorted by their number of used nodes

    def fill(self, combos):
        """Evaluate the combinations of ``combos`` not yet done; returns ``(out, a)``."""
        todo = tuple(c for c in COMBOS if c in combos and c not in self.done)
        if todo:
            _evaluate(self, todo)
            self.done.update(todo)
        return self.out, self.a


def _evaluate(plan: _Plan, combos):
    """Fill ``plan.out``'s columns of ``combos`` (a sub-tuple of COMBOS): (146)-(148) over every range."""
    opts, ev, idx, w_all, ell, out = plan.opts, plan.ev, plan.idx, plan.w_all, plan.ell, plan.out
    Dq, Dm, Rq, Rm = plan.strengths
    k_all, wt_all, s_all, sub_all, nu_all = plan.nodes
    used, order_c = plan.used, plan.order
    cols = [COMBOS.index(c) for c in combos]
    methods = [i for i, m in enumerate(METHODS) if any(c[0] == m for c in combos)]
    free = np.array([mo == "free" for _, mo in combos])
    meth = np.array([methods.index(METHODS.index(m)) for m, _ in combos])  # into the evaluated methods
    meth_all = np.array([METHODS.index(m) for m, _ in combos])  # into both methods
    # the Fourier tails of every condition with its own number of terms and θ grid (never the batch's)
    tails_all = _tails(ev.panels, nu_all, Dq[idx], Dm[idx], Rq[idx], Rm[idx], ell[idx], meth_all, free, opts)

    def batch(start):  # conditions order_c[start:start + _CHUNK]: writes their rows of out
        loc = order_c[start:start + _CHUNK]  # positions within idx
        sel = idx[loc]
        w = _Waves(*(getattr(w_all, f)[sel] for f in ("K", "tau", "eps", "k0", "beta")))
        u = used[loc]
        m = max(int(u.sum(axis=1).max()), 1)
        pick = np.argsort(~u, axis=1, kind="stable")[:, :m]  # used nodes first
        take = lambda arr: np.take_along_axis(arr[loc], pick, axis=1)  # noqa: E731
        k, wt, s, sub = take(k_all), take(wt_all), take(s_all), take(sub_all)
        first = k[:, :1]
        k = np.where(wt != 0.0, k, first)  # padding repeats a used node, with weight 0
        s = np.where(wt != 0.0, s, 1.0)
        nu = nu_all[loc]
        coef_d = ev.coefficients(Dq[sel], Dm[sel])  # (n, 2 methods, 4 funcs, P, 3)
        coef_r = ev.coefficients(Rq[sel], Rm[sel])
        (jd, sw_d), (jr, sw_r) = ev.switch(coef_d), ev.switch(coef_r)  # k_sw over both methods, as when all four
        coef_d, coef_r, jd, jr = coef_d[:, methods], coef_r[:, methods], jd[:, methods], jr[:, methods]
        el = ell[sel][:, None]
        kH = (w.k0 * np.cos(w.beta))[:, None]

        def kochin(kk):  # [C, Ŝ, C′, Ŝ′] of the combinations at kk: (n, combos, 4 funcs, n_k)
            d = ev.evaluate(coef_d, kk + el, sw_d, jd)  # diffraction: σ7, μ7 under e^{i(k+ℓ)x}
            r = ev.evaluate(coef_r, kk, sw_r, jr)
            return d[:, meth] + np.where(free[None, :, None, None], r[:, meth], 0.0)

        kf = kochin(k)
        hf = kochin(kH)[..., 0]  # (n, combos, 4) at k = k0 cos β (151)
        tails = [{key: v[loc] for key, v in t.items()} for t in tails_all]
        IR, IY, IN = _brackets(kf, w, k, s, wt, sub, tails[0], tails[1], np.isfinite(nu))
        k0 = w.k0[:, None]
        sb = np.sin(w.beta)[:, None]
        cbK = (w.tau + w.k0 * np.cos(w.beta) * w.eps)[:, None]
        H = hf[:, :, 0] + 1j * sb * hf[:, :, 1]  # (151)
        Hp = hf[:, :, 2] + 1j * sb * hf[:, :, 3]
        rows = np.ix_(sel, cols)
        out["R"][rows] = IR / (4 * np.pi * k0)  # (146)
        out["Y"][rows] = -IY / (4 * np.pi * k0)  # (147) gives −Ȳ
        out["N"][rows] = IN / (4 * np.pi * k0) - 0.5 * sb * np.real(Hp + cbK / k0 * H)  # (148)

    _share(batch, [(st,) for st in range(0, idx.size, _CHUNK)])


def _which(mask, ok):
    """'all N conditions', 'conditions [i, …]' or, for long lists, 'N conditions (runs a-b, …)' for a note."""
    if np.array_equal(mask, ok):
        return f"all {int(ok.sum())} conditions"
    i = np.flatnonzero(mask)
    if i.size <= 12:
        return f"conditions {i.tolist()}"
    cut = np.flatnonzero(np.diff(i) > 1)
    runs = [f"{a}-{b}" if b > a else f"{a}" for a, b in zip(i[np.r_[0, cut + 1]], i[np.r_[cut, i.size - 1]])]
    return f"{i.size} conditions (indices {', '.join(runs[:10])}{', …' if len(runs) > 10 else ''})"


def _end_notes(opts: FarFieldOptions, open_end, cut, ok):
    """Notes on the end treatment: which conditions have an open end and what was done with them."""
    out = []
    kc = f"cutoff_kL = {opts.cutoff_kL / math.pi:.4g}π"
    depends = (f"the values depend on the cut-off roughly logarithmically ({kc}: longitudinal waves shorter "
               f"than 2π/cutoff_kL·L are not represented)")
    if opts.end_treatment == "auto" and np.any(cut):
        out.append(f"{_which(cut, ok)} at U > 0: Q or M does not vanish at an end station (transom, cut bulb, "
                   f"end wall), where seed 001's tails (162)-(178) assume closed ends and would depend on "
                   f"n_fourier without converging; computed with end_treatment 'cutoff' (the default for open "
                   f"ends): {depends}; docs/farfield.md")
    elif opts.end_treatment == "none" and np.any(open_end):
        out.append(f"{_which(open_end, ok)} at U > 0: Q or M does not vanish at an end station (transom, cut bulb, "
                   f"end wall): seed 001's tails (162)-(178) assume closed ends, so these values depend on "
                   f"n_fourier and do not converge as it grows (S-175 Fn 0.2 β 180° λ/L 0.3: R' 0.281/0.297/0.318 "
                   f"at 64/256/1024 terms); end_treatment 'auto' or 'cutoff' avoids it (docs/farfield.md)")
    elif opts.end_treatment == "cutoff":
        out.append(f"end treatment 'cutoff' for every condition (not seed 001's method): {depends}; "
                   f"docs/farfield.md")
    elif opts.end_treatment == "taper":
        out.append(f"end treatment 'taper' over {opts.taper_length:g} L at each end (not seed 001's method): it "
                   f"also removes part of the bow reflection; docs/farfield.md")
    return out


def _tails(panels, nu, Dq, Dm, Rq, Rm, ell, meth, free, opts: FarFieldOptions):
    """The tail sums (235)-(242) of both semi-infinite ranges for every condition and combination.

    nu (n, 2) (NaN: no tail); Dq, Dm, Rq, Rm (n, 2 methods, n_x); ell (n,) ℓ·a. Each tail has its own
    number of terms (:func:`tail_terms`, the coefficients beyond it are exactly zero) and each condition its
    own θ grid (:func:`tail_grid`): conditions are grouped by grid, so a condition's value does not depend
    on the other conditions of the run (with open ends the tails do not converge in the number of terms).
    Returns two dicts (ranges 1 and 4/2) of (n, combos) arrays (the combinations of meth, free), zero where there
    is no tail.
    """
    n = nu.shape[0]
    out = [{key: np.zeros((n, len(meth))) for key in _TAIL_KEYS} for _ in range(2)]
    terms = tail_terms(opts.n_fourier, nu)  # (n, 2), 0 where no tail
    has = np.any(terms > 0, axis=1)
    grid = np.where(has, tail_grid(terms.max(axis=1)), 0)  # (n,)
    fm = free[None, :, None]
    blocks = []
    for Mth in np.unique(grid[has], return_index=True)[0]:  # return_index: no numpy.ma import
        members = np.flatnonzero(grid == Mth)
        step = max(1, int(_CHUNK * 1024 // Mth))  # bounds memory: (step, 4, M) complex per array
        blocks += [(int(Mth), members[start:start + step]) for start in range(0, members.size, step)]
    interp = {M: _theta_interpolation(panels, M) for M in dict.fromkeys(M for M, _ in blocks)}

    def block(Mth, sel):  # the conditions ``sel`` on the θ grid Mth: writes their rows of out
        cols, wts, xq = interp[Mth]

        def at_theta(Y):  # (n_s, 2, n_x) station values -> (n_s, 2, M−1) at cos θ_m
            return np.sum(Y[..., cols] * wts, axis=-1)

        el = ell[sel][:, None]
        # Q(cos θ_m): σ7 interpolated as in the Simpson rule, e^{iℓx} exact
        ph = np.exp(1j * el[:, :, None] * xq)  # (n_s, 1, M−1)
        rq = at_theta(Rq[sel])[:, meth]
        rm = at_theta(Rm[sel])[:, meth]
        qt = at_theta(Dq[sel])[:, meth] * ph + np.where(fm, rq, 0.0)  # (n_s, 4, M−1)
        mt = at_theta(Dm[sel])[:, meth] * ph + np.where(fm, rm, 0.0)
        for j in range(2):
            on = terms[sel, j] > 0
            if not np.any(on):
                continue
            rows = sel[on]
            nuj = nu[rows, j][:, None]
            n_max = int(terms[rows, j].max())
            keep = (np.arange(1, n_max + 1)[None, :] <= terms[rows, j][:, None])[:, None, :]  # (n_on, 1, N)
            cn = np.where(keep, fourier_coefficients(qt[on], xq, nuj, n_max), 0.0)
            sn = np.where(keep, fourier_coefficients(mt[on], xq, nuj, n_max), 0.0)
            for key, v in tail_sums(cn, sn, nuj).items():
                out[j][key][rows] = v

    _share(block, blocks)
    return out


def _share(fn, tasks):
    """``fn(*t)`` for every t of ``tasks`` (each writes its own rows): every other one on the helper thread
    when a core is free (engine.native.spare_core). A task is the same computation wherever it runs, so the
    results are the one-thread bits (tests/test_farfield_batch.py)."""
    if len(tasks) > 1 and use_parallel():
        later = [helper_thread().submit(fn, *t) for t in tasks[1::2]]
        try:
            for t in tasks[::2]:
                fn(*t)
        finally:
            for f in later:
                f.result()
    else:
        for t in tasks:
            fn(*t)


_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def steady_forces_all(inputs: KochinInputs, rho: float | None = None, options: FarFieldOptions | None = None):
    """:class:`SteadyForces` for every (method, motion), computed together (one set of k-nodes)."""
    return _forces(inputs, *_checked(rho, options), COMBOS)


def _checked(rho, options):
    """(rho, options) validated: the density (None: engine.constants.RHO) and the options (None: the defaults)."""
    opts = (options or FarFieldOptions()).validate()
    rho, _ = resolve(rho, None)
    if not (math.isfinite(rho) and rho > 0):
        raise InputError.single("rho", rho, "a water density > 0 kg/m³")
    return rho, opts


def _forces(inputs: KochinInputs, rho: float, opts: FarFieldOptions, combos):
    """{(method, motion): SteadyForces} of ``combos``, from the one cached :class:`_Plan` of (inputs, opts)."""
    g = float(inputs.g)
    per = _CACHE.setdefault(inputs, {})
    if opts not in per:
        per[opts] = _compute(inputs, opts)
    out, a = per[opts].fill(combos)
    res = {}
    for i, (m, mo) in enumerate(COMBOS):
        if (m, mo) not in combos:
            continue
        res[(m, mo)] = SteadyForces(
            added_resistance=rho * g * a * out["R"][:, i],
            sway_force=rho * g * a * out["Y"][:, i],
            yaw_moment=rho * g * a**2 * out["N"][:, i],
            method=m, motion=mo, rho=rho, g=g, L=float(inputs.L), B=float(inputs.B), notes=out["notes"])
    return res


def steady_forces(inputs: KochinInputs, method: str = "exact", motion: str = "free", rho: float | None = None,
                  options: FarFieldOptions | None = None) -> SteadyForces:
    """Added resistance, steady sway force and yaw moment, seed 001 (146)-(148), for every condition.

    Parameters
    ----------
    inputs : KochinInputs
        The strip run's sectional source strengths and conditions (``StripResult.kochin_inputs``).
    method : {'exact', 'nsm'}, default 'exact'
        Picks the diffraction Kochin functions (and the free body's motions).
    motion : {'free', 'fixed'}, default 'free'
        ``'free'`` superposes the radiation with the motions (138); ``'fixed'`` keeps the diffraction
        only.
    rho : float, optional
        Water density, kg/m³ (None: ``engine.constants.RHO``).
    options : FarFieldOptions, optional
        Numerical settings of the k-integrals (None: the defaults).

    Returns
    -------
    SteadyForces
        R̄, Ȳ, N̄ per ζa², each (n_cond,), with the notes on NaN conditions and the end treatment.

    Raises
    ------
    engine.InputError
        For an unknown ``method`` or ``motion``, invalid ``options`` or a ``rho`` that is not > 0.

    Notes
    -----
    The k-nodes and the node layout are computed on the first call and cached on ``inputs`` (per
    options), with each (method, motion) evaluated when first asked for; a combination gets the same
    bits alone as with the others, so the cache does not change what later calls return. ω < 0 (seed 001 Note 1 region
    III) is computed as the same flow at |ω| (conjugated strengths, heading β + π); conditions that
    failed upstream, have ω = 0 or |τ| = 1/4 exactly are NaN. By default (``end_treatment="auto"``) a
    condition with an open end (Q or M ≠ 0 at an end station) is computed with the cut-off instead of
    seed 001's tails, which do not converge there (docs/farfield.md, "Open ends"). Each condition's value
    is independent of the other conditions in ``inputs`` (docs/farfield.md, "Batch independence").

    Examples
    --------
    >>> from seasheet import engine
    >>> from seasheet.engine.farfield import steady_forces
    >>> hull = engine.example_hull("modified-wigley").with_sections(20)
    >>> run = engine.solve_strip(hull, engine.Conditions(froude=0.15, headings_deg=180, wavelength_ratios=1.0),
    ...                          engine.StripOptions(n_panels=10))
    >>> steady_forces(run.kochin_inputs, "exact", "free", rho=run.rho).added_resistance.shape
    (1,)
    """
    check_choice(method, motion)
    return _forces(inputs, *_checked(rho, options), ((method, motion),))[(method, motion)]
