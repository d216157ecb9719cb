#!/usr/bin/env bash
# The test command: formatting, lints, docs, every test, then the golden check.
# `cargo test` regenerates shaders-out/; a difference from the committed files fails.
set -euo pipefail
cd "$(dirname "$0")/.."

cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
# weft-runtime's optional `compile` feature (off by default): lint and test it too, with the
# workspace's feature set otherwise, so that no dependency is built a second time.
cargo clippy --workspace --all-targets --features weft-runtime/compile --quiet -- -D warnings
# The compiler-only CLI (`cargo install --path cli --no-default-features`: no wgpu) must build.
cargo check --quiet -p weft --no-default-features
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
# The fuzz crate is its own workspace (cargo-fuzz); lint it so it never rots. Running the
# fuzzers is scripts/fuzz.sh (needs cargo-fuzz), not part of the test command.
cargo clippy --manifest-path tests/fuzz/Cargo.toml --bins --quiet -- -D warnings
# Mesa warns when XDG_RUNTIME_DIR is unset; give lavapipe a private one.
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
# three.js for the browser tests and the newcomer test's demo server.
for pkg in three gltf-validator eslint typescript; do
    [ -d "web/node_modules/$pkg" ] || { npm ci --prefix web --no-audit --no-fund --silent; break; }
done
# weft.js and its modules: ESLint's recommended rules (an identifier used but not imported,
# or imported and unused, fails) and TypeScript's checker over the JavaScript and its JSDoc.
(cd web && npx --no-install eslint . && npx --no-install tsc -p .)
# The README's install line works: run as written, plus a debug build in this target dir
# (seconds: the test build's artifacts), into a throwaway root.
install_root="$(mktemp -d)"
$(grep -m1 '^    cargo install --path cli ' README.md | sed 's/#.*//') \
    --debug --locked --target-dir "${CARGO_TARGET_DIR:-target}" --root "$install_root" --quiet
"$install_root/bin/weft" --help > /dev/null
rm -rf "$install_root"
cargo test --workspace
cargo test --workspace --features weft-runtime/compile --test library from_sources
# weft.js and the three.js adapter in headless Chromium (WebGPU and WebGL2 on SwiftShader),
# compared with `weft render` on lavapipe: web/test/run.mjs.
cargo build --quiet --bin weft
node web/test/run.mjs
git diff --exit-code --stat -- shaders-out
if [ -n "$(git status --porcelain -- shaders-out)" ]; then
    echo "shaders-out/ has files that are not committed:" >&2
    git status --porcelain -- shaders-out >&2
    exit 1
fi
echo "shaders-out/ matches a fresh build"
