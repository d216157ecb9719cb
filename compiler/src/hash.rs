//! SHA-256 as weft uses it: content-addressed file names, fingerprints of what outputs
//! depend on, shard ids. A leaf module: it depends on nothing else in the crate.

use sha2::{Digest, Sha256};

/// The lowercase hex SHA-256 of `bytes` (64 digits).
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// SHA-256 over a sequence of fields, each length-prefixed so that no two different
/// sequences hash alike (`["ab", "c"]` is not `["a", "bc"]`).
#[derive(Default)]
pub struct Fields(Sha256);

impl Fields {
    pub fn field(&mut self, bytes: &[u8]) {
        self.0.update((bytes.len() as u64).to_le_bytes());
        self.0.update(bytes);
    }

    /// The lowercase hex digest.
    pub fn finish(self) -> String {
        hex(&self.0.finalize())
    }
}

fn hex(digest: &[u8]) -> String {
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_digests_and_length_prefixed_fields() {
        assert_eq!(sha256_hex(b"abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        let digest = |parts: &[&str]| {
            let mut f = Fields::default();
            parts.iter().for_each(|p| f.field(p.as_bytes()));
            f.finish()
        };
        assert_ne!(digest(&["ab", "c"]), digest(&["a", "bc"]));
        assert_eq!(digest(&["ab", "c"]).len(), 64);
    }
}
