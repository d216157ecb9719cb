//! The targets compute the same values (issue 39). A seeded generator writes random valid
//! programs over the DSL's expressions on i32, u32, f32 and bool scalars and vec2 to vec4
//! (arithmetic, `/` and `%`, bit operations and shifts, comparisons, logic, `select`,
//! conversions, constructors, splats, swizzles, `abs`, `min`, `max`, `floor`, `any`, `all`,
//! `face_forward`, the bit counts and scans, `extract_bits`, `insert_bits`), each a material whose
//! `fragment_main` computes up to 64 components from its params (uniforms, so nothing folds
//! at compile time) and writes component `x` to the pixels of column `x` as its four bytes. Every program is drawn through Vulkan (lavapipe:
//! weft-runtime, WGSL through wgpu to SPIR-V) and desktop GL 4.5 (llvmpipe: the golden path
//! of `tests/gl_draw.py`, GLSL 450 from the manifest alone), and both are compared with an
//! evaluation of the program with WGSL's semantics in Rust: integers and bools bit-exact,
//! floats within a bound tracked through the evaluation (each operation's rounding error,
//! as GLSL and the drivers' compilers may reassociate and contract: `(a - b) + b` may be
//! `a`); an integer or bool computed from a float whose bound spans a rounding or comparison
//! boundary is not compared. A mismatch prints the failing let with the lets it reads: a
//! minimal program.
//!
//! `DIFF_SEED=N` draws new programs (the test command's seed is fixed), `DIFF_PROGRAMS=N`
//! how many (default 120); the run prints its counts (BENCHMARKS.md, "Differential").

mod common;

use std::fmt::Write as _;
use std::sync::Arc;
use weft_runtime::*;

/// Pixels a side: a program computes at most this many values.
const SIZE: u32 = 64;

/// A scalar kind.
#[derive(Clone, Copy, PartialEq, Debug)]
enum K {
    I,
    U,
    F,
    B,
}

/// A type: a scalar (`n` 1) or a vector of `n` components.
#[derive(Clone, Copy, PartialEq, Debug)]
struct T {
    k: K,
    n: u8,
}

const fn t(k: K, n: u8) -> T {
    T { k, n }
}

