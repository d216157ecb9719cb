//! SPIR-V optimisation of the shipped modules: spirv-opt's performance (`-O`) or size
//! (`-Os`) recipe through the `spirv-tools` crate (on the installed SPIRV-Tools, Debian
//! `spirv-tools`), then spirv-val on the result, in the Vulkan 1.0 environment the writer
//! targets. Bindings are preserved, so the manifest's resources stay valid.

use super::EmitError;
use spirv_tools::opt::Optimizer;
use spirv_tools::val::Validator;

/// Which spirv-opt recipe `weft build --optimize` runs on the SPIR-V: the manifest's
/// `build.optimize` type itself (`performance` is `-O`, `size` is `-Os`; one text table, in
/// weft-interface).
pub use weft_interface::SpirvOptimize as Optimize;

const MISSING: &str = "SPIR-V optimisation runs SPIRV-Tools (spirv-opt and spirv-val), which is not installed: apt-get install spirv-tools";

fn tool_error(what: &str, e: spirv_tools::Error) -> EmitError {
    if e.inner == spirv_tools::SpirvResult::Unsupported {
        return EmitError::Tool { message: MISSING.into() };
    }
    EmitError::Backend { target: "spirv", message: format!("{what}: {e}") }
}

/// `bytes` (a little-endian SPIR-V module) optimised with `level` and validated.
pub fn optimize(bytes: &[u8], level: Optimize) -> Result<Vec<u8>, EmitError> {
    let words: Vec<u32> = bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    let env = Some(spirv_tools::TargetEnv::Vulkan_1_0);
    let mut opt = spirv_tools::opt::create(env);
    match level {
        Optimize::Performance => opt.register_performance_passes(),
        Optimize::Size => opt.register_size_passes(),
    };
    let options = spirv_tools::opt::Options { preserve_bindings: true, ..Default::default() };
    let mut ignore = |_msg: spirv_tools::error::Message| {};
    let out = opt.optimize(&words, &mut ignore, Some(options)).map_err(|e| tool_error("spirv-opt", e))?;
    spirv_tools::val::create(env)
        .validate(out.as_words(), None)
        .map_err(|e| tool_error("spirv-val after spirv-opt", e))?;
    Ok(out.as_bytes().to_vec())
}
