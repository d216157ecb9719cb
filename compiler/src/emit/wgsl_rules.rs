//! WGSL's shader-creation rules that naga's validator leaves to a WGSL front end, checked on
//! the validated IR: what a WGSL implementation refuses when it creates the shader module,
//! found without writing the text and parsing it again.
//!
//! - **Constant evaluation.** WGSL evaluates every const-expression while it creates the
//!   shader, and an error there refuses the shader: a NaN or infinite result, an integer
//!   overflow, a division by zero, a shift past the bit width, `clamp` with low above high, a
//!   constant index past the end of a constant array. Each function's const-expressions that
//!   can fail (operations, conversions, indexing), with the constants they read, are replayed in
//!   order through naga's own [`ConstantEvaluator`] under WGSL's rules, as naga's WGSL front
//!   end evaluates them when it reads the text back. An expression the WGSL writer puts in a
//!   `let` (a named expression, or one it caches because it is used more than once) is not a
//!   const-expression for what uses it, as WGSL says; every other one is evaluated, dead ones
//!   included, so the replay refuses at least what the front end refuses.
//! - **Nesting.** naga's WGSL front end stops at 200 levels of statements and expressions
//!   together. Each statement's depth plus an upper bound of the depth its expressions are
//!   written at (each operation one level, a `let` none) must stay below [`MAX_WRITTEN_DEPTH`].
//!
//! A module with module-scope constants or overrides, or expressions the nesting bound does not
//! model (ray queries, cooperative matrices; weft's lowering makes none of these), is not
//! checked: [`check`] says so and the caller parses the WGSL text instead.
//!
//! `tests/wgsl_rules.rs` holds the campaign: for each kind of error, a module naga's
//! validator accepts and naga's WGSL front end refuses, and this check must refuse it too.

use super::ValidatedModule;
use naga::proc::{ConstantEvaluator, Emitter, ExpressionKindTracker, Layouter};
use naga::valid::FunctionInfo;
use naga::{Arena, Block, Expression, Function, Handle, Span, Statement};

/// The deepest a statement plus its written expressions may nest: naga's WGSL front end
/// stops at 200 (`Parser recursion limit exceeded`); the bound below leaves room for the
/// levels a statement's own syntax adds (an assignment's left side, a call's arguments).
pub const MAX_WRITTEN_DEPTH: usize = 190;

/// What [`check`] found.
#[derive(Debug)]
pub enum Verdict {
    /// Nothing WGSL would refuse at shader creation.
    Accepted,
    /// The module uses IR the rules do not model (module-scope constants or overrides, ray
    /// queries, cooperative matrices): only parsing its WGSL text decides.
    NeedsFrontEnd,
    /// WGSL refuses this module.
    Refused(RuleError),
}

/// Which rule a module breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleKind {
    /// Constant evaluation failed.
    Constant,
    /// Nested past [`MAX_WRITTEN_DEPTH`].
    Nesting,
}

/// A WGSL creation-time error in a validated module.
#[derive(Debug, Clone)]
pub struct RuleError {
    /// The rule broken.
    pub kind: RuleKind,
    /// The function (or entry point) it is in.
    pub function: String,
    /// The IR span of the offending expression (a DSL source span where lowering gave one).
    pub span: Span,
    /// What WGSL refuses, in naga's words where the constant evaluator found it.
    pub message: String,
}

/// Checks `vm` against WGSL's creation-time rules (see the module documentation).
pub fn check(vm: &ValidatedModule) -> Verdict {
    let module = vm.module();
    if !module.constants.is_empty() || !module.overrides.is_empty() {
        return Verdict::NeedsFrontEnd;
    }
    // The evaluator may add types (and needs the module's layouts): it works on a copy of the
    // module's small arenas, made the first time a function has something to evaluate.
    let mut scratch = None;
    let functions = module.functions.iter().map(|(h, f)| (f, &vm.info()[h]));
    let entries = module.entry_points.iter().enumerate().map(|(i, e)| (&e.function, vm.info().get_entry_point(i)));
    for (function, info) in functions.chain(entries) {
        let refused = |kind, (span, message)| {
            Verdict::Refused(RuleError { kind, function: function.name.clone().unwrap_or_default(), span, message })
        };
        let (written_as_let, deepest_statement) = lets(function, info);
        match nesting(function, &written_as_let, deepest_statement) {
            Ok(()) => {}
            Err(Some(e)) => return refused(RuleKind::Nesting, e),
            Err(None) => return Verdict::NeedsFrontEnd,
        }
        match constants(module, &mut scratch, function, &written_as_let) {
            Ok(()) => {}
            Err(Some(e)) => return refused(RuleKind::Constant, e),
            Err(None) => return Verdict::NeedsFrontEnd,
        }
    }
    Verdict::Accepted
}

