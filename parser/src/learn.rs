//! Words learned at run time: a person says what a word the robot did not know means
//! ("a florp is a soda"), and the word becomes a name of that kind or category, with
//! a regular plural, in every entry a name of it has. The conversation keeps what was
//! learned ([`Parser::learned`]) so that the robot's memory can teach it again.

use crate::lexicon::Lexicon;
use crate::parser::Parser;
use crate::token::tokenize;
use crate::vocabulary::{Class, plural};

/// The longest name a word learned may be.
pub const MAX_NAME_WORDS: usize = 4;

/// A word learned: the name as the tokenizer writes it, and the symbol it names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Learned {
    pub word: String,
    pub symbol: String,
}

/// Why a word cannot be learned.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum LearnError {
    /// No kind or category of the home has this symbol.
    #[error("'{symbol}' is no kind or category of the home")]
    UnknownSymbol { symbol: String },
    /// The symbol is a room, a place or a person: only things get new names.
    #[error("'{symbol}' is one of the {section}: only kinds and categories of things learn names")]
    NotAThing {
        symbol: String,
        section: &'static str,
    },
    /// Nothing the tokenizer makes a word of ("", "?!"), or a pause in it.
    #[error("'{word}' has no word in it to learn")]
    NoWords { word: String },
    #[error("'{word}' is too long for a name: at most {limit} words")]
    TooLong { word: String, limit: usize },
    /// A phrase the lexicon has already, with another meaning: learning it would
    /// make a known sentence mean something else.
    #[error("'{word}' means something already: {meaning}")]
    Taken { word: String, meaning: String },
}

impl Parser {
    /// Learns `word` as a name of `symbol`, a kind or a category of the home: from then
    /// on "bring me a florp" is "bring me a soda". Learning a name the symbol has is
    /// nothing new, and not an error.
    pub fn learn(&mut self, word: &str, symbol: &str) -> Result<(), LearnError> {
        let class = match self.vocabulary().class_of(symbol) {
            Some(Class::Kind { .. }) => "kind",
            Some(Class::Category) => "category",
            Some(other) => {
                return Err(LearnError::NotAThing {
                    symbol: symbol.to_string(),
                    section: other.section(),
                });
            }
            None => {
                return Err(LearnError::UnknownSymbol {
                    symbol: symbol.to_string(),
                });
            }
        };
        let words: Vec<String> = tokenize(word).words.into_iter().map(|t| t.text).collect();
        if words.is_empty() || words.iter().any(|w| w == ",") {
            return Err(LearnError::NoWords {
                word: word.to_string(),
            });
        }
        if words.len() > MAX_NAME_WORDS {
            return Err(LearnError::TooLong {
                word: word.to_string(),
                limit: MAX_NAME_WORDS,
            });
        }
        let name = words.join(" ");
        let known = self
            .vocabulary()
            .get(symbol)
            .is_some_and(|n| n.names.contains(&name));
        if known {
            return Ok(());
        }
        if let Some(meaning) = meaning(self.lexicon(), &words) {
            return Err(LearnError::Taken {
                word: name,
                meaning,
            });
        }
        let plural = plural(&name);
        let plural_words: Vec<String> = plural.split(' ').map(str::to_string).collect();
        let plural = meaning(self.lexicon(), &plural_words)
            .is_none()
            .then_some(plural);
        self.vocab.add_name(symbol, &name, plural.as_deref());
        self.lexicon.learn(class, symbol, &name, plural.as_deref());
        self.learned.push(Learned {
            word: name,
            symbol: symbol.to_string(),
        });
        Ok(())
    }

    /// Every word learned, in the order learned.
    pub fn learned(&self) -> &[Learned] {
        &self.learned
    }
}

/// What the lexicon has these words for already, in words: the first such entry.
fn meaning(lexicon: &Lexicon, words: &[String]) -> Option<String> {
    let e = lexicon.exactly(words).next()?;
    Some(match &e.source.symbol {
        Some(s) => format!("a name of {s}"),
        None => format!(
            "a word of {}:{} ({})",
            e.source.file, e.source.line, e.sign.category
        ),
    })
}
