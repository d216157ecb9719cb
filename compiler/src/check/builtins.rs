//! Builtin functions and type constructors: their signatures, checked once here.

use super::typed::*;
use super::Checker;
use crate::diag::{Code, Diagnostic, Span};
use crate::dsl::ast;
use naga::MathFunction as M;

/// Every builtin function name the DSL knows.
pub const NAMES: &[&str] = &[
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "sinh",
    "cosh",
    "tanh",
    "asinh",
    "acosh",
    "atanh",
    "exp",
    "exp2",
    "log",
    "log2",
    "sqrt",
    "inverse_sqrt",
    "floor",
    "ceil",
    "round",
    "fract",
    "trunc",
    "degrees",
    "radians",
    "saturate",
    "abs",
    "sign",
    "normalize",
    "length",
    "dot",
    "cross",
    "distance",
    "min",
    "max",
    "clamp",
    "mix",
    "smoothstep",
    "step",
    "pow",
    "atan2",
    "fma",
    "reflect",
    "refract",
    "transpose",
    "determinant",
    "any",
    "all",
    "select",
    "dpdx",
    "dpdy",
    "fwidth",
    "sample",
    "sample_level",
    "sample_bias",
    "sample_grad",
    "texture_size",
    "bitcast",
];

pub fn is_builtin(name: &str) -> bool {
    NAMES.contains(&name)
}

fn float_unary(name: &str) -> Option<M> {
    Some(match name {
        "sin" => M::Sin,
        "cos" => M::Cos,
        "tan" => M::Tan,
        "asin" => M::Asin,
        "acos" => M::Acos,
        "atan" => M::Atan,
        "sinh" => M::Sinh,
        "cosh" => M::Cosh,
        "tanh" => M::Tanh,
        "asinh" => M::Asinh,
        "acosh" => M::Acosh,
        "atanh" => M::Atanh,
        "exp" => M::Exp,
        "exp2" => M::Exp2,
        "log" => M::Log,
        "log2" => M::Log2,
        "sqrt" => M::Sqrt,
        "inverse_sqrt" => M::InverseSqrt,
        "floor" => M::Floor,
        "ceil" => M::Ceil,
        "round" => M::Round,
        "fract" => M::Fract,
        "trunc" => M::Trunc,
        "degrees" => M::Degrees,
        "radians" => M::Radians,
        "saturate" => M::Saturate,
        _ => return None,
    })
}

/// Component-wise functions of several arguments: (function, arity, floats only).
fn componentwise(name: &str) -> Option<(M, usize, bool)> {
    Some(match name {
        "min" => (M::Min, 2, false),
        "max" => (M::Max, 2, false),
        "clamp" => (M::Clamp, 3, false),
        "mix" => (M::Mix, 3, true),
        "smoothstep" => (M::SmoothStep, 3, true),
        "step" => (M::Step, 2, true),
        "pow" => (M::Pow, 2, true),
        "atan2" => (M::Atan2, 2, true),
        "fma" => (M::Fma, 3, true),
        _ => return None,
    })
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
}

