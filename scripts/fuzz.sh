#!/usr/bin/env bash
# Runs every fuzz target (tests/fuzz/fuzz_targets) for SECONDS each (default 60), from a seed corpus
# made of materials/, tests/fail/ and the built-in Standard (and, for the DSL parser and
# code_pipeline, their [code] chunks). Findings land in tests/fuzz/artifacts/TARGET/; logs in tests/fuzz/logs/.
#
#   cargo install cargo-fuzz      # once
#   scripts/fuzz.sh 60
#   WEFT_FUZZ_TOOLS=1 scripts/fuzz.sh 60   # also spirv-val and glslangValidator on every output
#   WEFT_FUZZ_TARGETS="pipeline code_pipeline" scripts/fuzz.sh 600   # only those targets
#   WEFT_FUZZ_RUNS=1000000 scripts/fuzz.sh 0   # each target until it has run a million inputs
#
# cargo-fuzz passes nightly-only flags; RUSTC_BOOTSTRAP=1 lets the stable toolchain accept
# them. No sanitizer: weft has no unsafe code, and libFuzzer's own checks (panics, stack
# overflow, -timeout for hangs, -rss_limit_mb for runaway memory) are what is asserted.
set -euo pipefail
secs=${1:-60}
# A run count instead of a time limit (libFuzzer's -runs; SECONDS 0 means no time limit).
runs=${WEFT_FUZZ_RUNS:+-runs=$WEFT_FUZZ_RUNS}
targets=${WEFT_FUZZ_TARGETS:-dsl_parser material_loader pipeline code_pipeline}
cd "$(dirname "$0")/.."
export RUSTC_BOOTSTRAP=1
mkdir -p tests/fuzz/corpus/dsl_parser tests/fuzz/corpus/material_loader tests/fuzz/corpus/pipeline tests/fuzz/corpus/code_pipeline tests/fuzz/logs
for t in material_loader pipeline; do
    cp materials/*.toml tests/fail/*.toml tests/edge/*.toml tests/fuzz/corpus/$t/
    cp compiler/stdlib/standard.toml tests/fuzz/corpus/$t/weft-standard.toml
done
python3 - <<'PY'
import glob, os, re
for path in glob.glob("materials/*.toml") + glob.glob("tests/fail/*.toml") + glob.glob("tests/edge/*.toml") + ["compiler/stdlib/standard.toml"]:
    text = open(path, encoding="utf-8", errors="replace").read()
    for i, chunk in enumerate(re.findall(r"'''\n(.*?)'''", text, re.S)):
        name = os.path.basename(path).replace(".toml", f"-{i}.weft")
        for target in ("dsl_parser", "code_pipeline"):
            open(os.path.join("tests/fuzz/corpus", target, name), "w", encoding="utf-8").write(chunk)
PY
for t in $targets; do
    echo "== $t: ${WEFT_FUZZ_RUNS:-$secs s} ${WEFT_FUZZ_RUNS:+runs}"
    cargo fuzz run --fuzz-dir tests/fuzz --sanitizer none "$t" "tests/fuzz/corpus/$t" -- \
        -max_total_time="$secs" $runs -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
        -dict=tests/fuzz/weft.dict -print_final_stats=1 2>&1 | tee "tests/fuzz/logs/$t.log" | grep -E "^#[0-9]+ +(DONE|pulse)|stat::|ERROR|panicked|SUMMARY" || true
done
for t in $targets; do
    runs=$(grep -o "stat::number_of_executed_units: [0-9]*" "tests/fuzz/logs/$t.log" | grep -o "[0-9]*$" || echo "?")
    found=$(ls "tests/fuzz/artifacts/$t" 2>/dev/null | wc -l)
    echo "$t: $runs executions, $found findings"
done
