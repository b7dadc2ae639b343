//! Finding and reading the URDF file: path resolution against the crate's manifest
//! directory, a size cap checked before anything is read into memory, and the
//! `include_bytes!` that makes Cargo rebuild when the file changes.

use proc_macro2::TokenStream;
use quote::quote;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Files larger than this are rejected unread (a URDF without meshes is a few hundred KiB).
pub const MAX_URDF_BYTES: u64 = 16 * 1024 * 1024;

/// The `urdf = "..."` path resolved: relative paths are relative to `base_dir` (the
/// `CARGO_MANIFEST_DIR` of the crate being compiled), or to the working directory without it.
pub fn resolve(written: &str, base_dir: Option<&Path>) -> PathBuf {
    let written = PathBuf::from(written);
    if written.is_absolute() {
        written
    } else {
        match base_dir {
            Some(base) => base.join(written),
            None => std::env::current_dir()
                .map(|d| d.join(&written))
                .unwrap_or(written),
        }
    }
}

/// `const _: &[u8] = include_bytes!("<absolute path>");` for an existing file, so that Cargo
/// tracks it and rebuilds the crate when it changes; nothing otherwise.
pub fn tracking(path: &Path) -> TokenStream {
    if !(path.is_absolute() && path.is_file()) {
        return TokenStream::new();
    }
    match path.to_str() {
        Some(s) => quote!(
            const _: &[u8] = ::core::include_bytes!(#s);
        ),
        None => TokenStream::new(),
    }
}

/// The text of the file, or a message naming the resolved path and what to do.
pub fn read(path: &Path, written: &str) -> Result<String, String> {
    let shown = path.display();
    let relative_hint = if Path::new(written).is_absolute() {
        String::new()
    } else {
        " (a relative `urdf` path is resolved against the directory of the crate's Cargo.toml)"
            .to_string()
    };
    let meta = std::fs::metadata(path).map_err(|e| {
        let near = match e.kind() {
            std::io::ErrorKind::NotFound => nearby(path),
            _ => String::new(),
        };
        format!("cannot read the URDF file `{shown}`: {e}{relative_hint}{near}")
    })?;
    if !meta.is_file() {
        return Err(format!(
            "`{shown}` is not a regular file; `urdf = \"...\"` names a URDF (XML) file"
        ));
    }
    let too_large = |n: u64| {
        format!(
            "the URDF file `{shown}` is too large ({n} bytes; at most {MAX_URDF_BYTES} are read): a URDF without embedded meshes is much smaller"
        )
    };
    if meta.len() > MAX_URDF_BYTES {
        return Err(too_large(meta.len()));
    }
    let file = std::fs::File::open(path)
        .map_err(|e| format!("cannot open the URDF file `{shown}`: {e}"))?;
    let mut bytes = Vec::new();
    // The cap holds even if the file grows between the check and the read.
    file.take(MAX_URDF_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read the URDF file `{shown}`: {e}"))?;
    if bytes.len() as u64 > MAX_URDF_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    text(bytes).map_err(|e| format!("{written}:{e}"))
}

/// For a file that does not exist: the likely meant file of its directory, or that the
/// directory does not exist either.
fn nearby(path: &Path) -> String {
    let (Some(dir), Some(name)) = (path.parent(), path.file_name().and_then(|n| n.to_str())) else {
        return String::new();
    };
    if !dir.is_dir() {
        return format!("; the directory `{}` does not exist", dir.display());
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return String::new();
    };
    let names: Vec<String> = entries
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .collect();
    crate::ctxt::suggestion(name, names.iter().map(String::as_str))
}

/// UTF-8 text (a UTF-8 byte-order mark is dropped); otherwise `line:col: message` at the
/// first invalid byte.
pub fn text(bytes: Vec<u8>) -> Result<String, String> {
    match String::from_utf8(bytes) {
        Ok(mut s) => {
            if s.starts_with('\u{feff}') {
                s.drain(..'\u{feff}'.len_utf8());
            }
            Ok(s)
        }
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let valid = String::from_utf8_lossy(&e.as_bytes()[..at]).into_owned();
            let line = valid.matches('\n').count() + 1;
            let col = valid.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            Err(format!(
                "{line}:{col}: the file is not UTF-8 text (invalid byte at offset {at}): save the URDF as UTF-8"
            ))
        }
    }
}
