"""Results out to the programs they go to next: WAMIT-style .1/.3/.4 files and an OrcaFlex RAO table.

Both are zero-speed exports of a :class:`engine.StripResult` in the z-up conventions those programs use;
:mod:`.conventions` holds the one conversion from SeaSheet's (docs/interop.md). NetCDF needs nothing here:
``StripResult.to_netcdf(path)`` writes ``to_xarray()``.
"""

from .orcaflex import orcaflex_tables, orcaflex_text, to_orcaflex, write_orcaflex
from .wamit import WamitTables, wamit_tables, wamit_texts, write_wamit

__all__ = ["WamitTables", "orcaflex_tables", "orcaflex_text", "to_orcaflex", "wamit_tables", "wamit_texts",
           "write_orcaflex", "write_wamit"]
