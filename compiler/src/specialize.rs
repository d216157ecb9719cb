//! The specialisation stage: one static variant of a checked program. Every static feature
//! test is folded to a constant, `if` statements and expressions whose condition folds keep
//! only the arm taken, `&&`/`||` keep only the operands that still matter, and the functions
//! the two stage functions reach under this variant are listed callee-first. The static
//! feature rules live here and nowhere else; lowering reads only the [`Specialized`] program.

use crate::check::typed::{Expr, ExprKind, Function, Literal, Program, Stmt, StmtKind, StmtPart};
use crate::check::{FRAGMENT_MAIN, VERTEX_MAIN};
use crate::dsl::ast::{BinOp, UnOp};
use crate::material::{FeatureMode, Material};
use crate::variants::VariantKey;
use rustc_hash::FxHashMap;
use std::sync::{Arc, Mutex};

/// One variant of a program. Functions with nothing to fold are borrowed from the program,
/// not copied (most of the Standard's library is plain math).
#[derive(Clone, Debug)]
pub struct Specialized<'p> {
    /// The reachable functions, rewritten, by their index in the checked program (calls keep
    /// those indices); `None` for functions this variant never calls.
    pub functions: Vec<Option<SpecializedFn<'p>>>,
    /// The reachable functions' indices, callees before their callers.
    pub order: Vec<usize>,
    /// The indices of `vertex_main` and `fragment_main`.
    pub vertex: usize,
    pub fragment: usize,
}

/// A function of a [`Specialized`] program.
#[derive(Clone, Debug)]
pub enum SpecializedFn<'p> {
    /// Nothing in it folds: the checked program's function itself.
    Unchanged(&'p Function),
    /// Rewritten for the values of the static features it tests (shared, through a
    /// [`Cache`], by every variant that agrees on those values).
    Rewritten(Arc<Function>),
}

impl std::ops::Deref for SpecializedFn<'_> {
    type Target = Function;
    fn deref(&self) -> &Function {
        match self {
            SpecializedFn::Unchanged(f) => f,
            SpecializedFn::Rewritten(f) => f,
        }
    }
}

impl Specialized<'_> {
    /// The rewritten function at `index` (of the checked program), if this variant reaches it.
    pub fn function(&self, index: usize) -> Option<&Function> {
        self.functions.get(index).and_then(|f| f.as_deref())
    }
}

/// Specialised functions of one material's program, shared by its variants: a function is
/// rewritten once per combination of the static features *it* tests, not once per variant.
/// Safe to share between threads; one cache belongs to one program and material.
#[derive(Debug, Default)]
pub struct Cache {
    /// Per function: the static features it tests (computed once).
    tested: Mutex<FxHashMap<usize, Arc<Vec<usize>>>>,
    /// (function, values of its tested features) -> the rewritten function.
    rewritten: Mutex<FxHashMap<RewriteKey, Arc<Function>>>,
}

/// A function's index and the value indices of the static features it tests.
type RewriteKey = (usize, Vec<u8>);

/// Why a program cannot be specialised: it lacks a stage function (the checker reports that
/// for every complete material, so this is a bug when it happens).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the program has no `{0}` function")]
pub struct MissingStage(pub &'static str);

/// Folds a condition over static features and constants; `None` if it depends on run-time
/// values (a dynamic feature, a uniform, a varying).
pub fn fold(e: &Expr, m: &Material, key: &VariantKey) -> Option<bool> {
    match &e.kind {
        ExprKind::Literal(Literal::Bool(b)) => Some(*b),
        ExprKind::FeatureIs { feature, values } => {
            if m.features[*feature].mode == FeatureMode::Dynamic {
                return None;
            }
            let v = key.value(*feature)?;
            Some(values & (1 << v) != 0)
        }
        ExprKind::Unary(UnOp::Not, x) => fold(x, m, key).map(|b| !b),
        ExprKind::Binary(BinOp::And, a, b) => match (fold(a, m, key), fold(b, m, key)) {
            (Some(false), _) | (_, Some(false)) => Some(false),
            (Some(true), Some(true)) => Some(true),
            _ => None,
        },
        ExprKind::Binary(BinOp::Or, a, b) => match (fold(a, m, key), fold(b, m, key)) {
            (Some(true), _) | (_, Some(true)) => Some(true),
            (Some(false), Some(false)) => Some(false),
            _ => None,
        },
        _ => None,
    }
}

/// Specialises `program` (checked from `m`) for the static variant `key`.
pub fn specialize<'p>(program: &'p Program, m: &Material, key: &VariantKey) -> Result<Specialized<'p>, MissingStage> {
    specialize_with(program, m, key, &Cache::default())
}

