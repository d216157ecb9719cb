//! Constant evaluation of typed expressions built from literals only, to refuse at check
//! time what WGSL refuses when a shader is created: WGSL evaluates every expression of
//! constants (`sqrt(-1.0)`, `1e38 * 10.0`, `exp(100.0)`) while the shader is compiled, and
//! a NaN, an infinity or an integer overflow there is an error. SPIR-V, GLSL, HLSL and MSL
//! would accept the same text, so only this check keeps the WGSL output valid.
//!
//! Values are computed in f64 per component; a float result must be finite and within
//! f32, an integer one within its type. Expressions this module cannot evaluate (anything
//! reading a variable, a parameter or a texture, matrices, structs) are left alone, and so
//! are constant trees deeper than [`MAX_DEPTH`] (the evaluation recurses on a stack that the
//! checker's own walk already uses); the build's WGSL re-check still refuses those.

use super::typed::{Builtin, Expr, ExprKind, Literal, Scalar, Ty};
use crate::dsl::ast::{self, BinOp, UnOp};
use naga::MathFunction as M;

/// What is wrong with `e` when its operands are fine constants but its own value is not
/// representable, e.g. `"is NaN"`; `None` otherwise (also when it is not a constant).
pub(crate) fn problem(e: &Expr) -> Option<String> {
    if !matches!(
        e.kind,
        ExprKind::Unary(..)
            | ExprKind::Binary(..)
            | ExprKind::Builtin(..)
            | ExprKind::Construct(..)
            | ExprKind::Convert(..)
    ) {
        return None;
    }
    let kind = kind_of(&e.ty)?;
    let values = node(e, MAX_DEPTH)?;
    out_of_range(kind, &values)
}

/// For `clamp(e, low, high)` whose bounds are both constants: the first component where
/// `low` is above `high`, as (low, high). WGSL refuses such a call when it creates the shader,
/// whether or not `e` is a constant (naga's front end only when all three are).
pub(crate) fn reversed_clamp(e: &Expr) -> Option<(f64, f64)> {
    let ExprKind::Builtin(Builtin::Math(M::Clamp), args) = &e.kind else { return None };
    let [_, low, high] = args.as_slice() else { return None };
    let (low, high) = (eval(low, MAX_DEPTH)?, eval(high, MAX_DEPTH)?);
    let n = low.len().max(high.len());
    (0..n).map(|i| (component(&low, i), component(&high, i))).find(|(l, h)| l > h)
}

/// Component `i` of `v`, a scalar broadcast over any `i`.
fn component(v: &[f64], i: usize) -> f64 {
    if v.len() == 1 {
        v[0]
    } else {
        v.get(i).copied().unwrap_or(f64::NAN)
    }
}

/// How deep below an expression its constant operands are evaluated.
pub(crate) const MAX_DEPTH: u32 = 48;

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Float,
    I32,
    U32,
}

fn kind_of(ty: &Ty) -> Option<Kind> {
    let s = match ty {
        Ty::AbstractFloat => return Some(Kind::Float),
        Ty::AbstractInt => return Some(Kind::I32),
        Ty::Scalar(s) | Ty::Vector(_, s) => *s,
        _ => return None,
    };
    match s {
        Scalar::F32 => Some(Kind::Float),
        Scalar::I32 => Some(Kind::I32),
        Scalar::U32 => Some(Kind::U32),
        _ => None,
    }
}

fn out_of_range(kind: Kind, values: &[f64]) -> Option<String> {
    for v in values {
        let bad = match kind {
            Kind::Float if v.is_nan() => Some("is NaN".to_string()),
            Kind::Float if v.is_infinite() || v.abs() > f32::MAX as f64 => {
                Some("is infinite or too large for f32".to_string())
            }
            Kind::I32 if *v < i32::MIN as f64 || *v > i32::MAX as f64 => Some(format!("{v} overflows i32")),
            Kind::U32 if *v < 0.0 || *v > u32::MAX as f64 => Some(format!("{v} overflows u32")),
            _ => None,
        };
        if bad.is_some() {
            return bad;
        }
    }
    None
}

/// The components of a constant expression whose every part is representable, looking at
/// most `budget` levels down.
fn eval(e: &Expr, budget: u32) -> Option<Vec<f64>> {
    let values = node(e, budget.checked_sub(1)?)?;
    match kind_of(&e.ty) {
        Some(kind) if out_of_range(kind, &values).is_some() => None,
        _ => Some(values),
    }
}

