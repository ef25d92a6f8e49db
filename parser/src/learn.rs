//! Words learned at run time: a person says what a word the robot did not know means
//! ("a florp is a soda"), and the word becomes a name of that kind or category, with
//! a regular plural, in every entry a name of it has. The conversation keeps what was
//! learned ([`Parser::learned`]) so that the robot's memory can teach it again.
//! [`Parser::meaning_in`] reads what a person answers to "what is a florp?".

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

/// What an answer to "what is a florp?" names: a symbol of the home, and the name the
/// person said for it ("soda").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Meaning {
    pub symbol: String,
    pub name: String,
}

/// The words that may stand before the name in an answer: "a", "a kind of", ...
const BEFORE_NAME: &[&[&str]] = &[
    &["a", "kind", "of"],
    &["a", "sort", "of"],
    &["a", "type", "of"],
    &["kind", "of"],
    &["sort", "of"],
    &["type", "of"],
    &["a"],
    &["an"],
    &["the"],
    &["some"],
];

/// Words an answer may open with before what it says: "no, it is a soda".
const OPENING: &[&str] = &["no", "yes", "well", "oh", "okay", ","];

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

    /// What `answer` says `word` is, when it is an answer to "what is a WORD?": "a
    /// florp is a soda", "florps are sodas", "it is a kind of soda", "that's a soda",
    /// "a soda", "soda". The name must be one the home has, of any symbol: whether that
    /// symbol can take a new name is for [`Parser::learn`] to say. `None` when the
    /// answer is not of this form, so that it can be read as something else.
    pub fn meaning_in(&self, answer: &str, word: &str) -> Option<Meaning> {
        let said: Vec<String> = self
            .words(answer)
            .words
            .into_iter()
            .map(|t| t.text)
            .collect();
        let mut rest: &[String] = &said;
        while rest.len() > 1 && OPENING.contains(&rest[0].as_str()) {
            rest = &rest[1..];
        }
        let word: Vec<String> = tokenize(word).words.into_iter().map(|t| t.text).collect();
        let plural: Vec<String> = plural(&word.join(" "))
            .split(' ')
            .map(str::to_string)
            .collect();
        rest = strip_subject(rest, &word, &plural).unwrap_or(rest);
        for before in BEFORE_NAME {
            if let Some(r) = strip(rest, before) {
                rest = r;
                break;
            }
        }
        let name = rest.join(" ");
        self.vocabulary()
            .symbols()
            .find(|n| {
                n.names
                    .iter()
                    .chain(&n.plurals)
                    .any(|m| words_of(m) == rest)
            })
            .map(|n| Meaning {
                symbol: n.id.clone(),
                name,
            })
    }

    /// Every word learned, in the order learned.
    pub fn learned(&self) -> &[Learned] {
        &self.learned
    }
}

/// The rest of an answer after its subject and verb: "a florp is", "florps are", "it
/// is", "that means"; `None` when it has none.
fn strip_subject<'a>(
    said: &'a [String],
    word: &[String],
    plural: &[String],
) -> Option<&'a [String]> {
    const PRONOUNS: &[&str] = &["it", "that", "this", "they", "those", "these"];
    const VERBS: &[&str] = &["is", "are", "means", "mean"];
    let subject = ["a", "an", "the"]
        .iter()
        .find_map(|a| strip(said, &[a]).and_then(|r| strip_words(r, word)))
        .or_else(|| strip_words(said, word))
        .or_else(|| strip_words(said, plural))
        .or_else(|| PRONOUNS.iter().find_map(|p| strip(said, &[p])))?;
    let verb = VERBS.iter().find_map(|v| strip(subject, &[v]))?;
    (!verb.is_empty()).then_some(verb)
}

fn strip<'a>(said: &'a [String], prefix: &[&str]) -> Option<&'a [String]> {
    let n = prefix.len();
    (said.len() >= n && said[..n].iter().zip(prefix).all(|(a, b)| a == b)).then(|| &said[n..])
}

fn strip_words<'a>(said: &'a [String], prefix: &[String]) -> Option<&'a [String]> {
    (!prefix.is_empty() && said.starts_with(prefix)).then(|| &said[prefix.len()..])
}

/// A name's words as the tokenizer writes them.
fn words_of(name: &str) -> Vec<String> {
    tokenize(name).words.into_iter().map(|t| t.text).collect()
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
