//! Finding and reading the MJCF file and the files it includes: path resolution, a size cap
//! checked before anything is read, include cycles and depth, and the `include_bytes!` that
//! makes Cargo rebuild when any of the files changes.

use super::desc::{Diag, Pos};
use super::text::{options, xml_error};
use proc_macro2::TokenStream;
use quote::quote;
use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Files larger than this are rejected unread.
pub const MAX_MJCF_BYTES: u64 = 16 * 1024 * 1024;

/// Includes nest at most this deep.
const MAX_DEPTH: usize = 16;

/// At most this many files are read for one model.
const MAX_FILES: usize = 256;

/// The main file and every file it includes, with their texts.
#[derive(Default)]
pub struct Files {
    /// As messages name them: the main file as the attribute writes it, an included file as
    /// its `file` attribute joined to the directory of the including file's name.
    pub written: Vec<String>,
    pub resolved: Vec<PathBuf>,
    pub texts: Vec<String>,
    /// `(file, byte offset of the <include> element)` → the included file.
    pub includes: BTreeMap<(usize, usize), usize>,
}

/// The `mjcf = "..."` path resolved against `base_dir` (the crate's manifest directory).
pub fn resolve(written: &str, base_dir: Option<&Path>) -> PathBuf {
    let written = PathBuf::from(written);
    if written.is_absolute() {
        return written;
    }
    match base_dir {
        Some(base) => base.join(written),
        None => std::env::current_dir()
            .map(|d| d.join(&written))
            .unwrap_or(written),
    }
}

/// `include_bytes!` of every existing file read, so that Cargo tracks them.
pub fn tracking(paths: &[PathBuf]) -> TokenStream {
    let mut out = TokenStream::new();
    for path in paths.iter().filter(|p| p.is_absolute() && p.is_file()) {
        if let Some(s) = path.to_str() {
            out.extend(quote!(
                const _: &[u8] = ::core::include_bytes!(#s);
            ));
        }
    }
    out
}

/// Reads the main file and, recursively, the files it includes (see [`include_path`]). `files.resolved` lists every file tried, also after an error, for tracking.
pub fn load(written: &str, resolved: PathBuf, files: &mut Files) -> Result<(), Vec<String>> {
    let main = read(&resolved, written, MAIN_HINT).map_err(|e| vec![e])?;
    files.written.push(written.to_string());
    files.resolved.push(resolved);
    files.texts.push(main);
    let mut diag = Diag::new(Vec::new());
    scan(files, 0, &mut vec![0], &mut diag);
    if diag.errors.is_empty() {
        Ok(())
    } else {
        Err(diag.errors)
    }
}

/// Finds the `<include>` elements of file `index` and reads their files; `chain` is the
/// path of includes that led here (for cycles).
fn scan(files: &mut Files, index: usize, chain: &mut Vec<usize>, diag: &mut Diag) {
    diag.files = files.written.clone();
    let text = files.texts[index].clone();
    let doc = match roxmltree::Document::parse_with_options(&text, options()) {
        Ok(doc) => doc,
        Err(e) => {
            xml_error(&text, &e, index, diag);
            return;
        }
    };
    let at = |node: roxmltree::Node| {
        let p = doc.text_pos_at(node.range().start);
        Pos {
            file: index,
            row: p.row,
            col: p.col,
        }
    };
    for node in doc.descendants().filter(|n| n.has_tag_name("include")) {
        let Some(name) = node.attribute("file") else {
            diag.error(at(node), "<include> is missing the required attribute `file`: write <include file=\"other.xml\"/>");
            continue;
        };
        let (path, shown) = include_path(files, index, name);
        if let Some(&seen) = chain.iter().find(|&&i| files.resolved[i] == path) {
            let m = format!("<include file=\"{name}\"> includes `{}` again, which is already being included: remove the include cycle", files.written[seen]);
            diag.error(at(node), m);
            continue;
        }
        if chain.len() >= MAX_DEPTH || files.texts.len() >= MAX_FILES {
            diag.error(at(node), format!("includes nest too deep or too many files are included (at most {MAX_DEPTH} levels, {MAX_FILES} files)"));
            continue;
        }
        let text = match read(&path, name, "") {
            Ok(t) => t,
            Err(e) => {
                diag.error(at(node), format!("<include file=\"{name}\">: {e}; an include is looked for in the main file's directory, then in the including file's"));
                // Tracked all the same (creating the file must rebuild), but never walked.
                files.resolved.push(path);
                files.written.push(shown);
                files.texts.push(String::new());
                continue;
            }
        };
        let included = files.texts.len();
        files.resolved.push(path);
        files.written.push(shown);
        files.texts.push(text);
        files.includes.insert((index, node.range().start), included);
        chain.push(included);
        scan(files, included, chain, diag);
        chain.pop();
        diag.files = files.written.clone();
    }
}

/// Where `<include file="name">` of file `index` is, and how messages name it. MuJoCo 3
/// looks in the main file's directory first, then in the including file's (the same for
/// the main file's own includes).
fn include_path(files: &Files, index: usize, name: &str) -> (PathBuf, String) {
    let candidate = |i: usize| {
        let dir = files.resolved[i].parent().map(Path::to_path_buf);
        let shown = Path::new(&files.written[i])
            .parent()
            .map_or_else(|| PathBuf::from(name), |d| d.join(name));
        (resolve(name, dir.as_deref()), shown.display().to_string())
    };
    let main = candidate(0);
    if index == 0 || main.0.is_file() {
        return main;
    }
    let own = candidate(index);
    if own.0.is_file() {
        own
    } else {
        main
    }
}

/// Where a relative main file is looked for.
const MAIN_HINT: &str =
    " (a relative `mjcf` path is resolved against the directory of the crate's Cargo.toml)";

/// The text of one file, or a message naming it and what to do (`hint` for a relative
/// path that does not exist).
fn read(path: &Path, written: &str, hint: &str) -> Result<String, String> {
    let shown = path.display();
    let meta = std::fs::metadata(path).map_err(|e| {
        let hint = if Path::new(written).is_absolute() {
            ""
        } else {
            hint
        };
        format!("cannot read the MJCF file `{shown}`: {e}{hint}")
    })?;
    if !meta.is_file() {
        return Err(format!(
            "`{shown}` is not a regular file; `mjcf = \"...\"` names a MuJoCo XML file"
        ));
    }
    let too_large = |n: u64| {
        format!(
            "the MJCF file `{shown}` is too large ({n} bytes; at most {MAX_MJCF_BYTES} are read)"
        )
    };
    if meta.len() > MAX_MJCF_BYTES {
        return Err(too_large(meta.len()));
    }
    let file = std::fs::File::open(path)
        .map_err(|e| format!("cannot open the MJCF file `{shown}`: {e}"))?;
    let mut bytes = Vec::new();
    // The cap holds even if the file grows between the check and the read.
    file.take(MAX_MJCF_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read the MJCF file `{shown}`: {e}"))?;
    if bytes.len() as u64 > MAX_MJCF_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    text(bytes).map_err(|e| format!("{written}:{e}"))
}

/// UTF-8 text (a byte-order mark dropped), or `line:col: message` at the first invalid byte.
fn text(bytes: Vec<u8>) -> Result<String, String> {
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
                "{line}:{col}: the file is not UTF-8 text (invalid byte at offset {at}): save it as UTF-8"
            ))
        }
    }
}
