//! Static feature values that change nothing: two built variants that differ only in one
//! static feature's value and whose shader files are the same for every target. Both are
//! compiled, shipped and listed, and a texture the value binds does nothing there; the
//! build warns (E0607) with the combinations, so the author can exclude them or make the
//! value matter.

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
