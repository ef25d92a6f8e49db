//! The lexicon: the entries of the lexicon files (`lexicon/*.lex`, built into the
//! binary) with their template entries filled in from the home's vocabulary, indexed by
//! first word for the chart's look-up of words and multi-word phrases.

use crate::error::LexiconError;
use crate::token::tokenize;
use crate::vocabulary::{Named, Vocabulary};
use std::collections::HashMap;
use steward_grammar::{Category, Entry, Phrase, Sign, Term, parse_lexicon};

/// The lexicon files, by name, as built into the binary.
pub const FILES: &[(&str, &str)] = &[
    ("closed.lex", include_str!("../../lexicon/closed.lex")),
    ("verbs.lex", include_str!("../../lexicon/verbs.lex")),
    ("nouns.lex", include_str!("../../lexicon/nouns.lex")),
    ("answers.lex", include_str!("../../lexicon/answers.lex")),
    ("questions.lex", include_str!("../../lexicon/questions.lex")),
    ("talk.lex", include_str!("../../lexicon/talk.lex")),
    ("people.lex", include_str!("../../lexicon/people.lex")),
];

/// The classes of words template entries may name, and where each comes from.
pub const CLASSES: &[&str] = &[
    "kind",
    "kind.plural",
    "category",
    "category.plural",
    "room",
    "furniture",
    "person",
];

/// Where an entry came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Source {
    pub file: String,
    pub line: usize,
    /// The home's symbol, for an entry made from a template.
    pub symbol: Option<String>,
}

/// One entry, ready for the chart.
#[derive(Clone, Debug)]
pub struct LexEntry {
    /// The words it spans, as the tokenizer gives them.
    pub words: Vec<String>,
    pub sign: Sign<Term>,
    pub cost: u32,
    pub source: Source,
}

/// All entries, indexed by their first word.
#[derive(Clone, Debug)]
pub struct Lexicon {
    entries: Vec<LexEntry>,
    by_first: HashMap<String, Vec<usize>>,
    /// The template entries (`<kind> := ...`) and their files, for words learned later.
    templates: Vec<(String, Entry)>,
}

/// The names of a class of the vocabulary, each with its symbol.
fn class_words<'a>(vocab: &'a Vocabulary, class: &str) -> Vec<(&'a Named, &'a String)> {
    // A waypoint (a door, a bin) is named as a piece of furniture is ("the door", "the
    // side table"); what it may be used for is the interpretation's to say.
    let (sections, plural): (&[&str], bool) = match class {
        "kind" => (&["kinds"], false),
        "kind.plural" => (&["kinds"], true),
        "category" => (&["categories"], false),
        "category.plural" => (&["categories"], true),
        "room" => (&["rooms"], false),
        "furniture" => (&["furniture", "waypoints"], false),
        "person" => (&["people"], false),
        _ => return Vec::new(),
    };
    vocab
        .symbols()
        .filter(|n| sections.contains(&n.class.section()))
        .flat_map(|n| {
            let names = if plural { &n.plurals } else { &n.names };
            names.iter().map(move |w| (n, w))
        })
        .collect()
}

/// The words the tokenizer makes of a phrase. A comma (which it keeps only between
/// words) and `'s` (which it splits off a word: "bob's" is "bob 's") stand for
/// themselves.
fn words_of(text: &str) -> Vec<String> {
    text.split(' ')
        .flat_map(|w| match w {
            "," | "'s" => vec![w.to_string()],
            _ => tokenize(w).words.into_iter().map(|t| t.text).collect(),
        })
        .collect()
}

impl Lexicon {
    /// The built-in lexicon files over a home's vocabulary.
    pub fn builtin(vocab: &Vocabulary) -> Result<Lexicon, LexiconError> {
        Lexicon::build(FILES, vocab)
    }

    /// Lexicon files (name, text) over a home's vocabulary. Fails on the first file
    /// with syntax errors (reporting all of that file's), on a template for an unknown
    /// class, and on a phrase the tokenizer would never produce.
    pub fn build(files: &[(&str, &str)], vocab: &Vocabulary) -> Result<Lexicon, LexiconError> {
        let mut lexicon = Lexicon {
            entries: Vec::new(),
            by_first: HashMap::new(),
            templates: Vec::new(),
        };
        for (file, text) in files {
            let entries = parse_lexicon(text).map_err(|errors| LexiconError::Syntax {
                file: file.to_string(),
                errors,
            })?;
            for entry in entries {
                lexicon.add_entry(file, entry, vocab)?;
            }
        }
        Ok(lexicon)
    }

