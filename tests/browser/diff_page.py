"""The diff page (``replicate diff A B --html``) as a reader sees it, in headless Chromium.

Usage::

    bash tests/browser/install-chromium.sh          # Debian's chromium, once
    PYTHONPATH=src .venv/bin/python tests/browser/diff_page.py [A B] [--out PNG]

Without A and B it builds two small runs in a temporary directory (:func:`make_pair`):
Damaren's ``model`` result as published and with J3 changed in a copy of the data (claims
change verdict, rows change status, summary values and a log move), plus a log pair of
different lengths and a log on one side only. It writes the page of ``diff A B --html``,
loads it offline with the probe of ``screenshot.py`` and checks what a reader would notice
(every figure decoded and visible, no horizontal overflow, text at least 11 px, nothing
referencing a file outside the page), then writes a full-page screenshot (default
``results/diff-screenshot.png``). Exit 0 when the checks pass, 1 when one fails, 0 with a
``SKIPPED`` line when Chromium is absent (CI installs it first).
"""
from __future__ import annotations

import argparse
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

__all__ = ["J3_PUBLISHED", "J3_CHANGED", "make_pair", "write_page", "main"]

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
#: the parameter line edited in the copy of data/damaren2000/parameters.yaml (J3 [kg m^2]): the
#: value and its printed digits together (validate checks that printed: gives the value)
J3_PUBLISHED = 'J3: {value: 18.725e-3, unit: kg m^2, printed: "18.725",'
J3_CHANGED = 'J3: {value: 19.5e-3, unit: kg m^2, printed: "19.5",'


def _shot():
    spec = importlib.util.spec_from_file_location("report_screenshot", HERE / "screenshot.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _env(root: Path | None = None) -> dict:
    e = {k: v for k, v in os.environ.items() if k not in ("REPLICATE_ROOT", "PYTHONPATH")}
    e["PYTHONPATH"] = str(ROOT / "src")
    if root is not None:
        e["REPLICATE_ROOT"] = str(root)
    return e


def _compute(out: Path, root: Path | None = None) -> None:
    cmd = [sys.executable, "-m", "replicate", "compute", "damaren2000", "model", "--out", str(out),
           "--config", str(ROOT / "workflow" / "config.yaml")]
    subprocess.run(cmd, check=True, capture_output=True, env=_env(root), timeout=300)


def _series(n: int, scale: float):
    import numpy as np

    from replicate.runtime.result import Series

    t = np.linspace(0.0, 2.0, n)
    return Series("lengths", t, {"/state": {"x": scale * np.sin(3 * t), "q": np.column_stack([t, scale * t ** 2])}},
                  units={"x": "rad", "q": "rad"}, solver={"method": "exact"})


def make_pair(dst) -> tuple[Path, Path]:
    """Two results trees under ``dst``: ``A`` (Damaren's model as published) and ``B`` (J3
    changed in a copy of the data, :data:`J3_CHANGED`), each with ``extra/lengths.mcap`` (200
    samples in A, 180 in B) and B with ``extra/only_b.mcap``."""
    from replicate.io.mcaplog import write_series

    dst = Path(dst)
    alt = dst / "root"
    shutil.copytree(ROOT / "data" / "damaren2000", alt / "data" / "damaren2000")
    params = alt / "data" / "damaren2000" / "parameters.yaml"
    text = params.read_text()
    if J3_PUBLISHED not in text:
        raise RuntimeError(f"{params}: '{J3_PUBLISHED}' not found (parameters.yaml changed?)")
    params.write_text(text.replace(J3_PUBLISHED, J3_CHANGED, 1))
    a, b = dst / "A", dst / "B"
    _compute(a / "damaren2000" / "model")
    _compute(b / "damaren2000" / "model", alt)
    meta = {"provenance": {"git_commit": "fixture"}}
    write_series(a / "extra" / "lengths.mcap", _series(200, 1.0), meta)
    write_series(b / "extra" / "lengths.mcap", _series(180, 1.1), meta)
    write_series(b / "extra" / "only_b.mcap", _series(50, 1.0), meta)
    return a, b


def write_page(a, b, out, *extra: str) -> subprocess.CompletedProcess:
    """``python -m replicate diff A B --html OUT [extra]`` in a fresh process."""
    return subprocess.run([sys.executable, "-m", "replicate", "diff", str(a), str(b), "--html", str(out), *extra],
                          capture_output=True, text=True, env=_env(), timeout=600)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("a", nargs="?", help="first results tree (default: the built fixture pair)")
    ap.add_argument("b", nargs="?", help="second results tree")
    ap.add_argument("--out", default=str(ROOT / "results" / "diff-screenshot.png"), help="screenshot PNG")
    args = ap.parse_args(argv)
    shot = _shot()
    if shot.find_chromium() is None:
        print("SKIPPED: Chromium is not installed (run: bash tests/browser/install-chromium.sh)")
        return 0
    with tempfile.TemporaryDirectory(prefix="replicate-diff-page-") as tmp:
        a, b = (Path(args.a), Path(args.b)) if args.a and args.b else make_pair(tmp)
        html = Path(tmp) / "diff.html"
        r = write_page(a, b, html)
        if r.returncode not in (0, 1) or not html.is_file():
            print(f"PROBLEM: diff --html exited {r.returncode}: {r.stderr.strip()[-500:]}")
            return 1
        print(f"diff --html: {html.stat().st_size // 1024} KB")
        return shot.main([str(html), "--out", args.out])  # the report's probe, checks and screenshot


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "src"))
    sys.exit(main())
