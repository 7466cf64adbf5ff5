"""``python -m replicate``: the command line, and the only place that resolves paths.

Subcommands
-----------
compute PAPER RESULT     run ``replicate.<paper>.<result>.compute`` and write its summary,
                         MCAP logs and systems.json under ``runs/scratch/results/<paper>/<result>/``
                         (``--into results``: the workspace's ``results/``; ``--into NAME``: ``runs/NAME/``)
figure PAPER NAME        draw ``figures/<paper>/<NAME>.{png,pdf}`` from saved results (same ``--into``)
check PAPER RESULT       compare the summary with ``data/<paper>/published.yaml`` (same ``--into``)
runs                     the named runs under ``runs/``: commit, options, headline, date
validate                 check the config and every parameter file (what the Snakefile does)
diff A B                 compare two MCAP files, two results trees or two reports
report                   the replication report (see :mod:`replicate.report`)
list                     papers, results and figures: built, missing or stale
new PAPER                start a paper from templates (package, data files, tests)

Exit codes: 0 success, 1 a difference/failed check where the command gates on it, 2 bad
input (one line on stderr, no traceback).
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys
import time
from pathlib import Path

__all__ = ["main", "ROOT"]

from replicate.project import ROOT, SCRATCH, WORKSPACE, run_root  # noqa: E402  (ROOT re-exported: the project root)


def _die(msg: str) -> int:
    print(f"replicate: error: {msg}", file=sys.stderr)
    return 2


def _run_dir(args) -> Path:
    """The run ``--into`` names: the directory holding its ``results/`` and ``figures/``
    (:func:`replicate.project.run_root`; ``runs/scratch`` by default, the root for ``results``)."""
    return run_root(args.into, ROOT)


def _read_data(paper: str, names) -> dict:
    data_dir = ROOT / "data" / paper
    return {name: (data_dir / name).read_text() for name in names if (data_dir / name).is_file()}


def cmd_compute(args) -> int:
    import json

    from replicate import registry
    from replicate.io.mcaplog import write_series
    from replicate.io.provenance import provenance
    from replicate.io.tables import jsonable, write_json
    from replicate.runtime.job import modules_loaded, result_options
    from replicate.runtime.result import ComputeError, Result

    entry = registry.entry(args.paper, args.result)
    options = result_options(Path(args.config), args.paper, args.result, args.options)
    results_root = _run_dir(args) / "results"
    out = Path(args.out) if args.out else results_root / args.paper / args.result
    for name in entry.needs:  # read from the same run (README "Runs")
        if not (out.parent / name / "summary.json").is_file():
            return _die(f"{args.paper}/{args.result} reads {args.paper}/{name}, not built in {out.parent / name}: "
                        f"compute it there first, or work --into results")
    out.mkdir(parents=True, exist_ok=True)
    data_dir = ROOT / "data" / args.paper
    t0 = time.perf_counter()
    print(f"[{args.paper}/{args.result}] computing ...", file=sys.stderr, flush=True)
    module = importlib.import_module(entry.module)
    # a result that reads other results' files (Entry.inputs, the robustness adapters) takes the
    # run's results/ tree as the keyword results_root
    import inspect

    kw = {"results_root": results_root} if "results_root" in inspect.signature(module.compute).parameters else {}
    try:
        if entry.needs:
            from replicate.io.tables import read_summary

            needs = {}
            for name in entry.needs:
                dep = read_summary(out.parent / name / "summary.json")
                if dep["status"] != "ok":
                    raise ComputeError(f"needed result {args.paper}/{name} failed: {dep.get('message', '')}")
                needs[name] = dep["values"]
            res: Result = module.compute(options, data_dir, needs, **kw)
        else:
            res = module.compute(options, data_dir, **kw)
    except ComputeError as exc:  # bad input (InputError) propagates: exit 2, one line
        res = Result(values={}, status="failed", message=str(exc))
    elapsed = time.perf_counter() - t0
    prov = dict(provenance(str(ROOT)))
    prov.update(res.provenance)
    prov["compute_seconds"] = round(elapsed, 3)
    prov["options"] = dict(options)
    prov["modules_loaded"] = modules_loaded(ROOT)
    if res.status == "ok":
        extra, missing = entry.undeclared_keys(res.values)
        if extra or missing:
            what = (f"wrote summary key {extra[0]!r} it does not declare" if extra
                    else f"did not write declared summary key {missing[0]!r}")
            return _die(f"{args.paper}/{args.result}: compute {what} (declared: Entry.summary in "
                        f"src/replicate/{args.paper}/__init__.py; {len(extra)} undeclared, {len(missing)} missing)")
    names = {s.name for s in res.series}
    if res.status == "ok" and names != set(entry.logs):
        return _die(f"{args.paper}/{args.result}: compute produced logs {sorted(names)}, registry declares "
                    f"{sorted(entry.logs)}")
    params = _read_data(args.paper, entry.data)
    meta_common = {"provenance": {k: v for k, v in prov.items() if k != "compute_seconds"},
                   "parameters": params, "config": {"options": options, "paper": args.paper,
                                                      "result": args.result}}
    attachments = {"config.yaml": json.dumps(jsonable(options), sort_keys=True).encode()}
    attachments.update({f"data/{k}": v.encode() for k, v in params.items()})
    for s in res.series:
        meta = dict(meta_common, solver=dict(s.solver))
        write_series(out / f"{s.name}.mcap", s, meta, attachments)
    if entry.systems:
        if res.status == "ok" and res.systems is None:
            return _die(f"{args.paper}/{args.result}: registry declares systems.json but compute returned none")
        write_json(out / "systems.json", res.systems or {})
    summary = {"paper": args.paper, "result": args.result, "status": res.status, "message": res.message,
               "values": dict(res.values), "units": dict(res.units), "provenance": prov}
    if res.status == "failed":
        # declared outputs must exist for the DAG to finish; empty logs say "failed" in their metadata
        from replicate.runtime.result import Series
        import numpy as np

        for name in set(entry.logs) - names:
            write_series(out / f"{name}.mcap", Series(name, np.zeros(0), {}), dict(meta_common, solver={}),
                         attachments)
    write_json(out / "summary.json", summary)
    status = "ok" if res.status == "ok" else f"FAILED: {res.message}"
    print(f"[{args.paper}/{args.result}] {status} ({elapsed:.2f} s)", file=sys.stderr)
    return 0


def cmd_figure(args) -> int:
    from replicate import registry

    figs = {f.name: f for p, f in registry.figures((args.paper,))}
    if args.name not in figs:
        return _die(f"unknown figure {args.paper}/{args.name} (known: {', '.join(sorted(figs))})")
    fig = figs[args.name]
    run = _run_dir(args)
    out_dir = Path(args.out) if args.out else run / "figures" / args.paper
    out_dir.mkdir(parents=True, exist_ok=True)
    results = Path(args.results) if args.results else run / "results" / args.paper
    module = importlib.import_module(f"replicate.{args.paper}.figures.{fig.module}")
    module.plot(results, out_dir / f"{fig.name}.png", out_dir / f"{fig.name}.pdf")
    print(f"[{args.paper}] figure {fig.name} done", file=sys.stderr)
    return 0


def cmd_check(args) -> int:
    from replicate.check import STATUSES, check_result
    from replicate.io.tables import write_json

    res_dir = _run_dir(args) / "results" / args.paper / args.result
    rows = check_result(args.paper, args.result, ROOT / "data" / args.paper / "published.yaml",
                        res_dir / "summary.json")
    out = Path(args.out) if args.out else res_dir / "check.json"
    write_json(out, {"paper": args.paper, "result": args.result, "rows": rows}, schema="check")
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    print(f"[{args.paper}/{args.result}] check: " + ", ".join(f"{v} {k}" for k, v in counts.items()),
          file=sys.stderr)
    return 0


def cmd_validate(args) -> int:
    from replicate.validate import validate_all

    validate_all(Path(args.config), ROOT)
    print("config and parameters are valid")  # stdout: the answer; errors and warnings go to stderr
    return 0


def cmd_diff(args) -> int:
    if getattr(args, "html", None):  # the page (replicate.diff_html), which also prints the diff
        from replicate.diff_html import main as html_main

        return html_main(args, ROOT)
    from replicate.diff import main as diff_main

    return diff_main(args, ROOT)


def cmd_report(args) -> int:
    try:
        report = importlib.import_module("replicate.report")
    except ModuleNotFoundError:
        return _die("the report is not built yet (replicate.report is missing)")
    return report.main(args, ROOT)


def cmd_new(args) -> int:
    """``python -m replicate new PAPER [--citation TEXT]`` (:mod:`replicate.scaffold`, imported
    only here: it is no job's code input)."""
    from replicate.scaffold import main_new

    return main_new(args.argv, ROOT)


def list_state(papers) -> dict:
    """``{paper: {"results": [{result, state, path}], "figures": [{figure, state, path, caption}]}}``:
    each result and figure of ``papers`` marked built, missing or stale by its rule's outputs
    and inputs (:mod:`replicate.dag`, as the DAG judges them)."""
    from replicate import dag, registry

    out = {}
    for paper in papers:
        entries = registry.entries((paper,))
        results = [{"result": e.result, "path": f"{dag.result_dir(e)}/",
                    "state": dag.state(dag.result_outputs(e), dag.result_code(e, ROOT) + dag.result_data(e), ROOT)}
                   for e in entries]
        figures = [{"figure": fig.name, "path": f"figures/{paper}/{fig.name}.png", "caption": fig.caption,
                    "state": dag.state(dag.figure_outputs(paper, fig), dag.figure_inputs(paper, fig, entries), ROOT)}
                   for _, fig in registry.figures((paper,))]
        out[paper] = {"results": results, "figures": figures}
    return out


def cmd_list(args) -> int:
    """Papers, results and figures, each marked built, missing or stale (``--json``: the same
    as :func:`list_state`); on a terminal the lines fit its width."""
    import json

    from replicate import registry
    from replicate.report.kit import fit_columns, output_width

    state = list_state(args.paper or list(registry.papers()))
    if args.json:
        print(json.dumps({"papers": state}, indent=2))
        return 0
    width = output_width()
    for paper, d in state.items():
        print(paper)
        body = ([["result", r["result"], r["state"], r["path"], ""] for r in d["results"]]
                + [["figure", f["figure"], f["state"], f["path"], f"({f['caption']})"] for f in d["figures"]])
        lines, _ = fit_columns(["type", "name", "state", "path", "caption"], body,
                               None if width is None else width - 2, keep={"type", "name", "state", "path"},
                               firm={"type", "name", "state", "path"}, floor={"caption": 16})
        for line in lines[2:]:  # without the header and its rule: the paper's name heads its lines
            print(f"  {line}".rstrip())
    return 0


def cmd_runs(args) -> int:
    """The named runs under ``runs/`` (:mod:`replicate.runs`)."""
    from replicate.runs import main_runs

    return main_runs(args, ROOT)


def registry_papers() -> tuple[str, ...]:
    from replicate.registry import names  # a text scan: the parser imports no paper

    return names()


#: the top-level help (``python -m replicate -h``): what the tool does, for its user
USAGE = """\
Reproduce the published numbers, figures and claims of three papers on passivity-based
control of flexible manipulators (Damaren 2000; Forbes and Damaren 2011, 2012) and say,
number by number and claim by claim, which are reproduced. Snakemake runs the whole
pipeline (snakemake --cores 2); these commands report on its results, compute or check
one result, and compare two runs.
"""

EXAMPLES = """\
common commands:
  python -m replicate report                        the headline, then every published number
  python -m replicate report --claims               the papers' claims and their verdicts
  python -m replicate report --paper forbes2012 --status deviation
                                                    one paper's numbers that deviate, and why
  python -m replicate report --why forbes2012/g1star_pr
                                                    one row in full: values, tolerance, reason,
                                                    its finding and the claims that cite it
  python -m replicate report --json --paper forbes2012
                                                    the same as JSON, for scripts (every listing
                                                    command has --json and honours its filters)
  python -m replicate list                          results and figures: built, missing or stale
  python -m replicate validate                      check the config and the papers' data files
  python -m replicate compute damaren2000 table2    compute one result without Snakemake
  python -m replicate diff results/ other/results   compare two runs

'python -m replicate COMMAND -h' gives a command's options. On a terminal, tables fit its
width (COLUMNS); piped or redirected, every column is printed in full.

exit codes: 0 success; 1 a failed check or a difference, where the command gates on it
(report --check, diff); 2 bad input (one line on stderr naming the file and the key).
"""


def version_text() -> str:
    """``replicate 0.1.0``, with the git commit of the checkout when there is one."""
    import subprocess

    from replicate import __version__

    text = f"replicate {__version__}"
    if (ROOT / ".git").exists():
        try:
            commit = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT, capture_output=True,
                                    text=True, timeout=10).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            commit = ""
        if commit:
            text += f" (git {commit})"
    return text


