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

use crate::asp::{self, Atom, BodyLit, CompareOp, Head, Rule, Term};
use crate::bc::ast::{self, TermKind};
use crate::bc::check::negate;
use crate::bc::model::{Conditions, ConstKind, Description, Holds, Lit, Query};
use crate::bc::suggest;
use crate::bc::syntax::{self, R};
use crate::translate::{Block, Stmt, guards, holds_atom};
use std::collections::BTreeSet;

pub mod holds;
mod typed;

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
            lits.push((negated, "", lit));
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

    /// The goal as the `check(t)` part: `goal(N,t)` rules and constraints under
    /// `query(t)`. A non-empty `tag` renames both (`query_g2`, `goal_g2`), so that
    /// several goals can share one control.
    pub fn check_part(&self, d: &Description, tag: &str) -> Vec<Block> {
        let names = Names::new(tag);
        let query = BodyLit::Pos(Atom::new(names.query.clone(), vec![Term::sym("t")]));
        let mut stmts = vec![Stmt::External {
            atom: Atom::new(names.query.clone(), vec![Term::sym("t")]),
            cond: vec![],
        }];
        for r in &self.rules {
            let mut body = Vec::new();
            for (i, l) in r.body.iter().enumerate() {
                body.extend(goal_lit(d, l, &names, i));
            }
            body.extend(within_horizon(&r.body));
            if let Some((weight, priority)) = r.weak {
                let mut vars = Vec::new();
                for l in &r.body {
                    lit_vars(l, &mut vars);
                }
                // Only while this goal is the one planned for.
                let mut guarded = vec![query.clone()];
                guarded.extend(body);
                stmts.push(Stmt::Weak {
                    body: guarded,
                    weight,
                    priority,
                    terms: vars.into_iter().map(Term::var).collect(),
                });
                continue;
            }
            match &r.head {
                Some(label) => stmts.push(Stmt::Rule(Rule {
                    head: Head::Atom(Atom::new(
                        names.goal.clone(),
                        vec![label.clone(), Term::sym("t")],
                    )),
                    body,
                })),
                None => {
                    body.insert(0, query.clone());
                    stmts.push(Stmt::Rule(Rule {
                        head: Head::None,
                        body,
                    }));
                }
            }
        }
        // For temporal projection: with `refute(t)` on, only executions in which some
        // required goal fails remain.
        let t = Term::sym("t");
        let fails = Atom::new(names.fails.clone(), vec![t.clone()]);
        for label in self.required() {
            stmts.push(Stmt::Rule(Rule {
                head: Head::Atom(fails.clone()),
                body: vec![BodyLit::Not(Atom::new(
                    names.goal.clone(),
                    vec![label, t.clone()],
                ))],
            }));
        }
        let refute = Atom::new(names.refute.clone(), vec![t]);
        stmts.push(Stmt::External {
            atom: refute.clone(),
            cond: vec![],
        });
        stmts.push(Stmt::Rule(Rule {
            head: Head::None,
            body: vec![BodyLit::Pos(refute), BodyLit::Not(fails)],
        }));
        vec![Block {
            comment: format!("The goal: {}", self.text.replace('\n', " ")),
            stmts,
        }]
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

/// `T <= t` for each step variable and fixed step of a rule's literals: a condition is
/// met within the plan being tried or not at all. (The steps past the horizon hold
/// nothing anyway; this keeps clingo from grounding conditions there.)
fn within_horizon(body: &[GoalLit]) -> Vec<BodyLit> {
    let mut steps: Vec<Term> = Vec::new();
    for l in body {
        if let GoalLit::Fluent { step, .. } = l {
            let term = match step {
                Step::End => continue,
                Step::At(n) => Term::Int(*n),
                Step::Var(v) => Term::var(v.clone()),
            };
            if !steps.contains(&term) {
                steps.push(term);
            }
        }
    }
    steps
        .into_iter()
        .map(|s| BodyLit::Cmp(CompareOp::Le, s, Term::sym("t")))
        .collect()
}

fn step_term(s: &Step) -> Term {
    match s {
        Step::End => Term::sym("t"),
        Step::At(n) => Term::Int(*n),
        Step::Var(v) => Term::var(v.clone()),
    }
}

fn lit_vars(l: &GoalLit, out: &mut Vec<String>) {
    match l {
        GoalLit::Fluent { holds, step, .. } => {
            holds.args.iter().for_each(|a| a.vars(out));
            holds.value.vars(out);
            if let Step::Var(v) = step
                && !out.contains(v)
            {
                out.push(v.clone());
            }
        }
        GoalLit::Sort { term, .. } => term.vars(out),
        GoalLit::Compare(_, a, b) => {
            a.vars(out);
            b.vars(out);
        }
        GoalLit::Goal { .. } => {}
    }
}

/// The names of a check part's atoms.
pub struct Names {
    pub query: String,
    pub goal: String,
    pub refute: String,
    pub fails: String,
}

impl Names {
    pub fn new(tag: &str) -> Names {
        if tag.is_empty() {
            Names {
                query: "query".into(),
                goal: "goal".into(),
                refute: "refute".into(),
                fails: "goal_fails".into(),
            }
        } else {
            Names {
                query: format!("query_{tag}"),
                goal: format!("goal_{tag}"),
                refute: format!("refute_{tag}"),
                fails: format!("goal_fails_{tag}"),
            }
        }
    }
}

/// The body literals of a goal literal; `index` names the helper variable of `c \= v`.
fn goal_lit(d: &Description, l: &GoalLit, names: &Names, index: usize) -> Vec<BodyLit> {
    let sign = |a: Atom, negated: bool| {
        if negated {
            BodyLit::Not(a)
        } else {
            BodyLit::Pos(a)
        }
    };
    match l {
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } if !holds.equal => {
            // `c \= v`: c has some other value. Not so (`not c \= v`), c has the value v,
            // since every fluent has exactly one at every step of a plan.
            if *negated {
                return vec![BodyLit::Pos(holds_atom(
                    d,
                    holds,
                    holds.value.clone(),
                    step_term(step),
                ))];
            }
            let w = Term::var(format!("W_goal{index}"));
            vec![
                BodyLit::Pos(holds_atom(d, holds, w.clone(), step_term(step))),
                BodyLit::Cmp(CompareOp::Ne, w, holds.value.clone()),
            ]
        }
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } => vec![sign(
            holds_atom(d, holds, holds.value.clone(), step_term(step)),
            *negated,
        )],
        GoalLit::Sort {
            sort,
            term,
            negated,
        } => vec![sign(
            Atom::new(d.sorts[*sort].pred.clone(), vec![term.clone()]),
            *negated,
        )],
        GoalLit::Goal { label, negated } => vec![sign(
            Atom::new(names.goal.clone(), vec![label.clone(), Term::sym("t")]),
            *negated,
        )],
        GoalLit::Compare(op, a, b) => vec![BodyLit::Cmp(*op, a.clone(), b.clone())],
    }
}

