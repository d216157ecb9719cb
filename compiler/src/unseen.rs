//! A look that cannot show: what a material's own code sets that its variants never read
//! (warnings, from the variants as they are specialised). Covered:
//!
//! - E0609: a field of the `Surface` (`s.alpha`, `s.emission`, any other) that the
//!   material's own hooks write and that no code of its default variant reads afterwards
//!   (the Standard writes alpha 1 in `opaque`, adds `s.emission` only with `emission` on).
//!   The warning names the static feature values under which the field is read.
//! - E0610: a param the material's own file declares that no built variant reads: setting
//!   it changes nothing.
//!
//! Field reads are what counts: a `Surface` passed whole to a function is read where that
//! function reads its fields. Only the material's own functions (in its own file) are
//! searched for writes (a parent's are its own author's to check), and `s.custom` is left
//! out: it is scratch for the material's own hooks, often read only under a feature.

use crate::check::typed::{Expr, ExprKind, Function, Program, Stmt, StmtKind, StmtPart, Ty};
use crate::diag::{Code, Diagnostic, Span};
use crate::material::{FeatureMode, Material};
use crate::variants::VariantKey;
use std::collections::BTreeSet;

/// The warnings for `fe` built as `keys` (`weft build` and `weft check` print them).
pub fn unseen_looks(fe: &crate::Frontend, keys: &[VariantKey]) -> Vec<Diagnostic> {
    let mut out = unseen_surface_writes(fe);
    out.extend(unread_params(fe, keys));
    out
}

/// Visits every expression of `body`, with whether it is the place of a plain assignment
/// (written, not read).
pub(crate) fn each_expr<'a>(body: &'a [Stmt], f: &mut dyn FnMut(&'a Expr, bool)) {
    fn expr<'a>(e: &'a Expr, place: bool, f: &mut dyn FnMut(&'a Expr, bool)) {
        f(e, place);
        // Below a written place: `s.custom.x = v` writes `s.custom`; an index is read.
        match &e.kind {
            ExprKind::Field(base, _) | ExprKind::Swizzle(base, _) => expr(base, place, f),
            ExprKind::Index(base, i) => {
                expr(base, place, f);
                expr(i, false, f);
            }
            _ => e.for_each_child(|c| expr(c, false, f)),
        }
    }
    for s in body {
        if let StmtKind::Assign { place, op, value } = &s.kind {
            expr(place, op.is_none(), f);
            expr(value, false, f);
            continue;
        }
        s.for_each_part(|part| match part {
            StmtPart::Expr(e) => expr(e, false, f),
            StmtPart::Block(b) => each_expr(b, f),
        });
    }
}

/// The `Surface` fields read by `functions`.
fn fields_read<'a>(functions: impl Iterator<Item = &'a Function>, surface: usize) -> BTreeSet<u32> {
    let mut read = BTreeSet::new();
    for func in functions {
        each_expr(&func.body, &mut |e, place| {
            if let ExprKind::Field(base, i) = &e.kind {
                if !place && base.ty == Ty::Struct(surface) {
                    read.insert(*i);
                }
            }
        });
    }
    read
}

/// The `Surface` fields the material's own functions write, with where (first write).
fn own_writes(program: &Program, m: &Material, surface: usize) -> Vec<(u32, Span)> {
    // `s.custom`: scratch (see the module's documentation).
    let mut out: Vec<(u32, Span)> = Vec::new();
    let scratch = program.structs[surface].fields.iter().position(|(n, _)| n == "custom").map(|i| i as u32);
    for func in program.functions.iter().filter(|f| m.own_span(f.span)) {
        each_expr(&func.body, &mut |e, place| {
            if let ExprKind::Field(base, i) = &e.kind {
                if place && base.ty == Ty::Struct(surface) && Some(*i) != scratch && !out.iter().any(|(f, _)| f == i) {
                    out.push((*i, e.span));
                }
            }
        });
    }
    out
}

/// The fields of `Surface` read by variant `key` of `fe`, or `None` where it does not
/// specialise (another stage reports that).
fn read_in(fe: &crate::Frontend, key: &VariantKey, surface: usize) -> Option<BTreeSet<u32>> {
    let spec = crate::specialize::specialize_with(&fe.program, &fe.material, key, &fe.specialized).ok()?;
    Some(fields_read(spec.order.iter().filter_map(|&f| spec.function(f)), surface))
}

