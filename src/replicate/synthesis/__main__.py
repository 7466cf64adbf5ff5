"""``python -m replicate.synthesis [--out DIR]``: compute ``forbes2011_spr_h2`` by hand
(the result is not in the registry yet) and write its summary and systems."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def main(argv=None) -> int:
    from replicate.core.result import ComputeError
    from replicate.io.tables import jsonable

    ap = argparse.ArgumentParser(prog="python -m replicate.synthesis")
    ap.add_argument("--out", default=str(ROOT / "results" / "synthesis" / "forbes2011_spr_h2"))
    ap.add_argument("--solver", default="CLARABEL")
    ap.add_argument("--twolink", action="store_true", help="add the two-link MIMO case (about a minute)")
    args = ap.parse_args(argv)
    from replicate.synthesis import forbes2011_spr_h2 as mod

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
    (out / "summary.json").write_text(json.dumps(jsonable(summary), indent=1, sort_keys=True) + "\n")
    if res is not None and res.systems:
        (out / "systems.json").write_text(json.dumps(jsonable(res.systems), indent=1, sort_keys=True) + "\n")
    print(f"[synthesis/forbes2011_spr_h2] {summary['status']} {summary['message']} "
          f"({summary['provenance']['compute_seconds']} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
