//! Function bodies: statements, expressions, names, members and calls, each typed;
//! literals take the type their use asks for.

use super::*;

impl<'m> Checker<'m> {
    pub(super) fn check_fn(&mut self, idx: usize, decl: &ast::FnDecl) {
        let mut scope =
            Scope { ret: self.fns[idx].func.ret.clone(), fn_name: decl.name.name.clone(), ..Scope::default() };
        for (i, p) in self.fns[idx].func.params.iter().enumerate() {
            scope.push_arg(&p.name, i as u32, p.ty.clone(), p.inout);
        }
        let body = self.block(&decl.body, &mut scope);
        if scope.ret != Ty::Void && !block_returns(&body) {
            self.err(
                Diagnostic::error(
                    Code::MissingReturn,
                    format!("function `{}` does not return a value on every path", decl.name.name),
                )
                .at(decl.body.span, format!("expected a `return` of {}", self.ty_name(&scope.ret))),
            );
        }
        let entry = &mut self.fns[idx];
        entry.func.body = body;
        entry.func.locals = scope.locals;
        entry.calls = scope.calls;
        entry.flow = scope.flow;
    }

    pub(super) fn block(&mut self, b: &ast::Block, scope: &mut Scope) -> Vec<Stmt> {
        scope.enter();
        let mut out = Vec::new();
        for s in &b.stmts {
            if let Some(st) = self.stmt(s, scope) {
                out.push(st);
            }
        }
        scope.exit();
        out
    }

    pub(super) fn stmt(&mut self, s: &ast::Stmt, scope: &mut Scope) -> Option<Stmt> {
        let kind = match &s.kind {
            ast::StmtKind::Let { name, ty, init } => self.let_stmt(name, ty, init, scope),
            ast::StmtKind::Var { name, ty, init } => self.var_stmt(name, ty, init, scope),
            ast::StmtKind::If { cond, then, otherwise } => self.if_stmt(cond, then, otherwise, scope),
            ast::StmtKind::For { var, from, to, body } => self.for_stmt(var, from, to, body, scope),
            ast::StmtKind::Return(v) => self.return_stmt(s, v, scope),
            ast::StmtKind::Break | ast::StmtKind::Continue => {
                if scope.loop_depth == 0 {
                    self.err(
                        Diagnostic::error(Code::BreakOutsideLoop, "`break` and `continue` belong inside a `for` loop")
                            .at(s.span, "not in a loop"),
                    );
                }
                if matches!(s.kind, ast::StmtKind::Break) {
                    StmtKind::Break
                } else {
                    StmtKind::Continue
                }
            }
            ast::StmtKind::Discard => {
                scope.flow.fragment_only.push((s.span, "`discard`"));
                StmtKind::Discard
            }
            ast::StmtKind::Assign { target, op, value } => self.assign_stmt(s, target, op, value, scope),
            ast::StmtKind::Expr(e) => {
                let te = self.expr(e, scope);
                let call = matches!(te.kind, ExprKind::Call(..) | ExprKind::Builtin(Builtin::SampleMask, _));
                if !call && !te.ty.is_error() {
                    self.err(
                        Diagnostic::error(Code::UselessExpression, "this expression does nothing")
                            .at(e.span, "only calls can stand alone as statements"),
                    );
                }
                StmtKind::Expr(te)
            }
            ast::StmtKind::Block(b) => StmtKind::Block(self.block(b, scope)),
        };
        Some(Stmt { kind, span: s.span })
    }

    /// `let NAME[: T] = init;`: an immutable local of the (coerced or concretised) init's type.
    fn let_stmt(
        &mut self,
        name: &ast::Ident,
        ty: &Option<ast::TypeExpr>,
        init: &ast::Expr,
        scope: &mut Scope,
    ) -> StmtKind {
        let mut e = self.expr(init, scope);
        e = match ty {
            Some(t) => {
                let want = self.resolve_type(t);
                self.coerce(e, &want, "the declared type")
            }
            None => self.concretize(e),
        };
        if e.ty == Ty::Void {
            self.err(
                Diagnostic::error(Code::NoValue, "this call returns nothing").at(init.span, "cannot bind it to a name"),
            );
        }
        let id = self.bind(scope, name, e.ty.clone(), false);
        scope.local_uniform[id] = is_uniform(&e, scope);
        StmtKind::Let(id, e)
    }

    /// `var NAME[: T] [= init];`: a mutable local; a type or an init is required.
    fn var_stmt(
        &mut self,
        name: &ast::Ident,
        ty: &Option<ast::TypeExpr>,
        init: &Option<ast::Expr>,
        scope: &mut Scope,
    ) -> StmtKind {
        let (ty, init) = match (ty, init) {
            (Some(t), Some(i)) => {
                let want = self.resolve_type(t);
                let e = self.expr(i, scope);
                (want.clone(), Some(self.coerce(e, &want, "the declared type")))
            }
            (Some(t), None) => (self.resolve_type(t), None),
            (None, Some(i)) => {
                let e = self.expr(i, scope);
                let e = self.concretize(e);
                (e.ty.clone(), Some(e))
            }
            (None, None) => {
                self.err(
                    Diagnostic::error(Code::VarNeedsType, format!("`var {}` needs a type or a value", name.name))
                        .at(name.span, "write `var x: f32;` or `var x = 0.0;`"),
                );
                (Ty::Error, None)
            }
        };
        let id = self.bind(scope, name, ty, true);
        StmtKind::Var(id, init)
    }

