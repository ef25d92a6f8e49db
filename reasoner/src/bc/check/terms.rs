//! Terms and literals: every name resolved to a variable, an object, a constant or a
//! macro, and every argument checked against its sort.

use super::*;

impl Checker {
    pub(super) fn term(&self, t: &ast::Term, scope: &mut Scope) -> Result<Term, BcError> {
        match &t.kind {
            TermKind::Var(v) => {
                if let Some(m) = self.macros.get(v) {
                    return self.term(m, scope);
                }
                let Some((sort, _)) = self.d.variables.get(v) else {
                    return Err(match suggest(v, self.d.variables.keys().cloned()) {
                        Some(s) => self.err(t.span, format!("variable {v} has no sort; did you mean {s}, or to declare it under ':- variables'?")),
                        None => self.err(t.span, format!("variable {v} has no sort; declare it under ':- variables'")),
                    });
                };
                scope.vars.insert(v.clone(), *sort);
                Ok(Term::Var(v.clone()))
            }
            TermKind::Int(n) => Ok(Term::Int(*n)),
            TermKind::App(name, args) => {
                if args.is_empty()
                    && let Some(m) = self.macros.get(name)
                {
                    return self.term(m, scope);
                }
                if self.d.const_index.contains_key(&(name.clone(), args.len())) {
                    return Err(self.err(
                        t.span,
                        format!("the constant {name} stands where a value is expected; compare it instead: {name} = V"),
                    ));
                }
                let args = args
                    .iter()
                    .map(|a| self.term(a, scope))
                    .collect::<Result<Vec<_>, _>>()?;
                let term = Term::app(name.clone(), args);
                if term.is_ground() && !self.is_object(&term) {
                    let mut candidates: Vec<String> =
                        self.all_objects().iter().map(ToString::to_string).collect();
                    candidates.extend(self.d.constants.iter().map(|c| c.name.clone()));
                    return Err(self.unknown(
                        t.span,
                        "object or constant",
                        &term.to_string(),
                        candidates,
                    ));
                }
                Ok(term)
            }
            TermKind::Binary(op, a, b) => Ok(Term::Bin(
                *op,
                Box::new(self.term(a, scope)?),
                Box::new(self.term(b, scope)?),
            )),
            TermKind::Minus(a) => Ok(Term::Neg(Box::new(self.term(a, scope)?))),
            TermKind::Range(..) => {
                Err(self.err(t.span, "a range is allowed only in object declarations"))
            }
        }
    }

    pub(super) fn all_objects(&self) -> Vec<Term> {
        self.d
            .sorts
            .iter()
            .flat_map(|s| s.objects.iter().cloned())
            .collect()
    }

    pub(super) fn is_object(&self, t: &Term) -> bool {
        match t {
            Term::Sym(s) if s == "none" || s == "true" || s == "false" => true,
            _ => self.d.sorts.iter().any(|s| s.objects.contains(t)),
        }
    }

    /// The constant a term names, if it does.
    pub(super) fn constant_of(&self, t: &ast::Term) -> Option<ConstId> {
        match &t.kind {
            TermKind::App(name, args) => {
                self.d.const_index.get(&(name.clone(), args.len())).copied()
            }
            _ => None,
        }
    }

    /// Checks that `term` can fill a place of sort `sort`; records a guard if the
    /// variable's own sort is wider.
    pub(super) fn fits(
        &self,
        term: &Term,
        sort: SortId,
        span: Span,
        place: &dyn Fn() -> String,
        scope: &mut Scope,
    ) -> Result<(), BcError> {
        let sort_name = &self.d.sorts[sort].name;
        match term {
            Term::Var(v) => {
                let vs = scope.vars[v];
                if self.d.is_subsort(vs, sort) {
                    Ok(())
                } else if self.d.is_subsort(sort, vs) || self.overlaps(vs, sort) {
                    scope.guards.insert((v.clone(), sort));
                    Ok(())
                } else {
                    Err(self.err(
                        span,
                        format!(
                            "variable {v} is a {}, but {} is a {sort_name}",
                            self.d.sorts[vs].name,
                            place()
                        ),
                    ))
                }
            }
            Term::Bin(..) | Term::Neg(_) => Ok(()),
            ground => {
                if self.d.has_object(sort, ground) {
                    Ok(())
                } else {
                    Err(self.err(
                        span,
                        format!("{ground} is not a {sort_name}, as {} must be", place()),
                    ))
                }
            }
        }
    }

