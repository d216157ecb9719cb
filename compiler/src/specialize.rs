//! The specialisation stage: one static variant of a checked program. Every static feature
//! test is folded to a constant, `if` statements and expressions whose condition folds keep
//! only the arm taken, `&&`/`||` keep only the operands that still matter, and the functions
//! the two stage functions reach under this variant are listed callee-first. The static
//! feature rules live here and nowhere else; lowering reads only the [`Specialized`] program.

use crate::check::typed::{Expr, ExprKind, Function, Literal, Program, Stmt, StmtKind};
use crate::dsl::ast::{BinOp, UnOp};
use crate::check::{FRAGMENT_MAIN, VERTEX_MAIN};
use crate::material::{FeatureMode, Material};
use crate::variants::VariantKey;

/// One variant of a program.
#[derive(Clone, Debug)]
pub struct Specialized {
    /// The reachable functions, rewritten, by their index in the checked program (calls keep
    /// those indices); `None` for functions this variant never calls.
    pub functions: Vec<Option<Function>>,
    /// The reachable functions' indices, callees before their callers.
    pub order: Vec<usize>,
    /// The indices of `vertex_main` and `fragment_main`.
    pub vertex: usize,
    pub fragment: usize,
}

impl Specialized {
    /// The rewritten function at `index` (of the checked program), if this variant reaches it.
    pub fn function(&self, index: usize) -> Option<&Function> {
        self.functions.get(index).and_then(Option::as_ref)
    }
}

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
pub fn specialize(program: &Program, m: &Material, key: &VariantKey) -> Result<Specialized, MissingStage> {
    let vertex = program.function(VERTEX_MAIN).ok_or(MissingStage(VERTEX_MAIN))?;
    let fragment = program.function(FRAGMENT_MAIN).ok_or(MissingStage(FRAGMENT_MAIN))?;
    let mut s = Specializer { m, key, program, out: vec![None; program.functions.len()], order: Vec::new() };
    let mut seen = vec![false; program.functions.len()];
    for root in [vertex, fragment] {
        s.reach(root, &mut seen);
    }
    Ok(Specialized { functions: s.out, order: s.order, vertex, fragment })
}

struct Specializer<'a> {
    m: &'a Material,
    key: &'a VariantKey,
    program: &'a Program,
    out: Vec<Option<Function>>,
    order: Vec<usize>,
}

impl Specializer<'_> {
    /// Rewrites function `f`, then the functions it calls (in call order), then lists `f`.
    fn reach(&mut self, f: usize, seen: &mut [bool]) {
        if seen[f] {
            return;
        }
        seen[f] = true;
        let source = &self.program.functions[f];
        let body = self.block(&source.body);
        let mut calls = Vec::new();
        calls_in_block(&body, &mut calls);
        self.out[f] = Some(Function {
            name: source.name.clone(),
            params: source.params.clone(),
            ret: source.ret.clone(),
            locals: source.locals.clone(),
            body,
            span: source.span,
            origin: source.origin.clone(),
        });
        for c in calls {
            self.reach(c, seen);
        }
        self.order.push(f);
    }

    fn fold(&self, e: &Expr) -> Option<bool> {
        fold(e, self.m, self.key)
    }

    fn block(&self, stmts: &[Stmt]) -> Vec<Stmt> {
        let mut out = Vec::with_capacity(stmts.len());
        for s in stmts {
            self.stmt(s, &mut out);
        }
        out
    }

    /// Appends the specialised form of `s` to `out`: a statically decided `if` contributes
    /// the statements of the arm taken, in place.
    fn stmt(&self, s: &Stmt, out: &mut Vec<Stmt>) {
        let kind = match &s.kind {
            StmtKind::If { cond, then, otherwise } => match self.fold(cond) {
                Some(taken) => {
                    for x in if taken { then } else { otherwise } {
                        self.stmt(x, out);
                    }
                    return;
                }
                None => StmtKind::If { cond: self.expr(cond), then: self.block(then), otherwise: self.block(otherwise) },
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

/// The functions `stmts` call, in evaluation order (arguments before the call).
fn calls_in_block(stmts: &[Stmt], out: &mut Vec<usize>) {
    for s in stmts {
        match &s.kind {
            StmtKind::Let(_, e) | StmtKind::Expr(e) | StmtKind::Return(Some(e)) | StmtKind::Var(_, Some(e)) => {
                calls_in_expr(e, out)
            }
            StmtKind::Assign { place, value, .. } => {
                calls_in_expr(place, out);
                calls_in_expr(value, out);
            }
            StmtKind::If { cond, then, otherwise } => {
                calls_in_expr(cond, out);
                calls_in_block(then, out);
                calls_in_block(otherwise, out);
            }
            StmtKind::For { body, .. } | StmtKind::Block(body) => calls_in_block(body, out),
            StmtKind::Var(_, None) | StmtKind::Return(None) | StmtKind::Break | StmtKind::Continue | StmtKind::Discard => {}
        }
    }
}

fn calls_in_expr(e: &Expr, out: &mut Vec<usize>) {
    match &e.kind {
        ExprKind::Call(f, args) => {
            args.iter().for_each(|a| calls_in_expr(a, out));
            out.push(*f);
        }
        ExprKind::If(c, a, b) => [c, a, b].iter().for_each(|x| calls_in_expr(x, out)),
        ExprKind::Unary(_, x) | ExprKind::Field(x, _) | ExprKind::Swizzle(x, _) | ExprKind::Convert(x) => {
            calls_in_expr(x, out)
        }
        ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => {
            calls_in_expr(a, out);
            calls_in_expr(b, out);
        }
        ExprKind::Builtin(_, args) | ExprKind::Construct(args) => args.iter().for_each(|a| calls_in_expr(a, out)),
        ExprKind::Literal(_)
        | ExprKind::Local(_)
        | ExprKind::Arg(_)
        | ExprKind::Param(_)
        | ExprKind::Texture(_)
        | ExprKind::Engine(_)
        | ExprKind::FeatureIs { .. } => {}
    }
}
