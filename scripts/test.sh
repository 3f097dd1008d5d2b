#!/usr/bin/env bash
# All tests: Rust unit and integration tests, then the Python tests of the packaged FMU.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
cargo test --release --locked
.venv/bin/python -m pytest -q tests
