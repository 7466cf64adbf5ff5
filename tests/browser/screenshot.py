"""Open ``report.html`` in headless Chromium as a reader would: measure it, screenshot it.

Usage::

    bash tests/browser/install-chromium.sh          # Debian's chromium, once
    PYTHONPATH=src .venv/bin/python tests/browser/screenshot.py [results/report.html] [--out PNG]

Without an argument it uses ``results/report.html`` (building it from the current
results when it does not exist). It loads the page offline, with a probe script injected
into a temporary copy, and checks what a reader would notice: every figure decoded and
visible, no horizontal overflow of the page, nothing referencing a file outside the
page, no element id twice, no link to an id that does not exist, each paper's first claim
within :data:`CLAIM_OFFSET` px of its heading, every row folded and an evidence link that
opens its fold and shows its row; then writes a full-page screenshot (default
``results/report-screenshot.png``) to look at. Exit 0 when the checks pass, 1 when one fails, 0 with a ``SKIPPED`` line when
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

__all__ = ["find_chromium", "probe", "screenshot", "check", "main", "CLAIM_OFFSET"]

ROOT = Path(__file__).resolve().parents[2]
CANDIDATES = ("chromium", "chromium-browser", "chromium-headless-shell", "google-chrome")
WIDTH = 1280
#: how far below its paper's heading (px, at WIDTH) a paper's first claim may start: the
#: heading, citation, headline sentence, counts and notes come first (440-560 px in the built
#: report of issue 32, with one or two notes); before issue 32 the findings table sat there
#: too and the first claim started 3700-3900 px down
CLAIM_OFFSET = 1000

PROBE = """
<script>
window.addEventListener('load', function () {
  var de = document.documentElement;
  function top(el) { return el.getBoundingClientRect().top + window.scrollY; }
  // the page as it opens (folds closed): its height, where each paper's first claim starts
  var papers = {};
  Array.prototype.forEach.call(document.querySelectorAll('h2[id], h3[id]'), function (h) {
    var claim = document.querySelector('tr[id^="claim-' + h.id + '-"]');
    if (claim && document.getElementById(h.id + '-claims')) {
      var f = document.getElementById(h.id + '-findings'), r = document.getElementById(h.id + '-results');
      papers[h.id] = {heading: top(h), firstClaim: top(claim), findings: f ? top(f) : null,
                      results: r ? top(r) : null};
    }
  });
  var ids = {}, duplicates = [];
  Array.prototype.forEach.call(document.querySelectorAll('[id]'), function (el) {
    if (ids[el.id]) { duplicates.push(el.id); } ids[el.id] = true;
  });
  var broken = [];
  Array.prototype.forEach.call(document.querySelectorAll('a[href^="#"]'), function (a) {
    var id = decodeURIComponent(a.getAttribute('href').slice(1));
    if (id && !document.getElementById(id)) { broken.push(id); }
  });
  var details = document.querySelectorAll('details');
  var rows = document.querySelectorAll('tr[id^="row-"]');
  var unfolded = Array.prototype.filter.call(rows, function (r) { return !r.closest('details'); });
  var folded = {scrollHeight: de.scrollHeight, papers: papers, duplicateIds: duplicates, brokenLinks: broken,
                details: details.length, detailsOpen: Array.prototype.filter.call(details, function (d) {
                  return d.open; }).length,
                rows: rows.length, rowsUnfolded: unfolded.length,
                charts: document.querySelectorAll('#chart svg').length,
                chartBars: document.querySelectorAll('#chart svg rect title').length};
  // follow the first evidence link into a closed fold, as a reader clicking it
  var link = null, jump = null;
  Array.prototype.some.call(document.querySelectorAll('a.ev[href^="#row-"]'), function (a) {
    var t = document.getElementById(decodeURIComponent(a.getAttribute('href').slice(1)));
    var d = t && t.closest('details');
    if (d && !d.open) { link = a; return true; } return false;
  });
  function finish() {
    // then open every fold: what a reader sees who opens them all
    Array.prototype.forEach.call(document.querySelectorAll('details'), function (d) { d.open = true; });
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
    Array.prototype.forEach.call(document.querySelectorAll('td, th, p, li, figcaption, summary'), function (el) {
      var f = parseFloat(getComputedStyle(el).fontSize); if (f < minFont) { minFont = f; }
    });
    var el = document.body.firstElementChild, first = null;
    if (el) {
      var fr = el.getBoundingClientRect(), cs = getComputedStyle(el);
      first = {tag: el.tagName.toLowerCase(), text: el.textContent, color: cs.color, top: fr.top + window.scrollY,
               height: fr.height, visible: cs.display !== 'none' && cs.visibility !== 'hidden' && fr.height > 0};
    }
    var out = {scrollWidth: de.scrollWidth, clientWidth: de.clientWidth, scrollHeight: folded.scrollHeight,
               openHeight: de.scrollHeight, folded: folded, jump: jump,
               images: imgs, tables: tables, minFontPx: minFont, title: document.title, first: first};
    var pre = document.createElement('pre'); pre.id = '__probe';
    pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
  }
  if (!link) { finish(); return; }
  var href = link.getAttribute('href');
  window.scrollTo(0, 0);
  link.click();
  setTimeout(function () {
    var t = document.getElementById(decodeURIComponent(href.slice(1)));
    var r = t.getBoundingClientRect();
    jump = {href: href, hash: location.hash, found: !!t, opened: !!t.closest('details') && t.closest('details').open,
            top: r.top, height: r.height, viewport: window.innerHeight, scrollY: window.scrollY};
    window.scrollTo(0, 0);
    finish();
  }, 200);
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
    folded = measured.get("folded") or {}
    if folded.get("duplicateIds"):
        problems.append(f"element ids used twice: {folded['duplicateIds'][:3]}")
    if folded.get("brokenLinks"):
        problems.append(f"links to ids that do not exist: {folded['brokenLinks'][:3]}")
    for paper, pos in (folded.get("papers") or {}).items():
        if pos["firstClaim"] - pos["heading"] > CLAIM_OFFSET:
            problems.append(f"{paper}'s first claim starts {pos['firstClaim'] - pos['heading']:.0f} px below its "
                            f"heading (more than {CLAIM_OFFSET} px: something long sits above the claims)")
    if folded.get("rowsUnfolded"):
        problems.append(f"{folded['rowsUnfolded']} of {folded['rows']} rows are not folded in a <details>")
    jump = measured.get("jump")
    # the row's top after the jump, in px of the viewport: Chromium scrolls by whole pixels and lays
    # out in fractions of one, so a row scrolled to the top can sit up to 1 px above it (-0.27 px
    # measured on the report of c3c0852): within that pixel the row is shown
    if jump and not (jump["found"] and jump["opened"] and -1 < jump["top"] < jump["viewport"]):
        problems.append(f"the evidence link {jump['href']} does not open and show its row ({jump})")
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
          f"{measured['scrollWidth']}x{measured['scrollHeight']} px ({measured['openHeight']} px with every fold "
          f"open), smallest text {measured['minFontPx']} px")
    for paper, pos in measured["folded"]["papers"].items():
        print(f"  {paper}: heading at {pos['heading']:.0f} px, first claim at {pos['firstClaim']:.0f} px")
    print(f"screenshot: {out}")
    for p in problems:
        print(f"PROBLEM: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    os.environ.setdefault("PYTHONPATH", str(ROOT / "src"))
    sys.exit(main())