    /// `if cond { .. } else ..`; a per-pixel condition makes the arms non-uniform control flow.
    fn if_stmt(
        &mut self,
        cond: &ast::Expr,
        then: &ast::Block,
        otherwise: &Option<Box<ast::Stmt>>,
        scope: &mut Scope,
    ) -> StmtKind {
        let c = self.expr(cond, scope);
        let c = self.coerce(c, &Ty::BOOL, "an `if` condition");
        let uniform = is_uniform(&c, scope);
        if !uniform {
            scope.conditions.push(cond.span);
        }
        let then = self.block(then, scope);
        let otherwise = match otherwise {
            None => Vec::new(),
            Some(o) => match &o.kind {
                ast::StmtKind::Block(b) => self.block(b, scope),
                _ => self.stmt(o, scope).into_iter().collect(),
            },
        };
        if !uniform {
            scope.conditions.pop();
        }
        StmtKind::If { cond: c, then, otherwise }
    }

    /// `for i in A..B { .. }` with integer constant bounds and at most 4096 iterations.
    fn for_stmt(
        &mut self,
        var: &ast::Ident,
        from: &ast::Expr,
        to: &ast::Expr,
        body: &ast::Block,
        scope: &mut Scope,
    ) -> StmtKind {
        let f = self.expr(from, scope);
        let t = self.expr(to, scope);
        let (f, t) = self.unify_pair(f, t);
        let (f, t) = (self.concretize(f), self.concretize(t));
        let ty = f.ty.clone();
        let bounds = (const_eval(&f), const_eval(&t));
        let (lo, hi) = match bounds {
            (Some(a @ (Literal::I32(_) | Literal::U32(_))), Some(b @ (Literal::I32(_) | Literal::U32(_)))) => (a, b),
            _ => {
                if !f.ty.is_error() && !t.ty.is_error() {
                    self.err(
                        Diagnostic::error(Code::NotConstant, "`for` bounds must be integer constants")
                            .at(from.span.join(to.span), "expected e.g. `0..8`")
                            .note("loops are bounded at compile time so every shader terminates"),
                    );
                }
                (Literal::I32(0), Literal::I32(0))
            }
        };
        let count = lit_i64(hi) - lit_i64(lo);
        if count > 4096 {
            self.err(
                Diagnostic::error(Code::LoopTooLong, "`for` loop is too long")
                    .at(from.span.join(to.span), format!("{count} iterations; the limit is 4096")),
            );
        }
        scope.enter();
        let id = self.bind(scope, var, ty, false);
        scope.local_uniform[id] = true;
        scope.loop_depth += 1;
        let body = self.block(body, scope);
        scope.loop_depth -= 1;
        scope.exit();
        StmtKind::For { var: id, from: lo, to: hi, body }
    }

    /// `return [value];` against the function's return type.
    fn return_stmt(&mut self, s: &ast::Stmt, v: &Option<ast::Expr>, scope: &mut Scope) -> StmtKind {
        // Returning under a per-pixel condition leaves the rest of the function non-uniform.
        if let Some(c) = scope.conditions.last().copied() {
            scope.tail_nonuniform.get_or_insert(c);
        }
        let want = scope.ret.clone();
        match (v, &want) {
            (None, Ty::Void) => StmtKind::Return(None),
            (None, _) => {
                let w = self.ty_name(&want);
                self.err(
                    Diagnostic::error(Code::MissingReturn, "missing return value")
                        .at(s.span, format!("expected a value of {w}")),
                );
                StmtKind::Return(None)
            }
            (Some(e), Ty::Void) => {
                self.err(
                    Diagnostic::error(Code::UnexpectedReturnValue, format!("`{}` returns nothing", scope.fn_name))
                        .at(e.span, "remove this value or declare `-> TYPE`"),
                );
                StmtKind::Return(None)
            }
            (Some(e), _) => {
                let te = self.expr(e, scope);
                StmtKind::Return(Some(self.coerce(te, &want, "the return type")))
            }
        }
    }

    /// `place = value;` or `place OP= value;` into a `var`, an `inout` parameter or a part of one.
    fn assign_stmt(
        &mut self,
        s: &ast::Stmt,
        target: &ast::Expr,
        op: &Option<ast::BinOp>,
        value: &ast::Expr,
        scope: &mut Scope,
    ) -> StmtKind {
        let place = self.expr(target, scope);
        if !place.ty.is_error() && !self.is_place(&place, scope) {
            self.err(
                Diagnostic::error(Code::InvalidAssignment, "cannot assign to this expression")
                    .at(target.span, "not a `var`, an `inout` parameter or a field of one")
                    .note("`let` bindings, parameters, material params and uniforms are read-only"),
            );
        }
        let v = self.expr(value, scope);
        let v = match op {
            None => self.coerce(v, &place.ty, "the assigned variable"),
            Some(o) => {
                let r = self.binary(*o, place.clone(), v, s.span);
                if !r.ty.is_error() && r.ty != place.ty {
                    let (a, b) = (self.ty_name(&place.ty), self.ty_name(&r.ty));
                    self.err(
                        Diagnostic::error(
                            Code::TypeMismatch,
                            format!("`{}=` would change the type from {a} to {b}", o.symbol()),
                        )
                        .at(s.span, "here"),
                    );
                }
                match r.kind {
                    ExprKind::Binary(_, _, rhs) => *rhs,
                    _ => r,
                }
            }
        };
        StmtKind::Assign { place, op: *op, value: v }
    }

