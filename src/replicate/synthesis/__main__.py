"""``python -m replicate.synthesis [--out DIR] [--solver S] [--twolink]``: compute
``forbes2011_spr_h2`` outside the DAG (e.g. with the two-link case or another solver) and
write its summary and systems; the DAG runs it as ``python -m replicate compute synthesis
forbes2011_spr_h2``."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def main(argv=None) -> int:
    from replicate.runtime.result import ComputeError
    from replicate.io.tables import write_json

    ap = argparse.ArgumentParser(prog="python -m replicate.synthesis")
    ap.add_argument("--out", default=str(ROOT / "results" / "synthesis" / "forbes2011_spr_h2"))
    ap.add_argument("--solver", default="CLARABEL")
    ap.add_argument("--twolink", action="store_true", help="add the two-link MIMO case (about a minute)")
    args = ap.parse_args(argv)
    from replicate.synthesis.results import forbes2011_spr_h2 as mod

    t0 = time.perf_counter()
    try:
        res = mod.compute({"solver": args.solver, "twolink": args.twolink}, ROOT / "data" / "synthesis")
        summary = {"paper": "synthesis", "result": "forbes2011_spr_h2", "status": res.status, "message": res.message,
                   "values": dict(res.values), "units": dict(res.units), "provenance": dict(res.provenance)}
    except ComputeError as exc:
        res = None
        summary = {"paper": "synthesis", "result": "forbes2011_spr_h2", "status": "failed", "message": str(exc),
                   "values": {}, "units": {}, "provenance": {}}
    summary["provenance"]["compute_seconds"] = round(time.perf_counter() - t0, 3)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "summary.json", summary)
    if res is not None and res.systems:
        write_json(out / "systems.json", res.systems)
    print(f"[synthesis/forbes2011_spr_h2] {summary['status']} {summary['message']} "
          f"({summary['provenance']['compute_seconds']} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