/// [`specialize`], sharing rewritten functions with the other variants of `cache`.
pub fn specialize_with<'p>(
    program: &'p Program,
    m: &Material,
    key: &VariantKey,
    cache: &Cache,
) -> Result<Specialized<'p>, MissingStage> {
    let vertex = program.function(VERTEX_MAIN).ok_or(MissingStage(VERTEX_MAIN))?;
    let fragment = program.function(FRAGMENT_MAIN).ok_or(MissingStage(FRAGMENT_MAIN))?;
    let mut s = Specializer { m, key, program, cache, out: vec![None; program.functions.len()], order: Vec::new() };
    let mut seen = vec![false; program.functions.len()];
    for root in [vertex, fragment] {
        s.reach(root, &mut seen);
    }
    Ok(Specialized { functions: s.out, order: s.order, vertex, fragment })
}

struct Specializer<'a, 'p> {
    m: &'a Material,
    key: &'a VariantKey,
    program: &'p Program,
    cache: &'a Cache,
    out: Vec<Option<SpecializedFn<'p>>>,
    order: Vec<usize>,
}

impl<'p> Specializer<'_, 'p> {
    /// Rewrites function `f`, then the functions it calls (in call order), then lists `f`.
    fn reach(&mut self, f: usize, seen: &mut [bool]) {
        if seen[f] {
            return;
        }
        seen[f] = true;
        let source: &'p Function = &self.program.functions[f];
        let mut calls = Vec::new();
        if self.block_folds(&source.body) {
            let rewritten = self.rewritten(f, source);
            calls_in_block(&rewritten.body, &mut calls);
            self.out[f] = Some(SpecializedFn::Rewritten(rewritten));
        } else {
            calls_in_block(&source.body, &mut calls);
            self.out[f] = Some(SpecializedFn::Unchanged(source));
        }
        for c in calls {
            self.reach(c, seen);
        }
        self.order.push(f);
    }

    fn fold(&self, e: &Expr) -> Option<bool> {
        fold(e, self.m, self.key)
    }

    /// Function `f` rewritten for this variant, from the cache when another variant with the
    /// same values of the features `f` tests made it.
    fn rewritten(&self, f: usize, source: &Function) -> Arc<Function> {
        let tested = {
            let mut t = self.cache.tested.lock().unwrap_or_else(|p| p.into_inner());
            t.entry(f)
                .or_insert_with(|| {
                    let mut features = Vec::new();
                    tested_in_block(&source.body, self.m, &mut features);
                    features.sort_unstable();
                    features.dedup();
                    Arc::new(features)
                })
                .clone()
        };
        let values: Vec<u8> = tested.iter().map(|&i| self.key.value(i).map_or(u8::MAX, |v| v as u8)).collect();
        let id = (f, values);
        if let Some(hit) = self.cache.rewritten.lock().unwrap_or_else(|p| p.into_inner()).get(&id) {
            return hit.clone();
        }
        let made = Arc::new(Function {
            name: source.name.clone(),
            name_span: source.name_span,
            params: source.params.clone(),
            ret: source.ret.clone(),
            locals: source.locals.clone(),
            body: self.block(&source.body),
            span: source.span,
            origin: source.origin.clone(),
        });
        self.cache.rewritten.lock().unwrap_or_else(|p| p.into_inner()).entry(id).or_insert(made).clone()
    }

    /// Whether specialising `stmts` changes anything: a static feature test, or a condition
    /// or `&&`/`||` operand that folds.
    fn block_folds(&self, stmts: &[Stmt]) -> bool {
        stmts.iter().any(|s| match &s.kind {
            StmtKind::If { cond, then, otherwise } => {
                self.fold(cond).is_some()
                    || self.expr_folds(cond)
                    || self.block_folds(then)
                    || self.block_folds(otherwise)
            }
            StmtKind::Let(_, e) | StmtKind::Expr(e) | StmtKind::Var(_, Some(e)) | StmtKind::Return(Some(e)) => {
                self.expr_folds(e)
            }
            StmtKind::Assign { place, value, .. } => self.expr_folds(place) || self.expr_folds(value),
            StmtKind::For { body, .. } | StmtKind::Block(body) => self.block_folds(body),
            StmtKind::Var(_, None)
            | StmtKind::Return(None)
            | StmtKind::Break
            | StmtKind::Continue
            | StmtKind::Discard => false,
        })
    }

    fn expr_folds(&self, e: &Expr) -> bool {
        match &e.kind {
            ExprKind::FeatureIs { feature, .. } => self.m.features[*feature].mode == FeatureMode::Static,
            ExprKind::Binary(BinOp::And | BinOp::Or, a, b) => {
                self.fold(a).is_some() || self.fold(b).is_some() || self.expr_folds(a) || self.expr_folds(b)
            }
            ExprKind::If(c, a, b) => {
                self.fold(c).is_some() || self.expr_folds(c) || self.expr_folds(a) || self.expr_folds(b)
            }
            ExprKind::Unary(_, x) | ExprKind::Field(x, _) | ExprKind::Swizzle(x, _) | ExprKind::Convert(x) => {
                self.expr_folds(x)
            }
            ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => self.expr_folds(a) || self.expr_folds(b),
            ExprKind::Call(_, args) | ExprKind::Builtin(_, args) | ExprKind::Construct(args) => {
                args.iter().any(|a| self.expr_folds(a))
            }
            ExprKind::Literal(_)
            | ExprKind::Local(_)
            | ExprKind::Arg(_)
            | ExprKind::Param(_)
            | ExprKind::Texture(_)
            | ExprKind::Engine(_) => false,
        }
    }

    fn block(&self, stmts: &[Stmt]) -> Vec<Stmt> {
        let mut out = Vec::with_capacity(stmts.len());
        self.statements(stmts, &mut out);
        out
    }

    /// Appends the specialised forms of `stmts` to `out`, up to the first that leaves the
    /// block (`return`, `discard`, `break`, `continue`): what follows one, which a taken arm
    /// spliced in place can leave behind (`if !feature.x { return a; } ...`), never runs, and
    /// its callees and textures must not be built.
    fn statements(&self, stmts: &[Stmt], out: &mut Vec<Stmt>) {
        for s in stmts {
            self.stmt(s, out);
            let leaves = out.last().is_some_and(|last| {
                matches!(last.kind, StmtKind::Return(_) | StmtKind::Discard | StmtKind::Break | StmtKind::Continue)
            });
            if leaves {
                return;
            }
        }
    }

    /// Appends the specialised form of `s` to `out`: a statically decided `if` contributes
    /// the statements of the arm taken, in place.
    fn stmt(&self, s: &Stmt, out: &mut Vec<Stmt>) {
        let kind = match &s.kind {
            StmtKind::If { cond, then, otherwise } => match self.fold(cond) {
                Some(taken) => {
                    self.statements(if taken { then } else { otherwise }, out);
                    return;
                }
                None => {
                    StmtKind::If { cond: self.expr(cond), then: self.block(then), otherwise: self.block(otherwise) }
                }
            },
            StmtKind::Let(id, e) => StmtKind::Let(*id, self.expr(e)),
            StmtKind::Var(id, e) => StmtKind::Var(*id, e.as_ref().map(|e| self.expr(e))),
            StmtKind::Assign { place, op, value } => {
                StmtKind::Assign { place: self.expr(place), op: *op, value: self.expr(value) }
            }
            StmtKind::For { var, from, to, body } => {
                StmtKind::For { var: *var, from: *from, to: *to, body: self.block(body) }
            }
            StmtKind::Return(e) => StmtKind::Return(e.as_ref().map(|e| self.expr(e))),
            StmtKind::Expr(e) => StmtKind::Expr(self.expr(e)),
            StmtKind::Block(body) => StmtKind::Block(self.block(body)),
            StmtKind::Break => StmtKind::Break,
            StmtKind::Continue => StmtKind::Continue,
            StmtKind::Discard => StmtKind::Discard,
        };
        out.push(Stmt { kind, span: s.span });
    }

    fn expr(&self, e: &Expr) -> Expr {
        let boxed = |x: &Expr| Box::new(self.expr(x));
        let kind = match &e.kind {
            ExprKind::FeatureIs { .. } => match self.fold(e) {
                Some(b) => ExprKind::Literal(Literal::Bool(b)),
                None => e.kind.clone(),
            },
            ExprKind::Binary(op @ (BinOp::And | BinOp::Or), a, b) => {
                if let Some(v) = self.fold(e) {
                    ExprKind::Literal(Literal::Bool(v))
                } else {
                    // One side static: `true && x` is `x`, `false || x` is `x`.
                    match (self.fold(a), self.fold(b)) {
                        (Some(_), None) => return self.expr(b),
                        (None, Some(_)) => return self.expr(a),
                        _ => ExprKind::Binary(*op, boxed(a), boxed(b)),
                    }
                }
            }
            ExprKind::If(c, a, b) => match self.fold(c) {
                Some(true) => return self.expr(a),
                Some(false) => return self.expr(b),
                None => ExprKind::If(boxed(c), boxed(a), boxed(b)),
            },
            ExprKind::Unary(op, x) => ExprKind::Unary(*op, boxed(x)),
            ExprKind::Binary(op, a, b) => ExprKind::Binary(*op, boxed(a), boxed(b)),
            ExprKind::Field(x, i) => ExprKind::Field(boxed(x), *i),
            ExprKind::Swizzle(x, c) => ExprKind::Swizzle(boxed(x), c.clone()),
            ExprKind::Index(a, b) => ExprKind::Index(boxed(a), boxed(b)),
            ExprKind::Call(f, args) => ExprKind::Call(*f, args.iter().map(|a| self.expr(a)).collect()),
            ExprKind::Builtin(b, args) => ExprKind::Builtin(*b, args.iter().map(|a| self.expr(a)).collect()),
            ExprKind::Construct(args) => ExprKind::Construct(args.iter().map(|a| self.expr(a)).collect()),
            ExprKind::Convert(x) => ExprKind::Convert(boxed(x)),
            ExprKind::Literal(_)
            | ExprKind::Local(_)
            | ExprKind::Arg(_)
            | ExprKind::Param(_)
            | ExprKind::Texture(_)
            | ExprKind::Engine(_) => e.kind.clone(),
        };
        Expr { kind, ty: e.ty.clone(), span: e.span }
    }
}