    pub(super) fn bind(&mut self, scope: &mut Scope, name: &ast::Ident, ty: Ty, mutable: bool) -> LocalId {
        if let Some(prev) = scope.declared_here(&name.name) {
            self.err(
                Diagnostic::error(Code::DefinedTwice, format!("`{}` is already declared in this block", name.name))
                    .at(name.span, "redeclared here")
                    .also(prev, "first declared here"),
            );
        }
        scope.push_local(Local { name: name.name.clone(), ty, mutable, span: name.span })
    }

    pub(super) fn is_place(&self, e: &Expr, scope: &Scope) -> bool {
        match &e.kind {
            ExprKind::Local(id) => scope.locals[*id].mutable,
            ExprKind::Arg(i) => scope.arg_inout(*i),
            ExprKind::Field(b, _) | ExprKind::Index(b, _) => self.is_place(b, scope),
            ExprKind::Swizzle(b, c) => c.len() == 1 && self.is_place(b, scope),
            _ => false,
        }
    }

    /// Checks an expression; an expression of constants whose value WGSL would refuse at
    /// shader creation (NaN, infinite, overflowing) is an error here (see [`consts`]).
    pub(crate) fn expr(&mut self, e: &ast::Expr, scope: &mut Scope) -> Expr {
        let r = self.expr_node(e, scope);
        if let Some(why) = consts::problem(&r) {
            self.err(
                Diagnostic::error(Code::ConstantEvaluation, format!("this constant expression {why}"))
                    .at(r.span, "evaluated at compile time")
                    .note("WGSL evaluates expressions of constants when a shader is created and refuses NaN, infinities and overflow"),
            );
        }
        if let Some((low, high)) = consts::reversed_clamp(&r) {
            self.err(
                Diagnostic::error(
                    Code::ConstantEvaluation,
                    format!("`clamp`'s low bound {} is above its high bound {}", low as f32, high as f32),
                )
                .at(r.span, "bounds known at compile time")
                .note("WGSL refuses a `clamp` whose constant bounds are reversed when it creates the shader")
                .note("help: swap the bounds"),
            );
        }
        r
    }

    pub(super) fn expr_node(&mut self, e: &ast::Expr, scope: &mut Scope) -> Expr {
        let span = e.span;
        let mk = |kind, ty| Expr { kind, ty, span };
        match &e.kind {
            // `1.5f` is an f32, as in WGSL; `1.5` an abstract float that takes its type from
            // where it is used.
            ast::ExprKind::Float(v, true) => mk(ExprKind::Literal(Literal::F32(*v as f32)), Ty::F32),
            ast::ExprKind::Float(v, false) => mk(ExprKind::Literal(Literal::F32(*v as f32)), Ty::AbstractFloat),
            ast::ExprKind::Int(v, suffix) => match suffix {
                ast::IntSuffix::U => mk(ExprKind::Literal(Literal::U32(*v as u32)), Ty::U32),
                ast::IntSuffix::I => {
                    if *v > i32::MAX as u64 {
                        self.err(
                            Diagnostic::error(Code::LiteralOutOfRange, "integer literal does not fit in i32")
                                .at(span, format!("{v} > {}", i32::MAX)),
                        );
                    }
                    mk(ExprKind::Literal(Literal::I32(*v as i32)), Ty::I32)
                }
                ast::IntSuffix::None => mk(ExprKind::Literal(Literal::U32(*v as u32)), Ty::AbstractInt),
            },
            ast::ExprKind::Bool(b) => mk(ExprKind::Literal(Literal::Bool(*b)), Ty::BOOL),
            ast::ExprKind::Name(n) => self.name(n, span, scope),
            ast::ExprKind::Feature(id) => self.toggle_test(id, span),
            ast::ExprKind::Unary(op, inner) => {
                if let (ast::UnOp::Neg, ast::ExprKind::Int(v, suffix)) = (op, &inner.kind) {
                    // Negative integer literals: fold so that -2147483648 fits.
                    if *v <= 1 << 31 {
                        let val = -(*v as i64) as i32;
                        let ty = if *suffix == ast::IntSuffix::None { Ty::AbstractInt } else { Ty::I32 };
                        if *suffix == ast::IntSuffix::U {
                            self.err(
                                Diagnostic::error(Code::InvalidOperands, "cannot negate an unsigned literal")
                                    .at(span, "u32 has no negative values"),
                            );
                        }
                        return mk(ExprKind::Literal(Literal::I32(val)), ty);
                    }
                }
                let x = self.expr(inner, scope);
                self.unary(*op, x, span)
            }
            ast::ExprKind::Binary(op, a, b) => {
                if let (ast::BinOp::Eq | ast::BinOp::Ne, ast::ExprKind::Feature(f)) = (op, &a.kind) {
                    return self.feature_test(f, *op == ast::BinOp::Ne, b, span);
                }
                let a = self.expr(a, scope);
                let b = self.expr(b, scope);
                self.binary(*op, a, b, span)
            }
            ast::ExprKind::Member(base, field) => {
                let b = self.expr(base, scope);
                self.member(b, field, span)
            }
            ast::ExprKind::Index(base, index) => self.index(base, index, span, scope),
            ast::ExprKind::Call { callee, generics, args } => self.call(callee, generics, args, span, scope),
            ast::ExprKind::If(c, a, b) => self.if_value(c, a, b, span, scope),
        }
    }