    fn add_entry(
        &mut self,
        file: &str,
        entry: Entry,
        vocab: &Vocabulary,
    ) -> Result<(), LexiconError> {
        match &entry.phrase {
            Phrase::Words(words) => {
                let phrase = words.join(" ");
                let reads = words_of(&phrase);
                if &reads != words {
                    return Err(LexiconError::Untokenizable {
                        file: file.to_string(),
                        line: entry.line,
                        phrase,
                        reads: reads.join(" "),
                    });
                }
                let source = Source {
                    file: file.to_string(),
                    line: entry.line,
                    symbol: None,
                };
                self.push(reads, entry.category, entry.semantics, entry.cost, source);
            }
            Phrase::Class(class) => {
                if !CLASSES.contains(&class.as_str()) {
                    return Err(LexiconError::UnknownClass {
                        file: file.to_string(),
                        line: entry.line,
                        class: class.clone(),
                        known: CLASSES.join(", "),
                    });
                }
                for (named, name) in class_words(vocab, class) {
                    self.instantiate(file, &entry, &named.id, name);
                }
                self.templates.push((file.to_string(), entry));
            }
        }
        Ok(())
    }

    /// A template entry's entry for one name of a symbol.
    fn instantiate(&mut self, file: &str, template: &Entry, symbol: &str, name: &str) {
        let words = words_of(name);
        let made = template.instantiate(words.clone(), symbol);
        let source = Source {
            file: file.to_string(),
            line: template.line,
            symbol: Some(symbol.to_string()),
        };
        self.push(words, made.category, made.semantics, made.cost, source);
    }

    /// The entries of a name learned for a kind or a category (`class` is "kind" or
    /// "category"): every template of its class, for the name and for its plural.
    pub(crate) fn learn(&mut self, class: &str, symbol: &str, name: &str, plural: Option<&str>) {
        let templates = self.templates.clone();
        for (file, t) in &templates {
            let Phrase::Class(c) = &t.phrase else {
                continue;
            };
            if c == class {
                self.instantiate(file, t, symbol, name);
            } else if let Some(plural) = plural
                && *c == format!("{class}.plural")
            {
                self.instantiate(file, t, symbol, plural);
            }
        }
    }

    /// The entries whose words are exactly these.
    pub(crate) fn exactly<'a>(
        &'a self,
        words: &'a [String],
    ) -> impl Iterator<Item = &'a LexEntry> + 'a {
        words
            .first()
            .and_then(|w| self.by_first.get(w))
            .into_iter()
            .flatten()
            .filter_map(|&i| self.entries.get(i))
            .filter(move |e| e.words == words)
    }

    fn push(
        &mut self,
        words: Vec<String>,
        category: Category,
        semantics: Term,
        cost: u32,
        source: Source,
    ) {
        let Some(first) = words.first().cloned() else {
            return;
        };
        self.by_first
            .entry(first)
            .or_default()
            .push(self.entries.len());
        self.entries.push(LexEntry {
            words,
            sign: Sign::new(category, semantics),
            cost,
            source,
        });
    }

    /// The entries whose words start at `words[start]`, each as the number of words it
    /// spans and its index in [`Lexicon::entries`].
    pub fn lookup_indices<'a>(
        &'a self,
        words: &'a [&str],
        start: usize,
    ) -> impl Iterator<Item = (usize, usize)> + 'a {
        let candidates = words
            .get(start)
            .and_then(|w| self.by_first.get(*w))
            .map(Vec::as_slice)
            .unwrap_or(&[]);
        candidates.iter().filter_map(move |&i| {
            let e = self.entries.get(i)?;
            let end = start + e.words.len();
            let span = words.get(start..end)?;
            (span.iter().zip(&e.words).all(|(a, b)| a == b)).then_some((e.words.len(), i))
        })
    }

    /// Every entry.
    pub fn entries(&self) -> &[LexEntry] {
        &self.entries
    }
}