    pub(super) fn overlaps(&self, a: SortId, b: SortId) -> bool {
        let objs: BTreeSet<Term> = self.d.objects(b).into_iter().collect();
        self.d.objects(a).iter().any(|o| objs.contains(o))
    }

    pub(super) fn holds(
        &self,
        term: &ast::Term,
        c: ConstId,
        value: Option<&ast::Term>,
        equal: bool,
        span: Span,
        scope: &mut Scope,
    ) -> Result<Holds, BcError> {
        let TermKind::App(_, args) = &term.kind else {
            unreachable!("constant_of checked it")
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
        let value = match value {
            Some(v) => {
                if self.constant_of(v).is_some() {
                    return Err(self.err(
                        v.span,
                        "a constant cannot be the value of another; bind it to a variable",
                    ));
                }
                let t = self.term(v, scope)?;
                let name = constant.name.clone();
                self.fits(
                    &t,
                    constant.value,
                    v.span,
                    &|| format!("the value of {name}"),
                    scope,
                )?;
                t
            }
            None => {
                if !constant.is_boolean(&self.d) {
                    return Err(self.err(
                        span,
                        format!(
                            "{} is not Boolean: its values are {}; write {} = V",
                            constant.name, self.d.sorts[constant.value].name, constant.name
                        ),
                    ));
                }
                Term::sym("true")
            }
        };
        Ok(Holds {
            constant: c,
            args: targs,
            value,
            equal,
        })
    }

    pub(super) fn literal(&self, l: &Literal, scope: &mut Scope) -> Result<Option<Lit>, BcError> {
        match l {
            Literal::True(_) => Ok(None),
            Literal::False(s) => Err(self.err(*s, "'false' can only be the head of a law")),
            Literal::Atom {
                term,
                negated,
                span,
            } => {
                let Some(c) = self.constant_of(term) else {
                    return Err(match &term.kind {
                        TermKind::App(name, _) => self.unknown(
                            term.span,
                            "constant",
                            name,
                            self.d.constants.iter().map(|c| c.name.clone()),
                        ),
                        _ => self.err(term.span, "expected a constant"),
                    });
                };
                let mut h = self.holds(term, c, None, true, *span, scope)?;
                if *negated {
                    h.value = Term::sym("false");
                }
                Ok(Some(Lit::Holds(h)))
            }
            Literal::Compare { op, lhs, rhs, span } => {
                let (lc, rc) = (self.constant_of(lhs), self.constant_of(rhs));
                match (op, lc, rc) {
                    (CompareOp::Eq | CompareOp::Ne, Some(c), _) => {
                        Ok(Some(Lit::Holds(self.holds(lhs, c, Some(rhs), *op == CompareOp::Eq, *span, scope)?)))
                    }
                    (CompareOp::Eq | CompareOp::Ne, None, Some(c)) => {
                        Ok(Some(Lit::Holds(self.holds(rhs, c, Some(lhs), *op == CompareOp::Eq, *span, scope)?)))
                    }
                    (_, None, None) => Ok(Some(Lit::Compare(*op, self.term(lhs, scope)?, self.term(rhs, scope)?))),
                    _ => Err(self.err(*span, "a constant cannot be compared with '<' or '>'; bind it to a variable first: c = V & V < 3")),
                }
            }
        }
    }

    pub(super) fn formula(
        &self,
        f: Option<&ast::Formula>,
        scope: &mut Scope,
    ) -> Result<Vec<Lit>, BcError> {
        let mut out = Vec::new();
        if let Some(f) = f {
            for l in &f.literals {
                if let Some(l) = self.literal(l, scope)? {
                    out.push(l);
                }
            }
        }
        Ok(out)
    }

    pub(super) fn head(&self, l: &Literal, scope: &mut Scope) -> Result<Holds, BcError> {
        match self.literal(l, scope)? {
            Some(Lit::Holds(h)) if h.equal => Ok(h),
            Some(Lit::Holds(_)) => Err(self.err(
                l.span(),
                "the head of a law cannot be 'c \\= v'; give the value it takes",
            )),
            _ => Err(self.err(
                l.span(),
                "the head of a law must be a fluent or rigid constant",
            )),
        }
    }
}
