"""Provenance of a run: git commit and dirty flag, lock-file hash, package versions and the
numerical environment (BLAS library, its kernel and threads, NumPy's CPU features).

Goes into MCAP metadata and the ``provenance`` of summaries, never into ``values``.
"""
from __future__ import annotations

import functools
import hashlib
import os
import platform
import subprocess
from importlib import metadata
from pathlib import Path

__all__ = ["provenance", "git_state", "numerics", "numerics_label", "PACKAGES", "OUTPUT_DIRS", "NUMERICS_ENV_PREFIXES"]

PACKAGES = ("numpy", "scipy", "control", "cvxpy", "clarabel", "mcap", "snakemake", "matplotlib")

#: The pipeline's own outputs: changes below these never make ``git_dirty`` true.
OUTPUT_DIRS = ("figures", "results", "runs", ".snakemake")

#: Environment variables recorded in ``numerics.env`` (those that choose a BLAS kernel,
#: its threads or NumPy's dispatch).
NUMERICS_ENV_PREFIXES = ("OPENBLAS_", "NPY_")

#: Keys of a threadpoolctl library record kept in ``numerics.libraries``, and ``filename``:
#: the name of its ``filepath`` (the directory names the checkout, not the numerics; the name
#: tells NumPy's OpenBLAS from SciPy's).
_LIBRARY_KEYS = ("user_api", "internal_api", "prefix", "version", "architecture", "threading_layer", "num_threads")


@functools.lru_cache(maxsize=None)
def _git(root: str) -> tuple[str, bool]:
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                                timeout=10).stdout.strip() or "unknown"
        # tracked files changed outside the pipeline's outputs: sources, data, config
        dirty = bool(subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "."]
                                    + [f":(exclude){d}" for d in OUTPUT_DIRS], cwd=root,
                                    capture_output=True, text=True, timeout=10).stdout.strip())
    except (OSError, subprocess.SubprocessError):
        return "unknown", False
    return commit, dirty


def git_state(root) -> tuple[str, bool]:
    """``(commit, dirty)`` of the tree at ``root``, as :func:`provenance` records them
    (``git_commit``, ``git_dirty``), without the package versions and numerics."""
    return _git(str(root))


@functools.lru_cache(maxsize=None)
def _numerics() -> dict:
    import numpy  # noqa: F401  (loads NumPy's BLAS, so threadpoolctl sees it)

    try:
        from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__, __cpu_features__
    except ImportError:  # NumPy < 2
        from numpy.core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__, __cpu_features__
    try:
        import threadpoolctl
    except ImportError:
        tpc, libraries = "not installed", []
    else:
        tpc = threadpoolctl.__version__
        libraries = [dict({k: lib[k] for k in _LIBRARY_KEYS if k in lib},
                          **({"filename": os.path.basename(lib["filepath"])} if lib.get("filepath") else {}))
                     for lib in threadpoolctl.threadpool_info()]
        libraries.sort(key=lambda lib: tuple(str(lib.get(k)) for k in _LIBRARY_KEYS + ("filename",)))
    return {
        "libraries": libraries,
        "numpy_simd": {"baseline": list(__cpu_baseline__),
                       "found": [f for f in __cpu_dispatch__ if __cpu_features__.get(f)],
                       "not_found": [f for f in __cpu_dispatch__ if not __cpu_features__.get(f)]},
        "env": {k: os.environ[k] for k in sorted(os.environ) if k.startswith(NUMERICS_ENV_PREFIXES)},
        "threadpoolctl": tpc,
    }


