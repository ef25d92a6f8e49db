//! Reading the simulator's data files (fault rates, fault schedules): the errors, with
//! the line and column of a syntax error or the path to a bad value.

use serde::Deserialize;
use serde::de::DeserializeOwned;
use std::path::Path;

/// The version of the fault and schedule file formats this build reads.
pub const FILE_VERSION: u32 = 1;

/// What is wrong with a simulator data file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LoadError {
    /// The file could not be read.
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    /// Not JSON, or JSON of the wrong shape (a misspelt field, an unknown effect).
    #[error("{file}:{line}:{column}: {message}")]
    Syntax {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// Another version, or none.
    #[error("{file}: {message}")]
    Version { file: String, message: String },
    /// Well-formed, but naming what the home does not have, or a value out of range;
    /// `at` is the path into the document, as `rules[2].then[0].misname.kind`.
    #[error("{file}: {at}: {message}")]
    Invalid {
        file: String,
        at: String,
        message: String,
    },
}

/// Reads a file's text, with the file named in the error.
pub fn read(path: &Path) -> Result<(String, String), LoadError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| LoadError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    Ok((text, file))
}

/// Parses a versioned JSON document: the version first, so that another version gets a
/// version error rather than a complaint about some field, then the shape.
pub fn parse<T: DeserializeOwned>(text: &str, file: &str, what: &str) -> Result<T, LoadError> {
    #[derive(Deserialize)]
    struct VersionOnly {
        version: Option<serde_json::Value>,
    }
    if let Ok(v) = serde_json::from_str::<VersionOnly>(text) {
        match v.version {
            None => {
                return Err(LoadError::Version {
                    file: file.to_string(),
                    message: format!("a {what} starts with \"version\": {FILE_VERSION}"),
                });
            }
            Some(found) if found.as_u64() != Some(u64::from(FILE_VERSION)) => {
                return Err(LoadError::Version {
                    file: file.to_string(),
                    message: format!(
                        "{what} version {found}, but this steward reads version {FILE_VERSION}"
                    ),
                });
            }
            Some(_) => {}
        }
    }
    serde_json::from_str(text).map_err(|e| {
        let (line, column, message) = steward_reasoner::json::position(text, &e);
        LoadError::Syntax {
            file: file.to_string(),
            line,
            column,
            message,
        }
    })
}

/// A builder of [`LoadError::Invalid`] for one file.
pub struct Checker<'a> {
    pub file: &'a str,
}

impl Checker<'_> {
    pub fn invalid(&self, at: impl Into<String>, message: impl Into<String>) -> LoadError {
        LoadError::Invalid {
            file: self.file.to_string(),
            at: at.into(),
            message: message.into(),
        }
    }

    /// A probability: a number from 0 to 1.
    pub fn rate(&self, at: &str, x: f64) -> Result<(), LoadError> {
        if (0.0..=1.0).contains(&x) {
            Ok(())
        } else {
            Err(self.invalid(at, format!("{x} is not a probability between 0 and 1")))
        }
    }

    /// A length in metres, above 0.
    pub fn length(&self, at: &str, x: f64) -> Result<(), LoadError> {
        if x.is_finite() && x > 0.0 {
            Ok(())
        } else {
            Err(self.invalid(at, format!("{x} is not a length in metres above 0")))
        }
    }
}
