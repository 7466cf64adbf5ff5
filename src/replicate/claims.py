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
        because: [finding_id]               # not reproduced / depends: the findings (findings.yaml) it rests on

The verdict is computed from the evidence rows' statuses and kinds (:func:`verdict`), never
taken from the file; the recorded ``verdict`` is what a test compares the computed one with,
so a change of verdict is noticed. The rules, in order (docs/formats.md, "Claim verdicts"):

1. no evidence: ``untestable`` (``untestable`` says why);
2. an evidence row is ``missing`` (its result is not built): ``untestable``;
3. only the rows of a counted kind (``prediction``, ``experimental``:
   :data:`~replicate.vocabulary.PREDICTIVE`; a ``proxy`` row is a prediction) decide. The
   other kinds (``calibrated``, ``design input``, ``by construction``, ``consistency``,
   ``illustration``) are shown and never decide, whatever their status; without a counted
   row the claim is ``untestable`` ("no prediction or experimental evidence");
4. ``unresolved`` rows are dropped; a claim whose counted rows are all unresolved is
   ``untestable`` with their reason ("below resolution", "inconclusive");
5. on the rows left: ``reproduced`` when every one is; ``not reproduced`` when one is a
   deviation (or failed) and no documented choice removes it; with ``choices``,
   ``depends`` when the rows of some choices are all reproduced and those of others are not
   (rows in ``evidence`` under no choice are common to every choice; a choice left with no
   row is not judged, and the reason names it).

The reason (``why``) names the rows shown and not counted, the unresolved rows dropped and
every ``proxy`` row the verdict rests on (a model quantity standing in for an experimental
statement).
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["ClaimsError", "VERDICTS", "CHOICE_KEYS", "load_claims", "verdict", "evaluate", "reading_verdicts",
           "calibration_members", "claim_verdict", "summary_verdict"]

from replicate.errors import InputError
from replicate.vocabulary import PREDICTIVE, UNRESOLVED_REASONS, VERDICTS  # noqa: E402  (defined once, re-exported)
REQUIRED = ("id", "claim", "source")
KEYS = REQUIRED + ("evidence", "choices", "untestable", "note", "verdict", "because", "primary", "primary_why",
                   "summarizes")
#: the keys of one choice in its full form (``choices: {name: {rows, admissible, why, ...}}``)
CHOICE_KEYS = ("rows", "admissible", "why", "reading", "untestable", "member")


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
    from replicate.params import load_items

    path = Path(path)
    seen: set[str] = set()
    out = []
    for i, c in enumerate(load_items(path, "claims", ClaimsError)):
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
        if "summarizes" in c:
            ids = c["summarizes"]
            if not isinstance(ids, list) or not ids or not all(isinstance(x, str) for x in ids):
                raise ClaimsError(f"{where}: 'summarizes' must be a non-empty list of claim ids")
            clash = [k for k in ("evidence", "choices", "untestable", "primary") if k in c]
            if clash:
                raise ClaimsError(f"{where}: a claim that summarizes others has no '{clash[0]}' of its own "
                                  f"(its verdict is derived from the claims it names)")
        if not isinstance(evidence, list) or not all(isinstance(x, str) for x in evidence):
            raise ClaimsError(f"{where}: 'evidence' must be a flat list of published row ids")
        choices, info, members = _choices(c.get("choices", {}), where)
        c = dict(c, choices=choices, choice_info=info, member_choices=members)
        _check_readings(c, where)
        if not evidence and not str(c.get("untestable", "")).strip() and "summarizes" not in c:
            raise ClaimsError(f"{where}: no 'evidence'; say why nothing tests it under 'untestable'")
        because = c.get("because", [])
        if not isinstance(because, list) or not all(isinstance(x, str) for x in because):
            raise ClaimsError(f"{where}: 'because' must be a list of finding ids (findings.yaml)")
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
    ids = {c["id"] for c in out}
    for c in out:
        for x in c.get("summarizes", []):
            if x not in ids:
                raise ClaimsError(f"{path}: claim '{c['id']}': summarizes '{x}', which is not a claim of this file")
            if "summarizes" in next(d for d in out if d["id"] == x):
                raise ClaimsError(f"{path}: claim '{c['id']}': summarizes '{x}', which itself summarizes others")
    return out


