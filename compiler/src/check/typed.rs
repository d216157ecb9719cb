//! The checked program: names resolved, every expression typed, literals concrete.
//! Lowering reads only this tree.

use crate::diag::Span;
use crate::dsl::ast::{BinOp, Origin, UnOp};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    F32,
    I32,
    U32,
    Bool,
}

impl Scalar {
    pub fn name(self) -> &'static str {
        match self {
            Scalar::F32 => "f32",
            Scalar::I32 => "i32",
            Scalar::U32 => "u32",
            Scalar::Bool => "bool",
        }
    }
    pub fn is_numeric(self) -> bool {
        self != Scalar::Bool
    }
    pub fn is_integer(self) -> bool {
        matches!(self, Scalar::I32 | Scalar::U32)
    }
}

/// Index into [`Program::structs`].
pub type StructId = usize;

#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum Ty {
    Scalar(Scalar),
    /// Size 2..=4.
    Vector(u8, Scalar),
    /// Columns, rows (2..=4 each), f32.
    Matrix(u8, u8),
    Array(Box<Ty>, u32),
    Struct(StructId),
    Texture2d,
    TextureCube,
    #[default]
    Void,
    /// An integer literal not yet given a type.
    AbstractInt,
    /// A float literal not yet given a type.
    AbstractFloat,
    /// Already reported; suppresses follow-on errors.
    Error,
}

impl Ty {
    pub const F32: Ty = Ty::Scalar(Scalar::F32);
    pub const I32: Ty = Ty::Scalar(Scalar::I32);
    pub const U32: Ty = Ty::Scalar(Scalar::U32);
    pub const BOOL: Ty = Ty::Scalar(Scalar::Bool);

    pub fn vec(n: u8) -> Ty {
        Ty::Vector(n, Scalar::F32)
    }

    /// The scalar of a scalar or vector (abstract literals give their default).
    pub fn scalar(&self) -> Option<Scalar> {
        match self {
            Ty::Scalar(s) | Ty::Vector(_, s) => Some(*s),
            Ty::Matrix(..) | Ty::AbstractFloat => Some(Scalar::F32),
            Ty::AbstractInt => Some(Scalar::I32),
            _ => None,
        }
    }

    /// Vector size, or 1 for scalars; `None` for everything else.
    pub fn width(&self) -> Option<u8> {
        match self {
            Ty::Scalar(_) | Ty::AbstractInt | Ty::AbstractFloat => Some(1),
            Ty::Vector(n, _) => Some(*n),
            _ => None,
        }
    }

    pub fn is_abstract(&self) -> bool {
        matches!(self, Ty::AbstractInt | Ty::AbstractFloat)
    }

    pub fn is_error(&self) -> bool {
        matches!(self, Ty::Error)
    }

    /// The type shading code sees for a material parameter (a bool param reads as bool).
    pub fn of_param(t: crate::material::ParamType) -> Ty {
        use crate::material::ParamType;
        match t {
            ParamType::F32 => Ty::F32,
            ParamType::Vec2 => Ty::vec(2),
            ParamType::Vec3 => Ty::vec(3),
            ParamType::Vec4 | ParamType::Color => Ty::vec(4),
            ParamType::I32 => Ty::I32,
            ParamType::U32 => Ty::U32,
            ParamType::Bool => Ty::BOOL,
        }
    }

    pub fn with_width(s: Scalar, n: u8) -> Ty {
        if n == 1 {
            Ty::Scalar(s)
        } else {
            Ty::Vector(n, s)
        }
    }
}

#[derive(Clone, Debug)]
pub struct StructDef {
    pub name: String,
    pub fields: Vec<(String, Ty)>,
    pub span: Span,
    /// Declared by a module (not found by [`Program::struct_id`]).
    pub module: bool,
}

/// A constant value, folded at check time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Literal {
    F32(f32),
    I32(i32),
    U32(u32),
    Bool(bool),
}

pub type LocalId = usize;

#[derive(Clone, Debug)]
pub struct Local {
    pub name: String,
    pub ty: Ty,
    /// `var` (a naga local variable) rather than `let` (a named expression).
    pub mutable: bool,
    pub span: Span,
}

/// Engine-provided globals the DSL can read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EngineGlobal {
    /// `frame`: camera and lights, group 0 binding 0.
    Frame,
    /// `draw`: object transform and shell count, group 2 binding 0.
    Draw,
    /// `environment`: the reflection map (equirectangular, linear HDR, mips prefiltered by
    /// roughness), group 0 bindings 1 and 2. Sample it with `sample_level`.
    Environment,
}

