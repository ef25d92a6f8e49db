//! Reading the simulator's data files (fault rates, fault schedules): their version
//! first, then their shape, then their values, each error with the line and column of a
//! syntax error or the path to a bad value.

use serde::Deserialize;
use serde::de::DeserializeOwned;

/// The version of the fault and schedule file formats this build reads.
pub const FILE_VERSION: u32 = 1;

use steward_core::DataError;
pub use steward_core::data::read;

/// Parses a versioned JSON document: the version first, so that another version gets a
/// version error rather than a complaint about some field, then the shape.
pub fn parse<T: DeserializeOwned>(text: &str, file: &str, what: &str) -> Result<T, DataError> {
    #[derive(Deserialize)]
    struct VersionOnly {
        version: Option<serde_json::Value>,
    }
    if let Ok(v) = serde_json::from_str::<VersionOnly>(text) {
        match v.version {
            None => {
                return Err(DataError::Version {
                    file: file.to_string(),
                    message: format!("a {what} starts with \"version\": {FILE_VERSION}"),
                });
            }
            Some(found) if found.as_u64() != Some(u64::from(FILE_VERSION)) => {
                return Err(DataError::Version {
                    file: file.to_string(),
                    message: format!(
                        "{what} version {found}, but this steward reads version {FILE_VERSION}"
                    ),
                });
            }
            Some(_) => {}
        }
    }
    steward_core::data::parse(text, file)
}

/// A builder of [`DataError::Invalid`] for one file.
pub struct Checker<'a> {
    pub file: &'a str,
}

impl Checker<'_> {
    pub fn invalid(&self, at: impl Into<String>, message: impl Into<String>) -> DataError {
        DataError::Invalid {
            file: self.file.to_string(),
            at: at.into(),
            message: message.into(),
        }
    }

    /// A probability: a number from 0 to 1.
    pub fn rate(&self, at: &str, x: f64) -> Result<(), DataError> {
        if (0.0..=1.0).contains(&x) {
            Ok(())
        } else {
            Err(self.invalid(at, format!("{x} is not a probability between 0 and 1")))
        }
    }

    /// A length in metres, above 0.
    pub fn length(&self, at: &str, x: f64) -> Result<(), DataError> {
        if x.is_finite() && x > 0.0 {
            Ok(())
        } else {
            Err(self.invalid(at, format!("{x} is not a length in metres above 0")))
        }
    }
}
