#![warn(missing_docs)]
//! weft-compiler: clothing-material descriptions (TOML + a small typed DSL) to validated
//! WGSL, SPIR-V, GLSL, HLSL and MSL, one variant per combination of static features,
//! plus a reflection manifest.
//!
//! This crate root is the facade: [`load`] a material into a [`Frontend`], compile its
//! variants ([`compile_variant`], [`compile_material`]) with [`Options`], or build a whole
//! library directory with [`Build`] (the `build.rs` front) and [`library`]. Problems are
//! [`diag::Diagnostic`]s; the library neither prints nor panics on input.
//!
//! Public modules are what a user of the compiler works with: [`material`] (the model of a
//! material), [`variants`] (keys, selections, shards), [`emit`] (targets and outputs),
//! [`diag`], [`library`], [`info`], [`merge`], [`stats`] and [`ide`] (editor queries). The
//! stages between them (parsing, checking, specialisation, lowering, the IR builder, the ABI,
//! reflection) are internal; docs/architecture.md names each one and its border type.
//! Benches, fuzz targets and white-box tests reach them through [`internals`], which is not
//! a stable API.

pub mod diag;
pub mod emit;
pub mod ide;
pub mod info;
pub mod library;
pub mod material;
pub mod merge;
pub mod stats;
pub mod variants;

#[allow(missing_docs)]
pub(crate) mod abi;
#[allow(missing_docs)]
pub(crate) mod check;
#[allow(missing_docs)]
pub(crate) mod codegen;
mod driver;
#[allow(missing_docs)]
pub(crate) mod dsl;
#[allow(missing_docs)]
pub(crate) mod hash;
#[allow(missing_docs)]
pub(crate) mod ir;
#[allow(missing_docs)]
pub(crate) mod lower;
#[allow(missing_docs)]
pub(crate) mod out_dir;
pub(crate) mod redundant;
#[allow(missing_docs)]
pub(crate) mod reflect;
#[allow(missing_docs)]
pub(crate) mod specialize;
pub(crate) mod unseen;

/// The warnings of a compiled material's built variants that `weft check` prints (a build
/// gives them too): a texture sampled into nothing (E0608), a `Surface` field its hooks
/// write that the default variant never reads (E0609), a param no built variant reads
/// (E0610).
pub fn look_warnings(cm: &CompiledMaterial) -> Vec<diag::Diagnostic> {
    let keys: Vec<variants::VariantKey> = cm.variants.iter().map(|v| v.key.clone()).collect();
    let mut out = redundant::dead_texture_samples(&cm.frontend, &keys);
    out.extend(unseen::unseen_looks(&cm.frontend, &keys));
    out
}

/// The internal stages, for benches, fuzz targets and white-box tests only: no stable API,
/// not documented for users.
#[doc(hidden)]
pub mod internals {
    #![allow(missing_docs)]
    pub mod check {
        pub use crate::check::*;
    }
    pub mod dsl {
        pub use crate::dsl::*;
    }
    pub mod hash {
        pub use crate::hash::*;
    }
    pub mod lower {
        pub use crate::lower::*;
    }
    pub mod reflect {
        pub use crate::reflect::*;
    }
    pub mod specialize {
        pub use crate::specialize::*;
    }
}

pub use dsl::ParseCache;
pub use emit::Target;
pub use library::{Build, BuildSummary};

pub use driver::{
    compile_material, compile_material_streaming, compile_uber_shader, compile_variant, compile_variant_checked,
    fingerprint, load, load_str, load_with, lower_variant, variants_to_build, CompiledMaterial, CompiledVariant,
    Frontend, Options, WgslCheck, COMPILER_FINGERPRINT, STREAM_CHUNK, VERSION,
};

/// Every file weft ships, as diagnostics name it: `weft:prelude` (the engine interface),
/// each built-in material (`weft:standard`) and each shading module (`weft:sheen`), with
/// its text. `weft show` prints them.
pub fn builtin_files() -> Vec<(String, &'static str)> {
    let mut files = vec![("weft:prelude".to_string(), check::PRELUDE)];
    files.extend(material::BUILTINS.iter().map(|(n, t)| (format!("weft:{n}"), *t)));
    files.extend(check::modules::BUILTIN_MODULES.iter().map(|(n, t)| (format!("weft:{n}"), *t)));
    files
}

/// The text of the shipped file `name` (`weft:standard`, `weft:sheen`; see [`builtin_files`]).
pub fn builtin_file(name: &str) -> Option<&'static str> {
    builtin_files().into_iter().find(|(n, _)| n == name).map(|(_, t)| t)
}
