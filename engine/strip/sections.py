"""Section data the strip synthesis integrates over: panel quadrature and longitudinal weights.

Built once per hull from an :class:`engine.geometry.PanelSet`. Every section integral of the strip
synthesis is a sum over the starboard panels doubled by symmetry (seed 001 (68), (82)): a quantity
even in y integrates to twice the half-contour sum; an odd pair (φ odd, n_j odd) likewise.
Integrals along x use Simpson's rule on the stations (equal or unequal spacing).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import PanelSet

# Gauss-Legendre points per panel for integrals of the incident wave over a panel, seed 001 (42)-(44):
# a panel spans at most k0·Δs ≈ 0.3 rad in the shortest waves used, so 4 points are exact to ~1e-10.
_N_GAUSS = 4


def simpson_weights(x: np.ndarray) -> np.ndarray:
    """Composite Simpson weights on ascending stations ``x`` (n,), unequal spacing allowed.

    With an odd number of intervals the last one is integrated by the trapezoid rule.
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    w = np.zeros(n)
    if n < 2:
        return w
    m = (n - 1) // 2 * 2  # intervals covered by Simpson pairs
    for i in range(0, m, 2):  # pairs of intervals (short loop over stations, not panels)
        h0, h1 = x[i + 1] - x[i], x[i + 2] - x[i + 1]
        hs = h0 + h1
        w[i] += hs / 6.0 * (2.0 - h1 / h0)
        w[i + 1] += hs**3 / (6.0 * h0 * h1)
        w[i + 2] += hs / 6.0 * (2.0 - h0 / h1)
    if m < n - 1:
        h = x[-1] - x[-2]
        w[-2] += 0.5 * h
        w[-1] += 0.5 * h
    return w


@dataclass(frozen=True, eq=False)
class SectionData:
    """Per-panel geometry of all sections; shapes (n_sec, N) unless stated."""

    x: np.ndarray  # (n_sec,) station positions, m
    wx: np.ndarray  # (n_sec,) Simpson weights along x (zero at degenerate stations)
    live: np.ndarray  # (n_sec,) False at zero-area stations
    ds: np.ndarray  # panel lengths, m
    ym: np.ndarray  # panel midpoints
    zm: np.ndarray
    nx: np.ndarray  # outward 3D normal x-component
    ny: np.ndarray  # outward in-plane normal (seed 001 (33))
    nz: np.ndarray
    n4: np.ndarray  # y n_z − z n_y at the midpoint (seed 001 (16))
    b: np.ndarray  # (n_sec,) waterline half-breadth, m
    area: np.ndarray  # (n_sec,) full section area, m²
    yq: np.ndarray  # (n_sec, N, q) Gauss points on each panel
    zq: np.ndarray
    wq: np.ndarray  # (n_sec, N, q) Gauss weights × panel length, m

    @property
    def n_sections(self) -> int:
        """Number of stations."""
        return int(self.x.size)

    @property
    def normals(self) -> np.ndarray:
        """(4, n_sec, N) [n_x, n_y, n_z, n_4]: the body-condition right-hand sides of φ1..φ4."""
        return np.stack([self.nx, self.ny, self.nz, self.n4])


def section_data(panels: PanelSet) -> SectionData:
    """Quadrature data of a PanelSet (vectorised over sections and panels)."""
    y, z = np.asarray(panels.y, float), np.asarray(panels.z, float)
    ds = panels.lengths
    ym, zm = panels.midpoints
    ny, nz = panels.normals_2d
    nx = np.asarray(panels.nx, float)
    live = ~np.asarray(panels.degenerate, bool)
    # drop panels of zero length (their normals are undefined); they carry no weight
    ds = np.where(ds > 0, ds, 0.0)
    t, w = np.polynomial.legendre.leggauss(_N_GAUSS)
    s = 0.5 * (t + 1.0)  # (q,) fractions along each panel
    yq = y[:, :-1, None] + (y[:, 1:] - y[:, :-1])[:, :, None] * s
    zq = z[:, :-1, None] + (z[:, 1:] - z[:, :-1])[:, :, None] * s
    wq = 0.5 * ds[:, :, None] * w
    x = np.asarray(panels.x, float)
    wx = simpson_weights(x) * live
    area = np.where(live, panels.area, 0.0)
    zero = ~live[:, None]
    return SectionData(
        x=x, wx=wx, live=live, ds=np.where(zero, 0.0, ds), ym=ym, zm=zm,
        nx=np.where(zero, 0.0, nx), ny=np.where(zero, 0.0, ny), nz=np.where(zero, 0.0, nz),
        n4=np.where(zero, 0.0, ym * nz - zm * ny), b=np.where(live, panels.half_breadth, 0.0), area=area,
        yq=yq, zq=zq, wq=np.where(zero[:, :, None], 0.0, wq),
    )


