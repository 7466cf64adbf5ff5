"""The formatting kit every view of the project shares: numbers and tolerances as text,
terminal columns, Markdown escaping and tables, and the HTML pieces (escaping, tables, status
and verdict badges, the stylesheet). The report's views (:mod:`.terminal`, :mod:`.markdown`,
:mod:`.html`) and the diff page (:mod:`replicate.diff_html`) use it, so they look alike."""
from __future__ import annotations

import html as _html
import re
import textwrap
from typing import Any

__all__ = ["fmt_num", "fmt_value", "fmt_diff", "fmt_tol", "cmp_word", "cut", "columns", "Raw", "md_escape",
           "md_line", "md_table", "VERDICT_MD", "BADGE_MD", "escape", "html_table", "badge", "verdict_badge",
           "VERDICT_CLASS", "CSS", "ranges", "fit_columns", "wrap_line", "output_width", "svg_bars"]


# --------------------------------------------------------------------------- numbers
def fmt_num(x: float, digits: int = 6) -> str:
    return f"{x:.{digits}g}"


def fmt_value(x: Any, *, published: bool = False, missing: bool = False, digits: int = 6) -> str:
    """Compact text for a published or reproduced value (null is infinite when printed)."""
    if missing:
        return "—"
    if x is None:
        return "∞ (null)" if published else "null"
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, (int, float)):
        return fmt_num(x, digits)
    if isinstance(x, list):
        parts = [fmt_value(v, published=published, digits=min(digits, 4)) for v in x[:8]]
        return "[" + ", ".join(parts) + (", …" if len(x) > 8 else "") + "]"
    return str(x)


def fmt_diff(x) -> str:
    return "—" if x is None else f"{x:.2g}"


def fmt_tol(t: dict) -> str:
    """``{abs, rel}`` -> "±0.001 + 2 %" ("exact" when both are zero)."""
    parts = []
    if t.get("abs"):
        parts.append(f"±{fmt_num(t['abs'], 3)}")
    if t.get("rel"):
        parts.append(f"{fmt_num(100 * t['rel'], 3)} %")
    return " + ".join(parts) or "exact"


def cmp_word(row: dict) -> str:
    """"≤ " / "≥ " for a one-sided published row, "" otherwise."""
    return {"le": "≤ ", "ge": "≥ "}.get(row.get("compare", "value"), "")


def ranges(nums: list[int]) -> str:
    """[1, 2, 3, 5] -> '#1-3, #5'."""
    out, start, prev = [], None, None
    for n in nums + [None]:
        if start is not None and (n is None or n != prev + 1):
            out.append(f"#{start}" if start == prev else f"#{start}–{prev}")
            start = None
        if n is not None and start is None:
            start = n
        prev = n
    return ", ".join(out)


# --------------------------------------------------------------------------- terminal
def cut(s: str, width: int) -> str:
    return s if len(s) <= width else s[:width - 1] + "…"


def columns(header, body) -> list[str]:
    """A plain-text table: the header, a rule, the rows, each column as wide as its widest cell."""
    widths = [max([len(h)] + [len(b[i]) for b in body]) for i, h in enumerate(header)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip(), "  ".join("-" * w for w in widths)]
    return lines + ["  ".join(c.ljust(w) for c, w in zip(b, widths)).rstrip() for b in body]


def output_width(stream=None) -> int | None:
    """The width to fit terminal output to: the terminal's columns (``COLUMNS`` when set, as
    :func:`shutil.get_terminal_size` reads it) when ``stream`` (default stdout) is a terminal,
    ``None`` when it is not (a pipe or a file: nothing is cut, wrapped or left out)."""
    import shutil
    import sys

    stream = sys.stdout if stream is None else stream
    try:
        tty = stream.isatty()
    except (AttributeError, ValueError):
        tty = False
    return shutil.get_terminal_size().columns if tty else None


def wrap_line(line: str, width: int | None, indent: int = 2) -> list[str]:
    """One line of text as lines of at most ``width`` characters, continuations indented by
    ``indent`` (``[line]`` when ``width`` is ``None``: not a terminal)."""
    if width is None or len(line) <= width:
        return [line]
    return textwrap.wrap(line, width, subsequent_indent=" " * indent, break_long_words=True,
                         break_on_hyphens=False) or [""]


def _shrink(w: dict, avail: int, lower) -> bool:
    """Narrow the widest columns of ``w`` (``{index: width}``) first, none below ``lower(i)``,
    until they sum to ``avail``; True when they fit."""
    while sum(w.values()) > avail:
        room = [i for i in w if w[i] > lower(i)]
        if not room:
            return False
        widest = max(room, key=lambda i: (w[i], -i))
        w[widest] -= 1
    return True


