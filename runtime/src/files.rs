//! Reading and writing the runtime's files safely: every read is bounded and refuses
//! anything but a regular file (a FIFO would block forever, `/dev/zero` never ends), and a
//! write never replaces something that is not a regular file.

use crate::error::{Error, Result};
use std::io::Read;
use std::path::Path;

/// The largest PNG file the runtime reads (bytes).
pub const MAX_PNG_BYTES: u64 = 256 << 20;
/// The largest glTF file, or glTF buffer file, the runtime reads (bytes).
pub const MAX_GLTF_BYTES: u64 = 1 << 30;
/// The largest manifest or shader file the runtime reads (bytes).
pub const MAX_LIBRARY_FILE_BYTES: u64 = 256 << 20;

/// Why `path` is not a regular file (or a link to one), looked at without opening it;
/// `None` when it is one, or does not exist (the open then reports that).
pub fn not_regular(path: &Path) -> Option<&'static str> {
    let link = std::fs::symlink_metadata(path).ok()?.file_type().is_symlink();
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(_) if link => return Some("a dangling or looping symbolic link"),
        Err(_) => return None,
    };
    let t = meta.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return Some("a FIFO");
        }
        if t.is_char_device() || t.is_block_device() {
            return Some("a device");
        }
    }
    Some("not a regular file")
}

/// The bytes of the regular file `path`, at most `limit` of them; larger files, and
/// anything that is not a regular file, are an [`Error::Limit`] or [`Error::Io`].
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>> {
    let io = |e: std::io::Error| Error::Io { path: path.to_path_buf(), source: e };
    if let Some(kind) = not_regular(path) {
        return Err(Error::Io {
            path: path.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, format!("it is {kind}, not a regular file")),
        });
    }
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(Error::Limit(format!(
            "`{}` is larger than {limit} bytes, the limit for this kind of file",
            path.display()
        )));
    }
    Ok(bytes)
}

/// Refuses to write over `path` unless it is missing or a regular file: writing goes
/// through a temporary file and a rename, which would replace a device node, a FIFO or a
/// symbolic link with a regular file.
pub fn check_writable(path: &Path) -> Result<()> {
    let Ok(meta) = std::fs::symlink_metadata(path) else { return Ok(()) };
    let kind = if meta.file_type().is_symlink() {
        "a symbolic link (give the path it points to)"
    } else if meta.is_file() {
        return Ok(());
    } else if meta.is_dir() {
        "a directory"
    } else {
        "not a regular file (a device, FIFO or socket)"
    };
    Err(Error::Write {
        path: path.to_path_buf(),
        message: format!("refusing to replace it: it is {kind}; weft writes images to regular files only"),
    })
}

/// Writes `bytes` to `path` through a temporary file beside it and a rename, so `path` is
/// either its old content or all of the new; refuses what [`check_writable`] refuses.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    check_writable(path)?;
    let io = |e: std::io::Error| Error::Write { path: path.to_path_buf(), message: e.to_string() };
    let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    if let Err(e) = std::fs::write(&tmp, bytes) {
        let _ = std::fs::remove_file(&tmp);
        return Err(io(e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })
}

/// SHA-256 of `bytes`, lower-case hex (what manifests record for each file).
pub fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}
