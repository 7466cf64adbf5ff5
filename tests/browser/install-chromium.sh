#!/usr/bin/env bash
# Install headless Chromium from Debian's packages (DESIGN.md, Contracts: system packages
# come from scripts in the repository, by package name, only for the steps that need them).
# Used by tests/browser/screenshot.py and CI; a no-op when Chromium is already there.
set -euo pipefail
if command -v chromium >/dev/null 2>&1 || command -v chromium-headless-shell >/dev/null 2>&1; then
    echo "chromium already installed: $(command -v chromium || command -v chromium-headless-shell)"
    exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends chromium fonts-dejavu-core >/dev/null
echo "installed: $(chromium --version 2>/dev/null || echo chromium)"
