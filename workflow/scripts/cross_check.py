"""The CI cross-check (issue 24, item 5): this commit built a second time, in a fresh clone,
in another numerical environment (NumPy's AVX-512 dispatch disabled), must give the same
result in everything the method determines.

    python workflow/scripts/cross_check.py A B

A and B are the two clones, both built. Fails (exit 1, one line per problem) when a
summary status, a report row status or a claim verdict differs (``replicate diff
--tolerances workflow/diff-tolerances.yaml``, compared exactly), or when B's build left a
committed figure file changed (``git status`` of figures/: the figure rule keeps a committed
PNG and PDF unless a mark moved beyond its precision, workflow/figure-precision.yaml).
Values that differ beyond their declared tolerance are listed, not failed: the tolerance
file is measured between two OpenBLAS kernels, and this is a third environment.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def main(argv) -> int:
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[3].strip(), file=sys.stderr)
        return 2
    a, b = (Path(x).resolve() for x in argv)
    sys.path.insert(0, str(a / "src"))
    from replicate.diff import DiffError, diff_trees, load_tolerances

    try:
        rows = diff_trees(a / "results", b / "results", tolerances=load_tolerances(a / "workflow/diff-tolerances.yaml"))
    except DiffError as exc:
        print(f"cross-check: {exc}", file=sys.stderr)
        return 1
    problems = []
    decided = [r for r in rows if r["channel"] in ("rows", "claims") or (r["channel"] == "summary" and r["field"] == "status")]
    for r in decided:
        if not r["equal"]:
            what = {"rows": "row status", "claims": "claim verdict", "summary": "summary status"}[r["channel"]]
            problems.append(f"{what} differs: {r['file']} {r['field']} {r.get('note', '')}".rstrip())
    status = subprocess.run(["git", "-C", str(b), "status", "--porcelain", "--", "figures"], capture_output=True,
                            text=True, check=True).stdout
    changed = [line[3:] for line in status.splitlines() if line.strip()]
    problems += [f"committed figure changed by the second build: {f}" for f in changed]
    beyond = [r for r in rows if not r["equal"] and r not in decided]
    print(f"cross-check: {len(decided)} statuses and verdicts compared exactly, {sum(not r['equal'] for r in decided)} differ; "
          f"{len(changed)} figure files changed; {len(beyond)} of {len(rows)} fields beyond their "
          "declared tolerance (listed, not failed):")
    for r in beyond:
        print(f"  {r['file']} {r['channel']} {r['field']}: max rel {r.get('max_rel')} {r.get('note', '')}".rstrip())
    for p in problems:
        print(f"FAILED: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