/// A BC query as the `check(t)` part: each condition holds for all values of its
/// variables, at its step (`maxstep` being `t`).
pub fn query_part(d: &Description, q: &Query, tag: &str) -> Vec<Block> {
    let names = Names::new(tag);
    let query = BodyLit::Pos(Atom::new(names.query.clone(), vec![Term::sym("t")]));
    let mut stmts = vec![Stmt::External {
        atom: Atom::new(names.query.clone(), vec![Term::sym("t")]),
        cond: vec![],
    }];
    let mut add = |cond: &Conditions, at: Term| {
        for l in &cond.lits {
            let mut body = vec![query.clone()];
            body.extend(guards(d, &cond.vars, &cond.guards));
            // The condition is violated when the literal does not hold.
            body.push(match l {
                Lit::Holds(h) if h.equal => {
                    BodyLit::Not(holds_atom(d, h, h.value.clone(), at.clone()))
                }
                Lit::Holds(h) => BodyLit::Pos(holds_atom(d, h, h.value.clone(), at.clone())),
                Lit::Compare(..) => match negate(l.clone()) {
                    Lit::Compare(op, a, b) => BodyLit::Cmp(op, a, b),
                    Lit::Holds(_) => unreachable!("the negation of a comparison is one"),
                },
            });
            stmts.push(Stmt::Rule(Rule {
                head: Head::None,
                body,
            }));
        }
    };
    for (n, cond) in &q.at {
        add(cond, Term::Int(*n as i64));
    }
    for cond in &q.at_end {
        add(cond, Term::sym("t"));
    }
    // A condition at step n asks for a plan of at least n steps: a shorter one has no
    // step n at which it could hold.
    if let Some(last) = q.at.iter().map(|(n, _)| *n).max().filter(|n| *n > 0) {
        stmts.push(Stmt::Rule(Rule {
            head: Head::None,
            body: vec![
                query.clone(),
                BodyLit::Cmp(CompareOp::Lt, Term::sym("t"), Term::Int(last as i64)),
            ],
        }));
    }
    vec![Block {
        comment: format!("Query {}.", q.label),
        stmts,
    }]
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
            .fluent(&fact.atom.pred, &args, None, true, false, "", false)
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

struct GoalParser<'a> {
    text: &'a str,
    d: &'a Description,
    rename: &'a dyn Fn(&str) -> Option<String>,
}

