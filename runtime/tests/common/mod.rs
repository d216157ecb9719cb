//! Shared by the render tests: the bundled materials compiled once into a temp dir.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use weft_runtime::{Gpu, Library};

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every bundled material with its default variant filter, WGSL only.
pub fn library_dir() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().expect("temp dir");
        let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
        weft_compiler::library::build_dir(&root().join("materials"), &dir.path().join("lib"), &options)
            .unwrap_or_else(|f| panic!("bundled materials must build:\n{}", f.render()));
        dir
    })
    .path()
}

pub fn library() -> Library {
    Library::open(library_dir().join("lib")).expect("library opens")
}

/// Lavapipe is installed by .ci/run: no adapter is a failure, not a skip.
pub fn gpu() -> Gpu {
    Gpu::new().unwrap_or_else(|e| panic!("{e}"))
}
