//! The parser: tokens, the chart, the ranking of whole-sentence analyses, and the
//! reading of the best one as an [`Interpretation`].
//!
//! **Ranking.** An analysis's score is the sum of its lexical entries' costs (1 each,
//! plus the entry's own `@` cost) and its rules' costs (application 0, composition and
//! type raising 1, coordination the number of arguments the conjuncts still take):
//! lower is better. Whole-sentence analyses are
//! ordered by score, then by logical form, then by category (as text), so ties break
//! the same way every time. The reading chosen is that of the first analysis the robot
//! can act on (not unsupported, not meaningless); failing that, the first analysis.

use crate::chart::{BEAM, Chart, EdgeId};
use crate::context::Context;
use crate::error::LexiconError;
use crate::interpret::{self, Top};
use crate::lexicon::Lexicon;
use crate::token::tokenize;
use crate::unknown;
use crate::utterance::{NotUnderstood, Reason, Utterance, UtteranceKind};
use crate::vocabulary::Vocabulary;
use steward_grammar::{Category, Rules, Term, TypeChange, TypeRaising, parse_category};

/// The most words one utterance may have: the chart's work grows with the cube of it.
pub const MAX_WORDS: usize = 40;

/// How many whole-sentence analyses are read before one is chosen.
const READ_AT_MOST: usize = 12;

/// The interpretation of one utterance.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Interpretation {
    /// The text, as given.
    pub text: String,
    pub kind: UtteranceKind,
    /// The logical form of the chosen analysis (`bring(a(pepsi), me)`), `None` when
    /// there was no analysis.
    pub logical_form: Option<String>,
    /// The ASP for the reasoner: goal rules or belief facts.
    pub asp: Vec<String>,
    /// The words not understood (lower case), for the robot to ask about.
    pub unknown_words: Vec<String>,
    pub utterance: Utterance,
    /// The category of the chosen analysis (`S[imp]`).
    pub category: Option<String>,
    /// Its score (lower is better).
    pub score: Option<u32>,
    /// How many distinct whole-sentence analyses there were.
    pub analyses: usize,
    /// What the reading left out of the goal, and why.
    pub notes: Vec<String>,
}

/// An analysis of a whole sentence.
#[derive(Clone, Debug)]
pub struct Analysis {
    pub category: Category,
    pub logical_form: Term,
    pub score: u32,
    pub top: Top,
    /// Where it is in the chart.
    pub edge: EdgeId,
}

/// Turns English into commands, answers and the rest, over one home's vocabulary.
#[derive(Clone)]
pub struct Parser {
    pub(crate) vocab: Vocabulary,
    pub(crate) lexicon: Lexicon,
    rules: Rules<Term>,
    /// The rules tried first (`plain_rules`).
    plain: Rules<Term>,
    /// The words learned since it was made.
    pub(crate) learned: Vec<crate::learn::Learned>,
}

impl std::fmt::Debug for Parser {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Parser")
            .field("entries", &self.lexicon.entries().len())
            .finish_non_exhaustive()
    }
}

/// The combinators enabled: application, composition and coordination, and type
/// raising of noun phrases and place phrases to the arguments of the command verbs, so
/// that "give Alice a coke and Bob a pepsi" and "bring a coke to Alice and a pepsi to
/// Bob" parse.
pub fn rules() -> Rules<Term> {
    let cat = |s: &str| parse_category(s).unwrap_or_else(|_| Category::atom(s));
    let mut rules = Rules::standard().with_change(bare_noun());
    for target in ["S[imp]", "S[imp]/NP", "S[imp]/PP[to]", "S[imp]/PP[loc]"] {
        rules = rules.with_raising(TypeRaising::backward(cat("NP"), cat(target)));
    }
    for pp in ["PP[to]", "PP[loc]"] {
        rules = rules.with_raising(TypeRaising::backward(cat(pp), cat("S[imp]")));
    }
    rules
}

/// A singular noun with no article is an indefinite noun phrase: "follow waving
/// person", as speech recognition hears it.
fn bare_noun() -> TypeChange<Term> {
    TypeChange {
        from: Category::with_feature("N", "sg"),
        to: Category::with_feature("NP", "sg"),
        meaning: Term::lam("n", Term::app(Term::constant(crate::lf::A), Term::var("n"))),
    }
}

