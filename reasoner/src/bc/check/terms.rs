//! Terms and literals: every name resolved to a variable, an object, a constant or a
//! macro, and every argument checked against its sort.

use super::*;

impl Checker {
    /// A term with its macros expanded and every name resolved.
    pub(super) fn term(&self, t: &ast::Term, scope: &mut Scope) -> Result<Term, BcError> {
        let t = self.macros.apply(t, &self.d.sources)?;
        self.resolved(&t, scope)
    }

    /// A term without macros, resolved.
    fn resolved(&self, t: &ast::Term, scope: &mut Scope) -> Result<Term, BcError> {
        match &t.kind {
            TermKind::Var(v) => {
                // A variable a quantifier binds is renamed apart from the law's own.
                let v = scope.renamed(v);
                if let Some(&sort) = scope.locals.get(&v) {
                    scope.vars.insert(v.clone(), sort);
                    return Ok(Term::Var(v));
                }
                let v = &v;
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
            TermKind::App(name, args) => self.application(t, name, args, scope),
            TermKind::Binary(op, a, b) => Ok(Term::Bin(
                *op,
                Box::new(self.arithmetic(a, scope)?),
                Box::new(self.arithmetic(b, scope)?),
            )),
            TermKind::Minus(a) => Ok(Term::Neg(Box::new(self.arithmetic(a, scope)?))),
            TermKind::Abs(a) => Ok(Term::Abs(Box::new(self.arithmetic(a, scope)?))),
            TermKind::Param(p) => Err(self.err(
                t.span,
                format!("{p} is a macro's parameter: it stands only in the definition of a macro with parameters"),
            )),
            TermKind::Range(..) => Err(self.err(
                t.span,
                "a range is allowed only in declarations (objects, sorts, variables, maxstep)",
            )),
        }
    }

    /// `name(args)`: an object, or an object term with variables (`blk(I)`). A name
    /// that is neither is refused here, so that no unknown function symbol (`sqrt(X)`,
    /// `max(X, Y)`) reaches clingo, which would read it as a term above every integer.
    fn application(
        &self,
        t: &ast::Term,
        name: &str,
        args: &[ast::Term],
        scope: &mut Scope,
    ) -> Result<Term, BcError> {
        if self
            .d
            .const_index
            .contains_key(&(name.to_string(), args.len()))
        {
            return Err(self.err(
                t.span,
                format!("the constant {name} stands where a value is expected; compare it instead: {name} = V"),
            ));
        }
        let args = args
            .iter()
            .map(|a| self.resolved(a, scope))
            .collect::<Result<Vec<_>, _>>()?;
        let term = Term::app(name.to_string(), args);
        if term.is_ground() && !self.is_object(&term) {
            let mut candidates: Vec<String> =
                self.all_objects().iter().map(ToString::to_string).collect();
            candidates.extend(self.d.constants.iter().map(|c| c.name.clone()));
            return Err(self.unknown(t.span, "object or constant", &term.to_string(), candidates));
        }
        if !term.is_ground() && !self.is_functor(name, term.args().len()) {
            return Err(self.err(
                t.span,
                format!(
                    "{name}/{} is neither a constant nor an object: no object {name}(...) is declared (arithmetic has + - * / mod and abs)",
                    term.args().len()
                ),
            ));
        }
        Ok(term)
    }

    /// An operand of `+ - * / mod abs`: an integer, an integer variable, or arithmetic.
    /// Anything else clingo would not compute, and the law would silently not apply.
    fn arithmetic(&self, a: &ast::Term, scope: &mut Scope) -> Result<Term, BcError> {
        let t = self.resolved(a, scope)?;
        match &t {
            Term::Int(_) | Term::Bin(..) | Term::Neg(_) | Term::Abs(_) => Ok(t),
            Term::Var(v) => {
                let sort = scope.vars[v];
                if self
                    .d
                    .objects(sort)
                    .iter()
                    .all(|o| matches!(o, Term::Int(_)))
                {
                    Ok(t)
                } else {
                    Err(self.err(
                        a.span,
                        format!(
                            "variable {v} is a {}, not an integer: + - * / mod and abs take integers",
                            self.d.sorts[sort].name
                        ),
                    ))
                }
            }
            other => Err(self.err(
                a.span,
                format!("{other} is not an integer: + - * / mod and abs take integers"),
            )),
        }
    }

    /// Whether some object is `name(...)` with `arity` arguments.
    fn is_functor(&self, name: &str, arity: usize) -> bool {
        self.d.sorts.iter().any(|s| {
            s.objects
                .iter()
                .any(|o| matches!(o, Term::Fn(n, a) if n == name && a.len() == arity))
        })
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
                    scope.guards.insert((term.clone(), sort));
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
            Term::Bin(..) | Term::Neg(_) | Term::Abs(_) => Ok(()),
            Term::Fn(..) if !term.is_ground() => {
                // `blk(I)`: a block for those I that make one, which the guard picks.
                if self.d.objects(sort).iter().any(|o| could_be(term, o)) {
                    scope.guards.insert((term.clone(), sort));
                    Ok(())
                } else {
                    Err(self.err(
                        span,
                        format!("{term} is never a {sort_name}, as {} must be", place()),
                    ))
                }
            }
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
                term:
                    ast::Term {
                        kind: TermKind::Minus(t),
                        ..
                    },
                ..
            } => self.literal(&minus(l, t), scope),
            Literal::Compare {
                op: CompareOp::Eq | CompareOp::Ne,
                lhs:
                    ast::Term {
                        kind: TermKind::Minus(t),
                        ..
                    },
                ..
            } if self.constant_of(t).is_some() => self.literal(&minus(l, t), scope),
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
                    _ => Err(self.err(*span, "a constant cannot be compared with '<' or '>' here; bind it to a variable first: c = V & V < 3")),
                }
            }
            compound => Err(self.err(
                compound.span(),
                "expected a literal here, not a formula of connectives",
            )),
        }
    }

    /// The head of a law. Arithmetic in it is guarded by its sort, so that a law whose
    /// value falls outside the constant's values (`c = I + 1` at the top of a range)
    /// has no instance there, as in sorted grounding, instead of making a value the
    /// constant does not have.
    pub(super) fn head(&self, l: &Literal, scope: &mut Scope) -> Result<Holds, BcError> {
        match self.literal(l, scope)? {
            Some(Lit::Holds(h)) if h.equal => {
                let c = &self.d.constants[h.constant];
                let places = h.args.iter().zip(&c.args).chain([(&h.value, &c.value)]);
                for (t, sort) in places {
                    if matches!(t, Term::Bin(..) | Term::Neg(_) | Term::Abs(_)) {
                        scope.guards.insert((t.clone(), *sort));
                    }
                }
                Ok(h)
            }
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

/// Whether some values of its variables could make `pattern` the ground `object`.
fn could_be(pattern: &Term, object: &Term) -> bool {
    match (pattern, object) {
        (Term::Var(_) | Term::Bin(..) | Term::Neg(_) | Term::Abs(_), _) => true,
        (Term::Fn(n, a), Term::Fn(m, b)) => {
            n == m && a.len() == b.len() && a.iter().zip(b).all(|(x, y)| could_be(x, y))
        }
        (p, o) => p == o,
    }
}

/// Cplus2ASP's `-` before a constant: `-p` is `~p`, `-c = v` is `c \= v`. `t` is what
/// the `-` of `l` stands before.
fn minus(l: &Literal, t: &ast::Term) -> Literal {
    match l {
        Literal::Atom { negated, span, .. } => Literal::Atom {
            term: t.clone(),
            negated: !negated,
            span: *span,
        },
        Literal::Compare { op, rhs, span, .. } => Literal::Compare {
            op: if *op == CompareOp::Eq {
                CompareOp::Ne
            } else {
                CompareOp::Eq
            },
            lhs: t.clone(),
            rhs: rhs.clone(),
            span: *span,
        },
        other => other.clone(),
    }
}
