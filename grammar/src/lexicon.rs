//! Lexicon entries and the text form of lexicon files.
//!
//! One entry a line: the phrases it is for, separated by `|`, then `:=`, a category,
//! `:`, a lambda term, and optionally `@` and a cost (how much a parse pays for using
//! the entry, 0 when absent). `#` starts a comment.
//!
//! ```text
//! # Double-object "bring me a pepsi".
//! bring | give | hand          := (S[imp]/NP)/NP : \r x. bring(x, r)
//! look for | search for        := S[imp]/NP      : \x. find(x)
//! <kind>                       := N[sg]          : $        @ 0
//! ```
//!
//! A phrase is one or more lower-case words (letters, digits, `'`, `-`, and `,` for the
//! comma a tokenizer may keep as a word); a phrase in angle brackets, `<kind>`, names a
//! class of words that comes from elsewhere (the home's names): such a *template* entry
//! stands for one entry per word of the class, with `$` in its term replaced by the
//! word's symbol.

use crate::category::Category;
use crate::error::{TextError, TextErrors};
use crate::term::Term;
use crate::text::{Res, bind, category, complete, expect, sym, term, ws};
use nom::Parser;
use nom::bytes::complete::take_while1;
use nom::character::complete::{char, digit1};
use nom::combinator::{cut, map, map_opt, opt};
use nom::multi::{many1, separated_list1};
use nom::sequence::{delimited, preceded};

/// What an entry is for.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Phrase {
    /// A word or a multi-word phrase, lower case: `["pick", "up"]`.
    Words(Vec<String>),
    /// A class of words supplied when the lexicon is built: `kind` for `<kind>`.
    Class(String),
}

/// One lexical entry: a phrase, its category and its meaning.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    pub phrase: Phrase,
    pub category: Category,
    pub semantics: Term,
    /// What a parse pays for using this entry, on top of the cost of every entry.
    pub cost: u32,
    /// The line of the file it came from (1-based), 0 when made in code.
    pub line: usize,
}

impl Entry {
    /// The entry for one word of a template entry's class: `$` replaced by `symbol`.
    pub fn instantiate(&self, words: Vec<String>, symbol: &str) -> Entry {
        Entry {
            phrase: Phrase::Words(words),
            category: self.category.clone(),
            semantics: replace_placeholder(&self.semantics, symbol),
            cost: self.cost,
            line: self.line,
        }
    }
}

/// The placeholder constant of template entries.
pub const PLACEHOLDER: &str = "$";

fn replace_placeholder(t: &Term, symbol: &str) -> Term {
    match t {
        Term::Const(c) if &**c == PLACEHOLDER => Term::constant(symbol),
        Term::Const(_) | Term::Var(_) => t.clone(),
        Term::App(f, a) => Term::app(
            replace_placeholder(f, symbol),
            replace_placeholder(a, symbol),
        ),
        Term::Lam(x, b) => Term::Lam(x.clone(), replace_placeholder(b, symbol).into()),
    }
}

fn is_word_char(c: char) -> bool {
    c.is_ascii_lowercase() || c.is_ascii_digit() || matches!(c, '\'' | '-' | ',')
}

fn word(i: &str) -> Res<'_, String> {
    map(
        expect("a lower-case word", take_while1(is_word_char)),
        str::to_string,
    )
    .parse(i)
}

fn phrase(i: &str) -> Res<'_, Phrase> {
    let class = map(
        delimited(
            char('<'),
            take_while1(|c: char| c.is_ascii_lowercase() || c == '.' || c == '_'),
            expect("'>' closing the class", char('>')),
        ),
        |c: &str| Phrase::Class(c.to_string()),
    );
    ws(nom::branch::alt((
        class,
        map(many1(ws(word)), Phrase::Words),
    )))
    .parse(i)
}

type Line = (Vec<Phrase>, Category, Term, Option<u32>);

fn line(i: &str) -> Res<'_, Line> {
    let (i, phrases) = separated_list1(sym("|"), phrase).parse(i)?;
    let (i, _) = expect("':=' after the phrases", sym(":=")).parse(i)?;
    let (i, cat) = cut(expect("a category", category)).parse(i)?;
    let (i, _) = cut(expect("':' after the category", sym(":"))).parse(i)?;
    let (i, sem) = cut(expect("a term", term)).parse(i)?;
    let (i, cost) = opt(preceded(
        sym("@"),
        cut(expect(
            "a cost (a number)",
            ws(map_opt(digit1, |d: &str| d.parse::<u32>().ok())),
        )),
    ))
    .parse(i)?;
    Ok((i, (phrases, cat, sem, cost)))
}

/// Parses a lexicon file: every entry, or every line that is not one.
pub fn parse_lexicon(text: &str) -> Result<Vec<Entry>, TextErrors> {
    let mut entries = Vec::new();
    let mut errors = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let content = match raw.find('#') {
            Some(k) => &raw[..k],
            None => raw,
        };
        if content.trim().is_empty() {
            continue;
        }
        match complete(content, "an entry", line) {
            Ok((phrases, category, semantics, cost)) => {
                let semantics = bind(&semantics, &mut Vec::new());
                for phrase in phrases {
                    entries.push(Entry {
                        phrase,
                        category: category.clone(),
                        semantics: semantics.clone(),
                        cost: cost.unwrap_or(0),
                        line: n + 1,
                    });
                }
            }
            Err(e) => errors.push(e.at_line(n + 1, 0)),
        }
    }
    if errors.is_empty() {
        Ok(entries)
    } else {
        Err(TextErrors(errors))
    }
}

/// Parses one entry line (without a comment); for tests and tools.
pub fn parse_entry(text: &str) -> Result<Vec<Entry>, TextError> {
    parse_lexicon(text).map_err(|e| {
        e.0.into_iter()
            .next()
            .unwrap_or_else(|| TextError::new(1, 1, "an entry", text))
    })
}