impl<'a> GoalParser<'a> {
    fn error(&self, at: &str, message: impl Into<String>) -> GoalError {
        let offset = (at.as_ptr() as usize)
            .saturating_sub(self.text.as_ptr() as usize)
            .min(self.text.len());
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        GoalError {
            line,
            column,
            message: message.into(),
        }
    }

    fn syntax_error(&self, e: nom::Err<syntax::SyntaxError<'a>>) -> GoalError {
        match e {
            nom::Err::Error(e) | nom::Err::Failure(e) => {
                self.error(e.input, e.expected.into_owned())
            }
            nom::Err::Incomplete(_) => self.error(&self.text[self.text.len()..], "unexpected end"),
        }
    }

    fn rules(&self) -> Result<Vec<GoalRule>, GoalError> {
        syntax::set_base(self.text, 0);
        let full = self.text.trim_end();
        if !full.contains(":-") && !full.ends_with('.') {
            // The shorthand: one conjunction, every fluent at the end.
            let (rest, lits) = self
                .body(self.text, false)
                .map_err(|e| self.syntax_error(e))?;
            let (rest, ()) = syntax::skip(rest).map_err(|e| self.syntax_error(e))?;
            if !rest.is_empty() {
                return Err(self.error(rest, "expected ',' or the end of the goal"));
            }
            let body = self.resolve(lits, false)?;
            return Ok(vec![
                GoalRule {
                    head: Some(Term::Int(1)),
                    body,
                    weak: None,
                },
                GoalRule {
                    head: None,
                    body: vec![GoalLit::Goal {
                        label: Term::Int(1),
                        negated: true,
                    }],
                    weak: None,
                },
            ]);
        }
        let mut rules = Vec::new();
        let mut rest = self.text;
        loop {
            let (r, ()) = syntax::skip(rest).map_err(|e| self.syntax_error(e))?;
            if r.is_empty() {
                break;
            }
            let (r, rule) = self.rule(r)?;
            rules.push(rule);
            rest = r;
        }
        if rules.is_empty() {
            return Err(self.error(self.text, "the goal is empty"));
        }
        if !rules.iter().any(|r| r.head.is_none() && r.weak.is_none()) {
            return Err(self.error(
                self.text,
                "the goal never requires itself: add ':- not goal(1).'",
            ));
        }
        Ok(rules)
    }

    fn rule(&self, i: &'a str) -> Result<(&'a str, GoalRule), GoalError> {
        if let Some(r) = i.strip_prefix(":~") {
            return self.weak(r);
        }
        let (i, head) = if let Some(r) = i.strip_prefix(":-") {
            (r, None)
        } else {
            let (r, head) = syntax::expr(i).map_err(|e| self.syntax_error(e))?;
            let label = match &head.kind {
                TermKind::App(n, args) if n == "goal" && args.len() == 1 => match &args[0].kind {
                    TermKind::Int(n) => Term::Int(*n),
                    TermKind::App(s, a) if a.is_empty() => Term::sym(s.clone()),
                    _ => return Err(self.error(i, "a goal's label is a number or a name")),
                },
                _ => return Err(self.error(i, "a rule of a goal has the head goal(N), or none")),
            };
            let (r, ()) = syntax::skip(r).map_err(|e| self.syntax_error(e))?;
            let Some(r) = r.strip_prefix(":-") else {
                return Err(self.error(r, "expected ':-' after the head"));
            };
            (r, Some(label))
        };
        let (i, lits) = self.body(i, true).map_err(|e| self.syntax_error(e))?;
        let (i, ()) = syntax::skip(i).map_err(|e| self.syntax_error(e))?;
        let Some(i) = i.strip_prefix('.') else {
            return Err(self.error(i, "expected ',' or '.' after a literal"));
        };
        let body = self.resolve(lits, true)?;
        Ok((
            i,
            GoalRule {
                head,
                body,
                weak: None,
            },
        ))
    }

