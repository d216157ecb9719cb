//! Builtin functions and type constructors: their signatures, checked once here.
//!
//! [`SIGNATURES`] is the one table of builtin functions: each name with the operation it
//! lowers to, its argument count and the [`Rule`] that types its arguments. Completion,
//! name resolution and lowering all read it.

use super::typed::*;
use super::Checker;
use crate::diag::{Code, Diagnostic, Span};
use crate::dsl::ast;
use naga::DerivativeAxis as Axis;
use naga::MathFunction as M;
use naga::RelationalFunction as Rel;

/// How a builtin's arguments are checked and its result typed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Rule {
    /// `f32` or `vecN<f32>`, and the same type out.
    FloatUnary,
    /// Operands of one scalar type, each a scalar or `vecN` of one N (scalars are splatted
    /// by lowering); `floats`: `f32` only. The widest operand's type out.
    Componentwise {
        /// Only `f32` operands.
        floats: bool,
    },
    /// A signed number or vector (`abs` also unsigned), and the same type out.
    Signed,
    /// An `i32` or `u32` scalar or vector, and the same type out (the bit counts and scans).
    Integer,
    /// `extract_bits(e: T, offset: u32, count: u32)`, `insert_bits(e: T, newbits: T, offset:
    /// u32, count: u32)`: T an `i32` or `u32` scalar or vector, and T out.
    BitField,
    /// A float scalar or vector (`normalize`: a vector); `length` gives `f32`, the others
    /// the same type.
    FloatVector,
    /// Two vectors of one type: `dot` (the scalar), `cross` (`vec3<f32>`), `distance`
    /// (`f32`), `reflect` (the vector).
    VectorPair,
    /// `refract(vecN<f32>, vecN<f32>, f32)`.
    Refract,
    /// `face_forward(vecN<f32>, vecN<f32>, vecN<f32>)`: the first vector's type out.
    FaceForward,
    /// A matrix: `transpose` (its transpose), `determinant` (square; `f32`).
    Matrix,
    /// A bool scalar or vector reduced to one bool.
    BoolReduce,
    /// `select(false_value, true_value, condition)`.
    Select,
    /// A texture, its coordinate (`vec2<f32>`, or `vec3<f32>` for a cube) and the level,
    /// bias (`f32`) or two gradients (coordinate type); `vec4<f32>` out.
    Sample,
    /// A texture; its level-0 size in texels, `vec2<u32>`, out.
    TextureSize,
    /// `bitcast<T>(x)` for a 32-bit scalar or vector; T's width out.
    Bitcast,
    /// `sample_mask(mask: u32)`: nothing out (a statement).
    SampleMask,
}

/// One builtin function.
pub(crate) struct Signature {
    /// Its name in the DSL.
    pub name: &'static str,
    /// What lowering emits (`bitcast` takes its scalar from the call's type argument).
    pub op: Builtin,
    /// How many arguments it takes.
    pub arity: usize,
    /// How its arguments are typed.
    pub rule: Rule,
    /// Its signature as an editor shows it after the name (`(x: T) -> T, ...`).
    pub shape: &'static str,
}

const fn sig(name: &'static str, op: Builtin, arity: usize, rule: Rule, shape: &'static str) -> Signature {
    Signature { name, op, arity, rule, shape }
}

const fn math(name: &'static str, f: M, arity: usize, rule: Rule, shape: &'static str) -> Signature {
    sig(name, Builtin::Math(f), arity, rule, shape)
}

const UNARY_SHAPE: &str = "(x: T) -> T, T = f32 or vecN<f32>, per component";
const DERIVATIVE: &str = "(x: T) -> T: screen-space derivative (fragment stage, uniform control flow)";

const UNARY: Rule = Rule::FloatUnary;
const NUMBERS: Rule = Rule::Componentwise { floats: false };
const FLOATS: Rule = Rule::Componentwise { floats: true };