def summary_verdict(claim: dict, verdicts: dict) -> tuple[str, str]:
    """The verdict of a claim that ``summarizes`` others ("all theoretical predictions were
    validated"), from their verdicts ``{claim id: verdict}``: ``reproduced`` only if every
    one is; else ``not reproduced`` if one is, else ``depends`` if one does, else
    ``untestable``."""
    named = claim["summarizes"]
    by = {v: [x for x in named if verdicts[x] == v] for v in VERDICTS}
    for v in ("not reproduced", "depends", "untestable"):
        if by[v]:
            return v, (f"summarizes {len(named)} claims, {len(by['reproduced'])} reproduced; {v}: "
                       + ", ".join(by[v]))
    return "reproduced", f"summarizes {len(named)} claims, every one reproduced"


def claim_verdict(claim: dict, status: dict, kinds=None, why=None, proxy=None, members=None,
                  verdicts: dict | None = None) -> tuple[str, str, dict]:
    """``(verdict, why, readings)`` of one claim: a claim that ``summarizes`` others from
    ``verdicts`` (:func:`summary_verdict`), a claim with readings by its primary reading
    (:func:`reading_verdicts`), any other by :func:`verdict`."""
    if "summarizes" in claim:
        return (*summary_verdict(claim, verdicts or {}), {})
    readings = reading_verdicts(claim, status, kinds, why, proxy, members)
    if readings:
        v, w = readings[claim["primary"]]
        return v, (f"under the primary reading '{claim['primary']}' "
                   f"({' '.join(str(claim['primary_why']).split())}): {w}"), readings
    return (*verdict(claim, status, kinds, why, proxy, members), {})


def _choices(raw, where: str) -> tuple[dict, dict, dict]:
    """``choices`` in either form, as ``({name: [row ids]}, {name: {admissible, why, reading,
    untestable}}, {name: {member, admissible, why}})``; the last are the named members of a
    calibration's near-optimal set (``member: k``, judged on every counted row, :func:`verdict`). The short form ``name: [row ids]`` is an admissible choice; the full form
    ``name: {rows, admissible, why}`` states whether the choice meets the paper's premises and
    the written criterion for it (``admissible: false`` is shown and never flips a verdict),
    and a reading of the claim's words is ``reading: true`` (``rows: []`` with ``untestable:
    why`` when nothing computes it)."""
    if not isinstance(raw, dict):
        raise ClaimsError(f"{where}: 'choices' must map each choice to its rows")
    rows, info, members = {}, {}, {}
    for name, v in raw.items():
        w = f"{where}: choice {name!r}"
        if isinstance(v, list):
            v = {"rows": v, "admissible": True, "why": ""}
        if not isinstance(v, dict):
            raise ClaimsError(f"{w}: must be a list of row ids or a mapping {{rows, admissible, why}}")
        unknown = sorted(set(v) - set(CHOICE_KEYS))
        if unknown:
            raise ClaimsError(f"{w}: unknown key '{unknown[0]}' (known: {', '.join(CHOICE_KEYS)})")
        member = v.get("member")
        if member is not None:
            if isinstance(member, bool) or not isinstance(member, int) or member < 1:
                raise ClaimsError(f"{w}: member must be the number (>= 1) of a near-optimal calibration "
                                  f"(member 0 is the fitted optimum, the claim's own verdict)")
            if "rows" in v or v.get("reading"):
                raise ClaimsError(f"{w}: a calibration member is judged on every counted row of the claim: "
                                  f"no 'rows', not a reading")
            v = dict(v, rows=[])
        ids = v.get("rows")
        if not isinstance(ids, list) or not all(isinstance(x, str) for x in ids):
            raise ClaimsError(f"{w}: 'rows' must be a list of published row ids")
        reading = v.get("reading", False)
        if not isinstance(reading, bool):
            raise ClaimsError(f"{w}: reading must be true or false")
        untestable = " ".join(str(v.get("untestable", "")).split())
        if not ids and not (reading and untestable) and member is None:
            raise ClaimsError(f"{w}: no rows; only a reading may have none, with 'untestable: why'")
        if ids and untestable:
            raise ClaimsError(f"{w}: has both rows and 'untestable'")
        admissible = v.get("admissible", True)
        if not isinstance(admissible, bool):
            raise ClaimsError(f"{w}: admissible must be true or false")
        why = " ".join(str(v.get("why", "")).split())
        if not admissible and not why:
            raise ClaimsError(f"{w}: an inadmissible choice says why (which premise or criterion it fails)")
        if member is not None:
            members[name] = {"member": member, "admissible": admissible, "why": why}
            continue
        rows[name] = list(ids)
        info[name] = {"admissible": admissible, "why": why, "reading": reading, "untestable": untestable}
    if len(rows) == 1:
        raise ClaimsError(f"{where}: 'choices' needs at least two choices to compare")
    return rows, info, members


