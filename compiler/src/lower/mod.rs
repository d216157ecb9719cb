//! Lowering: one [`Specialized`] variant of a checked program -> one `naga::Module`.
//!
//! Static features are already folded ([`crate::specialize`]): lowering builds every branch
//! it is given, and only the functions the variant reaches. All naga construction goes
//! through [`crate::ir`].

use crate::check::typed::*;
use crate::dsl::ast::{BinOp, UnOp};
use crate::ir::{FnBuilder, IrError, ModuleBuilder};
use crate::material::{FeatureMode, Material, ParamType, TextureDimension};
use crate::specialize::Specialized;
use naga::{AddressSpace, BinaryOperator as B, Binding, Handle};
// Lowering hashes types and keys many times per expression: FxHash, not SipHash (no
// untrusted-key concerns here; naga makes the same choice).
use rustc_hash::FxHashMap as HashMap;

use crate::abi::{
    declare_material_block, declare_type, io_binding, material_block_members, TextureSlot, ENVIRONMENT_BINDING,
    ENVIRONMENT_SAMPLER_BINDING, GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL, UNIFORM_BINDING,
};
pub use crate::abi::{FS_ENTRY, VS_ENTRY};

/// Which resources a variant's module uses.
#[derive(Clone, Debug, Default)]
pub struct Usage {
    pub frame: bool,
    pub draw: bool,
    pub environment: bool,
    pub material_block: bool,
    /// Indices of the material textures sampled.
    pub textures: Vec<usize>,
    /// Names of the functions emitted, in order.
    pub functions: Vec<String>,
    /// Whether the fragment stage writes a sample mask (`sample_mask`).
    pub sample_mask: bool,
}

/// How `sample_mask(mask)` lowers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SampleMaskLowering {
    /// The fragment entry point returns the mask as `@builtin(sample_mask)` beside its
    /// colour (WGSL, SPIR-V, GLSL 4.50, HLSL `SV_Coverage`, MSL `[[sample_mask]]`).
    #[default]
    Output,
    /// The call discards the fragment where bit 0 of the mask is clear: the mask's meaning
    /// at one sample, for a target without a sample mask (GLSL ES 3.00).
    DiscardWhereSampleZeroIsClear,
}

/// Lowering failed: an internal error (the checker accepted the program), in `function`.
#[derive(Debug)]
pub struct LowerError {
    /// The DSL function (or "entry points") it arose in.
    pub function: String,
    /// What went wrong.
    pub error: IrError,
}

impl std::fmt::Display for LowerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "lowering `{}`: {}", self.function, self.error)
    }
}

/// Lowers one specialised variant (the specialisation stage's output) to a naga module.
pub fn lower(m: &Material, program: &Program, spec: &Specialized<'_>) -> Result<(naga::Module, Usage), LowerError> {
    lower_with(m, program, spec, SampleMaskLowering::Output)
}

/// [`lower`] with `sample_mask` lowered as `mask_lowering` says.
pub fn lower_with(
    m: &Material,
    program: &Program,
    spec: &Specialized<'_>,
    mask_lowering: SampleMaskLowering,
) -> Result<(naga::Module, Usage), LowerError> {
    let mut lw = Lowerer::new(m, program, spec, mask_lowering);
    for &f in &spec.order {
        lw.lower_function(f).map_err(|error| LowerError { function: program.functions[f].name.clone(), error })?;
    }
    lw.entry_points(spec.vertex, spec.fragment)
        .map_err(|error| LowerError { function: "entry points".to_string(), error })?;
    let usage = lw.usage;
    Ok((lw.mb.finish(), usage))
}

#[derive(Clone, Copy, Hash, PartialEq, Eq)]
enum GlobalKey {
    Frame,
    Draw,
    EnvTexture,
    EnvSampler,
    MaterialBlock,
    Texture(usize),
    Sampler(usize),
    /// The fragment's sample mask, a private `u32` (all ones until `sample_mask` writes it).
    SampleMask,
}

struct Lowerer<'a> {
    m: &'a Material,
    p: &'a Program,
    spec: &'a Specialized<'a>,
    mb: ModuleBuilder,
    types: HashMap<Ty, Handle<naga::Type>>,
    /// Scalars and vectors, most expressions' types, by [`small_type_slot`] (no hashing).
    small_types: [Option<Handle<naga::Type>>; 16],
    fns: HashMap<usize, Handle<naga::Function>>,
    globals: HashMap<GlobalKey, Handle<naga::GlobalVariable>>,
    usage: Usage,
    mask_lowering: SampleMaskLowering,
}

type R<T> = Result<T, IrError>;

/// A scalar's or vector's index into [`Lowerer::small_types`]: 4 scalars x sizes 1..=4.
fn small_type_slot(t: &Ty) -> Option<usize> {
    let (size, scalar) = match *t {
        Ty::Scalar(s) => (1, s),
        Ty::Vector(n @ 2..=4, s) => (n as usize, s),
        _ => return None,
    };
    Some((size - 1) * 4 + scalar as usize)
}

impl<'a> Lowerer<'a> {
    fn new(m: &'a Material, p: &'a Program, spec: &'a Specialized<'a>, mask_lowering: SampleMaskLowering) -> Self {
        Lowerer {
            m,
            p,
            spec,
            mb: ModuleBuilder::new(),
            types: HashMap::default(),
            small_types: [None; 16],
            fns: HashMap::default(),
            globals: HashMap::default(),
            usage: Usage::default(),
            mask_lowering,
        }
    }

    // ---- types and globals --------------------------------------------------------

    fn ty(&mut self, t: &Ty) -> R<Handle<naga::Type>> {
        let slot = small_type_slot(t);
        if let Some(h) = slot.and_then(|i| self.small_types[i]) {
            return Ok(h);
        }
        if let Some(h) = self.types.get(t) {
            return Ok(*h);
        }
        let h = declare_type(&mut self.mb, self.p, t, &io_binding)?;
        match slot {
            Some(i) => self.small_types[i] = Some(h),
            None => {
                self.types.insert(t.clone(), h);
            }
        }
        Ok(h)
    }

