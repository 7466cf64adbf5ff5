"""``python -m replicate.robustness shard K_INDEX K_COUNT --out FILE [--into RUN]``: one shard of the
Monte Carlo (the ``robustness_shard`` rule). The merge is ``python -m replicate compute
robustness montecarlo`` with ``$REPLICATE_ROBUSTNESS_SHARDS`` naming the shard files.

Prints the host and the Slurm job id (when run under Slurm) to stderr, i.e. the rule log.
Exit codes: 0 success, 2 bad input (one line on stderr).
"""
from __future__ import annotations

import argparse
import os
import socket
import sys
import time
from pathlib import Path

__all__ = ["main"]


def main(argv=None) -> int:
    from replicate.errors import InputError
    from replicate.project import ROOT, WORKSPACE, run_root
    from replicate.runtime.result import ComputeError
    from replicate.io.provenance import provenance
    from replicate.params import ParameterError
    from replicate.robustness import params
    from replicate.robustness.results import montecarlo

    p = argparse.ArgumentParser(prog="python -m replicate.robustness", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("shard", help="evaluate one shard of the Monte Carlo")
    s.add_argument("index", type=int)
    s.add_argument("count", type=int)
    s.add_argument("--out", required=True)
    s.add_argument("--config", default=str(ROOT / "workflow" / "config.yaml"),
                   help="config file with the options (default workflow/config.yaml)")
    s.add_argument("--options", metavar="JSON", help="robustness/montecarlo's options as a JSON object (what the "
                                                     "DAG passes); overrides --config")
    s.add_argument("--into", metavar="RUN", default=WORKSPACE,
                   help="the run whose results/ the controllers' systems.json are read from: a name under runs/, "
                        f"or {WORKSPACE} (default: the workspace's results/)")
    s.add_argument("--results", help="the results/ tree to read them from instead (overrides --into)")
    args = p.parse_args(argv)
    job = os.environ.get("SLURM_JOB_ID")
    host = socket.gethostname()
    print(f"[robustness/montecarlo] shard {args.index} of {args.count} on {host}"
          + (f" SLURM_JOB_ID={job}" if job else " (not under Slurm)"), file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    try:
        from replicate.runtime.job import result_options

        sweep = params.with_options(params.load(ROOT / "data" / "robustness"),
                                    result_options(Path(args.config), "robustness", "montecarlo", args.options))
        results = Path(args.results) if args.results else run_root(args.into, ROOT) / "results"
        shard = montecarlo.run_shard(sweep, ROOT / "data", args.index, args.count, results)
    except (InputError, ComputeError) as exc:  # ParameterError is an InputError
        print(f"replicate: error: {exc}", file=sys.stderr)
        return 2
    elapsed = time.perf_counter() - t0
    from replicate.runtime.job import modules_loaded

    prov = dict(provenance(str(ROOT)), host=host, slurm_job_id=job, seconds=round(elapsed, 3),
                modules_loaded=modules_loaded(ROOT))
    montecarlo.write_shard(args.out, shard, prov)
    print(f"[robustness/montecarlo] shard {args.index} of {args.count}: {len(shard['samples'])} samples x "
          f"{len(shard['controllers'])} controllers ({elapsed:.2f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