#[derive(Clone, Debug)]
enum E {
    Param(usize),
    Let(usize),
    /// A literal scalar, or a vector of literals.
    Lit(Vec<S>),
    /// `vecN<T>(x)`, a scalar value splatted.
    Splat(Box<X>),
    /// `vecN<T>(a, b, ...)` of scalar values.
    Construct(Vec<X>),
    /// Components of a vector (`.x`, `.zy`).
    Swizzle(Box<X>, Vec<u8>),
    Neg(Box<X>),
    Not(Box<X>),
    BitNot(Box<X>),
    /// `+ - * / % & | ^` (the right operand may be a scalar beside a vector for `+ - * / %`).
    Bin(&'static str, Box<X>, Box<X>),
    /// `<<` or `>>`, the amount masked to the bit width (`& 31u`).
    Shift(&'static str, Box<X>, Box<X>),
    Cmp(&'static str, Box<X>, Box<X>),
    /// `&&` or `||` of scalar bools.
    Logic(&'static str, Box<X>, Box<X>),
    /// `select(f, t, c)`.
    Select(Box<X>, Box<X>, Box<X>),
    /// A conversion to the node's type (float to integer inputs are clamped first).
    Cast(Box<X>),
    Call(&'static str, Vec<X>),
}

/// A typed expression. Literals appear only beside a value (a param or a let), so nothing
/// is constant as a whole: WGSL's creation-time rules never see an expression of them.
#[derive(Clone, Debug)]
struct X {
    ty: T,
    e: E,
}

fn x(ty: T, e: E) -> X {
    X { ty, e }
}

/// xorshift64*: the generator's only randomness.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    fn pick<'a, V>(&mut self, v: &'a [V]) -> &'a V {
        &v[self.below(v.len() as u64) as usize]
    }
}

/// The bit counts and scans, as the DSL spells them.
const BIT_FUNCTIONS: [&str; 6] = [
    "count_one_bits",
    "reverse_bits",
    "count_leading_zeros",
    "count_trailing_zeros",
    "first_leading_bit",
    "first_trailing_bit",
];

/// WGSL's bit function `f` of `v`'s 32 bits; `signed` for an i32 (`first_leading_bit` then
/// scans for the highest bit unlike the sign).
fn bit_function(f: &str, v: u32, signed: bool) -> u32 {
    match f {
        "count_one_bits" => v.count_ones(),
        "reverse_bits" => v.reverse_bits(),
        "count_leading_zeros" => v.leading_zeros(),
        "count_trailing_zeros" => v.trailing_zeros(),
        "first_leading_bit" => {
            let y = if signed && (v as i32) < 0 { !v } else { v };
            if y == 0 {
                u32::MAX
            } else {
                31 - y.leading_zeros()
            }
        }
        _ if v == 0 => u32::MAX,
        _ => v.trailing_zeros(),
    }
}

/// WGSL's `extractBits` (`newbits` None) or `insertBits` on 32 bits.
fn bit_field(e: u32, newbits: Option<u32>, offset: u32, count: u32, signed: bool) -> u32 {
    let o = offset.min(32);
    let c = count.min(32 - o);
    if c == 0 {
        return newbits.map_or(0, |_| e);
    }
    let low = u32::MAX >> (32 - c);
    match newbits {
        None if signed => (((e << (32 - o - c)) as i32) >> (32 - c)) as u32,
        None => (e >> o) & low,
        Some(n) => {
            let mask = low << o;
            (e & !mask) | ((n << o) & mask)
        }
    }
}

/// The params every program has (`p0` ..): scalars.
const PARAMS: &[K] = &[K::I, K::I, K::I, K::U, K::U, K::F, K::F];

fn int_value(r: &mut Rng) -> i32 {
    match r.below(10) {
        0 => *r.pick(&[i32::MIN, i32::MAX, -1, 0, 1, i32::MIN + 1]),
        1..=3 => r.next() as i32,
        _ => r.below(41) as i32 - 20,
    }
}

fn uint_value(r: &mut Rng) -> u32 {
    match r.below(10) {
        0 => *r.pick(&[u32::MAX, 0, 1, 0x8000_0000, 0x7FFF_FFFF]),
        1..=3 => r.next() as u32,
        _ => r.below(41) as u32,
    }
}

fn float_value(r: &mut Rng) -> f32 {
    (r.below(129) as f32 - 64.0) / 8.0
}

fn scalar_value(r: &mut Rng, k: K) -> S {
    match k {
        K::I => S::I(int_value(r)),
        K::U => S::U(uint_value(r)),
        K::F => S::F(float_value(r)),
        K::B => S::B(r.chance(50)),
    }
}

struct Gen<'a> {
    r: &'a mut Rng,
    /// The types of the lets written so far.
    lets: Vec<T>,
}

impl Gen<'_> {
    /// A non-constant expression of type `ty` (params or lets at the leaves).
    fn value(&mut self, ty: T, depth: u32) -> X {
        if depth == 0 || self.r.chance(25) {
            return self.leaf(ty);
        }
        self.node(ty, depth - 1)
    }

    /// An operand: a literal sometimes, else a value.
    fn operand(&mut self, ty: T, depth: u32) -> X {
        if self.r.chance(30) && ty.k != K::B {
            return x(ty, E::Lit((0..ty.n).map(|_| scalar_value(self.r, ty.k)).collect()));
        }
        self.value(ty, depth)
    }

    /// A leaf: a let of the type, or a param (splatted or gathered into a vector), or a
    /// comparison for a bool.
    fn leaf(&mut self, ty: T) -> X {
        let lets: Vec<usize> = (0..self.lets.len()).filter(|i| self.lets[*i] == ty).collect();
        if !lets.is_empty() && self.r.chance(40) {
            return x(ty, E::Let(*self.r.pick(&lets)));
        }
        if ty.k == K::B {
            let of = t(K::I, ty.n);
            let (l, r) = (self.leaf(of), self.operand(of, 0));
            return x(ty, E::Cmp("<", Box::new(l), Box::new(r)));
        }
        let params: Vec<usize> = (0..PARAMS.len()).filter(|i| PARAMS[*i] == ty.k).collect();
        let param = |g: &mut Self| x(t(ty.k, 1), E::Param(*g.r.pick(&params)));
        match ty.n {
            1 => param(self),
            _ if self.r.chance(50) => x(ty, E::Splat(Box::new(param(self)))),
            n => x(ty, E::Construct((0..n).map(|_| param(self)).collect())),
        }
    }

    /// A scalar or a vector type of kind `k`.
    fn shape(&mut self, k: K) -> T {
        t(k, *self.r.pick(&[1, 1, 2, 3, 4]))
    }

    fn node(&mut self, ty: T, d: u32) -> X {
        let b = Box::new;
        // A vector from components, or from another vector's swizzle, now and then.
        if ty.n > 1 && self.r.chance(10) {
            let from = t(ty.k, *self.r.pick(&[2, 3, 4]));
            let comps = (0..ty.n).map(|_| self.r.below(from.n as u64) as u8).collect();
            return x(ty, E::Swizzle(b(self.value(from, d)), comps));
        }
        if ty.n == 1 && ty.k != K::B && self.r.chance(8) {
            let from = t(ty.k, *self.r.pick(&[2, 3, 4]));
            let c = self.r.below(from.n as u64) as u8;
            return x(ty, E::Swizzle(b(self.value(from, d)), vec![c]));
        }
        match ty.k {
            K::I | K::U => match self.r.below(12) {
                0..=3 => {
                    let op = *self.r.pick(&["+", "-", "*", "/", "%", "&", "|", "^"]);
                    // `+ - * / %` take a scalar beside a vector.
                    let right_ty =
                        if ty.n > 1 && self.r.chance(25) && !matches!(op, "&" | "|" | "^") { t(ty.k, 1) } else { ty };
                    let mut right = self.operand(right_ty, d);
                    // A literal 0 divisor is refused at compile time (as WGSL does).
                    let zero = |s: &S| matches!(s, S::I(0) | S::U(0));
                    if matches!(op, "/" | "%") && matches!(&right.e, E::Lit(v) if v.iter().any(zero)) {
                        right = self.value(right_ty, d);
                    }
                    x(ty, E::Bin(op, b(self.value(ty, d)), b(right)))
                }
                4 => {
                    let op = *self.r.pick(&["<<", ">>"]);
                    x(ty, E::Shift(op, b(self.value(ty, d)), b(self.operand(t(K::U, ty.n), d))))
                }
                5 if ty.k == K::I => x(ty, E::Neg(b(self.value(ty, d)))),
                5 | 6 => x(ty, E::BitNot(b(self.value(ty, d)))),
                7 => {
                    let other = if ty.k == K::I { *self.r.pick(&[K::U, K::F]) } else { *self.r.pick(&[K::I, K::F]) };
                    x(ty, E::Cast(b(self.value(t(other, ty.n), d))))
                }
                8 if self.r.chance(40) => x(ty, E::Call("abs", vec![self.value(ty, d)])),
                8 if self.r.chance(40) => {
                    // Offsets and counts mostly in 0..40, where the fields are.
                    let small = |g: &mut Self| match g.r.chance(70) {
                        true => x(t(K::U, 1), E::Lit(vec![S::U(g.r.below(41) as u32)])),
                        false => g.value(t(K::U, 1), d),
                    };
                    let (o, c) = (small(self), small(self));
                    if self.r.chance(50) {
                        x(ty, E::Call("extract_bits", vec![self.value(ty, d), o, c]))
                    } else {
                        x(ty, E::Call("insert_bits", vec![self.value(ty, d), self.operand(ty, d), o, c]))
                    }
                }
                8 => {
                    let f = *self.r.pick(&BIT_FUNCTIONS);
                    x(ty, E::Call(f, vec![self.value(ty, d)]))
                }
                9 => {
                    let f = *self.r.pick(&["min", "max"]);
                    x(ty, E::Call(f, vec![self.value(ty, d), self.operand(ty, d)]))
                }
                _ => self.select(ty, d),
            },
            K::F => match self.r.below(9) {
                0..=3 => {
                    let op = *self.r.pick(&["+", "-", "*"]);
                    let right_ty = if ty.n > 1 && self.r.chance(25) { t(K::F, 1) } else { ty };
                    x(ty, E::Bin(op, b(self.value(ty, d)), b(self.operand(right_ty, d))))
                }
                4 => x(ty, E::Neg(b(self.value(ty, d)))),
                5 => {
                    let other = *self.r.pick(&[K::I, K::U]);
                    x(ty, E::Cast(b(self.value(t(other, ty.n), d))))
                }
                6 if ty.n > 1 && self.r.chance(40) => {
                    let args = vec![self.value(ty, d), self.value(ty, d), self.value(ty, d)];
                    x(ty, E::Call("face_forward", args))
                }
                6 => {
                    let f = *self.r.pick(&["abs", "floor"]);
                    x(ty, E::Call(f, vec![self.value(ty, d)]))
                }
                7 => {
                    let f = *self.r.pick(&["min", "max"]);
                    x(ty, E::Call(f, vec![self.value(ty, d), self.operand(ty, d)]))
                }
                _ => self.select(ty, d),
            },
            K::B => match self.r.below(6) {
                0..=2 => {
                    let of = t(*self.r.pick(&[K::I, K::U, K::F]), ty.n);
                    let op = *self.r.pick(&["==", "!=", "<", "<=", ">", ">="]);
                    x(ty, E::Cmp(op, b(self.value(of, d)), b(self.operand(of, d))))
                }
                3 if ty.n == 1 && self.r.chance(50) => {
                    let f = *self.r.pick(&["any", "all"]);
                    let n = *self.r.pick(&[2, 3, 4]);
                    x(ty, E::Call(f, vec![self.value(t(K::B, n), d)]))
                }
                3 if ty.n == 1 => {
                    let op = *self.r.pick(&["&&", "||"]);
                    x(ty, E::Logic(op, b(self.value(ty, d)), b(self.value(ty, d))))
                }
                3 | 4 => {
                    let op = *self.r.pick(&["&", "|"]);
                    x(ty, E::Bin(op, b(self.value(ty, d)), b(self.value(ty, d))))
                }
                _ => x(ty, E::Not(b(self.value(ty, d)))),
            },
        }
    }

    /// `select(f, t, c)`: a vector chosen by a vector of conditions, or by one.
    fn select(&mut self, ty: T, d: u32) -> X {
        let cond = if ty.n > 1 && self.r.chance(70) { t(K::B, ty.n) } else { t(K::B, 1) };
        let (f, tr, c) = (self.operand(ty, d), self.value(ty, d), self.value(cond, d));
        x(ty, E::Select(Box::new(f), Box::new(tr), Box::new(c)))
    }
}

fn ty_name(ty: T) -> String {
    let s = match ty.k {
        K::I => "i32",
        K::U => "u32",
        K::F => "f32",
        K::B => "bool",
    };
    if ty.n == 1 {
        s.into()
    } else {
        format!("vec{}<{s}>", ty.n)
    }
}

fn scalar_text(v: S) -> String {
    match v {
        S::I(v) if v == i32::MIN => "(-2147483647i - 1i)".into(),
        S::I(v) if v < 0 => format!("(-{}i)", -(v as i64)),
        S::I(v) => format!("{v}i"),
        S::U(v) => format!("{v}u"),
        S::F(v) if v < 0.0 => format!("(-{:?}f)", -v),
        S::F(v) => format!("{v:?}f"),
        S::B(v) => v.to_string(),
    }
}

/// `e` as DSL text, fully parenthesised.
fn text(e: &X) -> String {
    let list = |v: &[X]| v.iter().map(text).collect::<Vec<_>>().join(", ");
    match &e.e {
        E::Param(i) => format!("p{i}"),
        E::Let(i) => format!("e{i}"),
        E::Lit(v) if v.len() == 1 => scalar_text(v[0]),
        E::Lit(v) => format!("{}({})", ty_name(e.ty), v.iter().map(|s| scalar_text(*s)).collect::<Vec<_>>().join(", ")),
        E::Splat(a) => format!("{}({})", ty_name(e.ty), text(a)),
        E::Construct(v) => format!("{}({})", ty_name(e.ty), list(v)),
        E::Swizzle(a, c) => {
            format!("{}.{}", text(a), c.iter().map(|i| ['x', 'y', 'z', 'w'][*i as usize]).collect::<String>())
        }
        E::Neg(a) => format!("(-{})", text(a)),
        E::Not(a) => format!("(!{})", text(a)),
        E::BitNot(a) => format!("(~{})", text(a)),
        E::Bin(op, a, b) | E::Cmp(op, a, b) | E::Logic(op, a, b) => format!("({} {op} {})", text(a), text(b)),
        E::Shift(op, a, b) => {
            let mask = if b.ty.n == 1 { "31u".to_string() } else { format!("vec{}<u32>(31u)", b.ty.n) };
            format!("({} {op} ({} & {mask}))", text(a), text(b))
        }
        E::Select(f, tr, c) => format!("select({}, {}, {})", text(f), text(tr), text(c)),
        E::Cast(a) => {
            let splat = |v: &str| if e.ty.n == 1 { v.to_string() } else { format!("vec{}<f32>({v})", e.ty.n) };
            match (a.ty.k, e.ty.k) {
                (K::F, K::I) => {
                    format!("{}(clamp({}, {}, {}))", ty_name(e.ty), text(a), splat("-1000000.0"), splat("1000000.0"))
                }
                (K::F, K::U) => {
                    format!("{}(clamp({}, {}, {}))", ty_name(e.ty), text(a), splat("0.0"), splat("1000000.0"))
                }
                _ => format!("{}({})", ty_name(e.ty), text(a)),
            }
        }
        E::Call(f, args) => format!("{f}({})", list(args)),
    }
}

/// One component's value.
#[derive(Clone, Copy, PartialEq, Debug)]
enum S {
    I(i32),
    U(u32),
    F(f32),
    B(bool),
}

impl S {
    fn bits(self) -> u32 {
        match self {
            S::I(v) => v as u32,
            S::U(v) => v,
            S::F(v) => v.to_bits(),
            S::B(v) => u32::from(v),
        }
    }
}

/// A value: one [`S`] per component.
type V = Vec<S>;

/// Component `i` of `v`, a scalar broadcast.
fn at(v: &V, i: usize) -> S {
    if v.len() == 1 {
        v[0]
    } else {
        v[i]
    }
}

/// `f` per component of `a` and `b` (a scalar broadcast over a vector).
fn zip(a: &V, b: &V, f: impl Fn(S, S) -> S) -> V {
    (0..a.len().max(b.len())).map(|i| f(at(a, i), at(b, i))).collect()
}

fn arith(op: &str, l: S, r: S) -> S {
    match (l, r) {
        (S::I(l), S::I(r)) => S::I(match op {
            "+" => l.wrapping_add(r),
            "-" => l.wrapping_sub(r),
            "*" => l.wrapping_mul(r),
            "/" if r == 0 => l,
            "/" => l.wrapping_div(r),
            "%" if r == 0 => 0,
            "%" => l.wrapping_rem(r),
            "&" => l & r,
            "|" => l | r,
            _ => l ^ r,
        }),
        (S::U(l), S::U(r)) => S::U(match op {
            "+" => l.wrapping_add(r),
            "-" => l.wrapping_sub(r),
            "*" => l.wrapping_mul(r),
            "/" if r == 0 => l,
            "/" => l / r,
            "%" if r == 0 => 0,
            "%" => l % r,
            "&" => l & r,
            "|" => l | r,
            _ => l ^ r,
        }),
        (S::F(l), S::F(r)) => S::F(match op {
            "+" => l + r,
            "-" => l - r,
            _ => l * r,
        }),
        (S::B(l), S::B(r)) => S::B(if op == "&" { l & r } else { l | r }),
        (l, _) => l,
    }
}

fn compare(op: &str, l: S, r: S) -> S {
    let ord = match (l, r) {
        (S::I(l), S::I(r)) => l.partial_cmp(&r),
        (S::U(l), S::U(r)) => l.partial_cmp(&r),
        (S::F(l), S::F(r)) => l.partial_cmp(&r),
        (S::B(l), S::B(r)) => l.partial_cmp(&r),
        _ => None,
    };
    use std::cmp::Ordering::*;
    S::B(match (op, ord) {
        (_, None) => op == "!=",
        ("==", Some(o)) => o == Equal,
        ("!=", Some(o)) => o != Equal,
        ("<", Some(o)) => o == Less,
        ("<=", Some(o)) => o != Greater,
        (">", Some(o)) => o == Greater,
        (_, Some(o)) => o != Less,
    })
}

fn convert(v: S, to: K) -> S {
    match (v, to) {
        (S::I(v), K::U) => S::U(v as u32),
        (S::U(v), K::I) => S::I(v as i32),
        (S::I(v), K::F) => S::F(v as f32),
        (S::U(v), K::F) => S::F(v as f32),
        (S::F(v), K::I) => S::I(v.clamp(-1_000_000.0, 1_000_000.0) as i32),
        (S::F(v), K::U) => S::U(v.clamp(0.0, 1_000_000.0) as u32),
        (v, _) => v,
    }
}

/// `e`'s value with WGSL's semantics: wrapping integer arithmetic, `x / 0 == x`, `x % 0 ==
/// 0`, `i32::MIN / -1 == i32::MIN`, a remainder with the dividend's sign, shifts by the
/// amount's low five bits, conversions that keep an integer's bits; component-wise on
/// vectors.
fn eval(e: &X, params: &[S], lets: &[V]) -> V {
    let ev = |a: &X| eval(a, params, lets);
    let each = |a: &X, f: &dyn Fn(S) -> S| ev(a).into_iter().map(f).collect::<V>();
    match &e.e {
        E::Param(i) => vec![params[*i]],
        E::Let(i) => lets[*i].clone(),
        E::Lit(v) => v.clone(),
        E::Splat(a) => vec![ev(a)[0]; e.ty.n as usize],
        E::Construct(v) => v.iter().map(|a| ev(a)[0]).collect(),
        E::Swizzle(a, c) => {
            let v = ev(a);
            c.iter().map(|i| v[*i as usize]).collect()
        }
        E::Neg(a) => each(a, &|s| match s {
            S::I(v) => S::I(v.wrapping_neg()),
            S::F(v) => S::F(-v),
            s => s,
        }),
        E::Not(a) => each(a, &|s| match s {
            S::B(v) => S::B(!v),
            s => s,
        }),
        E::BitNot(a) => each(a, &|s| match s {
            S::I(v) => S::I(!v),
            S::U(v) => S::U(!v),
            s => s,
        }),
        E::Bin(op, a, b) => zip(&ev(a), &ev(b), |l, r| arith(op, l, r)),
        E::Shift(op, a, b) => zip(&ev(a), &ev(b), |l, r| {
            let n = r.bits() & 31;
            match (l, *op) {
                (S::I(v), "<<") => S::I(v.wrapping_shl(n)),
                (S::I(v), _) => S::I(v >> n),
                (S::U(v), "<<") => S::U(v.wrapping_shl(n)),
                (S::U(v), _) => S::U(v >> n),
                (v, _) => v,
            }
        }),
        E::Cmp(op, a, b) => zip(&ev(a), &ev(b), |l, r| compare(op, l, r)),
        E::Logic(op, a, b) => zip(&ev(a), &ev(b), |l, r| match (l, r) {
            (S::B(l), S::B(r)) => S::B(if *op == "&&" { l && r } else { l || r }),
            (l, _) => l,
        }),
        E::Select(f, tr, c) => {
            let (f, tr, c) = (ev(f), ev(tr), ev(c));
            (0..e.ty.n as usize).map(|i| if at(&c, i) == S::B(true) { at(&tr, i) } else { at(&f, i) }).collect()
        }
        E::Cast(a) => each(a, &|s| convert(s, e.ty.k)),
        E::Call(f, args) => {
            let a: Vec<V> = args.iter().map(ev).collect();
            match (*f, a.as_slice()) {
                ("any", [v]) => vec![S::B(v.contains(&S::B(true)))],
                ("all", [v]) => vec![S::B(v.iter().all(|s| *s == S::B(true)))],
                ("face_forward", [n, i, r]) => {
                    let d = i.iter().zip(r).fold(0.0f32, |s, (a, b)| match (a, b) {
                        (S::F(a), S::F(b)) => s + a * b,
                        _ => s,
                    });
                    n.iter()
                        .map(|s| {
                            if d < 0.0 {
                                *s
                            } else if let S::F(v) = s {
                                S::F(-v)
                            } else {
                                *s
                            }
                        })
                        .collect()
                }
                ("extract_bits" | "insert_bits", [v, rest @ ..]) => {
                    let (new, o, c) = match rest {
                        [n, o, c] => (Some(n), o[0].bits(), c[0].bits()),
                        [o, c] => (None, o[0].bits(), c[0].bits()),
                        _ => (None, 0, 0),
                    };
                    (0..v.len())
                        .map(|i| {
                            let n = new.map(|n| at(n, i).bits());
                            match at(v, i) {
                                S::I(x) => S::I(bit_field(x as u32, n, o, c, true) as i32),
                                s => S::U(bit_field(s.bits(), n, o, c, false)),
                            }
                        })
                        .collect()
                }
                (f, [v]) if BIT_FUNCTIONS.contains(&f) => v
                    .iter()
                    .map(|s| match *s {
                        S::I(x) => S::I(bit_function(f, x as u32, true) as i32),
                        S::U(x) => S::U(bit_function(f, x, false)),
                        s => s,
                    })
                    .collect(),
                ("abs" | "floor", [v]) => v
                    .iter()
                    .map(|s| match (*f, *s) {
                        ("abs", S::I(v)) => S::I(v.wrapping_abs()),
                        ("abs", S::F(v)) => S::F(v.abs()),
                        ("floor", S::F(v)) => S::F(v.floor()),
                        (_, s) => s,
                    })
                    .collect(),
                (_, [l, r]) => zip(l, r, |l, r| match (l, r) {
                    (S::I(l), S::I(r)) => S::I(if *f == "min" { l.min(r) } else { l.max(r) }),
                    (S::U(l), S::U(r)) => S::U(if *f == "min" { l.min(r) } else { l.max(r) }),
                    (S::F(l), S::F(r)) => S::F(if *f == "min" { l.min(r) } else { l.max(r) }),
                    (l, _) => l,
                }),
                _ => vec![S::B(false)],
            }
        }
    }
}

/// How far a target's value may lie from the evaluation's for one component: an f32's
/// error bound (the rounding errors an f32 evaluation in another order, or contracted,
/// could add: GLSL and the drivers' compilers may reassociate and fuse), and whether the
/// component is unsure (an integer or bool computed from a float whose bound spans a
/// rounding or comparison boundary).
#[derive(Clone, Copy, Debug, Default)]
struct B {
    err: f64,
    unsure: bool,
}

fn ulp(v: f32) -> f64 {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() {
        return f32::MIN_POSITIVE as f64;
    }
    (f32::from_bits(a.to_bits() + 1) - a) as f64
}

/// The [`B`] of each component of `e`.
fn bound(e: &X, params: &[S], lets: &[V], bounds: &[Vec<B>]) -> Vec<B> {
    let n = e.ty.n as usize;
    let bd = |a: &X| bound(a, params, lets, bounds);
    let val = |a: &X| eval(a, params, lets);
    let get = |v: &Vec<B>, i: usize| if v.len() == 1 { v[0] } else { v[i] };
    let float = |s: S| if let S::F(f) = s { f as f64 } else { 0.0 };
    let unsure_all = |bs: &[Vec<B>]| bs.iter().flatten().any(|b| b.unsure);
    let out = |f: &dyn Fn(usize) -> B| (0..n).map(f).collect::<Vec<B>>();
    match &e.e {
        E::Param(_) | E::Lit(_) => vec![B::default(); n],
        E::Let(i) => bounds[*i].clone(),
        E::Splat(a) => vec![bd(a)[0]; n],
        E::Construct(v) => v.iter().map(|a| bd(a)[0]).collect(),
        E::Swizzle(a, c) => {
            let b = bd(a);
            c.iter().map(|i| b[*i as usize]).collect()
        }
        E::Neg(a) | E::Not(a) | E::BitNot(a) => bd(a),
        E::Bin(op, a, b) => {
            let (ba, bb, va, vb, r) = (bd(a), bd(b), val(a), val(b), val(e));
            out(&|i| {
                let (x, y) = (get(&ba, i), get(&bb, i));
                let unsure = x.unsure || y.unsure;
                if e.ty.k != K::F {
                    return B { err: 0.0, unsure: unsure || x.err > 0.0 || y.err > 0.0 };
                }
                let (p, q) = (float(at(&va, i)).abs(), float(at(&vb, i)).abs());
                let round = ulp(if let S::F(f) = at(&r, i) { f } else { 0.0 });
                let err = match *op {
                    "*" => p * y.err + q * x.err + x.err * y.err + round,
                    _ => x.err + y.err + round,
                };
                B { err, unsure }
            })
        }
        E::Shift(_, a, b) | E::Logic(_, a, b) => {
            let u = unsure_all(&[bd(a), bd(b)]);
            vec![B { err: 0.0, unsure: u }; n]
        }
        E::Cmp(_, a, b) => {
            let (ba, bb, va, vb) = (bd(a), bd(b), val(a), val(b));
            out(&|i| {
                let (x, y) = (get(&ba, i), get(&bb, i));
                let close = (float(at(&va, i)) - float(at(&vb, i))).abs() <= x.err + y.err;
                B { err: 0.0, unsure: x.unsure || y.unsure || ((x.err > 0.0 || y.err > 0.0) && close) }
            })
        }
        E::Select(f, tr, c) => {
            let (bf, bt, bc) = (bd(f), bd(tr), bd(c));
            out(&|i| {
                let (x, y) = (get(&bf, i), get(&bt, i));
                B { err: x.err.max(y.err), unsure: x.unsure || y.unsure || get(&bc, i).unsure }
            })
        }
        E::Cast(a) => {
            let (ba, va) = (bd(a), val(a));
            out(&|i| {
                let b = get(&ba, i);
                match (at(&va, i), e.ty.k) {
                    // A float's bound spanning an integer: the truncation may land on either.
                    (S::F(v), K::I | K::U) => {
                        let (lo, hi) = ((v as f64 - b.err).trunc(), (v as f64 + b.err).trunc());
                        B { err: 0.0, unsure: b.unsure || lo != hi }
                    }
                    (S::I(v), K::F) => B { err: ulp(v as f32), unsure: b.unsure },
                    (S::U(v), K::F) => B { err: ulp(v as f32), unsure: b.unsure },
                    _ => b,
                }
            })
        }
        E::Call(f, args) => {
            let bs: Vec<Vec<B>> = args.iter().map(bd).collect();
            match *f {
                "any" | "all" => vec![B { err: 0.0, unsure: unsure_all(&bs) }],
                // The sign of dot(i, nref) picks the result: unsure near 0.
                "face_forward" => {
                    let (i, r) = (val(&args[1]), val(&args[2]));
                    let (mut d, mut scale, mut err) = (0.0f64, 0.0f64, 0.0f64);
                    for c in 0..n {
                        let (a, b) = (float(at(&i, c)), float(at(&r, c)));
                        d += a * b;
                        scale += (a * b).abs();
                        err += a.abs() * get(&bs[2], c).err + b.abs() * get(&bs[1], c).err;
                    }
                    let unsure = unsure_all(&bs) || d.abs() <= err + scale * 1e-5;
                    out(&|c| B { err: get(&bs[0], c).err, unsure })
                }
                "floor" => {
                    let v = val(&args[0]);
                    out(&|i| {
                        let b = get(&bs[0], i);
                        let x = float(at(&v, i));
                        B { err: 0.0, unsure: b.unsure || (x - b.err).floor() != (x + b.err).floor() }
                    })
                }
                _ => out(&|i| {
                    let (err, unsure) = bs.iter().fold((0.0f64, false), |(e, u), b| {
                        let b = get(b, i);
                        (e.max(b.err), u || b.unsure)
                    });
                    B { err, unsure }
                }),
            }
        }
    }
}

/// One generated program: its lets and its params' values.
struct Program {
    name: String,
    lets: Vec<X>,
    params: Vec<S>,
}

impl Program {
    fn generate(r: &mut Rng, name: String) -> Program {
        let mut g = Gen { r, lets: Vec::new() };
        let (mut lets, mut columns) = (Vec::new(), 0usize);
        let want = 16 + g.r.below(SIZE as u64 - 16) as usize;
        while columns < want {
            let k = *g.r.pick(&[K::I, K::I, K::U, K::U, K::F, K::B]);
            let mut ty = g.shape(k);
            ty.n = ty.n.min((SIZE as usize - columns) as u8).max(1);
            let depth = 1 + g.r.below(4) as u32;
            let e = g.node(ty, depth);
            g.lets.push(ty);
            columns += ty.n as usize;
            lets.push(e);
        }
        let params = PARAMS.iter().map(|k| scalar_value(g.r, *k)).collect();
        Program { name, lets, params }
    }

