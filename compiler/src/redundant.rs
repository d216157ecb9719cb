//! Static feature values that change nothing: two built variants that differ only in one
//! static feature's value and whose shader files are the same for every target. Both are
//! compiled, shipped and listed, and a texture the value binds does nothing there; the
//! build warns (E0607) with the combinations, so the author can exclude them or make the
//! value matter.

use crate::check::typed::{Expr, ExprKind, Function, Stmt, StmtKind, StmtPart};
use crate::diag::{Code, Diagnostic};
use crate::material::{FeatureMode, Material};
use crate::reflect::FileEntry;
use crate::variants::VariantKey;
use std::collections::BTreeMap;

/// The other static features' (feature, value) indices: a variant's key without one feature.
type Others = Vec<(usize, usize)>;

/// At most this many combinations are listed per warning.
const SHOWN: usize = 4;

/// One warning per (feature, value pair) that gives identical files, listing the
/// combinations of the other static features where it does. `files[i]` are the outputs of
/// `keys[i]` (content-addressed names: equal names are equal bytes).
pub(crate) fn redundant_feature_values(m: &Material, keys: &[VariantKey], files: &[Vec<FileEntry>]) -> Vec<Diagnostic> {
    let signature = |fs: &Vec<FileEntry>| -> Vec<String> {
        let mut names: Vec<String> = fs.iter().map(|f| format!("{}:{}", f.target.name(), f.name)).collect();
        names.sort();
        names
    };
    let mut out = Vec::new();
    for (fi, feature) in m.features.iter().enumerate() {
        if feature.mode != FeatureMode::Static {
            continue;
        }
        // The other features' values -> (this feature's value, the variant's files).
        let mut groups: BTreeMap<Others, Vec<(usize, Vec<String>)>> = BTreeMap::new();
        for (key, fs) in keys.iter().zip(files) {
            let Some(value) = key.value(fi) else { continue };
            let others: Others = key.values.iter().copied().filter(|(f, _)| *f != fi).collect();
            groups.entry(others).or_default().push((value, signature(fs)));
        }
        // (value a, value b) -> the combinations where they are the same program.
        let mut same: BTreeMap<(usize, usize), Vec<&Others>> = BTreeMap::new();
        for (others, members) in &groups {
            for (i, (a, fa)) in members.iter().enumerate() {
                for (b, fb) in &members[i + 1..] {
                    if fa == fb && !fa.is_empty() {
                        let (a, b) = if a < b { (*a, *b) } else { (*b, *a) };
                        same.entry((a, b)).or_default().push(others);
                    }
                }
            }
        }
        for ((a, b), combos) in same {
            out.push(warning(m, fi, (a, b), &combos));
        }
    }
    out
}

fn warning(m: &Material, fi: usize, (a, b): (usize, usize), combos: &[&Others]) -> Diagnostic {
    let feature = &m.features[fi];
    let value = |v: usize| feature.values.get(v).map(String::as_str).unwrap_or("?");
    let shown: Vec<String> = combos.iter().take(SHOWN).map(|c| combination(m, c)).collect();
    let more = combos.len().saturating_sub(SHOWN);
    let more = if more > 0 { format!("; and {more} more") } else { String::new() };
    let d = Diagnostic::warning(
        Code::RedundantFeatureValue,
        format!(
            "`{name} = {}` gives the same shaders as `{name} = {}` in {} built variant pair(s)",
            value(b),
            value(a),
            combos.len(),
            name = feature.name
        ),
    )
    .at(feature.span, "this feature's values do not change the program there")
    .note(format!("in the variants {}{more} (other features at their defaults)", shown.join("; ")));
    // A value of another feature every such combination has, not its default (the default
    // is there because the build filter holds features at it): the exclusion to write.
    let common = combos.first().and_then(|first| {
        let shared = |fv: &&(usize, usize)| combos.iter().all(|c| c.contains(fv));
        let not_default = |fv: &&(usize, usize)| m.features[fv.0].default != fv.1;
        first.iter().filter(shared).find(not_default).or_else(|| first.iter().find(shared))
    });
    match common {
        Some(&(f, v)) => d.note(format!(
            "help: if that is intended, exclude it: `[features.{}.excludes]` `{} = [\"{}={}\"]`",
            feature.name,
            value(b),
            m.features[f].name,
            m.features[f].values.get(v).map(String::as_str).unwrap_or("?")
        )),
        None => d,
    }
}

/// The other static features' values as a partial key (`control=custom,curve=sin`: features
/// not named are at their defaults), or `default`.
fn combination(m: &Material, values: &[(usize, usize)]) -> String {
    let parts: Vec<String> = values
        .iter()
        .filter(|&&(f, v)| m.features[f].default != v)
        .map(|&(f, v)| {
            format!("{}={}", m.features[f].name, m.features[f].values.get(v).map(String::as_str).unwrap_or("?"))
        })
        .collect();
    if parts.is_empty() {
        "default".into()
    } else {
        parts.join(",")
    }
}

/// Every expression of `body`, depth first.
fn each_expr<'a>(body: &'a [Stmt], f: &mut dyn FnMut(&'a Expr)) {
    crate::unseen::each_expr(body, &mut |e, _| f(e));
}

/// Where a texture sample or a local's read sits in one function.
#[derive(Clone, Copy)]
struct Site {
    /// Inside an argument to a parameter the callee never reads.
    dead_argument: bool,
    /// Inside the initialiser of this `let`.
    init_of: Option<usize>,
}

