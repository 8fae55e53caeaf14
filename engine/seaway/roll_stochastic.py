"""Stochastic linearisation of the viscous roll damping in one sea state (issue 15 item 3; docs/seaway.md).

A strip run with ``roll_damping='ikeda'`` or ``'simplified'`` linearises the amplitude-dependent damping at
one roll amplitude (or per regular-wave amplitude). In a sea state the roll velocity is a Gaussian process,
and equal mean dissipation (Roberts & Spanos) replaces B1 φ̇ + B2 φ̇|φ̇| by

    B44,eq = B1 + √(8/π) σ_φ̇ B2,        σ_φ̇² = Σ_k W_k ∫ ω_e² |X4(ω, μ_k; B44,eq)|² S(ω) dω        (1)

per (speed, main heading) of the run, over the run's headings with the spreading weights W (SEAWAY.md
(18)). With Ikeda's components, which are equivalent linear values B(ω, φ_a) = B1 + (8/3π) ω φ_a B2, (1)
is the components evaluated at φ_eq = √(9π/8) σ_φ̇ / |ω_e| (engine/roll/linearise.py, STOCHASTIC_FACTOR).
The components that are not exactly affine in φ_a (Kato's turbulent friction term ∝ φ_a^0.772, the keels'
hull-pressure coefficient) are evaluated at the same φ_eq: the secant through φ_eq.

Per iteration only the three roll-coupled equations (sway, roll, yaw) are re-solved, on the run's own
conditions, from the strip result's coefficient matrices (``result.roll_damping._A``, the lateral system
without viscous b44, as :meth:`engine.roll.strip.RollLinearisation.rao_roll` uses) and the run's exciting
force of the chosen method about G: no 2D solve. The roll RAO is interpolated onto the seaway's ω grid by
the same linear rule as :mod:`engine.seaway.transfers`. σ_φ̇ is found by linearise.consistent (regula falsi
on log σ, tolerance linearise.TOL relative, at most linearise.MAX_ITER evaluations); a condition that misses
it is reported in the notes and in ``converged``, never hidden.

Vertical motions do not couple with roll (port-starboard symmetric hull) and keep the run's values; the
mean steady forces stay those of the run's linearisation (their far field is not re-evaluated; stated in
the notes). A condition whose equivalent damping equals the run's bit for bit (a model without an
amplitude-dependent part) keeps the run's RAO unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import InputError
from ..roll import linearise
from ..strip import to_g
from .spreading import mirrored_headings
from .transfers import MIRROR_SIGN, _interp_series

MODES = ("run", "stochastic")
_LAT = [1, 3, 5]


@dataclass(frozen=True, eq=False)
class RollLinearisationInfo:
    """Which roll linearisation a seaway result's statistics hold, per (speed, main heading).

    ``mode`` 'run' (the strip run's own: ``run_label``) or 'stochastic'. For 'stochastic':
    ``sigma_roll_velocity`` σ_φ̇ (rad/s) and ``sigma_roll`` σ_φ (rad) the damping was linearised at,
    ``roll_amplitude`` the equivalent amplitude √(9π/8)·σ_φ (rad: φ_eq at the mean roll frequency
    σ_φ̇/σ_φ), ``converged`` and ``iterations`` of the fixed point (n_speed, n_heading).
    """

    mode: str
    run_label: str
    sigma_roll_velocity: np.ndarray | None = None
    sigma_roll: np.ndarray | None = None
    roll_amplitude: np.ndarray | None = None
    converged: np.ndarray | None = None
    iterations: np.ndarray | None = None

    def describe(self) -> str:
        """One line for notes, tables and sheets."""
        if self.mode == "run" or self.sigma_roll_velocity is None:
            return f"roll linearisation: the strip run's ({self.run_label})"
        ok = np.isfinite(self.roll_amplitude)
        amp = np.degrees(self.roll_amplitude[ok])
        rng = f"{amp.min():.3g}-{amp.max():.3g}°" if amp.size else "none finite"
        it = self.iterations[ok]
        return (f"roll linearisation: stochastic in this sea state (B_eq = B1 + √(8/π) σ_φ̇ B2), equivalent roll "
                f"amplitude √(9π/8) σ_φ {rng} over speeds and headings, {int(it.max()) if it.size else 0} "
                f"iterations at most (tolerance {linearise.TOL:g}), "
                f"{int(np.sum(~self.converged & ok))} condition(s) not converged")

    def label(self, i_speed: int, i_heading: int) -> str:
        """The label of the roll statistics at one condition."""
        if self.mode == "run" or self.sigma_roll_velocity is None:
            return f"run's linearisation ({self.run_label})"
        a = math.degrees(float(self.roll_amplitude[i_speed, i_heading]))
        s = float(self.sigma_roll_velocity[i_speed, i_heading])
        c = "" if bool(self.converged[i_speed, i_heading]) else ", NOT converged"
        return f"stochastic at σ_φ̇ {s:.3g} rad/s, φ_eq {a:.3g}° ({int(self.iterations[i_speed, i_heading])} it.{c})"


def run_label(result) -> str:
    """How the strip run linearised its roll damping, in a few words."""
    rl = getattr(result, "roll_damping", None)
    if rl is None:
        o = getattr(result, "options", None)
        rd = getattr(o, "roll_damping", "none") if o is not None else "none"
        return f"roll_damping={rd!r}, no amplitude-dependent damping"
    if rl.mode == "regular waves":
        return f"{rl.method}, regular waves of amplitude {rl.wave_amplitude_m:g} m"
    return f"{rl.method}, roll amplitude {math.degrees(float(np.nanmax(rl.roll_amplitude))):.3g}°"


def _solve(A, E):
    """(…, 3) lateral motions of (…, 3, 3) A X = E, NaN where not finite."""
    ok = np.all(np.isfinite(A), axis=(-2, -1)) & np.all(np.isfinite(E), axis=-1)
    X = np.full(E.shape, np.nan + 0j)
    if np.any(ok):
        X[ok] = np.linalg.solve(A[ok], E[ok][..., None])[..., 0]
    return X


class StochasticRoll:
    """The pieces of one strip run that the stochastic linearisation re-uses for every sea state."""

    def __init__(self, result, tr, method="exact"):
        rl = getattr(result, "roll_damping", None)
        self.result, self.tr, self.rl, self.label = result, tr, rl, run_label(result)
        if rl is None:
            return
        shape = tuple(rl.shape)
        self.shape = shape
        self.A = rl._A.reshape(shape + (3, 3))
        self.E = result.exciting(method)[..., _LAT]
        self.we = rl._omega.reshape(shape)
        self.U = np.asarray(rl.components.speed).reshape(shape)
        self.phi_run = np.asarray(rl.roll_amplitude).reshape(shape)
        self.model = rl.model()
        p = result.particulars
        lx = float(p.LCG) if p is not None else 0.0
        lz = float(p.OG) if p is not None and math.isfinite(p.OG) else 0.0
        self.R_lat = to_g.transfer_matrix(lx, lz)[np.ix_(_LAT, _LAT)]
        self.rao_run = result.rao(method, about="O")  # (n_s, n_h, n_w, 6)
        self.omega_run = np.asarray(result.omega, float)
        _, self.src, _ = mirrored_headings(result.headings_deg)
        # linear interpolation in ω onto the seaway grid (the rule of transfers._interp_series) as two
        # neighbours and a weight per fine point: no BLAS call for a tiny product (they stall on a busy machine)
        order = np.argsort(self.omega_run)
        ws = self.omega_run[order]
        k = np.clip(np.searchsorted(ws, tr.omega, side="right") - 1, 0, ws.size - 2)
        self.t = (tr.omega - ws[k]) / (ws[k + 1] - ws[k])
        self.i0, self.i1 = order[k], order[k + 1]

    def damping(self, we, phi, U):
        """Viscous B44 of the run's model, summed as engine.roll.RollDamping.viscous sums it."""
        c = self.model.viscous(we, phi, U)
        return c["friction"] + c["eddy"] + c["lift"] + (c["bilge_keel_normal"] + c["bilge_keel_hull"])

    def _roll_fine(self, X4):
        """(…, n_w) roll RAO on the run's ω -> (…, n_f) on the seaway grid; NaN series as transfers does."""
        bad = ~np.all(np.isfinite(X4), axis=-1)
        out = X4[..., self.i0] * (1.0 - self.t) + X4[..., self.i1] * self.t
        if np.any(bad):
            out[bad] = _interp_series(self.omega_run, X4[bad], self.tr.omega)
        return out

    def linearise(self, S, W, long_crested):
        """(roll RAO about G per (speed, main, run heading, ω_run), RollLinearisationInfo, notes) for S, W."""
        n_s, n_h, n_w = self.shape
        Wh = np.zeros((n_h, n_h))  # weight of each run heading (mirror images joined: |X4|² and ω_e agree)
        np.add.at(Wh.T, self.src, W.T)
        if long_crested:
            pairs = np.arange(n_h)[:, None]  # main j uses its own heading only
        else:
            pairs = np.broadcast_to(np.arange(n_h)[None, :], (n_h, n_h))
        h_of = pairs  # (n_main, n_pair)
        A = self.A[:, h_of]  # (n_s, n_main, n_pair, n_w, 3, 3)
        E = self.E[:, h_of]
        we = self.we[:, h_of]
        U = self.U[:, h_of]
        wgt = Wh[np.arange(n_h)[:, None], h_of]  # (n_main, n_pair)
        we_f = self.tr.omega_e[:, : n_h]  # (n_s, n_h, n_f): the run's own headings come first
        we2 = we_f[:, h_of] ** 2  # (n_s, n_main, n_pair, n_f)
        Sq = np.asarray(S, float) * self.tr.weights
        awe = np.maximum(np.abs(we), 1e-12)

        def solve(sig):
            phi = linearise.STOCHASTIC_FACTOR * sig[:, :, None, None] / awe
            b = self.damping(we, phi, U)
            As = A.copy()
            As[..., 1, 1] += 1j * we * b
            return _solve(As, E), b

        def moments(X):
            x4 = self._roll_fine(X[..., 1])
            v = np.abs(x4) ** 2 * Sq
            m0 = np.einsum("sjpf,jp->sj", v, wgt)
            m2 = np.einsum("sjpf,jp->sj", v * we2, wgt)
            return m0, m2

        def F(s):
            X, _ = solve(s.reshape(n_s, n_h))
            return np.sqrt(np.maximum(moments(X)[1], 0.0)).ravel()

        fp = linearise.consistent(F, n_s * n_h, x_min=1e-6, tol=linearise.TOL, max_iter=linearise.MAX_ITER)
        sig = fp.x.reshape(n_s, n_h)
        sig_ok = np.where(np.isfinite(sig), sig, 1e-6)
        X, b = solve(sig_ok)
        m0, m2 = moments(X)
        s_roll = np.sqrt(np.maximum(m0, 0.0))
        finite = np.isfinite(fp.x).reshape(n_s, n_h) & np.isfinite(m0)
        conv = fp.converged.reshape(n_s, n_h) & finite
        # a condition at the run's damping bit for bit keeps the run's motions (no amplitude-dependent part)
        b_run = self.damping(we, self.phi_run[:, h_of], U)
        same = b == b_run
        with np.errstate(invalid="ignore", divide="ignore"):
            amp = np.where(finite, linearise.STOCHASTIC_FACTOR * s_roll, np.nan)
        info = RollLinearisationInfo("stochastic", self.label, np.where(finite, sig, np.nan),
                                     np.where(finite, s_roll, np.nan), amp, conv,
                                     fp.iterations.reshape(n_s, n_h))
        notes = [info.describe() + "; sway, roll and yaw re-solved with it (vertical motions and the mean steady "
                 "forces are the run's)"]
        miss = np.argwhere(~conv)
        if miss.size:
            notes.append(f"stochastic roll linearisation did not converge to {linearise.TOL:g} in "
                         f"{linearise.MAX_ITER} evaluations at (speed, heading) {[tuple(map(int, m)) for m in miss[:10]]}"
                         f"{' …' if len(miss) > 10 else ''}: their statistics are those of the last iterate")
        return X, same, h_of, info, notes

    def transfers_for(self, X, same, h_of, mains):
        """The seaway Transfers with the lateral RAOs linearised for the main headings ``mains`` (X, same,
        h_of from :meth:`linearise`; long-crested: every main heading into one Transfers)."""
        tr = self.tr
        n_h = self.shape[1]
        rao = tr.rao_o.copy()
        for j in mains:
            h = h_of[j]
            keep = same[:, j]  # (n_s, n_pair, n_w)
            lat_o = np.where(keep[..., None], self.rao_run[:, h][..., _LAT], np.einsum("...i,ij->...j", X[:, j], self.R_lat))
            fine = np.moveaxis(_interp_series(self.omega_run, np.moveaxis(lat_o, -1, -2), tr.omega), -2, -1)
            unchanged = np.all(keep, axis=-1)  # (n_s, n_pair): the run's interpolated values stay bit for bit
            for k, hk in enumerate(self.src):  # mirrored per transfers._extend
                for p in np.flatnonzero(h == hk):
                    sign = MIRROR_SIGN[_LAT] if k >= n_h else 1.0
                    for s in np.flatnonzero(~unchanged[:, p]):
                        rao[s, k][..., _LAT] = fine[s, p] * sign
        return replace(tr, rao_o=rao)


class PerMainResponses:
    """ResponseSets of a short-crested stochastic linearisation, one per main heading (its own damping):
    the interface of :class:`engine.seaway.responses.ResponseSet` that SeawayResult uses, row j from set j."""

    def __init__(self, sets):
        self.sets = list(sets)
        first = self.sets[0]
        self.transfers, self.names, self.points = first.transfers, first.names, first.points

    def index(self, name):
        return self.sets[0].index(name)

    def _rows(self, call):
        rows = [call(rs, j) for j, rs in enumerate(self.sets)]
        return {n: np.concatenate([r[n] for r in rows], axis=-1) for n in rows[0]}

    def moments(self, S, W):
        return self._rows(lambda rs, j: rs.moments(S, W[j:j + 1]))

    def moments_of(self, i, S, W):
        return self._rows(lambda rs, j: rs.moments_of(i, S, W[j:j + 1]))

    def moments_scatter(self, S_t, W):
        rows = [rs.moments_scatter(S_t, W[j:j + 1]) for j, rs in enumerate(self.sets)]
        return {n: np.concatenate([r[n] for r in rows], axis=-2) for n in rows[0]}

    def mean_forces(self, S, W):
        return self._rows(lambda rs, j: rs.mean_forces(S, W[j:j + 1]))

    def spectrum_of(self, name, S, W, speed=0):
        return np.concatenate([rs.spectrum_of(name, S, W[j:j + 1], speed) for j, rs in enumerate(self.sets)])


def check_mode(roll_linearisation) -> str:
    """'run' or 'stochastic', else engine.InputError naming ``roll_linearisation``."""
    if roll_linearisation not in MODES:
        raise InputError.single("roll_linearisation", roll_linearisation, "'run' or 'stochastic'")
    return roll_linearisation
