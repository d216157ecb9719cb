//! The targets compute the same values (issue 39). A seeded generator writes random valid
//! programs over the DSL's scalar expression language (i32, u32, f32 and bool arithmetic,
//! `/` and `%`, bit operations and shifts, comparisons, logic, `select`, conversions, `abs`,
//! `min`, `max`, `floor`), each a material whose `fragment_main` computes up to 64 values
//! from its params (uniforms, so nothing folds at compile time) and writes value `x` to the
//! pixels of column `x` as its four bytes. Every program is drawn through Vulkan (lavapipe:
//! weft-runtime, WGSL through wgpu to SPIR-V) and desktop GL 4.5 (llvmpipe: the golden path
//! of `tests/gl_draw.py`, GLSL 450 from the manifest alone), and both are compared with an
//! evaluation of the program with WGSL's semantics in Rust: integers and bools bit-exact,
//! floats within 2^-18 of their magnitude (GLSL may contract `a * b + c`). A mismatch prints
//! the smallest failing value with the lets it reads: a minimal program.
//!
//! `DIFF_SEED=N` draws new programs (the test command's seed is fixed), `DIFF_PROGRAMS=N`
//! how many (default 120); the run prints its counts (BENCHMARKS.md, "Differential").

mod common;

use std::fmt::Write as _;
use std::sync::Arc;
use weft_runtime::*;

/// Pixels a side: a program computes at most this many values.
const SIZE: u32 = 64;

#[derive(Clone, Copy, PartialEq, Debug)]
enum T {
    I,
    U,
    F,
    B,
}