def _check_readings(c: dict, where: str) -> None:
    """Several readings of a claim's words name the ``primary`` one (with ``primary_why``),
    whose verdict is the claim's; ``primary`` without readings is an error."""
    readings = [k for k, v in c["choice_info"].items() if v["reading"]]
    if "primary" not in c:
        if len(readings) > 1:
            raise ClaimsError(f"{where}: {len(readings)} readings; name the 'primary' one (the one the paper most "
                              f"plausibly meant) and why ('primary_why')")
        if "primary_why" in c:
            raise ClaimsError(f"{where}: 'primary_why' without 'primary'")
        return
    if c["primary"] not in readings:
        raise ClaimsError(f"{where}: primary {c['primary']!r} is not one of its readings "
                          f"({', '.join(readings) or 'none: mark choices reading: true'})")
    if not " ".join(str(c.get("primary_why", "")).split()):
        raise ClaimsError(f"{where}: primary needs 'primary_why' (why the paper most plausibly meant it)")


def _all_reproduced(ids, status) -> bool:
    return all(status[x] == "reproduced" for x in ids)


def _unresolved_reason(ids, why: dict) -> str:
    """"below resolution" / "inconclusive" (both, joined, in the order of
    :data:`~replicate.vocabulary.UNRESOLVED_REASONS`) of unresolved rows, from their ``why``."""
    found = [r for r in UNRESOLVED_REASONS if any(str(why.get(x, "")).startswith(r) for x in ids)]
    return ", ".join(found) or UNRESOLVED_REASONS[0]


def _member_holds(k: int, rows, status: dict, members: dict) -> list:
    """The rows that near-optimal calibration member ``k`` does not reproduce: a row with a
    calibration spread through its ``members_reproducing``, any other row through its status
    (it does not depend on the calibration)."""
    return [x for x in rows if not (k in members[x] if x in members else status[x] == "reproduced")]


def calibration_members(rows, status: dict, members: dict):
    """The near-optimal calibration members (>= 1) that reproduce every one of ``rows``
    together; None when none of the rows has a calibration spread."""
    if not any(x in members for x in rows):
        return None
    cand = set().union(*(set(members[x]) for x in rows if x in members)) - {0}
    return sorted(k for k in cand if not _member_holds(k, rows, status, members))


