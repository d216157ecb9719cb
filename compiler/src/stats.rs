//! Shader cost figures for a compiled variant, read from its SPIR-V: instructions, texture
//! samples and ALU operations (the per-variant cost report of `weft stats`).

/// Counts over one SPIR-V module (both entry points).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SpirvStats {
    /// Words in the module.
    pub words: usize,
    /// Instructions (header excluded).
    pub instructions: usize,
    /// `OpImageSample*` and `OpImageFetch`/`OpImageGather` instructions.
    pub samples: usize,
    /// Arithmetic, logic, comparison, conversion and extended-instruction (GLSL.std.450) ops.
    pub alu: usize,
    /// `OpBranchConditional` and `OpSwitch`: run-time branches.
    pub branches: usize,
}

/// Reads little-endian SPIR-V bytes; `None` if it is not a SPIR-V module.
pub fn spirv_stats(bytes: &[u8]) -> Option<SpirvStats> {
    if bytes.len() < 20 || !bytes.len().is_multiple_of(4) {
        return None;
    }
    let words: Vec<u32> = bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    if words[0] != 0x0723_0203 {
        return None;
    }
    let mut s = SpirvStats { words: words.len(), ..Default::default() };
    let mut i = 5;
    while i < words.len() {
        let count = (words[i] >> 16) as usize;
        let op = words[i] & 0xffff;
        if count == 0 {
            return None;
        }
        s.instructions += 1;
        match op {
            // OpImageSampleImplicitLod .. OpImageSampleProjDrefExplicitLod, OpImageFetch, OpImageGather, OpImageDrefGather
            87..=97 => s.samples += 1,
            // OpConvert* .. OpBitcast (109..124), arithmetic .. bit ops (126..205), OpExtInst (12)
            12 | 109..=124 | 126..=205 => s.alu += 1,
            250 | 251 => s.branches += 1,
            _ => {}
        }
        i += count;
    }
    Some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_spirv() {
        assert_eq!(spirv_stats(b"not spirv at all...."), None);
        assert_eq!(spirv_stats(&[]), None);
    }
}