def fit_columns(header, body, width: int | None = None, *, keep=(), firm=(), drop=(), cap=None,
                floor=None) -> tuple[list[str], list[str]]:
    """A plain-text table that fits ``width`` columns; returns ``(lines, dropped)``.

    ``width`` ``None`` (not a terminal): :func:`columns`, every column in full, nothing cut.
    Otherwise each column is at most ``cap[name]`` wide (its widest cell when not capped) and a
    cell longer than its column wraps onto more lines (nothing is cut). When the columns do not
    fit they narrow, the widest first, down to ``floor[name]`` (default 12 for a text column,
    8 for one named in ``keep``: statuses, numbers), all but those named in ``firm`` (ids,
    statuses: they narrow last). When they still do not fit, the text columns are left out in
    the order of ``drop`` (then from the right), their names returned in ``dropped`` in that
    order; once only ``keep`` columns are left, they narrow down to their headers' width
    (``firm`` ones last). A ``keep`` column is never left out.
    """
    header = list(header)
    if width is None:
        return columns(header, body), []
    cap, floor = dict(cap or {}), dict(floor or {})
    n = len(header)
    natural = [max([len(header[i])] + [len(b[i]) for b in body]) for i in range(n)]
    text = [i for i in range(n) if header[i] not in keep]
    queue = [header.index(x) for x in drop if x in header and header.index(x) in text]
    queue += [i for i in reversed(text) if i not in queue]
    groups = [set(range(n)) - {i for i in range(n) if header[i] in firm},
              {i for i in range(n) if header[i] in firm}]

    def soft(i):
        default = 8 if header[i] in keep else 12
        return min(natural[i], max(len(header[i]), floor.get(header[i], default)))

    def narrow(w, avail, lower, upto=2) -> bool:  # one group after the other, each down to its lower bound
        shrinkable: set = set()
        for g in groups[:upto]:
            shrinkable |= g
            if _shrink(w, avail, lambda i: lower(i) if i in shrinkable else w[i]):
                return True
        return False

    active, dropped = list(range(n)), []
    while True:
        w = {i: min(natural[i], max(len(header[i]), cap.get(header[i], natural[i]))) for i in active}
        avail = width - 2 * (len(active) - 1)
        if narrow(w, avail, soft, upto=1):  # an id narrows only once no text column is left
            break
        if queue:
            dropped.append(header[queue[0]])
            active.remove(queue.pop(0))
            continue
        narrow(w, avail, lambda i: len(header[i]))  # only ids, statuses and numbers left
        break

    def cell_lines(s, i):
        return (textwrap.wrap(s, w[i], break_long_words=True, break_on_hyphens=False) or [""]) if len(s) > w[i] \
            else [s]

    def render(cells):
        parts = [cell_lines(c, i) for c, i in zip(cells, active)]
        height = max(len(p) for p in parts)
        return ["  ".join((p[k] if k < len(p) else "").ljust(w[i]) for p, i in zip(parts, active)).rstrip()
                for k in range(height)]

    lines = render([header[i] for i in active]) + ["  ".join("-" * w[i] for i in active)]
    for b in body:
        lines += render([b[i] for i in active])
    return lines, dropped


# --------------------------------------------------------------------------- Markdown
class Raw(str):
    """Pre-rendered text: a ``<td>...</td>`` cell in HTML, Markdown that is not escaped."""


_MD_SPECIAL = re.compile(r"([\\`*_\[\]<>|])")


def md_escape(s: Any) -> str:
    """Plain text for a Markdown table cell or paragraph (emphasis and pipes escaped)."""
    if isinstance(s, Raw):
        return str(s)
    return _MD_SPECIAL.sub(r"\\\1", " ".join(str(s).split()))


def md_line(s: str) -> str:
    """A paragraph of plain text that reads as itself in the raw file too: escaped like
    :func:`md_escape`, but an underscore inside a word (``table4_nonincreasing``) is left
    as it is (CommonMark never reads it as emphasis)."""
    return re.sub(r"(?<=[A-Za-z0-9])\\_(?=[A-Za-z0-9])", "_", md_escape(s))


def md_table(header, body) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(md_escape(c) for c in row) + " |" for row in body]
    return out


VERDICT_MD = {k: Raw(v) for k, v in {"reproduced": "✅ reproduced", "not reproduced": "❌ **not reproduced**",
                                      "depends": "⚠️ depends", "untestable": "⬜ untestable"}.items()}
BADGE_MD = {k: Raw(v) for k, v in {"reproduced": "✅ reproduced", "deviation": "⚠️ deviation",
                                    "failed": "❌ **failed**", "missing": "⬜ **missing**",
                                    "unresolved": "❔ unresolved"}.items()}


