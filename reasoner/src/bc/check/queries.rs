//! Queries and the conditions they, and `:- initial`, hold.

use super::formulas::F;
use super::*;

impl Checker {
    /// The literals a query condition or `:- initial` holds, each for all values of
    /// its variables. In a query, a conjunct of connectives (`p ++ q`, `[\/X | F]`) is
    /// one literal of a fluent of the checker's own that holds exactly where it does.
    pub(super) fn conditions(
        &mut self,
        f: &ast::Formula,
        what: &str,
    ) -> Result<Conditions, BcError> {
        let initial = what == "the initial state";
        let mut scope = Scope::default();
        let mut lits = Vec::new();
        for l in &f.literals {
            match self.tree_of(l, &mut scope)? {
                F::Lit(lit) => lits.push(lit),
                F::True => {}
                _ if initial => {
                    return Err(self.err(
                        l.span(),
                        "the initial state takes literals (c, ~c, c = v, c \\= v), not formulas of connectives: it is a set of values, not a condition",
                    ));
                }
                compound => {
                    let h = self.formula_fluent(&compound, l.span(), &scope)?;
                    lits.push(Lit::Holds(h));
                }
            }
        }
        if let Some(Lit::Holds(h)) = lits.iter().find(|l| self.is_action(l))
            && initial
        {
            return Err(self.err(
                f.span,
                format!(
                    "{} is an action; {what} holds fluents only",
                    self.d.constants[h.constant].name
                ),
            ));
        }
        let mut used = Vec::new();
        for l in &lits {
            match l {
                Lit::Holds(h) => {
                    h.args.iter().for_each(|a| a.vars(&mut used));
                    h.value.vars(&mut used);
                }
                Lit::Compare(_, a, b) => {
                    a.vars(&mut used);
                    b.vars(&mut used);
                }
            }
        }
        scope.vars.retain(|v, _| used.contains(v));
        scope.guards.retain(|(t, _)| {
            let mut vs = Vec::new();
            t.vars(&mut vs);
            vs.iter().all(|v| used.contains(v))
        });
        Ok(Conditions {
            lits,
            vars: scope.vars,
            guards: scope.guards,
        })
    }

    pub(super) fn query(&mut self, q: ast::Query) -> Result<(), BcError> {
        let label = q.items.iter().find_map(|i| match i {
            ast::QueryItem::Label(n) => Some(n.text.clone()),
            _ => None,
        });
        // Cplus2ASP numbers the queries without a label from 0.
        let label = label.unwrap_or_else(|| {
            self.unlabelled += 1;
            (self.unlabelled - 1).to_string()
        });
        let mut query = Query {
            label,
            min_step: 0,
            max_step: None,
            at: vec![],
            at_end: vec![],
            span: q.span,
        };
        for item in &q.items {
            match item {
                ast::QueryItem::Label(_) => {}
                ast::QueryItem::MaxStep { low, high, span } => {
                    (query.min_step, query.max_step) = self.max_step(low, high, *span)?;
                }
                ast::QueryItem::Condition { step, formula } => {
                    let cond = self.conditions(formula, "a query condition")?;
                    match step {
                        ast::QueryStep::MaxStep => query.at_end.push(cond),
                        ast::QueryStep::At(t) => {
                            let n = self.int(t)?;
                            let Ok(n) = u32::try_from(n) else {
                                return Err(self.err(
                                    t.span,
                                    format!("steps count from 0 up to {}, not {n}", u32::MAX),
                                ));
                            };
                            query.at.push((n, cond));
                        }
                    }
                }
            }
        }
        if self.d.queries.iter().any(|x| x.label == query.label) {
            return Err(self.err(q.span, format!("query '{}' declared twice", query.label)));
        }
        self.d.queries.push(query);
        Ok(())
    }

    /// The horizons of `maxstep :: low..high`; `None` above for `..infinity`, which
    /// leaves the bound to the planner.
    fn max_step(
        &self,
        low: &ast::Term,
        high: &ast::StepBound,
        span: Span,
    ) -> Result<(u32, Option<u32>), BcError> {
        let lo = self.int(low)?;
        let hi = match high {
            ast::StepBound::Exactly => Some(lo),
            ast::StepBound::To(h) => Some(self.int(h)?),
            ast::StepBound::Infinity => None,
        };
        let shown = hi.map_or("infinity".to_string(), |h| h.to_string());
        let min = u32::try_from(lo);
        let max = hi.map(u32::try_from).transpose();
        let (Ok(min), Ok(max)) = (min, max) else {
            return Err(self.err(
                span,
                format!(
                    "maxstep must be a range of steps from 0 up to {}, not {lo}..{shown}",
                    u32::MAX
                ),
            ));
        };
        if max.is_some_and(|m| m < min) {
            return Err(self.err(
                span,
                format!("maxstep must be a range of steps from 0 up, not {lo}..{shown}"),
            ));
        }
        Ok((min, max))
    }

    /// `:- show ...` or `:- hide ...`: each atom a constant, with variables for any of
    /// its arguments, and a value if it gives one.
    pub(super) fn show(&mut self, hide: bool, atoms: Option<Vec<Literal>>) -> Result<(), BcError> {
        let Some(atoms) = atoms else {
            self.d.show.push(ShowRule {
                show: !hide,
                pattern: None,
            });
            return Ok(());
        };
        for l in &atoms {
            let (term, value, negated) = match l {
                Literal::Atom { term, negated, .. } => (term, None, *negated),
                Literal::Compare {
                    op: CompareOp::Eq,
                    lhs,
                    rhs,
                    ..
                } => (lhs, Some(rhs), false),
                other => {
                    return Err(self.err(
                        other.span(),
                        "':- show' and ':- hide' take constants: c, d(X), ~e, f = v",
                    ));
                }
            };
            let Some(c) = self.constant_of(term) else {
                return Err(self.err(
                    term.span,
                    "':- show' and ':- hide' take constants: c, d(X), ~e, f = v",
                ));
            };
            let mut scope = Scope::default();
            let holds = match value {
                Some(v) => self.holds(term, c, Some(v), true, l.span(), &mut scope)?,
                None if self.d.constants[c].is_boolean(&self.d) => {
                    let mut h = self.holds(term, c, None, true, l.span(), &mut scope)?;
                    if negated {
                        h.value = Term::sym("false");
                    }
                    h
                }
                None => {
                    let h = self.holds_args(term, c, &mut scope)?;
                    Holds {
                        value: Term::var("_"),
                        ..h
                    }
                }
            };
            let any_value = value.is_none() && !self.d.constants[c].is_boolean(&self.d);
            self.d.show.push(ShowRule {
                show: !hide,
                pattern: Some(ShowPattern {
                    constant: self.d.constants[c].name.clone(),
                    args: holds.args,
                    value: (!any_value).then_some(holds.value),
                    vars: scope.vars,
                }),
            });
        }
        Ok(())
    }
}
