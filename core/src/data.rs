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
    /// The file could not be read (missing, unreadable, not UTF-8).
    #[error("{file}: {message}")]
    Io { file: String, message: String },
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

/// The text of the file at `path`, and its name for errors.
pub fn read(path: &Path) -> Result<(String, String), DataError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| DataError::io(&file, &e))?;
    Ok((text, file))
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