impl EngineGlobal {
    pub const ALL: [EngineGlobal; 3] = [EngineGlobal::Frame, EngineGlobal::Draw, EngineGlobal::Environment];

    /// The name shading code reads it by.
    pub fn name(self) -> &'static str {
        match self {
            EngineGlobal::Frame => "frame",
            EngineGlobal::Draw => "draw",
            EngineGlobal::Environment => "environment",
        }
    }

    /// The global called `name`, if one is.
    pub fn named(name: &str) -> Option<EngineGlobal> {
        EngineGlobal::ALL.into_iter().find(|g| g.name() == name)
    }

    /// The prelude struct of a uniform global (`None` for the environment map, a texture).
    pub fn struct_name(self) -> Option<&'static str> {
        match self {
            EngineGlobal::Frame => Some("FrameUniforms"),
            EngineGlobal::Draw => Some("DrawUniforms"),
            EngineGlobal::Environment => None,
        }
    }
}

/// Math and texture builtins.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builtin {
    Math(naga::MathFunction),
    /// any / all over a bool vector.
    Relational(naga::RelationalFunction),
    Derivative(naga::DerivativeAxis),
    Select,
    /// `sample(tex, uv)`: implicit level (fragment stage, uniform control flow).
    Sample,
    /// `sample_level(tex, uv, lod)`.
    SampleLevel,
    /// `sample_bias(tex, uv, bias)`.
    SampleBias,
    /// `sample_grad(tex, uv, ddx, ddy)`.
    SampleGrad,
    /// `texture_size(tex)`: level 0 size in texels, `vec2<u32>`.
    TextureSize,
    /// `bitcast<T>(x)`.
    Bitcast(Scalar),
    /// `sample_mask(mask)`: the fragment's sample coverage mask (fragment stage; no value).
    SampleMask,
}

#[derive(Clone, Debug)]
pub enum ExprKind {
    Literal(Literal),
    Local(LocalId),
    /// Function argument by position (inout arguments are pointers).
    Arg(u32),
    /// A material parameter (member index of the uniform block).
    Param(usize),
    /// A material texture, by index (only as the first argument of a sample builtin).
    Texture(usize),
    Engine(EngineGlobal),
    /// `feature.F` compared with a set of values: true when the feature's value is in
    /// the bit set. Static features fold per variant; dynamic ones read the uniform.
    FeatureIs {
        feature: usize,
        values: u64,
    },
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// Struct field by index.
    Field(Box<Expr>, u32),
    /// Vector components (one component = a single access).
    Swizzle(Box<Expr>, Vec<u8>),
    Index(Box<Expr>, Box<Expr>),
    Call(usize, Vec<Expr>),
    Builtin(Builtin, Vec<Expr>),
    /// A vector, matrix or struct built from parts (scalars are splatted by lowering).
    Construct(Vec<Expr>),
    /// Numeric conversion to the expression's type.
    Convert(Box<Expr>),
    /// `if c { a } else { b }`: static conditions pick one side; otherwise a select.
    If(Box<Expr>, Box<Expr>, Box<Expr>),
}

