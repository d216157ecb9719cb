//! The feature space of a material: enumeration, constraints, build filters and canonical
//! variant keys. Only static features are part of a key; dynamic ones branch at run time.

use crate::diag::{suggest, Code, Diagnostic, Span};
use crate::material::{FeatureMode, Material};
use std::fmt;

/// Largest feature space a material may declare before anything compiles.
pub const DEFAULT_VARIANT_BUDGET: u64 = 4096;

/// One value per static feature, in declaration order.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VariantKey {
    /// (feature index in the material, value index)
    pub values: Vec<(usize, usize)>,
}

impl VariantKey {
    /// The value of feature `f`, if it is static.
    pub fn value(&self, f: usize) -> Option<usize> {
        self.values.iter().find(|(x, _)| *x == f).map(|(_, v)| *v)
    }

    /// Canonical text: `control=custom,aniso_color=map` (`default` for a material without static features).
    pub fn display<'a>(&'a self, m: &'a Material) -> KeyDisplay<'a> {
        KeyDisplay { key: self, m }
    }

    /// File-name stem: `control-custom.aniso_color-map`, or `default`. A stem longer than
    /// [`MAX_STEM_BYTES`] keeps its first part and ends in `~` and 16 hex digits of the full
    /// stem's SHA-256, so that every output file name stays under the 255-byte limit of
    /// common file systems.
    pub fn file_stem(&self, m: &Material) -> String {
        if self.values.is_empty() {
            return "default".into();
        }
        let stem = self
            .values
            .iter()
            .map(|(f, v)| format!("{}-{}", m.features[*f].name, m.features[*f].values[*v]))
            .collect::<Vec<_>>()
            .join(".");
        if stem.len() <= MAX_STEM_BYTES {
            return stem;
        }
        let hash = crate::hash::sha256_hex(stem.as_bytes());
        // Identifiers are ASCII: any byte index is a character boundary.
        format!("{}~{}", &stem[..MAX_STEM_BYTES - 17], &hash[..16])
    }
}

/// Longest variant file-name stem (the suffix, at most `.es.frag`, is added to it).
pub const MAX_STEM_BYTES: usize = 200;

/// A [`VariantKey`] printed as its text form (`feature=value,...`), by [`VariantKey::display`].
pub struct KeyDisplay<'a> {
    key: &'a VariantKey,
    m: &'a Material,
}

impl fmt::Display for KeyDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let pairs = self.key.values.iter().map(|&(fi, v)| {
            let feat = &self.m.features[fi];
            (feat.name.as_str(), feat.values[v].as_str())
        });
        f.write_str(&weft_interface::key::text(pairs))
    }
}

/// Static features of `m`, in declaration order.
pub fn static_features(m: &Material) -> Vec<usize> {
    (0..m.features.len()).filter(|&i| m.features[i].mode == FeatureMode::Static).collect()
}

/// Number of keys before constraints.
pub fn space_size(m: &Material) -> u64 {
    static_features(m).iter().fold(1u64, |acc, &f| acc.saturating_mul(m.features[f].values.len() as u64))
}

/// The key with every feature at its default.
pub fn default_key(m: &Material) -> VariantKey {
    VariantKey { values: static_features(m).into_iter().map(|f| (f, m.features[f].default)).collect() }
}

/// Why `key` is not allowed, if it is not.
pub fn violation(m: &Material, key: &VariantKey) -> Option<String> {
    let value_of = |f: usize| key.value(f).unwrap_or(m.features[f].default);
    for (fi, feat) in m.features.iter().enumerate() {
        let mine = value_of(fi);
        for (v, c) in &feat.requires {
            if *v == mine && value_of(c.feature) != c.value {
                return Some(format!(
                    "{}={} requires {}={}",
                    feat.name, feat.values[*v], m.features[c.feature].name, m.features[c.feature].values[c.value]
                ));
            }
        }
        for (v, c) in &feat.excludes {
            if *v == mine && value_of(c.feature) == c.value {
                return Some(format!(
                    "{}={} excludes {}={}",
                    feat.name, feat.values[*v], m.features[c.feature].name, m.features[c.feature].values[c.value]
                ));
            }
        }
    }
    None
}

