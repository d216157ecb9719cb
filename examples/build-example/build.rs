//! Compiles the workspace's `materials/` at build time into `$OUT_DIR/weft`.
//! A diagnostic becomes a `cargo::error` and fails the build.

fn main() {
    let materials = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../materials");
    let build = weft_compiler::Build::new().materials(materials).targets(&[weft_compiler::Target::Wgsl]);
    if build.run().is_err() {
        std::process::exit(1);
    }
}
