"""Open ``report.html`` in headless Chromium as a reader would: measure it, screenshot it.

Usage::

    bash tests/browser/install-chromium.sh          # Debian's chromium, once
    PYTHONPATH=src .venv/bin/python tests/browser/screenshot.py [results/report.html] [--out PNG]

Without an argument it uses ``results/report.html`` (building it from the current
results when it does not exist). It loads the page offline, with a probe script injected
into a temporary copy, and checks what a reader would notice: every figure decoded and
visible, no horizontal overflow of the page, nothing referencing a file outside the
page; then writes a full-page screenshot (default ``results/report-screenshot.png``) to
look at. Exit 0 when the checks pass, 1 when one fails, 0 with a ``SKIPPED`` line when
Chromium is absent (CI installs it first).
"""
from __future__ import annotations

import argparse
import html as _html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

__all__ = ["find_chromium", "probe", "screenshot", "check", "main"]

ROOT = Path(__file__).resolve().parents[2]
CANDIDATES = ("chromium", "chromium-browser", "chromium-headless-shell", "google-chrome")
WIDTH = 1280

PROBE = """
<script>
window.addEventListener('load', function () {
  var de = document.documentElement;
  var imgs = Array.prototype.map.call(document.images, function (im) {
    var r = im.getBoundingClientRect();
    return {alt: im.alt, complete: im.complete, naturalWidth: im.naturalWidth, naturalHeight: im.naturalHeight,
            width: r.width, height: r.height, right: r.right};
  });
  var tables = Array.prototype.map.call(document.querySelectorAll('table'), function (t) {
    var r = t.getBoundingClientRect(), box = t.parentElement.getBoundingClientRect();
    return {width: r.width, boxRight: box.right, scrolls: t.parentElement.scrollWidth > t.parentElement.clientWidth};
  });
  var minFont = 100;
  Array.prototype.forEach.call(document.querySelectorAll('td, th, p, li, figcaption'), function (el) {
    var f = parseFloat(getComputedStyle(el).fontSize); if (f < minFont) { minFont = f; }
  });
  var el = document.body.firstElementChild, first = null;
  if (el) {
    var fr = el.getBoundingClientRect(), cs = getComputedStyle(el);
    first = {tag: el.tagName.toLowerCase(), text: el.textContent, color: cs.color, top: fr.top, height: fr.height,
             visible: cs.display !== 'none' && cs.visibility !== 'hidden' && fr.height > 0};
  }
  var out = {scrollWidth: de.scrollWidth, clientWidth: de.clientWidth, scrollHeight: de.scrollHeight,
             images: imgs, tables: tables, minFontPx: minFont, title: document.title, first: first};
  var pre = document.createElement('pre'); pre.id = '__probe';
  pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
});
</script>
"""


def find_chromium() -> str | None:
    """Path of a Chromium binary, or None."""
    for name in CANDIDATES:
        path = shutil.which(name)
        if path:
            return path
    return None


def _run(chromium: str, args: list[str], timeout: float = 120) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory(prefix="replicate-chromium-") as profile:
        cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
               "--no-first-run", "--hide-scrollbars", "--force-device-scale-factor=1",
               f"--user-data-dir={profile}", *args]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def probe(html_path, chromium: str | None = None, width: int = WIDTH) -> dict:
    """Load a copy of the page with a probe script; returns what it measured."""
    chromium = chromium or find_chromium()
    text = Path(html_path).read_text()
    text = text.replace("</body>", PROBE + "</body>") if "</body>" in text else text + PROBE
    with tempfile.TemporaryDirectory(prefix="replicate-probe-") as tmp:
        page = Path(tmp) / "page.html"
        page.write_text(text)
        p = _run(chromium, [f"--window-size={width},900", "--virtual-time-budget=1500", "--dump-dom",
                            page.as_uri()])
    m = re.search(r'<pre id="__probe">(.*?)</pre>', p.stdout, re.S)
    if not m:
        raise RuntimeError(f"chromium produced no probe output (exit {p.returncode}): {p.stderr[-500:]}")
    return json.loads(_html.unescape(m.group(1)))


def screenshot(html_path, png, chromium: str | None = None, width: int = WIDTH, height: int = 2000) -> Path:
    """Write a ``width`` x ``height`` screenshot of the page to ``png``."""
    chromium = chromium or find_chromium()
    png = Path(png).resolve()
    png.parent.mkdir(parents=True, exist_ok=True)
    if png.exists():
        png.unlink()
    p = _run(chromium, [f"--window-size={width},{height}", "--virtual-time-budget=1500", f"--screenshot={png}",
                        Path(html_path).resolve().as_uri()])
    if not png.is_file():
        raise RuntimeError(f"chromium wrote no screenshot (exit {p.returncode}): {p.stderr[-500:]}")
    return png


def check(measured: dict, html_text: str) -> list[str]:
    """What a reader would notice: problems as sentences (empty when the page is fine)."""
    problems = []
    if measured["scrollWidth"] > measured["clientWidth"] + 1:
        problems.append(f"page overflows horizontally ({measured['scrollWidth']} px > {measured['clientWidth']} px)")
    for im in measured["images"]:
        if not im["complete"] or im["naturalWidth"] == 0:
            problems.append(f"figure '{im['alt']}' did not decode")
        elif im["width"] < 200 or im["height"] < 100:
            problems.append(f"figure '{im['alt']}' is too small to read ({im['width']:.0f}x{im['height']:.0f} px)")
        elif im["right"] > measured["clientWidth"] + 1:
            problems.append(f"figure '{im['alt']}' sticks out of the page")
    for i, t in enumerate(measured["tables"]):
        if t["boxRight"] > measured["clientWidth"] + 1:
            problems.append(f"table {i} sticks out of the page")
    if measured["minFontPx"] < 11:
        problems.append(f"text as small as {measured['minFontPx']} px")
    external = re.findall(r'(?:src|href)="(?!data:|#)([^"]+)"', html_text)
    if external:
        problems.append(f"page references external files: {external[:3]}")
    return problems


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("html", nargs="?", default=str(ROOT / "results" / "report.html"))
    ap.add_argument("--out", default=None, help="screenshot PNG (default results/report-screenshot.png)")
    ap.add_argument("--width", type=int, default=WIDTH)
    args = ap.parse_args(argv)
    chromium = find_chromium()
    if chromium is None:
        print("SKIPPED: Chromium is not installed (run: bash tests/browser/install-chromium.sh)")
        return 0
    html_path = Path(args.html)
    if not html_path.is_file():
        sys.path.insert(0, str(ROOT / "src"))
        from replicate import report

        report.build(ROOT, html_path.parent)
    measured = probe(html_path, chromium, args.width)
    out = Path(args.out) if args.out else ROOT / "results" / "report-screenshot.png"
    height = max(900, min(int(measured["scrollHeight"]), 16000))
    screenshot(html_path, out, chromium, args.width, height)
    problems = check(measured, html_path.read_text())
    print(f"{html_path}: {len(measured['images'])} figures, {len(measured['tables'])} tables, page "
          f"{measured['scrollWidth']}x{measured['scrollHeight']} px, smallest text {measured['minFontPx']} px")
    print(f"screenshot: {out}")
    for p in problems:
        print(f"PROBLEM: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    os.environ.setdefault("PYTHONPATH", str(ROOT / "src"))
    sys.exit(main())