/// Every builtin function of the DSL, in the order completion lists them.
pub(crate) const SIGNATURES: &[Signature] = &[
    math("sin", M::Sin, 1, UNARY, UNARY_SHAPE),
    math("cos", M::Cos, 1, UNARY, UNARY_SHAPE),
    math("tan", M::Tan, 1, UNARY, UNARY_SHAPE),
    math("asin", M::Asin, 1, UNARY, UNARY_SHAPE),
    math("acos", M::Acos, 1, UNARY, UNARY_SHAPE),
    math("atan", M::Atan, 1, UNARY, UNARY_SHAPE),
    math("sinh", M::Sinh, 1, UNARY, UNARY_SHAPE),
    math("cosh", M::Cosh, 1, UNARY, UNARY_SHAPE),
    math("tanh", M::Tanh, 1, UNARY, UNARY_SHAPE),
    math("asinh", M::Asinh, 1, UNARY, UNARY_SHAPE),
    math("acosh", M::Acosh, 1, UNARY, UNARY_SHAPE),
    math("atanh", M::Atanh, 1, UNARY, UNARY_SHAPE),
    math("exp", M::Exp, 1, UNARY, UNARY_SHAPE),
    math("exp2", M::Exp2, 1, UNARY, UNARY_SHAPE),
    math("log", M::Log, 1, UNARY, UNARY_SHAPE),
    math("log2", M::Log2, 1, UNARY, UNARY_SHAPE),
    math("sqrt", M::Sqrt, 1, UNARY, UNARY_SHAPE),
    math("inverse_sqrt", M::InverseSqrt, 1, UNARY, UNARY_SHAPE),
    math("floor", M::Floor, 1, UNARY, UNARY_SHAPE),
    math("ceil", M::Ceil, 1, UNARY, UNARY_SHAPE),
    math("round", M::Round, 1, UNARY, UNARY_SHAPE),
    math("fract", M::Fract, 1, UNARY, UNARY_SHAPE),
    math("trunc", M::Trunc, 1, UNARY, UNARY_SHAPE),
    math("degrees", M::Degrees, 1, UNARY, UNARY_SHAPE),
    math("radians", M::Radians, 1, UNARY, UNARY_SHAPE),
    math("saturate", M::Saturate, 1, UNARY, UNARY_SHAPE),
    math("abs", M::Abs, 1, Rule::Signed, "(x: T) -> T, T a numeric scalar or vector"),
    math("sign", M::Sign, 1, Rule::Signed, "(x: T) -> T, T a numeric scalar or vector"),
    math(
        "count_one_bits",
        M::CountOneBits,
        1,
        Rule::Integer,
        "(x: T) -> T: the number of 1 bits, T = i32, u32 or a vector of them",
    ),
    math("reverse_bits", M::ReverseBits, 1, Rule::Integer, "(x: T) -> T: the bits in reverse order"),
    math(
        "count_leading_zeros",
        M::CountLeadingZeros,
        1,
        Rule::Integer,
        "(x: T) -> T: 0 bits above the highest 1 (32 for 0)",
    ),
    math(
        "count_trailing_zeros",
        M::CountTrailingZeros,
        1,
        Rule::Integer,
        "(x: T) -> T: 0 bits below the lowest 1 (32 for 0)",
    ),
    math(
        "first_leading_bit",
        M::FirstLeadingBit,
        1,
        Rule::Integer,
        "(x: T) -> T: index of the highest bit unlike the sign (u32: the highest 1); -1 for 0 (and -1)",
    ),
    math(
        "first_trailing_bit",
        M::FirstTrailingBit,
        1,
        Rule::Integer,
        "(x: T) -> T: index of the lowest 1 bit; -1 for 0",
    ),
    math(
        "extract_bits",
        M::ExtractBits,
        3,
        Rule::BitField,
        "(e: T, offset: u32, count: u32) -> T: bits offset.. of e, sign-extended for i32 (offset and count clamped to 32)",
    ),
    math(
        "insert_bits",
        M::InsertBits,
        4,
        Rule::BitField,
        "(e: T, newbits: T, offset: u32, count: u32) -> T: e with bits offset.. replaced by newbits' low bits",
    ),
    math("normalize", M::Normalize, 1, Rule::FloatVector, "(v: vecN<f32>) -> vecN<f32>"),
    math("length", M::Length, 1, Rule::FloatVector, "(v: T) -> f32"),
    math("dot", M::Dot, 2, Rule::VectorPair, "(a: vecN<T>, b: vecN<T>) -> T"),
    math("cross", M::Cross, 2, Rule::VectorPair, "(a: vec3<f32>, b: vec3<f32>) -> vec3<f32>"),
    math("distance", M::Distance, 2, Rule::VectorPair, "(a: T, b: T) -> f32"),
    math("min", M::Min, 2, NUMBERS, "(a: T, b: T) -> T, T a numeric scalar or vector, per component"),
    math("max", M::Max, 2, NUMBERS, "(a: T, b: T) -> T, T a numeric scalar or vector, per component"),
    math("clamp", M::Clamp, 3, NUMBERS, "(x: T, lo: T, hi: T) -> T, per component"),
    math("mix", M::Mix, 3, FLOATS, "(a: T, b: T, t: T or f32) -> T: a + (b - a) * t"),
    math("smoothstep", M::SmoothStep, 3, FLOATS, "(edge0: T, edge1: T, x: T) -> T: Hermite step, per component"),
    math("step", M::Step, 2, FLOATS, "(edge: T, x: T) -> T: 1 where x >= edge, else 0"),
    math("pow", M::Pow, 2, FLOATS, "(a: T, b: T) -> T, T = f32 or vecN<f32>"),
    math("atan2", M::Atan2, 2, FLOATS, "(a: T, b: T) -> T, T = f32 or vecN<f32>"),
    math("fma", M::Fma, 3, FLOATS, "(a: T, b: T, c: T) -> T: a * b + c"),
    math("reflect", M::Reflect, 2, Rule::VectorPair, "(i: vecN<f32>, n: vecN<f32>) -> vecN<f32>"),
    math(
        "face_forward",
        M::FaceForward,
        3,
        Rule::FaceForward,
        "(n: vecN<f32>, i: vecN<f32>, nref: vecN<f32>) -> vecN<f32>: n where dot(i, nref) < 0, else -n",
    ),
    math("refract", M::Refract, 3, Rule::Refract, "(i: vecN<f32>, n: vecN<f32>, eta: f32) -> vecN<f32>"),
    math("transpose", M::Transpose, 1, Rule::Matrix, "(m: matCxR<f32>) -> matRxC<f32>"),
    math("determinant", M::Determinant, 1, Rule::Matrix, "(m: matNxN<f32>) -> f32"),
    sig("any", Builtin::Relational(Rel::Any), 1, Rule::BoolReduce, "(v: vecN<bool>) -> bool"),
    sig("all", Builtin::Relational(Rel::All), 1, Rule::BoolReduce, "(v: vecN<bool>) -> bool"),
    sig("select", Builtin::Select, 3, Rule::Select, "(f: T, t: T, c: bool or vecN<bool>) -> T: t where c, else f"),
    sig("dpdx", Builtin::Derivative(Axis::X), 1, Rule::FloatVector, DERIVATIVE),
    sig("dpdy", Builtin::Derivative(Axis::Y), 1, Rule::FloatVector, DERIVATIVE),
    sig("fwidth", Builtin::Derivative(Axis::Width), 1, Rule::FloatVector, DERIVATIVE),
    sig(
        "sample",
        Builtin::Sample,
        2,
        Rule::Sample,
        "(t: texture, uv: vec2<f32> or vec3<f32> for cube) -> vec4<f32> (fragment stage, uniform control flow)",
    ),
    sig(
        "sample_level",
        Builtin::SampleLevel,
        3,
        Rule::Sample,
        "(t: texture, uv: vec2<f32> or vec3<f32>, lod: f32) -> vec4<f32>",
    ),
    sig(
        "sample_bias",
        Builtin::SampleBias,
        3,
        Rule::Sample,
        "(t: texture, uv: vec2<f32> or vec3<f32>, bias: f32) -> vec4<f32> (fragment stage)",
    ),
    sig(
        "sample_grad",
        Builtin::SampleGrad,
        4,
        Rule::Sample,
        "(t: texture, uv: vec2<f32>, ddx: vec2<f32>, ddy: vec2<f32>) -> vec4<f32>",
    ),
    sig(
        "texture_size",
        Builtin::TextureSize,
        1,
        Rule::TextureSize,
        "(t: texture) -> vec2<u32>: level-0 size in texels",
    ),
    sig("bitcast", Builtin::Bitcast(Scalar::U32), 1, Rule::Bitcast, "<T>(x) -> T: the same bits as i32, u32 or f32"),
    sig(
        "sample_mask",
        Builtin::SampleMask,
        1,
        Rule::SampleMask,
        "(mask: u32): the samples of the pixel this fragment covers, bit i sample i, ANDed with the \
         rasterizer's (fragment stage; the last call counts; GLSL ES, which has no sample mask, \
         discards the fragment where bit 0 is clear)",
    ),
];

