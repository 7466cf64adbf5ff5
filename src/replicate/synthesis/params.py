"""Inputs of the synthesis pseudo-paper: it has no parameter file of its own; it designs
on the Forbes and Damaren 2011 single link (``data/forbes2011/parameters.yaml``, primary
weight family), whose loading validates it."""
from __future__ import annotations

from pathlib import Path

__all__ = ["validate"]


def validate(data_dir) -> None:
    """What the Snakefile calls at DAG-build time: the forbes2011 parameters it designs on."""
    from replicate.forbes2011.params import load

    load(Path(data_dir).parent / "forbes2011")
