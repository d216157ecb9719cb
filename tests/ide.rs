//! `tests/ide/*.toml`: the language server's queries, one fixture each, in rust-analyzer's
//! style. A fixture is a material document whose first line names the query
//! (`# query: hover`, `definition`, `completion` or `symbols`) and holds `$0` where the
//! cursor is (symbols need none). What the query answers, rendered as text, must equal
//! `NAME.expected` beside it; a missing `.expected` fails. `WEFT_BLESS=1 cargo test -p
//! weft-tests --test ide` rewrites them after a reviewed change.

use libtest_mimic::{Arguments, Failed, Trial};
use std::path::{Path, PathBuf};
use weft_compiler::ide::{analyze, completions, Analysis, Symbol};

const CURSOR: &str = "$0";

/// A fixture's query, its document without the marker, and the cursor's byte offset.
fn parse(text: &str) -> Result<(String, String, Option<usize>), String> {
    let first = text.lines().next().unwrap_or("");
    let query = first.strip_prefix("# query: ").ok_or("the first line must be `# query: NAME`")?.trim().to_string();
    let cursor = text.find(CURSOR);
    Ok((query, text.replacen(CURSOR, "", 1), cursor))
}

/// `file:line:col` of a byte range's start, and the text it covers.
fn place(a: &Analysis, file: weft_compiler::diag::FileId, range: std::ops::Range<usize>) -> String {
    let (line, col) = a.sources.line_col_at(file, range.start);
    let name = Path::new(a.sources.name(file)).file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let text = a.sources.text(file).get(range).unwrap_or("");
    format!("{name}:{line}:{col} `{}`", text.lines().next().unwrap_or(""))
}

fn symbols(out: &mut String, a: &Analysis, s: &Symbol, depth: usize) {
    let (line, col) = a.sources.line_col_at(a.file, s.selection.start);
    out.push_str(&format!("{}{:?} {} [{}] {line}:{col}\n", "  ".repeat(depth), s.kind, s.name, s.detail));
    for c in &s.children {
        symbols(out, a, c, depth + 1);
    }
}

/// The query's answer as text.
fn answer(path: &Path, text: &str) -> Result<String, String> {
    let (query, doc, cursor) = parse(text)?;
    let a = analyze(path, &doc, false);
    let at = || cursor.ok_or(format!("`{query}` needs a `{CURSOR}` cursor"));
    Ok(match query.as_str() {
        "hover" => match a.hover(at()?) {
            Some(h) => format!("{}\n---\n{}\n", place(&a, a.file, h.range), h.markdown.trim_end()),
            None => "no hover\n".to_string(),
        },
        "definition" => match a.definition(at()?) {
            Some(p) => format!("{}\n", place(&a, p.file, p.range)),
            None => "no definition\n".to_string(),
        },
        "completion" => {
            let items = completions(&a, &doc, at()?);
            items.iter().map(|c| format!("{:?} {} [{}]\n", c.kind, c.label, c.detail)).collect()
        }
        "symbols" => {
            let mut out = String::new();
            for s in a.symbols() {
                symbols(&mut out, &a, &s, 0);
            }
            out
        }
        other => return Err(format!("unknown query `{other}`")),
    })
}

fn run(path: &Path) -> Result<(), Failed> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let got = answer(path, &text)?;
    let expected = path.with_extension("expected");
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(&expected, &got).map_err(|e| format!("{}: {e}", expected.display()))?;
        return Ok(());
    }
    let want = std::fs::read_to_string(&expected)
        .map_err(|e| format!("{}: {e} (bless with WEFT_BLESS=1)", expected.display()))?;
    if got != want {
        return Err(format!("{}:\n--- expected\n{want}\n--- got\n{got}", path.display()).into());
    }
    Ok(())
}

fn main() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ide");
    let mut fixtures: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/ide")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    fixtures.sort();
    let mut trials: Vec<Trial> = fixtures
        .into_iter()
        .map(|p| {
            let name = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            Trial::test(name, move || run(&p))
        })
        .collect();
    // Every query has fixtures, so a query cannot lose its tests silently.
    trials.push(Trial::test("every_query_has_a_fixture", move || {
        let texts: Vec<String> = std::fs::read_dir(&dir)
            .map_err(|e| e.to_string())?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .filter_map(|p| std::fs::read_to_string(p).ok())
            .collect();
        for q in ["hover", "definition", "completion", "symbols"] {
            if !texts.iter().any(|t| t.starts_with(&format!("# query: {q}\n"))) {
                return Err(format!("no fixture for `{q}`").into());
            }
        }
        Ok(())
    }));
    libtest_mimic::run(&Arguments::from_args(), trials).exit();
}
