"""Result ``twolink_tracking`` (see :func:`replicate.forbes2011.results.twolink_ordering.compute_tracking`)."""
from replicate.forbes2011.results.twolink_ordering import compute_tracking as compute

__all__ = ["compute"]