/// The signature of the builtin function `name`.
pub(crate) fn signature(name: &str) -> Option<&'static Signature> {
    SIGNATURES.iter().find(|s| s.name == name)
}

/// Every builtin function name, in [`SIGNATURES`] order.
pub(crate) fn names() -> impl Iterator<Item = &'static str> {
    SIGNATURES.iter().map(|s| s.name)
}

/// Whether `name` is a builtin function.
pub fn is_builtin(name: &str) -> bool {
    signature(name).is_some()
}

/// Whether the math function `f` takes component-wise operands whose scalars lowering
/// splats to the result's width.
pub(crate) fn is_componentwise(f: M) -> bool {
    SIGNATURES.iter().any(|s| s.op == Builtin::Math(f) && matches!(s.rule, Rule::Componentwise { .. }))
}

struct Call<'c, 'm> {
    cx: &'c mut Checker<'m>,
    name: &'c str,
    span: Span,
    callee: Span,
}

impl Call<'_, '_> {
    fn fail(&mut self, msg: String) -> Ty {
        self.cx
            .err(Diagnostic::error(Code::InvalidCall, format!("invalid call to `{}`", self.name)).at(self.span, msg));
        Ty::Error
    }

    fn arity(&mut self, args: &[Expr], n: usize) -> bool {
        if args.len() == n {
            return true;
        }
        let name = self.name;
        self.cx.err(
            Diagnostic::error(
                Code::WrongArgumentCount,
                format!("`{name}` takes {n} argument(s), {} given", args.len()),
            )
            .at(self.callee, format!("expected {n}")),
        );
        false
    }

