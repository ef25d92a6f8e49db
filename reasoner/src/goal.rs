//! Goals, in the form the semantic parser writes them (the paper's rule (2)):
//!
//! ```text
//! goal(1) :- obtained(O,alice,maxstep), pepsi(O).
//! :- not goal(1).
//! ```
//!
//! A fluent atom carries the fluent's arguments, then its value (non-Boolean fluents
//! only), then the step: `maxstep`, a number, or a step variable such as `T1`. A sort
//! name with one argument (`pepsi(O)`) says what a variable stands for. Comparisons
//! order the steps of a chain (`T1 < T2`). As a shorthand, a goal may also be just a
//! conjunction without steps, every fluent at the end: `obtained(O,alice), pepsi(O)`,
//! or in BC's spelling `roboloc = kitchen1`.
//!
//! A goal becomes the `#program check(t).` part of the incremental program; so does a
//! BC file's `:- query`.

use crate::asp::{self, CompareOp, Term};
use crate::bc::ast::{self};
use crate::bc::model::{Description, Holds};
use crate::bc::syntax::Cursor;

mod check;
pub mod holds;
mod progress;
mod read;
mod typed;

use check::lit_vars;
pub use check::{Names, query_part};
use read::GoalParser;

/// What is wrong with a goal or a fact, and at which column (1-based) of which line;
/// line 0 for a goal or fact given typed, which has no text to point into.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct GoalError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl std::fmt::Display for GoalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            return f.write_str(&self.message);
        }
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

/// When a fluent of a goal must hold.
#[derive(Debug, Clone, PartialEq)]
pub enum Step {
    End,
    At(i64),
    Var(String),
}

#[derive(Debug, Clone, PartialEq)]
pub enum GoalLit {
    /// A fluent (or action) literal at a step.
    Fluent {
        holds: Holds,
        step: Step,
        negated: bool,
    },
    /// `pepsi(O)`: the term is of that sort.
    Sort {
        sort: usize,
        term: Term,
        negated: bool,
    },
    /// `goal(N)`.
    Goal {
        label: Term,
        negated: bool,
    },
    Compare(CompareOp, Term, Term),
}

/// One rule of a goal: `goal(N) :- body.` or a constraint `:- body.`
#[derive(Debug, Clone, PartialEq)]
pub struct GoalRule {
    pub head: Option<Term>,
    pub body: Vec<GoalLit>,
    /// For a weak constraint (`:~ body. [W@P]`): its weight and priority. A plan of the
    /// shortest length that violates the fewest (by weight) is preferred.
    pub weak: Option<(i64, i64)>,
}

/// A checked goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    pub text: String,
    pub rules: Vec<GoalRule>,
}

impl Goal {
    /// Reads a goal in the paper's form, or the shorthand conjunction.
    pub fn parse(text: &str, d: &Description) -> Result<Goal, GoalError> {
        Goal::parse_named(text, d, &|_| None)
    }

    /// Reads a goal whose fluents and actions are named by another vocabulary:
    /// `rename` gives the description's name for a name as written (the executive's
    /// roles, for goals the parser writes in the canonical names), or `None` to keep it.
    pub fn parse_named(
        text: &str,
        d: &Description,
        rename: &dyn Fn(&str) -> Option<String>,
    ) -> Result<Goal, GoalError> {
        let p = GoalParser { text, d, rename };
        let rules = p.rules()?;
        Ok(Goal {
            text: text.trim().to_string(),
            rules,
        })
    }

    /// Reads a goal given as typed rules, as the parser hands them on, in the paper's
    /// form (`goal(N) :- body.` and `:- not goal(N).`), its names renamed as for
    /// [`Goal::parse_named`]. An error names what is wrong, without a position.
    pub fn from_rules(
        rules: &[asp::Rule],
        d: &Description,
        rename: &dyn Fn(&str) -> Option<String>,
    ) -> Result<Goal, GoalError> {
        let mut out = Vec::new();
        for r in rules {
            out.push(Goal::rule_from(r, d, rename)?);
        }
        let unplaced = |m: &str| GoalError {
            line: 0,
            column: 0,
            message: m.to_string(),
        };
        if out.is_empty() {
            return Err(unplaced("the goal is empty"));
        }
        if !out.iter().any(|r| r.head.is_none() && r.weak.is_none()) {
            return Err(unplaced(
                "the goal never requires itself: add ':- not goal(1).'",
            ));
        }
        let text: Vec<String> = rules.iter().map(ToString::to_string).collect();
        Ok(Goal {
            text: text.join("\n"),
            rules: out,
        })
    }