#[derive(Clone, Debug)]
enum E {
    Param(usize),
    Let(usize),
    I(i32),
    U(u32),
    F(f32),
    Neg(Box<X>),
    Not(Box<X>),
    BitNot(Box<X>),
    /// An arithmetic or bit operation: `+ - * / % & | ^`.
    Bin(&'static str, Box<X>, Box<X>),
    /// `<<` or `>>`, the amount masked to the bit width (`& 31u`).
    Shift(&'static str, Box<X>, Box<X>),
    Cmp(&'static str, Box<X>, Box<X>),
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

/// The params every program has: their types (`p0` ..).
const PARAMS: &[T] = &[T::I, T::I, T::I, T::U, T::U, T::F, T::F];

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
        if self.r.chance(30) && ty != T::B {
            return self.literal(ty);
        }
        self.value(ty, depth)
    }

    fn literal(&mut self, ty: T) -> X {
        match ty {
            T::I => x(T::I, E::I(int_value(self.r))),
            T::U => x(T::U, E::U(uint_value(self.r))),
            T::F => x(T::F, E::F(float_value(self.r))),
            T::B => x(T::B, E::Cmp("==", Box::new(self.leaf(T::I)), Box::new(self.literal(T::I)))),
        }
    }

    fn leaf(&mut self, ty: T) -> X {
        let lets: Vec<usize> = (0..self.lets.len()).filter(|i| self.lets[*i] == ty).collect();
        if !lets.is_empty() && self.r.chance(40) {
            return x(ty, E::Let(*self.r.pick(&lets)));
        }
        let params: Vec<usize> = (0..PARAMS.len()).filter(|i| PARAMS[*i] == ty).collect();
        match params.is_empty() {
            false => x(ty, E::Param(*self.r.pick(&params))),
            // A bool from a comparison of an integer param.
            true => x(T::B, E::Cmp("<", Box::new(self.leaf(T::I)), Box::new(self.literal(T::I)))),
        }
    }

    fn node(&mut self, ty: T, d: u32) -> X {
        let b = Box::new;
        match ty {
            T::I | T::U => match self.r.below(12) {
                0..=3 => {
                    let op = *self.r.pick(&["+", "-", "*", "/", "%", "&", "|", "^"]);
                    let mut right = self.operand(ty, d);
                    // A literal 0 divisor is refused at compile time (as WGSL does).
                    if matches!(op, "/" | "%") && matches!(right.e, E::I(0) | E::U(0)) {
                        right = self.value(ty, d);
                    }
                    x(ty, E::Bin(op, b(self.value(ty, d)), b(right)))
                }
                4 => {
                    let op = *self.r.pick(&["<<", ">>"]);
                    x(ty, E::Shift(op, b(self.value(ty, d)), b(self.operand(T::U, d))))
                }
                5 if ty == T::I => x(ty, E::Neg(b(self.value(ty, d)))),
                5 => x(ty, E::BitNot(b(self.value(ty, d)))),
                6 => x(ty, E::BitNot(b(self.value(ty, d)))),
                7 => {
                    let from = if ty == T::I { *self.r.pick(&[T::U, T::F]) } else { *self.r.pick(&[T::I, T::F]) };
                    x(ty, E::Cast(b(self.value(from, d))))
                }
                8 => x(ty, E::Call("abs", vec![self.value(ty, d)])),
                9 => {
                    let f = *self.r.pick(&["min", "max"]);
                    x(ty, E::Call(f, vec![self.value(ty, d), self.operand(ty, d)]))
                }
                _ => x(ty, E::Select(b(self.operand(ty, d)), b(self.value(ty, d)), b(self.value(T::B, d)))),
            },
            T::F => match self.r.below(9) {
                0..=3 => {
                    let op = *self.r.pick(&["+", "-", "*"]);
                    x(ty, E::Bin(op, b(self.value(ty, d)), b(self.operand(ty, d))))
                }
                4 => x(ty, E::Neg(b(self.value(ty, d)))),
                5 => {
                    let from = *self.r.pick(&[T::I, T::U]);
                    x(ty, E::Cast(b(self.value(from, d))))
                }
                6 => {
                    let f = *self.r.pick(&["abs", "floor"]);
                    x(ty, E::Call(f, vec![self.value(ty, d)]))
                }
                7 => {
                    let f = *self.r.pick(&["min", "max"]);
                    x(ty, E::Call(f, vec![self.value(ty, d), self.operand(ty, d)]))
                }
                _ => x(ty, E::Select(b(self.operand(ty, d)), b(self.value(ty, d)), b(self.value(T::B, d)))),
            },
            T::B => match self.r.below(5) {
                0..=2 => {
                    let of = *self.r.pick(&[T::I, T::U, T::F]);
                    let op = *self.r.pick(&["==", "!=", "<", "<=", ">", ">="]);
                    x(T::B, E::Cmp(op, b(self.value(of, d)), b(self.operand(of, d))))
                }
                3 => {
                    let op = *self.r.pick(&["&&", "||"]);
                    x(T::B, E::Logic(op, b(self.value(T::B, d)), b(self.value(T::B, d))))
                }
                _ => x(T::B, E::Not(b(self.value(T::B, d)))),
            },
        }
    }
}

fn ty_name(t: T) -> &'static str {
    match t {
        T::I => "i32",
        T::U => "u32",
        T::F => "f32",
        T::B => "bool",
    }
}

/// `e` as DSL text, fully parenthesised.
fn text(e: &X) -> String {
    match &e.e {
        E::Param(i) => format!("p{i}"),
        E::Let(i) => format!("e{i}"),
        E::I(v) if *v == i32::MIN => "(-2147483647i - 1i)".into(),
        E::I(v) if *v < 0 => format!("(-{}i)", -(*v as i64)),
        E::I(v) => format!("{v}i"),
        E::U(v) => format!("{v}u"),
        E::F(v) if *v < 0.0 => format!("(-{:?}f)", -v),
        E::F(v) => format!("{v:?}f"),
        E::Neg(a) => format!("(-{})", text(a)),
        E::Not(a) => format!("(!{})", text(a)),
        E::BitNot(a) => format!("(~{})", text(a)),
        E::Bin(op, a, b) | E::Cmp(op, a, b) | E::Logic(op, a, b) => format!("({} {op} {})", text(a), text(b)),
        E::Shift(op, a, b) => format!("({} {op} ({} & 31u))", text(a), text(b)),
        E::Select(f, t, c) => format!("select({}, {}, {})", text(f), text(t), text(c)),
        E::Cast(a) => match (a.ty, e.ty) {
            (T::F, T::I) => format!("i32(clamp({}, -1000000.0, 1000000.0))", text(a)),
            (T::F, T::U) => format!("u32(clamp({}, 0.0, 1000000.0))", text(a)),
            (_, t) => format!("{}({})", ty_name(t), text(a)),
        },
        E::Call(f, args) => format!("{f}({})", args.iter().map(text).collect::<Vec<_>>().join(", ")),
    }
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum V {
    I(i32),
    U(u32),
    F(f32),
    B(bool),
}

impl V {
    fn bits(self) -> u32 {
        match self {
            V::I(v) => v as u32,
            V::U(v) => v,
            V::F(v) => v.to_bits(),
            V::B(v) => u32::from(v),
        }
    }
}

/// `e`'s value with WGSL's semantics: wrapping integer arithmetic, `x / 0 == x`, `x % 0 ==
/// 0`, `i32::MIN / -1 == i32::MIN`, a remainder with the dividend's sign, shifts by the
/// amount's low five bits, conversions that keep an integer's bits.
fn eval(e: &X, params: &[V], lets: &[V]) -> V {
    let ev = |a: &X| eval(a, params, lets);
    match &e.e {
        E::Param(i) => params[*i],
        E::Let(i) => lets[*i],
        E::I(v) => V::I(*v),
        E::U(v) => V::U(*v),
        E::F(v) => V::F(*v),
        E::Neg(a) => match ev(a) {
            V::I(v) => V::I(v.wrapping_neg()),
            V::F(v) => V::F(-v),
            v => v,
        },
        E::Not(a) => match ev(a) {
            V::B(v) => V::B(!v),
            v => v,
        },
        E::BitNot(a) => match ev(a) {
            V::I(v) => V::I(!v),
            V::U(v) => V::U(!v),
            v => v,
        },
        E::Bin(op, a, b) => match (ev(a), ev(b)) {
            (V::I(l), V::I(r)) => V::I(match *op {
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
            (V::U(l), V::U(r)) => V::U(match *op {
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
            (V::F(l), V::F(r)) => V::F(match *op {
                "+" => l + r,
                "-" => l - r,
                _ => l * r,
            }),
            (l, _) => l,
        },
        E::Shift(op, a, b) => {
            let n = ev(b).bits() & 31;
            match (ev(a), *op) {
                (V::I(v), "<<") => V::I(v.wrapping_shl(n)),
                (V::I(v), _) => V::I(v >> n),
                (V::U(v), "<<") => V::U(v.wrapping_shl(n)),
                (V::U(v), _) => V::U(v >> n),
                (v, _) => v,
            }
        }
        E::Cmp(op, a, b) => {
            let (l, r) = (ev(a), ev(b));
            let ord = match (l, r) {
                (V::I(l), V::I(r)) => l.partial_cmp(&r),
                (V::U(l), V::U(r)) => l.partial_cmp(&r),
                (V::F(l), V::F(r)) => l.partial_cmp(&r),
                (V::B(l), V::B(r)) => l.partial_cmp(&r),
                _ => None,
            };
            use std::cmp::Ordering::*;
            V::B(match (*op, ord) {
                (_, None) => *op == "!=",
                ("==", Some(o)) => o == Equal,
                ("!=", Some(o)) => o != Equal,
                ("<", Some(o)) => o == Less,
                ("<=", Some(o)) => o != Greater,
                (">", Some(o)) => o == Greater,
                (_, Some(o)) => o != Less,
            })
        }
        E::Logic(op, a, b) => match (ev(a), ev(b)) {
            (V::B(l), V::B(r)) => V::B(if *op == "&&" { l && r } else { l || r }),
            (l, _) => l,
        },
        E::Select(f, t, c) => match ev(c) {
            V::B(true) => ev(t),
            _ => ev(f),
        },
        E::Cast(a) => match (ev(a), e.ty) {
            (V::I(v), T::U) => V::U(v as u32),
            (V::U(v), T::I) => V::I(v as i32),
            (V::I(v), T::F) => V::F(v as f32),
            (V::U(v), T::F) => V::F(v as f32),
            (V::F(v), T::I) => V::I(v.clamp(-1_000_000.0, 1_000_000.0) as i32),
            (V::F(v), T::U) => V::U(v.clamp(0.0, 1_000_000.0) as u32),
            (v, _) => v,
        },
        E::Call(f, args) => {
            let a: Vec<V> = args.iter().map(ev).collect();
            match (*f, a.as_slice()) {
                ("abs", [V::I(v)]) => V::I(v.wrapping_abs()),
                ("abs", [V::U(v)]) => V::U(*v),
                ("abs", [V::F(v)]) => V::F(v.abs()),
                ("floor", [V::F(v)]) => V::F(v.floor()),
                ("min", [V::I(l), V::I(r)]) => V::I(*l.min(r)),
                ("min", [V::U(l), V::U(r)]) => V::U(*l.min(r)),
                ("min", [V::F(l), V::F(r)]) => V::F(l.min(*r)),
                ("max", [V::I(l), V::I(r)]) => V::I(*l.max(r)),
                ("max", [V::U(l), V::U(r)]) => V::U(*l.max(r)),
                ("max", [V::F(l), V::F(r)]) => V::F(l.max(*r)),
                (_, [v, ..]) => *v,
                _ => V::B(false),
            }
        }
    }
}

/// One generated program: its lets, its params' values, and the material text.
struct Program {
    name: String,
    lets: Vec<X>,
    params: Vec<V>,
}

impl Program {
    fn generate(r: &mut Rng, name: String) -> Program {
        let count = 16 + r.below(SIZE as u64 - 16) as usize;
        let mut g = Gen { r, lets: Vec::new() };
        let mut lets = Vec::new();
        for _ in 0..count {
            let ty = *g.r.pick(&[T::I, T::I, T::U, T::U, T::F, T::B]);
            let depth = 1 + g.r.below(4) as u32;
            let e = g.node(ty, depth);
            g.lets.push(ty);
            lets.push(e);
        }
        let params = PARAMS
            .iter()
            .map(|t| match t {
                T::I => V::I(int_value(g.r)),
                T::U => V::U(uint_value(g.r)),
                _ => V::F(float_value(g.r)),
            })
            .collect();
        Program { name, lets, params }
    }

    /// The expected value of every let.
    fn expected(&self) -> Vec<V> {
        let mut out = Vec::new();
        for l in &self.lets {
            let v = eval(l, &self.params, &out);
            out.push(v);
        }
        out
    }

    fn bits(e: &X, name: &str) -> String {
        match e.ty {
            T::I | T::F => format!("bitcast<u32>({name})"),
            T::U => name.to_string(),
            T::B => format!("select(0u, 1u, {name})"),
        }
    }

    fn material(&self) -> String {
        let mut s = format!("[material]\nname = \"{}\"\nextends = \"weft:standard\"\n\n", self.name);
        for (i, t) in PARAMS.iter().enumerate() {
            let _ = writeln!(s, "[params.p{i}]\ntype = \"{}\"\n", ty_name(*t));
        }
        s.push_str("[variants]\nbuild = [\"alpha_mode=opaque\"]\n\n[code]\nfragment_main = '''\nfn fragment_main(input: Varyings) -> vec4<f32> {\n    let column = u32(input.clip_position.x);\n    var v = 0u;\n");
        for (i, l) in self.lets.iter().enumerate() {
            let _ = writeln!(s, "    let e{i} = {};", text(l));
        }
        for (i, l) in self.lets.iter().enumerate() {
            let _ = writeln!(s, "    if column == {i}u {{ v = {}; }}", Self::bits(l, &format!("e{i}")));
        }
        s.push_str("    return vec4<f32>(f32(v & 255u), f32((v >> 8u) & 255u), f32((v >> 16u) & 255u), f32(v >> 24u)) / 255.0;\n}\n'''\n");
        s
    }

    /// The let `i` with every let it reads, as a minimal program.
    fn minimal(&self, i: usize) -> String {
        fn reads(e: &X, out: &mut Vec<usize>) {
            match &e.e {
                E::Let(j) => out.push(*j),
                E::Neg(a) | E::Not(a) | E::BitNot(a) | E::Cast(a) => reads(a, out),
                E::Bin(_, a, b) | E::Shift(_, a, b) | E::Cmp(_, a, b) | E::Logic(_, a, b) => {
                    reads(a, out);
                    reads(b, out);
                }
                E::Select(f, t, c) => {
                    reads(f, out);
                    reads(t, out);
                    reads(c, out);
                }
                E::Call(_, args) => args.iter().for_each(|a| reads(a, out)),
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

/// Whether `got` (a target's bits) is what `want` says.
fn agrees(want: V, got: u32) -> Option<bool> {
    match want {
        V::F(w) if !w.is_finite() => None,
        V::F(w) => {
            let g = f32::from_bits(got);
            Some(g.to_bits() == w.to_bits() || (g - w).abs() <= w.abs().max(1.0) * 2f32.powi(-18))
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
                V::I(x) => Value::I32(x),
                V::U(x) => Value::U32(x),
                V::F(x) => Value::F32(x),
                V::B(x) => Value::Bool(x),
            };
            m.set(&format!("p{i}"), value).expect("param");
        }
        let key = m.variant_key();
        let block = m.block_bytes().to_vec();
        let mut scene = Scene::new(Camera::ortho_front());
        scene.environment = Environment::off();
        scene.add(mesh.clone(), m);
        let bytes = renderer.uniform_bytes(&lib, &scene, SIZE, SIZE).expect("uniform bytes");
        vulkan.push(renderer.render(&lib, &scene, SIZE, SIZE).expect("render").rgba);
        let write = |file: String, data: &[u8]| {
            std::fs::write(dir.path().join(&file), data).expect("write");
            file
        };
        let draws: Vec<_> = bytes
            .draws
            .iter()
            .enumerate()
            .map(|(i, d)| serde_json::json!({ "pass": d.pass, "instances": d.instances, "bytes": write(format!("{}.draw{i}.bin", p.name), &d.bytes) }))
            .collect();
        jobs.push(serde_json::json!({
            "name": p.name, "material": p.name, "key": key, "size": SIZE,
            "vertices": "vertices.bin", "indices": "indices.bin",
            "frame": write(format!("{}.frame.bin", p.name), &bytes.frame),
            "block": write(format!("{}.block.bin", p.name), &block),
            "draws": draws,
        }));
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

    let (mut values, mut floats, mut skipped, mut failures) = (0usize, 0usize, 0usize, Vec::new());
    for (p, vk) in programs.iter().zip(&vulkan) {
        let raw = std::fs::read(dir.path().join(format!("{}.gl.f32", p.name))).expect("GL's picture");
        let gl: Vec<[f32; 4]> =
            bytemuck::cast_slice::<u8, f32>(&raw).chunks(4).map(|c| [c[0], c[1], c[2], c[3]]).collect();
        let expected = p.expected();
        for (i, want) in expected.iter().enumerate() {
            let (v, g) = (column_bits(vk, i), column_bits(&gl, i));
            match (agrees(*want, v), agrees(*want, g)) {
                (Some(true), Some(true)) => values += 1,
                (None, _) | (_, None) => skipped += 1,
                (vo, go) => failures.push(format!(
                    "{} e{i}: WGSL says {want:?} ({:#010x}); Vulkan {v:#010x}{}, desktop GL {g:#010x}{}\n{}",
                    p.name,
                    want.bits(),
                    if vo == Some(true) { " (agrees)" } else { "" },
                    if go == Some(true) { " (agrees)" } else { "" },
                    p.minimal(i)
                )),
            }
            floats += usize::from(matches!(want, V::F(_)));
        }
    }
    println!(
        "differential (seed {seed}): {count} programs, {} values compared ({floats} of them f32), {skipped} skipped (not finite), {} mismatches; build {:.1} s, Vulkan {:.1} s, desktop GL {:.1} s",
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
    let i = |v| x(T::I, E::I(v));
    let bin = |op, a, b| eval(&x(T::I, E::Bin(op, Box::new(a), Box::new(b))), &[], &[]);
    assert_eq!(bin("%", i(-4), i(-3)), V::I(-1));
    assert_eq!(bin("%", i(-4), i(3)), V::I(-1));
    assert_eq!(bin("/", i(i32::MIN), i(-1)), V::I(i32::MIN));
    assert_eq!(bin("/", i(7), i(0)), V::I(7));
    assert_eq!(bin("%", i(7), i(0)), V::I(0));
    let abs = eval(&x(T::U, E::Call("abs", vec![x(T::U, E::U(0x9000_0000))])), &[], &[]);
    assert_eq!(abs, V::U(0x9000_0000));
    assert_eq!(text(&i(i32::MIN)), "(-2147483647i - 1i)");
}