    /// The expected value of every let, and its [`B`]s.
    fn expected(&self) -> Vec<(V, Vec<B>)> {
        let (mut values, mut bounds) = (Vec::new(), Vec::new());
        for l in &self.lets {
            let v = eval(l, &self.params, &values);
            let b = bound(l, &self.params, &values, &bounds);
            values.push(v);
            bounds.push(b);
        }
        values.into_iter().zip(bounds).collect()
    }

    /// The 32 bits of component `c` of let `i` (named `e{i}`).
    fn bits(ty: T, i: usize, c: usize) -> String {
        let part = if ty.n == 1 { format!("e{i}") } else { format!("e{i}.{}", ['x', 'y', 'z', 'w'][c]) };
        match ty.k {
            K::I | K::F => format!("bitcast<u32>({part})"),
            K::U => part,
            K::B => format!("select(0u, 1u, {part})"),
        }
    }

    fn material(&self) -> String {
        let mut s = format!("[material]\nname = \"{}\"\nextends = \"weft:standard\"\n\n", self.name);
        for (i, k) in PARAMS.iter().enumerate() {
            let _ = writeln!(s, "[params.p{i}]\ntype = \"{}\"\n", ty_name(t(*k, 1)));
        }
        s.push_str("[variants]\nbuild = [\"alpha_mode=opaque\"]\n\n[code]\nfragment_main = '''\nfn fragment_main(input: Varyings) -> vec4<f32> {\n    let column = u32(input.clip_position.x);\n    var v = 0u;\n");
        for (i, l) in self.lets.iter().enumerate() {
            let _ = writeln!(s, "    let e{i} = {};", text(l));
        }
        let mut column = 0;
        for (i, l) in self.lets.iter().enumerate() {
            for c in 0..l.ty.n as usize {
                let _ = writeln!(s, "    if column == {column}u {{ v = {}; }}", Self::bits(l.ty, i, c));
                column += 1;
            }
        }
        s.push_str("    return vec4<f32>(f32(v & 255u), f32((v >> 8u) & 255u), f32((v >> 16u) & 255u), f32(v >> 24u)) / 255.0;\n}\n'''\n");
        s
    }