class _Version(argparse.Action):
    """``--version``: the version text is worked out only when asked for (it runs git)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m replicate", description=USAGE, epilog=EXAMPLES,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action=_Version, help="print the version (and the git commit of this checkout)")
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND")
    default_cfg = str(ROOT / "workflow" / "config.yaml")

    c = sub.add_parser("compute", help="compute one result")
    c.add_argument("paper", help="paper id, e.g. damaren2000 (see 'list')")
    c.add_argument("result", help="result id of that paper, e.g. table2 (see 'list')")
    c.add_argument("--config", default=default_cfg, help="config file with the result's options "
                                                          "(default workflow/config.yaml)")
    into = dict(metavar="RUN", default=SCRATCH,
                help=f"the run to read and write: a name under runs/ (default {SCRATCH}: runs/{SCRATCH}/, so the DAG's "
                     f"files never go stale), or {WORKSPACE} for the workspace's results/ and figures/")
    c.add_argument("--into", **into)
    c.add_argument("--out", help="output directory (default <run>/results/<paper>/<result>, see --into)")
    c.add_argument("--options", metavar="JSON", help="the result's options as a JSON object (what the DAG passes: "
                                                     "the merged --configfile/--config options); overrides --config")
    c.set_defaults(func=cmd_compute)

    f = sub.add_parser("figure", help="draw one figure (PNG and PDF) from the saved results")
    f.add_argument("paper", help="paper id, e.g. damaren2000")
    f.add_argument("name", help="figure name of that paper, e.g. fig7 (see 'list')")
    f.add_argument("--into", **into)
    f.add_argument("--results", help="results/<paper> directory to read (default <run>/results/<paper>, see --into)")
    f.add_argument("--out", help="output directory (default <run>/figures/<paper>)")
    f.set_defaults(func=cmd_figure)

    k = sub.add_parser("check", help="compare one result with the paper's published numbers "
                                     "(data/<paper>/published.yaml)")
    k.add_argument("paper", help="paper id, e.g. damaren2000")
    k.add_argument("result", help="result id of that paper, e.g. table2")
    k.add_argument("--into", **into)
    k.add_argument("--out", help="check file to write (default <run>/results/<paper>/<result>/check.json, see --into)")
    k.set_defaults(func=cmd_check)

    v = sub.add_parser("validate", help="check the config and every paper's data files (parameters, published "
                                        "numbers, claims, findings, errata), as Snakemake does before a run")
    v.add_argument("--config", default=default_cfg, help="config file to validate (default workflow/config.yaml)")
    v.set_defaults(func=cmd_validate)

    d = sub.add_parser("diff", help="compare two runs, MCAP files, results trees or reports")
    d.add_argument("a", help="first run directory (holding results/ and figures/: '.' or runs/NAME), results tree, "
                             "MCAP file, summary.json or report.json")
    d.add_argument("b", help="second one, of the same type")
    d.add_argument("--rtol", type=float, default=1e-9, help="relative tolerance on each value (default 1e-9)")
    d.add_argument("--atol", type=float, default=1e-12, help="absolute tolerance on each value (default 1e-12)")
    d.add_argument("--tolerances", metavar="FILE", help="declared tolerances per field (e.g. "
                   "workflow/diff-tolerances.yaml); also compares the trees' report.json statuses and verdicts")
    d.add_argument("--fields", action="store_true", help="list every field compared, not only a summary of "
                                                         "those that differ")
    d.add_argument("--json", action="store_true", help="machine-readable output (keys claims, rows, figures, "
                                                       "fields, ...)")
    d.add_argument("--html", metavar="OUT", help="also write one self-contained HTML page of the diff to OUT "
                                                 "(verdicts, rows, figures side by side with their pixel "
                                                 "difference, summary values, time-series overlays, provenance)")
    d.add_argument("--max-channels", type=int, default=6, metavar="N",
                   help="--html: draw at most N changed channels per MCAP file, largest difference first (default 6)")
    d.set_defaults(func=cmd_diff)

    from replicate.vocabulary import KINDS, STATUSES, VERDICTS

    r = sub.add_parser("report", help="what is reproduced: the headline per paper, then every published number "
                                      "(or claim) with its status and why")
    r.add_argument("--json", action="store_true", help="print the report document (as in report.json) as JSON, "
                                                       "narrowed by --paper, --kind, --status and --claims")
    r.add_argument("--check", action="store_true", help="exit 1 if any row is 'failed'")
    r.add_argument("--build", action="store_true", help="(re)write results/report.{json,md,html}")
    r.add_argument("--why", metavar="ROW", help="one row in full: status, values, tolerance and its reason, why it "
                                                "is not reproduced, its finding and its claims (ROW: paper/row_id, "
                                                "or a row id one paper alone uses; the 'id' column)")
    r.add_argument("--into", metavar="RUN", default=WORKSPACE,
                   help=f"the run to report on (and --build into): a name under runs/, or {WORKSPACE} (default: "
                        f"the workspace)")
    r.add_argument("--paper", action="append", choices=registry_papers(), metavar="P",
                   help="show only this paper's headline, rows or claims (repeatable); a failed row of any "
                        "paper is still named on the first line")
    r.add_argument("--kind", action="append", choices=KINDS, metavar="K",
                   help=f"show only rows of this kind (repeatable): {', '.join(KINDS)}")
    r.add_argument("--status", action="append", choices=STATUSES + VERDICTS[1:], metavar="S",
                   help=f"show only rows with this status ({', '.join(STATUSES)}), or with --claims only claims "
                        f"with this verdict ({', '.join(VERDICTS)}) (repeatable)")
    r.add_argument("--claims", action="store_true", help="show the papers' claims and their verdicts "
                                                         "instead of the rows")
    r.set_defaults(func=cmd_report)

    ls = sub.add_parser("list", help="each paper's results and figures: built, missing or stale (needs a rerun)")
    ls.add_argument("--paper", action="append", choices=registry_papers(), metavar="P",
                    help="list only this paper (repeatable)")
    ls.add_argument("--json", action="store_true", help="print the list as JSON: {papers: {P: {results, figures}}}")
    ls.set_defaults(func=cmd_list)
    rn = sub.add_parser("runs", help="the named runs under runs/: commit, options that differ, headline, date")
    rn.add_argument("--json", action="store_true", help="print the runs as a JSON list of objects")
    rn.set_defaults(func=cmd_runs)
    n = sub.add_parser("new", add_help=False, prefix_chars="+",  # replicate.scaffold parses the rest (new -h)
                       help="start a paper: package skeleton, data files and a test, from templates")
    n.add_argument("argv", nargs="*", help="PAPER [--citation TEXT]")
    n.set_defaults(func=cmd_new)
    return p


def _input_errors() -> tuple:
    """The bad-input exceptions (exit 2, one line): :class:`replicate.errors.InputError` and
    its subclasses (``ParameterError``, ``PublishedError``, ``ClaimsError``, ``SummaryError``,
    ``LogError``, ``UnknownResult``, ...), imported only when something was raised."""
    from replicate.errors import InputError

    return (InputError,)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # output piped into head: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except Exception as exc:  # noqa: BLE001  (bad input: one line, exit 2; anything else: the traceback)
        if isinstance(exc, _input_errors()):
            return _die(str(exc))
        raise
