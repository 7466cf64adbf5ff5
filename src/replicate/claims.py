"""The papers' principal claims and the verdict on each (``data/<paper>/claims.yaml``).

A claim is a statement of the paper in its own words, with the ``published.yaml`` rows
that test it::

    paper: damaren2000
    claims:
      - id: mu_star_conservative           # unique within the paper
        claim: "mu* is a conservative estimate of mu_cr"   # the paper's words
        source: "Sec. 5, Table 2"
        evidence: [table2_mu_cr_6, ...]     # flat list of published row ids
        choices:                            # optional: evidence per documented choice
          "a_hat linearized (chosen)": [table2_mu_cr_6]
          "one sample of delay": [table2_mu_cr_delay1_6]
        untestable: "..."                   # instead of evidence: why nothing can test it
        note: "..."                         # optional: what the verdict rests on
        verdict: reproduced                 # the verdict recorded when the claim was written

The verdict is computed from the evidence rows' statuses (:func:`verdict`), never taken
from the file; the recorded ``verdict`` is what a test compares the computed one with, so a
change of verdict is noticed:

- ``reproduced``: every evidence row reproduced;
- ``not reproduced``: an evidence row is a deviation (or failed) and no documented choice
  removes it;
- ``depends``: with ``choices``, the rows of some choices are all reproduced and those of
  others are not (rows in ``evidence`` under no choice are common to every choice);
- ``untestable``: no evidence (``untestable`` says why), an evidence row is missing (its
  result is not built), or no evidence row is a ``prediction`` or ``experimental`` one
  (a claim tested only by calibrated numbers, echoed inputs or checks that hold by
  construction is not tested).
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["ClaimsError", "VERDICTS", "load_claims", "verdict", "evaluate"]

from replicate.errors import InputError
from replicate.vocabulary import VERDICTS  # noqa: E402  (defined once, re-exported)
REQUIRED = ("id", "claim", "source")
KEYS = REQUIRED + ("evidence", "choices", "untestable", "note", "verdict")


class ClaimsError(InputError):
    """A malformed claims.yaml (one line naming file, claim and problem)."""


def load_claims(path, row_ids=None) -> list[dict]:
    """Load and validate ``claims.yaml``; ``[]`` when the file does not exist.

    Parameters
    ----------
    path : path-like
        ``data/<paper>/claims.yaml``.
    row_ids : set of str, optional
        The ids of that paper's ``published.yaml`` entries; every id a claim names must be one.
    """
    from replicate.params import load_yaml

    path = Path(path)
    if not path.is_file():
        return []
    doc = load_yaml(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("claims"), list):
        raise ClaimsError(f"{path}: top level must be a mapping with a list 'claims'")
    seen: set[str] = set()
    out = []
    for i, c in enumerate(doc["claims"]):
        if not isinstance(c, dict):
            raise ClaimsError(f"{path}: claims[{i}] must be a mapping")
        where = f"{path}: claim '{c.get('id', i)}'"
        for k in REQUIRED:
            if not str(c.get(k, "")).strip():
                raise ClaimsError(f"{where}: missing '{k}'")
        unknown = sorted(set(c) - set(KEYS))
        if unknown:
            raise ClaimsError(f"{where}: unknown key '{unknown[0]}' (known: {', '.join(KEYS)})")
        if c["id"] in seen:
            raise ClaimsError(f"{where}: duplicate id")
        seen.add(c["id"])
        if "verdict" in c and c["verdict"] not in VERDICTS:
            raise ClaimsError(f"{where}: verdict {c['verdict']!r} not one of {', '.join(VERDICTS)}")
        evidence = c.get("evidence", [])
        if not isinstance(evidence, list) or not all(isinstance(x, str) for x in evidence):
            raise ClaimsError(f"{where}: 'evidence' must be a flat list of published row ids")
        choices = c.get("choices", {})
        if not isinstance(choices, dict) or not all(
                isinstance(v, list) and v and all(isinstance(x, str) for x in v) for v in choices.values()):
            raise ClaimsError(f"{where}: 'choices' must map each choice to a non-empty list of published row ids")
        if len(choices) == 1:
            raise ClaimsError(f"{where}: 'choices' needs at least two choices to compare")
        if not evidence and not str(c.get("untestable", "")).strip():
            raise ClaimsError(f"{where}: no 'evidence'; say why nothing tests it under 'untestable'")
        if evidence and "untestable" in c:
            raise ClaimsError(f"{where}: has both 'evidence' and 'untestable'")
        for label, ids in choices.items():
            stray = [x for x in ids if x not in evidence]
            if stray:
                raise ClaimsError(f"{where}: choice {label!r} names row '{stray[0]}', which is not in 'evidence'")
        if row_ids is not None:
            for x in evidence:
                if x not in row_ids:
                    raise ClaimsError(f"{where}: evidence row '{x}' is not an id of published.yaml")
        out.append(c)
    return out


def _all_reproduced(ids, status) -> bool:
    return all(status[x] == "reproduced" for x in ids)


def verdict(claim: dict, status: dict, kinds: dict | None = None) -> tuple[str, str]:
    """The verdict on one claim from its evidence rows' statuses; returns (verdict, why).

    Parameters
    ----------
    claim : dict
        One entry of :func:`load_claims`.
    status : dict
        ``{row id: status}`` of the paper's report rows.
    kinds : dict, optional
        ``{row id: kind}``. A claim whose evidence holds no ``prediction`` or
        ``experimental`` row (only numbers fitted to, echoed, or guaranteed by the method)
        is ``untestable``: nothing predicts it.
    """
    from replicate.check import PREDICTIVE

    evidence = claim.get("evidence", [])
    if not evidence:
        return "untestable", " ".join(str(claim.get("untestable", "")).split())
    missing = [x for x in evidence if status.get(x, "missing") == "missing"]
    if missing:
        return "untestable", f"evidence not built yet: {', '.join(missing)}"
    if kinds is not None and not any(kinds.get(x) in PREDICTIVE for x in evidence):
        return "untestable", ("no evidence row is a prediction (only "
                              + ", ".join(sorted({str(kinds.get(x)) for x in evidence})) + "): nothing predicts it")
    choices = claim.get("choices", {})
    if not choices:
        bad = [x for x in evidence if status[x] != "reproduced"]
        if not bad:
            return "reproduced", "every evidence row reproduced"
        return "not reproduced", f"not reproduced: {', '.join(bad)}"
    under = {x for ids in choices.values() for x in ids}
    common = [x for x in evidence if x not in under]
    holds = {label: _all_reproduced(common + ids, status) for label, ids in choices.items()}
    yes = [k for k, v in holds.items() if v]
    no = [k for k, v in holds.items() if not v]
    if not no:
        return "reproduced", "every evidence row reproduced under every choice"
    if not yes:
        return "not reproduced", f"fails under every choice ({'; '.join(no)})"
    return "depends", f"holds under {'; '.join(yes)}; not under {'; '.join(no)}"


def evaluate(paper: str, claims: list[dict], rows: list[dict]) -> list[dict]:
    """Report entries (``report.json`` ``claims``) for one paper's claims against its rows."""
    status = {r["id"]: r["status"] for r in rows if r["paper"] == paper}
    kinds = {r["id"]: r["kind"] for r in rows if r["paper"] == paper}
    out = []
    for c in claims:
        v, why = verdict(c, status, kinds)
        note = " ".join(str(c.get("note", "")).split())
        out.append({"paper": paper, "id": c["id"], "claim": " ".join(str(c["claim"]).split()),
                    "source": str(c["source"]), "verdict": v, "why": why,
                    "recorded": c.get("verdict"), "evidence": list(c.get("evidence", [])),
                    "choices": {k: list(v) for k, v in c.get("choices", {}).items()},
                    "note": note})
    return out
