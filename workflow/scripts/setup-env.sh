#!/usr/bin/env bash
# Create (or refresh) the locked environment in .venv from environment.lock.
# Needs only Python 3.11 with venv and pip. Idempotent: a stamp records the lock's hash,
# so a second call with an unchanged lock does nothing.
set -euo pipefail
cd "$(dirname "$0")/../.."
PYTHON=${PYTHON:-python3.11}
command -v "$PYTHON" >/dev/null 2>&1 || PYTHON=python3
if ! "$PYTHON" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))'; then
    echo "setup-env: need Python 3.11, found $("$PYTHON" --version 2>&1) (set PYTHON=...)" >&2
    exit 2
fi
lock_hash=$(sha256sum environment.lock | cut -d' ' -f1)
stamp=.venv/.lock-sha256
src_path() {
    # the package runs from src/: a .pth file puts it on the venv's path (no install step)
    site=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
    echo "$PWD/src" > "$site/replicate-src.pth"
}
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$lock_hash" ] && [ -x .venv/bin/python ]; then
    src_path
    exit 0
fi
echo "setup-env: installing environment.lock into .venv (one time, about a minute)" >&2
"$PYTHON" -m venv .venv
if ! .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps \
        --require-hashes -r environment.lock > .venv/pip-install.log 2>&1; then
    grep -v "^WARNING: Location" .venv/pip-install.log >&2
    echo "setup-env: pip install from environment.lock failed (log: .venv/pip-install.log)" >&2
    exit 1
fi
.venv/bin/python -m pip check >&2
.venv/bin/python -c "import numpy, scipy, control, cvxpy, mcap, snakemake, matplotlib, yaml, jsonschema, pytest"
src_path
echo "$lock_hash" > "$stamp"
