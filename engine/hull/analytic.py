"""Hull shapes: the common interface and the analytic forms (Wigley family, box).

A *shape* is the geometry only (no mass, no density). Axes are seed 001's: x forward from midship,
y starboard, z down from the still waterline; a = L/2, b = B/2.
Every shape gives the panel sections of :class:`engine.geometry.PanelSet` and its hydrostatic
integrals (:meth:`Shape.integrals`, dimensional, about O).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError, Problems
from .spacing import fractions, resample_polyline
from .validate import finite_number

MAX_LENGTH = 1e4  # m: anything longer is a unit mistake


MIN_LENGTH = 1e-4  # m
MAX_RATIO = 1e4  # largest ratio between two of L, B, d


def check_dims(p: Problems, **dims) -> None:
    """A problem for each dimension that is not a finite length in [0.1 mm, 10 km], and for proportions
    beyond 1 : 10⁴ (both would overflow the geometry's powers)."""
    ok = {}
    for k, v in dims.items():
        if finite_number(v) and MIN_LENGTH <= v <= MAX_LENGTH:
            ok[k] = float(v)
        else:
            p.add(k, v, f"a finite length from {MIN_LENGTH:g} m to {MAX_LENGTH:g} m")
    if len(ok) == len(dims) and len(ok) > 1:
        big, small = max(ok, key=ok.get), min(ok, key=ok.get)
        if ok[big] > MAX_RATIO * ok[small]:
            p.add(f"{big}, {small}", (ok[big], ok[small]), f"proportions within 1 : {MAX_RATIO:g}")

# Gauss-Legendre rule on [0, 1]; 48 points integrate polynomials to degree 95 exactly (the Wigley
# integrands reach degree 11 in ζ and 12 in ξ: η₀³ for I_T).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(48)
_GL_X, _GL_W = 0.5 * (_GL_X + 1.0), 0.5 * _GL_W


class Shape:
    """Geometry of a hull: subclasses fill the attributes and the three methods."""

    kind = "shape"
    L: float
    B: float
    d: float
    x_aft: float
    x_fwd: float

    def sections(self, x: np.ndarray, n_panels: int, spacing: str):
        """Panel nodes and normals at stations ``x`` (n_sec,).

        Returns y, z: (n_sec, N+1) keel -> waterline; nx: (n_sec, N) at the panel midpoints;
        degenerate: (n_sec,) bool.
        """
        raise NotImplementedError

    def integrals(self) -> dict[str, float]:
        """Dimensional hydrostatic integrals: volume, aw, lcb, lcf, ob (depth of B), it (about the
        centre line), il_o (about the y axis through O), am (midship area), bwl (max waterline breadth)."""
        raise NotImplementedError

    def to_dict(self) -> dict:
        """The shape's definition for the project file (inverse: ``shape_from_dict``)."""
        raise NotImplementedError


class EtaShape(Shape):
    """A shape given as y = b·η(ξ, ζ), ξ = x/a, ζ = z/d, with η ≥ 0 on ξ ∈ [−1, 1], ζ ∈ [0, 1].

    Panel nodes are placed by arc length along the exact contour (uniform or cosine fractions of the
    arc length from keel to waterline); each node lies on the surface (y = b·η at the node's depth).
    n_x at a panel midpoint is the x-component of ∇F/|∇F|, F = y/b − η(ξ, ζ) (seed 001 (245)-(246)),
    evaluated on the surface at the midpoint's depth.
    """

    _FINE = np.linspace(1.0, 0.0, 2001)  # ζ samples keel -> waterline for the arc length

    def __init__(self, L: float, B: float, d: float):
        self.L, self.B, self.d = float(L), float(B), float(d)
        self.x_aft, self.x_fwd = -0.5 * self.L, 0.5 * self.L

    # subclasses: η and its partial derivatives (broadcasting over ξ, ζ)
    def eta(self, xi, zeta):
        raise NotImplementedError

    def eta_xi(self, xi, zeta):
        raise NotImplementedError

    def eta_zeta(self, xi, zeta):
        raise NotImplementedError

    def _fine_zeta(self) -> np.ndarray:
        return self._FINE

    def sections(self, x, n_panels, spacing):
        a, b, d = 0.5 * self.L, 0.5 * self.B, self.d
        xi = np.clip(np.asarray(x, dtype=float) / a, -1.0, 1.0)[:, None]  # (n_sec, 1)
        zf = self._fine_zeta()[None, :]  # (1, M)
        yf = b * np.clip(self.eta(xi, zf), 0.0, None)  # (n_sec, M)
        zfd = np.broadcast_to(d * zf, yf.shape)
        t = fractions(n_panels, spacing)
        _, z, _ = resample_polyline(yf, zfd, t)  # nodes by arc length; y recomputed on the surface
        z[:, 0], z[:, -1] = d, 0.0
        y = b * np.clip(self.eta(xi, z / d), 0.0, None)  # (n_sec, N+1)
        y[:, 0] = 0.0
        degenerate = yf.max(axis=1) <= 1e-12 * self.B
        zm = 0.5 * (z[:, 1:] + z[:, :-1]) / d  # (n_sec, N) midpoint depths ζ
        gx = -self.eta_xi(xi, zm) / a  # ∇F, F = y/b − η: seed 001 (246)
        gy = np.full_like(gx, 1.0 / b)
        gz = -self.eta_zeta(xi, zm) / d
        nx = gx / np.sqrt(gx**2 + gy**2 + gz**2)
        return y, z, nx, degenerate

    def integrals(self):
        a, b, d = 0.5 * self.L, 0.5 * self.B, self.d
        xq = np.concatenate([_GL_X - 1.0, _GL_X])  # ξ on [−1, 0] ∪ [0, 1]
        wx = np.concatenate([_GL_W, _GL_W])
        zq, wz = self._zeta_rule()
        E = self.eta(xq[:, None], zq[None, :])  # (n_ξ, n_ζ)
        m0 = wx @ E @ wz  # ∫∫ η dξ dζ
        mx = (wx * xq) @ E @ wz
        mz = wx @ E @ (wz * zq)
        e0 = self.eta(xq, 0.0)  # waterline η(ξ, 0)
        w0, w1, w2, w3 = wx @ e0, wx @ (xq * e0), wx @ (xq**2 * e0), wx @ e0**3
        em = self.eta(0.0, zq)
        return {
            "volume": 2.0 * a * b * d * m0,
            "lcb": a * mx / m0,
            "ob": d * mz / m0,
            "aw": 2.0 * a * b * w0,
            "lcf": a * w1 / w0,
            "it": (2.0 / 3.0) * a * b**3 * w3,
            "il_o": 2.0 * a**3 * b * w2,
            "am": 2.0 * b * d * float(wz @ em),
            "bwl": 2.0 * b * float(np.max(self.eta(np.linspace(-1, 1, 2001), 0.0))),
        }

    def _zeta_rule(self):
        return _GL_X, _GL_W


class WigleyShape(EtaShape):
    """η = (1−ζ²)(1−ξ²)(1+c2 ξ²) + α ζ²(1−ζ⁸)(1−ξ²)⁴: seed 001 (244) with c2 = 0.2, α = 1."""

    kind = "wigley"

    def __init__(self, L, B, d, c2=0.2, alpha=1.0):
        p = Problems()
        check_dims(p, L=L, B=B, d=d)
        for k, v in (("c2", c2), ("alpha", alpha)):
            if not (finite_number(v) and -0.5 <= v <= 2.0):
                p.add(k, v, "a shape parameter in [-0.5, 2] (c2 = 0.2, alpha = 1: modified Wigley)")
        p.raise_if_any()
        super().__init__(L, B, d)
        self.c2, self.alpha = float(c2), float(alpha)
        grid = self.eta(np.linspace(-0.999, 0.999, 101)[:, None], np.linspace(0.0, 0.999, 51)[None, :])
        if grid.min() < 0:
            raise InputError.single("c2, alpha", (c2, alpha), "parameters that keep the half-breadth η ≥ 0")

    def eta(self, xi, zeta):
        xi, zeta = np.asarray(xi, float), np.asarray(zeta, float)
        q = 1.0 - xi**2
        return (1.0 - zeta**2) * q * (1.0 + self.c2 * xi**2) + self.alpha * zeta**2 * (1.0 - zeta**8) * q**4

    def eta_xi(self, xi, zeta):
        # −∂η/∂ξ = 2ξ{(1−ζ²)(1 − c2 + 2 c2 ξ²) + 4α ζ²(1−ζ⁸)(1−ξ²)³}: seed 001 (246) (c2 = 0.2: 0.8 + 0.4ξ²)
        xi, zeta = np.asarray(xi, float), np.asarray(zeta, float)
        q = 1.0 - xi**2
        return -2.0 * xi * ((1.0 - zeta**2) * (1.0 - self.c2 + 2.0 * self.c2 * xi**2)
                            + 4.0 * self.alpha * zeta**2 * (1.0 - zeta**8) * q**3)

    def eta_zeta(self, xi, zeta):
        # −∂η/∂ζ = 2ζ(1−ξ²){1 + c2 ξ² − α(1−5ζ⁸)(1−ξ²)³}: seed 001 (246)
        xi, zeta = np.asarray(xi, float), np.asarray(zeta, float)
        q = 1.0 - xi**2
        return -2.0 * zeta * q * (1.0 + self.c2 * xi**2 - self.alpha * (1.0 - 5.0 * zeta**8) * q**3)

    def to_dict(self):
        return {"kind": self.kind, "L": self.L, "B": self.B, "d": self.d, "c2": self.c2, "alpha": self.alpha}


class BoxShape(Shape):
    """A rectangular barge: every section a rectangle b × d from x = −L/2 to L/2 (n_x = 0 on them).

    The end walls are not sections (strip theory integrates sections only; docs/strip.md, "Ends").
    Panel nodes run keel → bilge corner → waterline by arc length; the corner is always a node.
    """

    kind = "box"

    def __init__(self, L, B, d):
        p = Problems()
        check_dims(p, L=L, B=B, d=d)
        p.raise_if_any()
        self.L, self.B, self.d = float(L), float(B), float(d)
        self.x_aft, self.x_fwd = -0.5 * self.L, 0.5 * self.L

    def sections(self, x, n_panels, spacing):
        b, d = 0.5 * self.B, self.d
        n = np.asarray(x, dtype=float).size
        # split the panels between bottom and side in proportion to their lengths (at least 1 each)
        nb = int(min(max(round(n_panels * b / (b + d)), 1), n_panels - 1))
        tb, ts = fractions(nb, spacing), fractions(n_panels - nb, spacing)
        y1 = np.concatenate([b * tb, np.full(n_panels - nb, b)])
        z1 = np.concatenate([np.full(nb + 1, d), d * (1.0 - ts[1:])])
        y = np.broadcast_to(y1, (n, n_panels + 1)).copy()
        z = np.broadcast_to(z1, (n, n_panels + 1)).copy()
        return y, z, np.zeros((n, n_panels)), np.zeros(n, dtype=bool)

    def integrals(self):
        L, B, d = self.L, self.B, self.d
        return {"volume": L * B * d, "lcb": 0.0, "ob": 0.5 * d, "aw": L * B, "lcf": 0.0,
                "it": L * B**3 / 12.0, "il_o": B * L**3 / 12.0, "am": B * d, "bwl": B}

    def to_dict(self):
        return {"kind": self.kind, "L": self.L, "B": self.B, "d": self.d}
