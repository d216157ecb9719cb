//! Fingerprints the compiler's own sources (`src/`, `stdlib/`) into `WEFT_COMPILER_FINGERPRINT`,
//! so incremental builds never reuse outputs made by a different compiler.

use std::path::Path;

/// FNV-1a, 64 bit: no dependency, stable across platforms and Rust versions.
fn fnv(hash: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *hash ^= u64::from(*b);
        *hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
}

fn walk(dir: &Path, rel: &str, out: &mut Vec<(String, std::path::PathBuf)>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for e in rd.flatten() {
        let p = e.path();
        let name = format!("{rel}/{}", e.file_name().to_string_lossy());
        if p.is_dir() {
            walk(&p, &name, out);
        } else {
            out.push((name, p));
        }
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for d in ["src", "stdlib"] {
        println!("cargo::rerun-if-changed={d}");
        walk(&root.join(d), d, &mut files);
    }
    files.sort();
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    fnv(&mut hash, env!("CARGO_PKG_VERSION").as_bytes());
    for (name, path) in files {
        fnv(&mut hash, name.as_bytes());
        // Line endings do not change what the compiler does.
        let text = std::fs::read(&path).unwrap_or_default();
        let text: Vec<u8> = text.into_iter().filter(|&b| b != b'\r').collect();
        fnv(&mut hash, &text);
    }
    println!("cargo::rustc-env=WEFT_COMPILER_FINGERPRINT={hash:016x}");
}
