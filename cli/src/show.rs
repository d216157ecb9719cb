//! `weft show NAME`: print a file weft ships (`weft:standard`, `weft:prelude`, a `weft:`
//! shading module), the files diagnostics point into; `weft show` alone lists them.

use crate::{usage, Failure};
use std::io::Write;

#[derive(clap::Args)]
pub struct ShowArgs {
    /// A shipped file: `weft:standard`, `weft:prelude` or a module such as `weft:sheen`
    /// (`weft:` may be left out); `interchange` for the glTF fields and OpenPBR inputs a
    /// material's `[[gltf]]` and `[[openpbr]]` rows may name. Without it, the list of
    /// shipped files.
    pub name: Option<String>,
}

/// The first sentence of a file's leading comment (its lines joined), at most about 90
/// characters: cut at a word with `...` where it runs longer.
fn summary(text: &str) -> String {
    let comment: Vec<&str> = text
        .lines()
        .skip_while(|l| l.trim().is_empty())
        .take_while(|l| l.trim_start().starts_with('#') || l.trim_start().starts_with("//"))
        .map(|l| l.trim_start().trim_start_matches(['#', '/']).trim())
        .collect();
    let joined = comment.join(" ");
    // A sentence ends at ". " before a capital, not after an abbreviation (`et al. 2025`).
    let end = joined.match_indices(". ").map(|(i, _)| i).find(|&i| {
        let next = joined[i + 2..].chars().next().is_some_and(char::is_uppercase);
        next && !["al", "e.g", "i.e", "cf"].iter().any(|a| joined[..i].ends_with(a))
    });
    let sentence = end.map_or(joined.as_str(), |end| &joined[..=end]);
    let sentence = sentence.trim_end_matches(['.', ':']);
    const MAX: usize = 90;
    if sentence.chars().count() <= MAX {
        return sentence.to_string();
    }
    let cut: String = sentence.chars().take(MAX).collect();
    format!("{}...", cut.rsplit_once(' ').map_or(cut.as_str(), |(head, _)| head).trim_end_matches([',', ';', ' ']))
}

pub fn run(args: ShowArgs) -> Result<(), Failure> {
    let files = weft_compiler::builtin_files();
    let mut out = std::io::stdout();
    let Some(asked) = args.name else {
        let mut list = String::new();
        for (name, text) in &files {
            list.push_str(&format!("{name:<16} {}\n", summary(text)));
        }
        list.push_str(&format!(
            "{:<16} {}\n",
            "interchange", "the glTF fields and OpenPBR inputs interchange rows may name"
        ));
        return out.write_all(list.as_bytes()).map_err(|e| usage(format!("cannot write to stdout: {e}")));
    };
    if asked == "interchange" {
        let text = weft_interface::interchange::catalogue_markdown();
        return out.write_all(text.as_bytes()).map_err(|e| usage(format!("cannot write to stdout: {e}")));
    }
    let name = if asked.starts_with("weft:") { asked.clone() } else { format!("weft:{asked}") };
    match files.iter().find(|(n, _)| *n == name) {
        Some((_, text)) => out.write_all(text.as_bytes()).map_err(|e| usage(format!("cannot write to stdout: {e}"))),
        None => {
            let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
            let mut message = format!("weft ships no file `{asked}`; it ships {}", names.join(", "));
            if let Some(k) = weft_compiler::diag::did_you_mean(&name, names.iter().copied()) {
                message.push_str(&format!("\nhelp: did you mean `{k}`?"));
            }
            Err(usage(message))
        }
    }
}