/// The static features `stmts` test.
fn tested_in_block(stmts: &[Stmt], m: &Material, out: &mut Vec<usize>) {
    for s in stmts {
        s.for_each_part(|p| match p {
            StmtPart::Expr(e) => tested_in_expr(e, m, out),
            StmtPart::Block(b) => tested_in_block(b, m, out),
        });
    }
}

fn tested_in_expr(e: &Expr, m: &Material, out: &mut Vec<usize>) {
    if let ExprKind::FeatureIs { feature, .. } = &e.kind {
        if m.features[*feature].mode == FeatureMode::Static {
            out.push(*feature);
        }
    }
    e.for_each_child(|x| tested_in_expr(x, m, out));
}

/// The functions `stmts` call, in evaluation order (arguments before the call).
fn calls_in_block(stmts: &[Stmt], out: &mut Vec<usize>) {
    for s in stmts {
        s.for_each_part(|p| match p {
            StmtPart::Expr(e) => calls_in_expr(e, out),
            StmtPart::Block(b) => calls_in_block(b, out),
        });
    }
}

fn calls_in_expr(e: &Expr, out: &mut Vec<usize>) {
    e.for_each_child(|x| calls_in_expr(x, out));
    if let ExprKind::Call(f, _) = &e.kind {
        out.push(*f);
    }
}

