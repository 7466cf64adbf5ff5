"""Re-measure ``workflow/diff-tolerances.yaml`` against two kernel builds, in place.

    PYTHONPATH=src python workflow/scripts/remeasure_tolerances.py A/results B/results [--write]

Every rule that is not ``undetermined`` gets its ``measured`` spread and its tolerance recomputed
with the functions of tests/test_diff_tolerances.py (``_measure``, ``_up2``), so the file and its
test cannot disagree about what was measured. The file is edited as text: comments, keys and
reasons stay; only ``rtol``/``atol``, ``measured`` and the numbers a reason quotes in the file's
own phrases ("differ by R relative (A absolute)", "stop R relative (A absolute) apart", "optima are
R relative (A absolute) apart", "At most A apart (peak |x| P)", the J2_BAND clause) change. A rule
keeps its mode (rtol or atol; a rule with both 0 gets rtol). A rule whose spread is now 0 follows
the file's convention: it stays, with rtol = atol = 0, where a later rule would otherwise decide
its elements (a J2 ahead of its result's coordinates), and is dropped where none would (the
default --rtol/--atol then decides them, exactly as the zero rule did). Rules whose ``measured``
still reproduces within the test's 5 % and whose tolerance is the one it implies are left as they
are. Without --write it prints what it would change.
"""
from __future__ import annotations

import argparse
import importlib.util
import math
import re
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[2]
FILE = ROOT / "workflow" / "diff-tolerances.yaml"


