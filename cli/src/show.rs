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

pub fn run(args: ShowArgs) -> Result<(), Failure> {
    let files = weft_compiler::builtin_files();
    let mut out = std::io::stdout();
    let Some(asked) = args.name else {
        let mut list = String::new();
        for (name, text) in &files {
            let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
            let summary = first.trim_start_matches(['#', '/', ' ']);
            list.push_str(&format!("{name:<16} {summary}\n"));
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