/// Replays `function`'s const-expressions through naga's WGSL constant evaluator: those
/// the evaluator can evaluate whose operands are all const-expressions (a `let` is not one
/// for its users). Everything else is a run-time value, which WGSL does not evaluate early.
/// Only the const-expressions whose evaluation can fail (operations, conversions, indexing)
/// are evaluated, with the constant operands they read; literals and constructors of
/// constants alone cannot fail. `Err(None)`: the module's types have no layout.
fn constants(
    module: &naga::Module,
    scratch: &mut Option<(naga::Module, Layouter)>,
    function: &Function,
    written_as_let: &[bool],
) -> Result<(), Option<(Span, String)>> {
    let n = function.expressions.len();
    // Which expressions are const-expressions, and which of those must be evaluated.
    let mut is_const = vec![false; n];
    let mut needed = vec![false; n];
    let mut any = false;
    for (h, e) in function.expressions.iter() {
        let usable = |o: Handle<Expression>| is_const[o.index()] && !written_as_let[o.index()];
        let c = evaluable(e) && {
            let mut all = true;
            operands(e, &mut |o| all &= usable(o));
            all
        };
        is_const[h.index()] = c;
        let fallible = c
            && !matches!(
                e,
                Expression::Literal(_)
                    | Expression::ZeroValue(_)
                    | Expression::Compose { .. }
                    | Expression::Splat { .. }
            );
        needed[h.index()] = fallible;
        any |= fallible;
    }
    if !any {
        return Ok(());
    }
    // The operands an evaluated expression reads are evaluated before it.
    for (h, e) in function.expressions.iter().rev() {
        if needed[h.index()] {
            operands(e, &mut |o| needed[o.index()] = true);
        }
    }
    if scratch.is_none() {
        let copy = naga::Module {
            types: module.types.clone(),
            global_expressions: module.global_expressions.clone(),
            ..Default::default()
        };
        let mut layouter = Layouter::default();
        layouter.update(copy.to_ctx()).map_err(|_| None)?;
        *scratch = Some((copy, layouter));
    }
    let Some((copy, layouter)) = scratch.as_mut() else { return Err(None) };
    let mut arena = Arena::new();
    let mut tracker = ExpressionKindTracker::new();
    let (mut emitter, mut block) = (Emitter::default(), Block::new());
    let mut replayed: Vec<Option<Handle<Expression>>> = vec![None; n];
    for (h, e) in function.expressions.iter() {
        if !needed[h.index()] {
            continue;
        }
        // Operands precede their users (the validator checks it) and are replayed.
        let Some(operation) = remap(e, &replayed) else { return Err(None) };
        let span = function.expressions.get_span(h);
        let value = ConstantEvaluator::for_wgsl_function(
            copy,
            &mut arena,
            &mut tracker,
            layouter,
            &mut emitter,
            &mut block,
            false,
        )
        .try_eval_and_append(operation, span)
        .map_err(|err| Some((span, err.to_string())))?;
        replayed[h.index()] = Some(value);
    }
    Ok(())
}

/// Whether the constant evaluator evaluates `e` when its operands are constants: the kinds
/// [`remap`] rebuilds (a match without the rebuild, for the check's per-expression pass; the
/// test `evaluable_is_what_remap_rebuilds` keeps the two lists one).
fn evaluable(e: &Expression) -> bool {
    use Expression as E;
    matches!(
        e,
        E::Literal(_)
            | E::ZeroValue(_)
            | E::Compose { .. }
            | E::Splat { .. }
            | E::AccessIndex { .. }
            | E::Access { .. }
            | E::Swizzle { .. }
            | E::Unary { .. }
            | E::Binary { .. }
            | E::Math { .. }
            | E::As { .. }
            | E::Select { .. }
            | E::Relational { .. }
    )
}

