"""Section geometry the Ikeda components read: per-station breadth, draught, area coefficient, bilge radius.

Built from the strip run's own :class:`engine.strip.sections.SectionData` and panels, so the viscous
components see the same sections as the wave damping (ROLL.md §2: "at zero speed B_W, B_E and B_BK are
computed per section and integrated along x"). Shapes: (n_sec,) unless stated.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# relative spread of the distance from the roll axis below which a section is a circle about the axis:
# rolling then moves its surface tangentially, so there is no normal velocity and no eddy (eddy.py)
CIRCLE_RTOL = 1e-3


@dataclass(frozen=True, eq=False)
class RollSections:
    """What the sectional Ikeda formulas need at each station (n_sec,); lengths in m."""

    x: np.ndarray  # station positions, m
    wx: np.ndarray  # integration weights along x (Simpson, zero at degenerate stations), m
    breadth: np.ndarray  # waterline breadth B_s (full), m
    draught: np.ndarray  # sectional draught d_s, m
    sigma: np.ndarray  # area coefficient S_s/(B_s d_s)
    bilge_radius: np.ndarray  # R of ROLL.md (27), m
    circular: np.ndarray  # bool: the contour is a circle about the roll axis (no normal velocity)
    girth: np.ndarray  # wetted girth (both sides), m
    live: np.ndarray  # bool: a section with breadth and draught

    @property
    def wetted_surface(self) -> float:
        """Wetted surface of the strip sections, ∫ girth dx, m²."""
        return float(np.sum(self.wx * self.girth))


def bilge_radius(breadth, draught, sigma):
    """Bilge radius from (H0, σ) when unknown, ROLL.md (27) (ITTC 7.5-02-07-04.5 as read in RDE).

    R = 2d √[H0(σ−1)/(π−4)], σ capped at 0.99 first, then limited to R ≤ d when H0 ≥ 1 and R ≤ B/2 when
    H0 < 1. Arrays broadcast; zero where the section has no breadth or draught.
    """
    B, d, s = (np.asarray(a, float) for a in (breadth, draught, sigma))
    H0 = np.divide(B, 2.0 * d, out=np.zeros(np.broadcast(B, d).shape), where=d > 0)
    s = np.minimum(s, 0.99)
    R = 2.0 * d * np.sqrt(np.maximum(H0 * (s - 1.0) / (np.pi - 4.0), 0.0))
    R = np.where((H0 >= 1.0) & (R > d), d, R)
    R = np.where((H0 < 1.0) & (R > 0.5 * B), 0.5 * B, R)
    return np.where((B > 0) & (d > 0), R, 0.0)


def roll_sections(panels, sec, OG: float) -> RollSections:
    """The :class:`RollSections` of a PanelSet and its SectionData (engine/strip/sections.py).

    OG is the depth of the roll axis G below the waterline (positive down, ROLL.md §0, the hull's OG).
    """
    y, z = np.asarray(panels.y, float), np.asarray(panels.z, float)  # (n_sec, N+1) keel -> waterline
    breadth = 2.0 * np.max(np.abs(y), axis=1)
    draught = np.max(z, axis=1) - np.minimum(np.min(z, axis=1), 0.0)
    live = (breadth > 1e-9 * max(float(np.max(breadth)), 1e-300)) & (draught > 1e-9 * max(float(np.max(draught)), 1e-300))
    sigma = np.divide(np.asarray(sec.area, float), breadth * draught, out=np.zeros_like(breadth), where=live)
    r = np.hypot(y, z - OG)  # (n_sec, N+1) distance of the contour from the roll axis
    rmax = np.max(r, axis=1)
    circular = live & (np.ptp(r, axis=1) <= CIRCLE_RTOL * np.maximum(rmax, 1e-300))
    girth = 2.0 * np.sum(np.asarray(sec.ds, float), axis=1)
    return RollSections(x=np.asarray(sec.x, float), wx=np.asarray(sec.wx, float), breadth=breadth, draught=draught,
                        sigma=sigma, bilge_radius=bilge_radius(breadth, draught, sigma), circular=circular,
                        girth=girth, live=live)