    /// Reports a feature test in a module's code (features are a material's); true if it was one.
    fn feature_in_module(&mut self, span: Span) -> bool {
        let Some(module) = self.in_module() else { return false };
        let d = Diagnostic::error(Code::ModuleContent, format!("module `{module}` tests a feature"))
            .at(span, "features are a material's; a module cannot see them")
            .note("help: test the feature in the material's code and call the module function each arm needs");
        self.err(d);
        true
    }

    /// `feature.NAME` alone: a toggle's test (`on`); any other feature must be compared.
    fn toggle_test(&mut self, id: &ast::Ident, span: Span) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, span };
        if self.feature_in_module(span) {
            return mk(ExprKind::Literal(Literal::Bool(false)), Ty::Error);
        }
        match self.m.feature(&id.name) {
            Some(fi) if self.m.features[fi].toggle => mk(ExprKind::FeatureIs { feature: fi, values: 1 << 1 }, Ty::BOOL),
            Some(_) => {
                self.err(
                    Diagnostic::error(Code::InvalidFeatureTest, format!("feature `{}` is not a toggle", id.name))
                        .at(span, "compare it with a value: `feature.NAME == VALUE`"),
                );
                mk(ExprKind::Literal(Literal::Bool(false)), Ty::Error)
            }
            None => {
                let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{}`", id.name))
                    .at(id.span, "not declared under [features]");
                let d = suggest(d, &id.name, self.m.features.iter().map(|f| f.name.as_str()), "feature");
                self.err(d);
                mk(ExprKind::Literal(Literal::Bool(false)), Ty::Error)
            }
        }
    }

    /// `base[index]`: an integer index into an array, vector or matrix, in bounds where it is
    /// a constant (naga refuses a constant index outside the size).
    fn index(&mut self, base: &ast::Expr, index: &ast::Expr, span: Span, scope: &mut Scope) -> Expr {
        let b = self.expr(base, scope);
        let i = self.expr(index, scope);
        let i = if i.ty.is_abstract() { self.coerce(i, &Ty::I32, "an index") } else { i };
        if !matches!(i.ty, Ty::Scalar(Scalar::I32 | Scalar::U32) | Ty::Error) {
            let t = self.ty_name(&i.ty);
            self.err(
                Diagnostic::error(Code::InvalidIndex, "index must be an integer").at(index.span, format!("found {t}")),
            );
        }
        let (elem, len) = match &b.ty {
            Ty::Array(t, n) => ((**t).clone(), Some(*n as i64)),
            Ty::Vector(n, s) => (Ty::Scalar(*s), Some(*n as i64)),
            Ty::Matrix(c, r) => (Ty::vec(*r), Some(*c as i64)),
            Ty::Error => (Ty::Error, None),
            other => {
                let t = self.ty_name(other);
                self.err(
                    Diagnostic::error(Code::InvalidIndex, format!("cannot index into {t}"))
                        .at(base.span, "not an array, vector or matrix"),
                );
                (Ty::Error, None)
            }
        };
        if let (Some(n), Some(v)) = (len, const_eval(&i).map(lit_i64)) {
            if v < 0 || v >= n {
                self.err(
                    Diagnostic::error(Code::InvalidIndex, "index out of bounds")
                        .at(index.span, format!("{v} is outside 0..{n}")),
                );
            }
        }
        Expr { kind: ExprKind::Index(Box::new(b), Box::new(i)), ty: elem, span }
    }

    /// `if c { a } else { b }` as a value: a bool condition, branches of one scalar or vector type.
    fn if_value(&mut self, c: &ast::Expr, a: &ast::Expr, b: &ast::Expr, span: Span, scope: &mut Scope) -> Expr {
        let c = self.expr(c, scope);
        let c = self.coerce(c, &Ty::BOOL, "an `if` condition");
        let a = self.expr(a, scope);
        let b = self.expr(b, scope);
        let (a, b) = self.unify_pair(a, b);
        let (a, b) = (self.concretize(a), self.concretize(b));
        if a.ty != b.ty && !a.ty.is_error() && !b.ty.is_error() {
            let (x, y) = (self.ty_name(&a.ty), self.ty_name(&b.ty));
            self.err(
                Diagnostic::error(Code::TypeMismatch, "the branches of `if` have different types")
                    .at(span, format!("{x} and {y}")),
            );
        }
        if !matches!(a.ty, Ty::Scalar(_) | Ty::Vector(..) | Ty::Error) {
            self.err(
                Diagnostic::error(Code::InvalidIfExpression, "an `if` expression must give a scalar or vector")
                    .at(span, "use an `if` statement"),
            );
        }
        let ty = a.ty.clone();
        Expr { kind: ExprKind::If(Box::new(c), Box::new(a), Box::new(b)), ty, span }
    }

    pub(super) fn feature_test(&mut self, f: &ast::Ident, negate: bool, value: &ast::Expr, span: Span) -> Expr {
        let err = |ty| Expr { kind: ExprKind::Literal(Literal::Bool(false)), ty, span };
        if self.feature_in_module(span) {
            return err(Ty::Error);
        }
        let Some(fi) = self.m.feature(&f.name) else {
            let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{}`", f.name))
                .at(f.span, "not declared under [features]");
            self.err(suggest(d, &f.name, self.m.features.iter().map(|f| f.name.as_str()), "feature"));
            return err(Ty::Error);
        };
        let feat = &self.m.features[fi];
        let vname = match &value.kind {
            ast::ExprKind::Name(n) => n.clone(),
            ast::ExprKind::Bool(b) if feat.toggle => (if *b { "on" } else { "off" }).to_string(),
            _ => {
                self.err(
                    Diagnostic::error(Code::InvalidFeatureTest, "a feature is compared with one of its values")
                        .at(value.span, format!("expected one of: {}", feat.values.join(", "))),
                );
                return err(Ty::Error);
            }
        };
        let Some(vi) = feat.value_index(&vname) else {
            let d =
                Diagnostic::error(Code::UnknownFeatureValue, format!("feature `{}` has no value `{vname}`", f.name))
                    .at(value.span, "not a declared value");
            let d = suggest(d, &vname, feat.values.iter().map(String::as_str), "value");
            self.err(d);
            return err(Ty::Error);
        };
        let all = if feat.values.len() >= 64 { u64::MAX } else { (1u64 << feat.values.len()) - 1 };
        let set = if negate { all & !(1u64 << vi) } else { 1u64 << vi };
        Expr { kind: ExprKind::FeatureIs { feature: fi, values: set }, ty: Ty::BOOL, span }
    }

    pub(super) fn name(&mut self, n: &str, span: Span, scope: &mut Scope) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, span };
        if let Some(r) = scope.lookup(n) {
            return match r {
                ScopeRef::Local(id) => mk(ExprKind::Local(id), scope.locals[id].ty.clone()),
                ScopeRef::Arg(i, ty) => mk(ExprKind::Arg(i), ty),
            };
        }
        if let Some((v, _)) = self.consts.get(&self.key(n)) {
            let ty = match v {
                Literal::F32(_) => Ty::F32,
                Literal::I32(_) => Ty::I32,
                Literal::U32(_) => Ty::U32,
                Literal::Bool(_) => Ty::BOOL,
            };
            return mk(ExprKind::Literal(*v), ty);
        }
        if self.silenced(n) {
            return mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error);
        }
        if let Some(d) = self.unknown_qualifier(n, span) {
            self.err(d);
            return mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error);
        }
        if let Some(module) = self.in_module() {
            if self.m.param(n).is_some() || self.m.texture(n).is_some() {
                let d = Diagnostic::error(
                    Code::ModuleContent,
                    format!("module `{module}` reads `{n}`, a material's param or texture"),
                )
                .at(span, "a module sees only its own names, its imports and the prelude")
                .note(format!("help: take `{n}` as an argument, and pass it from the material's code"));
                self.err(d);
                return mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error);
            }
        }
        if let Some(pi) = self.m.param(n).filter(|_| self.in_module().is_none()) {
            return mk(ExprKind::Param(pi), Ty::of_param(self.m.params[pi].ty));
        }
        if let Some(ti) = self.m.texture(n).filter(|_| self.in_module().is_none()) {
            let ty = match self.m.textures[ti].dim {
                TextureDimension::D2 => Ty::Texture2d,
                TextureDimension::Cube => Ty::TextureCube,
            };
            return mk(ExprKind::Texture(ti), ty);
        }
        if let Some(g) = EngineGlobal::named(n) {
            match g.struct_name() {
                Some(sname) => {
                    if let Some(&id) = self.struct_index.get(sname) {
                        return mk(ExprKind::Engine(g), Ty::Struct(id));
                    }
                }
                None => return mk(ExprKind::Engine(g), Ty::Texture2d),
            }
        }
        let mut known: Vec<String> = scope.visible_names();
        known.extend(self.visible_names().into_iter().filter(|n| self.consts.contains_key(&self.key(n))));
        if self.in_module().is_none() {
            known.extend(self.m.params.iter().map(|p| p.name.clone()));
            known.extend(self.m.textures.iter().map(|t| t.name.clone()));
        }
        let d = Diagnostic::error(Code::UnknownName, format!("unknown name `{n}`"))
            .at(span, "not a local, parameter, texture or constant");
        let d = match crate::diag::did_you_mean(n, known.iter().map(String::as_str)) {
            Some(k) => d.note(format!("help: did you mean `{k}`?")),
            None => d,
        };
        self.err(d);
        mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
    }

    pub(super) fn member(&mut self, b: Expr, field: &ast::Ident, span: Span) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, span };
        match b.ty.clone() {
            Ty::Struct(id) => {
                let def = &self.structs[id];
                match def.fields.iter().position(|(n, _)| *n == field.name) {
                    Some(i) => {
                        let ty = def.fields[i].1.clone();
                        mk(ExprKind::Field(Box::new(b), i as u32), ty)
                    }
                    None => {
                        let d = Diagnostic::error(
                            Code::UnknownField,
                            format!("`{}` has no field `{}`", def.name, field.name),
                        )
                        .at(field.span, "unknown field");
                        let names: Vec<String> = def.fields.iter().map(|(n, _)| n.clone()).collect();
                        let d = suggest(d, &field.name, names.iter().map(String::as_str), "field");
                        self.err(d);
                        mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
                    }
                }
            }
            Ty::Vector(n, s) => {
                let comps: Option<Vec<u8>> = field
                    .name
                    .chars()
                    .map(|c| match c {
                        'x' | 'r' => Some(0),
                        'y' | 'g' => Some(1),
                        'z' | 'b' => Some(2),
                        'w' | 'a' => Some(3),
                        _ => None,
                    })
                    .collect();
                let sets_mixed = {
                    let xyzw = field.name.chars().any(|c| "xyzw".contains(c));
                    let rgba = field.name.chars().any(|c| "rgba".contains(c));
                    xyzw && rgba
                };
                match comps {
                    Some(c) if !c.is_empty() && c.len() <= 4 && c.iter().all(|&i| i < n) && !sets_mixed => {
                        let ty = Ty::with_width(s, c.len() as u8);
                        mk(ExprKind::Swizzle(Box::new(b), c), ty)
                    }
                    _ => {
                        self.err(
                            Diagnostic::error(
                                Code::InvalidSwizzle,
                                format!("invalid swizzle `.{}` on vec{n}", field.name),
                            )
                            .at(field.span, format!("expected up to 4 of {}", &"xyzw"[..n as usize])),
                        );
                        mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
                    }
                }
            }
            Ty::Error => mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error),
            other => {
                let t = self.ty_name(&other);
                self.err(
                    Diagnostic::error(Code::UnknownField, format!("{t} has no fields")).at(field.span, "no field here"),
                );
                mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
            }
        }
    }

    pub(crate) fn unary(&mut self, op: ast::UnOp, x: Expr, span: Span) -> Expr {
        let ok = match op {
            ast::UnOp::Neg => matches!(x.ty.scalar(), Some(Scalar::F32 | Scalar::I32)) || x.ty.is_abstract(),
            ast::UnOp::Not => x.ty.scalar() == Some(Scalar::Bool) && x.ty.width().is_some(),
            ast::UnOp::BitNot => matches!(x.ty.scalar(), Some(Scalar::I32 | Scalar::U32)) && x.ty.width().is_some(),
        } || matches!(x.ty, Ty::Matrix(..) if op == ast::UnOp::Neg);
        if !ok && !x.ty.is_error() {
            let sym = match op {
                ast::UnOp::Neg => "-",
                ast::UnOp::Not => "!",
                ast::UnOp::BitNot => "~",
            };
            let t = self.ty_name(&x.ty);
            self.err(
                Diagnostic::error(Code::InvalidOperands, format!("cannot apply `{sym}` to {t}"))
                    .at(span, "wrong operand type"),
            );
            return Expr { kind: x.kind, ty: Ty::Error, span };
        }
        let ty = x.ty.clone();
        Expr { kind: ExprKind::Unary(op, Box::new(x)), ty, span }
    }

    /// Gives abstract literals the type of the other side.
    pub(crate) fn unify_pair(&mut self, a: Expr, b: Expr) -> (Expr, Expr) {
        match (a.ty.is_abstract(), b.ty.is_abstract()) {
            (true, false) => {
                let target = b.ty.scalar().map(Ty::Scalar).unwrap_or(Ty::F32);
                (self.coerce(a, &target, "the other operand"), b)
            }
            (false, true) => {
                let target = a.ty.scalar().map(Ty::Scalar).unwrap_or(Ty::F32);
                let b = self.coerce(b, &target, "the other operand");
                (a, b)
            }
            (true, true) if a.ty != b.ty => {
                let a = self.coerce(a, &Ty::F32, "a float");
                let b = self.coerce(b, &Ty::F32, "a float");
                (a, b)
            }
            _ => (a, b),
        }
    }

    pub(crate) fn binary(&mut self, op: ast::BinOp, a: Expr, b: Expr, span: Span) -> Expr {
        let (a, b) = self.unify_pair(a, b);
        if matches!(op, ast::BinOp::Div | ast::BinOp::Rem) {
            if let Some(z) = const_eval(&b) {
                if lit_f64(z) == 0.0 {
                    self.err(
                        Diagnostic::error(Code::ConstantEvaluation, "division by zero")
                            .at(b.span, "this divisor is the constant 0"),
                    );
                }
            }
        }
        let ty = binary_type(op, &a.ty, &b.ty).unwrap_or_else(|| {
            if !a.ty.is_error() && !b.ty.is_error() {
                let (x, y) = (self.ty_name(&a.ty), self.ty_name(&b.ty));
                self.err(
                    Diagnostic::error(Code::InvalidOperands, format!("cannot apply `{}` to {x} and {y}", op.symbol()))
                        .at(span, "mismatched operand types"),
                );
            }
            Ty::Error
        });
        Expr { kind: ExprKind::Binary(op, Box::new(a), Box::new(b)), ty, span }
    }

    /// Converts abstract literals to `target`, or reports a type mismatch.
    pub(crate) fn coerce(&mut self, e: Expr, target: &Ty, context: &str) -> Expr {
        if e.ty == *target || e.ty.is_error() || target.is_error() {
            return e;
        }
        if e.ty.is_abstract() {
            if let Ty::Scalar(s) = target {
                if let Some(r) = retype_literal(&e, *s) {
                    return r;
                }
                if e.ty == Ty::AbstractFloat && s.is_integer() {
                    self.err(
                        Diagnostic::error(Code::TypeMismatch, format!("expected {}, found a float literal", s.name()))
                            .at(e.span, format!("{context} is {}", s.name())),
                    );
                    return Expr { ty: Ty::Error, ..e };
                }
                if e.ty == Ty::AbstractInt {
                    // Only reached on range errors.
                    self.err(
                        Diagnostic::error(
                            Code::LiteralOutOfRange,
                            format!("integer literal does not fit in {}", s.name()),
                        )
                        .at(e.span, "out of range"),
                    );
                    return Expr { ty: Ty::Error, ..e };
                }
            }
        }
        let (want, found) = (self.ty_name(target), self.ty_name(&e.ty));
        let mut d = Diagnostic::error(Code::TypeMismatch, format!("expected {want}, found {found}"))
            .at(e.span, format!("{context} is {want}"));
        if let (Some(ws), Some(fs)) = (target.scalar(), e.ty.scalar()) {
            if ws != fs && target.width() == e.ty.width() {
                d = d.note(format!("help: convert explicitly, e.g. `{}(...)`", self.ty_name(target)));
            }
        }
        self.err(d);
        Expr { ty: Ty::Error, ..e }
    }

    /// Gives an abstract literal expression its default concrete type (i32 or f32).
    pub(crate) fn concretize(&mut self, e: Expr) -> Expr {
        match e.ty {
            Ty::AbstractInt => self.coerce(e, &Ty::I32, "an integer"),
            Ty::AbstractFloat => self.coerce(e, &Ty::F32, "a float"),
            _ => e,
        }
    }

    pub(super) fn call(
        &mut self,
        callee: &ast::Ident,
        generics: &[ast::TypeExpr],
        args: &[ast::Expr],
        span: Span,
        scope: &mut Scope,
    ) -> Expr {
        let name = callee.name.as_str();
        let targs: Vec<Expr> = args.iter().map(|a| self.expr(a, scope)).collect();
        // Type constructors and conversions.
        let ty_args: Vec<ast::TypeArg> = generics.iter().cloned().map(ast::TypeArg::Type).collect();
        let ctor = if name == "bitcast" { None } else { self.builtin_type(name, &ty_args) };
        if let Some(t) = ctor {
            return match t {
                Ok(ty) => builtins::construct(self, ty, targs, span, callee.span),
                Err(msg) => {
                    self.err(Diagnostic::error(Code::UnknownType, msg).at(callee.span, "invalid type"));
                    Expr { kind: ExprKind::Construct(targs), ty: Ty::Error, span }
                }
            };
        }
        let key = self.key(name);
        if let Some(&id) = self.struct_index.get(&key) {
            return builtins::construct(self, Ty::Struct(id), targs, span, callee.span);
        }
        if let Some(&fi) = self.fn_index.get(&key) {
            return self.user_call(fi, callee, targs, span, scope);
        }
        if self.silenced(name) {
            return Expr { kind: ExprKind::Construct(targs), ty: Ty::Error, span };
        }
        if let Some(d) = self.unknown_qualifier(name, callee.span) {
            self.err(d);
            return Expr { kind: ExprKind::Construct(targs), ty: Ty::Error, span };
        }
        if builtins::is_builtin(name) {
            let e = builtins::call(self, name, generics, targs, span, callee.span);
            note_stage_rules(&e, span, scope);
            return e;
        }
        let visible: Vec<String> =
            self.visible_names().into_iter().filter(|n| self.fn_index.contains_key(&self.key(n))).collect();
        let mut known: Vec<&str> = visible.iter().map(String::as_str).collect();
        known.extend(builtins::SIGNATURES.iter().map(|s| s.name as &str));
        let d = Diagnostic::error(Code::UnknownFunction, format!("unknown function `{name}`"))
            .at(callee.span, "not a function, builtin or type");
        let d = suggest(d, name, known.iter().copied(), "function");
        let d = if d.notes.iter().any(|n| n.starts_with("known")) { Diagnostic { notes: Vec::new(), ..d } } else { d };
        self.err(d);
        Expr { kind: ExprKind::Construct(targs), ty: Ty::Error, span }
    }

    /// A call of DSL function `fi`: its arity, each argument coerced to its parameter (an
    /// `inout` one must be a variable), and the call recorded for the stage and uniformity rules.
    fn user_call(&mut self, fi: usize, callee: &ast::Ident, targs: Vec<Expr>, span: Span, scope: &mut Scope) -> Expr {
        let name = callee.name.as_str();
        let params = self.fns[fi].func.params.clone();
        let ret = self.fns[fi].func.ret.clone();
        if params.len() != targs.len() {
            let sig = self.signature(&self.fns[fi].func);
            self.err(
                Diagnostic::error(
                    Code::WrongArgumentCount,
                    format!("`{name}` takes {} argument(s), {} given", params.len(), targs.len()),
                )
                .at(span, format!("expected `{sig}`")),
            );
            return Expr { kind: ExprKind::Call(fi, targs), ty: ret, span };
        }
        let mut out = Vec::new();
        for (p, a) in params.iter().zip(targs) {
            let a = self.coerce(a, &p.ty, &format!("parameter `{}`", p.name));
            if p.inout && !a.ty.is_error() && !self.is_place(&a, scope) {
                self.err(
                    Diagnostic::error(Code::InvalidCall, format!("`inout` parameter `{}` needs a variable", p.name))
                        .at(a.span, "not assignable")
                        .note("declare it with `var` first"),
                );
            }
            out.push(a);
        }
        scope.calls.push((fi, callee.span));
        let ctx = scope.nonuniform();
        scope.flow.calls.push((fi, callee.span, ctx));
        Expr { kind: ExprKind::Call(fi, out), ty: ret, span }
    }
}

