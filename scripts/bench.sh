#!/usr/bin/env bash
# Every benchmark figure of BENCHMARKS.md in one run, as markdown tables: compile side
# (weft bench, weft bench --full-space), shader side (weft stats --uber), render side
# (weft bench --render, where fur's time goes, first frames cold and prewarmed).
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
echo "## The full variant space against naga's back ends alone"
echo
./target/release/weft bench --full-space --iterations 3
echo
echo "## Shader side: static variants against a dynamic uber-shader"
echo
./target/release/weft stats --uber
echo
echo "## Render side"
echo
./target/release/weft bench --render --iterations "$n"
echo
echo "## Where fur's time goes (512x512)"
echo
scripts/fur_cost.sh 512 3
echo
echo "## First frames, cold and prewarmed (256x256)"
echo
./target/release/weft bench --first-frame --size 256 --iterations "$n"
echo
echo "## Stability in motion (128x128, 12 frames)"
echo
./target/release/weft bench --stability
