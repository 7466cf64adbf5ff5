"""The project root: the folder that holds ``src/``, ``data/``, ``results/`` and ``figures/``
(``$REPLICATE_ROOT``, else two levels above the package). One definition, imported by the
command-line layer (:mod:`replicate.cli`, :mod:`replicate.scaffold`, the robustness entry
point) from below, so none of them imports another for it."""
from __future__ import annotations

import os
from pathlib import Path

__all__ = ["ROOT"]

ROOT = Path(os.environ.get("REPLICATE_ROOT", Path(__file__).resolve().parents[2]))
