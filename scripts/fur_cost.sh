#!/usr/bin/env bash
# Where a fur frame's time goes on this machine's renderer (issue 23 item 2): the bundled fur
# against copies of it whose shells skip one part of the work, all in one `weft bench --render`
# run, so every row is a ratio against the same run's Standard frame.
#
#   scripts/fur_cost.sh [SIZE] [ITERATIONS]      # default 512, 3
#
# Rows (shells only; the opaque base pass is unchanged in every copy):
#   fur_base       the bundled fur (4 shells, each compositing 5 layers)
#   fur_8          8 shells instead of 4 (40 layers)
#   fur_nolight    shells return the surface colour: no lighting at all
#   fur_triv       shells return a constant at once: no surface, no samples, no lighting
#   fur_trivvs     fur_triv, and a vertex stage that only places the shell
#   fur_nocull     shells drawn double-sided
# The copies of the Standard they extend (std_*) draw as the Standard does.
set -euo pipefail
size=${1:-512}
n=${2:-3}
cd "$(dirname "$0")/.."
cargo build --release -p weft --quiet
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp materials/standard.toml "$dir/"
python3 - "$dir" <<'PY'
import sys
out = sys.argv[1]
standard = open("compiler/stdlib/standard.toml", encoding="utf-8").read()
fur = open("materials/fur.toml", encoding="utf-8").read()

def must_replace(text, old, new):
    assert old in text, f"not found: {old[:60]}"
    return text.replace(old, new, 1)

def write_standard(name, *edits):
    s = must_replace(standard, 'name = "standard"', f'name = "{name}"')
    for old, new in edits:
        s = must_replace(s, old, new)
    open(f"{out}/{name}.toml", "w", encoding="utf-8").write(s)

def write_fur(name, parent, *edits):
    f = must_replace(fur, 'name = "fur"', f'name = "{name}"')
    f = must_replace(f, 'extends = "standard"', f'extends = "{parent}"')
    for old, new in edits:
        f = must_replace(f, old, new)
    open(f"{out}/{name}.toml", "w", encoding="utf-8").write(f)

FS = "fn fragment_main(input: Varyings) -> vec4<f32> {\n    var s = standard_surface(input);"
TRIVIAL_FS = ("fn fragment_main(input: Varyings) -> vec4<f32> {\n"
              "    if draw.shell_count > 0u {\n        return vec4<f32>(0.5, 0.4, 0.3, 0.5);\n    }\n"
              "    var s = standard_surface(input);")
SHADE = "    let c = shade(s);\n    if frame.debug_output == 1u {"
NO_LIGHT = ("    if draw.shell_count > 0u {\n        return vec4<f32>(s.albedo, s.alpha);\n    }\n" + SHADE)
VS = "fn vertex_main(input: VertexInput) -> Varyings {\n    var v: Vertex;"
TRIVIAL_VS = ("fn vertex_main(input: VertexInput) -> Varyings {\n"
              "    if draw.shell_count > 0u {\n        var o: Varyings;\n"
              "        let h = shell_layer(input.instance);\n"
              "        o.clip_position = frame.view_proj * (draw.model * vec4<f32>(input.position * (1.0 + 0.2 * h), 1.0));\n"
              "        o.layer = h;\n        return o;\n    }\n    var v: Vertex;")
write_standard("std_triv", (FS, TRIVIAL_FS))
write_standard("std_trivvs", (FS, TRIVIAL_FS), (VS, TRIVIAL_VS))
write_standard("std_nolight", (SHADE, NO_LIGHT))
write_fur("fur_base", "standard")
write_fur("fur_8", "standard", ("instances = 4", "instances = 8"))
write_fur("fur_nolight", "std_nolight")
write_fur("fur_triv", "std_triv")
write_fur("fur_trivvs", "std_trivvs")
write_fur("fur_nocull", "standard", ("depth_write = false", 'depth_write = false\ncull = "none"'))
PY
./target/release/weft bench --render "$dir" --size "$size" --iterations "$n" | grep -Ev "^\| (fur shells|one |separate)"
