//! Combinatory categorial grammar: categories with features, the combinators, lambda
//! terms with beta reduction, and the text form of categories, terms and lexicon entries.
//!
//! This crate knows nothing of parsing strategies (the chart lives in `steward-parser`),
//! of English, or of ASP: it is the theory, generic over the meaning a category carries
//! ([`Semantics`]), with [`Term`] as the meaning the parser uses.
//!
//! ```
//! use steward_grammar::{Rules, Sign, Term, parse_category, parse_term};
//!
//! let rules: Rules<Term> = Rules::standard();
//! let verb = Sign::new(parse_category("S[imp]/NP")?, parse_term(r"\x. find(x)")?);
//! let object = Sign::new(parse_category("NP")?, parse_term("a(pepsi)")?);
//! let results = rules.combine(&verb, &object);
//! assert_eq!(results[0].0, ">");
//! assert_eq!(results[0].1.to_string(), "S[imp] : find(a(pepsi))");
//! # Ok::<(), steward_grammar::TextError>(())
//! ```

pub mod category;
pub mod combinator;
pub mod error;
pub mod lexicon;
pub mod reduce;
pub mod term;
mod text;

pub use category::{CONJ, Category, Feature, Slash, Unifier};
pub use combinator::{
    BackwardApplication, BackwardComposition, Binary, Coordination, ForwardApplication,
    ForwardComposition, Rules, Semantics, Sign, TypeChange, TypeRaising,
};
pub use error::{TextError, TextErrors};
pub use lexicon::{Entry, PLACEHOLDER, Phrase, parse_entry, parse_lexicon};
pub use reduce::Reduced;
pub use term::{Name, Term};
pub use text::{MAX_DEPTH, parse_category, parse_open_term, parse_term};