impl Specialized<'_> {
    /// A text dump of the variant: each reachable function callee-first, in DSL-like syntax
    /// with every expression's type where it is not obvious. For stage snapshots (a change to
    /// the checker or the fold shows in the stage that changed) and for reading what a
    /// variant really computes. Names come from `program` and `m`.
    pub fn dump(&self, program: &Program, m: &Material) -> String {
        let mut out = String::new();
        for &i in &self.order {
            let Some(f) = self.function(i) else { continue };
            let params: Vec<String> = f
                .params
                .iter()
                .map(|p| format!("{}{}: {}", if p.inout { "inout " } else { "" }, p.name, program.ty_name(&p.ty)))
                .collect();
            let ret = if f.ret == crate::check::typed::Ty::Void {
                String::new()
            } else {
                format!(" -> {}", program.ty_name(&f.ret))
            };
            out.push_str(&format!(
                "// [code] {} of {}\nfn {}({}){ret} {{\n",
                f.origin.hook,
                f.origin.material,
                f.name,
                params.join(", ")
            ));
            let d = Dumper { program, m, f };
            d.block(&f.body, 1, &mut out);
            out.push_str("}\n\n");
        }
        out
    }
}

struct Dumper<'a> {
    program: &'a Program,
    m: &'a Material,
    f: &'a Function,
}

