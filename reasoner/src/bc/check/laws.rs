//! Laws: each form of BC brought into the one normal form of [`Law`], and the checks
//! every law must pass. A law whose formulas split into cases (`++`, and the rest of
//! `formulas`) becomes one law a case.

use super::formulas::{F, Place};
use super::*;

/// A law with its parts checked, before they are split into cases.
struct Parts {
    /// One law for each head (`causes` may have several); `None` is `false`.
    heads: Vec<Option<Holds>>,
    body: Option<(F, Span)>,
    ifcons: Option<(F, Span)>,
    after: Option<(F, Span)>,
    dynamic: bool,
    choice: bool,
}

impl Checker {
    pub(super) fn law(&mut self, law: ast::Law) -> Result<(), BcError> {
        let mut scope = Scope::default();
        let where_ = match &law.where_ {
            Some(w) => Some((self.tree(w, &mut scope)?, w.span)),
            None => None,
        };
        let parts = match &law.form {
            LawForm::Inertial(choice) | LawForm::Exogenous(choice) => {
                let inertial = matches!(law.form, LawForm::Inertial(_));
                return self.inertial(choice, inertial, where_, law.span, scope);
            }
            LawForm::NoConcurrency => {
                self.d.noconcurrency = true;
                return Ok(());
            }
            form => self.parts(form, &mut scope)?,
        };
        let wheres = self.wheres(where_.as_ref(), &scope)?;
        self.assemble(parts, &wheres, law.span, &scope)
    }

    /// The heads and formulas of a law of any form but `inertial`, `exogenous` and
    /// `noconcurrency`.
    fn parts(&mut self, form: &LawForm, scope: &mut Scope) -> Result<Parts, BcError> {
        let tree = |c: &Self, f: &Option<ast::Formula>, scope: &mut Scope| match f {
            Some(f) => Ok::<_, BcError>(Some((c.tree(f, scope)?, f.span))),
            None => Ok(None),
        };
        let mut p = Parts {
            heads: vec![None],
            body: None,
            ifcons: None,
            after: None,
            dynamic: false,
            choice: false,
        };
        match form {
            LawForm::Basic {
                head,
                if_,
                ifcons,
                after,
            } => {
                if let ast::Head::Literal(l) = head {
                    p.heads = vec![Some(self.head(l, scope)?)];
                }
                p.body = tree(self, if_, scope)?;
                p.ifcons = tree(self, ifcons, scope)?;
                p.after = tree(self, after, scope)?;
                p.dynamic = after.is_some();
            }
            LawForm::Causes {
                action,
                heads,
                if_,
                ifcons,
            } => {
                p.after = Some(self.action_and(action, if_, "before 'causes'", scope)?);
                p.ifcons = tree(self, ifcons, scope)?;
                p.heads = heads
                    .literals
                    .iter()
                    .map(|l| self.head(l, scope).map(Some))
                    .collect::<Result<_, _>>()?;
                p.dynamic = true;
            }
            LawForm::Default { head, if_, after } => {
                p.heads = vec![Some(self.head(head, scope)?)];
                p.body = tree(self, if_, scope)?;
                p.after = tree(self, after, scope)?;
                p.dynamic = after.is_some();
                p.choice = true;
            }
            LawForm::Nonexecutable { action, if_ } => {
                p.after = Some(self.action_and(action, if_, "after 'nonexecutable'", scope)?);
                p.dynamic = true;
            }
            LawForm::Impossible { body, after } => {
                p.body = tree(self, &Some(body.clone()), scope)?;
                p.after = tree(self, after, scope)?;
                p.dynamic = after.is_some();
            }
            LawForm::Constraint { body, after } => {
                // `constraint F` is `false if -F`.
                let f = self.tree(body, scope)?;
                p.body = Some((F::Not(Box::new(f), body.span), body.span));
                p.after = tree(self, after, scope)?;
                p.dynamic = after.is_some();
            }
            LawForm::Inertial(_) | LawForm::Exogenous(_) | LawForm::NoConcurrency => {
                unreachable!("law() handles these")
            }
        }
        Ok(p)
    }

    /// `A & G` for `A causes F if G` and `nonexecutable A if G`: `A` must name an
    /// action.
    fn action_and(
        &self,
        action: &ast::Formula,
        if_: &Option<ast::Formula>,
        place: &str,
        scope: &mut Scope,
    ) -> Result<(F, Span), BcError> {
        let a = self.tree(action, scope)?;
        if !self.mentions_action(&a) {
            return Err(self.err(action.span, format!("expected an action {place}")));
        }
        let mut span = action.span;
        let f = match if_ {
            Some(g) => {
                span = span.to(g.span);
                F::And(vec![a, self.tree(g, scope)?])
            }
            None => a,
        };
        Ok((f, span))
    }