/// One function's texture samples and local reads, with where each sits.
#[derive(Default)]
struct Uses {
    textures: Vec<(usize, Site, crate::diag::Span)>,
    reads: Vec<(usize, Site)>,
    /// Locals that are `var`s or assigned: their value's fate is not followed.
    followed_not: Vec<usize>,
    lets: Vec<usize>,
}

fn collect(body: &[Stmt], read: &BTreeMap<usize, Vec<bool>>, u: &mut Uses, site: Site) {
    fn expr(e: &Expr, read: &BTreeMap<usize, Vec<bool>>, u: &mut Uses, site: Site) {
        match &e.kind {
            ExprKind::Texture(t) => u.textures.push((*t, site, e.span)),
            ExprKind::Local(l) => u.reads.push((*l, site)),
            ExprKind::Call(callee, args) => {
                for (i, a) in args.iter().enumerate() {
                    let dead = read.get(callee).is_some_and(|used| !used.get(i).copied().unwrap_or(true));
                    expr(a, read, u, Site { dead_argument: site.dead_argument || dead, ..site });
                }
                return;
            }
            _ => {}
        }
        e.for_each_child(|c| expr(c, read, u, site));
    }
    for st in body {
        match &st.kind {
            StmtKind::Let(l, e) => {
                u.lets.push(*l);
                expr(e, read, u, Site { init_of: Some(*l), ..site });
            }
            StmtKind::Var(l, init) => {
                u.followed_not.push(*l);
                if let Some(e) = init {
                    expr(e, read, u, site);
                }
            }
            StmtKind::Assign { place, value, .. } => {
                if let ExprKind::Local(l) = place.kind {
                    u.followed_not.push(l);
                }
                expr(place, read, u, site);
                expr(value, read, u, site);
            }
            _ => st.for_each_part(|part| match part {
                StmtPart::Expr(e) => expr(e, read, u, site),
                StmtPart::Block(b) => collect(b, read, u, site),
            }),
        }
    }
}

/// Textures sampled only into values nothing reads: every sample of the texture in the
/// variant's reachable code lands in an argument to a parameter the called function (as the
/// variant specialises it) never reads, directly or through `let`s read only there. The
/// variant binds the texture and its shaders sample it, but it changes nothing, and drivers
/// drop the sampler. One warning (E0608) per texture, listing the built variants.
pub(crate) fn dead_texture_samples(fe: &crate::Frontend, keys: &[VariantKey]) -> Vec<Diagnostic> {
    let (m, program) = (&fe.material, &fe.program);
    let cache = crate::specialize::Cache::default();
    // texture -> (a sample's place, the variants).
    let mut found: BTreeMap<usize, (crate::diag::Span, Vec<String>)> = BTreeMap::new();
    for key in keys {
        let Ok(spec) = crate::specialize::specialize_with(program, m, key, &cache) else { continue };
        let body = |f: usize| -> Option<&Function> { spec.function(f) };
        // Which parameters each reachable function reads (inout ones count as read).
        let mut read: BTreeMap<usize, Vec<bool>> = BTreeMap::new();
        for &f in &spec.order {
            let Some(func) = body(f) else { continue };
            let mut used: Vec<bool> = func.params.iter().map(|p| p.inout).collect();
            each_expr(&func.body, &mut |e| {
                if let ExprKind::Arg(i) = e.kind {
                    if let Some(u) = used.get_mut(i as usize) {
                        *u = true;
                    }
                }
            });
            read.insert(f, used);
        }
        // texture -> (all its samples dead so far, a sample's span).
        let mut verdict: BTreeMap<usize, (bool, crate::diag::Span)> = BTreeMap::new();
        for &f in &spec.order {
            let Some(func) = body(f) else { continue };
            let mut u = Uses::default();
            collect(&func.body, &read, &mut u, Site { dead_argument: false, init_of: None });
            // Dead lets: every read dead (in a dead argument, or in a dead let's initialiser).
            let mut dead: Vec<usize> = u.lets.iter().copied().filter(|l| !u.followed_not.contains(l)).collect();
            loop {
                let live = |site: &Site, dead: &[usize]| {
                    !site.dead_argument && !site.init_of.is_some_and(|k| dead.contains(&k))
                };
                let before = dead.clone();
                dead.retain(|l| !u.reads.iter().any(|(r, site)| r == l && live(site, &before)));
                if dead.len() == before.len() {
                    break;
                }
            }
            for (t, site, span) in u.textures {
                let is_dead = site.dead_argument || site.init_of.is_some_and(|k| dead.contains(&k));
                let entry = verdict.entry(t).or_insert((true, span));
                entry.0 &= is_dead;
            }
        }
        for (t, (all_dead, span)) in verdict {
            if all_dead {
                let entry = found.entry(t).or_insert_with(|| (span, Vec::new()));
                entry.1.push(combination(m, &key.values));
            }
        }
    }
    found
        .into_iter()
        .map(|(t, (span, variants))| {
            let shown: Vec<&str> = variants.iter().take(SHOWN).map(String::as_str).collect();
            let more = variants.len().saturating_sub(SHOWN);
            let more = if more > 0 { format!("; and {more} more") } else { String::new() };
            Diagnostic::warning(
                Code::DeadTextureSample,
                format!("texture `{}` is sampled only into values nothing reads", m.textures[t].name),
            )
            .at(span, "this sample changes nothing")
            .note(format!("in the variants {}{more} (other features at their defaults)", shown.join("; ")))
            .note("help: read the value, or exclude the variants: they bind a texture that does nothing, and drivers drop its sampler")
        })
        .collect()
}
