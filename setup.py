"""The compiled kernels (engine/_native.c, issue 14) as an optional extension: everything else is in pyproject.toml.

Without a C compiler (or OpenMP) the build leaves the extension out and SeaSheet runs its numba kernels instead
(engine/native.py says which is in use)."""

import sys

from setuptools import Extension, setup

if sys.platform == "win32":
    args, link = ["/O2", "/openmp", "/fp:precise"], []
else:
    args, link = ["-O3", "-fopenmp", "-ffp-contract=off", "-fno-fast-math", "-std=c11"], ["-fopenmp"]

setup(ext_modules=[Extension("seasheet.engine._native", sources=["engine/_native.c"], extra_compile_args=args,
                             extra_link_args=link, optional=True)])