def verdict(claim: dict, status: dict, kinds: dict | None = None, why: dict | None = None,
            proxy: dict | None = None, members: dict | None = None) -> tuple[str, str]:
    """The verdict on one claim from its evidence rows; returns (verdict, why).

    Parameters
    ----------
    claim : dict
        One entry of :func:`load_claims`.
    status : dict
        ``{row id: status}`` of the paper's report rows.
    kinds : dict, optional
        ``{row id: kind}``; only the rows of a counted kind decide (module docstring, rule 3).
        Without it every row counts (a caller that has no kinds).
    why : dict, optional
        ``{row id: why}`` of the rows (the reason an unresolved row gives, rule 4).
    proxy : dict, optional
        ``{row id: the proxy's why, or None}``: the verdict's reason notes every proxy row.
    members : dict, optional
        ``{row id: members_reproducing}`` of the rows with a calibration spread
        (:mod:`replicate.check`): a named member (``choices: {name: {member: k}}``) that
        reproduces every counted, decided row makes a claim that fails at the fitted optimum
        ``depends`` (issue 27 item 4); one that does not is shown and changes nothing.
    """
    evidence = claim.get("evidence", [])
    why, proxy = why or {}, proxy or {}
    if not evidence:
        return "untestable", " ".join(str(claim.get("untestable", "")).split())
    missing = [x for x in evidence if status.get(x, "missing") == "missing"]
    if missing:
        return "untestable", f"evidence not built yet: {', '.join(missing)}"
    counted = [x for x in evidence if kinds is None or kinds.get(x) in PREDICTIVE]
    shown = [x for x in evidence if x not in counted]
    notes = []
    if shown:
        by_kind = sorted({str(kinds.get(x)) for x in shown})
        notes.append(f"shown, not counted ({', '.join(by_kind)}): {', '.join(shown)}")
    if not counted:
        return "untestable", ("no prediction or experimental evidence (only " + ", ".join(by_kind)
                              + "): nothing predicts it")
    dropped = [x for x in counted if status[x] == "unresolved"]
    decided = [x for x in counted if x not in dropped]
    if dropped:
        notes.append(f"unresolved, dropped ({_unresolved_reason(dropped, why)}): {', '.join(dropped)}")
    if not decided:
        return "untestable", f"{_unresolved_reason(dropped, why)}: every counted evidence row is unresolved " \
                             f"({', '.join(dropped)})"
    proxies = [x for x in decided if proxy.get(x)]
    if proxies:
        notes.append("proxy (a model quantity standing in for an experimental statement): "
                     + "; ".join(f"{x} ({proxy[x]})" for x in proxies))
    v, reason = _decide(claim, decided, status, "every evidence row" if decided == evidence else "every counted row")
    v, reason = _decide_members(claim, decided, status, members or {}, v, reason)
    return v, "; ".join([reason] + notes)


def _decide_members(claim: dict, decided: list, status: dict, members: dict, v: str, reason: str) -> tuple[str, str]:
    """The named near-optimal calibration members (module docstring of :func:`verdict`)."""
    mc = claim.get("member_choices", {})
    if not mc:
        return v, reason
    holds, shown = [], []
    for name, m in mc.items():
        bad = _member_holds(m["member"], decided, status, members)
        if not m["admissible"]:
            shown.append(f"{name} (inadmissible, shown, not judged: {m['why']})")
        elif bad:
            shown.append(f"{name} (member {m['member']} does not reproduce {', '.join(bad)})")
        else:
            holds.append(f"{name} (member {m['member']})")
    tail = ("; calibration members shown: " + "; ".join(shown)) if shown else ""
    if holds and v != "reproduced":
        return "depends", (f"holds under the near-optimal calibration {'; '.join(holds)}; not under the fitted "
                           f"optimum ({reason})" + tail)
    if holds:
        reason += "; also under the near-optimal calibration " + "; ".join(holds)
    return v, reason + tail


