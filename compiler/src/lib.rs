//! weft-compiler: clothing-material descriptions to validated shaders.
pub mod check;
pub mod diag;
pub mod dsl;
pub mod material;
