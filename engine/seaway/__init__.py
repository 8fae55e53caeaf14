"""Seaway: irregular-sea statistics, motions at points, events, mean steady forces and operability.

Flow (each module one step; equations from ../shared/SEAWAY.md, cited by number in each module):

    spectra.py / spectrum.py   S(ω): ITTC/Bretschneider, JONSWAP, Pierson-Moskowitz, Ochi-Hubble, table
    spreading.py               D(θ) and its quadrature over the run's headings (mirrored)
    transfers.py               RAOs about O and steady forces on a fine ω grid, strip or formula side
    points.py                  motion, velocity, acceleration, relative motion at a point
    responses.py               response transfer functions and moments in wave frequency (18)
    statistics.py, events.py   RMS, significant values, periods, maxima; slamming, wetness, emergence
    analysis.py                seaway(result, spectrum, ...) -> SeawayResult
    criteria.py, scatter.py    criteria (NORDFORSK 1987 defaults), scatter diagrams from CSV/XLSX
    operability.py             limiting Hs and % operability (38)-(42)
    compare.py                 formula and strip side by side with deviations
    encounter.py               S_e(ω_e) for plots only
"""

from . import project_io
from .analysis import SeawayResult, seaway
from .compare import SeawayComparison, compare_sides
from .criteria import CriteriaSet, Criterion, nordforsk_merchant
from .operability import OperabilityResult, operability
from .points import Point
from .scatter import ScatterDiagram
from .spectrum import Spectrum
from .spreading import Spreading
from .transfers import Transfers, from_formulas, from_strip

__all__ = ["SeawayResult", "seaway", "SeawayComparison", "compare_sides", "CriteriaSet", "Criterion",
           "nordforsk_merchant", "OperabilityResult", "operability", "Point", "ScatterDiagram", "Spectrum",
           "Spreading", "Transfers", "from_formulas", "from_strip", "project_io"]


class _CallableModule(type(__import__("sys"))):
    """This package is also API.md's function ``engine.seaway(result, spectrum, ...)``.

    Importing the subpackage sets ``engine.seaway`` to the module (Python binds a subpackage on its
    parent), which would shadow the function; calling the module calls :func:`seaway`, so both
    ``engine.seaway(...)`` and ``engine.seaway.Spectrum`` work whatever was imported first."""

    def __call__(self, *args, **kwargs):
        return seaway(*args, **kwargs)


__import__("sys").modules[__name__].__class__ = _CallableModule