    /// `:~ body. [W]` or `[W@P]`.
    fn weak(&self, i: &'a str) -> Result<(&'a str, GoalRule), GoalError> {
        let (i, lits) = self.body(i, true).map_err(|e| self.syntax_error(e))?;
        let (i, ()) = syntax::skip(i).map_err(|e| self.syntax_error(e))?;
        let Some(i) = i.strip_prefix('.') else {
            return Err(self.error(i, "expected ',' or '.' after a literal"));
        };
        let (i, ()) = syntax::skip(i).map_err(|e| self.syntax_error(e))?;
        let Some(inner) = i.strip_prefix('[') else {
            return Err(self.error(
                i,
                "expected the weight of the weak constraint: [W] or [W@P]",
            ));
        };
        let Some(end) = inner.find(']') else {
            return Err(self.error(i, "expected ']' after the weight"));
        };
        let spec = inner[..end].split(',').next().unwrap_or_default().trim();
        let (w, p) = spec.split_once('@').unwrap_or((spec, "0"));
        let (Ok(w), Ok(p)) = (w.trim().parse::<i64>(), p.trim().parse::<i64>()) else {
            return Err(self.error(
                inner,
                "a weight is a number, with @ and a number for its priority",
            ));
        };
        let body = self.resolve(lits, true)?;
        Ok((
            &inner[end + 1..],
            GoalRule {
                head: None,
                body,
                weak: Some((w, p)),
            },
        ))
    }