/// Records what a builtin call `e` means for the stage and uniformity rules: implicit
/// derivatives (`sample`, `sample_bias`, `dpdx`, ...) and fragment-only `sample_mask`.
fn note_stage_rules(e: &Expr, span: Span, scope: &mut Scope) {
    if let ExprKind::Builtin(b @ (Builtin::Sample | Builtin::SampleBias | Builtin::Derivative(_)), _) = &e.kind {
        let what = match b {
            Builtin::Sample => "`sample`",
            Builtin::SampleBias => "`sample_bias`",
            _ => "a derivative (`dpdx`, `dpdy`, `fwidth`)",
        };
        let ctx = scope.nonuniform();
        scope.flow.derivatives.push((span, what, ctx));
    }
    if let ExprKind::Builtin(Builtin::SampleMask, _) = &e.kind {
        scope.flow.fragment_only.push((span, "`sample_mask`"));
    }
}

/// Rewrites an abstract literal (possibly negated / combined) to scalar `s`.
pub(super) fn retype_literal(e: &Expr, s: Scalar) -> Option<Expr> {
    let kind = match &e.kind {
        ExprKind::Literal(l) => {
            let v = lit_f64(*l);
            let lit = match (s, e.ty.clone()) {
                (Scalar::F32, _) => Literal::F32(v as f32),
                (Scalar::I32, Ty::AbstractInt) if v >= i32::MIN as f64 && v <= i32::MAX as f64 => {
                    Literal::I32(v as i32)
                }
                (Scalar::U32, Ty::AbstractInt) if v >= 0.0 && v <= u32::MAX as f64 => Literal::U32(v as u32),
                _ => return None,
            };
            ExprKind::Literal(lit)
        }
        ExprKind::Unary(op, x) => ExprKind::Unary(*op, Box::new(retype_literal(x, s)?)),
        ExprKind::Binary(op, a, b)
            if !matches!(
                op,
                ast::BinOp::Eq | ast::BinOp::Ne | ast::BinOp::Lt | ast::BinOp::Le | ast::BinOp::Gt | ast::BinOp::Ge
            ) =>
        {
            ExprKind::Binary(*op, Box::new(retype_literal(a, s)?), Box::new(retype_literal(b, s)?))
        }
        _ => return None,
    };
    Some(Expr { kind, ty: Ty::Scalar(s), span: e.span })
}

