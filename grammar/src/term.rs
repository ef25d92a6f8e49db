//! Lambda terms, the meanings that lexical entries carry: variables, constants,
//! application and abstraction, printed in the text form the lexicon files use
//! (`\x y. bring(x, y)`).
//!
//! Reduction (capture-avoiding substitution and beta normal form) is in
//! [`reduce`](crate::reduce).

use std::collections::BTreeSet;
use std::fmt;
use std::sync::Arc;

/// A name of a variable or a constant.
pub type Name = Arc<str>;

/// A lambda term.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    /// A variable, bound by an enclosing [`Term::Lam`] or free.
    Var(Name),
    /// A constant: a predicate, a function or an individual (`bring`, `pepsi`).
    Const(Name),
    /// Application of a function to one argument; `f(a, b)` is `App(App(f, a), b)`.
    App(Arc<Term>, Arc<Term>),
    /// Abstraction `\x. body`.
    Lam(Name, Arc<Term>),
}

impl Term {
    /// A constant.
    pub fn constant(name: &str) -> Term {
        Term::Const(name.into())
    }

    /// A variable.
    pub fn var(name: &str) -> Term {
        Term::Var(name.into())
    }

    /// `\x. body`.
    pub fn lam(x: &str, body: Term) -> Term {
        Term::Lam(x.into(), Arc::new(body))
    }

    /// `f(a)`.
    pub fn app(f: Term, a: Term) -> Term {
        Term::App(Arc::new(f), Arc::new(a))
    }

    /// `head(args...)`, curried.
    pub fn apply_all(head: Term, args: impl IntoIterator<Item = Term>) -> Term {
        args.into_iter().fold(head, Term::app)
    }

    /// The free variables.
    pub fn free_vars(&self) -> BTreeSet<Name> {
        let mut out = BTreeSet::new();
        self.collect_free(&mut Vec::new(), &mut out);
        out
    }

    fn collect_free(&self, bound: &mut Vec<Name>, out: &mut BTreeSet<Name>) {
        match self {
            Term::Var(v) => {
                if !bound.contains(v) {
                    out.insert(v.clone());
                }
            }
            Term::Const(_) => {}
            Term::App(f, a) => {
                f.collect_free(bound, out);
                a.collect_free(bound, out);
            }
            Term::Lam(x, body) => {
                bound.push(x.clone());
                body.collect_free(bound, out);
                bound.pop();
            }
        }
    }

    /// Whether the term mentions `name`, bound, free or constant.
    pub fn mentions(&self, name: &str) -> bool {
        match self {
            Term::Var(v) | Term::Const(v) => &**v == name,
            Term::App(f, a) => f.mentions(name) || a.mentions(name),
            Term::Lam(x, body) => &**x == name || body.mentions(name),
        }
    }

    /// Every name the term mentions, bound, free or constant.
    pub fn names(&self) -> BTreeSet<Name> {
        let mut out = BTreeSet::new();
        self.collect_names(&mut out);
        out
    }

    fn collect_names(&self, out: &mut BTreeSet<Name>) {
        match self {
            Term::Var(v) | Term::Const(v) => {
                out.insert(v.clone());
            }
            Term::App(f, a) => {
                f.collect_names(out);
                a.collect_names(out);
            }
            Term::Lam(x, body) => {
                out.insert(x.clone());
                body.collect_names(out);
            }
        }
    }

    /// The head of an application spine and its arguments: `f(a, b)` is `(f, [a, b])`.
    pub fn spine(&self) -> (&Term, Vec<&Term>) {
        let mut args = Vec::new();
        let mut head = self;
        while let Term::App(f, a) = head {
            args.push(&**a);
            head = f;
        }
        args.reverse();
        (head, args)
    }

    /// A constant head with its arguments: `bring(x, me)` is `("bring", [x, me])`;
    /// a bare constant has no arguments. `None` when the head is not a constant.
    pub fn as_predicate(&self) -> Option<(&str, Vec<&Term>)> {
        match self.spine() {
            (Term::Const(c), args) => Some((c, args)),
            _ => None,
        }
    }

    /// The number of nodes, a measure for limits.
    pub fn size(&self) -> usize {
        match self {
            Term::Var(_) | Term::Const(_) => 1,
            Term::App(f, a) => 1 + f.size() + a.size(),
            Term::Lam(_, body) => 1 + body.size(),
        }
    }

    /// How deeply applications and abstractions nest: 0 for a variable or a constant
    /// (`f(a, b)` is 2, `\x. f(x)` is 2).
    pub fn depth(&self) -> usize {
        match self {
            Term::Var(_) | Term::Const(_) => 0,
            Term::App(f, a) => 1 + f.depth().max(a.depth()),
            Term::Lam(_, body) => 1 + body.depth(),
        }
    }

    /// A key equal for exactly the alpha-equivalent terms: bound variables are renamed
    /// by their binding depth.
    pub fn alpha_key(&self) -> String {
        let mut out = String::new();
        self.write_key(&mut Vec::new(), &mut out);
        out
    }

    fn write_key(&self, bound: &mut Vec<Name>, out: &mut String) {
        match self {
            Term::Var(v) => match bound.iter().rposition(|b| b == v) {
                Some(i) => {
                    out.push('#');
                    out.push_str(&i.to_string());
                }
                None => {
                    out.push('?');
                    out.push_str(v);
                }
            },
            Term::Const(c) => out.push_str(c),
            Term::App(f, a) => {
                out.push('(');
                f.write_key(bound, out);
                out.push(' ');
                a.write_key(bound, out);
                out.push(')');
            }
            Term::Lam(x, body) => {
                out.push('\\');
                bound.push(x.clone());
                body.write_key(bound, out);
                bound.pop();
            }
        }
    }
}

impl fmt::Display for Term {
    /// The lexicon's text form: `\x y. f(x, g(y))`; a lambda in head position is
    /// parenthesised: `(\x. x)(a)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Term::Var(v) | Term::Const(v) => f.write_str(v),
            Term::Lam(..) => {
                let mut t = self;
                f.write_str("\\")?;
                let mut first = true;
                while let Term::Lam(x, body) = t {
                    if !first {
                        f.write_str(" ")?;
                    }
                    f.write_str(x)?;
                    first = false;
                    t = body;
                }
                write!(f, ". {t}")
            }
            Term::App(..) => {
                let (head, args) = self.spine();
                match head {
                    Term::Lam(..) | Term::App(..) => write!(f, "({head})")?,
                    _ => write!(f, "{head}")?,
                }
                f.write_str("(")?;
                for (i, a) in args.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{a}")?;
                }
                f.write_str(")")
            }
        }
    }
}