    /// Literals separated by ',' (or '&'), each possibly under `not`.
    #[allow(clippy::type_complexity)]
    fn body(&self, i: &'a str, _with_steps: bool) -> R<'a, Vec<(bool, &'a str, ast::Literal)>> {
        let mut out = Vec::new();
        let mut i = i;
        loop {
            let (r, ()) = syntax::skip(i)?;
            let at = r;
            let (r, negated) = match syntax::ident_raw(r) {
                Ok((after, "not")) => (after, true),
                _ => (r, false),
            };
            let (r, lit) = literal(r)?;
            out.push((negated, at, lit));
            let (r2, ()) = syntax::skip(r)?;
            if let Some(r3) = r2.strip_prefix(',').or_else(|| r2.strip_prefix('&')) {
                i = r3;
            } else {
                return Ok((r, out));
            }
        }
    }

    fn resolve(
        &self,
        lits: Vec<(bool, &'a str, ast::Literal)>,
        with_steps: bool,
    ) -> Result<Vec<GoalLit>, GoalError> {
        let mut out = Vec::new();
        let mut bound = BTreeSet::new();
        let mut used: Vec<(String, &'a str)> = Vec::new();
        for (negated, at, lit) in lits {
            let g = self.lit(negated, at, lit, with_steps)?;
            let mut vars = Vec::new();
            match &g {
                GoalLit::Fluent { holds, step, .. } => {
                    holds.args.iter().for_each(|a| a.vars(&mut vars));
                    holds.value.vars(&mut vars);
                    if let Step::Var(v) = step {
                        vars.push(v.clone());
                    }
                }
                GoalLit::Sort { term, .. } => term.vars(&mut vars),
                GoalLit::Compare(_, a, b) => {
                    a.vars(&mut vars);
                    b.vars(&mut vars);
                }
                GoalLit::Goal { .. } => {}
            }
            let positive = matches!(
                &g,
                GoalLit::Fluent { negated: false, .. } | GoalLit::Sort { negated: false, .. }
            );
            for v in vars {
                if positive {
                    bound.insert(v);
                } else {
                    used.push((v, at));
                }
            }
            out.push(g);
        }
        for (v, at) in used {
            if !bound.contains(&v) {
                return Err(self.error(
                    at,
                    format!(
                        "variable {v} must also appear in a fluent or sort that is not negated"
                    ),
                ));
            }
        }
        Ok(out)
    }

    fn lit(
        &self,
        negated: bool,
        at: &'a str,
        lit: ast::Literal,
        with_steps: bool,
    ) -> Result<GoalLit, GoalError> {
        match lit {
            ast::Literal::Atom {
                term,
                negated: tilde,
                ..
            } => {
                let TermKind::App(name, args) = &term.kind else {
                    return Err(self.error(at, "expected a fluent or a sort"));
                };
                if name == "goal" && args.len() == 1 {
                    return Ok(GoalLit::Goal {
                        label: self.term(&args[0], at)?,
                        negated,
                    });
                }
                if args.len() == 1
                    && let Some(sort) = self.d.sort(name)
                    && !tilde
                {
                    return Ok(GoalLit::Sort {
                        sort,
                        term: self.term(&args[0], at)?,
                        negated,
                    });
                }
                self.fluent(name, args, None, !tilde, negated, at, with_steps)
            }
            ast::Literal::Compare { op, lhs, rhs, .. } => {
                if let TermKind::App(name, args) = &lhs.kind
                    && self.d.const_index.contains_key(&(name.clone(), args.len()))
                    && matches!(op, CompareOp::Eq | CompareOp::Ne)
                {
                    return self.fluent(
                        name,
                        args,
                        Some(&rhs),
                        op == CompareOp::Eq,
                        negated,
                        at,
                        false,
                    );
                }
                if negated {
                    return Err(self.error(at, "write the opposite comparison instead of 'not'"));
                }
                Ok(GoalLit::Compare(
                    op,
                    self.term(&lhs, at)?,
                    self.term(&rhs, at)?,
                ))
            }
            ast::Literal::True(_) | ast::Literal::False(_) => {
                Err(self.error(at, "expected a fluent, a sort or a comparison"))
            }
            _ => Err(self.error(
                at,
                "a goal takes literals, not formulas of connectives; write each case as a goal of its own",
            )),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn fluent(
        &self,
        name: &str,
        args: &[ast::Term],
        value: Option<&ast::Term>,
        positive: bool,
        negated: bool,
        at: &'a str,
        with_steps: bool,
    ) -> Result<GoalLit, GoalError> {
        let n = args.len();
        let renamed = (self.rename)(name);
        let name = renamed.as_deref().unwrap_or(name);
        let lookup = |arity: usize| self.d.const_index.get(&(name.to_string(), arity)).copied();
        let boolean = |c: usize| self.d.constants[c].is_boolean(self.d);
        // How many arguments are the fluent's own, and whether a value and a step follow.
        let (c, own, has_value, has_step) = if value.is_some() {
            match lookup(n) {
                Some(c) => (c, n, false, false),
                None => return Err(self.unknown(name, at)),
            }
        } else if with_steps {
            match (
                n.checked_sub(1).and_then(lookup),
                n.checked_sub(2).and_then(lookup),
            ) {
                (Some(c), _) if boolean(c) => (c, n - 1, false, true),
                (_, Some(c)) if !boolean(c) => (c, n - 2, true, true),
                _ => {
                    return Err(match lookup(n) {
                        Some(_) => self.error(at, format!("{name} needs its step last: maxstep, a number or a variable such as T1")),
                        None => self.unknown(name, at),
                    });
                }
            }
        } else {
            match (lookup(n), n.checked_sub(1).and_then(lookup)) {
                (Some(c), _) if boolean(c) => (c, n, false, false),
                (_, Some(c)) if !boolean(c) => (c, n - 1, true, false),
                (Some(c), _) => {
                    return Err(self.error(
                        at,
                        format!(
                            "{} is not Boolean: give its value, as in {name} = V",
                            self.d.constants[c].name
                        ),
                    ));
                }
                _ => return Err(self.unknown(name, at)),
            }
        };
        let constant = &self.d.constants[c];
        if constant.kind == ConstKind::Rigid && has_step {
            return Err(self.error(at, format!("{name} is rigid: it has no step")));
        }
        let mut targs = Vec::new();
        for (i, a) in args[..own].iter().enumerate() {
            let t = self.term(a, at)?;
            self.fits(&t, constant.args[i], at, || {
                format!("argument {} of {name}", i + 1)
            })?;
            targs.push(t);
        }
        let value_term = match value {
            Some(v) => Some(self.term(v, at)?),
            None if has_value => Some(self.term(&args[own], at)?),
            None => None,
        };
        let value_term = match value_term {
            Some(v) => {
                self.fits(&v, constant.value, at, || format!("the value of {name}"))?;
                v
            }
            None => Term::sym(if positive { "true" } else { "false" }),
        };
        let step = if has_step {
            let s = &args[n - 1];
            match &s.kind {
                TermKind::App(m, a) if m == "maxstep" && a.is_empty() => Step::End,
                TermKind::Int(k) => Step::At(*k),
                TermKind::Var(v) => Step::Var(v.clone()),
                _ => return Err(self.error(at, "a step is maxstep, a number, or a variable")),
            }
        } else {
            Step::End
        };
        let equal = value.is_none() || positive;
        Ok(GoalLit::Fluent {
            holds: Holds {
                constant: c,
                args: targs,
                value: value_term,
                equal,
            },
            step,
            negated,
        })
    }

    fn fits(
        &self,
        t: &Term,
        sort: usize,
        at: &'a str,
        place: impl Fn() -> String,
    ) -> Result<(), GoalError> {
        if t.is_ground() && !self.d.has_object(sort, t) {
            return Err(self.error(
                at,
                format!(
                    "{t} is not a {}, as {} must be",
                    self.d.sorts[sort].name,
                    place()
                ),
            ));
        }
        Ok(())
    }

    fn unknown(&self, name: &str, at: &'a str) -> GoalError {
        let mut candidates: Vec<String> = self.d.constants.iter().map(|c| c.name.clone()).collect();
        candidates.extend(self.d.sort_index.keys().cloned());
        match suggest(name, candidates) {
            Some(s) => self.error(
                at,
                format!("unknown fluent or sort {name}; did you mean {s}?"),
            ),
            None => self.error(at, format!("unknown fluent or sort {name}")),
        }
    }

    fn term(&self, t: &ast::Term, at: &'a str) -> Result<Term, GoalError> {
        Ok(match &t.kind {
            TermKind::Var(v) => Term::var(v.clone()),
            TermKind::Int(n) => Term::Int(*n),
            TermKind::App(n, args) if n == "maxstep" && args.is_empty() => Term::sym("t"),
            TermKind::App(n, args) => {
                let args = args
                    .iter()
                    .map(|a| self.term(a, at))
                    .collect::<Result<Vec<_>, _>>()?;
                let term = Term::app(n.clone(), args);
                if term.is_ground()
                    && !self.d.sorts.iter().any(|s| s.objects.contains(&term))
                    && !["true", "false", "none"].contains(&n.as_str())
                {
                    let candidates = self
                        .d
                        .sorts
                        .iter()
                        .flat_map(|s| s.objects.iter().map(ToString::to_string));
                    return Err(match suggest(&term.to_string(), candidates) {
                        Some(s) => {
                            self.error(at, format!("unknown object {term}; did you mean {s}?"))
                        }
                        None => self.error(at, format!("unknown object {term}")),
                    });
                }
                term
            }
            TermKind::Binary(op, a, b) => Term::Bin(
                *op,
                Box::new(self.term(a, at)?),
                Box::new(self.term(b, at)?),
            ),
            TermKind::Minus(a) => Term::Neg(Box::new(self.term(a, at)?)),
            TermKind::Abs(a) => Term::Abs(Box::new(self.term(a, at)?)),
            TermKind::Param(p) => {
                return Err(self.error(at, format!("{p} is a macro's parameter; a goal has none")));
            }
            TermKind::Range(..) => return Err(self.error(at, "a range cannot appear in a goal")),
        })
    }

    fn facts(&self) -> Result<Vec<Fact>, GoalError> {
        syntax::set_base(self.text, 0);
        let mut out = Vec::new();
        let mut rest = self.text;
        loop {
            let (r, ()) = syntax::skip(rest).map_err(|e| self.syntax_error(e))?;
            if r.is_empty() {
                return Ok(out);
            }
            let (r, holds) = match r.strip_prefix('-') {
                Some(r) => (r, false),
                None => (r, true),
            };
            let at = r;
            let (r, term) = syntax::expr(r).map_err(|e| self.syntax_error(e))?;
            let TermKind::App(name, args) = &term.kind else {
                return Err(self.error(
                    at,
                    "expected a fact such as believeobjloc(pepsi1,diningtable1).",
                ));
            };
            let lit = self.fluent(name, args, None, true, false, at, false)?;
            let GoalLit::Fluent { holds: h, .. } = lit else {
                unreachable!()
            };
            if !h.args.iter().all(Term::is_ground) || !h.value.is_ground() {
                return Err(self.error(at, "a fact has no variables"));
            }
            out.push(Fact {
                constant: h.constant,
                args: h.args,
                value: h.value,
                holds,
            });
            let (r, ()) = syntax::skip(r).map_err(|e| self.syntax_error(e))?;
            let Some(r) = r.strip_prefix('.') else {
                return Err(self.error(r, "expected '.' after a fact"));
            };
            rest = r;
        }
    }
}

fn literal(i: &str) -> R<'_, ast::Literal> {
    // BC's literal grammar reads ASP atoms and comparisons too (`X < Y`, `f(a)`).
    let (i, ()) = syntax::skip(i)?;
    crate::bc::syntax::literal_pub(i)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn domain() -> Description {
        crate::bc::parse_str(
            ":- sorts place >> room; thing >> drink; drink >> pepsi; person.\n\
             :- objects kitchen1 :: room; pepsi1 :: pepsi; alice :: person.\n\
             :- constants obtained(thing, person) :: inertialFluent; roboloc :: inertialFluent(place).\n",
            "d.bc",
        )
        .unwrap()
    }

    #[test]
    fn the_papers_goal_reads() {
        let d = domain();
        let g = Goal::parse(
            "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).",
            &d,
        )
        .unwrap();
        let text = crate::translate::render_blocks(&g.check_part(&d, ""));
        assert!(
            text.contains("goal(1,t) :- h(obtained(O,alice),true,t), pepsi(O)."),
            "{text}"
        );
        assert!(text.contains(":- query(t), not goal(1,t)."), "{text}");
    }

    #[test]
    fn the_shorthand_reads() {
        let d = domain();
        let g = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
        assert_eq!(g.rules.len(), 2);
        let g = Goal::parse("roboloc = kitchen1", &d).unwrap();
        let text = crate::translate::render_blocks(&g.check_part(&d, ""));
        assert!(text.contains("h(roboloc,kitchen1,t)"), "{text}");
    }

    #[test]
    fn a_misspelt_fluent_gets_a_suggestion() {
        let d = domain();
        let e = Goal::parse("obtaned(O,alice), pepsi(O)", &d).unwrap_err();
        assert_eq!(
            e.message,
            "unknown fluent or sort obtaned; did you mean obtained?"
        );
        assert_eq!((e.line, e.column), (1, 1));
    }

    #[test]
    fn an_unbound_variable_is_refused() {
        let d = domain();
        let e = Goal::parse(
            "goal(1) :- not obtained(O,alice,maxstep).\n:- not goal(1).",
            &d,
        )
        .unwrap_err();
        assert!(e.message.contains("variable O"), "{e}");
    }

    #[test]
    fn a_weak_constraint_reads_as_a_preference() {
        let d = domain();
        let g = Goal::parse(
            "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).\n:~ obtained(O,P,T), P != alice. [1@2]",
            &d,
        )
        .unwrap();
        let text = crate::translate::render_blocks(&g.check_part(&d, ""));
        assert!(
            text.contains(":~ query(t), h(obtained(O,P),true,T), P!=alice, T<=t. [1@2,O,P,T]"),
            "{text}"
        );
    }

    #[test]
    fn facts_read_positive_and_negative() {
        let d = domain();
        let f = parse_facts(
            "obtained(pepsi1,alice). -obtained(pepsi1,alice). roboloc(kitchen1).",
            &d,
        )
        .unwrap();
        assert_eq!(f.len(), 3);
        assert!(f[0].holds && !f[1].holds);
        assert_eq!(f[2].value, Term::sym("kitchen1"));
    }
}
