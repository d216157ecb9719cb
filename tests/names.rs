//! Names no target refuses. Every keyword and reserved word of glslang's HLSL front end
//! (its `KeywordMap` and `ReservedSet`, with samples of the generated vector and matrix type
//! names) that the DSL accepts as an identifier is used as a struct, field, function,
//! parameter, local, `let` and texture name, in one material; every target is built, and
//! the outputs must pass glslangValidator's HLSL and GLSL front ends, spirv-val and naga's
//! WGSL front end (`WgslCheck::Reparse`). GLSL, MSL and WGSL keywords naga's writers rename
//! themselves; the ones they miss the compiler renames (`name_weft`), and the debug names
//! SPIRV-Cross would write as HLSL keywords are renamed in the SPIR-V it reads.

use weft_tests::{files_with_suffix, run_tool};

/// glslang's HLSL keywords and reserved words that the DSL accepts as names.
const GLSLANG_HLSL: &[&str] = &[
    "static",
    "unorm",
    "snorm",
    "extern",
    "uniform",
    "volatile",
    "precise",
    "shared",
    "groupshared",
    "linear",
    "centroid",
    "nointerpolation",
    "noperspective",
    "row_major",
    "column_major",
    "packoffset",
    "out",
    "inout",
    "layout",
    "globallycoherent",
    "inline",
    "point",
    "line",
    "triangle",
    "lineadj",
    "triangleadj",
    "PointStream",
    "LineStream",
    "TriangleStream",
    "InputPatch",
    "OutputPatch",
    "Buffer",
    "vector",
    "matrix",
    "void",
    "string",
    "int",
    "uint",
    "uint64_t",
    "dword",
    "half",
    "float",
    "double",
    "min16float",
    "min10float",
    "min16int",
    "min12int",
    "min16uint",
    "sampler",
    "sampler1D",
    "sampler2D",
    "sampler3D",
    "samplerCUBE",
    "sampler_state",
    "SamplerState",
    "SamplerComparisonState",
    "texture",
    "Texture1D",
    "Texture1DArray",
    "Texture2D",
    "Texture2DArray",
    "Texture3D",
    "TextureCube",
    "TextureCubeArray",
    "Texture2DMS",
    "Texture2DMSArray",
    "RWTexture1D",
    "RWTexture1DArray",
    "RWTexture2D",
    "RWTexture2DArray",
    "RWTexture3D",
    "RWBuffer",
    "SubpassInput",
    "SubpassInputMS",
    "AppendStructuredBuffer",
    "ByteAddressBuffer",
    "ConsumeStructuredBuffer",
    "RWByteAddressBuffer",
    "RWStructuredBuffer",
    "StructuredBuffer",
    "TextureBuffer",
    "class",
    "cbuffer",
    "ConstantBuffer",
    "tbuffer",
    "typedef",
    "this",
    "namespace",
    "do",
    "while",
    "switch",
    "case",
    "default",
    "auto",
    "catch",
    "char",
    "const_cast",
    "enum",
    "explicit",
    "friend",
    "goto",
    "long",
    "mutable",
    "new",
    "operator",
    "private",
    "protected",
    "public",
    "reinterpret_cast",
    "short",
    "signed",
    "sizeof",
    "static_cast",
    "template",
    "throw",
    "try",
    "typename",
    "union",
    "unsigned",
    "using",
    "virtual",
    "float1",
    "float4x4",
    "half3",
    "min16float2",
    "bool1",
    "uint3",
    "int2x2",
    "double4",
    // glslang's sized GLSL types (naga's GLSL writer does not rename them).
    "int8_t",
    "uint16_t",
    "int32_t",
    "int64_t",
    "float16_t",
    "float64_t",
    "i8vec2",
    "u64vec4",
    "f16vec3",
    "f32mat2",
    "f64mat3x4",
];