def _decide(claim: dict, decided: list, status: dict, every: str) -> tuple[str, str]:
    """Rule 5 of the module docstring, on the counted, decided rows only (``every``: how the
    reason names them)."""
    info = claim.get("choice_info", {})
    shown = [k for k in claim.get("choices", {}) if not info.get(k, {}).get("admissible", True)]
    choices = {k: v for k, v in claim.get("choices", {}).items() if k not in shown}
    if shown:  # inadmissible choices are shown and never flip the verdict: their own rows do not decide
        theirs = {x for k in shown for x in claim["choices"][k]} - {x for v in choices.values() for x in v}
        decided = [x for x in decided if x not in theirs]
        v, reason = _decide(dict(claim, choices=choices, choice_info={}), decided, status, every)
        return v, reason + "; inadmissible, shown, not judged: " + "; ".join(
            f"{k} ({info[k]['why']})" for k in shown)
    if not choices:
        bad = [x for x in decided if status[x] != "reproduced"]
        if not bad:
            return "reproduced", f"{every} reproduced"
        return "not reproduced", f"not reproduced: {', '.join(bad)}"
    under = {x for ids in choices.values() for x in ids}
    common = [x for x in decided if x not in under]
    judged = {label: [x for x in ids if x in decided] for label, ids in choices.items()}
    unjudged = [label for label, ids in judged.items() if not ids and not common]
    holds = {label: _all_reproduced(common + ids, status) for label, ids in judged.items() if label not in unjudged}
    yes = [k for k, v in holds.items() if v]
    no = [k for k, v in holds.items() if not v]
    tail = f" (no counted, decided row under {'; '.join(unjudged)})" if unjudged else ""
    if not no:
        return "reproduced", f"{every} reproduced under every choice" + tail
    if not yes:
        return "not reproduced", f"fails under every choice ({'; '.join(no)})" + tail
    return "depends", f"holds under {'; '.join(yes)}; not under {'; '.join(no)}" + tail


def evaluate(paper: str, claims: list[dict], rows: list[dict]) -> list[dict]:
    """Report entries (``report.json`` ``claims``) for one paper's claims against its rows."""
    mine = [r for r in rows if r["paper"] == paper]
    status = {r["id"]: r["status"] for r in mine}
    kinds = {r["id"]: r["kind"] for r in mine}
    whys = {r["id"]: r.get("why", "") for r in mine}
    proxy = {r["id"]: r.get("proxy") for r in mine}
    members = {r["id"]: list(r["members_reproducing"]) for r in mine if r.get("members_reproducing") is not None}
    out, verdicts = {}, {}
    for c in sorted(claims, key=lambda c: "summarizes" in c):  # the summaries after what they name
        v, why, readings = claim_verdict(c, status, kinds, whys, proxy, members, verdicts)
        verdicts[c["id"]] = v
        evidence = list(c.get("evidence", []))
        if "summarizes" in c:  # the named claims' evidence, each row once
            evidence = list(dict.fromkeys(x for k in c["summarizes"] for x in out[k]["evidence"]))
        counted = [x for x in evidence if kinds.get(x) in PREDICTIVE and status.get(x) != "unresolved"]
        note = " ".join(str(c.get("note", "")).split())
        out[c["id"]] = {"paper": paper, "id": c["id"], "claim": " ".join(str(c["claim"]).split()),
                        "source": str(c["source"]), "verdict": v, "why": why,
                        "recorded": c.get("verdict"), "evidence": evidence,
                        "choices": {k: list(v) for k, v in c.get("choices", {}).items()},
                        "note": note, "because": list(c.get("because", [])),
                        "readings": {k: rv for k, (rv, _) in readings.items()},
                        "calibration_members": calibration_members(counted, status, members),
                        "member_choices": {k: m["member"] for k, m in c.get("member_choices", {}).items()},
                        "summarizes": list(c.get("summarizes", []))}
    return [out[c["id"]] for c in claims]


def reading_verdicts(claim: dict, status: dict, kinds=None, why=None, proxy=None, members=None) -> dict:
    """``{reading: (verdict, why)}`` for a claim with readings (choices marked ``reading``):
    each reading judged on its own rows and the rows common to all, the other choices as
    usual; a reading with nothing to compute is ``untestable`` with its reason. ``{}`` for
    a claim without a ``primary`` reading."""
    if "primary" not in claim:
        return {}
    info = claim.get("choice_info", {})
    readings = [k for k, v in info.items() if v["reading"]]
    out = {}
    for r in readings:
        if info[r]["untestable"]:
            out[r] = ("untestable", info[r]["untestable"])
            continue
        others = {x for k in readings if k != r for x in claim["choices"][k]} - set(claim["choices"][r])
        sub = dict(claim, evidence=[x for x in claim["evidence"] if x not in others],
                   choices={k: v for k, v in claim["choices"].items() if k not in readings},
                   choice_info={k: v for k, v in info.items() if k not in readings})
        out[r] = verdict(sub, status, kinds, why, proxy, members)
    return out
