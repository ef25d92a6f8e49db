//! The one error of every JSON data file steward reads (arenas, worlds, the bridge's
//! configuration, the simulator's fault rates and schedules, the memory, the eval
//! profile), and the steps every reader shares: read the file, read its version first,
//! read its shape with the line and column of what is wrong.

use serde::de::DeserializeOwned;
use std::path::Path;

/// What is wrong with a data file. Every variant names the file; a syntax error says
/// where in the text (line and column, both from 1, the column in characters), an
/// invalid value where in the document (a path such as `locations[3].room`).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DataError {
    /// The file could not be read (missing, unreadable).
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    /// The file is there but is not UTF-8 text: where its first byte that starts no
    /// character is, as a line and column (both from 1, the column in characters) and
    /// as a byte offset from the start of the file, and what that byte is.
    #[error(
        "{file}:{line}:{column}: not UTF-8 text: byte {byte} of the file (0x{value:02x}) starts no character"
    )]
    Encoding {
        file: String,
        line: usize,
        column: usize,
        byte: usize,
        value: u8,
    },
    /// Not JSON, or JSON of the wrong shape (a misspelt field, a string for a number);
    /// serde's message, without the position it appends.
    #[error("{file}:{line}:{column}: {message}")]
    Syntax {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// Another version of the format than this steward reads, none, or a file of
    /// another kind altogether.
    #[error("{file}: {message}")]
    Version { file: String, message: String },
    /// Well-formed JSON that cannot be used: a dangling reference, an id used twice, a
    /// value out of range. `at` is the path into the document.
    #[error("{file}: {at}: {message}")]
    Invalid {
        file: String,
        at: String,
        message: String,
    },
}

impl DataError {
    /// An error of reading `file`.
    pub fn io(file: &str, e: &std::io::Error) -> DataError {
        DataError::Io {
            file: file.to_string(),
            message: e.to_string(),
        }
    }

    /// serde's error `e` on `text`, placed as people count (see [`crate::json`]).
    pub fn syntax(text: &str, file: &str, e: &serde_json::Error) -> DataError {
        let (line, column, message) = crate::json::position(text, e);
        DataError::Syntax {
            file: file.to_string(),
            line,
            column,
            message,
        }
    }

    /// The error of bytes of `file` that are not UTF-8, placed at the first bad byte.
    pub fn encoding(file: &str, bytes: &[u8], e: &std::str::Utf8Error) -> DataError {
        let byte = e.valid_up_to();
        let (line, column) = text_position(&bytes[..byte]);
        DataError::Encoding {
            file: file.to_string(),
            line,
            column,
            byte,
            value: bytes.get(byte).copied().unwrap_or_default(),
        }
    }

    /// A value at `at` of `file` that cannot be used.
    pub fn invalid(file: &str, at: impl Into<String>, message: impl Into<String>) -> DataError {
        DataError::Invalid {
            file: file.to_string(),
            at: at.into(),
            message: message.into(),
        }
    }

    /// A file of another version or kind.
    pub fn version(file: &str, message: impl Into<String>) -> DataError {
        DataError::Version {
            file: file.to_string(),
            message: message.into(),
        }
    }

    /// The file the error is in.
    pub fn file(&self) -> &str {
        match self {
            DataError::Io { file, .. }
            | DataError::Encoding { file, .. }
            | DataError::Syntax { file, .. }
            | DataError::Version { file, .. }
            | DataError::Invalid { file, .. } => file,
        }
    }

    /// Whether the file is there but cannot be used (rather than out of reach): such a
    /// file may be kept aside, and a fresh one made.
    pub fn is_unusable(&self) -> bool {
        !matches!(self, DataError::Io { .. })
    }
}

/// The text of the file at `path`, and its name for errors. Bytes that are not UTF-8
/// are an [`DataError::Encoding`] at the first of them (`read_to_string` says only
/// "stream did not contain valid UTF-8").
pub fn read(path: &Path) -> Result<(String, String), DataError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| DataError::io(&file, &e))?;
    let text = String::from_utf8(bytes)
        .map_err(|e| DataError::encoding(&file, e.as_bytes(), &e.utf8_error()))?;
    Ok((text, file))
}

/// The line and column (both from 1, the column in characters) just past `valid`, the
/// UTF-8 text before some place of a file.
pub fn text_position(valid: &[u8]) -> (usize, usize) {
    let valid = std::str::from_utf8(valid).unwrap_or_default();
    let line_start = valid.rfind('\n').map_or(0, |n| n + 1);
    let line = valid.matches('\n').count() + 1;
    (line, valid[line_start..].chars().count() + 1)
}

/// The text as a `T`, with a syntax error placed in the text.
pub fn parse<T: DeserializeOwned>(text: &str, file: &str) -> Result<T, DataError> {
    serde_json::from_str(text).map_err(|e| DataError::syntax(text, file, &e))
}

/// The value of the field `key` of a JSON object's text, read before its shape so that
/// a file of another version gets a version error rather than a complaint about some
/// field. `None` when the text is not a JSON object or has no such field.
pub fn field(text: &str, key: &str) -> Option<serde_json::Value> {
    let value: serde_json::Value = serde_json::from_str(text).ok()?;
    value.get(key).cloned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_syntax_error_names_its_file_line_and_column() {
        let err = parse::<serde_json::Value>("{\n  \"a\": }", "x.json").unwrap_err();
        assert_eq!(err.to_string(), "x.json:2:8: expected value");
        assert!(err.is_unusable());
        assert_eq!(err.file(), "x.json");
    }

    #[test]
    fn a_missing_file_is_out_of_reach_not_unusable() {
        let err = read(Path::new("/nonexistent/steward.json")).unwrap_err();
        assert!(matches!(err, DataError::Io { .. }), "{err}");
        assert!(!err.is_unusable());
    }

    /// Guards the place of bytes that are not UTF-8: a home with one was refused with
    /// "stream did not contain valid UTF-8", without a line, a column or a byte.
    #[test]
    fn invalid_utf8_is_refused_at_its_line_column_and_byte() {
        let dir = tempfile::tempdir().expect("a directory");
        let path = dir.path().join("home.json");
        std::fs::write(&path, b"{\n  \"name\": \"k\xc3\xa9t\xffchen\"\n}").expect("written");
        let err = read(&path).unwrap_err();
        let file = path.display().to_string();
        assert_eq!(
            err,
            DataError::Encoding {
                file: file.clone(),
                line: 2,
                column: 15,
                byte: 17,
                value: 0xff,
            }
        );
        assert_eq!(
            err.to_string(),
            format!("{file}:2:15: not UTF-8 text: byte 17 of the file (0xff) starts no character")
        );
        assert!(err.is_unusable(), "the file is there, but cannot be used");
    }

    #[test]
    fn a_field_is_read_before_the_shape() {
        assert_eq!(
            field("{\"version\": 2, \"x\": [}", "version"),
            None,
            "not JSON: no field"
        );
        assert_eq!(
            field("{\"version\": 2, \"x\": 1}", "version"),
            Some(serde_json::json!(2))
        );
    }
}