/// One material using every word in every role.
fn material(words: &[&str]) -> String {
    let mut code = String::new();
    for w in words {
        code.push_str(&format!(
            "struct {w} {{\n    {w}: f32,\n}}\n\nfn {w}_f({w}: f32) -> f32 {{\n    var t: {w};\n    t.{w} = {w};\n    return t.{w};\n}}\n\n"
        ));
    }
    code.push_str("fn surface(s: inout Surface) {\n    var total = 0.0;\n");
    for w in words {
        code.push_str(&format!("    let {w}_l = {w}_f(s.alpha);\n    var {w}_v = {w}_l;\n    total += {w}_v;\n"));
    }
    let mut textures = String::new();
    // Textures are globals with the names as written (GL name tables, HLSL and MSL globals).
    for w in words.iter().take(8).chain(&["layout", "sampler2D", "uint64_t", "f16vec3"]) {
        textures.push_str(&format!("[textures.{w}]\ncolor = \"linear\"\n\n"));
        code.push_str(&format!("    total += sample({w}, s.uv).r;\n"));
    }
    code.push_str("    s.albedo = s.albedo * total;\n}\n");
    format!("[material]\nname = \"names\"\nextends = \"weft:standard\"\n\n{textures}[code]\nsurface = '''\n{code}'''\n")
}

#[test]
fn keywords_of_every_target_compiler_are_usable_names() {
    let tmp = tempfile::tempdir().expect("tmp");
    let src = tmp.path().join("src");
    std::fs::create_dir_all(&src).expect("mkdir");
    std::fs::write(src.join("names.toml"), material(GLSLANG_HLSL)).expect("write");
    let out = tmp.path().join("out");
    let options = weft_compiler::Options {
        targets: weft_interface_targets(),
        wgsl_check: weft_compiler::WgslCheck::Reparse,
        ..Default::default()
    };
    weft_compiler::library::build_dir(&src, &out, &options).unwrap_or_else(|f| panic!("{}", f.render()));
    let mut failures = Vec::new();
    let mut checked = 0;
    for f in files_with_suffix(&out, ".hlsl") {
        let path = f.to_string_lossy().to_string();
        let stages: &[(&str, &str)] = if path.ends_with(".vs.hlsl") {
            &[("vert", "main")]
        } else if path.ends_with(".ps.hlsl") {
            &[("frag", "main")]
        } else {
            &[("vert", "vs_main"), ("frag", "fs_main")]
        };
        for (stage, entry) in stages {
            checked += 1;
            if let Err(e) =
                run_tool("glslangValidator", &["-D", "-V", "-S", stage, "-e", entry, &path, "-o", "/dev/null"])
            {
                failures.push(e);
            }
        }
    }
    for suffix in [".vert", ".frag"] {
        for f in files_with_suffix(&out, suffix) {
            checked += 1;
            if let Err(e) = run_tool("glslangValidator", &[&f.to_string_lossy()]) {
                failures.push(e);
            }
        }
    }
    for f in files_with_suffix(&out, ".spv") {
        checked += 1;
        if let Err(e) = run_tool("spirv-val", &["--target-env", "vulkan1.0", &f.to_string_lossy()]) {
            failures.push(e);
        }
    }
    assert!(checked >= 8, "only {checked} files checked");
    assert!(failures.is_empty(), "{} of {checked} refused:\n{}", failures.len(), failures.join("\n"));
    // The manifest keeps the DSL's names: textures as written, also in the GL name tables.
    let manifest =
        weft_interface::read_manifest(&std::fs::read_to_string(out.join("manifest.json")).expect("manifest"))
            .expect("a manifest");
    let m = &manifest.materials[0];
    for t in ["layout", "sampler2D", "uint64_t"] {
        assert!(m.textures.iter().any(|x| x.name == t), "texture {t}");
        let names = m.names_of(&m.variants[0]).expect("GL names");
        assert!(
            names.fragment.samplers.contains_key(t),
            "{t} is not in the GL name table: {:?}",
            names.fragment.samplers
        );
    }
}

/// Every target, `hlsl-direct` included (SPIRV-Cross writes its own names).
fn weft_interface_targets() -> Vec<weft_compiler::Target> {
    let mut t = weft_compiler::Target::ALL.to_vec();
    t.push(weft_compiler::Target::HlslDirect);
    t
}
