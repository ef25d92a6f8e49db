//! Declarations: objects (with `f(1..N)` expanded and counted), constants and
//! variables.

use super::*;

impl Checker {
    pub(super) fn objects(&mut self, groups: &[ast::ObjectGroup]) -> Result<(), BcError> {
        for g in groups {
            let sort = self.sort_ref(&g.sort)?;
            if self.d.sorts[sort].builtin.is_some() {
                return Err(self.err(g.sort.span(), "objects cannot be added to a built-in sort"));
            }
            for o in &g.objects {
                for obj in self.expand_object(o)? {
                    if !self.declared.insert((sort, obj.clone())) {
                        return Err(self.err(
                            o.span,
                            format!(
                                "object '{obj}' declared twice in sort '{}'",
                                self.d.sorts[sort].name
                            ),
                        ));
                    }
                    if let Some(name) = obj.name()
                        && (RESERVED.contains(&name) || ["true", "false", "none"].contains(&name))
                    {
                        return Err(self.err(
                            o.span,
                            format!("'{name}' cannot be an object: the translation uses it"),
                        ));
                    }
                    self.d.sorts[sort].objects.push(obj);
                }
            }
        }
        Ok(())
    }

    /// Counts `n` more objects or values of ranges, refusing them at `span` past
    /// [`MAX_VALUES`] in all.
    pub(super) fn count_values(&mut self, span: Span, n: i128) -> Result<(), BcError> {
        let total = i128::try_from(self.values)
            .unwrap_or(i128::MAX)
            .saturating_add(n);
        match usize::try_from(total) {
            Ok(total) if total <= MAX_VALUES => {
                self.values = total;
                Ok(())
            }
            _ => Err(self.err(
                span,
                format!(
                    "this makes {total} objects and values of integer ranges in all; a description may declare at most {MAX_VALUES}"
                ),
            )),
        }
    }

    /// `blk(1..3)` is three objects.
    pub(super) fn expand_object(&mut self, t: &ast::Term) -> Result<Vec<Term>, BcError> {
        let t = self.macros.apply(t, &self.d.sources)?;
        // Count first, so that `blk(1..9000000000)` is refused before it is made.
        let n = self.object_count(&t)?;
        self.count_values(t.span, n)?;
        self.expand_counted(&t)
    }

    /// How many objects a declaration makes: the product of the numbers of values of
    /// its arguments.
    fn object_count(&self, t: &ast::Term) -> Result<i128, BcError> {
        let mut n: i128 = 1;
        match &t.kind {
            TermKind::App(_, args) => {
                for a in args {
                    n = n.saturating_mul(self.argument_count(a)?);
                }
            }
            TermKind::Range(..) => n = self.argument_count(t)?,
            _ => {}
        }
        Ok(n)
    }

    fn argument_count(&self, a: &ast::Term) -> Result<i128, BcError> {
        Ok(match &a.kind {
            TermKind::Range(lo, hi) => {
                (i128::from(self.int(hi)?) - i128::from(self.int(lo)?) + 1).max(0)
            }
            _ => match self.ranging(a)? {
                Some(values) => values.len() as i128,
                None if matches!(a.kind, TermKind::App(..)) => self.object_count(a)?,
                None => 1,
            },
        })
    }

    /// The values an argument of an object declaration ranges over: a sort's objects
    /// (`pos(block)`, as Cplus2ASP declares), or a variable's (`blk(I)`).
    fn ranging(&self, a: &ast::Term) -> Result<Option<Vec<Term>>, BcError> {
        match &a.kind {
            TermKind::App(name, args) if args.is_empty() => {
                Ok(self.d.sort(name).map(|s| self.d.objects(s)))
            }
            TermKind::Var(v) => match self.pending.get(v) {
                Some(sort) => self.values_of(sort).map(Some),
                None => Ok(None),
            },
            _ => Ok(None),
        }
    }

    /// The values of a sort as a declaration writes it, without making it a sort.
    fn values_of(&self, s: &SortRef) -> Result<Vec<Term>, BcError> {
        match s {
            SortRef::Named(n) => match self.d.sort(&n.text) {
                Some(id) => Ok(self.d.objects(id)),
                None => Err(self.err(n.span, format!("unknown sort {}", n.text))),
            },
            SortRef::Range { low, high, .. } => {
                let (lo, hi) = (self.int(low)?, self.int(high)?);
                if i128::from(hi) - i128::from(lo) >= MAX_VALUES as i128 {
                    return Err(self.err(
                        s.span(),
                        format!("a range of more than {MAX_VALUES} values"),
                    ));
                }
                Ok((lo..=hi).map(Term::Int).collect())
            }
            SortRef::WithNone(base, _) => {
                let mut v = self.values_of(base)?;
                v.push(Term::sym("none"));
                Ok(v)
            }
        }
    }