#[derive(Clone, Debug)]
pub struct Expr {
    pub kind: ExprKind,
    pub ty: Ty,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub enum StmtKind {
    Let(LocalId, Expr),
    Var(LocalId, Option<Expr>),
    /// `place (op)= value`; the place is evaluated once.
    Assign {
        place: Expr,
        op: Option<BinOp>,
        value: Expr,
    },
    If {
        cond: Expr,
        then: Vec<Stmt>,
        otherwise: Vec<Stmt>,
    },
    /// `for var in from..to` with constant bounds, counting up by one.
    For {
        var: LocalId,
        from: Literal,
        to: Literal,
        body: Vec<Stmt>,
    },
    Return(Option<Expr>),
    Break,
    Continue,
    Discard,
    Expr(Expr),
    Block(Vec<Stmt>),
}

#[derive(Clone, Debug)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

impl Expr {
    /// Calls `f` on each direct sub-expression, in evaluation order (a call's arguments, an
    /// `if`'s condition then its arms, an operator's operands left to right).
    pub fn for_each_child<'a>(&'a self, mut f: impl FnMut(&'a Expr)) {
        match &self.kind {
            ExprKind::Unary(_, x) | ExprKind::Field(x, _) | ExprKind::Swizzle(x, _) | ExprKind::Convert(x) => f(x),
            ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => {
                f(a);
                f(b);
            }
            ExprKind::If(c, a, b) => {
                f(c);
                f(a);
                f(b);
            }
            ExprKind::Call(_, args) | ExprKind::Builtin(_, args) | ExprKind::Construct(args) => args.iter().for_each(f),
            ExprKind::Literal(_)
            | ExprKind::Local(_)
            | ExprKind::Arg(_)
            | ExprKind::Param(_)
            | ExprKind::Texture(_)
            | ExprKind::Engine(_)
            | ExprKind::FeatureIs { .. } => {}
        }
    }
}

/// A direct part of a statement: an expression or a nested statement list.
#[derive(Clone, Copy, Debug)]
pub enum StmtPart<'a> {
    Expr(&'a Expr),
    Block(&'a [Stmt]),
}

impl Stmt {
    /// Calls `f` on each direct part, in order (an assignment's place then value, an `if`'s
    /// condition then its branches).
    pub fn for_each_part<'a>(&'a self, mut f: impl FnMut(StmtPart<'a>)) {
        match &self.kind {
            StmtKind::Let(_, e) | StmtKind::Expr(e) | StmtKind::Var(_, Some(e)) | StmtKind::Return(Some(e)) => {
                f(StmtPart::Expr(e))
            }
            StmtKind::Assign { place, value, .. } => {
                f(StmtPart::Expr(place));
                f(StmtPart::Expr(value));
            }
            StmtKind::If { cond, then, otherwise } => {
                f(StmtPart::Expr(cond));
                f(StmtPart::Block(then));
                f(StmtPart::Block(otherwise));
            }
            StmtKind::For { body, .. } | StmtKind::Block(body) => f(StmtPart::Block(body)),
            StmtKind::Var(_, None)
            | StmtKind::Return(None)
            | StmtKind::Break
            | StmtKind::Continue
            | StmtKind::Discard => {}
        }
    }
}

#[derive(Clone, Debug)]
pub struct FnParam {
    pub name: String,
    pub ty: Ty,
    pub inout: bool,
}

#[derive(Clone, Debug)]
pub struct Function {
    pub name: String,
    /// Where its name is written (after `fn`).
    pub name_span: Span,
    pub params: Vec<FnParam>,
    pub ret: Ty,
    pub locals: Vec<Local>,
    pub body: Vec<Stmt>,
    pub span: Span,
    pub origin: Origin,
}

/// A checked material program.
#[derive(Clone, Debug, Default)]
pub struct Program {
    pub structs: Vec<StructDef>,
    pub functions: Vec<Function>,
    /// The files of the modules the material imports, directly or through other modules.
    pub module_files: Vec<crate::diag::FileId>,
}

impl Program {
    /// The material's (or the prelude's) function `name`; module functions are not found
    /// by name, as only their namespace sees them.
    pub fn function(&self, name: &str) -> Option<usize> {
        self.functions.iter().position(|f| f.name == name && !super::names::from_module(&f.origin))
    }
    /// The material's (or the prelude's) struct `name`.
    pub fn struct_id(&self, name: &str) -> Option<StructId> {
        self.structs.iter().position(|s| s.name == name && !s.module)
    }
}

impl Program {
    /// A type as written in the DSL (`vec3<f32>`, `Surface`).
    pub fn ty_name(&self, ty: &Ty) -> String {
        type_name(&self.structs, ty)
    }
}

/// A type as written in the DSL, struct names from `structs`.
pub fn type_name(structs: &[StructDef], ty: &Ty) -> String {
    match ty {
        Ty::Scalar(s) => s.name().into(),
        Ty::Vector(n, s) => format!("vec{n}<{}>", s.name()),
        Ty::Matrix(c, r) => format!("mat{c}x{r}<f32>"),
        Ty::Array(t, n) => format!("array<{}, {n}>", type_name(structs, t)),
        Ty::Struct(id) => structs.get(*id).map(|s| s.name.clone()).unwrap_or_default(),
        Ty::Texture2d => "texture_2d".into(),
        Ty::TextureCube => "texture_cube".into(),
        Ty::Void => "nothing".into(),
        Ty::AbstractInt => "integer literal".into(),
        Ty::AbstractFloat => "float literal".into(),
        Ty::Error => "{error}".into(),
    }
}
