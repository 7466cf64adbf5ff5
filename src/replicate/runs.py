"""Named runs (README "Runs"): ``snakemake --config run=NAME`` builds into ``runs/NAME/``,
which mirrors the workspace (``results/<paper>/<result>/...``, ``figures/<paper>/...``,
``results/report.{json,md,html}``; :func:`replicate.project.run_prefix`). At the end of each
invocation that ran jobs, the Snakefile's ``onsuccess`` writes ``runs/NAME/run.json``
(:func:`record`, schema ``workflow/schemas/run.schema.json``); ``python -m replicate runs``
lists the runs (:func:`list_runs`, :func:`format_runs`).

The workspace itself (the default run) is not listed; ``runs/scratch/`` (what ``compute``,
``figure`` and ``check`` write by hand) is listed without a record.
"""
from __future__ import annotations

import datetime as _dt
import json
import sys
from pathlib import Path

from replicate.errors import InputError

__all__ = ["RunError", "RUN_JSON", "config_differs", "record", "list_runs", "format_runs", "main_runs"]

#: a run's record, beside its results/ and figures/
RUN_JSON = "run.json"


class RunError(InputError):
    """An unreadable or malformed ``runs/<name>/run.json`` (one line naming the file)."""


def config_differs(cfg: dict, default: dict) -> dict:
    """The keys of ``cfg`` whose value differs from ``default``'s, nested as in the config and
    only the differing leaves: ``{"options": {"damaren2000/fig4": {"periods": 3}}}``. A key
    of ``default`` that ``cfg`` lacks is None; the key ``run`` is left out at the top."""
    def diff(a: dict, b: dict) -> dict:
        out = {}
        for k in sorted(set(a) | set(b), key=str):
            x, y = a.get(k), b.get(k)
            if x == y:
                continue
            out[k] = diff(x, y) if isinstance(x, dict) and isinstance(y, dict) else x
        return out

    return diff({k: v for k, v in cfg.items() if k != "run"}, {k: v for k, v in default.items() if k != "run"})


def record(name: str, cfg: dict, default_config, root=".", configfiles=(), now=None) -> dict:
    """Write ``<root>/runs/<name>/run.json`` (atomic, validated) and return it: the name, the
    tree's git commit and dirty flag, the date (ISO 8601 UTC), :func:`config_differs` of the
    run's merged config against ``default_config`` (workflow/config.yaml), the config files
    read, and the headline and claim verdicts of the run's ``results/report.json`` (None
    without one)."""
    from replicate.io.provenance import git_state
    from replicate.io.tables import write_json
    from replicate.params import load_yaml

    root = Path(root)
    run = root / "runs" / name
    commit, dirty = git_state(root)
    default = load_yaml(default_config)
    headline = verdicts = None
    report = run / "results" / "report.json"
    if report.is_file():
        try:
            doc = json.loads(report.read_text())
            headline = doc["headline"]
            verdicts = {}
            for c in doc.get("claims", []):
                verdicts[c["verdict"]] = verdicts.get(c["verdict"], 0) + 1
        except (OSError, ValueError, KeyError, TypeError):
            headline = verdicts = None  # a half-written report says nothing here
    now = now or _dt.datetime.now(_dt.timezone.utc)
    doc = {"name": name, "commit": commit, "dirty": bool(dirty),
           "date": now.astimezone(_dt.timezone.utc).replace(microsecond=0).isoformat(),
           "differs": config_differs(dict(cfg), dict(default or {})), "configfiles": [str(f) for f in configfiles],
           "headline": headline, "verdicts": verdicts}
    write_json(run / RUN_JSON, doc, schema="run")
    return doc


def list_runs(root=".") -> list[dict]:
    """Every directory under ``<root>/runs/``, as its ``run.json`` with ``path`` (relative to
    ``root``) added, oldest first (by date, then name); a directory without a record
    (``scratch``, a run that has not finished) has None for every field but ``name``, ``path``
    and ``note``. A malformed record is a :class:`RunError`."""
    from replicate.io import schemas

    root = Path(root)
    base = root / "runs"
    out = []
    for d in sorted(p for p in base.iterdir() if p.is_dir()) if base.is_dir() else ():
        path = d / RUN_JSON
        rel = d.relative_to(root).as_posix()
        if not path.is_file():
            why = ("python -m replicate compute, figure and check by hand" if d.name == "scratch"
                   else "no run.json: the run has not finished")
            out.append({"name": d.name, "path": rel, "commit": None, "dirty": None, "date": None, "differs": None,
                        "configfiles": None, "headline": None, "verdicts": None, "note": why})
            continue
        try:
            doc = json.loads(path.read_text())
            schemas.validate("run", doc, path)
        except (OSError, ValueError) as exc:
            raise RunError(f"{path}: unreadable ({type(exc).__name__}: {str(exc)[:120]})") from None
        except InputError as exc:
            raise RunError(str(exc)) from None
        out.append(dict({"configfiles": None, "verdicts": None}, **doc, path=rel, note=None))
    return sorted(out, key=lambda r: (r["date"] is None, r["date"] or "", r["name"]))


def _flat(d: dict, prefix: str = "") -> list[str]:
    out = []
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            out += _flat(v, f"{key}.")
        else:
            out.append(f"{key}={json.dumps(v, sort_keys=True, separators=(',', ':'))}")
    return out


def headline_text(h: dict | None, verdicts: dict | None = None) -> str:
    """A few words on a report's ``headline`` (all papers together): "A of N independent checks
    reproduced, D deviating, F rows failed" (and missing, unresolved when there are any), then
    the claims reproduced."""
    if not isinstance(h, dict):
        return "no report"
    a = h.get("all") if isinstance(h.get("all"), dict) else next((v for v in h.values() if isinstance(v, dict)), {})
    try:
        s = f"{a['checks_reproduced']} of {a['checks']} independent checks reproduced, {a['checks_deviation']} deviating"
        for k in ("missing", "unresolved"):
            if a.get(k):
                s += f", {a[k]} {k}"
        s += f", {a['failed']} row{'' if a['failed'] == 1 else 's'} failed"
    except (KeyError, TypeError):
        return "headline not readable"
    if verdicts:
        n = sum(verdicts.values())
        s += f"; claims: {verdicts.get('reproduced', 0)} of {n} reproduced"
    return s


def format_runs(runs: list[dict]) -> str:
    """The runs as text: per run its name, date and commit, then the config that differs and
    the headline on indented lines."""
    if not runs:
        return "no runs under runs/ (make one: snakemake --cores 2 --config run=NAME)"
    lines = []
    for r in runs:
        if r["note"]:
            lines += [f"{r['name']}  ({r['path']}/: {r['note']})"]
            continue
        commit = (r["commit"] or "?")[:12] + (" (dirty)" if r["dirty"] else "")
        lines.append(f"{r['name']}  {r['date']}  commit {commit}")
        lines.append("    differs:  " + ("; ".join(_flat(r["differs"])) or "nothing (the default config)"))
        lines.append("    headline: " + headline_text(r["headline"], r.get("verdicts")))
    return "\n".join(lines)


def main_runs(args, root) -> int:
    """``python -m replicate runs [--json]``."""
    runs = list_runs(root)
    if getattr(args, "json", False):
        print(json.dumps(runs, indent=2, sort_keys=True))
    else:
        print(format_runs(runs), file=sys.stdout)
    return 0
