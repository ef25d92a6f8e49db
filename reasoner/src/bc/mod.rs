//! Action language BC, as Cplus2ASP's BC mode writes it: reading files (with
//! `:- include`), and checking them into a [`Description`].
//!
//! ```
//! use steward_reasoner::bc;
//! let d = bc::parse_str(
//!     ":- sorts block. :- objects a, b :: block.\n\
//!      :- constants clear(block) :: inertialFluent; take(block) :: action.\n\
//!      :- variables B :: block.\n\
//!      take(B) causes ~clear(B).",
//!     "blocks.bc",
//! ).unwrap();
//! assert_eq!(d.laws.len(), 1);
//! ```

pub mod ast;
pub(crate) mod check;
pub(crate) mod macros;
pub mod model;
pub mod source;
pub(crate) mod syntax;

pub use check::suggest;
pub use model::{Builtin, ConstKind, Constant, Description, Holds, Law, Lit, Query, Sort};
pub use source::{BcError, Location, SourceMap, Span};

use std::path::{Path, PathBuf};

/// Reads a BC file and the files it includes, and checks them.
pub fn load(path: &Path) -> Result<Description, BcError> {
    let mut sources = SourceMap::default();
    let mut items = Vec::new();
    let mut stack = Vec::new();
    read_file(path, None, &mut sources, &mut items, &mut stack)?;
    check::check(items, sources)
}

/// Reads a BC file and the files it includes (relative to it), then `texts` after it,
/// and checks them all as one description: laws of one's own and a home's
/// declarations, say.
pub fn load_with(path: &Path, texts: &[(&str, &str)]) -> Result<Description, BcError> {
    let mut sources = SourceMap::default();
    let mut items = Vec::new();
    let mut stack = Vec::new();
    read_file(path, None, &mut sources, &mut items, &mut stack)?;
    for (name, text) in texts {
        let file = sources.add(*name, *text);
        parse_into(file, Path::new("."), &mut sources, &mut items, &mut stack)?;
    }
    check::check(items, sources)
}

/// Checks BC text given in memory; `name` names it in errors. `:- include` is resolved
/// against the current directory.
pub fn parse_str(text: &str, name: &str) -> Result<Description, BcError> {
    parse_sources(&[(name, text)])
}

/// Checks several BC texts as one description, in order (the serve-drink laws and the
/// declarations of a home, say).
pub fn parse_sources(texts: &[(&str, &str)]) -> Result<Description, BcError> {
    let mut sources = SourceMap::default();
    let mut items = Vec::new();
    let mut stack = Vec::new();
    for (name, text) in texts {
        let file = sources.add(*name, *text);
        parse_into(file, Path::new("."), &mut sources, &mut items, &mut stack)?;
    }
    check::check(items, sources)
}

fn read_file(
    path: &Path,
    from: Option<Span>,
    sources: &mut SourceMap,
    items: &mut Vec<ast::Item>,
    stack: &mut Vec<PathBuf>,
) -> Result<(), BcError> {
    let io_error = |sources: &SourceMap, message: String| match from {
        Some(span) => BcError::Io {
            at: sources.locate(span),
            path: path.display().to_string(),
            message,
        },
        None => BcError::Io {
            at: Location::whole(path.display().to_string()),
            path: path.display().to_string(),
            message,
        },
    };
    let canonical = path
        .canonicalize()
        .map_err(|e| io_error(sources, e.to_string()))?;
    if stack.contains(&canonical) {
        return Err(io_error(sources, "it includes itself".into()));
    }
    // An include of a device (`/dev/zero`) would be read for ever; the file given
    // itself may be a pipe (`steward compile /dev/stdin`).
    if from.is_some() && !canonical.is_file() {
        return Err(io_error(sources, "it is not a file".into()));
    }
    let bytes = std::fs::read(path).map_err(|e| io_error(sources, e.to_string()))?;
    let text = String::from_utf8(bytes).map_err(|e| not_text(path, &e))?;
    let file = sources.add(path.display().to_string(), text);
    stack.push(canonical);
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse_into(file, &dir, sources, items, stack)?;
    stack.pop();
    Ok(())
}

/// The error of a file that is not UTF-8 text, at its first byte that starts no
/// character (`read_to_string` says only "stream did not contain valid UTF-8").
fn not_text(path: &Path, e: &std::string::FromUtf8Error) -> BcError {
    let bytes = e.as_bytes();
    let byte = e.utf8_error().valid_up_to();
    let mut place = SourceMap::default();
    let valid = String::from_utf8_lossy(&bytes[..byte]).into_owned();
    let file = place.add(path.display().to_string(), valid);
    BcError::Encoding {
        at: place.locate(Span::new(file, byte, byte)),
        byte,
        value: bytes[byte],
    }
}

fn parse_into(
    file: u32,
    dir: &Path,
    sources: &mut SourceMap,
    items: &mut Vec<ast::Item>,
    stack: &mut Vec<PathBuf>,
) -> Result<(), BcError> {
    let parsed = syntax::parse_file(sources.text(file), file).map_err(|(offset, expected)| {
        BcError::Syntax {
            at: sources.locate(Span::new(file, offset, offset)),
            expected,
        }
    })?;
    for item in parsed {
        if let ast::Item::Include(files) = &item {
            for f in files {
                let mut p = PathBuf::from(&f.text);
                if p.is_relative() {
                    p = dir.join(p);
                }
                // Cplus2ASP lets an include leave out the extension.
                if !p.exists() && p.extension().is_none() {
                    p.set_extension("bc");
                }
                read_file(&p, Some(f.span), sources, items, stack)?;
            }
        } else {
            items.push(item);
        }
    }
    Ok(())
}