/// Every allowed key, in canonical order (first feature varies slowest).
pub fn enumerate(m: &Material, budget: u64) -> Result<Vec<VariantKey>, Diagnostic> {
    let size = space_size(m);
    if size > budget {
        let feats: Vec<String> = static_features(m)
            .iter()
            .map(|&f| format!("{} ({})", m.features[f].name, m.features[f].values.len()))
            .collect();
        return Err(Diagnostic::error(
            Code::VariantBudget,
            format!("material `{}` has {size} static variants; the budget is {budget}", m.name),
        )
        .at(m.name_span, "declared here")
        .note(format!("static features: {}", feats.join(" x ")))
        .note("help: make some features `mode = \"dynamic\"`, or raise the budget (--max-variants)"));
    }
    let feats = static_features(m);
    let mut out = Vec::new();
    let mut idx = vec![0usize; feats.len()];
    loop {
        let key = VariantKey { values: feats.iter().zip(&idx).map(|(&f, &v)| (f, v)).collect() };
        if violation(m, &key).is_none() {
            out.push(key);
        }
        // Odometer, last feature fastest.
        let mut i = feats.len();
        loop {
            if i == 0 {
                return Ok(out);
            }
            i -= 1;
            idx[i] += 1;
            if idx[i] < m.features[feats[i]].values.len() {
                break;
            }
            idx[i] = 0;
        }
    }
}

/// One `[variants] build` pattern: per static feature, the values it may take.
#[derive(Clone, Debug)]
pub struct Pattern {
    /// (feature, allowed value bit set); features not listed take only their default.
    pub allowed: Vec<(usize, u64)>,
    /// A lone `*`: every variant matches.
    pub all: bool,
}

