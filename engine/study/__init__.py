"""Design-space studies: hull variants, formula and strip for each, on one core, a pool or a Dask cluster.

docs/study.md describes the spec, the executors, resuming and the outputs. The modules, one step each:
spec.py (the record and its JSON), variants.py (the variants and their hulls), scaled.py (a loaded hull
scaled in L, B, d), outputs.py (what is kept per variant), seastate.py (the spectrum of the mean added
resistance), run_one.py (one variant), executors.py (where they run), store.py (partial results on
disk), run.py (the driver loop), result.py (the labelled dataset, NetCDF, CSV), excel.py (the workbook),
cli.py (``seasheet study``).
"""

from __future__ import annotations

from .executors import InProcess, dask_client, dask_executor, executor_for, local_pool
from .outputs import OUTPUTS, Coefficients, Operability, RaoPeaks, SeaState
from .result import StudyResult
from .run import iter_study, run_study
from .run_one import VariantResult, run_variant
from .spec import Base, StudySpec, Variants, load_study
from .variants import Variant, build_hull, make_variants

__all__ = ["Base", "Coefficients", "InProcess", "OUTPUTS", "Operability", "RaoPeaks", "SeaState", "StudyResult", "StudySpec",
           "Variant", "VariantResult", "Variants", "build_hull", "dask_client", "dask_executor", "executor_for",
           "iter_study", "load_study", "local_pool", "make_variants", "run_study", "run_variant"]