    fn not_a_texture(&mut self, arg: &Expr, message: String) -> Ty {
        self.cx.err(Diagnostic::error(Code::InvalidCall, message).at(arg.span, "not a declared texture"));
        Ty::Error
    }
}

/// Type-checks a builtin call: the table's arity, then its [`Rule`].
pub(super) fn call(
    cx: &mut Checker,
    name: &str,
    generics: &[ast::TypeExpr],
    args: Vec<Expr>,
    span: Span,
    callee: Span,
) -> Expr {
    let mut c = Call { cx, name, span, callee };
    let mut args = args;
    let Some(s) = signature(name) else {
        return Expr { kind: ExprKind::Builtin(Builtin::Select, args), ty: c.fail("unknown builtin".into()), span };
    };
    let mut op = s.op;
    let mut bitcast_width = None;
    if s.rule == Rule::Bitcast {
        match bitcast_target(generics) {
            Some((scalar, width)) => {
                op = Builtin::Bitcast(scalar);
                bitcast_width = width;
            }
            None => {
                c.cx.err(
                    Diagnostic::error(Code::InvalidCall, "`bitcast` needs a target type")
                        .at(callee, "write `bitcast<u32>(x)`, `bitcast<i32>(x)`, `bitcast<f32>(x)` or a vector of them, `bitcast<vec3<u32>>(v)`"),
                );
                return Expr { kind: ExprKind::Builtin(op, args), ty: Ty::Error, span };
            }
        }
    }
    let any_error = args.iter().any(|a| a.ty.is_error());
    let ty = if !c.arity(&args, s.arity) || any_error {
        Ty::Error
    } else {
        match s.rule {
            Rule::FloatUnary => float_unary(&mut c, &mut args),
            Rule::Componentwise { floats } => unify_componentwise(&mut c, &mut args, floats),
            Rule::Signed => signed(&mut c, &mut args),
            Rule::Integer => integer(&mut c, &mut args),
            Rule::BitField => bit_field(&mut c, &mut args),
            Rule::FloatVector => float_vector(&mut c, &mut args),
            Rule::VectorPair => vector_pair(&mut c, &mut args),
            Rule::Refract => refract(&mut c, &mut args),
            Rule::FaceForward => face_forward(&mut c, &mut args),
            Rule::Matrix => matrix(&mut c, &args),
            Rule::BoolReduce => bool_reduce(&mut c, &args),
            Rule::Select => select(&mut c, &mut args),
            Rule::Sample => sample(&mut c, &mut args, op),
            Rule::TextureSize => texture_size(&mut c, &args),
            Rule::Bitcast => bitcast(&mut c, &mut args, op, bitcast_width),
            Rule::SampleMask => sample_mask(&mut c, &mut args),
        }
    };
    Expr { kind: ExprKind::Builtin(op, args), ty, span }
}

/// Replaces `args[i]` with `f(args[i])`.
fn map_arg(args: &mut [Expr], i: usize, f: impl FnOnce(Expr) -> Expr) {
    let placeholder = Expr { kind: ExprKind::Literal(Literal::Bool(false)), ty: Ty::Error, span: Span::NONE };
    let e = std::mem::replace(&mut args[i], placeholder);
    args[i] = f(e);
}

