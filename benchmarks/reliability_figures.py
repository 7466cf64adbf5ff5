"""The measured figures of issue 6 (reliability), printed as a table and as JSON.

    PYTHONPATH=src .venv/bin/python benchmarks/reliability_figures.py [--mutations 1200]
        [--cli 30] [--param-mutations 300] [--dag] [--json out.json]

- bad inputs: the catalogue ``tests/reliability/bad_inputs/`` through the Snakefile's
  validation in this process (and, with ``--dag``, through the real ``snakemake`` in a
  copy of the tree): tried, rejected with the expected one-line message, crashes;
- parameter fuzz: seeded damage to each paper's ``parameters.yaml``: accepted, rejected,
  crashes (tracebacks at DAG build);
- MCAP fuzz: seeded truncations, bit flips, splices ... of pipeline logs through
  ``read_log`` and ``replicate.diff`` in-process: recovered, rejected, wrong (read without
  error but different), crashes, hangs; and a subset through ``python -m replicate diff``.

Nothing here is timed against a budget; the counts are the figures of the issue note.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT / "tests" / "reliability")]

import reliability_support as rs  # noqa: E402


def bad_inputs(work: Path, dag: bool) -> dict:
    cases = rs.load_cases()
    out = {"tried": len(cases), "rejected_as_expected": 0, "accepted": 0, "wrong_message": 0, "crash": 0,
           "failures": []}
    for c in cases:
        tree = work / f"bad_{c.name}"
        (tree / "workflow").mkdir(parents=True)
        shutil.copy(ROOT / "workflow" / "config.yaml", tree / "workflow" / "config.yaml")
        shutil.copytree(ROOT / "data", tree / "data")
        try:
            rs.apply_case(c, tree)
            msg = rs.validate_in_process(tree)
        except Exception as exc:  # noqa: BLE001
            out["crash"] += 1
            out["failures"].append(f"{c.name}: {type(exc).__name__}: {exc}")
            continue
        if msg is None:
            out["accepted"] += 1
            out["failures"].append(f"{c.name}: accepted")
        elif msg.startswith(c.target + ": ") and all(p in msg for p in c.expect) and "\n" not in msg:
            out["rejected_as_expected"] += 1
        else:
            out["wrong_message"] += 1
            out["failures"].append(f"{c.name}: {msg}")
    if dag:
        tree = rs.small_tree(work / "dag")
        r = rs.run_snakemake(tree)
        assert r.returncode == 0, r.stderr[-2000:]
        before = rs.tree_hashes(tree / "results")
        originals = {t: (tree / t).read_bytes() for t in {c.target for c in cases}}
        papers = ["damaren2000"]
        n = ok = 0
        t0 = time.perf_counter()
        for i, c in enumerate(cases):
            if c.target != "workflow/config.yaml" and c.target.split("/")[1] not in papers:
                continue
            rs.apply_case(c, tree)
            r = rs.run_snakemake(tree, *(("--forceall",) if i % 2 else ()))
            (tree / c.target).write_bytes(originals[c.target])
            lines = rs.error_lines(r.stderr)
            n += 1
            ok += (r.returncode == 1 and len(lines) == 1 and "Traceback" not in r.stderr
                   and all(p in lines[0] for p in c.expect) and rs.tree_hashes(tree / "results") == before)
        out["snakefile"] = {"tried": n, "rejected_as_expected": ok, "seconds": round(time.perf_counter() - t0, 1)}
    return out


def param_fuzz(work: Path, n: int) -> dict:
    import importlib

    from replicate import registry

    out = {}
    for paper in registry.papers():
        if not (ROOT / "data" / paper / "parameters.yaml").is_file():
            continue
        try:
            importlib.import_module(f"replicate.{paper}.params")
        except ModuleNotFoundError:
            continue
        r = rs.fuzz_parameters(paper, n, seed=6, workdir=work / "params")
        out[paper] = dict(r["counts"], examples=r["examples"])
    return out


def mcap_fuzz(work: Path, n: int, n_cli: int) -> dict:
    seeds = rs.fuzz_seeds(work / "seeds")
    t0 = time.perf_counter()
    r = rs.fuzz_logs(seeds, n, 20001122, work / "mutated")
    seconds = time.perf_counter() - t0
    out = {"seeds": [s.name for s in seeds], "mutated": n, "seconds": round(seconds, 2), **r["counts"],
           "by_kind": r["by_kind"], "examples": r["examples"]}
    files = r["files"]
    rec = [f for f in files if f[2] == "recovered"][: n_cli // 5]
    rej = [f for f in files if f[2] == "rejected"]
    picked = rec + rej[:: max(1, len(rej) // max(1, n_cli - len(rec)))][: n_cli - len(rec)]
    cli = {"tried": len(picked), "exit0_equal": 0, "exit2_one_line": 0, "other": 0}
    for path, seed, verdict in picked:
        p = rs.cli_diff(seed, path)
        err = [ln for ln in p.stderr.splitlines() if ln.strip()]
        if p.returncode == 0 and verdict == "recovered":
            cli["exit0_equal"] += 1
        elif p.returncode == 2 and len(err) == 1 and "Traceback" not in p.stderr:
            cli["exit2_one_line"] += 1
        else:
            cli["other"] += 1
    out["cli"] = cli
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mutations", type=int, default=1200)
    ap.add_argument("--cli", type=int, default=30)
    ap.add_argument("--param-mutations", type=int, default=300)
    ap.add_argument("--dag", action="store_true", help="also run the catalogue through snakemake (slow)")
    ap.add_argument("--json", help="write the figures to this file")
    args = ap.parse_args(argv)
    work = Path(tempfile.mkdtemp(prefix="reliability_"))
    try:
        figs = {"bad_inputs": bad_inputs(work, args.dag), "parameter_fuzz": param_fuzz(work, args.param_mutations),
                "mcap_fuzz": mcap_fuzz(work, args.mutations, args.cli)}
    finally:
        shutil.rmtree(work, ignore_errors=True)
    b, m = figs["bad_inputs"], figs["mcap_fuzz"]
    print(f"bad inputs: {b['tried']} tried, {b['rejected_as_expected']} rejected with the expected one-line message, "
          f"{b['accepted']} accepted, {b['wrong_message']} wrong message, {b['crash']} crashes")
    if "snakefile" in b:
        s = b["snakefile"]
        print(f"  through snakemake: {s['tried']} tried, {s['rejected_as_expected']} rejected before any job with "
              f"results/ unchanged ({s['seconds']} s)")
    for paper, c in figs["parameter_fuzz"].items():
        print(f"parameter fuzz {paper}: {args.param_mutations} damaged files, {c.get('rejected', 0)} rejected, "
              f"{c.get('accepted', 0)} accepted, {c.get('crash', 0)} crashes")
    print(f"MCAP fuzz: {m['mutated']} mutated logs ({m['seconds']} s), {m.get('recovered', 0)} recovered, "
          f"{m.get('rejected', 0)} rejected, {m.get('wrong', 0)} read wrong, {m.get('crash', 0)} crashes, "
          f"{m.get('hang', 0)} hangs, {m.get('diff_inconsistent', 0)} diff inconsistent ({m.get('diffed', 0)} diffed)")
    c = m["cli"]
    print(f"  through `python -m replicate diff`: {c['tried']} tried, {c['exit0_equal']} equal (recovered), "
          f"{c['exit2_one_line']} one-line rejections, {c['other']} other")
    for line in b["failures"][:10]:
        print("  bad input failure:", line)
    if args.json:
        Path(args.json).write_text(json.dumps(figs, indent=2, sort_keys=True, default=str) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