/// Type-checks a builtin call.
pub(super) fn call(
    cx: &mut Checker,
    name: &str,
    generics: &[ast::TypeExpr],
    args: Vec<Expr>,
    span: Span,
    callee: Span,
) -> Expr {
    let mut c = Call { cx, name, span, callee };
    let any_error = args.iter().any(|a| a.ty.is_error());
    let mut args = args;
    let (builtin, ty) = if let Some(f) = float_unary(name) {
        if !c.arity(&args, 1) || any_error {
            (Builtin::Math(f), Ty::Error)
        } else {
            let a = args.remove(0);
            args.insert(0, float_arg(c.cx, a));
            let t = args[0].ty.clone();
            let ty = if t.scalar() == Some(Scalar::F32) && t.width().is_some() {
                t
            } else {
                c.fail(format!("expected f32 or vecN<f32>, found {}", c.cx.ty_name(&t)))
            };
            (Builtin::Math(f), ty)
        }
    } else if let Some((f, n, floats)) = componentwise(name) {
        if !c.arity(&args, n) || any_error {
            (Builtin::Math(f), Ty::Error)
        } else {
            let ty = unify_componentwise(&mut c, &mut args, floats);
            (Builtin::Math(f), ty)
        }
    } else {
        match name {
            "abs" | "sign" => {
                let f = if name == "abs" { M::Abs } else { M::Sign };
                if !c.arity(&args, 1) || any_error {
                    (Builtin::Math(f), Ty::Error)
                } else {
                    let a = c.cx.concretize(args.remove(0));
                    let t = a.ty.clone();
                    args.push(a);
                    let ok = t.width().is_some() && matches!(t.scalar(), Some(Scalar::F32 | Scalar::I32))
                        || (name == "abs" && t.scalar() == Some(Scalar::U32));
                    let ty =
                        if ok { t } else { c.fail(format!("expected a number or vector, found {}", c.cx.ty_name(&t))) };
                    (Builtin::Math(f), ty)
                }
            }
            "normalize" | "length" | "dpdx" | "dpdy" | "fwidth" => {
                let b = match name {
                    "normalize" => Builtin::Math(M::Normalize),
                    "length" => Builtin::Math(M::Length),
                    "dpdx" => Builtin::Derivative(naga::DerivativeAxis::X),
                    "dpdy" => Builtin::Derivative(naga::DerivativeAxis::Y),
                    _ => Builtin::Derivative(naga::DerivativeAxis::Width),
                };
                if !c.arity(&args, 1) || any_error {
                    (b, Ty::Error)
                } else {
                    let a = args.remove(0);
                    args.insert(0, float_arg(c.cx, a));
                    let t = args[0].ty.clone();
                    let ok = t.scalar() == Some(Scalar::F32)
                        && t.width().is_some()
                        && (name != "normalize" || matches!(t, Ty::Vector(..)));
                    let ty = match (ok, name) {
                        (false, _) => c.fail(format!("expected a float vector, found {}", c.cx.ty_name(&t))),
                        (true, "length") => Ty::F32,
                        (true, _) => t,
                    };
                    (b, ty)
                }
            }
            "dot" | "cross" | "distance" | "reflect" => {
                let f = match name {
                    "dot" => M::Dot,
                    "cross" => M::Cross,
                    "distance" => M::Distance,
                    _ => M::Reflect,
                };
                if !c.arity(&args, 2) || any_error {
                    (Builtin::Math(f), Ty::Error)
                } else {
                    let (a, b) = (args.remove(0), args.remove(0));
                    let (a, b) = c.cx.unify_pair(a, b);
                    let (a, b) = (float_arg(c.cx, a), float_arg(c.cx, b));
                    let t = a.ty.clone();
                    let same = a.ty == b.ty;
                    args.push(a);
                    args.push(b);
                    let ty = match (&t, same, name) {
                        (Ty::Vector(_, s), true, "dot") if s.is_numeric() => Ty::Scalar(*s),
                        (Ty::Vector(3, Scalar::F32), true, "cross") => Ty::vec(3),
                        (Ty::Vector(_, Scalar::F32) | Ty::Scalar(Scalar::F32), true, "distance") => Ty::F32,
                        (Ty::Vector(_, Scalar::F32), true, "reflect") => t.clone(),
                        _ => c.fail(format!(
                            "expected two {}, found {} and {}",
                            if name == "cross" { "vec3<f32>" } else { "vectors of the same type" },
                            c.cx.ty_name(&args[0].ty),
                            c.cx.ty_name(&args[1].ty)
                        )),
                    };
                    (Builtin::Math(f), ty)
                }
            }
            "refract" => {
                if !c.arity(&args, 3) || any_error {
                    (Builtin::Math(M::Refract), Ty::Error)
                } else {
                    let eta = c.cx.coerce(args.remove(2), &Ty::F32, "`eta`");
                    args.push(eta);
                    let ok = matches!(args[0].ty, Ty::Vector(_, Scalar::F32)) && args[0].ty == args[1].ty;
                    let ty = if ok {
                        args[0].ty.clone()
                    } else {
                        c.fail("expected refract(vecN<f32>, vecN<f32>, f32)".into())
                    };
                    (Builtin::Math(M::Refract), ty)
                }
            }
            "transpose" | "determinant" => {
                let f = if name == "transpose" { M::Transpose } else { M::Determinant };
                if !c.arity(&args, 1) || any_error {
                    (Builtin::Math(f), Ty::Error)
                } else {
                    let ty = match (&args[0].ty, name) {
                        (Ty::Matrix(cc, r), "transpose") => Ty::Matrix(*r, *cc),
                        (Ty::Matrix(cc, r), _) if cc == r => Ty::F32,
                        _ => c.fail("expected a matrix (square for determinant)".into()),
                    };
                    (Builtin::Math(f), ty)
                }
            }
            "any" | "all" => {
                let f = if name == "any" { naga::RelationalFunction::Any } else { naga::RelationalFunction::All };
                if !c.arity(&args, 1) || any_error {
                    (Builtin::Relational(f), Ty::Error)
                } else {
                    let ty = match &args[0].ty {
                        Ty::Vector(_, Scalar::Bool) | Ty::Scalar(Scalar::Bool) => Ty::BOOL,
                        t => {
                            let t = c.cx.ty_name(t);
                            c.fail(format!("expected a bool vector, found {t}"))
                        }
                    };
                    (Builtin::Relational(f), ty)
                }
            }
            "select" => {
                if !c.arity(&args, 3) || any_error {
                    (Builtin::Select, Ty::Error)
                } else {
                    let cond = args.remove(2);
                    let (f, t) = (args.remove(0), args.remove(0));
                    let (f, t) = c.cx.unify_pair(f, t);
                    let (f, t) = (c.cx.concretize(f), c.cx.concretize(t));
                    let ty = f.ty.clone();
                    let ok = f.ty == t.ty
                        && f.ty.width().is_some()
                        && (cond.ty == Ty::BOOL || cond.ty == Ty::with_width(Scalar::Bool, f.ty.width().unwrap_or(1)));
                    args = vec![f, t, cond];
                    let ty = if ok {
                        ty
                    } else {
                        c.fail("expected select(false_value, true_value, condition) of matching widths".into())
                    };
                    (Builtin::Select, ty)
                }
            }
            "sample" | "sample_level" | "sample_bias" | "sample_grad" => {
                let (b, extra) = match name {
                    "sample" => (Builtin::Sample, 0),
                    "sample_level" => (Builtin::SampleLevel, 1),
                    "sample_bias" => (Builtin::SampleBias, 1),
                    _ => (Builtin::SampleGrad, 2),
                };
                if !c.arity(&args, 2 + extra) || any_error {
                    (b, Ty::Error)
                } else {
                    let coord = match (&args[0].kind, &args[0].ty) {
                        (ExprKind::Texture(_) | ExprKind::Engine(EngineGlobal::Environment), Ty::Texture2d) => {
                            Some(Ty::vec(2))
                        }
                        (ExprKind::Texture(_), Ty::TextureCube) => Some(Ty::vec(3)),
                        _ => None,
                    };
                    match coord {
                        None => {
                            let sp = args[0].span;
                            c.cx.err(
                                Diagnostic::error(
                                    Code::InvalidCall,
                                    format!("the first argument of `{name}` must be a texture"),
                                )
                                .at(sp, "not a declared texture"),
                            );
                            (b, Ty::Error)
                        }
                        Some(ct) => {
                            let uv = args.remove(1);
                            args.insert(1, c.cx.coerce(uv, &ct, "the texture coordinate"));
                            for i in 2..args.len() {
                                let want = if b == Builtin::SampleGrad { ct.clone() } else { Ty::F32 };
                                let a = args.remove(i);
                                args.insert(i, c.cx.coerce(a, &want, "this argument"));
                            }
                            (b, Ty::vec(4))
                        }
                    }
                }
            }
            "texture_size" => {
                if !c.arity(&args, 1) || any_error {
                    (Builtin::TextureSize, Ty::Error)
                } else if matches!(args[0].kind, ExprKind::Texture(_) | ExprKind::Engine(EngineGlobal::Environment)) {
                    (Builtin::TextureSize, Ty::Vector(2, Scalar::U32))
                } else {
                    let sp = args[0].span;
                    c.cx.err(
                        Diagnostic::error(Code::InvalidCall, "`texture_size` takes a texture")
                            .at(sp, "not a declared texture"),
                    );
                    (Builtin::TextureSize, Ty::Error)
                }
            }
            "bitcast" => {
                let target = match generics {
                    [t] => match t.name.name.as_str() {
                        "f32" => Some(Scalar::F32),
                        "i32" => Some(Scalar::I32),
                        "u32" => Some(Scalar::U32),
                        _ => None,
                    },
                    _ => None,
                };
                match target {
                    None => {
                        c.cx.err(
                            Diagnostic::error(Code::InvalidCall, "`bitcast` needs a target type")
                                .at(callee, "write `bitcast<u32>(x)`, `bitcast<i32>(x)` or `bitcast<f32>(x)`"),
                        );
                        (Builtin::Bitcast(Scalar::U32), Ty::Error)
                    }
                    Some(s) => {
                        if !c.arity(&args, 1) || any_error {
                            (Builtin::Bitcast(s), Ty::Error)
                        } else {
                            let a = args.remove(0);
                            args.insert(0, c.cx.concretize(a));
                            let ty = match args[0].ty.width() {
                                Some(w) if args[0].ty.scalar() != Some(Scalar::Bool) => Ty::with_width(s, w),
                                _ => c.fail("expected a 32-bit scalar or vector".into()),
                            };
                            (Builtin::Bitcast(s), ty)
                        }
                    }
                }
            }
            _ => (Builtin::Select, c.fail("unknown builtin".into())),
        }
    };
    Expr { kind: ExprKind::Builtin(builtin, args), ty, span }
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
    for a in args.iter_mut() {
        if a.ty.is_abstract() {
            let e = std::mem::replace(
                a,
                Expr { kind: ExprKind::Literal(Literal::Bool(false)), ty: Ty::Error, span: Span::NONE },
            );
            *a = c.cx.coerce(e, &Ty::Scalar(s), "this argument");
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
    let fail = |cx: &mut Checker, msg: String| {
        let t = cx.ty_name(&ty);
        cx.err(
            Diagnostic::error(Code::InvalidConstructor, format!("cannot construct {t} from these arguments"))
                .at(span, msg),
        );
        Expr { kind: ExprKind::Construct(Vec::new()), ty: Ty::Error, span }
    };
    match ty.clone() {
        Ty::Scalar(s) => {
            if args.len() != 1 {
                return fail(cx, "a conversion takes one argument".into());
            }
            let a = args.into_iter().next().expect("one argument");
            if a.ty.is_abstract() {
                if let ExprKind::Literal(_) | ExprKind::Unary(..) = a.kind {
                    let target = if s == Scalar::Bool { Ty::BOOL } else { Ty::Scalar(s) };
                    if s != Scalar::Bool {
                        return cx.coerce(a, &target, "the conversion");
                    }
                }
            }
            let a = cx.concretize(a);
            match a.ty {
                Ty::Scalar(_) => mk(ExprKind::Convert(Box::new(a)), ty),
                ref t => {
                    let t = cx.ty_name(t);
                    fail(cx, format!("expected a scalar, found {t}"))
                }
            }
        }
        Ty::Vector(n, s) => {
            if args.is_empty() {
                return mk(ExprKind::Construct(args), ty);
            }
            if args.len() == 1 {
                let a = args.into_iter().next().expect("one argument");
                let a = if a.ty.is_abstract() { cx.coerce(a, &Ty::Scalar(s), "the component") } else { a };
                return match a.ty.clone() {
                    Ty::Scalar(x) if x == s => mk(ExprKind::Construct(vec![a]), ty),
                    Ty::Scalar(_) => {
                        let conv = Expr { kind: ExprKind::Convert(Box::new(a)), ty: Ty::Scalar(s), span };
                        mk(ExprKind::Construct(vec![conv]), ty)
                    }
                    Ty::Vector(m, x) if m == n && x == s => a,
                    Ty::Vector(m, _) if m == n => mk(ExprKind::Convert(Box::new(a)), ty),
                    t => {
                        let t = cx.ty_name(&t);
                        fail(cx, format!("expected a scalar or a vec{n}, found {t}"))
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
                        let sp = a.span;
                        cx.err(
                            Diagnostic::error(
                                Code::TypeMismatch,
                                format!("expected components of {}, found {t}", s.name()),
                            )
                            .at(sp, "wrong component type"),
                        );
                        return mk(ExprKind::Construct(out), Ty::Error);
                    }
                }
                out.push(a);
            }
            if total != n {
                return fail(cx, format!("vec{n} needs {n} components, {total} given"));
            }
            mk(ExprKind::Construct(out), ty)
        }
        Ty::Matrix(c, r) => {
            if args.is_empty() {
                return mk(ExprKind::Construct(args), ty);
            }
            if args.len() != c as usize || args.iter().any(|a| a.ty != Ty::vec(r)) {
                return fail(cx, format!("expected {c} columns of vec{r}<f32>"));
            }
            mk(ExprKind::Construct(args), ty)
        }
        Ty::Struct(id) => {
            let fields = cx.structs[id].fields.clone();
            if args.is_empty() {
                return mk(ExprKind::Construct(args), ty);
            }
            if args.len() != fields.len() {
                let names: Vec<&str> = fields.iter().map(|(n, _)| n.as_str()).collect();
                return fail(cx, format!("expected {} values ({}) or none", fields.len(), names.join(", ")));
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