/// `e` with its operands replaced by their replayed handles; `None` if one is not replayed
/// or `e` is not [`evaluable`].
fn remap(e: &Expression, new: &[Option<Handle<Expression>>]) -> Option<Expression> {
    let m = |h: Handle<Expression>| new[h.index()];
    let opt = |h: Option<Handle<Expression>>| match h {
        Some(h) => m(h).map(Some),
        None => Some(None),
    };
    use Expression as E;
    Some(match *e {
        E::Literal(l) => E::Literal(l),
        E::ZeroValue(ty) => E::ZeroValue(ty),
        E::Compose { ty, ref components } => {
            E::Compose { ty, components: components.iter().map(|&c| m(c)).collect::<Option<_>>()? }
        }
        E::Splat { size, value } => E::Splat { size, value: m(value)? },
        E::AccessIndex { base, index } => E::AccessIndex { base: m(base)?, index },
        E::Access { base, index } => E::Access { base: m(base)?, index: m(index)? },
        E::Swizzle { size, vector, pattern } => E::Swizzle { size, vector: m(vector)?, pattern },
        E::Unary { op, expr } => E::Unary { op, expr: m(expr)? },
        E::Binary { op, left, right } => E::Binary { op, left: m(left)?, right: m(right)? },
        E::Math { fun, arg, arg1, arg2, arg3 } => {
            E::Math { fun, arg: m(arg)?, arg1: opt(arg1)?, arg2: opt(arg2)?, arg3: opt(arg3)? }
        }
        E::As { expr, kind, convert } => E::As { expr: m(expr)?, kind, convert },
        E::Select { condition, accept, reject } => {
            E::Select { condition: m(condition)?, accept: m(accept)?, reject: m(reject)? }
        }
        E::Relational { fun, argument } => E::Relational { fun, argument: m(argument)? },
        _ => return None,
    })
}

/// Which expressions naga's WGSL writer declares with `let` (by handle index): in an
/// `Emit`, a named expression, or one referenced at least as often as it caches (naga's
/// `bake_ref_count`), or an image operation. And the deepest statement's level.
fn lets(function: &Function, info: &FunctionInfo) -> (Vec<bool>, usize) {
    let mut out = vec![false; function.expressions.len()];
    let mut deepest_statement = 0;
    walk(&function.body, 1, &mut |s, level| {
        deepest_statement = deepest_statement.max(level);
        if let Statement::Emit(range) = s {
            for h in range.clone() {
                let e = &function.expressions[h];
                let image = matches!(
                    e,
                    Expression::ImageLoad { .. } | Expression::ImageQuery { .. } | Expression::ImageSample { .. }
                );
                out[h.index()] =
                    function.named_expressions.contains_key(&h) || image || info[h].ref_count >= e.bake_ref_count();
            }
        }
    });
    (out, deepest_statement)
}

/// Calls `f` on every statement of `block` and its nested blocks, with its nesting level
/// as the WGSL front end counts it (the function body's statements are at `level`).
fn walk(block: &Block, level: usize, f: &mut impl FnMut(&Statement, usize)) {
    for s in block.iter() {
        f(s, level);
        match s {
            Statement::Block(b) => walk(b, level + 1, f),
            Statement::If { accept, reject, .. } => {
                walk(accept, level + 1, f);
                walk(reject, level + 1, f);
            }
            Statement::Loop { body, continuing, .. } => {
                walk(body, level + 1, f);
                walk(continuing, level + 2, f);
            }
            Statement::Switch { cases, .. } => cases.iter().for_each(|c| walk(&c.body, level + 2, f)),
            _ => {}
        }
    }
}

/// Refuses a function whose deepest statement level (`deepest_statement`) plus the deepest an expression is
/// written at reaches [`MAX_WRITTEN_DEPTH`] (an upper bound of the front end's count: any
/// statement's expressions are at most that deep). `Err(None)` for an expression the bound
/// does not model.
fn nesting(
    function: &Function,
    written_as_let: &[bool],
    deepest_statement: usize,
) -> Result<(), Option<(Span, String)>> {
    // Written depth of each expression where it is used (a `let` is a name: 0); where it is
    // written, its own depth.
    let mut used = vec![0usize; function.expressions.len()];
    let mut deepest = (0, Span::default());
    for (h, e) in function.expressions.iter() {
        let mut inner = 0;
        if !operands(e, &mut |o| inner = inner.max(used[o.index()])) {
            return Err(None);
        }
        let depth = if e.needs_pre_emit() { 0 } else { 1 + inner };
        used[h.index()] = if written_as_let[h.index()] { 0 } else { depth };
        if depth > deepest.0 {
            deepest = (depth, function.expressions.get_span(h));
        }
    }
    let total = deepest_statement + deepest.0;
    if total >= MAX_WRITTEN_DEPTH {
        return Err(Some((
            deepest.1,
            format!(
                "statements nested {deepest_statement} deep and an expression nested {} deep would be written \
                 {total} levels deep; WGSL front ends stop at 200 (naga) and weft refuses {MAX_WRITTEN_DEPTH}",
                deepest.0
            ),
        )));
    }
    Ok(())
}

