//! Queries and the conditions they, and `:- initial`, hold.

use super::*;

impl Checker {
    pub(super) fn conditions(&self, f: &ast::Formula, what: &str) -> Result<Conditions, BcError> {
        let mut scope = Scope::default();
        let lits = self.formula(Some(f), &mut scope)?;
        if let Some(Lit::Holds(h)) = lits.iter().find(|l| self.is_action(l))
            && what == "the initial state"
        {
            return Err(self.err(
                f.span,
                format!(
                    "{} is an action; {what} holds fluents only",
                    self.d.constants[h.constant].name
                ),
            ));
        }
        Ok(Conditions {
            lits,
            vars: scope.vars,
            guards: scope.guards,
        })
    }

    pub(super) fn query(&mut self, q: ast::Query) -> Result<(), BcError> {
        let mut query = Query {
            label: (self.d.queries.len() + 1).to_string(),
            min_step: 0,
            max_step: None,
            at: vec![],
            at_end: vec![],
            span: q.span,
        };
        for item in &q.items {
            match item {
                ast::QueryItem::Label(n) => query.label = n.text.clone(),
                ast::QueryItem::MaxStep { low, high, span } => {
                    let lo = self.int(low)?;
                    let hi = match high {
                        Some(h) => self.int(h)?,
                        None => lo,
                    };
                    let (Ok(min), Ok(max)) = (u32::try_from(lo), u32::try_from(hi)) else {
                        return Err(self.err(
                            *span,
                            format!(
                                "maxstep must be a range of steps from 0 up to {}, not {lo}..{hi}",
                                u32::MAX
                            ),
                        ));
                    };
                    if max < min {
                        return Err(self.err(
                            *span,
                            format!("maxstep must be a range of steps from 0 up, not {lo}..{hi}"),
                        ));
                    }
                    query.min_step = min;
                    query.max_step = Some(max);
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
}