    /// The let `i` with every let it reads, as a minimal program.
    fn minimal(&self, i: usize) -> String {
        fn reads(e: &X, out: &mut Vec<usize>) {
            match &e.e {
                E::Let(j) => out.push(*j),
                E::Splat(a) | E::Swizzle(a, _) | E::Neg(a) | E::Not(a) | E::BitNot(a) | E::Cast(a) => reads(a, out),
                E::Bin(_, a, b) | E::Shift(_, a, b) | E::Cmp(_, a, b) | E::Logic(_, a, b) => {
                    reads(a, out);
                    reads(b, out);
                }
                E::Select(f, tr, c) => {
                    reads(f, out);
                    reads(tr, out);
                    reads(c, out);
                }
                E::Construct(args) | E::Call(_, args) => args.iter().for_each(|a| reads(a, out)),
                _ => {}
            }
        }
        let mut need = vec![i];
        let mut k = 0;
        while k < need.len() {
            let mut more = Vec::new();
            reads(&self.lets[need[k]], &mut more);
            for m in more {
                if !need.contains(&m) {
                    need.push(m);
                }
            }
            k += 1;
        }
        need.sort_unstable();
        let params: Vec<String> = self.params.iter().enumerate().map(|(j, v)| format!("p{j} = {v:?}")).collect();
        let mut out = format!("params: {}\n", params.join(", "));
        for j in need {
            let _ = writeln!(out, "let e{j}: {} = {};", ty_name(self.lets[j].ty), text(&self.lets[j]));
        }
        out
    }
}

/// Whether `got` (a target's bits) is what `want` says, within its bound `b`; `None` where
/// nothing can be said (unsure, or not finite).
fn agrees(want: S, b: B, got: u32) -> Option<bool> {
    match want {
        _ if b.unsure => None,
        S::F(w) if !w.is_finite() => None,
        S::F(w) => {
            let g = f32::from_bits(got);
            let tolerance = b.err.max(w.abs() as f64 * 2f64.powi(-20));
            Some(g.to_bits() == w.to_bits() || ((g - w).abs() as f64) <= tolerance)
        }
        w => Some(w.bits() == got),
    }
}

/// Column `i`'s 32 bits in a picture of 8-bit values stored as floats (row 0).
fn column_bits(pixels: &[[f32; 4]], i: usize) -> u32 {
    let p = pixels[i];
    let byte = |c: f32| ((c * 255.0).round().clamp(0.0, 255.0)) as u32;
    byte(p[0]) | byte(p[1]) << 8 | byte(p[2]) << 16 | byte(p[3]) << 24
}

#[test]
fn vulkan_and_desktop_gl_compute_what_wgsl_says() {
    let seed: u64 = std::env::var("DIFF_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(39);
    let count: usize = std::env::var("DIFF_PROGRAMS").ok().and_then(|s| s.parse().ok()).unwrap_or(120);
    let started = std::time::Instant::now();
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let programs: Vec<Program> = (0..count).map(|i| Program::generate(&mut rng, format!("diff{i}"))).collect();
    let dir = tempfile::tempdir().expect("temp dir");
    let (src, lib_dir) = (dir.path().join("src"), dir.path().join("lib"));
    std::fs::create_dir(&src).expect("mkdir");
    for p in &programs {
        std::fs::write(src.join(format!("{}.toml", p.name)), p.material()).expect("write");
    }
    let options = weft_compiler::Options {
        targets: vec![weft_compiler::Target::Wgsl, weft_compiler::Target::Glsl],
        ..Default::default()
    };
    weft_compiler::library::build_dir(&src, &lib_dir, &options)
        .unwrap_or_else(|f| panic!("generated programs must compile:\n{}", f.render()));
    let built = started.elapsed();

    let gpu = common::gpu();
    let lib = Library::open(&lib_dir).expect("the library");
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    renderer.set_samples(1).expect("one sample");
    let mesh = Arc::new(Mesh::plane(1));
    std::fs::write(dir.path().join("vertices.bin"), bytemuck::cast_slice(&mesh.vertices)).expect("write");
    std::fs::write(dir.path().join("indices.bin"), bytemuck::cast_slice(&mesh.indices)).expect("write");
    let (mut jobs, mut vulkan) = (Vec::new(), Vec::new());
    for p in &programs {
        let mut m = lib.instance(&p.name).expect("instance");
        for (i, v) in p.params.iter().enumerate() {
            let value = match *v {
                S::I(x) => Value::I32(x),
                S::U(x) => Value::U32(x),
                S::F(x) => Value::F32(x),
                S::B(x) => Value::Bool(x),
            };
            m.set(&format!("p{i}"), value).expect("param");
        }
        let key = m.variant_key();
        let block = m.block_bytes().to_vec();
        let mut scene = Scene::new(Camera::ortho_front());
        scene.environment = Environment::off();
        scene.add(mesh.clone(), m);
        jobs.push(common::gl_job(dir.path(), &mut renderer, &lib, &scene, &p.name, &key, &block, SIZE));
        vulkan.push(renderer.render(&lib, &scene, SIZE, SIZE).expect("render").rgba);
    }
    let vulkan_done = started.elapsed();
    let packet = serde_json::json!({ "library": lib_dir, "jobs": jobs });
    std::fs::write(dir.path().join("packet.json"), packet.to_string()).expect("write");
    let out = std::process::Command::new("python3")
        .arg(common::root().join("tests/gl_draw.py"))
        .arg(dir.path())
        .output()
        .expect("python3 runs");
    let log = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "desktop GL failed (or PyOpenGL/EGL is missing):\n{log}");

    let (mut values, mut floats, mut vectors, mut skipped, mut failures) = (0usize, 0usize, 0usize, 0usize, Vec::new());
    for (p, vk) in programs.iter().zip(&vulkan) {
        let raw = std::fs::read(dir.path().join(format!("{}.gl.f32", p.name))).expect("GL's picture");
        let gl: Vec<[f32; 4]> =
            bytemuck::cast_slice::<u8, f32>(&raw).chunks(4).map(|c| [c[0], c[1], c[2], c[3]]).collect();
        let expected = p.expected();
        let columns = expected
            .iter()
            .enumerate()
            .flat_map(|(i, (v, b))| v.iter().zip(b).enumerate().map(move |(c, (s, b))| (i, c, *s, *b)));
        for (column, (i, c, want, b)) in columns.enumerate() {
            let (v, g) = (column_bits(vk, column), column_bits(&gl, column));
            match (agrees(want, b, v), agrees(want, b, g)) {
                (Some(true), Some(true)) => values += 1,
                (None, _) | (_, None) => skipped += 1,
                (vo, go) => failures.push(format!(
                    "{} e{i}[{c}]: WGSL says {want:?} ({:#010x}); Vulkan {v:#010x}{}, desktop GL {g:#010x}{}\n{}",
                    p.name,
                    want.bits(),
                    if vo == Some(true) { " (agrees)" } else { "" },
                    if go == Some(true) { " (agrees)" } else { "" },
                    p.minimal(i)
                )),
            }
            floats += usize::from(matches!(want, S::F(_)));
            vectors += usize::from(p.lets[i].ty.n > 1);
        }
    }
    println!(
        "differential (seed {seed}): {count} programs, {} values compared ({floats} of them f32, {vectors} vector components), {skipped} skipped (unsure or not finite), {} mismatches; build {:.1} s, Vulkan {:.1} s, desktop GL {:.1} s",
        values + failures.len(),
        failures.len(),
        built.as_secs_f64(),
        (vulkan_done - built).as_secs_f64(),
        (started.elapsed() - vulkan_done).as_secs_f64()
    );
    assert!(
        failures.is_empty(),
        "{} mismatches:\n{}",
        failures.len(),
        failures.iter().take(5).cloned().collect::<Vec<_>>().join("\n")
    );
}

/// The generator writes what the checker accepts, and the evaluation follows WGSL on the
/// cases the issue names (a test of the test).
#[test]
fn the_evaluation_is_wgsl() {
    let int = t(K::I, 1);
    let i = |v| x(int, E::Lit(vec![S::I(v)]));
    let bin = |op, a, b| eval(&x(int, E::Bin(op, Box::new(a), Box::new(b))), &[], &[]);
    assert_eq!(bin("%", i(-4), i(-3)), vec![S::I(-1)]);
    assert_eq!(bin("%", i(-4), i(3)), vec![S::I(-1)]);
    assert_eq!(bin("/", i(i32::MIN), i(-1)), vec![S::I(i32::MIN)]);
    assert_eq!(bin("/", i(7), i(0)), vec![S::I(7)]);
    assert_eq!(bin("%", i(7), i(0)), vec![S::I(0)]);
    let big = x(t(K::U, 1), E::Lit(vec![S::U(0x9000_0000)]));
    assert_eq!(eval(&x(t(K::U, 1), E::Call("abs", vec![big])), &[], &[]), vec![S::U(0x9000_0000)]);
    assert_eq!(text(&i(i32::MIN)), "(-2147483647i - 1i)");
    assert_eq!(bit_function("first_leading_bit", (-1i32) as u32, true), u32::MAX);
    assert_eq!(bit_function("first_leading_bit", (-8i32) as u32, true), 2);
    assert_eq!(bit_function("first_leading_bit", 0x10, false), 4);
    assert_eq!(bit_function("first_trailing_bit", 0, false), u32::MAX);
    assert_eq!(bit_function("count_leading_zeros", 0, false), 32);
    assert_eq!(bit_field(0xF0, None, 4, 4, false), 0xF);
    assert_eq!(bit_field(0x80, None, 4, 4, true), 0xFFFF_FFF8, "sign-extended");
    assert_eq!(bit_field(0, Some(0xFFF), 4, 100, false), 0xFFF0, "the count clamped to 28");
    assert_eq!(bit_field(0xFFFF_FFFF, Some(0), 28, 8, false), 0x0FFF_FFFF, "the field ends at bit 31");
    assert_eq!(bit_field(7, None, 40, 3, false), 0, "the offset clamped to 32: an empty field");
    // A vector by a scalar, component-wise.
    let v = x(t(K::I, 2), E::Lit(vec![S::I(-7), S::I(7)]));
    assert_eq!(eval(&x(t(K::I, 2), E::Bin("%", Box::new(v), Box::new(i(2)))), &[], &[]), vec![S::I(-1), S::I(1)]);
}
