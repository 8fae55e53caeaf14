"""One section (API.md "One section (2D)"): ``Section``, ``SectionResult``, ``solve_section``."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import constants
from ..errors import InputError, Problems
from ..geometry import PanelSet
from .solver import solve_batch


@dataclass(frozen=True, eq=False)
class Section:
    """One starboard half contour, keel (y = 0) to waterline (z = 0), z down; nodes in metres.

    Build one with :meth:`from_points` (which validates), :meth:`semicircle`, :meth:`rectangle` or
    :meth:`lewis`; the constructor itself does not check its arrays.

    Parameters
    ----------
    y : numpy.ndarray
        (N+1,) half-breadths of the nodes, m, y ≥ 0, y[0] = 0.
    z : numpy.ndarray
        (N+1,) depths of the nodes below the waterline, m, z ≥ 0, z[-1] = 0.

    Notes
    -----
    Seed 001 §2-§3: the section lies in the (y, z) plane with y starboard and z down; the port half is
    its mirror image (the solver uses the symmetry).
    """

    y: np.ndarray
    """(N+1,) half-breadths of the nodes, m, y ≥ 0, y[0] = 0."""
    z: np.ndarray
    """(N+1,) depths of the nodes below the waterline, m, z ≥ 0, z[-1] = 0."""

    @classmethod
    def from_points(cls, y, z) -> Section:
        """A section from its node coordinates, keel (y = 0) to waterline (z = 0).

        Points given waterline to keel are reversed; a keel half-breadth or waterline depth within
        1e-9 of the section's size is snapped to 0.

        Parameters
        ----------
        y : array_like
            Half-breadths of the nodes, m, ≥ 0 (starboard half); the first is 0 (the keel on the centre
            plane), the last > 0 (a waterline breadth).
        z : array_like
            Depths of the nodes below the waterline, m, ≥ 0; the last is 0 (the waterline). The same
            number of points as ``y``, at least 2 (one panel).

        Returns
        -------
        Section
            The validated contour.

        Raises
        ------
        engine.InputError
            Naming every problem: unequal lengths, fewer than 2 points, non-finite or negative
            coordinates, a contour that does not start at the keel or end at the waterline, repeated
            consecutive points.

        Examples
        --------
        >>> from seasheet import engine
        >>> engine.Section.from_points([0.0, 1.0, 1.0], [0.5, 0.5, 0.0]).n_panels
        2
        """
        p = Problems()
        y = np.array(y, dtype=float).ravel()
        z = np.array(z, dtype=float).ravel()
        if y.shape != z.shape:
            p.add("y/z", (y.size, z.size), "the same number of points")
            p.raise_if_any()
        if y.size >= 2 and np.all(np.isfinite(y)) and np.all(np.isfinite(z)):
            tol = 1e-9 * max(np.max(np.abs(y)), np.max(np.abs(z)), np.finfo(float).tiny)
            if abs(y[-1]) <= tol and abs(z[0]) <= tol and not (abs(y[0]) <= tol and abs(z[-1]) <= tol):
                y, z = y[::-1].copy(), z[::-1].copy()  # given waterline → keel
            if abs(y[0]) <= tol:
                y[0] = 0.0
            if abs(z[-1]) <= tol:
                z[-1] = 0.0
        if y.size < 2:
            p.add("y", y.size, "at least 2 points (1 panel)")
        if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
            p.add("y/z", "non-finite", "finite coordinates in m")
        else:
            if np.any(y < 0):
                p.add("y", float(y.min()), "half-breadths ≥ 0 (starboard half)")
            if np.any(z < 0):
                p.add("z", float(z.min()), "depths ≥ 0 (z down from the waterline)")
            if y.size >= 2 and y[0] != 0:
                p.add("y[0]", float(y[0]), "0: the contour starts at the keel on the centre plane")
            if y.size >= 2 and z[-1] != 0:
                p.add("z[-1]", float(z[-1]), "0: the contour ends at the waterline")
            if y.size >= 2 and not y[-1] > 0:
                p.add("y[-1]", float(y[-1]), "> 0: a section with a waterline breadth")
            if y.size >= 2 and np.any(np.hypot(np.diff(y), np.diff(z)) == 0):
                p.add("y/z", "repeated point", "distinct consecutive points")
        p.raise_if_any()
        return cls(y=y, z=z)

    @classmethod
    def semicircle(cls, radius, n_panels) -> Section:
        """A half-immersed circle with equal panels on the half contour.

        Parameters
        ----------
        radius : float
            Radius, m, finite and > 0.
        n_panels : int
            Panels on the quarter circle from the keel to the waterline, ≥ 2.

        Returns
        -------
        Section
            Nodes at equal angles, keel (y = 0, z = radius) to waterline (y = radius, z = 0).

        Raises
        ------
        engine.InputError
            If ``radius`` is not a finite length > 0 or ``n_panels`` is not an integer ≥ 2.

        Notes
        -----
        The classic check case: tests/test_bem2d_semicircle.py compares its heave added mass and
        damping with Ursell's (1949) multipole expansion.

        Examples
        --------
        >>> from seasheet import engine
        >>> engine.Section.semicircle(1.0, 24).n_panels
        24
        """
        p = Problems()
        if not (isinstance(radius, (int, float)) and math.isfinite(radius) and radius > 0):
            p.add("radius", radius, "a finite length > 0 m")
        if not (isinstance(n_panels, (int, np.integer)) and n_panels >= 2):
            p.add("n_panels", n_panels, "an integer ≥ 2")
        p.raise_if_any()
        t = np.linspace(0.0, 0.5 * np.pi, int(n_panels) + 1)
        y, z = radius * np.sin(t), radius * np.cos(t)
        y[0], z[-1] = 0.0, 0.0
        return cls(y=y, z=z)

    @classmethod
    def rectangle(cls, half_breadth, draft, n_panels) -> Section:
        """A rectangle of half-breadth b and draught d; panels of equal length on bottom and side."""
        p = Problems()
        for name, v in (("half_breadth", half_breadth), ("draft", draft)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                p.add(name, v, "a finite length > 0 m")
        if not (isinstance(n_panels, (int, np.integer)) and n_panels >= 2):
            p.add("n_panels", n_panels, "an integer ≥ 2")
        p.raise_if_any()
        nb = max(1, int(round(n_panels * half_breadth / (half_breadth + draft))))
        nb = min(nb, int(n_panels) - 1)
        nd = int(n_panels) - nb
        yb = np.linspace(0.0, half_breadth, nb + 1)
        zs = np.linspace(draft, 0.0, nd + 1)
        y = np.concatenate([yb, np.full(nd, float(half_breadth))])
        z = np.concatenate([np.full(nb + 1, float(draft)), zs[1:]])
        return cls(y=y, z=z)

    @classmethod
    def lewis(cls, a1, a3, scale, n_panels) -> Section:
        """A Lewis form y + iz = M(ζ + a1/ζ + a3/ζ³) on the unit circle; b = M(1+a1+a3), d = M(1−a1+a3)."""
        t = np.linspace(0.5 * np.pi, 0.0, int(n_panels) + 1)  # keel (θ = π/2) to waterline (θ = 0)
        zeta = np.exp(1j * t)
        w = scale * (zeta + a1 / zeta + a3 / zeta**3)
        y, z = w.real, w.imag
        y[0], z[-1] = 0.0, 0.0
        return cls.from_points(y, z)

    @property
    def n_panels(self) -> int:
        """Number of panels on the half contour."""
        return int(self.y.size - 1)

    def panels(self) -> PanelSet:
        """This section as a one-section PanelSet (x = 0, n_x = 0)."""
        return PanelSet(x=np.zeros(1), y=self.y[None, :].copy(), z=self.z[None, :].copy(),
                        nx=np.zeros((1, self.n_panels)), degenerate=np.zeros(1, bool))


@dataclass(frozen=True, eq=False)
class SectionResult:
    """Sectional added mass and damping of one section (dimensional, per unit length).

    Axis order sway, heave, roll about O (the waterline on the centre plane), seed 001 axes. Returned
    by :func:`solve_section`; the leading axis of the arrays is that of ``omega`` when it is an array.

    Parameters
    ----------
    omega : numpy.ndarray
        (n_omega,) or () circular frequencies, rad/s.
    added_mass : numpy.ndarray
        (…, 3, 3) A_jk, kg/m (sway/heave), kg·m/m (coupling with roll), kg·m²/m (roll).
    damping : numpy.ndarray
        (…, 3, 3) B_jk, kg/(m·s) and the same length powers as ``added_mass``.
    kochin : numpy.ndarray
        (…, 3) complex [μ2, σ3, μ4] of seed 001 (116)-(118), m (m² for roll); 0 at omega = inf.
    rho : float
        Density used, kg/m³.
    g : float
        Gravity used, m/s².
    """

    omega: np.ndarray
    """(n_omega,) or () circular frequencies, rad/s."""
    added_mass: np.ndarray
    """(…, 3, 3) A_jk, kg/m (sway/heave), kg·m/m (coupling with roll), kg·m²/m (roll)."""
    damping: np.ndarray
    """(…, 3, 3) B_jk, kg/(m·s) and the same length powers as added_mass."""
    kochin: np.ndarray
    """(…, 3) complex [μ2, σ3, μ4] of seed 001 (116)-(118), m (m² for roll); 0 at omega = inf."""
    rho: float
    """Density used, kg/m³."""
    g: float
    """Gravity used, m/s²."""


def solve_section(section, omega, rho=None, g=None, irregular="remove") -> SectionResult:
    """Added mass and damping (3, 3) over sway, heave, roll about O of one section.

    Parameters
    ----------
    section : Section
        The half contour.
    omega : float or array_like
        Circular frequencies, rad/s, each > 0; ``math.inf`` gives the high-frequency limit (φ = 0 on
        the free surface, no damping). An array adds a leading axis to every result array.
    rho : float, optional
        Water density, kg/m³ (None: ``engine.constants.RHO``, sea water 1025 kg/m³).
    g : float, optional
        Gravity, m/s² (None: ``engine.constants.G``).
    irregular : {'remove', 'keep'}, default 'remove'
        ``'remove'`` suppresses the irregular frequencies with interior free-surface points.

    Returns
    -------
    SectionResult
        ``added_mass`` and ``damping`` (…, 3, 3) per unit length, and the radiation Kochin functions.

    Raises
    ------
    engine.InputError
        If ``section`` is not a :class:`Section`, a frequency is not > 0, or ``rho``/``g`` are invalid.

    Notes
    -----
    Seed 001 §2-§3: the integral equation (29) with the free-surface Green function (30) at K = ω²/g,
    forces from the pressure integrals, Kochin functions (116)-(118). The solver is described in
    docs/bem2d.md.

    Examples
    --------
    >>> from seasheet import engine
    >>> res = engine.solve_section(engine.Section.semicircle(1.0, 24), [0.5, 1.0, 2.0])
    >>> res.added_mass.shape
    (3, 3, 3)
    """
    rho, g = constants.resolve(rho, g)
    if not isinstance(section, Section):
        raise InputError.single("section", type(section).__name__, "an engine.Section")
    om = np.asarray(omega, dtype=float)
    scalar = om.ndim == 0
    om1 = np.atleast_1d(om).ravel()
    p = Problems()
    bad = ~(om1 > 0)
    if np.any(bad):
        p.add("omega", om1[bad].tolist(), "circular frequencies > 0 rad/s (math.inf: the high-frequency limit)")
    p.raise_if_any()
    sol = solve_batch(section.panels(), om1**2 / g, irregular=irregular, g=g)
    sl = [1, 2, 3]
    A = rho * sol.added_mass[:, 0][:, sl][:, :, sl]
    B = rho * sol.damping[:, 0][:, sl][:, :, sl]
    kc = sol.kochin[:, 0, 1:]
    if scalar:
        A, B, kc = A[0], B[0], kc[0]
    return SectionResult(omega=om if scalar else om1, added_mass=A, damping=B, kochin=kc, rho=rho, g=g)
