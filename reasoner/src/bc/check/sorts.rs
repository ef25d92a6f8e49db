//! The sort hierarchy, sorts as used in declarations (names, integer ranges, `+none`),
//! and integers computed from macros and arithmetic.

use super::*;

impl Checker {
    pub(super) fn sorts(&mut self, chains: &[Vec<ast::Name>]) -> Result<(), BcError> {
        for chain in chains {
            if chain.len() == 1 {
                let n = &chain[0];
                if let Some(first) = self.standalone.get(&n.text) {
                    let at = self.d.sources.locate(*first);
                    return Err(self.err(
                        n.span,
                        format!("sort '{}' declared twice (first at {at})", n.text),
                    ));
                }
                self.standalone.insert(n.text.clone(), n.span);
            }
            let mut prev: Option<SortId> = None;
            for n in chain {
                let id = self.declare_sort(n)?;
                if let Some(p) = prev {
                    if self.edges.insert((p, id), n.span).is_some() {
                        return Err(self.err(
                            n.span,
                            format!(
                                "sort '{}' declared twice under '{}'",
                                n.text, self.d.sorts[p].name
                            ),
                        ));
                    }
                    self.d.sorts[p].children.push(id);
                    self.d.sorts[id].parents.push(p);
                }
                prev = Some(id);
            }
        }
        Ok(())
    }

    /// Refuses a sort below itself (`a >> b; b >> a`), at the link that closes the
    /// cycle (the last of its links in the files). One walk of the hierarchy after all
    /// sorts are declared, without recursion: checking each link as it comes would walk
    /// the hierarchy once a link, and a chain of thousands of sorts for ever.
    pub(super) fn acyclic(&self) -> Result<(), BcError> {
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            Open,
            Done,
        }
        let mut mark = vec![Mark::New; self.d.sorts.len()];
        for root in 0..self.d.sorts.len() {
            if mark[root] != Mark::New {
                continue;
            }
            // The path walked from the root, each sort with its next child to visit.
            mark[root] = Mark::Open;
            let mut path: Vec<(SortId, usize)> = vec![(root, 0)];
            while let Some(&(s, next)) = path.last() {
                let Some(&c) = self.d.sorts[s].children.get(next) else {
                    mark[s] = Mark::Done;
                    path.pop();
                    continue;
                };
                if let Some(top) = path.last_mut() {
                    top.1 += 1;
                }
                match mark[c] {
                    Mark::New => {
                        mark[c] = Mark::Open;
                        path.push((c, 0));
                    }
                    Mark::Open => {
                        let from = path.iter().position(|&(x, _)| x == c).unwrap_or(0);
                        let mut links: Vec<(SortId, SortId)> =
                            path[from..].windows(2).map(|w| (w[0].0, w[1].0)).collect();
                        links.push((s, c));
                        let (link, span) = links
                            .iter()
                            .filter_map(|l| self.edges.get(l).map(|span| (*l, *span)))
                            .max_by_key(|(_, span)| (span.file, span.start))
                            .unwrap_or(((s, c), Span::default()));
                        return Err(self.err(
                            span,
                            format!(
                                "sort '{}' would be a subsort of itself",
                                self.d.sorts[link.1].name
                            ),
                        ));
                    }
                    Mark::Done => {}
                }
            }
        }
        Ok(())
    }

    pub(super) fn declare_sort(&mut self, n: &ast::Name) -> Result<SortId, BcError> {
        if let Some(&id) = self.d.sort_index.get(&n.text) {
            return Ok(id);
        }
        if RESERVED.contains(&n.text.as_str()) || n.text == "none" {
            return Err(self.err(
                n.span,
                format!(
                    "'{}' is a name the translation uses itself; choose another sort name",
                    n.text
                ),
            ));
        }
        Ok(self.new_sort(n.text.clone(), n.text.clone(), None, Some(n.span)))
    }

    pub(super) fn new_sort(
        &mut self,
        name: String,
        pred: String,
        builtin: Option<Builtin>,
        span: Option<Span>,
    ) -> SortId {
        let id = self.d.sorts.len();
        self.d.sort_index.insert(name.clone(), id);
        self.d.sorts.push(Sort {
            name,
            pred,
            parents: vec![],
            children: vec![],
            objects: vec![],
            builtin,
            span,
        });
        id
    }

    pub(super) fn sort_ref(&mut self, s: &SortRef) -> Result<SortId, BcError> {
        match s {
            SortRef::Named(n) => match self.d.sort_index.get(&n.text) {
                Some(&id) => Ok(id),
                None => {
                    let names: Vec<String> = self.d.sort_index.keys().cloned().collect();
                    Err(self.unknown(n.span, "sort", &n.text, names))
                }
            },
            SortRef::Range { low, high, span } => {
                let lo = self.int(low)?;
                let hi = self.int(high)?;
                if lo > hi {
                    return Err(self.err(*span, format!("empty range {lo}..{hi}")));
                }
                let name = format!("{lo}..{hi}");
                if let Some(&id) = self.d.sort_index.get(&name) {
                    return Ok(id);
                }
                self.count_values(*span, i128::from(hi) - i128::from(lo) + 1)?;
                let pred = format!("range_{}_{}", signed(lo), signed(hi));
                Ok(self.new_sort(name, pred, Some(Builtin::Range(lo, hi)), Some(*span)))
            }
            SortRef::WithNone(base, span) => {
                let b = self.sort_ref(base)?;
                let name = format!("{}+none", self.d.sorts[b].name);
                if let Some(&id) = self.d.sort_index.get(&name) {
                    return Ok(id);
                }
                let pred = format!("{}_or_none", self.d.sorts[b].pred);
                Ok(self.new_sort(name, pred, Some(Builtin::WithNone(b)), Some(*span)))
            }
        }
    }

    /// An integer, possibly through macros and arithmetic, computed as clingo computes
    /// it: `/` truncates towards zero, `mod` takes the sign of the dividend (clingo's
    /// `\`), `abs` is clingo's `|X|`.
    pub(super) fn int(&self, t: &ast::Term) -> Result<i64, BcError> {
        let t = self.macros.apply(t, &self.d.sources)?;
        self.int_of(&t)
    }

    fn int_of(&self, t: &ast::Term) -> Result<i64, BcError> {
        let v = match &t.kind {
            TermKind::Int(n) => Some(*n),
            TermKind::Minus(a) => self.int_of(a)?.checked_neg(),
            TermKind::Abs(a) => self.int_of(a)?.checked_abs(),
            TermKind::Binary(op, a, b) => {
                let (a, b) = (self.int_of(a)?, self.int_of(b)?);
                match op {
                    ast::ArithOp::Add => a.checked_add(b),
                    ast::ArithOp::Sub => a.checked_sub(b),
                    ast::ArithOp::Mul => a.checked_mul(b),
                    ast::ArithOp::Div => a.checked_div(b),
                    ast::ArithOp::Mod => a.checked_rem(b),
                }
            }
            _ => return Err(self.err(t.span, "expected an integer")),
        };
        v.ok_or_else(|| self.err(t.span, "integer overflow or division by zero"))
    }
}
