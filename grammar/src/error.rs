//! The errors of the text form: where in the text (line:column) and what was expected.

use std::fmt;

/// A syntax error in a category, a term or a lexicon file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{line}:{column}: expected {expected}, found {}", found_text(.found))]
#[non_exhaustive]
pub struct TextError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What the grammar of the text form wanted there ("a category", "':='").
    pub expected: String,
    /// The text from there to the end of its line (at most 20 characters).
    pub found: String,
}

fn found_text(found: &str) -> String {
    if found.is_empty() {
        "the end of the line".to_string()
    } else {
        format!("'{found}'")
    }
}

impl TextError {
    pub fn new(line: usize, column: usize, expected: &str, rest: &str) -> TextError {
        let found: String = rest.lines().next().unwrap_or("").chars().take(20).collect();
        TextError {
            line,
            column,
            expected: expected.to_string(),
            found,
        }
    }

    /// The same error, on line `line` of a bigger text and shifted by `column - 1`.
    pub fn at_line(mut self, line: usize, column_offset: usize) -> TextError {
        self.line = line;
        self.column += column_offset;
        self
    }
}

/// Every syntax error of one lexicon file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct TextErrors(pub Vec<TextError>);

impl fmt::Display for TextErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str("; ")?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}
