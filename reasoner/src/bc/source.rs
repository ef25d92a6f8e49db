//! Source files of a BC description, positions in them, and the errors that name those
//! positions as `file:line:column`.

use std::fmt;

/// A span of text in one of the files of a description: byte offsets `start..end`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    pub file: u32,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: u32, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }
}

/// The text of every file read for a description, so spans can be shown as
/// `file:line:column`.
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

#[derive(Debug, Clone)]
struct SourceFile {
    name: String,
    text: String,
    line_starts: Vec<usize>,
}

impl SourceMap {
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) -> u32 {
        let text = text.into();
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        self.files.push(SourceFile {
            name: name.into(),
            text,
            line_starts,
        });
        (self.files.len() - 1) as u32
    }

    pub fn text(&self, file: u32) -> &str {
        &self.files[file as usize].text
    }

    pub fn name(&self, file: u32) -> &str {
        &self.files[file as usize].name
    }

    pub fn find(&self, name: &str) -> Option<u32> {
        self.files
            .iter()
            .position(|f| f.name == name)
            .map(|i| i as u32)
    }

    /// The 1-based line and column (in characters) of a byte offset.
    pub fn line_column(&self, file: u32, offset: u32) -> (usize, usize) {
        let f = &self.files[file as usize];
        let offset = (offset as usize).min(f.text.len());
        let line = f.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = f.line_starts[line];
        let column = f.text[start..offset].chars().count() + 1;
        (line + 1, column)
    }

    pub fn locate(&self, span: Span) -> Location {
        let (line, column) = self.line_column(span.file, span.start);
        Location {
            file: self.name(span.file).to_string(),
            line,
            column,
        }
    }

    /// The source text a span covers.
    pub fn snippet(&self, span: Span) -> &str {
        let text = self.text(span.file);
        let end = (span.end as usize).min(text.len());
        let start = (span.start as usize).min(end);
        &text[start..end]
    }
}

/// A position shown to people: `file:line:column`, both from 1; or a file as a whole
/// (line and column 0, shown as `file` alone: the file itself could not be read, and no
/// place in it is to blame).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    pub file: String,
    pub line: usize,
    pub column: usize,
}

impl Location {
    /// The file `file` as a whole.
    pub fn whole(file: impl Into<String>) -> Location {
        Location {
            file: file.into(),
            line: 0,
            column: 0,
        }
    }

    /// Whether this names a file as a whole rather than a place in it.
    pub fn is_whole_file(&self) -> bool {
        self.line == 0
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_whole_file() {
            return write!(f, "{}", self.file);
        }
        write!(f, "{}:{}:{}", self.file, self.line, self.column)
    }
}

/// What is wrong with a BC description, and where.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BcError {
    /// A file could not be read (the main file, or one named by `:- include`): `at` is
    /// the include that names it, or the file as a whole.
    #[error("{at}: cannot read {path}: {message}")]
    Io {
        at: Location,
        path: String,
        message: String,
    },
    /// A file is not UTF-8 text: `at` is its first byte that starts no character, also
    /// given as a byte offset from the start of the file.
    #[error("{at}: not UTF-8 text: byte {byte} of the file (0x{value:02x}) starts no character")]
    Encoding {
        at: Location,
        byte: usize,
        value: u8,
    },
    /// The text does not follow the grammar: `expected` says what would have fit.
    #[error("{at}: {expected}")]
    Syntax { at: Location, expected: String },
    /// The text is well formed but does not make sense: an unknown or twice-declared
    /// name, a variable without a sort, a law of the wrong shape.
    #[error("{at}: {message}")]
    Semantic { at: Location, message: String },
}

impl BcError {
    pub fn location(&self) -> &Location {
        match self {
            BcError::Io { at, .. }
            | BcError::Encoding { at, .. }
            | BcError::Syntax { at, .. }
            | BcError::Semantic { at, .. } => at,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_columns_count_from_one() {
        let mut map = SourceMap::default();
        let f = map.add("a.bc", "ab\ncdé\n\nx");
        assert_eq!(map.line_column(f, 0), (1, 1));
        assert_eq!(map.line_column(f, 3), (2, 1));
        assert_eq!(map.line_column(f, 7), (2, 4));
        assert_eq!(map.line_column(f, 9), (4, 1));
        assert_eq!(map.locate(Span::new(f, 4, 5)).to_string(), "a.bc:2:2");
    }
}