    fn global(&mut self, k: GlobalKey) -> R<Handle<naga::GlobalVariable>> {
        if let Some(g) = self.globals.get(&k) {
            return Ok(*g);
        }
        let uniform = AddressSpace::Uniform;
        let handle = AddressSpace::Handle;
        let g = match k {
            GlobalKey::Frame | GlobalKey::Draw => {
                let (global, group) = if k == GlobalKey::Frame {
                    (EngineGlobal::Frame, GROUP_FRAME)
                } else {
                    (EngineGlobal::Draw, GROUP_DRAW)
                };
                let (name, sname) =
                    (global.name(), global.struct_name().ok_or(IrError::Invariant("a uniform global"))?);
                let id = self.p.struct_id(sname).ok_or(IrError::MissingStruct(sname))?;
                let ty = self.ty(&Ty::Struct(id))?;
                if k == GlobalKey::Frame {
                    self.usage.frame = true;
                } else {
                    self.usage.draw = true;
                }
                self.mb.global(name, uniform, Some((group, UNIFORM_BINDING)), ty)
            }
            GlobalKey::EnvTexture => {
                self.usage.environment = true;
                let ty = self.mb.texture(false);
                self.mb.global("environment", handle, Some((GROUP_FRAME, ENVIRONMENT_BINDING)), ty)
            }
            GlobalKey::EnvSampler => {
                let ty = self.mb.sampler();
                self.mb.global("environment_sampler", handle, Some((GROUP_FRAME, ENVIRONMENT_SAMPLER_BINDING)), ty)
            }
            GlobalKey::MaterialBlock => {
                self.usage.material_block = true;
                let (ty, _) = declare_material_block(&mut self.mb, self.m)?
                    .ok_or(IrError::Invariant("material has no uniform block"))?;
                self.mb.global("material", uniform, Some((GROUP_MATERIAL, UNIFORM_BINDING)), ty)
            }
            GlobalKey::Texture(i) => {
                if !self.usage.textures.contains(&i) {
                    self.usage.textures.push(i);
                    self.usage.textures.sort_unstable();
                }
                let t = &self.m.textures[i];
                let ty = self.mb.texture(t.dim == TextureDimension::Cube);
                let name = t.name.clone();
                self.mb.global(&name, handle, Some((GROUP_MATERIAL, TextureSlot::of(i).binding)), ty)
            }
            GlobalKey::Sampler(i) => {
                let ty = self.mb.sampler();
                let name = format!("{}_sampler", self.m.textures[i].name);
                self.mb.global(&name, handle, Some((GROUP_MATERIAL, TextureSlot::of(i).sampler_binding)), ty)
            }
            GlobalKey::SampleMask => {
                self.usage.sample_mask = true;
                let ty = self.mb.scalar(naga::Scalar::U32);
                let g = self.mb.global("sample_mask", AddressSpace::Private, None, ty);
                self.mb.init_global(g, naga::Literal::U32(u32::MAX));
                g
            }
        };
        self.globals.insert(k, g);
        Ok(g)
    }

    // ---- functions ----------------------------------------------------------------

    fn lower_function(&mut self, fi: usize) -> R<()> {
        let spec = self.spec;
        let f = spec.function(fi).ok_or(IrError::Invariant("an unreachable function was lowered"))?;
        let mut param_tys = Vec::new();
        for p in &f.params {
            let t = self.ty(&p.ty)?;
            param_tys.push(if p.inout { self.mb.pointer(t, AddressSpace::Function) } else { t });
        }
        let ret = if f.ret == Ty::Void { None } else { Some(self.ty(&f.ret)?) };
        let mut local_tys = Vec::new();
        for l in &f.locals {
            local_tys.push(if l.ty.is_error() { None } else { Some(self.ty(&l.ty)?) });
        }
        let mut fb = FnBuilder::new(&f.name);
        for (p, t) in f.params.iter().zip(&param_tys) {
            fb.add_argument(&p.name, *t, None);
        }
        if let Some(r) = ret {
            fb.set_result(r, None);
        }
        let mut b = Body { lw: self, fb, f, locals: vec![None; f.locals.len()], local_tys };
        b.block(&f.body)?;
        // Every path returns or discards (checked). A body that falls off the end, or ends
        // in `discard`, still gets a return: GLSL and HLSL compilers refuse a value function
        // whose text does not end in one (`discard` does not end a function for them).
        if let (Some(r), false) = (ret, b.fb.terminated() && !b.fb.ends_in_kill()) {
            let z = b.fb.zero(&b.lw.mb, r, naga::Span::UNDEFINED);
            b.fb.push_return(Some(z), naga::Span::UNDEFINED);
        }
        let func = b.fb.finish();
        let handle = self.mb.add_function(func, f.span.to_naga());
        self.fns.insert(fi, handle);
        self.usage.functions.push(f.name.clone());
        Ok(())
    }

    fn entry_points(&mut self, vs: usize, fs: usize) -> R<()> {
        let vin = self.p.struct_id("VertexInput").ok_or(IrError::MissingStruct("VertexInput"))?;
        let vout = self.p.struct_id("Varyings").ok_or(IrError::MissingStruct("Varyings"))?;
        let vin_ty = self.ty(&Ty::Struct(vin))?;
        let vout_ty = self.ty(&Ty::Struct(vout))?;
        let vec4 = self.ty(&Ty::vec(4))?;
        let vs_fn = *self.fns.get(&vs).ok_or(IrError::Invariant("vertex_main not lowered"))?;
        let fs_fn = *self.fns.get(&fs).ok_or(IrError::Invariant("fragment_main not lowered"))?;
        let color = Binding::Location {
            location: 0,
            interpolation: None,
            sampling: None,
            blend_src: None,
            per_primitive: false,
        };
        let mask = self.globals.get(&GlobalKey::SampleMask).copied();
        // With a sample mask, the fragment returns `FragmentOutput { color, sample_mask }`.
        let fs_output = match mask {
            None => (vec4, Some(color)),
            Some(_) => {
                let u32_ty = self.mb.scalar(naga::Scalar::U32);
                let members = [
                    ("color".to_string(), vec4, Some(color)),
                    ("sample_mask".to_string(), u32_ty, Some(Binding::BuiltIn(naga::BuiltIn::SampleMask))),
                ];
                (self.mb.struct_type("FragmentOutput", &members)?.0, None)
            }
        };
        let stages = [
            (VS_ENTRY, naga::ShaderStage::Vertex, vin_ty, (vout_ty, None), vs_fn, None),
            (FS_ENTRY, naga::ShaderStage::Fragment, vout_ty, fs_output, fs_fn, mask),
        ];
        for (name, stage, input, (output, out_binding), callee, mask) in stages {
            let span = naga::Span::UNDEFINED;
            let mut fb = FnBuilder::new(name);
            fb.add_argument("input", input, None);
            fb.set_result(output, out_binding);
            let arg = fb.argument(0, span);
            let mut r = fb.call(callee, vec![arg], true, span);
            if let (Some(g), Some(c)) = (mask, r) {
                let pointer = fb.global(g, span);
                let m = fb.load(pointer, span);
                r = Some(fb.compose(output, vec![c, m], span));
            }
            fb.push_return(r, span);
            let f = fb.finish();
            self.mb.add_entry_point(name, stage, f);
        }
        Ok(())
    }
}

