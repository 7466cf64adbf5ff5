"""Run ``snakemake --lint`` and fail on any lint except the per-rule conda/container one
(environment.lock is the environment: DESIGN.md, Contracts).

Snakemake 9.27 prints text even for ``--lint json``, so the lint lines ("    * title:")
are read from the text form; JSON is used when a version provides it.
"""
import json
import subprocess
import sys

ALLOWED = "Specify a conda environment or container for each rule."

proc = subprocess.run([sys.executable, "-m", "snakemake", "--lint", "json"], capture_output=True, text=True)
out = proc.stdout + proc.stderr
try:
    doc = json.loads(proc.stdout)
    titles = [lint["title"] for section in doc.values() for item in section for lint in item.get("lints", [])]
except (json.JSONDecodeError, AttributeError, KeyError, TypeError):
    titles = [line.strip()[2:].rstrip(":") for line in out.splitlines() if line.startswith("    * ")]
    if proc.returncode not in (0, 1) or ("Lints for" not in out and titles == [] and proc.returncode != 0):
        print(out, file=sys.stderr)
        sys.exit(f"lint: snakemake --lint failed to run (exit {proc.returncode})")
bad = [t for t in titles if t.rstrip(".:") != ALLOWED.rstrip(".")]
print(f"lint: {len(titles)} lints, {len(titles) - len(bad)} of them the allowed conda/container lint")
if bad:
    section = ""
    for line in out.splitlines():  # print only the sections that hold an unexpected lint
        if line.startswith("Lints for"):
            section = line
        elif line.startswith("    * ") and line.strip()[2:].rstrip(":").rstrip(".") != ALLOWED.rstrip("."):
            print(f"{section}\n{line}", file=sys.stderr)
    sys.exit("lint: unexpected lints: " + "; ".join(sorted(set(bad))))