fn float_unary(c: &mut Call, args: &mut [Expr]) -> Ty {
    map_arg(args, 0, |a| float_arg(c.cx, a));
    let t = args[0].ty.clone();
    if t.scalar() == Some(Scalar::F32) && t.width().is_some() {
        t
    } else {
        c.fail(format!("expected f32 or vecN<f32>, found {}", c.cx.ty_name(&t)))
    }
}

fn signed(c: &mut Call, args: &mut [Expr]) -> Ty {
    map_arg(args, 0, |a| c.cx.concretize(a));
    let t = args[0].ty.clone();
    let ok = t.width().is_some() && matches!(t.scalar(), Some(Scalar::F32 | Scalar::I32))
        || (c.name == "abs" && t.scalar() == Some(Scalar::U32));
    if ok {
        t
    } else {
        c.fail(format!("expected a number or vector, found {}", c.cx.ty_name(&t)))
    }
}

fn integer(c: &mut Call, args: &mut [Expr]) -> Ty {
    map_arg(args, 0, |a| c.cx.concretize(a));
    let t = args[0].ty.clone();
    if t.width().is_some() && matches!(t.scalar(), Some(Scalar::I32 | Scalar::U32)) {
        t
    } else {
        c.fail(format!("expected an i32 or u32 scalar or vector, found {}", c.cx.ty_name(&t)))
    }
}

fn bit_field(c: &mut Call, args: &mut [Expr]) -> Ty {
    let t = integer(c, args);
    if t.is_error() {
        return t;
    }
    let values = args.len() - 2;
    for i in 1..values {
        map_arg(args, i, |a| c.cx.coerce(a, &t, "`newbits`"));
    }
    for i in values..args.len() {
        let what = if i == values { "the offset" } else { "the count" };
        map_arg(args, i, |a| c.cx.coerce(a, &Ty::U32, what));
    }
    if args.iter().any(|a| a.ty.is_error()) {
        Ty::Error
    } else {
        t
    }
}

fn face_forward(c: &mut Call, args: &mut [Expr]) -> Ty {
    for i in 0..args.len() {
        map_arg(args, i, |a| float_arg(c.cx, a));
    }
    let t = args[0].ty.clone();
    let vectors = matches!(t, Ty::Vector(_, Scalar::F32)) && args.iter().all(|a| a.ty == t);
    if vectors {
        t
    } else if args.iter().any(|a| a.ty.is_error()) {
        Ty::Error
    } else {
        let found: Vec<String> = args.iter().map(|a| c.cx.ty_name(&a.ty)).collect();
        c.fail(format!("expected three float vectors of one size, found {}", found.join(", ")))
    }
}

fn float_vector(c: &mut Call, args: &mut [Expr]) -> Ty {
    map_arg(args, 0, |a| float_arg(c.cx, a));
    let t = args[0].ty.clone();
    let ok = t.scalar() == Some(Scalar::F32)
        && t.width().is_some()
        && (c.name != "normalize" || matches!(t, Ty::Vector(..)));
    match (ok, c.name) {
        (false, _) => c.fail(format!("expected a float vector, found {}", c.cx.ty_name(&t))),
        (true, "length") => Ty::F32,
        (true, _) => t,
    }
}

fn vector_pair(c: &mut Call, args: &mut Vec<Expr>) -> Ty {
    let (a, b) = (args.remove(0), args.remove(0));
    let (a, b) = c.cx.unify_pair(a, b);
    let (a, b) = (float_arg(c.cx, a), float_arg(c.cx, b));
    let t = a.ty.clone();
    let same = a.ty == b.ty;
    args.push(a);
    args.push(b);
    match (&t, same, c.name) {
        (Ty::Vector(_, s), true, "dot") if s.is_numeric() => Ty::Scalar(*s),
        (Ty::Vector(3, Scalar::F32), true, "cross") => Ty::vec(3),
        (Ty::Vector(_, Scalar::F32) | Ty::Scalar(Scalar::F32), true, "distance") => Ty::F32,
        (Ty::Vector(_, Scalar::F32), true, "reflect") => t.clone(),
        _ => {
            let want = if c.name == "cross" { "vec3<f32>" } else { "vectors of the same type" };
            let (x, y) = (c.cx.ty_name(&args[0].ty), c.cx.ty_name(&args[1].ty));
            c.fail(format!("expected two {want}, found {x} and {y}"))
        }
    }
}