# --------------------------------------------------------------------------- HTML
CSS = """
:root{--ok:#1a7f37;--dev:#9a6700;--bad:#cf222e;--miss:#57606a;--unres:#6639ba;--line:#d0d7de;--bg:#f6f8fa}
*{box-sizing:border-box}
body{font:15px/1.5 -apple-system,"Segoe UI",Helvetica,Arial,"DejaVu Sans",sans-serif;color:#1f2328;
max-width:1200px;margin:0 auto;padding:24px 28px 64px;background:#fff}
h1{font-size:28px;margin:0 0 8px}h2{font-size:22px;border-bottom:1px solid var(--line);padding-bottom:4px;margin-top:40px}
h3{font-size:17px;margin-top:28px}h4{font-size:15px;margin:24px 0 8px}
.cite{font-style:italic;color:#444}
.scroll{overflow-x:auto;margin:8px 0 12px}
table{border-collapse:collapse;font-size:13.5px;width:100%}
th,td{border:1px solid var(--line);padding:4px 8px;text-align:left;vertical-align:top}
th{background:var(--bg);font-weight:600;white-space:nowrap}
td.num{font-family:"DejaVu Sans Mono",Menlo,Consolas,monospace;font-size:12.5px;white-space:nowrap}
td.num.wrap{white-space:normal;min-width:9em}
tr.failed td{background:#ffebe9}tr.missing td{background:#f6f8fa}tr.deviation td{background:#fff8c5}
tr.unresolved td{background:#fbefff}
.st{display:inline-block;padding:1px 8px;border-radius:10px;font-size:12px;font-weight:600;color:#fff;white-space:nowrap}
.st.reproduced{background:var(--ok)}.st.deviation{background:var(--dev)}.st.failed{background:var(--bad)}
.st.missing{background:var(--miss)}.st.unresolved{background:var(--unres)}
.counts{display:flex;gap:10px;flex-wrap:wrap;margin:10px 0}
.counts span{padding:4px 12px;border-radius:6px;background:var(--bg);border:1px solid var(--line)}
.note{border-left:4px solid var(--dev);background:#fff8c5;padding:6px 10px;margin:6px 0;font-size:14px}
ul.expl{font-size:13.5px;margin:4px 0 12px;padding-left:20px}
figure{margin:16px 0;padding:10px;border:1px solid var(--line);border-radius:6px;background:#fff}
figure img{max-width:min(100%,900px);height:auto;display:block;margin:0 auto}
figcaption{font-size:13.5px;color:#444;margin-top:6px}
.prov td:first-child{white-space:nowrap;font-weight:600}
nav a{margin-right:14px}
ul.headline{font-size:16px;margin:12px 0;padding-left:22px}ul.headline li{margin:3px 0}
p.headline{font-size:15.5px;font-weight:600;margin:6px 0}
p.failure{color:var(--bad);font-size:16px;font-weight:700;margin:0 0 12px;overflow-wrap:anywhere}
tr.v-not-reproduced td{background:#ffebe9}tr.v-depends td{background:#fff8c5}
tr:target td{background:#ddf4ff;box-shadow:inset 0 2px 0 #0969da,inset 0 -2px 0 #0969da}
td.ids{overflow-wrap:anywhere}
details.fold{margin:8px 0;border:1px solid var(--line);border-radius:6px;background:#fff}
details.fold>summary{cursor:pointer;padding:6px 10px;background:var(--bg);border-radius:6px;font-size:14.5px}
details.fold[open]>summary{border-bottom:1px solid var(--line);border-radius:6px 6px 0 0}
details.fold>:not(summary){margin-left:10px;margin-right:10px}
details.fold>summary .sum{color:#57606a}
.charts{display:flex;flex-wrap:wrap;gap:12px 28px;margin:14px 0}
.charts figure{margin:0;padding:8px 10px;flex:1 1 520px;max-width:580px}
.charts svg{display:block;width:100%;height:auto;font-family:inherit}
h5{font-size:14.5px;margin:20px 0 6px}
table.claims td:nth-child(2){width:32%}table.claims td:nth-child(3){width:8em}
table.findings td:first-child{width:58%}table.headline td:last-child{min-width:15em}
"""


def escape(s: Any) -> str:
    """HTML text of ``s`` (quotes escaped too)."""
    return _html.escape(str(s), quote=True)


