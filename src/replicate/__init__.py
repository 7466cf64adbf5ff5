"""replicate: reproducible replication of three papers on passivity-based control of
flexible manipulators (Damaren 2000; Forbes and Damaren 2011; Forbes and Damaren 2012).

Each paper is a subpackage (``replicate.damaren2000``, ``replicate.forbes2011``,
``replicate.forbes2012``); ``replicate.core`` holds the paper-agnostic mathematics and
``replicate.io`` the run logs and summaries. ``replicate.cli`` is the only place that
resolves paths.
"""

import os as _os

# BLAS threads pinned to one before numpy loads: the matrices here are tiny (multi-threaded
# OpenBLAS makes a 7x7 expm 400x slower when the two cores are busy with two jobs), and a
# fixed thread count keeps floating-point reductions, hence results, identical run to run.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")

__all__ = ["__version__"]
__version__ = "0.1.0"
