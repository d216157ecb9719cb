//! Repairs of naga 30's output where it writes a sample mask output (`@builtin(sample_mask)`)
//! that its targets refuse: GLSL's `gl_SampleMask` and SPIR-V's `SampleMask` are arrays of
//! 32-bit integers (one per 32 samples), which naga writes as a scalar. Each repair is exact
//! on naga's form and an error on any other, so a change in naga cannot slip through.

use super::{EmitError, Target};

/// Rewrites naga's `gl_SampleMask = x;` (an `int[]` assigned a `uint`, which GLSL compilers
/// refuse) to `gl_SampleMask[0] = int(x);`. weft's masks cover at most 32 samples.
pub(super) fn glsl_sample_mask(text: String) -> Result<String, EmitError> {
    const WRONG: &str = "gl_SampleMask = ";
    if !text.contains(WRONG) {
        return Ok(text);
    }
    let mut out = String::with_capacity(text.len() + 16);
    for line in text.split_inclusive('\n') {
        let body = line.trim_start();
        match body.strip_prefix(WRONG).and_then(|rest| rest.trim_end().strip_suffix(';')) {
            Some(value) => {
                let indent = &line[..line.len() - body.len()];
                out.push_str(&format!("{indent}gl_SampleMask[0] = int({value});\n"));
            }
            None if body.contains(WRONG) => return Err(unexpected(Target::Glsl, body.trim_end())),
            None => out.push_str(line),
        }
    }
    Ok(out)
}

const HEADER: usize = 5;
const OP_TYPE_ARRAY: u32 = 28;
const OP_TYPE_POINTER: u32 = 32;
const OP_CONSTANT: u32 = 43;
const OP_VARIABLE: u32 = 59;
const OP_STORE: u32 = 62;
const OP_ACCESS_CHAIN: u32 = 65;
const OP_DECORATE: u32 = 71;
const OP_LOAD: u32 = 61;
const DECORATION_BUILT_IN: u32 = 11;
const BUILT_IN_SAMPLE_MASK: u32 = 20;
const STORAGE_OUTPUT: u32 = 3;

/// One instruction: its opcode and its operand words.
fn instructions(words: &[u32]) -> Vec<(u32, &[u32])> {
    let mut out = Vec::new();
    let mut at = HEADER;
    while at < words.len() {
        let count = ((words[at] >> 16) as usize).max(1);
        let end = (at + count).min(words.len());
        out.push((words[at] & 0xffff, &words[at + 1..end]));
        at = end;
    }
    out
}

fn push(out: &mut Vec<u32>, opcode: u32, operands: &[u32]) {
    out.push((((operands.len() + 1) as u32) << 16) | opcode);
    out.extend_from_slice(operands);
}

/// Makes naga's scalar `SampleMask` output variable the `uint[1]` Vulkan requires
/// (VUID-SampleMask-SampleMask-04359): the variable's type becomes a pointer to an array of
/// one, and each store to it goes through an access chain to element 0.
pub(super) fn spirv_sample_mask(words: Vec<u32>) -> Result<Vec<u32>, EmitError> {
    let ins = instructions(&words);
    let Some(var) = ins.iter().find_map(|(op, w)| {
        (*op == OP_DECORATE && w.len() == 3 && w[1] == DECORATION_BUILT_IN && w[2] == BUILT_IN_SAMPLE_MASK)
            .then(|| w[0])
    }) else {
        return Ok(words);
    };
    let pointer = ins.iter().find_map(|(op, w)| (*op == OP_VARIABLE && w.len() == 3 && w[1] == var).then(|| w[0]));
    let element = pointer.and_then(|p| {
        ins.iter().find_map(|(op, w)| {
            (*op == OP_TYPE_POINTER && w.len() == 3 && w[0] == p && w[1] == STORAGE_OUTPUT).then(|| w[2])
        })
    });
    let (Some(pointer), Some(element)) = (pointer, element) else {
        return Err(unexpected(Target::SpirV, "a SampleMask variable that is not an output of a scalar"));
    };
    let mut bound = words.get(3).copied().unwrap_or(0);
    let mut fresh = || {
        bound += 1;
        bound - 1
    };
    let (one, zero, array, array_pointer) = (fresh(), fresh(), fresh(), fresh());
    let mut out = words[..HEADER.min(words.len())].to_vec();
    for (op, w) in &ins {
        match *op {
            OP_VARIABLE if w[1] == var => {
                push(&mut out, OP_CONSTANT, &[element, one, 1]);
                push(&mut out, OP_CONSTANT, &[element, zero, 0]);
                push(&mut out, OP_TYPE_ARRAY, &[array, element, one]);
                push(&mut out, OP_TYPE_POINTER, &[array_pointer, STORAGE_OUTPUT, array]);
                push(&mut out, OP_VARIABLE, &[array_pointer, var, STORAGE_OUTPUT]);
            }
            OP_STORE if w.first() == Some(&var) => {
                let chain = fresh();
                push(&mut out, OP_ACCESS_CHAIN, &[pointer, chain, var, zero]);
                let mut store = w.to_vec();
                store[0] = chain;
                push(&mut out, OP_STORE, &store);
            }
            OP_LOAD | OP_ACCESS_CHAIN if w.get(2) == Some(&var) => {
                return Err(unexpected(Target::SpirV, &format!("the SampleMask variable read by opcode {op}")))
            }
            _ => push(&mut out, *op, w),
        }
    }
    out[3] = bound;
    Ok(out)
}

fn unexpected(target: Target, what: &str) -> EmitError {
    EmitError::Backend { target: target.name(), message: format!("an unexpected sample mask output: {what}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_glsl_mask_is_written_as_the_first_element_of_an_int_array() {
        let text = "void main() {\n    gl_SampleMask = _tmp.sample_mask;\n}\n".to_string();
        assert_eq!(
            glsl_sample_mask(text).unwrap(),
            "void main() {\n    gl_SampleMask[0] = int(_tmp.sample_mask);\n}\n"
        );
        let untouched = "gl_FragColor = c;\n".to_string();
        assert_eq!(glsl_sample_mask(untouched.clone()).unwrap(), untouched);
        assert!(glsl_sample_mask("x; gl_SampleMask = y\n".to_string()).is_err(), "another form is refused");
    }
}
