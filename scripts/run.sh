#!/usr/bin/env bash
# The main job: set up, build, simulate the default experiment, write results/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
.venv/bin/python scripts/run.py "$@"