/// How a local is reached: a `let` value or a `var` pointer.
#[derive(Clone, Copy)]
enum Slot {
    Value(Handle<naga::Expression>),
    Pointer(Handle<naga::Expression>),
}

fn lit_ty(l: Literal) -> Ty {
    match l {
        Literal::F32(_) => Ty::F32,
        Literal::I32(_) => Ty::I32,
        Literal::U32(_) => Ty::U32,
        Literal::Bool(_) => Ty::BOOL,
    }
}

fn scalar_kind(s: Scalar) -> naga::ScalarKind {
    match s {
        Scalar::F32 => naga::ScalarKind::Float,
        Scalar::I32 => naga::ScalarKind::Sint,
        Scalar::U32 => naga::ScalarKind::Uint,
        Scalar::Bool => naga::ScalarKind::Bool,
    }
}

/// One function body as it is lowered: the builder, and the module's types and globals,
/// created as the walk reaches the expressions that need them.
struct Body<'l, 'a> {
    lw: &'l mut Lowerer<'a>,
    fb: FnBuilder,
    f: &'a Function,
    locals: Vec<Option<Slot>>,
    local_tys: Vec<Option<Handle<naga::Type>>>,
}

type H = Handle<naga::Expression>;

impl Body<'_, '_> {
    fn ty(&mut self, t: &Ty) -> R<Handle<naga::Type>> {
        self.lw.ty(t)
    }

    fn global(&mut self, k: GlobalKey, span: naga::Span) -> R<H> {
        let g = self.lw.global(k)?;
        Ok(self.fb.global(g, span))
    }

    /// Declares what `e` itself needs, as the walk reaches it (before its operands, so the
    /// module's types and globals come in source order): its type, and the globals it names.
    /// The material block brings `u32`, the type its bool and feature tests compare in.
    fn declare(&mut self, e: &Expr) -> R<()> {
        if !matches!(e.ty, Ty::Void | Ty::Texture2d | Ty::TextureCube | Ty::Error) && !e.ty.is_abstract() {
            self.lw.ty(&e.ty)?;
        }
        let keys: &[GlobalKey] = match &e.kind {
            ExprKind::Param(_) => &[GlobalKey::MaterialBlock],
            ExprKind::FeatureIs { feature, .. } if self.lw.m.features[*feature].mode == FeatureMode::Dynamic => {
                &[GlobalKey::MaterialBlock]
            }
            ExprKind::Texture(i) => &[GlobalKey::Texture(*i), GlobalKey::Sampler(*i)],
            ExprKind::Engine(EngineGlobal::Environment) => &[GlobalKey::EnvTexture, GlobalKey::EnvSampler],
            ExprKind::Engine(EngineGlobal::Frame) => &[GlobalKey::Frame],
            ExprKind::Engine(EngineGlobal::Draw) => &[GlobalKey::Draw],
            _ => &[],
        };
        for &k in keys {
            self.lw.global(k)?;
        }
        if keys == [GlobalKey::MaterialBlock] {
            self.lw.ty(&Ty::U32)?;
        }
        Ok(())
    }

    /// Lowers statements; stops after a terminator (the rest is unreachable).
    fn block(&mut self, stmts: &[Stmt]) -> R<()> {
        for s in stmts {
            if self.fb.terminated() {
                break;
            }
            self.stmt(s)?;
        }
        Ok(())
    }

    fn nested(&mut self, stmts: &[Stmt]) -> R<naga::Block> {
        self.fb.begin_block();
        self.block(stmts)?;
        Ok(self.fb.end_block())
    }

    fn stmt(&mut self, s: &Stmt) -> R<()> {
        let span = s.span.to_naga();
        match &s.kind {
            StmtKind::Let(id, e) => {
                let h = self.expr(e)?;
                self.fb.name(h, &self.f.locals[*id].name);
                self.locals[*id] = Some(Slot::Value(h));
            }
            StmtKind::Var(id, init) => {
                let ty = self.local_tys[*id].ok_or(IrError::Invariant("untyped local"))?;
                let name = self.f.locals[*id].name.clone();
                let ptr = self.fb.local(&self.lw.mb, &name, ty, span);
                if let Some(e) = init {
                    let v = self.expr(e)?;
                    self.fb.store(ptr, v, span);
                } else {
                    let z = self.fb.zero(&self.lw.mb, ty, span);
                    self.fb.store(ptr, z, span);
                }
                self.locals[*id] = Some(Slot::Pointer(ptr));
            }
            StmtKind::Assign { place, op, value } => {
                let ptr = self.place(place)?.ok_or(IrError::Invariant("assignment target is not a place"))?;
                let v = self.expr(value)?;
                let v = match op {
                    None => v,
                    Some(op) => {
                        let cur = self.fb.load(ptr, span);
                        self.binary_values(*op, cur, &place.ty, v, &value.ty, &place.ty, span)?
                    }
                };
                self.fb.store(ptr, v, span);
            }
            StmtKind::If { cond, then, otherwise } => {
                let c = self.expr(cond)?;
                let a = self.nested(then)?;
                let b = self.nested(otherwise)?;
                self.fb.push_if(c, a, b, span);
            }
            StmtKind::For { var, from, to, body } => self.for_loop(*var, *from, *to, body, span)?,
            StmtKind::Return(v) => {
                let h = match v {
                    Some(e) => Some(self.expr(e)?),
                    None => None,
                };
                self.fb.push_return(h, span);
            }
            StmtKind::Break => self.fb.push_break(span),
            StmtKind::Continue => self.fb.push_continue(span),
            StmtKind::Discard => self.fb.push_kill(span),
            StmtKind::Expr(e) => {
                self.expr_maybe_void(e)?;
            }
            StmtKind::Block(b) => self.block(b)?,
        }
        Ok(())
    }

    /// `for var in from..to { body }`: `loop { if !(var < to) { break; } body } continuing
    /// { var += 1 }`, the counter a local initialised to `from`.
    fn for_loop(&mut self, var: LocalId, from: Literal, to: Literal, body: &[Stmt], span: naga::Span) -> R<()> {
        let t = lit_ty(from);
        let ty = self.ty(&t)?;
        let name = self.f.locals[var].name.clone();
        let ptr = self.fb.local(&self.lw.mb, &name, ty, span);
        let start = self.fb.literal(naga_lit(from), span);
        self.fb.store(ptr, start, span);
        self.locals[var] = Some(Slot::Pointer(ptr));
        // loop { if !(i < to) { break; } body } continuing { i += 1 }
        self.fb.begin_block();
        let i = self.fb.load(ptr, span);
        let end = self.fb.literal(naga_lit(to), span);
        let cmp = self.fb.binary(B::Less, i, end, span);
        self.fb.begin_block();
        let accept = self.fb.end_block();
        self.fb.begin_block();
        self.fb.push_break(span);
        let reject = self.fb.end_block();
        self.fb.push_if(cmp, accept, reject, span);
        self.block(body)?;
        let body_block = self.fb.end_block();
        self.fb.begin_block();
        let cur = self.fb.load(ptr, span);
        let one = self.fb.literal(
            naga_lit(match from {
                Literal::U32(_) => Literal::U32(1),
                _ => Literal::I32(1),
            }),
            span,
        );
        let next = self.fb.binary(B::Add, cur, one, span);
        self.fb.store(ptr, next, span);
        let continuing = self.fb.end_block();
        self.fb.push_loop(body_block, continuing, span);

        Ok(())
    }