def html_table(header, body, classes=None, num_cols=(), ids=None, table_class: str = "") -> str:
    """A scrollable table; a :class:`Raw` cell is put in as it is, ``num_cols`` are monospaced,
    ``ids`` (one per row, or ``None``) are the rows' element ids (link targets), ``table_class``
    the table's class (its column widths in :data:`CSS`)."""
    h = "".join(f"<th>{escape(x)}</th>" for x in header)
    head = f"<thead><tr>{h}</tr></thead>" if any(header) else ""
    rows = []
    for i, row in enumerate(body):
        cls = (f' class="{classes[i]}"' if classes else "") + (f' id="{escape(ids[i])}"' if ids and ids[i] else "")
        cells = "".join(c if isinstance(c, Raw) else
                        (f'<td class="num{" wrap" if len(c) > 18 else ""}">{escape(c)}</td>' if j in num_cols
                         else f"<td>{escape(c)}</td>")
                        for j, c in enumerate(row))
        rows.append(f"<tr{cls}>{cells}</tr>")
    tcls = f' class="{table_class}"' if table_class else ""
    return f'<div class="scroll"><table{tcls}>{head}<tbody>{"".join(rows)}</tbody></table></div>'


#: the badge colour class of each claim verdict
VERDICT_CLASS = {"reproduced": "reproduced", "not reproduced": "failed", "depends": "deviation",
                 "untestable": "missing"}


def badge(status: str) -> Raw:
    """A row status as a coloured badge cell."""
    return Raw(f'<td><span class="st {status}">{status}</span></td>')


def verdict_badge(v: str) -> Raw:
    """A claim verdict as a coloured badge cell."""
    return Raw(f'<td><span class="st {VERDICT_CLASS[v]}">{escape(v)}</span></td>')


def svg_bars(title: str, rows, series, *, gap_before=None, empty: str = "none") -> str:
    """A horizontal stacked bar chart as inline SVG (the page stays self-contained).

    ``rows``: ``[(label, href or None, {series name: count})]``, one bar each, drawn to one
    scale (the longest bar fills the plot); ``series``: ``[(name, colour)]``, stacked in that
    order and named in the legend with their totals; ``gap_before``: the index of a row that
    starts a second group (drawn apart, its labels in italics); ``empty``: what a bar of
    nothing says. Each segment shows its count when it is wide enough, and every segment
    has a tooltip (``<title>``)."""
    label_w, plot_w, bar_h, pitch, pad = 120, 400, 18, 26, 8
    gap = 14 if gap_before is not None and 0 < gap_before < len(rows) else 0
    width = label_w + plot_w + 50
    legend, x, ly = [], 0, 24
    for name, colour in series:  # the legend, with totals, wrapped to the width
        text = f"{name} {sum(v.get(name, 0) for _, _, v in rows)}"
        w = 16 + 7 * len(text)  # about 7 px a character at 12.5 px
        if x and x + w > width:
            x, ly = 0, ly + 18
        legend.append(f'<rect x="{x}" y="{ly}" width="12" height="12" rx="2" fill="{colour}"/>'
                      f'<text x="{x + 16}" y="{ly + 10}" font-size="12.5" fill="#1f2328">{escape(text)}</text>')
        x += w + 18
    legend_h = ly + 20
    height = legend_h + pitch * len(rows) + gap + pad
    most = max([sum(v.values()) for _, _, v in rows] + [1])
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {width} {height}" width="{width}" '
           f'height="{height}" role="img" aria-label="{escape(title)}">', f"<title>{escape(title)}</title>",
           f'<text x="0" y="14" font-size="14" font-weight="600" fill="#1f2328">{escape(title)}</text>'] + legend
    y = legend_h
    for i, (label, href, values) in enumerate(rows):
        if i == gap_before:
            y += gap
        style = ' font-style="italic" fill="#57606a"' if gap and i >= gap_before else ' fill="#1f2328"'
        lab = f'<text x="{label_w - 8}" y="{y + 13}" font-size="13" text-anchor="end"{style}>{escape(label)}</text>'
        out.append(f'<a href="{escape(href)}">{lab}</a>' if href else lab)
        total, xs = sum(values.values()), label_w
        if not total:
            out.append(f'<text x="{xs + 4}" y="{y + 13}" font-size="12.5" fill="#57606a">{escape(empty)}</text>')
        for name, colour in series:
            n = values.get(name, 0)
            if not n:
                continue
            w = plot_w * n / most
            out.append(f'<rect x="{xs:.1f}" y="{y}" width="{w:.1f}" height="{bar_h}" fill="{colour}">'
                       f"<title>{escape(f'{label}: {n} {name}')}</title></rect>")
            if w >= 7 * len(str(n)) + 6:
                out.append(f'<text x="{xs + w / 2:.1f}" y="{y + 13}" font-size="12" text-anchor="middle" '
                           f'fill="#fff" pointer-events="none">{n}</text>')
            xs += w
        if total:
            out.append(f'<text x="{xs + 5:.1f}" y="{y + 13}" font-size="12.5" fill="#57606a">{total}</text>')
        y += pitch
    return "".join(out) + "</svg>"