    /// One typed rule of a goal, read against the description.
    pub fn rule_from(
        r: &asp::Rule,
        d: &Description,
        rename: &dyn Fn(&str) -> Option<String>,
    ) -> Result<GoalRule, GoalError> {
        let p = GoalParser {
            text: "",
            d,
            rename,
        };
        let unplaced = |m: String| GoalError {
            line: 0,
            column: 0,
            message: format!("{r} {m}"),
        };
        let head = match &r.head {
            asp::Head::None => None,
            asp::Head::Atom(a) if a.pred == "goal" && a.args.len() == 1 => match &a.args[0] {
                label @ (Term::Int(_) | Term::Sym(_)) => Some(label.clone()),
                _ => {
                    return Err(unplaced(
                        "has a goal whose label is no number or name".into(),
                    ));
                }
            },
            _ => return Err(unplaced("has a head other than goal(N)".into())),
        };
        let mut lits = Vec::new();
        for l in &r.body {
            let (negated, lit) = typed::literal(l).map_err(unplaced)?;
            lits.push((negated, Cursor::new("", 0), lit));
        }
        let body = p.resolve(lits, true).map_err(|e| unplaced(e.message))?;
        Ok(GoalRule {
            head,
            body,
            weak: None,
        })
    }

    /// The things of a given sort a goal is about: the sorts its variables are
    /// constrained to (`pepsi` for `pepsi(O)`).
    pub fn sorts(&self) -> Vec<usize> {
        let mut out = Vec::new();
        for r in &self.rules {
            for l in &r.body {
                if let GoalLit::Sort {
                    sort,
                    negated: false,
                    ..
                } = l
                    && !out.contains(sort)
                {
                    out.push(*sort);
                }
            }
        }
        out
    }

    /// The labels the goal requires: `N` for each `:- not goal(N).`
    pub fn required(&self) -> Vec<Term> {
        self.rules
            .iter()
            .filter(|r| r.head.is_none() && r.weak.is_none())
            .flat_map(|r| r.body.iter())
            .filter_map(|l| match l {
                GoalLit::Goal {
                    label,
                    negated: true,
                } => Some(label.clone()),
                _ => None,
            })
            .collect()
    }
}

/// One ground fact about a fluent, as an answer gives it: `believeobjloc(pepsi1,
/// diningtable1).`, `-believeobjloc(pepsi1,cabinet1).` (believed false), or with the
/// value last for a non-Boolean fluent: `roboloc(kitchen1).`
#[derive(Debug, Clone, PartialEq)]
pub struct Fact {
    pub constant: usize,
    pub args: Vec<Term>,
    pub value: Term,
    /// False for a classically negated fact: the fluent does not have that value.
    pub holds: bool,
}

/// Reads facts, one or more, each ending in '.'.
pub fn parse_facts(text: &str, d: &Description) -> Result<Vec<Fact>, GoalError> {
    parse_facts_named(text, d, &|_| None)
}

/// Reads facts given typed, as the parser hands them on, their names renamed as for
/// [`Goal::parse_named`].
pub fn facts_from(
    facts: &[asp::Fact],
    d: &Description,
    rename: &dyn Fn(&str) -> Option<String>,
) -> Result<Vec<Fact>, GoalError> {
    let p = GoalParser {
        text: "",
        d,
        rename,
    };
    let mut out = Vec::new();
    for fact in facts {
        let unplaced = |m: String| GoalError {
            line: 0,
            column: 0,
            message: format!("{fact} {m}"),
        };
        let args: Vec<ast::Term> = fact.atom.args.iter().map(typed::term).collect();
        let lit = p
            .fluent(
                &fact.atom.pred,
                &args,
                None,
                true,
                false,
                Cursor::new("", 0),
                false,
            )
            .map_err(|e| unplaced(e.message))?;
        let GoalLit::Fluent { holds: h, .. } = lit else {
            return Err(unplaced("is no fact of a fluent".into()));
        };
        if !h.args.iter().all(Term::is_ground) || !h.value.is_ground() {
            return Err(unplaced("has variables".into()));
        }
        out.push(Fact {
            constant: h.constant,
            args: h.args,
            value: h.value,
            holds: !fact.negated,
        });
    }
    Ok(out)
}

/// Reads facts whose fluents are named by another vocabulary (see [`Goal::parse_named`]).
pub fn parse_facts_named(
    text: &str,
    d: &Description,
    rename: &dyn Fn(&str) -> Option<String>,
) -> Result<Vec<Fact>, GoalError> {
    let p = GoalParser { text, d, rename };
    p.facts()
}

#[cfg(test)]
mod tests;