    /// A pointer to `e`, if it names storage (var, inout argument, uniform, or a part of one).
    fn place(&mut self, e: &Expr) -> R<Option<H>> {
        self.declare(e)?;
        let span = e.span.to_naga();
        Ok(match &e.kind {
            ExprKind::Local(id) => match self.locals[*id] {
                Some(Slot::Pointer(p)) => Some(p),
                _ => None,
            },
            ExprKind::Arg(i) if self.f.params[*i as usize].inout => Some(self.fb.argument(*i, span)),
            ExprKind::Param(i) => {
                let block = self.global(GlobalKey::MaterialBlock, span)?;
                Some(self.fb.access_index(block, *i as u32, span))
            }
            ExprKind::Engine(EngineGlobal::Frame) => Some(self.global(GlobalKey::Frame, span)?),
            ExprKind::Engine(EngineGlobal::Draw) => Some(self.global(GlobalKey::Draw, span)?),
            ExprKind::Field(base, i) => match self.place(base)? {
                Some(p) => Some(self.fb.access_index(p, *i, span)),
                None => None,
            },
            ExprKind::Swizzle(base, comps) if comps.len() == 1 => match self.place(base)? {
                Some(p) => Some(self.fb.access_index(p, comps[0] as u32, span)),
                None => None,
            },
            ExprKind::Index(base, index) => match self.place(base)? {
                Some(p) => {
                    if let Some(k) = const_index(index) {
                        self.declare(index)?;
                        Some(self.fb.access_index(p, k, span))
                    } else {
                        let i = self.expr(index)?;
                        Some(self.fb.access(p, i, span))
                    }
                }
                None => None,
            },
            _ => None,
        })
    }

    fn expr_maybe_void(&mut self, e: &Expr) -> R<Option<H>> {
        match &e.kind {
            ExprKind::Call(fi, args) => self.call(*fi, args, e),
            ExprKind::Builtin(Builtin::SampleMask, args) => self.sample_mask(&args[0], e).map(|()| None),
            _ => self.expr(e).map(Some),
        }
    }

    /// `sample_mask(mask)`, as [`SampleMaskLowering`] says.
    fn sample_mask(&mut self, mask: &Expr, e: &Expr) -> R<()> {
        self.declare(e)?;
        let span = e.span.to_naga();
        let m = self.expr(mask)?;
        match self.lw.mask_lowering {
            SampleMaskLowering::Output => {
                let g = self.global(GlobalKey::SampleMask, span)?;
                self.fb.store(g, m, span);
            }
            SampleMaskLowering::DiscardWhereSampleZeroIsClear => {
                let one = self.fb.literal(naga::Literal::U32(1), span);
                let bit = self.fb.binary(B::And, m, one, span);
                let zero = self.fb.literal(naga::Literal::U32(0), span);
                let clear = self.fb.binary(B::Equal, bit, zero, span);
                self.fb.begin_block();
                self.fb.push_kill(span);
                let kill = self.fb.end_block();
                self.fb.begin_block();
                let keep = self.fb.end_block();
                self.fb.push_if(clear, kill, keep, span);
            }
        }
        Ok(())
    }

    fn call(&mut self, fi: usize, args: &[Expr], e: &Expr) -> R<Option<H>> {
        self.declare(e)?;
        let span = e.span.to_naga();
        let callee = *self.lw.fns.get(&fi).ok_or(IrError::Invariant("callee not lowered before caller"))?;
        let inout: Vec<bool> = self.lw.p.functions[fi].params.iter().map(|p| p.inout).collect();
        let mut hs = Vec::new();
        for (a, io) in args.iter().zip(inout) {
            hs.push(if io {
                self.place(a)?.ok_or(IrError::Invariant("inout argument is not a place"))?
            } else {
                self.expr(a)?
            });
        }
        Ok(self.fb.call(callee, hs, e.ty != Ty::Void, span))
    }

    /// Lowers a value expression.
    fn expr(&mut self, e: &Expr) -> R<H> {
        self.declare(e)?;
        let span = e.span.to_naga();
        match &e.kind {
            ExprKind::Literal(l) => Ok(self.fb.literal(naga_lit(*l), span)),
            ExprKind::Local(id) => match self.locals[*id] {
                Some(Slot::Value(h)) => Ok(h),
                Some(Slot::Pointer(p)) => Ok(self.fb.load(p, span)),
                None => Err(IrError::LocalBeforeBuilt(self.f.locals[*id].name.clone())),
            },
            ExprKind::Arg(i) => {
                let a = self.fb.argument(*i, span);
                if self.f.params[*i as usize].inout {
                    Ok(self.fb.load(a, span))
                } else {
                    Ok(a)
                }
            }
            ExprKind::Param(i) => {
                let ptr = self.place(e)?.ok_or(IrError::Invariant("param place"))?;
                let v = self.fb.load(ptr, span);
                if self.lw.m.params[*i].ty == ParamType::Bool {
                    let zero = self.fb.literal(naga::Literal::U32(0), span);
                    Ok(self.fb.binary(B::NotEqual, v, zero, span))
                } else {
                    Ok(v)
                }
            }
            ExprKind::FeatureIs { feature, values } => self.feature_test(*feature, *values, span),
            ExprKind::Texture(_) | ExprKind::Engine(EngineGlobal::Environment) => {
                Err(IrError::Invariant("a texture is not a value"))
            }
            ExprKind::Engine(_) => {
                let p = self.place(e)?.ok_or(IrError::Invariant("engine place"))?;
                Ok(self.fb.load(p, span))
            }
            ExprKind::Unary(op, x) => {
                let v = self.expr(x)?;
                let op = match op {
                    UnOp::Neg => naga::UnaryOperator::Negate,
                    UnOp::Not => naga::UnaryOperator::LogicalNot,
                    UnOp::BitNot => naga::UnaryOperator::BitwiseNot,
                };
                Ok(self.fb.unary(op, v, span))
            }
            ExprKind::Binary(op @ (BinOp::And | BinOp::Or), a, b) => {
                let (l, r) = (self.expr(a)?, self.expr(b)?);
                let op = if *op == BinOp::And { B::LogicalAnd } else { B::LogicalOr };
                Ok(self.fb.binary(op, l, r, span))
            }
            ExprKind::Binary(op, a, b) => {
                let (l, r) = (self.expr(a)?, self.expr(b)?);
                self.binary_values(*op, l, &a.ty, r, &b.ty, &e.ty, span)
            }
            ExprKind::Field(..) | ExprKind::Swizzle(..) | ExprKind::Index(..) => self.access_value(e, span),
            ExprKind::Call(fi, args) => {
                self.call(*fi, args, e)?.ok_or(IrError::Invariant("a call without a value used as a value"))
            }
            ExprKind::Builtin(b, args) => self.builtin(*b, args, e),
            ExprKind::Construct(args) => self.construct(&e.ty, args, span),
            ExprKind::Convert(x) => {
                let v = self.expr(x)?;
                let s = e.ty.scalar().ok_or(IrError::Invariant("conversion to a non-scalar type"))?;
                let width = if s == Scalar::Bool { 1 } else { 4 };
                Ok(self.fb.cast(v, scalar_kind(s), Some(width), span))
            }
            ExprKind::If(c, a, b) => {
                let cv = self.expr(c)?;
                let (av, bv) = (self.expr(a)?, self.expr(b)?);
                Ok(self.fb.select(cv, av, bv, span))
            }
        }
    }

