//! The manifest written by `weft build` (format version 1, see `docs/manifest.md`): the
//! types of the interface crate, shared with the compiler that writes them, under the
//! runtime's names.

pub use weft_interface::{
    Blend as BlendInfo, BlendFactor, BlendOp, ColorSpace as ManifestColorSpace, Cull, Engine, EntryPoints, Fallback,
    Feature as FeatureInfo, FeatureMode, FeatureValue as FeatureRef, Field as FieldInfo, Manifest,
    Material as MaterialInfo, Param as ParamInfo, ParamDefault, ParamType, Pass as PassInfo,
    StructLayout as StructInfo, Texture as TextureInfo, TextureDimension, UniformBlock as Block, Uses,
    Variant as VariantInfo, VariantFiles, FORMAT_VERSION, GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL,
};

/// Reads manifest `text` (from `path`, for messages): a format this runtime does not read is
/// [`crate::Error::FormatVersion`], anything else wrong [`crate::Error::Manifest`].
pub(crate) fn parse_manifest(text: &str, path: &str) -> crate::error::Result<Manifest> {
    use weft_interface::ReadError;
    weft_interface::read_manifest(text).map_err(|e| match e {
        ReadError::Version { found } => {
            crate::error::Error::FormatVersion { path: path.to_string(), found, expected: FORMAT_VERSION }
        }
        other => crate::error::Error::Manifest { path: path.to_string(), message: other.to_string() },
    })
}