fn refract(c: &mut Call, args: &mut [Expr]) -> Ty {
    map_arg(args, 2, |eta| c.cx.coerce(eta, &Ty::F32, "`eta`"));
    if matches!(args[0].ty, Ty::Vector(_, Scalar::F32)) && args[0].ty == args[1].ty {
        args[0].ty.clone()
    } else {
        c.fail("expected refract(vecN<f32>, vecN<f32>, f32)".into())
    }
}

fn matrix(c: &mut Call, args: &[Expr]) -> Ty {
    match (&args[0].ty, c.name) {
        (Ty::Matrix(cc, r), "transpose") => Ty::Matrix(*r, *cc),
        (Ty::Matrix(cc, r), _) if cc == r => Ty::F32,
        _ => c.fail("expected a matrix (square for determinant)".into()),
    }
}

fn bool_reduce(c: &mut Call, args: &[Expr]) -> Ty {
    match &args[0].ty {
        Ty::Vector(_, Scalar::Bool) | Ty::Scalar(Scalar::Bool) => Ty::BOOL,
        t => {
            let t = c.cx.ty_name(t);
            c.fail(format!("expected a bool vector, found {t}"))
        }
    }
}

fn select(c: &mut Call, args: &mut Vec<Expr>) -> Ty {
    let cond = args.remove(2);
    let (f, t) = (args.remove(0), args.remove(0));
    let (f, t) = c.cx.unify_pair(f, t);
    let (f, t) = (c.cx.concretize(f), c.cx.concretize(t));
    let ty = f.ty.clone();
    let ok = f.ty == t.ty
        && f.ty.width().is_some()
        && (cond.ty == Ty::BOOL || cond.ty == Ty::with_width(Scalar::Bool, f.ty.width().unwrap_or(1)));
    *args = vec![f, t, cond];
    if ok {
        ty
    } else {
        c.fail("expected select(false_value, true_value, condition) of matching widths".into())
    }
}

fn sample(c: &mut Call, args: &mut [Expr], op: Builtin) -> Ty {
    let coord = match (&args[0].kind, &args[0].ty) {
        (ExprKind::Texture(_) | ExprKind::Engine(EngineGlobal::Environment), Ty::Texture2d) => Ty::vec(2),
        (ExprKind::Texture(_), Ty::TextureCube) => Ty::vec(3),
        _ => {
            let message = format!("the first argument of `{}` must be a texture", c.name);
            return c.not_a_texture(&args[0], message);
        }
    };
    map_arg(args, 1, |uv| c.cx.coerce(uv, &coord, "the texture coordinate"));
    let want = if op == Builtin::SampleGrad { coord.clone() } else { Ty::F32 };
    for i in 2..args.len() {
        map_arg(args, i, |a| c.cx.coerce(a, &want, "this argument"));
    }
    Ty::vec(4)
}

fn texture_size(c: &mut Call, args: &[Expr]) -> Ty {
    if matches!(args[0].kind, ExprKind::Texture(_) | ExprKind::Engine(EngineGlobal::Environment)) {
        Ty::Vector(2, Scalar::U32)
    } else {
        c.not_a_texture(&args[0], "`texture_size` takes a texture".into())
    }
}

/// `sample_mask(mask)`: a `u32` in, no value out.
fn sample_mask(c: &mut Call, args: &mut [Expr]) -> Ty {
    map_arg(args, 0, |a| c.cx.coerce(a, &Ty::U32, "the mask"));
    let t = args[0].ty.clone();
    match t {
        Ty::Scalar(Scalar::U32) => Ty::Void,
        _ if t.is_error() => Ty::Error,
        _ => c.fail(format!("expected u32, found {}", c.cx.ty_name(&t))),
    }
}

/// The scalar of `bitcast<T>`: `f32`, `i32` or `u32`.
/// The target of `bitcast<T>`: `f32`, `i32` or `u32`, or a vector of one (`vec3<u32>`,
/// WGSL's spelling for a vector argument), as its scalar and width.
fn bitcast_target(generics: &[ast::TypeExpr]) -> Option<(Scalar, Option<u8>)> {
    let scalar = |name: &str| match name {
        "f32" => Some(Scalar::F32),
        "i32" => Some(Scalar::I32),
        "u32" => Some(Scalar::U32),
        _ => None,
    };
    let [t] = generics else { return None };
    let name = t.name.name.as_str();
    let width = match name {
        "vec2" => 2,
        "vec3" => 3,
        "vec4" => 4,
        _ => return scalar(name).map(|s| (s, None)),
    };
    match t.args.as_slice() {
        [ast::TypeArg::Type(inner)] if inner.args.is_empty() => scalar(&inner.name.name).map(|s| (s, Some(width))),
        _ => None,
    }
}

