//! Laws: each form of BC brought into the one normal form of [`Law`], and the checks
//! every law must pass.

use super::*;

impl Checker {
    pub(super) fn law(&mut self, law: ast::Law) -> Result<(), BcError> {
        let mut scope = Scope::default();
        let where_ = self.formula(law.where_.as_ref(), &mut scope)?;
        if where_.iter().any(|l| matches!(l, Lit::Holds(_))) {
            return Err(self.err(
                law.where_.as_ref().map_or(law.span, |w| w.span),
                "'where' takes comparisons of variables, not fluents",
            ));
        }
        let span = law.span;
        let mut laws = Vec::new();
        let new = |head, body, ifcons, after, dynamic, choice| Law {
            head,
            body,
            ifcons,
            after,
            dynamic,
            choice,
            vars: BTreeMap::new(),
            guards: BTreeSet::new(),
            span,
        };
        match &law.form {
            LawForm::Basic {
                head,
                if_,
                ifcons,
                after,
            } => {
                let h = match head {
                    ast::Head::Literal(l) => Some(self.head(l, &mut scope)?),
                    ast::Head::False(_) => None,
                };
                let body = self.formula(if_.as_ref(), &mut scope)?;
                let cons = self.formula(ifcons.as_ref(), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                laws.push(new(h, body, cons, aft, after.is_some(), false));
            }
            LawForm::Causes {
                action,
                heads,
                if_,
                ifcons,
            } => {
                let mut after = self.formula(Some(action), &mut scope)?;
                if !after.iter().any(|l| self.is_action(l)) {
                    return Err(self.err(action.span, "expected an action before 'causes'"));
                }
                after.extend(self.formula(if_.as_ref(), &mut scope)?);
                let cons = self.formula(ifcons.as_ref(), &mut scope)?;
                for l in &heads.literals {
                    let h = self.head(l, &mut scope)?;
                    laws.push(new(
                        Some(h),
                        vec![],
                        cons.clone(),
                        after.clone(),
                        true,
                        false,
                    ));
                }
            }
            LawForm::Default { head, if_, after } => {
                let h = self.head(head, &mut scope)?;
                let body = self.formula(if_.as_ref(), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                laws.push(new(Some(h), body, vec![], aft, after.is_some(), true));
            }
            LawForm::Nonexecutable { action, if_ } => {
                let mut after = self.formula(Some(action), &mut scope)?;
                if !after.iter().any(|l| self.is_action(l)) {
                    return Err(self.err(action.span, "expected an action after 'nonexecutable'"));
                }
                after.extend(self.formula(if_.as_ref(), &mut scope)?);
                laws.push(new(None, vec![], vec![], after, true, false));
            }
            LawForm::Impossible { body, after } => {
                let b = self.formula(Some(body), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                laws.push(new(None, b, vec![], aft, after.is_some(), false));
            }
            LawForm::Constraint { body, after } => {
                // `constraint F` is `false if ~F`; for a conjunction, one law a conjunct.
                let b = self.formula(Some(body), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                for l in b {
                    laws.push(new(
                        None,
                        vec![negate(l)],
                        vec![],
                        aft.clone(),
                        after.is_some(),
                        false,
                    ));
                }
            }
            LawForm::Inertial(terms) | LawForm::Exogenous(terms) => {
                let inertial = matches!(law.form, LawForm::Inertial(_));
                for t in terms {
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
                    let mut s = Scope {
                        vars: scope.vars.clone(),
                        guards: BTreeSet::new(),
                    };
                    let value_var = "V_value";
                    let h = self.holds_args(t, c, &mut s)?;
                    s.vars.insert(value_var.into(), self.d.constants[c].value);
                    let mut l = if inertial {
                        new(
                            Some(h.clone()),
                            vec![],
                            vec![],
                            vec![Lit::Holds(h)],
                            true,
                            true,
                        )
                    } else {
                        new(Some(h), vec![], vec![], vec![], false, true)
                    };
                    l.vars = s.vars;
                    l.guards = s.guards;
                    self.finish(l, &where_)?;
                }
                return Ok(());
            }
            LawForm::NoConcurrency => {
                self.d.noconcurrency = true;
                return Ok(());
            }
        }
        for mut l in laws {
            l.vars = scope.vars.clone();
            l.guards = scope.guards.clone();
            self.finish(l, &where_)?;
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

    /// The checks every law must pass, then the law joins the description.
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
        self.d.laws.push(law);
        Ok(())
    }
}
