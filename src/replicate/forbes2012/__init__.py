"""(citation: see ../shared/papers/README.md)

Results of this paper registered in the DAG (see replicate.registry).
"""
from replicate.registry import Entry, Figure  # noqa: F401

RESULTS: list = []