/// E0609: the material's own writes to `Surface` fields its default variant never reads.
fn unseen_surface_writes(fe: &crate::Frontend) -> Vec<Diagnostic> {
    let (m, program) = (&fe.material, &fe.program);
    let Some(surface) = program.struct_id("Surface") else { return Vec::new() };
    let writes = own_writes(program, m, surface);
    if writes.is_empty() {
        return Vec::new();
    }
    let default = crate::variants::default_key(m);
    let Some(read) = read_in(fe, &default, surface) else { return Vec::new() };
    let unseen: Vec<&(u32, Span)> = writes.iter().filter(|(f, _)| !read.contains(f)).collect();
    if unseen.is_empty() {
        return Vec::new();
    }
    // One static feature changed at a time: the values under which each field is read.
    let mut shows: Vec<(u32, Vec<String>)> = unseen.iter().map(|(f, _)| (*f, Vec::new())).collect();
    for (fi, feature) in m.features.iter().enumerate().filter(|(_, f)| f.mode == FeatureMode::Static) {
        for v in (0..feature.values.len()).filter(|v| *v != feature.default) {
            let mut key = default.clone();
            key.values.iter_mut().filter(|(f, _)| *f == fi).for_each(|(_, x)| *x = v);
            let Some(read) = read_in(fe, &key, surface) else { continue };
            for (field, values) in shows.iter_mut().filter(|(f, _)| read.contains(f)) {
                let _ = field;
                values.push(format!("{}={}", feature.name, feature.values[v]));
            }
        }
    }
    let fields = &program.structs[surface].fields;
    unseen
        .iter()
        .zip(shows)
        .map(|((field, span), (_, values))| {
            let name = fields.get(*field as usize).map_or("?", |(n, _)| n.as_str());
            let d = Diagnostic::warning(
                Code::UnseenSurfaceWrite,
                format!("`s.{name}` is written, but the default variant never reads it"),
            )
            .at(*span, format!("this value does not show in `{}`", default_text(m, &default)));
            match values.split_first() {
                Some((first, rest)) => {
                    let (feature, value) = first.split_once('=').unwrap_or((first, ""));
                    let also = if rest.is_empty() { String::new() } else { format!(" (or {})", rest.join(", ")) };
                    d.note(format!("it shows with `{first}`{also}"))
                        .note(format!("help: make it the default: `[features.{feature}] default = \"{value}\"`"))
                }
                None => d.note("no single feature value makes it read: remove the write, or read it in a hook"),
            }
        })
        .collect()
}

/// The default variant's key as text (`alpha_mode=opaque,...`).
fn default_text(m: &Material, key: &VariantKey) -> String {
    let parts: Vec<String> =
        key.values.iter().map(|&(f, v)| format!("{}={}", m.features[f].name, m.features[f].values[v])).collect();
    if parts.is_empty() {
        "default".into()
    } else {
        parts.join(",")
    }
}

/// E0610: params the material's own file declares that no built variant reads.
fn unread_params(fe: &crate::Frontend, keys: &[VariantKey]) -> Vec<Diagnostic> {
    let (m, program) = (&fe.material, &fe.program);
    let own: Vec<usize> = m.params.iter().enumerate().filter(|(_, p)| m.own_span(p.span)).map(|(i, _)| i).collect();
    // A build that selects none of its variants (a usage list, a shard) says nothing of them.
    if own.is_empty() || keys.is_empty() {
        return Vec::new();
    }
    let mut read: BTreeSet<usize> = BTreeSet::new();
    for key in keys {
        let Ok(spec) = crate::specialize::specialize_with(program, m, key, &fe.specialized) else { return Vec::new() };
        for func in spec.order.iter().filter_map(|&f| spec.function(f)) {
            each_expr(&func.body, &mut |e, _| {
                if let ExprKind::Param(p) = e.kind {
                    read.insert(p);
                }
            });
        }
    }
    own.into_iter()
        .filter(|p| !read.contains(p))
        .map(|p| {
            let param = &m.params[p];
            Diagnostic::warning(Code::UnreadParam, format!("param `{}` is read by no built variant", param.name))
                .at(param.span, "setting it changes nothing")
                .note(format!("in none of the {} built variant(s)", keys.len()))
                .note("help: read it in a hook, or remove it; a param only some variants read is read where a feature test keeps it")
        })
        .collect()
}
