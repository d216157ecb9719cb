//! The runtime's errors. Every failure is an `Err` with a message; nothing panics on bad data.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(
        "no GPU adapter found ({0}). weft renders through Vulkan; without a GPU install the software driver: \
         `apt-get install mesa-vulkan-drivers libvulkan1` (Debian/Ubuntu: lavapipe)"
    )]
    NoAdapter(String),
    #[error("cannot create the GPU device: {0}")]
    Device(String),
    #[error("cannot read `{path}`: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("cannot write `{path}`: {message}")]
    Write { path: PathBuf, message: String },
    #[error("shader file `{path}` is damaged: its SHA-256 is {found}, its name records {expected}; rebuild the library with `weft build`")]
    Damaged { path: String, expected: String, found: String },
    #[error(
        "the GPU refuses `{path}` from the library: {message} (a damaged library, or one written for another runtime)"
    )]
    BadShader { path: String, message: String },
    /// A library opened from material sources (feature `compile`) failed to compile them.
    #[error("compiling the material sources failed:\n{0}")]
    Compile(String),
    #[error("invalid manifest `{path}`: {message}")]
    Manifest { path: String, message: String },
    #[error("manifest `{path}` has format_version {found}; this runtime reads version {expected} only (rebuild the library with this weft: `weft build`)")]
    FormatVersion { path: String, found: i64, expected: u32 },
    #[error("unknown material `{name}`{hint}; the library has: {known}")]
    UnknownMaterial { name: String, hint: String, known: String },
    #[error("material `{material}` has no parameter `{name}`{hint}")]
    UnknownParam { material: String, name: String, hint: String },
    #[error("parameter `{name}` is {expected}, but the value given is {given}")]
    WrongType { name: String, expected: String, given: String },
    #[error("parameter `{name}` = {value} is outside its range [{min}, {max}]")]
    OutOfRange { name: String, value: f64, min: f64, max: f64 },
    #[error("parameter `{name}` = {value} is not a finite number")]
    NotFinite { name: String, value: f64 },
    #[error("material `{material}` has no feature `{name}`{hint}")]
    UnknownFeature { material: String, name: String, hint: String },
    #[error("feature `{feature}` has no value `{value}`{hint}; values: {values}")]
    UnknownFeatureValue { feature: String, value: String, values: String, hint: String },
    #[error("variant `{key}` of material `{material}` was not built; build it with `weft build --all-variants` or add it to the material's [variants] build patterns")]
    VariantNotBuilt { material: String, key: String },
    #[error("material `{material}` has no texture `{name}`{hint}")]
    UnknownTexture { material: String, name: String, hint: String },
    #[error("`{path}` is not a usable PNG: {message}")]
    Png { path: String, message: String },
    #[error("`{path}` is not a usable OpenEXR image: {message}")]
    Exr { path: String, message: String },
    #[error("environment map `{path}`: {message}")]
    Environment { path: String, message: String },
    #[error("mesh `{path}`: {message}")]
    Mesh { path: String, message: String },
    #[error("shader file `{path}` is missing from the library: {message}")]
    MissingShader { path: String, message: String },
    #[error("GPU error while {during}: {message}")]
    Gpu { during: String, message: String },
    #[error("{0}")]
    Invalid(String),
    /// A size or count past a limit known in advance (the device's, or the runtime's own).
    #[error("{0}")]
    Limit(String),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl From<weft_interface::params::ParamError> for Error {
    fn from(e: weft_interface::params::ParamError) -> Error {
        use weft_interface::params::ParamError as P;
        match e {
            P::UnknownParam { material, name, hint } => Error::UnknownParam { material, name, hint },
            P::WrongType { name, expected, given } => Error::WrongType { name, expected, given },
            P::OutOfRange { name, value, min, max } => Error::OutOfRange { name, value, min, max },
            P::NotFinite { name, value } => Error::NotFinite { name, value },
            P::UnknownFeature { material, name, hint } => Error::UnknownFeature { material, name, hint },
            P::UnknownFeatureValue { feature, value, values, hint } => {
                Error::UnknownFeatureValue { feature, value, values, hint }
            }
            P::Invalid(message) => Error::Invalid(message),
        }
    }
}

/// A " (did you mean `x`?)" hint when a close name exists (the rule the compiler's
/// diagnostics use).
pub(crate) use weft_interface::params::hint;