/// `bitcast<T>(x)`: T a scalar (the argument's width is kept) or a vector of the
/// argument's width.
fn bitcast(c: &mut Call, args: &mut [Expr], op: Builtin, target_width: Option<u8>) -> Ty {
    let Builtin::Bitcast(s) = op else { return c.fail("bitcast without a target type".into()) };
    map_arg(args, 0, |a| c.cx.concretize(a));
    match (args[0].ty.width(), target_width) {
        (Some(w), Some(t)) if w != t && args[0].ty.scalar() != Some(Scalar::Bool) => {
            let found = c.cx.ty_name(&args[0].ty);
            c.fail(format!("a vec{t} target needs a vec{t} argument, found {found}"))
        }
        (Some(w), _) if args[0].ty.scalar() != Some(Scalar::Bool) => Ty::with_width(s, w),
        _ => c.fail("expected a 32-bit scalar or vector".into()),
    }
}

fn float_arg(cx: &mut Checker, e: Expr) -> Expr {
    if e.ty.is_abstract() {
        cx.coerce(e, &Ty::F32, "this argument")
    } else {
        e
    }
}

/// Unifies the arguments of a component-wise builtin: one scalar type, the widest width
/// (scalars are splatted by lowering). Returns the result type.
fn unify_componentwise(c: &mut Call, args: &mut [Expr], floats: bool) -> Ty {
    let concrete = args.iter().filter(|a| !a.ty.is_abstract()).filter_map(|a| a.ty.scalar()).next();
    let s = match (concrete, floats) {
        (_, true) => Scalar::F32,
        (Some(s), false) => s,
        (None, false) => {
            if args.iter().any(|a| a.ty == Ty::AbstractFloat) {
                Scalar::F32
            } else {
                Scalar::I32
            }
        }
    };
    for i in 0..args.len() {
        if args[i].ty.is_abstract() {
            map_arg(args, i, |e| c.cx.coerce(e, &Ty::Scalar(s), "this argument"));
        }
    }
    let width = args.iter().filter_map(|a| a.ty.width()).max().unwrap_or(1);
    let ok = args.iter().all(|a| a.ty.scalar() == Some(s) && matches!(a.ty.width(), Some(w) if w == 1 || w == width))
        && s != Scalar::Bool;
    if !ok {
        let found: Vec<String> = args.iter().map(|a| c.cx.ty_name(&a.ty)).collect();
        let want = if floats { "f32 or vecN<f32>" } else { "numbers or vectors of one scalar type" };
        return c.fail(format!("expected {want}, found ({})", found.join(", ")));
    }
    Ty::with_width(s, width)
}

/// Type-checks `T(args)` for a built-in or struct type `T`.
pub(super) fn construct(cx: &mut Checker, ty: Ty, args: Vec<Expr>, span: Span, callee: Span) -> Expr {
    let mk = |kind, ty| Expr { kind, ty, span };
    if args.iter().any(|a| a.ty.is_error()) {
        return mk(ExprKind::Construct(args), Ty::Error);
    }
    let c = Construct { ty: ty.clone(), span };
    match ty.clone() {
        Ty::Scalar(s) => c.scalar(cx, s, args),
        Ty::Vector(n, s) => c.vector(cx, n, s, args),
        Ty::Matrix(_, _) | Ty::Struct(_) if args.is_empty() => mk(ExprKind::Construct(args), ty),
        Ty::Matrix(cols, r) => {
            if args.len() != cols as usize || args.iter().any(|a| a.ty != Ty::vec(r)) {
                return c.fail(cx, format!("expected {cols} columns of vec{r}<f32>"));
            }
            mk(ExprKind::Construct(args), ty)
        }
        Ty::Struct(id) => {
            let fields = cx.structs[id].fields.clone();
            if args.len() != fields.len() {
                let names: Vec<&str> = fields.iter().map(|(n, _)| n.as_str()).collect();
                return c.fail(cx, format!("expected {} values ({}) or none", fields.len(), names.join(", ")));
            }
            let out =
                args.into_iter().zip(&fields).map(|(a, (n, t))| cx.coerce(a, t, &format!("field `{n}`"))).collect();
            mk(ExprKind::Construct(out), ty)
        }
        _ => {
            let t = cx.ty_name(&ty);
            cx.err(
                Diagnostic::error(Code::InvalidConstructor, format!("{t} cannot be constructed"))
                    .at(callee, "declare a `var` of this type instead"),
            );
            mk(ExprKind::Construct(args), Ty::Error)
        }
    }
}