/// Calls `f` on every operand of `e`; `false` for expressions this check does not model
/// (ray queries, cooperative matrices: weft's lowering makes none).
fn operands(e: &Expression, f: &mut impl FnMut(Handle<Expression>)) -> bool {
    use naga::{ImageQuery, SampleLevel};
    use Expression as E;
    let opt = |h: Option<Handle<Expression>>, f: &mut dyn FnMut(Handle<Expression>)| h.into_iter().for_each(f);
    match *e {
        E::Literal(_)
        | E::Constant(_)
        | E::Override(_)
        | E::ZeroValue(_)
        | E::FunctionArgument(_)
        | E::GlobalVariable(_)
        | E::LocalVariable(_)
        | E::CallResult(_)
        | E::AtomicResult { .. }
        | E::WorkGroupUniformLoadResult { .. }
        | E::SubgroupBallotResult
        | E::SubgroupOperationResult { .. } => {}
        E::Compose { ref components, .. } => components.iter().copied().for_each(f),
        E::Access { base, index } => {
            f(base);
            f(index);
        }
        E::Binary { left, right, .. } => {
            f(left);
            f(right);
        }
        E::AccessIndex { base: x, .. }
        | E::Splat { value: x, .. }
        | E::Swizzle { vector: x, .. }
        | E::Load { pointer: x }
        | E::Unary { expr: x, .. }
        | E::Derivative { expr: x, .. }
        | E::Relational { argument: x, .. }
        | E::As { expr: x, .. }
        | E::ArrayLength(x) => f(x),
        E::Select { condition, accept, reject } => {
            f(condition);
            f(accept);
            f(reject);
        }
        E::Math { arg, arg1, arg2, arg3, .. } => {
            f(arg);
            [arg1, arg2, arg3].into_iter().flatten().for_each(f);
        }
        E::ImageSample { image, sampler, coordinate, array_index, offset, level, depth_ref, .. } => {
            [image, sampler, coordinate].into_iter().for_each(&mut *f);
            [array_index, offset, depth_ref].into_iter().for_each(|h| opt(h, f));
            match level {
                SampleLevel::Exact(h) | SampleLevel::Bias(h) => f(h),
                SampleLevel::Gradient { x, y } => {
                    f(x);
                    f(y);
                }
                SampleLevel::Auto | SampleLevel::Zero => {}
            }
        }
        E::ImageLoad { image, coordinate, array_index, sample, level } => {
            f(image);
            f(coordinate);
            [array_index, sample, level].into_iter().for_each(|h| opt(h, f));
        }
        E::ImageQuery { image, query } => {
            f(image);
            if let ImageQuery::Size { level } = query {
                opt(level, f);
            }
        }
        _ => return false,
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use naga::{BinaryOperator, Literal, MathFunction, RelationalFunction, ScalarKind, UnaryOperator};

    #[test]
    fn evaluable_is_what_remap_rebuilds() {
        let mut arena: Arena<Expression> = Arena::new();
        let x = arena.append(Expression::Literal(Literal::F32(1.0)), Span::default());
        let mut types = naga::UniqueArena::new();
        let ty =
            types.insert(naga::Type { name: None, inner: naga::TypeInner::Scalar(naga::Scalar::F32) }, Span::default());
        let samples = [
            Expression::Literal(Literal::F32(1.0)),
            Expression::ZeroValue(ty),
            Expression::Compose { ty, components: vec![x, x] },
            Expression::Splat { size: naga::VectorSize::Bi, value: x },
            Expression::AccessIndex { base: x, index: 0 },
            Expression::Access { base: x, index: x },
            Expression::Swizzle { size: naga::VectorSize::Bi, vector: x, pattern: [naga::SwizzleComponent::X; 4] },
            Expression::Unary { op: UnaryOperator::Negate, expr: x },
            Expression::Binary { op: BinaryOperator::Add, left: x, right: x },
            Expression::Math { fun: MathFunction::Clamp, arg: x, arg1: Some(x), arg2: Some(x), arg3: None },
            Expression::As { expr: x, kind: ScalarKind::Sint, convert: Some(4) },
            Expression::Select { condition: x, accept: x, reject: x },
            Expression::Relational { fun: RelationalFunction::All, argument: x },
            Expression::Load { pointer: x },
            Expression::FunctionArgument(0),
            Expression::Derivative { axis: naga::DerivativeAxis::X, ctrl: naga::DerivativeControl::None, expr: x },
            Expression::ArrayLength(x),
        ];
        let all = vec![Some(x); arena.len()];
        for e in &samples {
            assert_eq!(evaluable(e), remap(e, &all).is_some(), "{e:?}");
        }
    }
}