/// The components of `e`, computed from its operands' [`eval`]uated values.
fn node(e: &Expr, budget: u32) -> Option<Vec<f64>> {
    let eval = |x: &Expr| eval(x, budget);
    Some(match &e.kind {
        ExprKind::Literal(l) => vec![match *l {
            Literal::F32(v) => v as f64,
            Literal::I32(v) => v as f64,
            Literal::U32(v) => v as f64,
            _ => return None,
        }],
        ExprKind::Unary(UnOp::Neg, x) => eval(x)?.into_iter().map(|v| -v).collect(),
        ExprKind::Binary(op, a, b) => {
            if matches!(a.ty, Ty::Matrix(..)) || matches!(b.ty, Ty::Matrix(..)) {
                return None;
            }
            let int = matches!(kind_of(&e.ty)?, Kind::I32 | Kind::U32);
            let f = |x: f64, y: f64| -> Option<f64> {
                Some(match op {
                    BinOp::Add => x + y,
                    BinOp::Sub => x - y,
                    BinOp::Mul => x * y,
                    // Division by the constant 0 has its own diagnostic.
                    BinOp::Div if y == 0.0 => return None,
                    BinOp::Div if int => (x / y).trunc(),
                    BinOp::Div => x / y,
                    _ => return None,
                })
            };
            zip(&eval(a)?, &eval(b)?, f)?
        }
        ExprKind::Construct(parts) => {
            let Ty::Vector(n, _) = e.ty else { return None };
            let mut out = Vec::new();
            for p in parts {
                out.extend(eval(p)?);
            }
            if out.len() == 1 {
                out = vec![out[0]; n as usize];
            }
            out
        }
        ExprKind::Convert(x) => {
            let (from, to) = (kind_of(&x.ty)?, kind_of(&e.ty)?);
            let concrete = !x.ty.is_abstract();
            let wrap = 4_294_967_296.0;
            eval(x)?
                .into_iter()
                .map(|v| match (from, to) {
                    // WGSL converts a concrete i32 to u32, and back, by keeping the bits;
                    // an abstract integer must fit.
                    (Kind::I32, Kind::U32) if concrete && v < 0.0 => v + wrap,
                    (Kind::U32, Kind::I32) if concrete && v > i32::MAX as f64 => v - wrap,
                    // A float toward zero, clamped into the integer type (naga's evaluator,
                    // which the build replays, saturates as Rust's `as` does).
                    (Kind::Float, Kind::I32) => v.trunc().clamp(i32::MIN as f64, i32::MAX as f64),
                    (Kind::Float, Kind::U32) => v.trunc().clamp(0.0, u32::MAX as f64),
                    (_, Kind::I32 | Kind::U32) => v.trunc(),
                    _ => v,
                })
                .collect()
        }
        ExprKind::Swizzle(x, comps) => {
            let v = eval(x)?;
            comps.iter().map(|&c| v.get(c as usize).copied()).collect::<Option<Vec<f64>>>()?
        }
        ExprKind::Builtin(Builtin::Math(fun), args) => {
            let vals: Vec<Vec<f64>> = args.iter().map(&eval).collect::<Option<_>>()?;
            math(*fun, &vals)?
        }
        _ => return None,
    })
}

/// Component-wise `f`, a scalar operand broadcast over a vector one.
fn zip(a: &[f64], b: &[f64], f: impl Fn(f64, f64) -> Option<f64>) -> Option<Vec<f64>> {
    let n = a.len().max(b.len());
    if (a.len() != n && a.len() != 1) || (b.len() != n && b.len() != 1) {
        return None;
    }
    (0..n).map(|i| f(component(a, i), component(b, i))).collect()
}

fn math(fun: M, a: &[Vec<f64>]) -> Option<Vec<f64>> {
    let unary = |f: fn(f64) -> f64| -> Option<Vec<f64>> {
        match a {
            [x] => Some(x.iter().map(|v| f(*v)).collect()),
            _ => None,
        }
    };
    let binary = |f: fn(f64, f64) -> f64| -> Option<Vec<f64>> {
        match a {
            [x, y] => zip(x, y, |p, q| Some(f(p, q))),
            _ => None,
        }
    };
    match fun {
        M::Abs => unary(f64::abs),
        M::Sqrt => unary(f64::sqrt),
        M::InverseSqrt => unary(|v| 1.0 / v.sqrt()),
        M::Log => unary(f64::ln),
        M::Log2 => unary(f64::log2),
        M::Exp => unary(f64::exp),
        M::Exp2 => unary(f64::exp2),
        M::Sin => unary(f64::sin),
        M::Cos => unary(f64::cos),
        M::Tan => unary(f64::tan),
        M::Asin => unary(f64::asin),
        M::Acos => unary(f64::acos),
        M::Atan => unary(f64::atan),
        M::Sinh => unary(f64::sinh),
        M::Cosh => unary(f64::cosh),
        M::Tanh => unary(f64::tanh),
        M::Asinh => unary(f64::asinh),
        M::Acosh => unary(f64::acosh),
        M::Atanh => unary(f64::atanh),
        M::Floor => unary(f64::floor),
        M::Ceil => unary(f64::ceil),
        M::Trunc => unary(f64::trunc),
        M::Fract => unary(|v| v - v.floor()),
        M::Saturate => unary(|v| v.clamp(0.0, 1.0)),
        M::Radians => unary(f64::to_radians),
        M::Degrees => unary(f64::to_degrees),
        M::Pow => binary(f64::powf),
        M::Atan2 => binary(f64::atan2),
        M::Min => binary(f64::min),
        M::Max => binary(f64::max),
        M::Step => binary(|edge, x| if x < edge { 0.0 } else { 1.0 }),
        M::Length => match a {
            [x] => Some(vec![x.iter().map(|v| v * v).sum::<f64>().sqrt()]),
            _ => None,
        },
        M::Dot => match a {
            [x, y] if x.len() == y.len() => Some(vec![x.iter().zip(y).map(|(p, q)| p * q).sum()]),
            _ => None,
        },
        M::Normalize => match a {
            [x] => {
                let len = x.iter().map(|v| v * v).sum::<f64>().sqrt();
                Some(x.iter().map(|v| v / len).collect())
            }
            _ => None,
        },
        _ => None,
    }
}