/// One constructor call being checked: the type built and the call's span.
struct Construct {
    ty: Ty,
    span: Span,
}

impl Construct {
    fn mk(&self, kind: ExprKind, ty: Ty) -> Expr {
        Expr { kind, ty, span: self.span }
    }

    fn fail(&self, cx: &mut Checker, msg: String) -> Expr {
        let t = cx.ty_name(&self.ty);
        cx.err(
            Diagnostic::error(Code::InvalidConstructor, format!("cannot construct {t} from these arguments"))
                .at(self.span, msg),
        );
        self.mk(ExprKind::Construct(Vec::new()), Ty::Error)
    }

    /// A conversion to scalar `s` (an abstract literal takes the type directly).
    fn scalar(&self, cx: &mut Checker, s: Scalar, args: Vec<Expr>) -> Expr {
        let Ok([a]) = <[Expr; 1]>::try_from(args) else {
            return self.fail(cx, "a conversion takes one argument".into());
        };
        // An abstract literal takes the type directly, but a float one converted to an
        // integer is a conversion (WGSL: `i32(1.5)` is 1), of the literal as an f32.
        let float_to_int = a.ty == Ty::AbstractFloat && s.is_integer();
        if a.ty.is_abstract()
            && s != Scalar::Bool
            && !float_to_int
            && matches!(a.kind, ExprKind::Literal(_) | ExprKind::Unary(..))
        {
            return cx.coerce(a, &Ty::Scalar(s), "the conversion");
        }
        let a = cx.concretize(a);
        match a.ty {
            Ty::Scalar(_) => self.mk(ExprKind::Convert(Box::new(a)), self.ty.clone()),
            ref t => {
                let t = cx.ty_name(t);
                self.fail(cx, format!("expected a scalar, found {t}"))
            }
        }
    }

    /// `vecN<s>(...)`: none (zero), one scalar (splat) or vector (conversion), or components
    /// adding up to N.
    fn vector(&self, cx: &mut Checker, n: u8, s: Scalar, args: Vec<Expr>) -> Expr {
        let ty = self.ty.clone();
        if args.is_empty() {
            return self.mk(ExprKind::Construct(args), ty);
        }
        if args.len() == 1 {
            let a = args.into_iter().next().expect("one argument");
            let a = if a.ty.is_abstract() { cx.coerce(a, &Ty::Scalar(s), "the component") } else { a };
            return match a.ty.clone() {
                Ty::Scalar(x) if x == s => self.mk(ExprKind::Construct(vec![a]), ty),
                Ty::Scalar(_) => {
                    let conv = Expr { kind: ExprKind::Convert(Box::new(a)), ty: Ty::Scalar(s), span: self.span };
                    self.mk(ExprKind::Construct(vec![conv]), ty)
                }
                Ty::Vector(m, x) if m == n && x == s => a,
                Ty::Vector(m, _) if m == n => self.mk(ExprKind::Convert(Box::new(a)), ty),
                t => {
                    let t = cx.ty_name(&t);
                    self.fail(cx, format!("expected a scalar or a vec{n}, found {t}"))
                }
            };
        }
        let mut out = Vec::new();
        let mut total = 0u8;
        for a in args {
            let a = if a.ty.is_abstract() { cx.coerce(a, &Ty::Scalar(s), "the component") } else { a };
            match a.ty {
                Ty::Scalar(x) if x == s => total += 1,
                Ty::Vector(m, x) if x == s => total += m,
                ref t => {
                    let t = cx.ty_name(t);
                    cx.err(
                        Diagnostic::error(
                            Code::TypeMismatch,
                            format!("expected components of {}, found {t}", s.name()),
                        )
                        .at(a.span, "wrong component type"),
                    );
                    return self.mk(ExprKind::Construct(out), Ty::Error);
                }
            }
            out.push(a);
        }
        if total != n {
            return self.fail(cx, format!("vec{n} needs {n} components, {total} given"));
        }
        self.mk(ExprKind::Construct(out), ty)
    }
}
