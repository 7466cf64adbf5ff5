"""Issue 6, part 1 (beyond the catalogue): seeded random damage to every paper's
``parameters.yaml`` (wrong types, NaN, inf, extremes, misspelt value nodes, deleted keys)
through its ``params.validate``, which the Snakefile calls at DAG-build time. Anything but
acceptance or a one-line ParameterError is a traceback in the Snakefile process.
"""
import importlib

import pytest

import reliability_support as rs
from replicate import registry

N = 100

#: known crashes in code this helper does not own, reported to the lead; strict, so the
#: mark must be removed (and the test then guards the fix) once the bug is fixed
KNOWN: dict = {}  # paper -> reason, for a parameter loader with a known traceback (none now)


def _papers():
    out = []
    for paper in registry.papers():
        if not (rs.ROOT / "data" / paper / "parameters.yaml").is_file():
            continue
        try:
            importlib.import_module(f"replicate.{paper}.params")
        except ModuleNotFoundError:
            continue
        marks = [pytest.mark.xfail(strict=True, reason=KNOWN[paper])] if paper in KNOWN else []
        out.append(pytest.param(paper, marks=marks, id=paper))
    return out


@pytest.mark.parametrize("paper", _papers())
def test_damaged_parameters_are_accepted_or_rejected_in_one_line(paper, tmp_path):
    res = rs.fuzz_parameters(paper, N, seed=6, workdir=tmp_path)
    c = res["counts"]
    assert c.get("crash", 0) == 0 and c.get("bad-message", 0) == 0, res["examples"]
    assert c.get("rejected", 0) > N // 4, c  # the damage is real, not all in free-text fields
