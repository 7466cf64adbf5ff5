"""replicate: reproducible replication of three papers on passivity-based control of
flexible manipulators (Damaren 2000; Forbes and Damaren 2011; Forbes and Damaren 2012).

Each paper is a subpackage (``replicate.damaren2000``, ``replicate.forbes2011``,
``replicate.forbes2012``); ``replicate.core`` holds the paper-agnostic mathematics and
``replicate.io`` the run logs and summaries. ``replicate.cli`` is the only place that
resolves paths.
"""

__all__ = ["__version__"]
__version__ = "0.1.0"