def numerics() -> dict:
    """The numerical environment of this process (computed once, then cached).

    Returns
    -------
    dict
        ``libraries``: the BLAS and OpenMP libraries loaded, as threadpoolctl reports them
        (``user_api``, ``internal_api``, ``prefix``, ``version``, ``architecture``: the
        kernel, OpenBLAS's corename; ``threading_layer``, ``num_threads``; ``filename``:
        the library file's name, without its directory); ``numpy_simd``:
        NumPy's CPU features as ``numpy.show_runtime()`` reports them (``baseline``,
        ``found``, ``not_found``); ``env``: every ``OPENBLAS_*`` and ``NPY_*`` variable;
        ``threadpoolctl``: its version (``"not installed"``: ``libraries`` is empty).

    Notes
    -----
    threadpoolctl lists only libraries already loaded, and the first call fixes what this
    process reports: call it after the computation (``cli compute`` takes its provenance when
    it writes the result). NumPy and threadpoolctl are imported here, not at module level, so
    a job that never asks pays nothing.
    """
    n = _numerics()
    return {"libraries": [dict(lib) for lib in n["libraries"]],
            "numpy_simd": {k: list(v) for k, v in n["numpy_simd"].items()},
            "env": dict(n["env"]), "threadpoolctl": n["threadpoolctl"]}


_API_NAMES = {"openblas": "OpenBLAS", "mkl": "MKL", "blis": "BLIS", "flexiblas": "FlexiBLAS",
              "openmp": "OpenMP"}


def numerics_label(n: dict | None, *, simd: bool = False, env: bool | list[str] = False) -> str:
    """A few words on a ``numerics`` block for one line of text.

    E.g. ``"OpenBLAS 0.3.31 Haswell (1 thread)"``, libraries joined by ``" + "`` (those of one
    kind, kernel and thread count in one entry, their versions joined by ``/``); ``simd``
    adds NumPy's dispatched CPU features (``" / SIMD X86_V3+X86_V4"``), ``env`` the recorded
    variables (``" / OPENBLAS_CORETYPE=Haswell"``): True for all of them, or the names to show
    (an absent one as ``NAME unset``). ``"not recorded"`` for None.
    """
    if not isinstance(n, dict):
        return "not recorded"
    groups: dict[tuple, list[str]] = {}  # NumPy's and SciPy's OpenBLAS on one kernel: one entry
    for lib in n.get("libraries") or ():
        api = lib.get("internal_api") or lib.get("user_api") or "?"
        versions = groups.setdefault((_API_NAMES.get(api, api), lib.get("architecture"), lib.get("num_threads")), [])
        if lib.get("version") and str(lib["version"]) not in versions:
            versions.append(str(lib["version"]))
    libs = []
    for (api, arch, t), versions in groups.items():
        words = [api] + (["/".join(versions)] if versions else []) + ([str(arch)] if arch else [])
        libs.append(" ".join(words) + (f" ({t} thread{'s' if t != 1 else ''})" if t is not None else ""))
    parts = [" + ".join(libs) or "no BLAS recorded"]
    if simd:
        found = (n.get("numpy_simd") or {}).get("found")
        parts.append("SIMD " + ("+".join(found) if found else "baseline only"))
    if env:
        e = n.get("env") or {}
        names = sorted(e) if env is True else sorted(env)
        parts.append(" ".join(f"{k}={e[k]}" if k in e else f"{k} unset" for k in names)
                     or "no OPENBLAS_*/NPY_* set")
    return " / ".join(parts)


@functools.lru_cache(maxsize=None)
def provenance(root: str) -> dict:
    """Provenance of the tree at ``root`` and of this process (cached per process).

    ``git_dirty`` is true when a tracked file outside the pipeline's own outputs
    (:data:`OUTPUT_DIRS`) differs from the commit: someone edited sources, data or config.
    ``numerics`` is :func:`numerics` (so the first call should come after the computation).
    """
    commit, dirty = _git(root)
    lock = Path(root) / "environment.lock"
    lock_hash = hashlib.sha256(lock.read_bytes()).hexdigest() if lock.is_file() else "missing"
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return {
        "git_commit": commit,
        "git_dirty": dirty,
        "lock_sha256": lock_hash,
        "python": platform.python_version(),
        "packages": versions,
        "numerics": numerics(),
    }