    /// A dynamic feature test: the value index in the material block against one value
    /// (`==`) or a set of them (a bit of `values`).
    fn feature_test(&mut self, feature: usize, values: u64, span: naga::Span) -> R<H> {
        // Only dynamic features are left after specialisation: the value index lives
        // in the material block.
        if self.lw.m.features[feature].mode != FeatureMode::Dynamic {
            return Err(IrError::Invariant("a static feature test survived specialisation"));
        }
        let member = material_block_members(self.lw.m)
            .iter()
            .position(|(n, _)| *n == crate::abi::feature_member(&self.lw.m.features[feature].name))
            .ok_or(IrError::Invariant("dynamic feature missing from the block"))? as u32;
        let block = self.global(GlobalKey::MaterialBlock, span)?;
        let ptr = self.fb.access_index(block, member, span);
        let v = self.fb.load(ptr, span);
        if values.count_ones() == 1 {
            let want = self.fb.literal(naga::Literal::U32(values.trailing_zeros()), span);
            Ok(self.fb.binary(B::Equal, v, want, span))
        } else {
            let one = self.fb.literal(naga::Literal::U32(1), span);
            let bit = self.fb.binary(B::ShiftLeft, one, v, span);
            let set = self.fb.literal(naga::Literal::U32(values as u32), span);
            let hit = self.fb.binary(B::And, bit, set, span);
            let zero = self.fb.literal(naga::Literal::U32(0), span);
            Ok(self.fb.binary(B::NotEqual, hit, zero, span))
        }
    }

    /// A field, swizzle or index: a load through its place where it names storage, else an
    /// access into the base's value.
    fn access_value(&mut self, e: &Expr, span: naga::Span) -> R<H> {
        match &e.kind {
            ExprKind::Field(base, i) => {
                if let Some(p) = self.place(e)? {
                    return Ok(self.fb.load(p, span));
                }
                let v = self.expr(base)?;
                Ok(self.fb.access_index(v, *i, span))
            }
            ExprKind::Swizzle(base, comps) => {
                if comps.len() == 1 {
                    if let Some(p) = self.place(e)? {
                        return Ok(self.fb.load(p, span));
                    }
                    let v = self.expr(base)?;
                    return Ok(self.fb.access_index(v, comps[0] as u32, span));
                }
                let v = self.expr(base)?;
                Ok(self.fb.swizzle(v, comps, span))
            }
            ExprKind::Index(base, index) => {
                if let Some(p) = self.place(e)? {
                    return Ok(self.fb.load(p, span));
                }
                let v = self.expr(base)?;
                match const_index(index) {
                    Some(k) => {
                        self.declare(index)?;
                        Ok(self.fb.access_index(v, k, span))
                    }
                    None => {
                        let i = self.expr(index)?;
                        Ok(self.fb.access(v, i, span))
                    }
                }
            }
            _ => Err(IrError::Invariant("not a field, swizzle or index")),
        }
    }

