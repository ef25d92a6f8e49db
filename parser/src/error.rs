//! The errors of building a parser: a home whose names cannot be used, or a
//! lexicon file with a broken entry. Parsing a sentence has no error: a sentence that
//! is not understood is an [`Utterance::Unknown`](crate::Utterance::Unknown).

use steward_grammar::TextErrors;

/// A home whose names the lexicon cannot use (one read from a file is checked by
/// `steward-core` already; the lexicon asks more of its ids and names).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum VocabularyError {
    /// An id that ASP cannot use as a constant (it must start with a lower-case letter
    /// and hold only letters, digits and underscores).
    #[error("'{id}' in {section} is not an ASP constant")]
    BadSymbol { id: String, section: &'static str },
    /// An id that is a word of the logical form ("me", "it", "person").
    #[error("'{id}' in {section} is reserved: it is a word of the logical form")]
    Reserved { id: String, section: &'static str },
    /// The same id twice.
    #[error("'{id}' is defined twice, in {first} and in {second}")]
    Duplicate {
        id: String,
        first: &'static str,
        second: &'static str,
    },
    /// An entry with no names.
    #[error("'{id}' in {section} has no names")]
    NoNames { id: String, section: &'static str },
    /// A name with no words in it.
    #[error("the name '{name}' of '{id}' has no words")]
    BadName { id: String, name: String },
    /// A kind whose category is not in the home.
    #[error("the kind '{kind}' has the category '{category}', which the home does not define")]
    UnknownCategory { kind: String, category: String },
    /// A location in a room the home does not define.
    #[error("the location '{furniture}' is in the room '{room}', which the home does not define")]
    UnknownRoom { furniture: String, room: String },
}

/// A lexicon that cannot be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum LexiconError {
    /// Syntax errors in a lexicon file, each with its line and column.
    #[error("{file}: {errors}")]
    Syntax { file: String, errors: TextErrors },
    /// A template entry for a class of words that does not exist.
    #[error("{file}:{line}: no class of words '<{class}>' (the classes: {known})")]
    UnknownClass {
        file: String,
        line: usize,
        class: String,
        known: String,
    },
    /// A phrase the tokenizer would never produce ("don't" is read as "do not").
    #[error(
        "{file}:{line}: the phrase '{phrase}' can never match: the tokenizer reads it as '{reads}'"
    )]
    Untokenizable {
        file: String,
        line: usize,
        phrase: String,
        reads: String,
    },
    /// The home's names cannot be used.
    #[error(transparent)]
    Vocabulary(#[from] VocabularyError),
}
