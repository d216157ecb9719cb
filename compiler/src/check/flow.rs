//! Analyses over the call graph and control flow: recursion, WGSL uniformity for
//! implicit derivatives, the stage rules, and whether every path returns.

use super::*;

impl<'m> Checker<'m> {
    pub(super) fn check_recursion(&mut self) {
        // Depth-first search for a cycle in the call graph.
        let n = self.fns.len();
        let mut state = vec![0u8; n];
        let mut found: Option<Vec<(usize, Span)>> = None;
        fn dfs(
            fns: &[FnEntry],
            v: usize,
            state: &mut [u8],
            stack: &mut Vec<(usize, Span)>,
            found: &mut Option<Vec<(usize, Span)>>,
        ) {
            state[v] = 1;
            for &(w, sp) in &fns[v].calls {
                if found.is_some() {
                    return;
                }
                stack.push((w, sp));
                if state[w] == 1 {
                    let start = stack.iter().position(|(x, _)| *x == w).unwrap_or(0);
                    *found = Some(stack[start..].to_vec());
                } else if state[w] == 0 {
                    dfs(fns, w, state, stack, found);
                }
                stack.pop();
            }
            state[v] = 2;
        }
        for v in 0..n {
            if state[v] == 0 && found.is_none() {
                let mut stack = vec![(v, Span::NONE)];
                dfs(&self.fns, v, &mut state, &mut stack, &mut found);
            }
        }
        if let Some(cycle) = found {
            // cycle = [f, g, ..., f]: the last entry is the call that returns to the start.
            let names: Vec<&str> = cycle.iter().map(|(f, _)| self.fns[*f].func.name.as_str()).collect();
            let closing = cycle.last().map(|(_, s)| *s).unwrap_or(Span::NONE);
            let msg = format!("recursion is not allowed: {}", names.join(" -> "));
            let mut d = Diagnostic::error(Code::Recursion, msg).at(closing, "this call closes the cycle");
            d = d.note("shaders cannot recurse; rewrite it as a bounded `for` loop");
            self.err(d);
        }
    }
}

/// Whether `e` has the same value in every invocation of a draw (WGSL uniformity):
/// literals, parameters, uniforms and features are; per-vertex/pixel inputs, function
/// arguments, call results and texture samples are not.
pub(super) fn is_uniform(e: &Expr, scope: &Scope) -> bool {
    match &e.kind {
        ExprKind::Literal(_)
        | ExprKind::Param(_)
        | ExprKind::Texture(_)
        | ExprKind::Engine(_)
        | ExprKind::FeatureIs { .. } => true,
        ExprKind::Local(id) => scope.local_uniform.get(*id).copied().unwrap_or(false),
        ExprKind::Arg(_) | ExprKind::Call(..) => false,
        ExprKind::Builtin(b, args) => {
            !matches!(
                b,
                Builtin::Sample
                    | Builtin::SampleLevel
                    | Builtin::SampleBias
                    | Builtin::SampleGrad
                    | Builtin::Derivative(_)
            ) && args.iter().all(|a| is_uniform(a, scope))
        }
        ExprKind::Unary(_, x) | ExprKind::Field(x, _) | ExprKind::Swizzle(x, _) | ExprKind::Convert(x) => {
            is_uniform(x, scope)
        }
        ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => is_uniform(a, scope) && is_uniform(b, scope),
        ExprKind::Construct(args) => args.iter().all(|a| is_uniform(a, scope)),
        ExprKind::If(c, a, b) => is_uniform(c, scope) && is_uniform(a, scope) && is_uniform(b, scope),
    }
}