/// The rules tried first: application, backward composition and coordination. Type
/// raising and forward composition serve sentences that have no reading without them
/// (argument clusters, "give Alice a coke and Bob a pepsi"); elsewhere they only make
/// the same meanings again by more derivations, which in a chain of GPSR commands cost
/// more than the rest of the chart.
fn plain_rules() -> Rules<Term> {
    let mut rules = Rules::standard().with_change(bare_noun());
    rules.binary.retain(|b| b.name() != ">B");
    rules
}

impl Parser {
    /// A parser with the built-in lexicon over a home's vocabulary.
    pub fn new(vocab: Vocabulary) -> Result<Parser, LexiconError> {
        let lexicon = Lexicon::builtin(&vocab)?;
        Ok(Parser {
            vocab,
            lexicon,
            rules: rules(),
            plain: plain_rules(),
            learned: Vec::new(),
        })
    }

    /// A parser with other lexicon files (name, text).
    pub fn with_lexicon(vocab: Vocabulary, files: &[(&str, &str)]) -> Result<Parser, LexiconError> {
        let lexicon = Lexicon::build(files, &vocab)?;
        Ok(Parser {
            vocab,
            lexicon,
            rules: rules(),
            plain: plain_rules(),
            learned: Vec::new(),
        })
    }

    /// A parser for the paper's home.
    pub fn default_home() -> Result<Parser, LexiconError> {
        Parser::new(Vocabulary::default_home()?)
    }

    /// A parser for a home (read once by `steward-core`, shared with the reasoner and
    /// the simulator).
    pub fn from_home(home: &steward_core::Home) -> Result<Parser, LexiconError> {
        Parser::new(Vocabulary::from_home(home)?)
    }

    pub fn vocabulary(&self) -> &Vocabulary {
        &self.vocab
    }

    pub fn lexicon(&self) -> &Lexicon {
        &self.lexicon
    }

    /// The words of a text as the parser reads them: tokenized, fillers and repeated
    /// words of speech dropped.
    pub fn words(&self, text: &str) -> crate::token::Tokens {
        crate::spoken::clean(tokenize(text), &self.lexicon)
    }

    /// The whole-sentence analyses of a text, best first (none for an empty or
    /// over-long text).
    pub fn analyses(&self, text: &str) -> Vec<Analysis> {
        let tokens = self.words(text);
        if tokens.words.is_empty() || tokens.words.len() > MAX_WORDS {
            return Vec::new();
        }
        let words = tokens.texts();
        let chart = Chart::parse(&self.lexicon, &self.rules, &words, BEAM);
        ranked(&chart)
    }

    /// Every whole-sentence analysis of a text, best first, each with its derivation
    /// (see [`derivation`](crate::derivation)).
    pub fn derivations(&self, text: &str) -> Vec<(Analysis, Vec<String>)> {
        let tokens = self.words(text);
        if tokens.words.is_empty() || tokens.words.len() > MAX_WORDS {
            return Vec::new();
        }
        let words = tokens.texts();
        let chart = Chart::parse(&self.lexicon, &self.rules, &words, BEAM);
        ranked(&chart)
            .into_iter()
            .map(|a| {
                let d = crate::derivation::derivation(&chart, &self.lexicon, &words, a.edge);
                (a, d)
            })
            .collect()
    }

    /// The interpretation of an utterance in its context. Never fails: a sentence
    /// not understood is an [`Utterance::Unknown`] that says which words.
    pub fn parse(&self, text: &str, ctx: &Context) -> Interpretation {
        let tokens = self.words(text);
        let unknown = |nu: NotUnderstood| {
            let words = nu.words.iter().map(|w| w.word.clone()).collect();
            finish(text, Utterance::Unknown(nu), None, Vec::new(), 0, words)
        };
        if tokens.words.is_empty() {
            return unknown(NotUnderstood {
                reason: Reason::Empty,
                words: Vec::new(),
            });
        }
        if tokens.words.len() > MAX_WORDS {
            return unknown(NotUnderstood {
                reason: Reason::TooLong {
                    words: tokens.words.len(),
                    limit: MAX_WORDS,
                },
                words: Vec::new(),
            });
        }
        let words = tokens.texts();
        // Type raising serves argument clusters ("give Alice a coke and Bob a pepsi"),
        // and costs more than the rest of the chart in a long chain of commands: it is
        // tried only when the sentence has no reading the robot can act on without it.
        let mut attempt = self.attempt(&words, &self.plain, ctx);
        if !attempt.actionable() {
            let raised = self.attempt(&words, &self.rules, ctx);
            if raised.actionable() || attempt.analyses.is_empty() {
                attempt = raised;
            }
        }
        let Attempt {
            chart,
            analyses,
            chosen,
        } = attempt;
        if analyses.is_empty() && chart.exhausted() {
            return unknown(NotUnderstood {
                reason: Reason::TooComplex,
                words: Vec::new(),
            });
        }
        if analyses.is_empty() {
            return unknown(unknown::diagnose(&chart, &tokens, &self.lexicon));
        }
        let Some((k, reading)) = chosen else {
            return unknown(NotUnderstood {
                reason: Reason::NoAnalysis,
                words: Vec::new(),
            });
        };
        finish(
            text,
            reading.utterance,
            analyses.get(k),
            reading.notes,
            analyses.len(),
            Vec::new(),
        )
    }

