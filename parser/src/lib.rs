//! English commands and answers to ASP goals and belief facts, through a CCG chart
//! parser: the semantic parser of the paper's section 3.2.
//!
//! Text is tokenized ([`token`]), its words and multi-word names looked up in the
//! lexicon ([`lexicon`]: the `lexicon/*.lex` files, with the nouns and names of the
//! home's [`Vocabulary`]), parsed bottom-up in a CKY chart ([`chart`]) with the
//! combinators of `steward-grammar`, the whole-sentence analyses ranked, and the best
//! logical form read as an [`Utterance`]: a command's [`Goal`], an answer's
//! [`Belief`] facts, an identity, yes or no, a [`Query`] to the robot, something
//! [`Unsupported`], or something not understood with the words to ask about.
//!
//! ```
//! use steward_parser::{Context, Parser, Question, UtteranceKind};
//!
//! let parser = Parser::default_home()?;
//! let alice = Context::new().speaker("alice");
//! let order = parser.parse("Please bring me Pepsi.", &alice);
//! assert_eq!(order.kind, UtteranceKind::Command);
//! assert_eq!(order.asp, ["goal(1) :- obtained(O,alice,maxstep), pepsi(O).", ":- not goal(1)."]);
//!
//! let asked = alice.asked(Question::where_is("pepsi1"));
//! let answer = parser.parse("in the dining room", &asked);
//! assert_eq!(answer.asp, ["believeobjloc(pepsi1,diningroom1)."]);
//! # Ok::<(), steward_parser::LexiconError>(())
//! ```
//!
//! This crate knows nothing of the reasoner, clingo or Zenoh: it emits ASP text in the
//! reasoner's form, with the predicate names of [`domain`].

/// The typed ASP the parser writes its goals and facts in, shared with the reasoner.
pub use steward_asp as asp;
pub mod chart;
pub mod context;
pub mod derivation;
pub mod domain;
mod error;
pub mod goal;
pub mod gpsr;
mod interpret;
mod learn;
pub mod lexicon;
pub mod lf;
mod parser;
mod spoken;
mod suggest;
pub mod token;
mod unknown;
pub mod utterance;
pub mod vocabulary;

pub use context::{Context, Question};
pub use error::{LexiconError, VocabularyError};
pub use goal::{Arg, Condition, Goal, Look, Part, SortAtom, Step};
pub use interpret::Top;
pub use learn::{LearnError, Learned, MAX_NAME_WORDS, Meaning};
pub use parser::{Analysis, Interpretation, MAX_WORDS, Parser, rules};
pub use utterance::{
    Belief, NotUnderstood, Place, PlaceSort, Query, Reason, Referent, Suggestion, UnplacedWord,
    Unsupported, Utterance, UtteranceKind,
};
pub use vocabulary::{Class, Named, Vocabulary};