impl Checker<'_> {
    /// WGSL's uniformity rule for implicit derivatives, and the stage rules: `sample`,
    /// `sample_bias` and `dpdx`/`dpdy`/`fwidth` need uniform control flow in the fragment
    /// stage (naga does not enforce this, browsers do), and neither they nor `discard`
    /// may run in the vertex stage.
    pub(super) fn check_uniformity(&mut self) {
        let (needs, fragment) = self.transitive_needs();
        let mut errors = self.non_uniform_derivatives(&needs);
        errors.extend(self.fragment_only_in_vertex(&fragment));
        self.diags.extend(errors);
    }

    /// Per function, the first implicit-derivative operation it performs (`needs`) and the
    /// first fragment-only one (`fragment`: a derivative, `discard`, `sample_mask`), directly
    /// or through the functions it calls.
    fn transitive_needs(&self) -> (Vec<Needs>, Vec<Needs>) {
        let n = self.fns.len();
        let mut needs: Vec<Needs> =
            self.fns.iter().map(|f| f.flow.derivatives.first().map(|(s, w, _)| (*s, *w))).collect();
        let mut fragment: Vec<Needs> = self
            .fns
            .iter()
            .map(|f| f.flow.derivatives.first().map(|(s, w, _)| (*s, *w)).or(f.flow.fragment_only.first().copied()))
            .collect();
        let mut changed = true;
        let mut rounds = 0;
        while changed && rounds <= n {
            changed = false;
            rounds += 1;
            for f in 0..n {
                for &(g, _, _) in &self.fns[f].flow.calls {
                    if needs[f].is_none() && needs[g].is_some() {
                        needs[f] = needs[g];
                        changed = true;
                    }
                    if fragment[f].is_none() && fragment[g].is_some() {
                        fragment[f] = fragment[g];
                        changed = true;
                    }
                }
            }
        }
        (needs, fragment)
    }

    /// Derivatives, and calls of functions that take them, under a condition that differs
    /// between pixels.
    fn non_uniform_derivatives(&self, needs: &[Needs]) -> Vec<Diagnostic> {
        let mut errors = Vec::new();
        for f in &self.fns {
            for &(span, what, ctx) in &f.flow.derivatives {
                if let Some(cond) = ctx {
                    errors.push(
                        Diagnostic::error(Code::NonUniformControlFlow, format!("{what} needs uniform control flow"))
                            .at(span, "computes implicit derivatives here")
                            .also(cond, "but this condition differs between pixels")
                            .note("help: sample before the branch and pick the result with `if c { a } else { b }`, or use `sample_level` / `sample_grad`"),
                    );
                }
            }
            for &(g, span, ctx) in &f.flow.calls {
                if let (Some(cond), Some((op, what))) = (ctx, needs[g]) {
                    errors.push(
                        Diagnostic::error(
                            Code::NonUniformControlFlow,
                            format!("`{}` needs uniform control flow", self.fns[g].func.name),
                        )
                        .at(span, format!("called here, where control flow is not uniform (it uses {what})"))
                        .also(cond, "this condition differs between pixels")
                        .also(op, "implicit derivatives here"),
                    );
                }
            }
        }
        errors
    }

    /// The vertex stage: nothing reachable from vertex_main may be fragment-only; each error
    /// names the call path.
    fn fragment_only_in_vertex(&self, fragment: &[Needs]) -> Vec<Diagnostic> {
        let mut errors = Vec::new();
        let Some(&vs) = self.fn_index.get(VERTEX_MAIN) else { return errors };
        let mut seen = vec![false; self.fns.len()];
        let mut stack = vec![(vs, vec![self.fns[vs].func.name.clone()])];
        while let Some((f, path)) = stack.pop() {
            if seen[f] {
                continue;
            }
            seen[f] = true;
            let flow = &self.fns[f].flow;
            let direct = flow.derivatives.first().map(|(s, w, _)| (*s, *w)).or(flow.fragment_only.first().copied());
            if let Some((span, what)) = direct {
                let help = match what {
                    "`discard`" | "`sample_mask`" => "help: only a fragment can drop itself or its samples",
                    _ => "help: in the vertex stage sample with `sample_level(texture, uv, 0.0)`",
                };
                errors.push(
                    Diagnostic::error(Code::NotInVertexStage, format!("{what} is not allowed in the vertex stage"))
                        .at(span, "fragment-only operation")
                        .note(format!("reached from the vertex stage through {}", path.join(" -> ")))
                        .note(help),
                );
                continue;
            }
            for &(g, _, _) in &flow.calls {
                if fragment[g].is_some() && !seen[g] {
                    let mut p = path.clone();
                    p.push(self.fns[g].func.name.clone());
                    stack.push((g, p));
                }
            }
        }
        errors
    }
}

/// The first operation of a kind a function performs: where, and what it is.
type Needs = Option<(Span, &'static str)>;

/// Whether every path through `stmts` ends in `return` or `discard`.
pub(super) fn block_returns(stmts: &[Stmt]) -> bool {
    stmts.iter().any(|s| match &s.kind {
        StmtKind::Return(_) | StmtKind::Discard => true,
        StmtKind::If { then, otherwise, .. } => block_returns(then) && block_returns(otherwise),
        StmtKind::Block(b) => block_returns(b),
        _ => false,
    })
}
