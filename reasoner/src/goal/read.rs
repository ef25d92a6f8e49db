//! Reading goals and facts from text (the edges: `steward plan --goal`, the memory
//! file) and resolving their literals, written or typed, against a description.

use super::{Fact, GoalError, GoalLit, GoalRule, Step};
use crate::asp::{CompareOp, Term};
use crate::bc::ast::{self, TermKind};
use crate::bc::model::{ConstKind, Description, Holds};
use crate::bc::suggest;
use crate::bc::syntax::{self, Cursor, R};
use std::collections::BTreeSet;

pub(super) struct GoalParser<'a> {
    pub(super) text: &'a str,
    pub(super) d: &'a Description,
    pub(super) rename: &'a dyn Fn(&str) -> Option<String>,
}

impl<'a> GoalParser<'a> {
    /// The start of the text, where the parser sets out.
    fn start(&self) -> Cursor<'a> {
        Cursor::new(self.text, 0)
    }

    pub(super) fn error(&self, at: Cursor<'_>, message: impl Into<String>) -> GoalError {
        let offset = at.offset().min(self.text.len());
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        GoalError {
            line,
            column,
            message: message.into(),
        }
    }

    pub(super) fn syntax_error(&self, e: nom::Err<syntax::SyntaxError<'a>>) -> GoalError {
        match e {
            nom::Err::Error(e) | nom::Err::Failure(e) => {
                self.error(e.input, e.expected.into_owned())
            }
            nom::Err::Incomplete(_) => {
                let end = self.start().advance(self.text.len());
                self.error(end, "unexpected end")
            }
        }
    }

    pub(super) fn rules(&self) -> Result<Vec<GoalRule>, GoalError> {
        let full = self.text.trim_end();
        if !full.contains(":-") && !full.ends_with('.') {
            // The shorthand: one conjunction, every fluent at the end.
            let (rest, lits) = self
                .body(self.start(), false)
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
        let mut rest = self.start();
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
            return Err(self.error(self.start(), "the goal is empty"));
        }
        if !rules.iter().any(|r| r.head.is_none() && r.weak.is_none()) {
            return Err(self.error(
                self.start(),
                "the goal never requires itself: add ':- not goal(1).'",
            ));
        }
        Ok(rules)
    }

    pub(super) fn rule(&self, i: Cursor<'a>) -> Result<(Cursor<'a>, GoalRule), GoalError> {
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
    pub(super) fn weak(&self, i: Cursor<'a>) -> Result<(Cursor<'a>, GoalRule), GoalError> {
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
            inner.advance(end + 1),
            GoalRule {
                head: None,
                body,
                weak: Some((w, p)),
            },
        ))
    }

    /// Literals separated by ',' (or '&'), each possibly under `not`.
    #[allow(clippy::type_complexity)]
    pub(super) fn body(
        &self,
        i: Cursor<'a>,
        _with_steps: bool,
    ) -> R<'a, Vec<(bool, Cursor<'a>, ast::Literal)>> {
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

    pub(super) fn resolve(
        &self,
        lits: Vec<(bool, Cursor<'a>, ast::Literal)>,
        with_steps: bool,
    ) -> Result<Vec<GoalLit>, GoalError> {
        let mut out = Vec::new();
        let mut bound = BTreeSet::new();
        let mut used: Vec<(String, Cursor<'a>)> = Vec::new();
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

    pub(super) fn lit(
        &self,
        negated: bool,
        at: Cursor<'a>,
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
    pub(super) fn fluent(
        &self,
        name: &str,
        args: &[ast::Term],
        value: Option<&ast::Term>,
        positive: bool,
        negated: bool,
        at: Cursor<'a>,
        with_steps: bool,
    ) -> Result<GoalLit, GoalError> {
        let renamed = (self.rename)(name);
        let name = renamed.as_deref().unwrap_or(name);
        let shape = self.shape(name, args.len(), value.is_some(), with_steps, at)?;
        let constant = &self.d.constants[shape.constant];
        if constant.kind == ConstKind::Rigid && shape.has_step {
            return Err(self.error(at, format!("{name} is rigid: it has no step")));
        }
        let mut targs = Vec::new();
        for (i, a) in args[..shape.own].iter().enumerate() {
            let t = self.term(a, at)?;
            self.fits(&t, constant.args[i], at, || {
                format!("argument {} of {name}", i + 1)
            })?;
            targs.push(t);
        }
        let value_term = match value {
            Some(v) => Some(self.term(v, at)?),
            None if shape.has_value => Some(self.term(&args[shape.own], at)?),
            None => None,
        };
        let value_term = match value_term {
            Some(v) => {
                self.fits(&v, constant.value, at, || format!("the value of {name}"))?;
                v
            }
            None => Term::sym(if positive { "true" } else { "false" }),
        };
        let step = if shape.has_step {
            self.step(&args[args.len() - 1], at)?
        } else {
            Step::End
        };
        Ok(GoalLit::Fluent {
            holds: Holds {
                constant: shape.constant,
                args: targs,
                value: value_term,
                equal: value.is_none() || positive,
            },
            step,
            negated,
        })
    }

    /// Which constant `name` with `n` arguments written is, and how its arguments read:
    /// its own, then (Boolean or not, with `= V` or without) its value, then, `with_steps`,
    /// its step.
    fn shape(
        &self,
        name: &str,
        n: usize,
        valued: bool,
        with_steps: bool,
        at: Cursor<'a>,
    ) -> Result<Shape, GoalError> {
        let lookup = |arity: usize| self.d.const_index.get(&(name.to_string(), arity)).copied();
        let boolean = |c: usize| self.d.constants[c].is_boolean(self.d);
        let shape = |constant, own, has_value, has_step| Shape {
            constant,
            own,
            has_value,
            has_step,
        };
        if valued {
            return match lookup(n) {
                Some(c) => Ok(shape(c, n, false, false)),
                None => Err(self.unknown(name, at)),
            };
        }
        if with_steps {
            return match (
                n.checked_sub(1).and_then(lookup),
                n.checked_sub(2).and_then(lookup),
            ) {
                (Some(c), _) if boolean(c) => Ok(shape(c, n - 1, false, true)),
                (_, Some(c)) if !boolean(c) => Ok(shape(c, n - 2, true, true)),
                _ => Err(match lookup(n) {
                    Some(_) => self.error(
                        at,
                        format!(
                            "{name} needs its step last: maxstep, a number or a variable such as T1"
                        ),
                    ),
                    None => self.unknown(name, at),
                }),
            };
        }
        match (lookup(n), n.checked_sub(1).and_then(lookup)) {
            (Some(c), _) if boolean(c) => Ok(shape(c, n, false, false)),
            (_, Some(c)) if !boolean(c) => Ok(shape(c, n - 1, true, false)),
            (Some(c), _) => Err(self.error(
                at,
                format!(
                    "{} is not Boolean: give its value, as in {name} = V",
                    self.d.constants[c].name
                ),
            )),
            _ => Err(self.unknown(name, at)),
        }
    }

    /// The step a fluent's last argument gives.
    fn step(&self, s: &ast::Term, at: Cursor<'a>) -> Result<Step, GoalError> {
        match &s.kind {
            TermKind::App(m, a) if m == "maxstep" && a.is_empty() => Ok(Step::End),
            TermKind::Int(k) => Ok(Step::At(*k)),
            TermKind::Var(v) => Ok(Step::Var(v.clone())),
            _ => Err(self.error(at, "a step is maxstep, a number, or a variable")),
        }
    }

    pub(super) fn fits(
        &self,
        t: &Term,
        sort: usize,
        at: Cursor<'a>,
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

    pub(super) fn unknown(&self, name: &str, at: Cursor<'a>) -> GoalError {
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

    pub(super) fn term(&self, t: &ast::Term, at: Cursor<'a>) -> Result<Term, GoalError> {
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

    pub(super) fn facts(&self) -> Result<Vec<Fact>, GoalError> {
        let mut out = Vec::new();
        let mut rest = self.start();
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

/// How a fluent's arguments as written read: the constant, how many arguments are its
/// own, and whether a value and a step follow them.
struct Shape {
    constant: usize,
    own: usize,
    has_value: bool,
    has_step: bool,
}

fn literal(i: Cursor<'_>) -> R<'_, ast::Literal> {
    // BC's literal grammar reads ASP atoms and comparisons too (`X < Y`, `f(a)`).
    let (i, ()) = syntax::skip(i)?;
    crate::bc::syntax::literal_pub(i)
}
