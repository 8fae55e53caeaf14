"""The program version: one place, read by the project files, the reports and ``seasheet --version``.

It imports nothing, so records that stamp the version (project files, report headers) depend on no
module that computes. ``tests/test_packaging.py`` checks it against ``pyproject.toml``.
"""

__version__ = "0.1.0"
