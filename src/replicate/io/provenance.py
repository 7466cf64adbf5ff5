"""Provenance of a run: git commit and dirty flag, lock-file hash, package versions.

Goes into MCAP metadata and the ``provenance`` of summaries, never into ``values``.
"""
from __future__ import annotations

import functools
import hashlib
import platform
import subprocess
from importlib import metadata
from pathlib import Path

__all__ = ["provenance", "PACKAGES"]

PACKAGES = ("numpy", "scipy", "control", "cvxpy", "clarabel", "mcap", "snakemake", "matplotlib")


@functools.lru_cache(maxsize=None)
def _git(root: str) -> tuple[str, bool]:
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                                timeout=10).stdout.strip() or "unknown"
        dirty = bool(subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                                    capture_output=True, text=True, timeout=10).stdout.strip())
    except (OSError, subprocess.SubprocessError):
        return "unknown", False
    return commit, dirty


@functools.lru_cache(maxsize=None)
def provenance(root: str) -> dict:
    """Provenance of the tree at ``root`` (cached per process)."""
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
    }
