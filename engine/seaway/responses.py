"""The responses the statistics cover, as complex transfer functions on (speed, heading, ω), and their
spectral moments in wave frequency (SEAWAY.md (18)):

    m_n,r = Σ_k W_k ∫ |ω_e(ω, μ_k)|ⁿ |H_r(ω, μ_k)|² S(ω) dω

(no Jacobian, no special case for following seas where three wave frequencies share one |ω_e|; the
heading weights W come from :func:`engine.seaway.spreading.heading_weights`). The ω integral is the
trapezoidal rule on the transfers' grid, whose upper end is the cut-off of every moment, m4 included.

Names (units SI; rotations in rad):

- ``surge``, ``sway``, ``heave``, ``roll``, ``pitch``, ``yaw``: the motions of G;
- per point P: ``vertical_displacement@P``, ``vertical_velocity@P``, ``vertical_acceleration@P``,
  ``lateral_displacement@P``, ``lateral_acceleration@P`` (−ω_e² s_y), ``lateral_acceleration_felt@P``
  (with −g·η4), ``relative_motion@P`` and ``relative_velocity@P`` (against the undisturbed incident wave).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..variables import DOF
from . import points as pts

MOMENT_ORDERS = (0, 1, 2, 4)

POINT_RESPONSES = {
    "vertical_displacement": "m", "vertical_velocity": "m/s", "vertical_acceleration": "m/s²",
    "lateral_displacement": "m", "lateral_acceleration": "m/s²", "lateral_acceleration_felt": "m/s²",
    "relative_motion": "m", "relative_velocity": "m/s",
}
DOF_UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}
_LATERAL = ("lateral_displacement", "lateral_acceleration", "lateral_acceleration_felt")


def unit_of(name: str) -> str:
    """The SI unit of response ``name``."""
    base = name.split("@")[0]
    if base in DOF_UNITS:
        return DOF_UNITS[base]
    if base in POINT_RESPONSES:
        return POINT_RESPONSES[base]
    raise InputError.single("response", name, "a DOF name or '<response>@<point>' with <response> one of "
                            + ", ".join(POINT_RESPONSES))


def transfer_functions(tr, points=()) -> dict:
    """{name: complex (n_speed, n_ext, n_omega)} of every response of the module docstring."""
    we = tr.omega_e
    beta = np.radians(tr.headings_ext_deg)[None, :, None]
    k0 = tr.k0[None, None, :]
    rao = tr.rao_o
    out = {}
    sG = pts.displacement(rao, tr.G_o)
    for j, name in enumerate(DOF):
        if not tr.available[j]:
            out[name] = np.full(we.shape, np.nan + 0j)
        else:
            out[name] = sG[..., j] if j < 3 else rao[..., j]
    lateral_ok = all(tr.available[j] for j in (1, 3, 5))
    vert = rao if lateral_ok else np.where(np.array(tr.available), rao, 0.0)  # formula side: omit y·roll
    for p in points:
        s = pts.displacement(vert, p.r)
        sz = s[..., 2]
        out[f"vertical_displacement@{p.name}"] = sz
        out[f"vertical_velocity@{p.name}"] = 1j * we * sz
        out[f"vertical_acceleration@{p.name}"] = -(we**2) * sz
        rel = pts.relative_motion(sz, k0, p.x_m, p.y_m, beta)
        out[f"relative_motion@{p.name}"] = rel
        out[f"relative_velocity@{p.name}"] = 1j * we * rel
        if lateral_ok:
            sy = pts.displacement(rao, p.r)[..., 1]
            out[f"lateral_displacement@{p.name}"] = sy
            out[f"lateral_acceleration@{p.name}"] = -(we**2) * sy
            out[f"lateral_acceleration_felt@{p.name}"] = pts.lateral_felt(sy, rao[..., 3], we, tr.g)
        else:
            for n in _LATERAL:
                out[f"{n}@{p.name}"] = np.full(we.shape, np.nan + 0j)
    return out


@dataclass(frozen=True, eq=False)
class ResponseSet:
    """The weighted response spectra of one Transfers and point set, ready for any wave spectrum.

    ``kernel[n]`` (n_resp, n_speed, n_ext, n_omega) = |ω_e|ⁿ |H|² q_ω (q the trapezoidal weights), so
    m_n = Σ_k W Σ_ω kernel S: one contraction per spectrum (or per column of a scatter diagram).
    """

    transfers: object
    names: tuple
    kernel: dict
    steady_kernel: dict
    points: tuple
    bad: np.ndarray
    """(n_resp, n_speed, n_ext) True where a transfer is NaN (not computed): a statistic that weights it is NaN."""
    steady_bad: dict

    @classmethod
    def build(cls, tr, points=()) -> ResponseSet:
        """Precompute the kernels of every response of :func:`transfer_functions`."""
        H = transfer_functions(tr, points)
        names = tuple(H)
        H2 = np.stack([np.abs(H[n]) ** 2 for n in names])  # (n_resp, n_s, n_ext, n_w)
        awe = np.abs(tr.omega_e)[None]
        q = tr.weights
        bad = np.isnan(H2).any(axis=-1)
        H2 = np.where(np.isnan(H2), 0.0, H2)
        kernel = {n: H2 * awe**n * q for n in MOMENT_ORDERS}
        steady_bad = {n: np.isnan(v).any(axis=-1) for n, v in tr.steady.items()}
        steady_kernel = {n: 2.0 * np.nan_to_num(v) * q for n, v in tr.steady.items()}  # SEAWAY.md (34): factor 2
        return cls(tr, names, kernel, steady_kernel, tuple(points), bad, steady_bad)



    def index(self, name) -> int:
        """Position of response ``name``; engine.InputError listing the names otherwise."""
        try:
            return self.names.index(name)
        except ValueError:
            unit_of(name)  # a malformed name says what is allowed
            raise InputError.single("response", name, "one of " + ", ".join(self.names)) from None

    def moments(self, S, W) -> dict:
        """{n: (n_resp, n_speed, n_main)} for S (n_omega,) and heading weights W (n_main, n_ext): one matrix
        product with the heading-weighted kernel (cached per W: an edit of Hs or Tp costs only this)."""
        KW, hit = self._weighted(W)
        m = KW @ np.asarray(S, float)  # (n_order, n_resp, n_s, n_main)
        m = np.where(hit[None], np.nan, m)
        return {n: m[i] for i, n in enumerate(self.kernel)}

    def moments_of(self, i, S, W) -> dict:
        """{n: (n_speed, n_main)} of response index ``i`` alone."""
        KW, hit = self._weighted(W)
        m = KW[:, i] @ np.asarray(S, float)  # (n_order, n_s, n_main)
        m = np.where(hit[i][None], np.nan, m)
        return {n: m[k] for k, n in enumerate(self.kernel)}

    def moments_scatter(self, S_t, W) -> dict:
        """{n: (n_resp, n_speed, n_main, n_T)} for spectra S_t (n_T, n_omega): Σ_ω first (one product over
        the stacked kernel), then Σ_k, unless the heading-weighted kernel of W is cached already."""
        S_t = np.asarray(S_t, float)
        cache = self.__dict__.get("_w_cache", {})
        key = (W.shape, W.tobytes())
        if key in cache:
            KW, hit = cache[key]
            m = KW @ S_t.T  # (n_order, n_resp, n_s, n_main, n_T)
        else:
            stack = np.stack([self.kernel[n] for n in self.kernel])
            per_k = stack @ S_t.T  # (n_order, n_resp, n_s, n_ext, n_T)
            m = np.swapaxes(np.matmul(np.swapaxes(per_k, -1, -2), W.T), -1, -2)
            hit = (self.bad.astype(float) @ (W > 0).T.astype(float)) > 0
        m = np.where(hit[None, ..., None], np.nan, m)
        return {n: m[i] for i, n in enumerate(self.kernel)}

    def _weighted(self, W):
        """(Σ_k W_mk kernel_k (n_order, n_resp, n_s, n_main, n_omega), NaN mask (n_resp, n_s, n_main)) for W,
        cached for the last two W (a spreading change builds a new one)."""
        cache = self.__dict__.setdefault("_w_cache", {})
        key = (W.shape, W.tobytes())
        if key not in cache:
            stack = np.stack([self.kernel[n] for n in self.kernel])  # (n_order, n_resp, n_s, n_ext, n_w)
            KW = np.ascontiguousarray(np.einsum("orskw,mk->orsmw", stack, W, optimize=True))
            hit = (self.bad.astype(float) @ (W > 0).T.astype(float)) > 0
            if len(cache) >= 2:
                cache.pop(next(iter(cache)))
            cache[key] = (KW, hit)
        return cache[key]

    def mean_forces(self, S, W) -> dict:
        """{name: (n_speed, n_main)} mean steady force 2∫(F/ζa²) S dω (with spreading), SEAWAY.md (34)-(35)."""
        out = {}
        for n, k in self.steady_kernel.items():
            v = (k @ S) @ W.T  # (n_s, n_main)
            hit = (self.steady_bad[n].astype(float) @ (W > 0).T.astype(float)) > 0
            out[n] = np.where(hit, np.nan, v)
        return out

    def spectrum_of(self, name, S, W, speed=0) -> np.ndarray:
        """(n_main, n_omega) response spectrum |H|² S (heading-weighted) per unit ω, at speed index ``speed``."""
        i = self.index(name)
        q = self.transfers.weights
        KW, hit = self._weighted(W)
        with np.errstate(invalid="ignore", divide="ignore"):
            per = np.where(q > 0, KW[0, i, speed] / q, 0.0)  # (n_main, n_w)
        return np.where(hit[i, speed][:, None], np.nan, per * np.asarray(S, float))