    /// A chart with these rules, its whole-sentence analyses, and the reading chosen:
    /// of the best twelve, the first the robot can act on (not unsupported, not
    /// meaningless), else the first unsupported one, else the first.
    fn attempt(&self, words: &[&str], rules: &Rules<Term>, ctx: &Context) -> Attempt {
        let chart = Chart::parse(&self.lexicon, rules, words, BEAM);
        let analyses = ranked(&chart);
        let mut readings: Vec<(usize, interpret::Reading)> = analyses
            .iter()
            .take(READ_AT_MOST)
            .enumerate()
            .map(|(k, a)| {
                (
                    k,
                    interpret::interpret(a.top, &a.logical_form, ctx, &self.vocab),
                )
            })
            .collect();
        let actionable =
            |u: &Utterance| !matches!(u, Utterance::Unsupported(_) | Utterance::Unknown(_));
        let pick = readings
            .iter()
            .position(|(_, r)| actionable(&r.utterance))
            .or_else(|| {
                readings
                    .iter()
                    .position(|(_, r)| matches!(r.utterance, Utterance::Unsupported(_)))
            })
            .or(if readings.is_empty() { None } else { Some(0) });
        let chosen = pick.map(|i| readings.swap_remove(i));
        Attempt {
            chart,
            analyses,
            chosen,
        }
    }
}

/// One parse of the words with a set of rules.
struct Attempt {
    chart: Chart,
    analyses: Vec<Analysis>,
    chosen: Option<(usize, interpret::Reading)>,
}

impl Attempt {
    /// Whether the reading chosen is one the robot can act on.
    fn actionable(&self) -> bool {
        self.chosen.as_ref().is_some_and(|(_, r)| {
            !matches!(
                r.utterance,
                Utterance::Unsupported(_) | Utterance::Unknown(_)
            )
        })
    }
}

/// The whole-sentence analyses, best first.
fn ranked(chart: &Chart) -> Vec<Analysis> {
    let mut out: Vec<(Analysis, String, String)> = chart
        .cell(0, chart.len())
        .iter()
        .enumerate()
        .filter_map(|(index, e)| {
            let top = Top::of(&e.sign.category)?;
            let a = Analysis {
                category: e.sign.category.clone(),
                logical_form: e.sign.semantics.clone(),
                score: e.score,
                top,
                edge: EdgeId {
                    start: 0,
                    end: chart.len(),
                    index,
                },
            };
            Some((a, e.sign.semantics.to_string(), e.sign.category.to_string()))
        })
        .collect();
    out.sort_by(|(a, af, ac), (b, bf, bc)| (a.score, af, ac).cmp(&(b.score, bf, bc)));
    out.into_iter().map(|(a, _, _)| a).collect()
}

fn finish(
    text: &str,
    utterance: Utterance,
    analysis: Option<&Analysis>,
    notes: Vec<String>,
    analyses: usize,
    unknown_words: Vec<String>,
) -> Interpretation {
    Interpretation {
        text: text.to_string(),
        kind: utterance.kind(),
        logical_form: analysis.map(|a| a.logical_form.to_string()),
        asp: utterance.asp(),
        unknown_words,
        category: analysis.map(|a| a.category.to_string()),
        score: analysis.map(|a| a.score),
        analyses,
        notes,
        utterance,
    }
}