    /// Splats a scalar to `width` when the other operand is a vector.
    fn widen(&mut self, v: H, ty: &Ty, width: u8, span: naga::Span) -> H {
        if width > 1 && ty.width() == Some(1) {
            self.fb.splat(width, v, span)
        } else {
            v
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn binary_values(&mut self, op: BinOp, l: H, lt: &Ty, r: H, rt: &Ty, result: &Ty, span: naga::Span) -> R<H> {
        let nop = match op {
            BinOp::Add => B::Add,
            BinOp::Sub => B::Subtract,
            BinOp::Mul => B::Multiply,
            BinOp::Div => B::Divide,
            BinOp::Rem => B::Modulo,
            BinOp::Eq => B::Equal,
            BinOp::Ne => B::NotEqual,
            BinOp::Lt => B::Less,
            BinOp::Le => B::LessEqual,
            BinOp::Gt => B::Greater,
            BinOp::Ge => B::GreaterEqual,
            BinOp::And => B::LogicalAnd,
            BinOp::Or => B::LogicalOr,
            BinOp::BitAnd => {
                if lt.scalar() == Some(Scalar::Bool) {
                    B::LogicalAnd
                } else {
                    B::And
                }
            }
            BinOp::BitOr => {
                if lt.scalar() == Some(Scalar::Bool) {
                    B::LogicalOr
                } else {
                    B::InclusiveOr
                }
            }
            BinOp::BitXor => B::ExclusiveOr,
            BinOp::Shl => B::ShiftLeft,
            BinOp::Shr => B::ShiftRight,
        };
        // `&` and `|` of bool vectors, component by component: naga's GLSL has no `&` of a
        // `bvec`.
        if let (BinOp::BitAnd | BinOp::BitOr, Ty::Vector(n, Scalar::Bool)) = (op, lt) {
            let scalar = if op == BinOp::BitAnd { B::LogicalAnd } else { B::LogicalOr };
            let t = self.ty(lt)?;
            let mut parts = Vec::with_capacity(*n as usize);
            for i in 0..u32::from(*n) {
                let (a, b) = (self.fb.access_index(l, i, span), self.fb.access_index(r, i, span));
                parts.push(self.fb.binary(scalar, a, b, span));
            }
            return Ok(self.fb.compose(t, parts, span));
        }
        // naga takes vector-scalar mixes only for `*`; splat the scalar for the rest.
        let matrices = matches!(lt, Ty::Matrix(..)) || matches!(rt, Ty::Matrix(..));
        let (l, r) = if nop == B::Multiply || matrices {
            (l, r)
        } else {
            let w = lt.width().unwrap_or(1).max(rt.width().unwrap_or(1));
            let l = self.widen(l, lt, w, span);
            let r = self.widen(r, rt, w, span);
            (l, r)
        };
        if matches!(op, BinOp::Div | BinOp::Rem) {
            if let Some(s @ (Scalar::I32 | Scalar::U32)) = result.scalar() {
                let w = lt.width().unwrap_or(1).max(rt.width().unwrap_or(1));
                return self.integer_div_rem(op, l, r, s, w, span);
            }
        }
        Ok(self.fb.binary(nop, l, r, span))
    }

    /// The bit counts and scans, written out in `u32` arithmetic for every target: naga's
    /// GLSL writes them as `bitCount`, `findMSB`, `bitfieldReverse`..., which GLSL ES 3.00
    /// (WebGL2) does not have. `x` is an `i32` or `u32` scalar or vector (`ty`); an `i32` is
    /// computed on its bits. WGSL's results: `count_leading_zeros(0)` and
    /// `count_trailing_zeros(0)` are 32, `first_trailing_bit(0)` and `first_leading_bit(0)`
    /// -1 (all ones), `first_leading_bit` of a negative `i32` the highest 0 bit.
    fn bit_function(&mut self, f: naga::MathFunction, x: H, ty: &Ty, span: naga::Span) -> H {
        use naga::MathFunction as Mf;
        let w = ty.width().unwrap_or(1);
        let signed = ty.scalar() == Some(Scalar::I32);
        let k = |this: &mut Self, v: u32| this.literal_of_width(naga::Literal::U32(v), w, span);
        let bits = |this: &mut Self, v: H, to: naga::ScalarKind| this.fb.cast(v, to, None, span);
        let op = |this: &mut Self, o: B, a: H, b: H| this.fb.binary(o, a, b, span);
        let shr = |this: &mut Self, a: H, n: u32| {
            let n = k(this, n);
            op(this, B::ShiftRight, a, n)
        };
        let shl = |this: &mut Self, a: H, n: u32| {
            let n = k(this, n);
            op(this, B::ShiftLeft, a, n)
        };
        let and = |this: &mut Self, a: H, m: u32| {
            let m = k(this, m);
            op(this, B::And, a, m)
        };
        // Hamming weight (the classic SWAR form), of a u32 value.
        let popcount = |this: &mut Self, v: H| {
            let s1 = shr(this, v, 1);
            let m1 = and(this, s1, 0x5555_5555);
            let v = op(this, B::Subtract, v, m1);
            let lo = and(this, v, 0x3333_3333);
            let s2 = shr(this, v, 2);
            let hi = and(this, s2, 0x3333_3333);
            let v = op(this, B::Add, lo, hi);
            let s4 = shr(this, v, 4);
            let v = op(this, B::Add, v, s4);
            let v = and(this, v, 0x0F0F_0F0F);
            let m = k(this, 0x0101_0101);
            let v = op(this, B::Multiply, v, m);
            shr(this, v, 24)
        };
        // Every bit below the highest 1 set: leading zeros are 32 minus its ones.
        let smear = |this: &mut Self, mut v: H| {
            for n in [1, 2, 4, 8, 16] {
                let s = shr(this, v, n);
                v = op(this, B::InclusiveOr, v, s);
            }
            v
        };
        let u = if signed { bits(self, x, naga::ScalarKind::Uint) } else { x };
        let result = match f {
            Mf::CountOneBits => popcount(self, u),
            Mf::ReverseBits => {
                let mut v = u;
                for (n, m) in [(1, 0x5555_5555u32), (2, 0x3333_3333), (4, 0x0F0F_0F0F), (8, 0x00FF_00FF)] {
                    let s = shr(self, v, n);
                    let a = and(self, s, m);
                    let b = and(self, v, m);
                    let b = shl(self, b, n);
                    v = op(self, B::InclusiveOr, a, b);
                }
                let a = shr(self, v, 16);
                let b = shl(self, v, 16);
                op(self, B::InclusiveOr, a, b)
            }
            Mf::CountLeadingZeros | Mf::FirstLeadingBit => {
                // A negative i32's highest 0 bit is the highest 1 of its complement.
                let scanned = if signed && f == Mf::FirstLeadingBit {
                    let zero = self.literal_of_width(naga::Literal::I32(0), w, span);
                    let negative = self.fb.binary(B::Less, x, zero, span);
                    let complement = self.fb.unary(naga::UnaryOperator::BitwiseNot, u, span);
                    let uty = if w > 1 { Ty::Vector(w, Scalar::U32) } else { Ty::Scalar(Scalar::U32) };
                    self.select_values(negative, complement, u, &uty, w > 1, span).unwrap_or(u)
                } else {
                    u
                };
                // With every bit below the highest 1 set, count_leading_zeros is 32 minus the
                // ones and first_leading_bit the ones minus 1 (no ones: all ones, -1).
                let smeared = smear(self, scanned);
                let ones = popcount(self, smeared);
                if f == Mf::CountLeadingZeros {
                    let all = k(self, 32);
                    op(self, B::Subtract, all, ones)
                } else {
                    let one = k(self, 1);
                    op(self, B::Subtract, ones, one)
                }
            }
            _ => {
                // Trailing zeros: the ones below the lowest 1, (x & -x) - 1 (all 32 for 0).
                let zero = k(self, 0);
                let negated = op(self, B::Subtract, zero, u);
                let lowest = op(self, B::And, u, negated);
                let one = k(self, 1);
                let below = op(self, B::Subtract, lowest, one);
                let tz = popcount(self, below);
                if f == Mf::CountTrailingZeros {
                    tz
                } else {
                    // first_trailing_bit: -1 (all ones) for 0, where tz is 32.
                    let thirty_two = k(self, 32);
                    let none = op(self, B::Equal, tz, thirty_two);
                    let all = k(self, u32::MAX);
                    let uty = if w > 1 { Ty::Vector(w, Scalar::U32) } else { Ty::Scalar(Scalar::U32) };
                    self.select_values(none, all, tz, &uty, w > 1, span).unwrap_or(tz)
                }
            }
        };
        if signed {
            bits(self, result, naga::ScalarKind::Sint)
        } else {
            result
        }
    }

    /// `extract_bits(e, offset, count)` and `insert_bits(e, newbits, offset, count)` with
    /// WGSL's results, written out in `u32` arithmetic with no shift by 32 (naga's GLSL writes
    /// `bitfieldExtract`/`bitfieldInsert`, which GLSL ES 3.00 lacks): `o = min(offset, 32)`,
    /// `c = min(count, 32 - o)`, the field `mask = c == 0 ? 0 : (!0 >> (32 - c)) << o`;
    /// extract gives `(e >> o) & (!0 >> (32 - c))`, an `i32` sign-extended as
    /// `(e << (32 - o - c)) >> (32 - c)`; insert gives `(e & !mask) | ((newbits << o) & mask)`.
    fn bit_field(&mut self, f: naga::MathFunction, args: &[H], ty: &Ty, span: naga::Span) -> H {
        let w = ty.width().unwrap_or(1);
        let signed = ty.scalar() == Some(Scalar::I32);
        let uty = if w > 1 { Ty::Vector(w, Scalar::U32) } else { Ty::Scalar(Scalar::U32) };
        let splat = |this: &mut Self, h: H| if w > 1 { this.fb.splat(w, h, span) } else { h };
        let k = |this: &mut Self, v: u32| this.literal_of_width(naga::Literal::U32(v), w, span);
        let op = |this: &mut Self, o: B, a: H, b: H| this.fb.binary(o, a, b, span);
        let to_u = |this: &mut Self, v: H| if signed { this.fb.cast(v, naga::ScalarKind::Uint, None, span) } else { v };
        let (offset, count) = (args[args.len() - 2], args[args.len() - 1]);
        let offset = splat(self, offset);
        let count = splat(self, count);
        let thirty_two = k(self, 32);
        let o = self.fb.math(naga::MathFunction::Min, &[offset, thirty_two], span);
        let room = op(self, B::Subtract, thirty_two, o);
        let c = self.fb.math(naga::MathFunction::Min, &[count, room], span);
        let zero = k(self, 0);
        let empty = op(self, B::Equal, c, zero);
        // Shift amounts kept below 32: where they would not be, the field is empty.
        let thirty_one = k(self, 31);
        let o_safe = self.fb.math(naga::MathFunction::Min, &[o, thirty_one], span);
        let one = k(self, 1);
        let c_safe = self.fb.math(naga::MathFunction::Max, &[c, one], span);
        let all = k(self, u32::MAX);
        let gap = op(self, B::Subtract, thirty_two, c_safe);
        let low_mask = op(self, B::ShiftRight, all, gap);
        let e = to_u(self, args[0]);
        let result = if f == naga::MathFunction::ExtractBits {
            let field = if signed {
                // (e << (32 - o - c)) >> (32 - c), arithmetic, on the i32.
                let lead = op(self, B::Subtract, gap, o_safe);
                let raised = op(self, B::ShiftLeft, e, lead);
                let raised = self.fb.cast(raised, naga::ScalarKind::Sint, None, span);
                let back = op(self, B::ShiftRight, raised, gap);
                self.fb.cast(back, naga::ScalarKind::Uint, None, span)
            } else {
                let shifted = op(self, B::ShiftRight, e, o_safe);
                op(self, B::And, shifted, low_mask)
            };
            self.select_values(empty, zero, field, &uty, w > 1, span).unwrap_or(field)
        } else {
            let placed = op(self, B::ShiftLeft, low_mask, o_safe);
            let mask = self.select_values(empty, zero, placed, &uty, w > 1, span).unwrap_or(placed);
            let keep = self.fb.unary(naga::UnaryOperator::BitwiseNot, mask, span);
            let kept = op(self, B::And, e, keep);
            let new = to_u(self, args[1]);
            let moved = op(self, B::ShiftLeft, new, o_safe);
            let moved = op(self, B::And, moved, mask);
            op(self, B::InclusiveOr, kept, moved)
        };
        if signed {
            self.fb.cast(result, naga::ScalarKind::Sint, None, span)
        } else {
            result
        }
    }

    /// The literal `l`, splatted to `w` components where `w` > 1.
    fn literal_of_width(&mut self, l: naga::Literal, w: u8, span: naga::Span) -> H {
        let h = self.fb.literal(l, span);
        if w > 1 {
            self.fb.splat(w, h, span)
        } else {
            h
        }
    }

    /// `select` of `accept` where `c` holds, else `reject`, of type `ty`. An integer or bool
    /// vector chosen by a vector of conditions is chosen component by component: naga's
    /// GLSL writes that select as `mix`, whose integer and bool forms GLSL ES 3.0 (and
    /// WebGL2) only has with `GL_EXT_shader_integer_mix`.
    fn select_values(&mut self, c: H, accept: H, reject: H, ty: &Ty, by_component: bool, span: naga::Span) -> R<H> {
        let Ty::Vector(n, s) = ty else { return Ok(self.fb.select(c, accept, reject, span)) };
        if !by_component || *s == Scalar::F32 {
            return Ok(self.fb.select(c, accept, reject, span));
        }
        let t = self.ty(ty)?;
        let mut parts = Vec::with_capacity(*n as usize);
        for i in 0..u32::from(*n) {
            let ci = self.fb.access_index(c, i, span);
            let ai = self.fb.access_index(accept, i, span);
            let ri = self.fb.access_index(reject, i, span);
            parts.push(self.fb.select(ci, ai, ri, span));
        }
        Ok(self.fb.compose(t, parts, span))
    }

    /// Integer `/` and `%` with WGSL's results on every target: `x / 0` is `x` and `x % 0`
    /// is 0; `i32::MIN / -1` is `i32::MIN` and `i32::MIN % -1` is 0; otherwise the quotient
    /// rounds toward zero and the remainder takes the dividend's sign. GLSL leaves `%` of a
    /// negative operand and both of a zero divisor undefined (llvmpipe: `-4 % 3 = 0`), so the
    /// divisor is made safe (1 where it is 0 or -1) and the remainder is `x - (x / d) * d`:
    ///
    /// ```text
    /// d = select(y, 1, y == 0 | y == -1);  q = x / d;  x / y = select(q, -q, y == -1);  x % y = x - q * d
    /// ```
    ///
    /// (an unsigned divisor only has 0 to guard, and its quotient is `q`). A literal divisor
    /// other than 0 and -1 needs no guard: `x / 3` stays as it is, `x % 3` is `x - (x / 3) * 3`.
    /// `w` is the width of the operands (splatted already).
    fn integer_div_rem(&mut self, op: BinOp, l: H, r: H, s: Scalar, w: u8, span: naga::Span) -> R<H> {
        let signed = s == Scalar::I32;
        let plain = match self.fb.literal_of(r) {
            Some(naga::Literal::I32(d)) => d != 0 && d != -1,
            Some(naga::Literal::U32(d)) => d != 0,
            _ => false,
        };
        if plain {
            let q = self.fb.binary(B::Divide, l, r, span);
            if op == BinOp::Div {
                return Ok(q);
            }
            let multiple = self.fb.binary(B::Multiply, q, r, span);
            return Ok(self.fb.binary(B::Subtract, l, multiple, span));
        }
        let constant = |this: &mut Self, v: i32| {
            let literal = if signed { naga::Literal::I32(v) } else { naga::Literal::U32(v as u32) };
            this.literal_of_width(literal, w, span)
        };
        let (zero, one) = (constant(self, 0), constant(self, 1));
        let mut guard = self.fb.binary(B::Equal, r, zero, span);
        let mut minus_one = None;
        if signed {
            let m = constant(self, -1);
            let is_m = self.fb.binary(B::Equal, r, m, span);
            guard = self.fb.binary(B::InclusiveOr, guard, is_m, span);
            minus_one = Some(is_m);
        }
        let vector = if w > 1 { Ty::Vector(w, s) } else { Ty::Scalar(s) };
        let safe = self.select_values(guard, one, r, &vector, w > 1, span)?;
        let q = self.fb.binary(B::Divide, l, safe, span);
        Ok(match (op, minus_one) {
            (BinOp::Div, Some(is_m)) => {
                let negated = self.fb.unary(naga::UnaryOperator::Negate, q, span);
                self.select_values(is_m, negated, q, &vector, w > 1, span)?
            }
            (BinOp::Div, None) => q,
            _ => {
                let multiple = self.fb.binary(B::Multiply, q, safe, span);
                self.fb.binary(B::Subtract, l, multiple, span)
            }
        })
    }

    fn builtin(&mut self, b: Builtin, args: &[Expr], e: &Expr) -> R<H> {
        let span = e.span.to_naga();
        match b {
            // WGSL's `abs` of an unsigned value is the value; naga's GLSL writes
            // `uint(abs(int(x)))`, which is 2^32 - x from 2^31 on.
            Builtin::Math(naga::MathFunction::Abs) if args[0].ty.scalar() == Some(Scalar::U32) => self.expr(&args[0]),
            Builtin::Math(
                f @ (naga::MathFunction::CountOneBits
                | naga::MathFunction::ReverseBits
                | naga::MathFunction::CountLeadingZeros
                | naga::MathFunction::CountTrailingZeros
                | naga::MathFunction::FirstLeadingBit
                | naga::MathFunction::FirstTrailingBit),
            ) => {
                let v = self.expr(&args[0])?;
                Ok(self.bit_function(f, v, &e.ty, span))
            }
            Builtin::Math(f @ (naga::MathFunction::ExtractBits | naga::MathFunction::InsertBits)) => {
                let mut hs = Vec::new();
                for a in args {
                    hs.push(self.expr(a)?);
                }
                Ok(self.bit_field(f, &hs, &e.ty, span))
            }
            Builtin::Math(f) => {
                let width = e.ty.width().unwrap_or(1);
                let componentwise = crate::check::builtins::is_componentwise(f);
                let mut hs = Vec::new();
                for a in args {
                    let v = self.expr(a)?;
                    hs.push(if componentwise { self.widen(v, &a.ty, width, span) } else { v });
                }
                Ok(self.fb.math(f, &hs, span))
            }
            Builtin::Relational(f) => {
                let v = self.expr(&args[0])?;
                if args[0].ty == Ty::BOOL {
                    return Ok(v);
                }
                Ok(self.fb.relational(f, v, span))
            }
            Builtin::Derivative(axis) => {
                let v = self.expr(&args[0])?;
                Ok(self.fb.derivative(axis, v, span))
            }
            Builtin::SampleMask => Err(IrError::Invariant("`sample_mask` used as a value")),
            Builtin::Select => {
                let f = self.expr(&args[0])?;
                let t = self.expr(&args[1])?;
                let c = self.expr(&args[2])?;
                let by_component = args[2].ty.width().is_some_and(|w| w > 1);
                self.select_values(c, t, f, &e.ty, by_component, span)
            }
            Builtin::Sample
            | Builtin::SampleLevel
            | Builtin::SampleBias
            | Builtin::SampleGrad
            | Builtin::TextureSize => {
                // The texture's and its sampler's globals, then the other operands.
                self.declare(&args[0])?;
                let (tk, sk) = match args[0].kind {
                    ExprKind::Texture(i) => (GlobalKey::Texture(i), GlobalKey::Sampler(i)),
                    _ => (GlobalKey::EnvTexture, GlobalKey::EnvSampler),
                };
                let image = self.global(tk, span)?;
                if b == Builtin::TextureSize {
                    return Ok(self.fb.image_size(image, span));
                }
                let sampler = self.global(sk, span)?;
                let coord = self.expr(&args[1])?;
                let level = match b {
                    Builtin::Sample => naga::SampleLevel::Auto,
                    Builtin::SampleLevel => naga::SampleLevel::Exact(self.expr(&args[2])?),
                    Builtin::SampleBias => naga::SampleLevel::Bias(self.expr(&args[2])?),
                    _ => {
                        let x = self.expr(&args[2])?;
                        let y = self.expr(&args[3])?;
                        naga::SampleLevel::Gradient { x, y }
                    }
                };
                Ok(self.fb.sample(image, sampler, coord, level, span))
            }
            Builtin::Bitcast(s) => {
                let v = self.expr(&args[0])?;
                Ok(self.fb.cast(v, scalar_kind(s), None, span))
            }
        }
    }

    fn construct(&mut self, ty: &Ty, args: &[Expr], span: naga::Span) -> R<H> {
        let t = self.ty(ty)?;
        if args.is_empty() {
            return Ok(self.fb.zero(&self.lw.mb, t, span));
        }
        if let (Ty::Vector(n, _), [a]) = (ty, args) {
            if a.ty.width() == Some(1) {
                let v = self.expr(a)?;
                return Ok(self.fb.splat(*n, v, span));
            }
        }
        let mut hs = Vec::new();
        for a in args {
            hs.push(self.expr(a)?);
        }
        if let Ty::Vector(..) = ty {
            return Ok(self.fb.compose_vector(t, hs, span));
        }
        Ok(self.fb.compose(t, hs, span))
    }
}

fn const_index(e: &Expr) -> Option<u32> {
    match e.kind {
        ExprKind::Literal(Literal::I32(v)) if v >= 0 => Some(v as u32),
        ExprKind::Literal(Literal::U32(v)) => Some(v),
        _ => None,
    }
}

fn naga_lit(l: Literal) -> naga::Literal {
    match l {
        Literal::F32(v) => naga::Literal::F32(v),
        Literal::I32(v) => naga::Literal::I32(v),
        Literal::U32(v) => naga::Literal::U32(v),
        Literal::Bool(b) => naga::Literal::Bool(b),
    }
}
