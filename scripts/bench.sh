#!/usr/bin/env bash
# Every benchmark figure of BENCHMARKS.md in one run, as markdown tables: compile side
# (weft bench), shader side (weft stats --uber), render side (weft bench --render).
# Nothing is asserted; ratios are against baselines measured in the same run.
#
#   scripts/bench.sh [ITERATIONS]        # default 5
#
# The criterion benches are separate: cargo bench -p weft-compiler --bench compile
set -euo pipefail
n=${1:-5}
cd "$(dirname "$0")/.."
cargo build --release -p weft --quiet
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
echo "# weft benchmarks, $(date -u +%Y-%m-%d), $(nproc) cores"
echo
echo "## Compile side"
./target/release/weft bench --iterations "$n"
echo
echo "## Shader side: static variants against a dynamic uber-shader"
echo
./target/release/weft stats --uber
echo
echo "## Render side"
echo
./target/release/weft bench --render --iterations "$n"