impl Dumper<'_> {
    fn block(&self, stmts: &[Stmt], depth: usize, out: &mut String) {
        let pad = "    ".repeat(depth);
        for s in stmts {
            match &s.kind {
                StmtKind::Let(id, e) => {
                    let l = &self.f.locals[*id];
                    out.push_str(&format!(
                        "{pad}let {}: {} = {};\n",
                        l.name,
                        self.program.ty_name(&l.ty),
                        self.expr(e)
                    ));
                }
                StmtKind::Var(id, e) => {
                    let l = &self.f.locals[*id];
                    let init = e.as_ref().map(|e| format!(" = {}", self.expr(e))).unwrap_or_default();
                    out.push_str(&format!("{pad}var {}: {}{init};\n", l.name, self.program.ty_name(&l.ty)));
                }
                StmtKind::Assign { place, op, value } => {
                    let op = op.map(|o| o.symbol()).unwrap_or("");
                    out.push_str(&format!("{pad}{} {op}= {};\n", self.expr(place), self.expr(value)));
                }
                StmtKind::If { cond, then, otherwise } => {
                    out.push_str(&format!("{pad}if {} {{\n", self.expr(cond)));
                    self.block(then, depth + 1, out);
                    if !otherwise.is_empty() {
                        out.push_str(&format!("{pad}}} else {{\n"));
                        self.block(otherwise, depth + 1, out);
                    }
                    out.push_str(&format!("{pad}}}\n"));
                }
                StmtKind::For { var, from, to, body } => {
                    let v = &self.f.locals[*var].name;
                    out.push_str(&format!("{pad}for {v} in {}..{} {{\n", literal(*from), literal(*to)));
                    self.block(body, depth + 1, out);
                    out.push_str(&format!("{pad}}}\n"));
                }
                StmtKind::Return(e) => {
                    let v = e.as_ref().map(|e| format!(" {}", self.expr(e))).unwrap_or_default();
                    out.push_str(&format!("{pad}return{v};\n"));
                }
                StmtKind::Break => out.push_str(&format!("{pad}break;\n")),
                StmtKind::Continue => out.push_str(&format!("{pad}continue;\n")),
                StmtKind::Discard => out.push_str(&format!("{pad}discard;\n")),
                StmtKind::Expr(e) => out.push_str(&format!("{pad}{};\n", self.expr(e))),
                StmtKind::Block(body) => {
                    out.push_str(&format!("{pad}{{\n"));
                    self.block(body, depth + 1, out);
                    out.push_str(&format!("{pad}}}\n"));
                }
            }
        }
    }

    fn expr(&self, e: &Expr) -> String {
        let args = |a: &[Expr]| a.iter().map(|x| self.expr(x)).collect::<Vec<_>>().join(", ");
        match &e.kind {
            ExprKind::Literal(l) => literal(*l),
            ExprKind::Local(id) => self.f.locals[*id].name.clone(),
            ExprKind::Arg(i) => self.f.params[*i as usize].name.clone(),
            ExprKind::Param(i) => format!("param.{}", self.m.params[*i].name),
            ExprKind::Texture(i) => format!("texture.{}", self.m.textures[*i].name),
            ExprKind::Engine(g) => format!("{g:?}").to_lowercase(),
            ExprKind::FeatureIs { feature, values } => {
                let f = &self.m.features[*feature];
                let set: Vec<&str> =
                    (0..f.values.len()).filter(|v| values & (1 << v) != 0).map(|v| f.values[v].as_str()).collect();
                format!("(dynamic feature.{} in [{}])", f.name, set.join(", "))
            }
            ExprKind::Unary(op, x) => {
                let s = match op {
                    UnOp::Neg => "-",
                    UnOp::Not => "!",
                    UnOp::BitNot => "~",
                };
                format!("{s}{}", self.expr(x))
            }
            ExprKind::Binary(op, a, b) => format!("({} {} {})", self.expr(a), op.symbol(), self.expr(b)),
            ExprKind::Field(x, i) => {
                let name = match &x.ty {
                    crate::check::typed::Ty::Struct(s) => self.program.structs[*s].fields[*i as usize].0.clone(),
                    _ => format!("{i}"),
                };
                format!("{}.{name}", self.expr(x))
            }
            ExprKind::Swizzle(x, c) => {
                let s: String = c.iter().map(|i| ['x', 'y', 'z', 'w'][*i as usize % 4]).collect();
                format!("{}.{s}", self.expr(x))
            }
            ExprKind::Index(a, b) => format!("{}[{}]", self.expr(a), self.expr(b)),
            ExprKind::Call(f, a) => format!("{}({})", self.program.functions[*f].name, args(a)),
            ExprKind::Builtin(b, a) => format!("{}({})", builtin_name(*b), args(a)),
            ExprKind::Construct(a) => format!("{}({})", self.program.ty_name(&e.ty), args(a)),
            ExprKind::Convert(x) => format!("{}({})", self.program.ty_name(&e.ty), self.expr(x)),
            ExprKind::If(c, a, b) => format!("select({}, {}, {})", self.expr(b), self.expr(a), self.expr(c)),
        }
    }
}