/// The type of `a op b` for operand types already unified (abstract literals take the other
/// side's type), WGSL's rules; `None` where the operator does not apply to them.
fn binary_type(op: ast::BinOp, a: &Ty, b: &Ty) -> Option<Ty> {
    use ast::BinOp::*;
    match op {
        And | Or => (*a == Ty::BOOL && *b == Ty::BOOL).then_some(Ty::BOOL),
        Eq | Ne | Lt | Le | Gt | Ge => match (a, b) {
            (x, y) if x == y && x.width().is_some() && (matches!(op, Eq | Ne) || x.scalar() != Some(Scalar::Bool)) => {
                Some(Ty::with_width(Scalar::Bool, x.width().unwrap_or(1)))
            }
            (x, y) if x.is_abstract() && y.is_abstract() => Some(Ty::BOOL),
            _ => None,
        },
        BitAnd | BitOr | BitXor | Shl | Shr => bitwise_type(op, a, b),
        Add | Sub | Mul | Div | Rem => arithmetic_type(op, a, b),
    }
}

/// Bitwise operators and shifts: integers of one width (a shift's amount is `u32`); `&` and
/// `|` also on bools and bool vectors (component-wise, both sides evaluated, as WGSL).
fn bitwise_type(op: ast::BinOp, a: &Ty, b: &Ty) -> Option<Ty> {
    use ast::BinOp::*;
    let ints = |t: &Ty| matches!(t.scalar(), Some(Scalar::I32 | Scalar::U32)) && t.width().is_some();
    if matches!(op, Shl | Shr) {
        let amount = b.scalar() == Some(Scalar::U32) || b.is_abstract();
        return (ints(a) && amount && a.width() == b.width()).then(|| a.clone());
    }
    let bools = |t: &Ty| t.scalar() == Some(Scalar::Bool) && t.width().is_some();
    if a == b && ints(a) {
        Some(a.clone())
    } else {
        (a == b && bools(a) && op != BitXor).then(|| a.clone())
    }
}

