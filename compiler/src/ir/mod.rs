//! The naga IR builder: the only place in weft that constructs naga types, expressions
//! and statements. It owns the two classic hazards of hand-built naga IR:
//!
//! - **Emit ranges.** Every non-pre-emitted expression is covered by exactly one
//!   `Statement::Emit` before use; pre-emitted kinds and `CallResult` never are. A
//!   [`naga::proc::Emitter`] runs at all times and is flushed before any statement, any
//!   pre-emitted expression and any change of block.
//! - **Layout.** Struct member offsets, spans and array strides come from
//!   [`naga::proc::Layouter`]: WGSL's natural layout, so the WGSL text (which carries no
//!   explicit offsets) means exactly the IR, and the manifest reports the offsets the GPU
//!   uses. The uniform blocks weft declares satisfy the uniform address space's extra
//!   rules by construction (the validator checks them).

use naga::proc::{Emitter, Layouter};
use naga::{
    AddressSpace, BinaryOperator, Binding, Block, Expression, Function, FunctionArgument, FunctionResult,
    GlobalVariable, Handle, Literal, LocalVariable, MathFunction, Module, ResourceBinding, Scalar, Span, Statement,
    StructMember, Type, TypeInner, UnaryOperator, VectorSize,
};

/// Identifiers that a target's compiler refuses although naga's writer for it leaves them
/// as they are: glslang's HLSL keywords missing from naga's HLSL reserved list, and the
/// explicitly sized types of glslang's GLSL (`uint64_t`, `f16vec3`; see
/// [`is_sized_glsl_type`]), found by compiling every glslang keyword as a DSL name
/// (`tests/names.rs`). Every other keyword of every target naga renames itself (appending `_`).
pub const RESERVED_IN_TARGETS: &[&str] =
    &["layout", "sampler1D", "sampler2D", "sampler3D", "samplerCUBE", "SubpassInput", "SubpassInputMS"];

/// The suffix [`target_name`] gives a reserved name (naga trims a bare `_`).
const RENAMED_SUFFIX: &str = "_weft";

/// Whether some target's compiler refuses `name` and naga does not rename it.
pub fn is_reserved_in_targets(name: &str) -> bool {
    RESERVED_IN_TARGETS.contains(&name) || is_sized_glsl_type(name)
}

/// glslang's sized GLSL types: `int8_t` ... `uint64_t`, `float16_t` ... `float64_t`,
/// `i8vec2` ... `u64vec4`, `f16vec2` ... `f64vec4`, `f16mat2` ... `f64mat4x4`.
fn is_sized_glsl_type(name: &str) -> bool {
    const BITS: [&str; 4] = ["8", "16", "32", "64"];
    let scalar = ["int", "uint", "float"]
        .iter()
        .any(|t| name.strip_prefix(t).and_then(|r| r.strip_suffix("_t")).is_some_and(|bits| BITS.contains(&bits)));
    let dim = |s: &str| matches!(s, "2" | "3" | "4");
    let composite = ["i", "u", "f"].iter().any(|p| {
        let Some(rest) = name.strip_prefix(p) else { return false };
        BITS.iter().any(|bits| {
            let Some(rest) = rest.strip_prefix(bits) else { return false };
            if let Some(n) = rest.strip_prefix("vec") {
                return dim(n);
            }
            match rest.strip_prefix("mat") {
                Some(m) if *p == "f" => dim(m) || m.split_once('x').is_some_and(|(a, b)| dim(a) && dim(b)),
                _ => false,
            }
        })
    });
    scalar || composite
}

/// The name the IR (and so every output) gives the DSL name `name`: itself, or for a name
/// a target refuses, `name_weft`.
pub fn target_name(name: &str) -> String {
    if is_reserved_in_targets(name) {
        format!("{name}{RENAMED_SUFFIX}")
    } else {
        name.to_string()
    }
}

/// glslang's HLSL keywords and reserved words (its `KeywordMap` and `ReservedSet`), with the
/// vector and matrix type names it generates (`float3`, `min16int2x4`).
const GLSLANG_HLSL_KEYWORDS: &[&str] = &[
    "static",
    "const",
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
    "sample",
    "row_major",
    "column_major",
    "packoffset",
    "in",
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
    "bool",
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
    "struct",
    "cbuffer",
    "ConstantBuffer",
    "tbuffer",
    "typedef",
    "this",
    "namespace",
    "true",
    "false",
    "for",
    "do",
    "while",
    "break",
    "continue",
    "if",
    "else",
    "discard",
    "return",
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
];