fn literal(l: Literal) -> String {
    match l {
        Literal::F32(v) => format!("{v:?}"),
        Literal::I32(v) => format!("{v}i"),
        Literal::U32(v) => format!("{v}u"),
        Literal::Bool(b) => format!("{b}"),
    }
}

/// The DSL's name of a builtin, from the one table of builtins (`inverse_sqrt`, not naga's
/// `InverseSqrt`), so a specialised program reads as the material's code.
fn builtin_name(b: crate::check::typed::Builtin) -> String {
    use crate::check::typed::Builtin;
    if let Builtin::Bitcast(s) = b {
        return format!("bitcast<{}>", s.name());
    }
    crate::check::builtins::SIGNATURES
        .iter()
        .find(|sig| sig.op == b)
        .map(|sig| sig.name.to_string())
        .unwrap_or_else(|| format!("{b:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::SourceMap;

    const M: &str = r#"
[material]
name = "m"
extends = "weft:standard"

[features.glow]
values = [false, true]

[features.pulse]
values = [false, true]
mode = "dynamic"

[code]
surface = '''
fn glow_only() -> f32 {
    return 2.0;
}

fn surface(s: inout Surface) {
    if feature.glow {
        s.alpha = glow_only();
    }
    if feature.glow && feature.pulse {
        s.alpha = 0.5;
    }
    s.alpha = if feature.glow || s.alpha > 0.5 { 1.0 } else { 0.0 };
}
'''
"#;

    fn frontend() -> crate::Frontend {
        let mut sources = SourceMap::new();
        match crate::load_str(&mut sources, "m.toml", M) {
            Ok(fe) => fe,
            Err(d) => panic!("{}", crate::diag::render_all(&d, &sources)),
        }
    }

    fn specialised<'p>(fe: &'p crate::Frontend, key: &str) -> Specialized<'p> {
        let key = crate::variants::parse_key(&fe.material, key).expect("a key");
        specialize(&fe.program, &fe.material, &key).expect("stage functions")
    }

    #[test]
    fn a_static_if_keeps_only_the_arm_taken_and_its_callees() {
        let fe = frontend();
        let off = specialised(&fe, "glow=off");
        let glow_only = fe.program.function("glow_only").expect("declared");
        assert!(off.function(glow_only).is_none(), "only the dead arm calls it");
        let schlick = fe.program.function("fresnel_schlick").expect("the Standard's");
        assert!(
            matches!(off.functions[schlick], Some(SpecializedFn::Unchanged(_))),
            "nothing to fold: borrowed, not copied"
        );
        assert!(!off.order.contains(&glow_only));
        let surface = off.order.iter().rev().find(|&&i| fe.program.functions[i].name == "surface").expect("reached");
        let body = &off.function(*surface).expect("rewritten").body;
        // `if glow {..}` is gone; `glow && pulse` folds to false and its `if` is gone; the
        // `if` expression keeps only its run-time operand.
        assert_eq!(body.len(), 1, "{body:?}");
        let text = off.dump(&fe.program, &fe.material);
        assert!(text.contains("s.alpha = select(0.0, 1.0, (s.alpha > 0.5));"), "{text}");

        let on = specialised(&fe, "glow=on");
        assert!(on.function(glow_only).is_some());
        let pos = |i: usize| on.order.iter().position(|&x| x == i).expect("in order");
        let surface = fe.program.function("surface").expect("surface");
        assert!(pos(glow_only) < pos(surface), "callees come first: {:?}", on.order);
        let text = on.dump(&fe.program, &fe.material);
        assert!(text.contains("s.alpha = glow_only();"), "{text}");
        assert!(text.contains("if (dynamic feature.pulse in [on]) {"), "the dynamic half stays: {text}");
        assert!(text.contains("s.alpha = 1.0;"), "`glow || x` folds to true: {text}");
    }

    #[test]
    fn lowering_builds_exactly_the_reachable_functions() {
        let fe = frontend();
        let spec = specialised(&fe, "glow=off");
        let (module, usage) = crate::lower::lower(&fe.material, &fe.program, &spec).expect("lowers");
        assert_eq!(module.functions.len(), spec.order.len());
        assert_eq!(module.entry_points.len(), 2);
        let names: Vec<&str> = spec.order.iter().map(|&i| fe.program.functions[i].name.as_str()).collect();
        assert_eq!(usage.functions, names);
        assert!(!names.contains(&"glow_only"));
    }
}
