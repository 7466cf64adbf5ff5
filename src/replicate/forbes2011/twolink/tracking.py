"""Result ``twolink_tracking`` (see :func:`replicate.forbes2011.twolink.ordering.compute_tracking`)."""
from replicate.forbes2011.twolink.ordering import compute_tracking as compute

__all__ = ["compute"]
