#!/usr/bin/env bash
# The main job: the conformance suite against Mesa, with its report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/pygl-soft conformance "$@"
