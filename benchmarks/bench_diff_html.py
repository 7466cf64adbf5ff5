"""Benchmark of ``replicate diff A B --html`` (issue 17, item 3; a script, not a test).

Prints, measured side by side in one run, the best of ``--repeat`` runs:
  - for a pair of 1000-message, 10-field MCAP logs (one channel; B differs in every field):
    the rendering of the page without its figure (reading both logs once, comparing them,
    writing the HTML) against the drawing of its figure (the channel's overlay and
    difference panels as the page draws them: the :data:`replicate.diff_html.MAX_FIELDS`
    most-changed fields), and their ratio: rendering must not take longer than drawing;
  - for reference, the decode of the two logs alone and the terminal diff (``diff_paths``),
    and a figure of all ten fields;
  - with ``--trees A B``: the time to write the page for two results trees (e.g. a baseline
    and a copy with the Monte Carlo seed changed), its figures' share and the page size.

Usage: python benchmarks/bench_diff_html.py [--repeat 3] [--trees A B]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

N_MESSAGES, N_FIELDS = 1000, 10


def write_pair(dst: Path) -> tuple[Path, Path]:
    """A and B: one channel of :data:`N_FIELDS` scalar fields, :data:`N_MESSAGES` messages;
    B's fields are A's scaled by 1 + 1e-3 k (field k) and shifted after the 500th sample."""
    import numpy as np

    from replicate.runtime.result import Series
    from replicate.io.mcaplog import write_series

    t = np.arange(N_MESSAGES) * 1e-3
    paths = []
    for side in ("A", "B"):
        fields = {}
        for k in range(N_FIELDS):
            y = np.sin((k + 1) * 2 * np.pi * t) + 0.1 * k
            if side == "B":
                y = y * (1 + 1e-3 * (k + 1)) + np.where(t > 0.5, 1e-2, 0.0)
            fields[f"f{k}"] = y
        s = Series("bench", t, {"state": fields}, units={f"f{k}": "rad" for k in range(N_FIELDS)},
                   solver={"method": "synthetic"})
        path = dst / f"{side}.mcap"
        write_series(path, s, {"provenance": {"git_commit": "bench"}})
        paths.append(path)
    return paths[0], paths[1]


def bench_pair(repeat: int) -> dict:
    from replicate import diff, diff_html
    from replicate.io.mcaplog import read_log

    best: dict[str, float] = {}

    def keep(name, dt):
        best[name] = min(best.get(name, float("inf")), dt)

    with tempfile.TemporaryDirectory(prefix="bench-diff-html-") as tmp:
        a, b = write_pair(Path(tmp))
        out = Path(tmp) / "diff.html"
        diff_html.draw_channel("warm-up", None, None, [])  # matplotlib's import and font cache, once
        for _ in range(repeat):
            t0 = time.perf_counter()
            la, lb = read_log(a, metadata=False), read_log(b, metadata=False)
            keep("decode both logs", time.perf_counter() - t0)
            t0 = time.perf_counter()
            diff.diff_paths(a, b)
            keep("terminal diff (diff_paths)", time.perf_counter() - t0)
            t0 = time.perf_counter()
            page = diff_html.collect(a, b, max_channels=1)
            html = diff_html.render(page)
            diff_html.write(out, html)
            total = time.perf_counter() - t0
            keep("page: rendering without the figure", total - page["seconds"]["draw"])
            keep("page: drawing its figure", page["seconds"]["draw"])
            keep("page: total", total)
            fields = [f"f{k}" for k in range(N_FIELDS)]
            t0 = time.perf_counter()
            diff_html.draw_channel("state", la.channels["state"], lb.channels["state"], fields, max_fields=N_FIELDS)
            keep(f"figure of all {N_FIELDS} fields (reference)", time.perf_counter() - t0)
        best["page size [KB]"] = out.stat().st_size / 1024
    return best


def bench_trees(a: str, b: str) -> dict:
    from replicate import diff_html

    with tempfile.TemporaryDirectory(prefix="bench-diff-html-") as tmp:
        out = Path(tmp) / "diff.html"
        t0 = time.perf_counter()
        page = diff_html.collect(a, b, root=ROOT)
        diff_html.write(out, diff_html.render(page))
        total = time.perf_counter() - t0
        n_fig = sum(len(s["figures"]) for s in page["series"])
        return {"write the page [s]": total, f"of which drawing {n_fig} figures [s]": page["seconds"]["draw"],
                "page size [KB]": out.stat().st_size / 1024, "fields compared": page["doc"]["n_compared"],
                "fields differing": page["doc"]["n_different"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--trees", nargs=2, metavar=("A", "B"), help="also time the page for two results trees")
    args = ap.parse_args(argv)
    best = bench_pair(args.repeat)
    print(f"{N_MESSAGES}-message, {N_FIELDS}-field log pair (best of {args.repeat}):")
    for k, v in best.items():
        print(f"  {k:<42} {v:9.3f}" + ("" if "KB" in k else " s"))
    render, draw = best["page: rendering without the figure"], best["page: drawing its figure"]
    print(f"  rendering / drawing = {render / draw:.2f} ({'ok' if render <= draw else 'SLOWER THAN THE FIGURE'}: "
          "rendering must not take longer than drawing its figure)")
    if args.trees:
        print(f"two results trees {args.trees[0]} vs {args.trees[1]}:")
        for k, v in bench_trees(*args.trees).items():
            print(f"  {k:<42} {v:9.3f}" if isinstance(v, float) else f"  {k:<42} {v:9d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