pub(crate) fn lit_f64(l: Literal) -> f64 {
    match l {
        Literal::F32(v) => v as f64,
        Literal::I32(v) => v as f64,
        Literal::U32(v) => v as f64,
        Literal::Bool(b) => f64::from(u8::from(b)),
    }
}

pub(super) fn lit_i64(l: Literal) -> i64 {
    match l {
        Literal::I32(v) => v as i64,
        Literal::U32(v) => v as i64,
        Literal::F32(v) => v as i64,
        Literal::Bool(b) => i64::from(b),
    }
}

/// Folds a scalar constant expression (literals, unary minus, arithmetic).
pub(crate) fn const_eval(e: &Expr) -> Option<Literal> {
    match &e.kind {
        ExprKind::Literal(l) => Some(match (*l, &e.ty) {
            (l, Ty::AbstractFloat) => Literal::F32(lit_f64(l) as f32),
            (Literal::U32(v), Ty::AbstractInt) => Literal::I32(v as i32),
            (l, _) => l,
        }),
        ExprKind::Unary(ast::UnOp::Neg, x) => match const_eval(x)? {
            Literal::F32(v) => Some(Literal::F32(-v)),
            Literal::I32(v) => v.checked_neg().map(Literal::I32),
            _ => None,
        },
        ExprKind::Binary(op, a, b) => {
            let (a, b) = (const_eval(a)?, const_eval(b)?);
            use ast::BinOp::*;
            match (a, b) {
                (Literal::F32(x), Literal::F32(y)) => Some(Literal::F32(match op {
                    Add => x + y,
                    Sub => x - y,
                    Mul => x * y,
                    Div if y != 0.0 => x / y,
                    _ => return None,
                })),
                (Literal::I32(x), Literal::I32(y)) => Some(Literal::I32(match op {
                    Add => x.checked_add(y)?,
                    Sub => x.checked_sub(y)?,
                    Mul => x.checked_mul(y)?,
                    Div => x.checked_div(y)?,
                    _ => return None,
                })),
                (Literal::U32(x), Literal::U32(y)) => Some(Literal::U32(match op {
                    Add => x.checked_add(y)?,
                    Sub => x.checked_sub(y)?,
                    Mul => x.checked_mul(y)?,
                    Div => x.checked_div(y)?,
                    _ => return None,
                })),
                _ => None,
            }
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::Span;

    fn lit(v: f32) -> Expr {
        Expr { kind: ExprKind::Literal(Literal::F32(v)), ty: Ty::Scalar(Scalar::F32), span: Span::NONE }
    }

    fn call(f: M, args: Vec<Expr>) -> Expr {
        Expr { kind: ExprKind::Builtin(Builtin::Math(f), args), ty: Ty::Scalar(Scalar::F32), span: Span::NONE }
    }

    #[test]
    fn constants_wgsl_refuses_are_found_and_valid_ones_pass() {
        assert_eq!(problem(&call(M::Sqrt, vec![lit(-1.0)])).as_deref(), Some("is NaN"));
        assert!(problem(&call(M::Exp, vec![lit(100.0)])).is_some_and(|p| p.contains("infinite")));
        assert!(problem(&call(M::Log, vec![lit(0.0)])).is_some());
        assert_eq!(problem(&call(M::Sqrt, vec![lit(4.0)])), None);
        let mul = Expr {
            kind: ExprKind::Binary(BinOp::Mul, Box::new(lit(1e38)), Box::new(lit(10.0))),
            ty: Ty::Scalar(Scalar::F32),
            span: Span::NONE,
        };
        assert!(problem(&mul).is_some());
        // Reported once, at the innermost bad expression: the enclosing one is not evaluated.
        assert_eq!(problem(&call(M::Abs, vec![call(M::Sqrt, vec![lit(-1.0)])])), None);
    }
}