/// `+ - * / %`: matching numbers (a scalar splats against a vector), and the matrix products
/// and sums.
fn arithmetic_type(op: ast::BinOp, a: &Ty, b: &Ty) -> Option<Ty> {
    use ast::BinOp::*;
    match (a, b) {
        (Ty::Matrix(c, r), Ty::Vector(n, Scalar::F32)) if op == Mul && n == c => Some(Ty::vec(*r)),
        (Ty::Vector(n, Scalar::F32), Ty::Matrix(c, r)) if op == Mul && n == r => Some(Ty::vec(*c)),
        (Ty::Matrix(c1, r1), Ty::Matrix(c2, r2)) if op == Mul && c1 == r2 => Some(Ty::Matrix(*c2, *r1)),
        (Ty::Matrix(c1, r1), Ty::Matrix(c2, r2)) if matches!(op, Add | Sub) && c1 == c2 && r1 == r2 => Some(a.clone()),
        (Ty::Matrix(..), Ty::Scalar(Scalar::F32)) if op == Mul => Some(a.clone()),
        (Ty::Scalar(Scalar::F32), Ty::Matrix(..)) if op == Mul => Some(b.clone()),
        (x, y)
            if x.width().is_some()
                && y.width().is_some()
                && x.scalar() == y.scalar()
                && x.scalar() != Some(Scalar::Bool) =>
        {
            match (x.width(), y.width()) {
                (Some(p), Some(q)) if p == q => Some(x.clone()),
                (Some(1), Some(_)) => Some(y.clone()),
                (Some(_), Some(1)) => Some(x.clone()),
                _ => None,
            }
        }
        _ => None,
    }
}