#[cfg(test)]
mod names_tests {
    use super::*;

    #[test]
    fn reserved_names_are_renamed_and_restored() {
        for name in ["layout", "uint64_t", "f16vec3", "f64mat4x3", "i8vec2", "float16_t"] {
            assert!(is_reserved_in_targets(name), "{name}");
            assert_eq!(dsl_name(&target_name(name)), name);
            assert_ne!(target_name(name), name);
        }
        for name in ["albedo", "uint64", "f16vec5", "i16mat2", "layout_weft", "vec3"] {
            assert!(!is_reserved_in_targets(name), "{name}");
            assert_eq!(target_name(name), name);
        }
        assert!(is_hlsl_keyword("min16int2x4") && is_hlsl_keyword("float3") && is_hlsl_keyword("globallycoherent"));
        assert!(!is_hlsl_keyword("float5") && !is_hlsl_keyword("float3x") && !is_hlsl_keyword("floaty"));
    }
}

/// Whether glslang's HLSL front end reserves `name`.
pub fn is_hlsl_keyword(name: &str) -> bool {
    const SCALARS: &[&str] = &[
        "bool",
        "int",
        "uint",
        "float",
        "double",
        "half",
        "min16float",
        "min10float",
        "min16int",
        "min12int",
        "min16uint",
    ];
    let dims = |s: &str| -> bool {
        let b = s.as_bytes();
        match b {
            [n] => (b'1'..=b'4').contains(n),
            [n, b'x', m] => (b'1'..=b'4').contains(n) && (b'1'..=b'4').contains(m),
            _ => false,
        }
    };
    GLSLANG_HLSL_KEYWORDS.contains(&name)
        || SCALARS.iter().any(|s| name.strip_prefix(s).is_some_and(|rest| !rest.is_empty() && dims(rest)))
}

/// The DSL name of an IR name ([`target_name`] undone).
pub fn dsl_name(name: &str) -> &str {
    match name.strip_suffix(RENAMED_SUFFIX) {
        Some(stem) if is_reserved_in_targets(stem) => stem,
        _ => name,
    }
}

/// Converts a width 2..=4 to naga's vector size.
pub fn vector_size(n: u8) -> VectorSize {
    match n {
        2 => VectorSize::Bi,
        3 => VectorSize::Tri,
        _ => VectorSize::Quad,
    }
}

/// Offsets and size of a struct built by [`ModuleBuilder::struct_type`].
#[derive(Clone, Debug)]
pub struct StructLayout {
    /// (member name, byte offset, byte size)
    pub members: Vec<(String, u32, u32)>,
    pub span: u32,
}

