"""SeaSheet: ship motions in waves for early design.

The distribution installs one top-level package, ``seasheet``; the repository's top-level folders
``engine/``, ``gui/`` and ``resources/`` are its subpackages ``seasheet.engine``, ``seasheet.gui`` and
``seasheet.resources`` (``pyproject.toml`` maps them, in an editable install and a wheel alike).

``from seasheet import engine`` gives the public API of ``shared/API.md``.
"""

from .engine.version import __version__

__all__ = ["__version__"]