@dataclass(frozen=True, eq=False)
class AreaQuadrature:
    """Quadrature over the starboard half of section areas (fan of signed triangles, 4 × 4 Gauss each)."""

    x: np.ndarray  # (n,) station positions, m
    yq: np.ndarray  # (n, n_q) points over the starboard half of each section area
    zq: np.ndarray
    wq: np.ndarray  # (n, n_q) weights, m² (they sum to the half area; zero on degenerate sections)


def area_quadrature(panels: PanelSet, idx=None) -> AreaQuadrature:
    """Quadrature over the half areas of sections ``idx`` (all by default), vectorised.

    The half section (contour keel -> waterline closed through the origin) is split into the signed
    triangles (O, P_i, P_{i+1}); Gauss-Legendre 4 × 4 on the collapsed square of each triangle
    integrates any smooth function over the polygon, convex or not (a bulb section).
    """
    idx = np.arange(panels.n_sections) if idx is None else np.asarray(idx, int)
    y, z = np.asarray(panels.y, float)[idx], np.asarray(panels.z, float)[idx]  # (n, N+1)
    t, w = np.polynomial.legendre.leggauss(4)
    u, wu = 0.5 * (t + 1.0), 0.5 * w
    U, V = np.meshgrid(u, u, indexing="ij")  # (4, 4)
    W = np.outer(wu, wu) * U  # Jacobian factor u of the collapsed square
    y0, z0, dy, dz = y[:, :-1], z[:, :-1], np.diff(y, axis=1), np.diff(z, axis=1)
    two_a = y0 * z[:, 1:] - z0 * y[:, 1:]  # (n, N) twice the signed triangle areas
    sgn = np.where(two_a.sum(1, keepdims=True) >= 0, 1.0, -1.0)
    # points p = u (P_i + v d_i): (n, N, 4, 4)
    py = U * (y0[..., None, None] + V * dy[..., None, None])
    pz = U * (z0[..., None, None] + V * dz[..., None, None])
    pw = sgn[..., None, None] * two_a[..., None, None] * W
    n = idx.size
    return AreaQuadrature(np.asarray(panels.x, float)[idx], py.reshape(n, -1), pz.reshape(n, -1),
                          pw.reshape(n, -1))


@dataclass(frozen=True, eq=False)
class EndWalls:
    """Quadrature over the immersed end sections (transom, bulb cut at the last station)."""

    x: np.ndarray  # (n_end,) station positions, m
    sign: np.ndarray  # (n_end,) outward n_x of the wall: −1 at the aft end, +1 at the forward end
    index: np.ndarray  # (n_end,) station index of each wall (0 or n_sec − 1)
    yq: np.ndarray  # (n_end, n_q) quadrature points over the starboard half of the wall
    zq: np.ndarray
    wq: np.ndarray  # (n_end, n_q) weights, m² (signed-fan rule: they sum to the half area)


def end_walls(panels: PanelSet) -> EndWalls:
    """Flat end walls at the first/last station where that station is not degenerate (docs/strip.md, "Ends")."""
    live = ~np.asarray(panels.degenerate, bool)
    ends = [(i, s) for i, s in ((0, -1.0), (panels.n_sections - 1, 1.0)) if live[i]]
    if not ends:
        e = np.zeros((0, 0))
        return EndWalls(np.zeros(0), np.zeros(0), np.zeros(0, int), e, e, e)
    q = area_quadrature(panels, [i for i, _ in ends])
    return EndWalls(q.x, np.array([s for _, s in ends]), np.array([i for i, _ in ends], int), q.yq, q.zq, q.wq)