/// An internal error while building IR: a broken invariant of the checked and specialised
/// program, or of this builder. Never the user's fault (the checker reports those); the
/// caller turns it into an internal diagnostic naming the material, variant and function.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum IrError {
    /// naga's layouter refused a type.
    #[error("layout: {0}")]
    Layout(String),
    #[error("array of length 0")]
    ZeroLengthArray,
    /// A DSL type with no naga form reached lowering (void, an abstract literal, an error).
    #[error("type {0} has no naga form")]
    NoNagaForm(String),
    /// A `VertexInput` field that is no engine vertex attribute (the checker refuses those).
    #[error("VertexInput field `{0}` is not a known attribute")]
    UnknownAttribute(String),
    /// A struct the prelude or Standard must declare is missing.
    #[error("the program has no `{0}` struct")]
    MissingStruct(&'static str),
    #[error("local `{0}` used before it was built")]
    LocalBeforeBuilt(String),
    /// Any other broken invariant, named.
    #[error("{0}")]
    Invariant(&'static str),
}

/// Builds one `naga::Module`.
pub struct ModuleBuilder {
    module: Module,
    layouter: Layouter,
}

impl Default for ModuleBuilder {
    fn default() -> Self {
        Self::new()
    }
}

impl ModuleBuilder {
    pub fn new() -> Self {
        ModuleBuilder { module: Module::default(), layouter: Layouter::default() }
    }

    /// The finished module (not yet validated).
    pub fn finish(self) -> Module {
        self.module
    }

    fn intern(&mut self, inner: TypeInner, name: Option<String>) -> Handle<Type> {
        self.module.types.insert(Type { name, inner }, Span::UNDEFINED)
    }

    pub fn scalar(&mut self, s: Scalar) -> Handle<Type> {
        self.intern(TypeInner::Scalar(s), None)
    }

    pub fn vector(&mut self, n: u8, s: Scalar) -> Handle<Type> {
        self.intern(TypeInner::Vector { size: vector_size(n), scalar: s }, None)
    }

    pub fn matrix(&mut self, columns: u8, rows: u8) -> Handle<Type> {
        self.intern(
            TypeInner::Matrix { columns: vector_size(columns), rows: vector_size(rows), scalar: Scalar::F32 },
            None,
        )
    }

    pub fn texture(&mut self, cube: bool) -> Handle<Type> {
        let dim = if cube { naga::ImageDimension::Cube } else { naga::ImageDimension::D2 };
        self.intern(
            TypeInner::Image {
                dim,
                arrayed: false,
                class: naga::ImageClass::Sampled { kind: naga::ScalarKind::Float, multi: false },
            },
            None,
        )
    }

    pub fn sampler(&mut self) -> Handle<Type> {
        self.intern(TypeInner::Sampler { comparison: false }, None)
    }

    pub fn pointer(&mut self, base: Handle<Type>, space: AddressSpace) -> Handle<Type> {
        self.intern(TypeInner::Pointer { base, space }, None)
    }

    fn layout(&mut self, ty: Handle<Type>) -> Result<naga::proc::TypeLayout, IrError> {
        self.layouter.update(self.module.to_ctx()).map_err(|e| IrError::Layout(e.to_string()))?;
        Ok(self.layouter[ty])
    }

    /// Size and alignment (WGSL rules).
    fn size_align(&mut self, ty: Handle<Type>) -> Result<(u32, naga::proc::Alignment), IrError> {
        let l = self.layout(ty)?;
        Ok((l.size, l.alignment))
    }

    /// A fixed-size array with WGSL's stride.
    pub fn array(&mut self, base: Handle<Type>, len: u32) -> Result<Handle<Type>, IrError> {
        let (size, align) = self.size_align(base)?;
        let stride = align.round_up(size);
        let size = naga::ArraySize::Constant(std::num::NonZeroU32::new(len).ok_or(IrError::ZeroLengthArray)?);
        Ok(self.intern(TypeInner::Array { base, size, stride }, None))
    }

    /// A struct with WGSL's natural layout (the layout keeps the DSL's member names; the IR
    /// gets [`target_name`]s). The bindings are for entry-point IO structs.
    pub fn struct_type(
        &mut self,
        name: &str,
        members: &[(String, Handle<Type>, Option<Binding>)],
    ) -> Result<(Handle<Type>, StructLayout), IrError> {
        let mut offset = 0u32;
        let mut max_align = naga::proc::Alignment::ONE;
        let mut out = Vec::new();
        let mut layout = Vec::new();
        for (n, ty, binding) in members {
            let (size, align) = self.size_align(*ty)?;
            offset = align.round_up(offset);
            max_align = max_align.max(align);
            out.push(StructMember { name: Some(target_name(n)), ty: *ty, binding: binding.clone(), offset });
            layout.push((n.clone(), offset, size));
            offset += size;
        }
        let span = max_align.round_up(offset);
        let ty = self.intern(TypeInner::Struct { members: out, span }, Some(target_name(name)));
        Ok((ty, StructLayout { members: layout, span }))
    }

    pub fn global(
        &mut self,
        name: &str,
        space: AddressSpace,
        binding: Option<(u32, u32)>,
        ty: Handle<Type>,
    ) -> Handle<GlobalVariable> {
        self.module.global_variables.append(
            GlobalVariable {
                name: Some(target_name(name)),
                space,
                binding: binding.map(|(group, binding)| ResourceBinding { group, binding }),
                ty,
                init: None,
                memory_decorations: Default::default(),
            },
            Span::UNDEFINED,
        )
    }

    /// Gives global `g` the constant initialiser `value`.
    pub fn init_global(&mut self, g: Handle<GlobalVariable>, value: Literal) {
        let init = self.module.global_expressions.append(Expression::Literal(value), Span::UNDEFINED);
        self.module.global_variables[g].init = Some(init);
    }

    /// Appends a finished function; callees must be added before their callers.
    pub fn add_function(&mut self, f: Function, span: Span) -> Handle<naga::Function> {
        self.module.functions.append(f, span)
    }

    pub fn add_entry_point(&mut self, name: &str, stage: naga::ShaderStage, function: Function) {
        self.module.entry_points.push(naga::EntryPoint {
            name: name.to_string(),
            stage,
            early_depth_test: None,
            workgroup_size: [0; 3],
            workgroup_size_overrides: None,
            function,
            mesh_info: None,
            task_payload: None,
            incoming_ray_payload: None,
        });
    }

    /// The layout of a struct type made by [`Self::struct_type`].
    pub fn struct_layout(&mut self, ty: Handle<Type>) -> Option<StructLayout> {
        let TypeInner::Struct { members, span } = &self.module.types[ty].inner else {
            return None;
        };
        let (members, span) = (members.clone(), *span);
        let mut out = Vec::new();
        for mem in members {
            let size = self.layout(mem.ty).ok()?.size;
            out.push((mem.name.unwrap_or_default(), mem.offset, size));
        }
        Some(StructLayout { members: out, span })
    }
}

/// Builds one function's expressions and statements, keeping emit ranges right. It holds
/// no borrow of the [`ModuleBuilder`] (the calls that look at a type take it): a lowering
/// creates types and globals as it meets them while the body is open, and adds the finished
/// function with [`ModuleBuilder::add_function`].
pub struct FnBuilder {
    func: Function,
    emitter: Emitter,
    /// Open blocks; the last receives statements.
    blocks: Vec<Block>,
    /// Nesting depth of each expression as the text back ends will write it, by handle
    /// index (see [`BAKE_DEPTH`]).
    depths: Vec<u16>,
}

/// Expressions nested this deep are given a name, so every back end writes them as a
/// `let` (a local) and the text stays shallow. Two limits meet here: WGSL front ends stop
/// at a fixed nesting (naga's at 200 levels of expressions and statements together), and
/// naga's text writers recurse once per level with large frames (its GLSL writer about
/// 40 KiB each, measured: 48 levels overflowed a 2 MiB rayon worker stack).
pub const BAKE_DEPTH: u16 = 24;

/// Calls `f` on each operand of `e` whose nesting adds to its own in the written text.
fn for_each_operand(e: &Expression, mut f: impl FnMut(Handle<Expression>)) {
    use naga::SampleLevel;
    match e {
        Expression::Compose { components, .. } => components.iter().copied().for_each(f),
        Expression::Access { base, index } => {
            f(*base);
            f(*index);
        }
        Expression::Binary { left, right, .. } => {
            f(*left);
            f(*right);
        }
        Expression::AccessIndex { base: x, .. }
        | Expression::Splat { value: x, .. }
        | Expression::Swizzle { vector: x, .. }
        | Expression::Load { pointer: x }
        | Expression::Unary { expr: x, .. }
        | Expression::Derivative { expr: x, .. }
        | Expression::Relational { argument: x, .. }
        | Expression::As { expr: x, .. } => f(*x),
        Expression::Select { condition, accept, reject } => {
            f(*condition);
            f(*accept);
            f(*reject);
        }
        Expression::Math { arg, arg1, arg2, arg3, .. } => {
            f(*arg);
            [*arg1, *arg2, *arg3].into_iter().flatten().for_each(f);
        }
        Expression::ImageSample { coordinate, level, .. } => {
            f(*coordinate);
            match level {
                SampleLevel::Exact(h) | SampleLevel::Bias(h) => f(*h),
                SampleLevel::Gradient { x, y } => {
                    f(*x);
                    f(*y);
                }
                _ => {}
            }
        }
        _ => {}
    }
}

impl FnBuilder {
    /// Starts the body of the function `name`.
    pub fn new(name: &str) -> FnBuilder {
        let func = Function { name: Some(target_name(name)), ..Function::default() };
        let mut emitter = Emitter::default();
        emitter.start(&func.expressions);
        FnBuilder { func, emitter, blocks: vec![Block::new()], depths: Vec::new() }
    }

    fn flush(&mut self) {
        if let Some((stmt, span)) = self.emitter.finish(&self.func.expressions) {
            self.blocks.last_mut().expect("open block").push(stmt, span);
        }
    }

    fn restart(&mut self) {
        self.emitter.start(&self.func.expressions);
    }

    /// Appends an expression, emitted or pre-emitted as naga requires. One nested
    /// [`BAKE_DEPTH`] deep is named, so the back ends write it as a local.
    fn expr(&mut self, e: Expression, span: Span) -> Handle<Expression> {
        let mut deepest = 0;
        for_each_operand(&e, |h| deepest = deepest.max(self.depths.get(h.index()).copied().unwrap_or(0)));
        let depth = 1 + deepest;
        let h = if e.needs_pre_emit() {
            self.flush();
            let h = self.func.expressions.append(e, span);
            self.restart();
            h
        } else {
            self.func.expressions.append(e, span)
        };
        // Values only: a pointer (a local or an access into one) cannot be a `let` in GLSL.
        let value = !matches!(
            self.func.expressions[h],
            Expression::Access { .. } | Expression::AccessIndex { .. } | Expression::LocalVariable(_)
        );
        let depth = if depth >= BAKE_DEPTH && value && !self.func.named_expressions.contains_key(&h) {
            self.func.named_expressions.insert(h, "deep".to_string());
            0
        } else {
            depth
        };
        self.depths.resize(h.index() + 1, 0);
        self.depths[h.index()] = depth;
        h
    }

    /// Pushes a statement after emitting everything it may use.
    pub fn stmt(&mut self, s: Statement, span: Span) {
        self.flush();
        self.blocks.last_mut().expect("open block").push(s, span);
        self.restart();
    }

    pub fn add_argument(&mut self, name: &str, ty: Handle<Type>, binding: Option<Binding>) -> u32 {
        self.func.arguments.push(FunctionArgument { name: Some(target_name(name)), ty, binding });
        self.func.arguments.len() as u32 - 1
    }

    pub fn set_result(&mut self, ty: Handle<Type>, binding: Option<Binding>) {
        self.func.result = Some(FunctionResult { ty, binding });
    }

    pub fn argument(&mut self, index: u32, span: Span) -> Handle<Expression> {
        self.expr(Expression::FunctionArgument(index), span)
    }

    /// A local variable of `ty` (a type of `mb`, the module the function goes into).
    pub fn local(&mut self, mb: &ModuleBuilder, name: &str, ty: Handle<Type>, span: Span) -> Handle<Expression> {
        // An array gets an explicit constant zero initialiser: without one naga's HLSL writer
        // zero-fills it with the cast `(T[N])0`, which HLSL compilers other than DXC refuse.
        let init = match mb.module.types[ty].inner {
            naga::TypeInner::Array { base, size: naga::ArraySize::Constant(n), .. } => {
                self.flush();
                let element = self.func.expressions.append(Expression::ZeroValue(base), span);
                let components = vec![element; n.get() as usize];
                let h = self.func.expressions.append(Expression::Compose { ty, components }, span);
                self.restart();
                Some(h)
            }
            _ => None,
        };
        let lv = self.func.local_variables.append(LocalVariable { name: Some(target_name(name)), ty, init }, span);
        self.expr(Expression::LocalVariable(lv), span)
    }

    pub fn global(&mut self, g: Handle<GlobalVariable>, span: Span) -> Handle<Expression> {
        self.expr(Expression::GlobalVariable(g), span)
    }

    /// Gives an expression a name in the output (from a `let`).
    pub fn name(&mut self, h: Handle<Expression>, name: &str) {
        if !self.func.expressions[h].needs_pre_emit() && !self.func.named_expressions.contains_key(&h) {
            self.func.named_expressions.insert(h, target_name(name));
            // Written as its name from here on.
            if let Some(d) = self.depths.get_mut(h.index()) {
                *d = 0;
            }
        }
    }

    pub fn literal(&mut self, l: Literal, span: Span) -> Handle<Expression> {
        self.expr(Expression::Literal(l), span)
    }

    /// The zero value of `ty`. An array is built from zero elements: naga writes an array's
    /// `ZeroValue` as the HLSL cast `(T[N])0`, which HLSL compilers other than DXC (glslang's
    /// HLSL front end) refuse.
    pub fn zero(&mut self, mb: &ModuleBuilder, ty: Handle<Type>, span: Span) -> Handle<Expression> {
        if let naga::TypeInner::Array { base, size: naga::ArraySize::Constant(n), .. } = mb.module.types[ty].inner {
            let element = self.zero(mb, base, span);
            return self.expr(Expression::Compose { ty, components: vec![element; n.get() as usize] }, span);
        }
        self.expr(Expression::ZeroValue(ty), span)
    }

    pub fn load(&mut self, pointer: Handle<Expression>, span: Span) -> Handle<Expression> {
        self.expr(Expression::Load { pointer }, span)
    }

    pub fn store(&mut self, pointer: Handle<Expression>, value: Handle<Expression>, span: Span) {
        self.stmt(Statement::Store { pointer, value }, span);
    }

    pub fn access_index(&mut self, base: Handle<Expression>, index: u32, span: Span) -> Handle<Expression> {
        self.expr(Expression::AccessIndex { base, index }, span)
    }

    pub fn access(&mut self, base: Handle<Expression>, index: Handle<Expression>, span: Span) -> Handle<Expression> {
        self.expr(Expression::Access { base, index }, span)
    }

    pub fn compose(&mut self, ty: Handle<Type>, components: Vec<Handle<Expression>>, span: Span) -> Handle<Expression> {
        self.expr(Expression::Compose { ty, components }, span)
    }

    /// A vector from `components` (scalars and vectors), with the parts that are vectors of
    /// literals spliced in as their literals: `vec3(vec2(7u, 19u), 9u)` is built as
    /// `vec3(7u, 19u, 9u)`. The value is the same; naga 30's constant evaluator, which the
    /// WGSL rules replay ([`crate::emit::wgsl_rules`]), miscounts or panics on a constant
    /// vector nested in another (in `select`).
    pub fn compose_vector(
        &mut self,
        ty: Handle<Type>,
        components: Vec<Handle<Expression>>,
        span: Span,
    ) -> Handle<Expression> {
        let literal = |e: &Expression| matches!(e, Expression::Literal(_));
        let mut flat = Vec::with_capacity(components.len());
        for c in components {
            match &self.func.expressions[c] {
                Expression::Compose { components: inner, .. }
                    if inner.iter().all(|i| literal(&self.func.expressions[*i])) =>
                {
                    flat.extend(inner.iter().copied())
                }
                Expression::Splat { size, value } if literal(&self.func.expressions[*value]) => {
                    flat.extend(std::iter::repeat_n(*value, *size as usize))
                }
                _ => flat.push(c),
            }
        }
        self.compose(ty, flat, span)
    }

    /// The literal `h` is (a literal, or a literal splatted), if it is one.
    pub fn literal_of(&self, h: Handle<Expression>) -> Option<Literal> {
        match &self.func.expressions[h] {
            Expression::Literal(l) => Some(*l),
            Expression::Splat { value, .. } => match &self.func.expressions[*value] {
                Expression::Literal(l) => Some(*l),
                _ => None,
            },
            _ => None,
        }
    }

    pub fn splat(&mut self, n: u8, value: Handle<Expression>, span: Span) -> Handle<Expression> {
        self.expr(Expression::Splat { size: vector_size(n), value }, span)
    }

    pub fn swizzle(&mut self, vector: Handle<Expression>, comps: &[u8], span: Span) -> Handle<Expression> {
        let mut pattern = [naga::SwizzleComponent::X; 4];
        for (i, c) in comps.iter().enumerate() {
            pattern[i] = match c {
                0 => naga::SwizzleComponent::X,
                1 => naga::SwizzleComponent::Y,
                2 => naga::SwizzleComponent::Z,
                _ => naga::SwizzleComponent::W,
            };
        }
        self.expr(Expression::Swizzle { size: vector_size(comps.len() as u8), vector, pattern }, span)
    }

    pub fn unary(&mut self, op: UnaryOperator, expr: Handle<Expression>, span: Span) -> Handle<Expression> {
        self.expr(Expression::Unary { op, expr }, span)
    }

    pub fn binary(
        &mut self,
        op: BinaryOperator,
        left: Handle<Expression>,
        right: Handle<Expression>,
        span: Span,
    ) -> Handle<Expression> {
        self.expr(Expression::Binary { op, left, right }, span)
    }

    pub fn select(
        &mut self,
        condition: Handle<Expression>,
        accept: Handle<Expression>,
        reject: Handle<Expression>,
        span: Span,
    ) -> Handle<Expression> {
        self.expr(Expression::Select { condition, accept, reject }, span)
    }

    pub fn math(&mut self, fun: MathFunction, args: &[Handle<Expression>], span: Span) -> Handle<Expression> {
        self.expr(
            Expression::Math {
                fun,
                arg: args[0],
                arg1: args.get(1).copied(),
                arg2: args.get(2).copied(),
                arg3: args.get(3).copied(),
            },
            span,
        )
    }

    pub fn relational(
        &mut self,
        fun: naga::RelationalFunction,
        argument: Handle<Expression>,
        span: Span,
    ) -> Handle<Expression> {
        self.expr(Expression::Relational { fun, argument }, span)
    }

    pub fn derivative(
        &mut self,
        axis: naga::DerivativeAxis,
        expr: Handle<Expression>,
        span: Span,
    ) -> Handle<Expression> {
        self.expr(Expression::Derivative { axis, ctrl: naga::DerivativeControl::None, expr }, span)
    }

    /// Numeric conversion (`convert = Some(4)`) or bit reinterpretation (`None`).
    pub fn cast(
        &mut self,
        expr: Handle<Expression>,
        kind: naga::ScalarKind,
        convert: Option<u8>,
        span: Span,
    ) -> Handle<Expression> {
        self.expr(Expression::As { expr, kind, convert }, span)
    }

    pub fn sample(
        &mut self,
        image: Handle<Expression>,
        sampler: Handle<Expression>,
        coordinate: Handle<Expression>,
        level: naga::SampleLevel,
        span: Span,
    ) -> Handle<Expression> {
        self.expr(
            Expression::ImageSample {
                image,
                sampler,
                gather: None,
                coordinate,
                array_index: None,
                offset: None,
                level,
                depth_ref: None,
                clamp_to_edge: false,
            },
            span,
        )
    }

    pub fn image_size(&mut self, image: Handle<Expression>, span: Span) -> Handle<Expression> {
        self.expr(Expression::ImageQuery { image, query: naga::ImageQuery::Size { level: None } }, span)
    }

    /// Calls `function`; returns its result expression when it has one.
    pub fn call(
        &mut self,
        function: Handle<Function>,
        arguments: Vec<Handle<Expression>>,
        has_result: bool,
        span: Span,
    ) -> Option<Handle<Expression>> {
        self.flush();
        let result = has_result.then(|| self.func.expressions.append(Expression::CallResult(function), span));
        self.blocks.last_mut().expect("open block").push(Statement::Call { function, arguments, result }, span);
        self.restart();
        result
    }

    /// Opens a nested block (an `if` arm or a loop body).
    pub fn begin_block(&mut self) {
        self.flush();
        self.blocks.push(Block::new());
        self.restart();
    }

    /// Closes the innermost block and returns it.
    pub fn end_block(&mut self) -> Block {
        self.flush();
        let b = self.blocks.pop().expect("open block");
        self.restart();
        b
    }

    pub fn push_if(&mut self, condition: Handle<Expression>, accept: Block, reject: Block, span: Span) {
        self.stmt(Statement::If { condition, accept, reject }, span);
    }

    pub fn push_loop(&mut self, body: Block, continuing: Block, span: Span) {
        self.stmt(Statement::Loop { body, continuing, break_if: None }, span);
    }

    pub fn push_return(&mut self, value: Option<Handle<Expression>>, span: Span) {
        self.stmt(Statement::Return { value }, span);
    }

    pub fn push_break(&mut self, span: Span) {
        self.stmt(Statement::Break, span);
    }

    pub fn push_continue(&mut self, span: Span) {
        self.stmt(Statement::Continue, span);
    }

    pub fn push_kill(&mut self, span: Span) {
        self.stmt(Statement::Kill, span);
    }

    /// Whether the current block already ends in a terminator.
    pub fn terminated(&self) -> bool {
        self.blocks.last().and_then(|b| b.last()).is_some_and(|s| {
            matches!(s, Statement::Return { .. } | Statement::Kill | Statement::Break | Statement::Continue)
        })
    }

    /// Whether the current block ends in `discard` (`Kill`).
    pub fn ends_in_kill(&self) -> bool {
        self.blocks.last().and_then(|b| b.last()).is_some_and(|s| matches!(s, Statement::Kill))
    }

    /// Closes the body and returns the function, ensuring it ends in a return.
    pub fn finish(mut self) -> Function {
        self.flush();
        let body = self.blocks.pop().unwrap_or_default();
        let mut f = self.func;
        f.body = body;
        if f.result.is_none() {
            naga::proc::ensure_block_returns(&mut f.body);
        }
        f
    }
}
