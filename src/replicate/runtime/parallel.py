"""Independent pieces of one result in forked worker processes (one implementation for the
Forbes 2011 calibration families, the two-link slews and the full-order searches).

A result's pieces are pure functions of their inputs, so the numbers do not depend on the
number of workers (each caller tests that). The inputs are handed to the workers by fork,
not pickled: :func:`forked_map` stores ``context`` in a module global before the pool starts,
and ``func(context, item)`` reads it there. Only the items and results are pickled.

``fork`` rather than ``spawn``: the workers inherit the imported modules and numpy's BLAS
state, so a worker computes bit for bit what the parent would (importing cvxpy before numpy's
first BLAS call changes round-off; see :mod:`replicate.forbes2011.results.calibration`).
"""
from __future__ import annotations

import os

__all__ = ["forked_map", "default_workers", "WORKER_MODULES"]

_CONTEXT: dict = {}
#: project modules (name -> file) the forked workers of this process loaded: the job's own
#: record of what it loaded (``provenance.modules_loaded``) includes them
WORKER_MODULES: dict[str, str] = {}


def _project_modules() -> dict[str, str]:
    import sys

    return {n: f for n, m in list(sys.modules.items())
            if (n == "replicate" or n.startswith("replicate.")) and (f := getattr(m, "__file__", None))}


def default_workers(options=None) -> int:
    """Option 'workers' of a result, else min(2, cores); ValueError below 1."""
    n = int((options or {}).get("workers", min(2, os.cpu_count() or 1)))
    if n < 1:
        raise ValueError(f"option workers must be >= 1, got {n}")
    return n


def _call(item):
    func, context = _CONTEXT["job"]
    return func(context, item), _project_modules()


def forked_map(func, items, workers: int, context=None) -> list:
    """``[func(context, item) for item in items]``, in ``min(workers, len(items))`` forked
    processes when that is above 1 (results in the order of ``items``; an exception in a
    worker is raised here). ``func`` must be a module-level function."""
    items = list(items)
    n = min(int(workers), len(items))
    if n <= 1:
        return [func(context, it) for it in items]
    import multiprocessing as mp

    _CONTEXT["job"] = (func, context)
    try:
        with mp.get_context("fork").Pool(n) as pool:
            out = pool.map(_call, items, chunksize=1)
    finally:
        _CONTEXT.clear()
    for _, mods in out:
        WORKER_MODULES.update(mods)
    return [r for r, _ in out]