def _test_module():
    spec = importlib.util.spec_from_file_location("_tdt", ROOT / "tests" / "test_diff_tolerances.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def yaml_num(x: float) -> str:
    """Two significant digits, as a YAML 1.1 float (a mantissa with a '.', exponent without a leading 0)."""
    s = f"{x:.2g}"
    if "e" in s:
        m, e = s.split("e")
        return f"{m if '.' in m else m + '.0'}e{int(e):+d}"
    return s if "." in s else s + ".0"


def _elements(a: Path, b: Path, t):
    """Yield (key, values on both sides as one array) for every element the test's ``_pairs`` walks
    (the elements ``_measure`` measures), ``t`` the test module."""
    for key, x, y in t._pairs(a, b):
        if isinstance(x, np.ndarray):
            yield key, np.concatenate([np.ravel(x), np.ravel(y)]).astype(float)
        else:
            yield key, np.array([x, y], dtype=float)


def _blocks(lines: list[str]) -> list[tuple[int, int]]:
    """[start, end) line ranges of the rules, in file order (a block ends at the next rule or comment)."""
    starts = [i for i, ln in enumerate(lines) if ln.startswith("  - key: ")]
    out = []
    for j, s in enumerate(starts):
        e = starts[j + 1] if j + 1 < len(starts) else len(lines)
        while e > s + 1 and (lines[e - 1].startswith("  #") or not lines[e - 1].strip()):
            e -= 1
        out.append((s, e))
    return out


BAND_ABOVE = ("above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim "
              "verdicts, which are compared exactly")
BAND_BELOW = "below core.decide.J2_BAND = 1e-4"
ZERO = ("The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this "
        "result's coordinates must not cover it).")


def new_reason(reason: str, rel: float, ab: float, peak: float, tol: float, mode: str) -> str:
    g = lambda x: f"{x:.2g}"  # noqa: E731
    if rel == 0 and ab == 0:
        head = re.split(r" The two kernels| At most ", reason)[0].rstrip()
        return f"{head} {ZERO}"
    r = reason
    if ZERO in r:  # a zero rule that now measures a spread: the file's phrase for its kind
        verb = "searches stop {} relative ({} absolute) apart, round-off carried through the stopping tolerance " \
               "(the end points may differ, the J2 does not beyond this)" if r.startswith("J2 at the end") \
            else "differ by {} relative ({} absolute)"
        r = r.replace(" " + ZERO, f" The two kernels{' ' if verb[0] == 'd' else chr(39) + ' '}"
                      f"{verb.format(g(rel), g(ab))}; {mode} = 10x.")
        if r.startswith("J2 at the end"):
            r = r[:-1] + f" ({BAND_ABOVE if tol > 1e-4 else BAND_BELOW})."
    num = r"[-+0-9.e]+"
    r = re.sub(rf"differ by {num} relative \({num} absolute\)", f"differ by {g(rel)} relative ({g(ab)} absolute)", r)
    r = re.sub(rf"stop {num} relative \({num} absolute\) apart", f"stop {g(rel)} relative ({g(ab)} absolute) apart", r)
    r = re.sub(rf"optima are {num} relative \({num} absolute\) apart",
               f"optima are {g(rel)} relative ({g(ab)} absolute) apart", r)
    r = re.sub(rf"At most {num} apart \(peak \|x\| {num}\)", f"At most {g(ab)} apart (peak |x| {g(peak)})", r)
    r = re.sub(r"; (rtol|atol) = 10x", f"; {mode} = 10x", r)
    if r.startswith("J2 at the end"):
        r = r.replace(BAND_ABOVE, BAND_BELOW) if tol <= 1e-4 else r.replace(BAND_BELOW, BAND_ABOVE)
    return r


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--file", type=Path, default=FILE)
    ap.add_argument("--write", action="store_true", help="rewrite the file (default: print the changes)")
    args = ap.parse_args(argv)
    t = _test_module()
    diff = t.diff
    text = args.file.read_text()
    doc = yaml.safe_load(text)
    sf = doc["safety_factor"]
    tol = diff.load_tolerances(args.file)
    got = t._measure(args.a, args.b, tol)
    # per rule: the element keys it decides and the peak |x| of its elements
    decided: dict[int, list[str]] = {r.index: [] for r in tol.rules}
    peak: dict[int, float] = {r.index: 0.0 for r in tol.rules}
    for key, vals in _elements(args.a, args.b, t):
        rule = tol.match(key)
        if rule is not None:
            decided[rule.index].append(key)
            finite = vals[np.isfinite(vals)]
            if finite.size:
                peak[rule.index] = max(peak[rule.index], float(np.abs(finite).max()))
    lines = text.splitlines(keepends=True)
    blocks = _blocks(lines)
    assert len(blocks) == len(doc["rules"]), (len(blocks), len(doc["rules"]))
    regexes = [diff.glob_regex(r["key"]) for r in doc["rules"]]
    keep = [True] * len(doc["rules"])
    edits: dict[int, list[str]] = {}
    changed, dropped, zeroed = [], [], []
    for i in reversed(range(len(doc["rules"]))):
        r = doc["rules"][i]
        if r.get("undetermined"):
            continue
        rel, ab = got[i]
        m = r["measured"]
        mode = "atol" if (r["atol"] and not r["rtol"]) else "rtol"
        want = t._up2(sf * (rel if mode == "rtol" else ab))
        cur = r[mode]
        if (math.isclose(m["rel"], rel, rel_tol=0.051, abs_tol=0) and math.isclose(m["abs"], ab, rel_tol=0.051, abs_tol=0)
                and math.isclose(cur, want, rel_tol=1e-9, abs_tol=0) and (r["rtol"] == 0 or r["atol"] == 0)):
            continue
        if rel == 0 and ab == 0:
            later = [j for j in range(i + 1, len(doc["rules"])) if keep[j]]
            shields = any(regexes[j].match(k) for k in decided[i] for j in later)
            if not shields:
                keep[i] = False
                dropped.append((i, r["key"], m))
                continue
            zeroed.append((i, r["key"], m))
        s, e = blocks[i]
        block = "".join(lines[s:e])
        rt, at = (yaml_num(want), "0.0") if mode == "rtol" else ("0.0", yaml_num(want))
        if want == 0:
            rt = at = "0.0"
        block = re.sub(r"(?m)^    rtol: .*$", f"    rtol: {rt}", block)
        block = re.sub(r"(?m)^    atol: .*$", f"    atol: {at}", block)
        block = re.sub(r"(?m)^    measured: .*$", f"    measured: {{rel: {yaml_num(rel)}, abs: {yaml_num(ab)}}}", block)
        reason = r["reason"]
        nr = new_reason(reason, rel, ab, peak[i], want, mode)
        if nr != reason:
            old_line = re.search(r"(?m)^    reason: .*$", block).group(0)
            block = block.replace(old_line, "    reason: " + yaml.safe_dump(nr, width=10 ** 6, default_style='"')
                                  .strip().removesuffix("...").strip())
        edits[i] = [block]
        changed.append((i, r["key"], m, cur, {"rel": rel, "abs": ab}, mode, want))
    out = []
    done = 0
    for i, (s, e) in enumerate(blocks):
        out += lines[done:s]
        if keep[i]:
            out += edits.get(i, lines[s:e])
        done = e
    out += lines[done:]
    for i, key, m, cur, new, mode, want in sorted(changed):
        print(f"rule {i} {key}: measured {m} -> {{rel: {new['rel']:.2g}, abs: {new['abs']:.2g}}}, "
              f"{mode} {cur:g} -> {want:g}")
    for i, key, m in sorted(dropped):
        print(f"rule {i} {key}: spread now 0 (was {m}) and no later rule decides its elements: dropped")
    for i, key, m in sorted(zeroed):
        print(f"rule {i} {key}: spread now 0 (was {m}), kept at rtol = atol = 0 (a later rule would decide it)")
    print(f"{len(changed)} rules re-measured ({len(zeroed)} of them now 0 and kept), {len(dropped)} dropped, "
          f"{len(doc['rules'])} rules before, {sum(keep)} after", file=sys.stderr)
    if args.write:
        args.file.write_text("".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