    fn mentions_action(&self, f: &F) -> bool {
        match f {
            F::Lit(l) => self.is_action(l),
            F::Valued(_, _, h, _) => self.is_action(&Lit::Holds(h.clone())),
            F::True | F::False => false,
            F::And(ps) | F::Or(ps) => ps.iter().any(|p| self.mentions_action(p)),
            F::Not(a, _) | F::Exists(_, _, a) | F::Forall(_, _, a, _) => self.mentions_action(a),
            F::Implies(a, b, _) | F::Equiv(a, b, _) => {
                self.mentions_action(a) || self.mentions_action(b)
            }
        }
    }

    /// The cases of a `where` clause: comparisons only.
    fn wheres(&mut self, w: Option<&(F, Span)>, scope: &Scope) -> Result<Vec<Vec<Lit>>, BcError> {
        let Some((f, span)) = w else {
            return Ok(vec![vec![]]);
        };
        let cases = self.cases(f, Place::Settled, *span, scope)?;
        if cases.iter().flatten().any(|l| matches!(l, Lit::Holds(_))) {
            return Err(self.err(*span, "'where' takes comparisons of variables, not fluents"));
        }
        Ok(cases)
    }

    /// One law for each head and each case of the law's formulas.
    fn assemble(
        &mut self,
        p: Parts,
        wheres: &[Vec<Lit>],
        span: Span,
        scope: &Scope,
    ) -> Result<(), BcError> {
        let body_place = if p.heads.iter().any(Option::is_some) {
            Place::If
        } else {
            Place::Settled
        };
        let split = |c: &mut Self, part: &Option<(F, Span)>, place: Place| match part {
            Some((f, s)) => c.cases(f, place, *s, scope),
            None => Ok(vec![vec![]]),
        };
        let bodies = split(self, &p.body, body_place)?;
        let ifconses = split(self, &p.ifcons, Place::Settled)?;
        let afters = split(self, &p.after, Place::Settled)?;
        let cases = bodies.len() * ifconses.len() * afters.len() * wheres.len();
        if cases > super::formulas::MAX_CASES {
            return Err(self.err(
                span,
                format!(
                    "this law splits into {cases} cases, more than {}; write it as several laws",
                    super::formulas::MAX_CASES
                ),
            ));
        }
        for head in &p.heads {
            for body in &bodies {
                for ifcons in &ifconses {
                    for after in &afters {
                        for w in wheres {
                            let law = Law {
                                head: head.clone(),
                                body: body.clone(),
                                ifcons: ifcons.clone(),
                                after: after.clone(),
                                dynamic: p.dynamic,
                                choice: p.choice,
                                vars: scope.vars.clone(),
                                guards: scope.guards.clone(),
                                span,
                            };
                            self.finish(law, w)?;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// `inertial c, d [if G] [after H].` and `exogenous c ...`: a choice of the
    /// constant's value where G holds (and H did), kept from the step before for
    /// `inertial`, free for `exogenous`: `default c = V if G after c = V & H`.
    fn inertial(
        &mut self,
        choice: &ast::Choice,
        inertial: bool,
        where_: Option<(F, Span)>,
        span: Span,
        mut scope: Scope,
    ) -> Result<(), BcError> {
        let mut heads = Vec::new();
        for t in &choice.constants {
            let Some(c) = self.constant_of(t) else {
                return Err(self.err(t.span, "expected a constant"));
            };
            let kind = self.d.constants[c].kind;
            if kind == ConstKind::Action {
                if inertial {
                    return Err(self.err(t.span, "actions cannot be inertial"));
                }
                continue; // actions are exogenous in BC already
            }
            if inertial && !kind.is_fluent() {
                return Err(self.err(t.span, "only fluents can be inertial"));
            }
            heads.push(self.holds_args(t, c, &mut scope)?);
        }
        let if_ = match &choice.if_ {
            Some(f) => Some((self.tree(f, &mut scope)?, f.span)),
            None => None,
        };
        let after = match &choice.after {
            Some(f) => Some((self.tree(f, &mut scope)?, f.span)),
            None => None,
        };
        let wheres = self.wheres(where_.as_ref(), &scope)?;
        for h in heads {
            let mut s = Scope {
                vars: scope.vars.clone(),
                guards: scope.guards.clone(),
                ..Scope::default()
            };
            s.vars
                .insert("V_value".into(), self.d.constants[h.constant].value);
            let kept = inertial.then(|| F::Lit(Lit::Holds(h.clone())));
            let after = match (kept, &after) {
                (Some(k), Some((a, sp))) => Some((F::And(vec![k, a.clone()]), *sp)),
                (Some(k), None) => Some((k, span)),
                (None, a) => a.clone(),
            };
            let parts = Parts {
                heads: vec![Some(h)],
                body: if_.clone(),
                ifcons: None,
                dynamic: after.is_some(),
                after,
                choice: true,
            };
            self.assemble(parts, &wheres, span, &s)?;
        }
        Ok(())
    }

    pub(super) fn holds_args(
        &self,
        term: &ast::Term,
        c: ConstId,
        scope: &mut Scope,
    ) -> Result<Holds, BcError> {
        let TermKind::App(_, args) = &term.kind else {
            unreachable!()
        };
        let constant = &self.d.constants[c];
        let mut targs = Vec::new();
        for (i, a) in args.iter().enumerate() {
            let t = self.term(a, scope)?;
            let name = constant.name.clone();
            self.fits(
                &t,
                constant.args[i],
                a.span,
                &|| format!("argument {} of {name}", i + 1),
                scope,
            )?;
            targs.push(t);
        }
        Ok(Holds {
            constant: c,
            args: targs,
            value: Term::var("V_value"),
            equal: true,
        })
    }

    pub(super) fn is_action(&self, l: &Lit) -> bool {
        matches!(l, Lit::Holds(h) if self.d.constants[h.constant].kind == ConstKind::Action)
    }

    /// The checks every law must pass, then the law, with the comparisons of its
    /// `where` case, joins the description, guarding only the variables it uses.
    pub(super) fn finish(&mut self, mut law: Law, where_: &[Lit]) -> Result<(), BcError> {
        let span = law.span;
        if let Some(h) = &law.head {
            let c = &self.d.constants[h.constant];
            if c.kind == ConstKind::Action {
                return Err(self.err(
                    span,
                    format!(
                        "the head of a law must be a fluent; {} is an action",
                        c.name
                    ),
                ));
            }
            if law.dynamic && c.kind == ConstKind::Rigid {
                return Err(self.err(
                    span,
                    format!(
                        "{} is rigid: it cannot change, so it cannot head a dynamic law",
                        c.name
                    ),
                ));
            }
            if law.dynamic && c.kind == ConstKind::SdFluent {
                return Err(self.err(
                    span,
                    format!(
                        "{} is statically determined: only static laws can determine it",
                        c.name
                    ),
                ));
            }
        }
        if law
            .body
            .iter()
            .chain(&law.ifcons)
            .any(|l| self.is_action(l))
        {
            let msg = if law.dynamic {
                "an action belongs after 'after' (or before 'causes'), not in 'if' or 'ifcons'"
            } else {
                "an action in a static law: use 'after' or 'causes'"
            };
            return Err(self.err(span, msg));
        }
        law.body.extend(where_.iter().cloned());
        for part in [&mut law.body, &mut law.ifcons, &mut law.after] {
            dedup(part);
        }
        let used = used_vars(&law);
        law.vars.retain(|v, _| used.contains(v));
        law.guards.retain(|(t, _)| {
            let mut vs = Vec::new();
            t.vars(&mut vs);
            vs.iter().all(|v| used.contains(v))
        });
        self.d.laws.push(law);
        Ok(())
    }
}

/// Keeps the first of literals written more than once in one part of a law: a
/// conjunction means the same with each literal once, and clingo's grounder orders a
/// rule's body in time quadratic in its length (a law of 10,000 copies of one literal
/// took seconds to ground at start).
fn dedup(lits: &mut Vec<Lit>) {
    let mut seen = std::collections::HashSet::with_capacity(lits.len());
    lits.retain(|l| seen.insert(l.clone()));
}

/// The variables a law's literals use: a law split into cases leaves some of the
/// scope's in one case only.
fn used_vars(law: &Law) -> BTreeSet<String> {
    let mut vs = Vec::new();
    let mut add = |h: &Holds| {
        h.args.iter().for_each(|a| a.vars(&mut vs));
        h.value.vars(&mut vs);
    };
    if let Some(h) = &law.head {
        add(h);
    }
    let mut compares = Vec::new();
    for l in law.body.iter().chain(&law.ifcons).chain(&law.after) {
        match l {
            Lit::Holds(h) => add(h),
            Lit::Compare(_, a, b) => compares.push((a, b)),
        }
    }
    for (a, b) in compares {
        a.vars(&mut vs);
        b.vars(&mut vs);
    }
    vs.into_iter().collect()
}