/// Parses a pattern such as `control,aniso_color=off|map` or `*`.
pub fn parse_pattern(m: &Material, text: &str, span: Span) -> Result<Pattern, Diagnostic> {
    let text = text.trim();
    if text == "*" {
        return Ok(Pattern { allowed: Vec::new(), all: true });
    }
    let mut allowed = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (name, values) = match part.split_once('=') {
            Some((n, v)) => (n.trim(), Some(v)),
            None => (part, None),
        };
        let Some(fi) = m.feature(name) else {
            let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{name}` in variant pattern"))
                .at(span, "in this pattern");
            return Err(suggest(d, name, m.features.iter().map(|f| f.name.as_str()), "feature"));
        };
        let feat = &m.features[fi];
        if feat.mode == FeatureMode::Dynamic {
            return Err(Diagnostic::error(
                Code::DynamicFeatureInPattern,
                format!("feature `{name}` is dynamic; it is not part of variant keys"),
            )
            .at(span, "in this pattern"));
        }
        let set = match values {
            None => u64::MAX,
            Some(vs) => {
                let mut set = 0u64;
                for v in vs.split('|').map(str::trim) {
                    match feat.value_index(v) {
                        Some(i) => set |= 1 << i,
                        None => {
                            let d = Diagnostic::error(
                                Code::UnknownFeatureValue,
                                format!("feature `{name}` has no value `{v}`"),
                            )
                            .at(span, "in this pattern");
                            return Err(suggest(d, v, feat.values.iter().map(String::as_str), "value"));
                        }
                    }
                }
                set
            }
        };
        allowed.push((fi, set));
    }
    Ok(Pattern { allowed, all: false })
}

impl Pattern {
    /// Whether `key` of material `m` matches this pattern.
    pub fn matches(&self, m: &Material, key: &VariantKey) -> bool {
        self.all
            || key.values.iter().all(|(f, v)| match self.allowed.iter().find(|(x, _)| x == f) {
                Some((_, set)) => set & (1 << v) != 0,
                None => *v == m.features[*f].default,
            })
    }
}

/// What `weft build` compiles: the material's filter, or every variant.
pub fn selected(m: &Material, all_variants: bool, budget: u64) -> Result<Vec<VariantKey>, Vec<Diagnostic>> {
    let keys = enumerate(m, budget).map_err(|d| vec![d])?;
    if all_variants || m.filter.is_empty() {
        return Ok(keys);
    }
    let mut diags = Vec::new();
    let patterns: Vec<Pattern> =
        m.filter.iter().filter_map(|(t, s)| parse_pattern(m, t, *s).map_err(|d| diags.push(d)).ok()).collect();
    if !diags.is_empty() {
        return Err(diags);
    }
    let out: Vec<VariantKey> = keys.into_iter().filter(|k| patterns.iter().any(|p| p.matches(m, k))).collect();
    if out.is_empty() {
        let span = m.filter.first().map(|(_, s)| *s).unwrap_or(m.name_span);
        return Err(vec![Diagnostic::error(Code::FilterSelectsNothing, "the variant filter selects no variant")
            .at(span, "matches nothing that the constraints allow")]);
    }
    Ok(out)
}

/// The I-th of N parts of a build (`weft build --shard I/N`), I in 1..=N.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Shard {
    /// Which part, 1-based (1..=count).
    pub index: u32,
    /// How many parts the variant space is cut into.
    pub count: u32,
}

impl Shard {
    /// Parses `I/N` with 1 <= I <= N.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let bad = || format!("shard `{text}` is not I/N with 1 <= I <= N (for example `2/4`)");
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (u32, u32) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if count == 0 || index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether the `i`-th variant (canonical order) of material `name` is in this shard:
    /// round robin, starting at a place that depends on the name, so that every shard gets
    /// its share of every material.
    pub fn has(&self, name: &str, i: usize) -> bool {
        let start = name.bytes().fold(0u64, |h, b| h.wrapping_mul(31).wrapping_add(u64::from(b)));
        (start.wrapping_add(i as u64) % u64::from(self.count)) as u32 == self.index - 1
    }
}

/// Exactly which variants to build, by material name: keys in canonical or partial form
/// (`curve=sin,control=custom`; unnamed static features take their defaults). Set as
/// [`crate::Options::selection`] by `weft build --variants-from USAGE.json` and by one-variant
/// compiles on demand; a material without an entry gets no variant.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// Material name -> variant keys in text form (`feature=value,...`).
    pub keys: std::collections::BTreeMap<String, Vec<String>>,
}

impl Selection {
    /// The variants a usage record lists (see `weft_interface::Usage`).
    pub fn from_usage(usage: &weft_interface::Usage) -> Selection {
        let mut keys: std::collections::BTreeMap<String, Vec<String>> = Default::default();
        for v in &usage.variants {
            keys.entry(v.material.clone()).or_default().push(v.key.clone());
        }
        Selection { keys }
    }

    /// One variant of one material.
    pub fn one(material: &str, key: &str) -> Selection {
        Selection { keys: [(material.to_string(), vec![key.to_string()])].into_iter().collect() }
    }
}

/// The keys `texts` name for `m`, sorted and without repeats, and one line for each text
/// that names a variant the material no longer has (an unknown feature or value, a dynamic
/// feature, a combination its constraints forbid). A text that is not a key at all is an
/// error.
pub fn resolve(m: &Material, texts: &[String]) -> Result<(Vec<VariantKey>, Vec<String>), Diagnostic> {
    let mut keys = Vec::new();
    let mut gone = Vec::new();
    for text in texts {
        let t = text.trim();
        if weft_interface::key::parse(t).is_err() {
            return Err(Diagnostic::error(
                Code::NotAVariantKey,
                format!("`{text}` is not a variant key of `{}`", m.name),
            )
            .note("a key is `default` or `feature=value` pairs separated by commas, e.g. `curve=sin,control=custom`"));
        }
        match parse_key(m, t) {
            Ok(k) => keys.push(k),
            Err(why) => gone.push(format!("{}: variant `{t}` no longer exists ({why}); skipped", m.name)),
        }
    }
    keys.sort();
    keys.dedup();
    Ok((keys, gone))
}

/// Parses a full or partial key (`curve=sin,control=custom`); unnamed features take their default.
pub fn parse_key(m: &Material, text: &str) -> Result<VariantKey, String> {
    let mut key = default_key(m);
    let pairs = weft_interface::key::parse(text).map_err(|e| match e {
        weft_interface::KeyError::NotPair(part) => format!("`{part}` is not NAME=VALUE"),
        other => format!("{other:?}"),
    })?;
    for (name, value) in pairs {
        let fi = m.feature(name).ok_or_else(|| {
            let known: Vec<&str> = m.features.iter().map(|f| f.name.as_str()).collect();
            format!("unknown feature `{name}` (features: {})", known.join(", "))
        })?;
        let feat = &m.features[fi];
        let vi = feat
            .value_index(value)
            .ok_or_else(|| format!("feature `{name}` has no value `{value}` (values: {})", feat.values.join(", ")))?;
        match key.values.iter_mut().find(|(f, _)| *f == fi) {
            Some(slot) => slot.1 = vi,
            None => return Err(format!("feature `{name}` is dynamic; it is chosen at run time, not by variant")),
        }
    }
    if let Some(why) = violation(m, &key) {
        return Err(format!("variant `{}` is not allowed: {why}", key.display(m)));
    }
    Ok(key)
}
