"""Result ``ritz_escape`` (issue 12, item 3): escape starts from the Ritz stall, see
:func:`replicate.forbes2011.results.table2.compute_escape`."""
from replicate.forbes2011.results.table2 import compute_escape as compute

__all__ = ["compute"]