    fn expand_counted(&self, t: &ast::Term) -> Result<Vec<Term>, BcError> {
        match &t.kind {
            TermKind::App(name, args) => {
                let mut out: Vec<Vec<Term>> = vec![vec![]];
                for a in args {
                    let values = self.argument_values(a)?;
                    out = out
                        .into_iter()
                        .flat_map(|p| {
                            values.iter().map(move |v| {
                                let mut p = p.clone();
                                p.push(v.clone());
                                p
                            })
                        })
                        .collect();
                }
                Ok(out
                    .into_iter()
                    .map(|args| Term::app(name.clone(), args))
                    .collect())
            }
            TermKind::Range(..) => self.argument_values(t),
            TermKind::Int(_) | TermKind::Minus(_) | TermKind::Binary(..) | TermKind::Abs(_) => {
                Ok(vec![Term::Int(self.int(t)?)])
            }
            _ => Err(self.err(
                t.span,
                "expected an object: a name (lower case), an integer or a range such as 0..5",
            )),
        }
    }

    fn argument_values(&self, a: &ast::Term) -> Result<Vec<Term>, BcError> {
        if let TermKind::Range(lo, hi) = &a.kind {
            return Ok((self.int(lo)?..=self.int(hi)?).map(Term::Int).collect());
        }
        if let Some(values) = self.ranging(a)? {
            return Ok(values);
        }
        match &a.kind {
            TermKind::App(..) => self.expand_counted(a),
            _ => Ok(vec![Term::Int(self.int(a)?)]),
        }
    }

    pub(super) fn constants(&mut self, groups: &[ast::ConstantGroup]) -> Result<(), BcError> {
        for g in groups {
            let (kind, value) = match &g.kind {
                ConstantKind::Sort(s) => (ConstKind::Rigid, self.sort_ref(s)?),
                ConstantKind::Kind { kind, value } => {
                    let k = match kind.text.as_str() {
                        "inertialFluent" => ConstKind::InertialFluent,
                        "simpleFluent" => ConstKind::SimpleFluent,
                        "sdFluent" => ConstKind::SdFluent,
                        "rigid" => ConstKind::Rigid,
                        "action" | "exogenousAction" => ConstKind::Action,
                        _ => unreachable!("the grammar admits only known kinds"),
                    };
                    let v = match value {
                        Some(v) => self.sort_ref(v)?,
                        None => self.d.boolean,
                    };
                    if k == ConstKind::Action && v != self.d.boolean {
                        return Err(
                            self.err(kind.span, "actions are Boolean in BC; drop the value sort")
                        );
                    }
                    (k, v)
                }
            };
            for sig in &g.constants {
                let args = sig
                    .args
                    .iter()
                    .map(|a| self.sort_ref(a))
                    .collect::<Result<Vec<_>, _>>()?;
                let key = (sig.name.text.clone(), args.len());
                if let Some(&prev) = self.d.const_index.get(&key) {
                    let at = self.d.sources.locate(self.d.constants[prev].span);
                    return Err(self.err(
                        sig.name.span,
                        format!(
                            "constant '{}/{}' declared twice (first at {at})",
                            key.0, key.1
                        ),
                    ));
                }
                if RESERVED.contains(&key.0.as_str()) {
                    return Err(self.err(
                        sig.name.span,
                        format!("'{}' is a name the translation uses itself", key.0),
                    ));
                }
                self.d.const_index.insert(key, self.d.constants.len());
                self.d.constants.push(Constant {
                    name: sig.name.text.clone(),
                    args,
                    kind,
                    value,
                    span: sig.name.span,
                });
            }
        }
        Ok(())
    }

    pub(super) fn variables(&mut self, groups: &[ast::VariableGroup]) -> Result<(), BcError> {
        for g in groups {
            let sort = self.sort_ref(&g.sort)?;
            for v in &g.variables {
                if let Some((_, first)) = self.d.variables.get(&v.text) {
                    let at = self.d.sources.locate(*first);
                    return Err(self.err(
                        v.span,
                        format!("variable {} declared twice (first at {at})", v.text),
                    ));
                }
                self.d.variables.insert(v.text.clone(), (sort, v.span));
            }
        }
        Ok(())
    }
}
