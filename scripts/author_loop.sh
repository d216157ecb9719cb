#!/usr/bin/env bash
# The author's loop, measured (issue 34): the time from saving a material, or a module it
# imports, to the frame in `weft view` that shows it, at 512 x 512 on the default device
# (lavapipe without a GPU), under Xvfb. The viewer prints one line per reload ("reload N
# shown T ms after the change", by stage); this script edits
# the user material of cli/tests/fixtures/velour (velour.toml, which imports weft::sheen,
# weft::math and its own lobes.weft) EDITS times in three ways each (a default value, a line of
# the material's code, a line of the module's) and prints every line and the median of each.
# Usage: scripts/author_loop.sh [WEFT] [EDITS]  (WEFT defaults to target/release/weft; EDITS
# to 8).
set -euo pipefail
cd "$(dirname "$0")/.."
weft=${1:-target/release/weft}
edits=${2:-8}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp cli/tests/fixtures/velour/velour.toml cli/tests/fixtures/velour/lobes.weft "$dir/"
log=$dir/view.log
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$dir}
xvfb-run -a "$weft" view "$dir/velour.toml" --size 512 --screenshot "$dir/shot.png" \
    --reloads $((3 * edits)) --frames 2 --timeout 300 >"$log" 2>&1 &
view=$!
for _ in $(seq 1 600); do
    grep -q "watching" "$log" 2>/dev/null && break
    sleep 0.1
done
sleep 2
for i in $(seq 1 "$edits"); do
    # A default value (the same shaders: a uniform changes), a code edit in the material (the
    # pile's grazing lift) and one in its module (the rim's strength): new shaders.
    sed -i "s/^default = \[0.9, 0.5, 0.6, 1.0\].*/default = [0.9, 0.5, 0.6, 1.0]  # edit $i/" "$dir/velour.toml"
    sleep 1.5
    # New numbers every run: Mesa's shader cache must not have seen the shaders.
    sed -i "s/\* 0\.05[0-9]* \* pile_color/* 0.05$i$(date +%N) * pile_color/" "$dir/velour.toml"
    sleep 1.5
    sed -i "s/return k \* k \* k \* k \* 0\.[0-9]*;/return k * k * k * k * 0.2$i$(date +%N);/" "$dir/lobes.weft"
    sleep 1.5
done
wait "$view" || { cat "$log"; exit 1; }
grep "shown" "$log"
median() { sort -n | awk '{ v[NR] = $1 } END { if (NR) printf "%.1f", v[int((NR + 1) / 2)]; else printf "-" }'; }
kind() { grep "shown" "$log" | awk -v k="$1" '{ if ((NR - 1) % 3 == k) print $6 }' | median; }
echo "median of $edits each: a default value $(kind 0) ms, a material code edit $(kind 1) ms, a module edit $(kind 2) ms"
