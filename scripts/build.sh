#!/usr/bin/env bash
# Builds the release library and packages fmu/HeadNeck.fmu.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --locked
cargo run --release --locked --quiet --bin package-fmu
