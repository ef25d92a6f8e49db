//! Small typed ASP: terms, atoms, literals and rules, printed in one place, and terms
//! converted to and from clingo's symbols.
//!
//! The translation builds rules from these types instead of gluing strings, so that a
//! symbol's spelling is decided once.

use std::fmt;

pub use crate::bc::ast::{ArithOp, CompareOp};

/// A term: a symbol, an integer, a function term, or (in rules) a variable or an
/// arithmetic expression.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    Sym(String),
    Int(i64),
    Fn(String, Vec<Term>),
    Var(String),
    Bin(ArithOp, Box<Term>, Box<Term>),
    Neg(Box<Term>),
    /// The absolute value, clingo's `|X|`.
    Abs(Box<Term>),
}

impl Term {
    pub fn sym(s: impl Into<String>) -> Term {
        Term::Sym(s.into())
    }

    pub fn var(s: impl Into<String>) -> Term {
        Term::Var(s.into())
    }

    /// A function term, or a plain symbol when it has no arguments.
    pub fn app(name: impl Into<String>, args: Vec<Term>) -> Term {
        if args.is_empty() {
            Term::Sym(name.into())
        } else {
            Term::Fn(name.into(), args)
        }
    }

    pub fn is_ground(&self) -> bool {
        match self {
            Term::Sym(_) | Term::Int(_) => true,
            Term::Fn(_, args) => args.iter().all(Term::is_ground),
            Term::Var(_) | Term::Bin(..) | Term::Neg(_) | Term::Abs(_) => false,
        }
    }

    /// The name of a symbol or function term.
    pub fn name(&self) -> Option<&str> {
        match self {
            Term::Sym(s) | Term::Fn(s, _) => Some(s),
            _ => None,
        }
    }

    pub fn args(&self) -> &[Term] {
        match self {
            Term::Fn(_, args) => args,
            _ => &[],
        }
    }

    /// Every variable in the term, in order of first appearance.
    pub fn vars(&self, out: &mut Vec<String>) {
        match self {
            Term::Var(v) => {
                if !out.contains(v) {
                    out.push(v.clone())
                }
            }
            Term::Fn(_, args) => args.iter().for_each(|a| a.vars(out)),
            Term::Bin(_, a, b) => {
                a.vars(out);
                b.vars(out);
            }
            Term::Neg(a) | Term::Abs(a) => a.vars(out),
            Term::Sym(_) | Term::Int(_) => {}
        }
    }

    /// The term with each variable replaced as `f` says.
    pub fn substitute(&self, f: &dyn Fn(&str) -> Option<Term>) -> Term {
        match self {
            Term::Var(v) => f(v).unwrap_or_else(|| self.clone()),
            Term::Fn(n, args) => {
                Term::Fn(n.clone(), args.iter().map(|a| a.substitute(f)).collect())
            }
            Term::Bin(op, a, b) => {
                Term::Bin(*op, Box::new(a.substitute(f)), Box::new(b.substitute(f)))
            }
            Term::Neg(a) => Term::Neg(Box::new(a.substitute(f))),
            Term::Abs(a) => Term::Abs(Box::new(a.substitute(f))),
            Term::Sym(_) | Term::Int(_) => self.clone(),
        }
    }

    /// The ground term for a clingo symbol, if it is a number, an identifier or a
    /// function term of such (strings and infimum/supremum do not occur here).
    pub fn from_symbol(s: clingo::Symbol) -> Option<Term> {
        use clingo::SymbolType;
        match s.symbol_type().ok()? {
            SymbolType::Number => Some(Term::Int(s.number().ok()? as i64)),
            SymbolType::Function => {
                let name = s.name().ok()?;
                let args = s.arguments().ok()?;
                if args.is_empty() {
                    Some(Term::Sym(name.to_string()))
                } else {
                    let args: Option<Vec<Term>> = args.into_iter().map(Term::from_symbol).collect();
                    Some(Term::Fn(name.to_string(), args?))
                }
            }
            _ => None,
        }
    }

    /// The clingo symbol of a ground term.
    pub fn to_symbol(&self) -> Result<clingo::Symbol, clingo::ClingoError> {
        // Making symbols is one thread at a time (`planner::clingo_lock`).
        let _lock = crate::planner::clingo_lock();
        self.symbol_locked()
    }

    fn symbol_locked(&self) -> Result<clingo::Symbol, clingo::ClingoError> {
        match self {
            Term::Int(n) => Ok(clingo::Symbol::create_number(*n as i32)),
            Term::Sym(s) => clingo::Symbol::create_id(s, true),
            Term::Fn(n, args) => {
                let args = args
                    .iter()
                    .map(Term::symbol_locked)
                    .collect::<Result<Vec<_>, _>>()?;
                clingo::Symbol::create_function(n, &args, true)
            }
            Term::Var(_) | Term::Bin(..) | Term::Neg(_) | Term::Abs(_) => {
                Err(clingo::ClingoError::FFIError {
                    msg: "a term with variables has no symbol",
                })
            }
        }
    }
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Term::Sym(s) | Term::Var(s) => f.write_str(s),
            Term::Int(n) => write!(f, "{n}"),
            Term::Fn(n, args) => {
                write!(f, "{n}(")?;
                for (i, a) in args.iter().enumerate() {
                    if i > 0 {
                        f.write_str(",")?;
                    }
                    write!(f, "{a}")?;
                }
                f.write_str(")")
            }
            Term::Bin(op, a, b) => write!(f, "({a}{}{b})", op.asp()),
            Term::Neg(a) => write!(f, "-({a})"),
            Term::Abs(a) => write!(f, "|{a}|"),
        }
    }
}

/// `pred(args)`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Atom {
    pub pred: String,
    pub args: Vec<Term>,
}

impl Atom {
    pub fn new(pred: impl Into<String>, args: Vec<Term>) -> Atom {
        Atom {
            pred: pred.into(),
            args,
        }
    }
}

impl fmt::Display for Atom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", Term::app(self.pred.clone(), self.args.clone()))
    }
}

/// A literal in a rule body.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum BodyLit {
    Pos(Atom),
    /// `not a`
    Not(Atom),
    /// `not not a`: a's truth is consistent with the rest (BC's `ifcons`).
    NotNot(Atom),
    Cmp(CompareOp, Term, Term),
    /// `#count { elems : cond } op bound`
    Count {
        elem: Vec<Term>,
        cond: Vec<BodyLit>,
        op: CompareOp,
        bound: Term,
    },
}

impl fmt::Display for BodyLit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BodyLit::Pos(a) => write!(f, "{a}"),
            BodyLit::Not(a) => write!(f, "not {a}"),
            BodyLit::NotNot(a) => write!(f, "not not {a}"),
            BodyLit::Cmp(op, a, b) => write!(f, "{a}{}{b}", op.asp()),
            BodyLit::Count {
                elem,
                cond,
                op,
                bound,
            } => {
                let elem: Vec<String> = elem.iter().map(ToString::to_string).collect();
                write!(
                    f,
                    "#count{{ {} : {} }} {} {bound}",
                    elem.join(","),
                    join(cond),
                    op.asp()
                )
            }
        }
    }
}

/// The head of a rule.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Head {
    /// An integrity constraint.
    None,
    Atom(Atom),
    /// `{ a }`
    Choice(Atom),
    /// `L { a : cond } U`
    Bounded {
        low: u32,
        high: u32,
        atom: Atom,
        cond: Vec<BodyLit>,
    },
}

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Rule {
    pub head: Head,
    pub body: Vec<BodyLit>,
}

impl Rule {
    pub fn fact(atom: Atom) -> Rule {
        Rule {
            head: Head::Atom(atom),
            body: vec![],
        }
    }
}

fn join(lits: &[BodyLit]) -> String {
    lits.iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.head {
            Head::None => f.write_str(":-")?,
            Head::Atom(a) => write!(f, "{a}")?,
            Head::Choice(a) => write!(f, "{{ {a} }}")?,
            Head::Bounded {
                low,
                high,
                atom,
                cond,
            } => write!(f, "{low} {{ {atom} : {} }} {high}", join(cond))?,
        }
        if self.body.is_empty() {
            if self.head == Head::None {
                f.write_str(" #false")?;
            }
            return f.write_str(".");
        }
        if self.head != Head::None {
            f.write_str(" :-")?;
        }
        write!(f, " {}.", join(&self.body))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_print_as_clingo_reads_them() {
        let h = |c: Term, v: &str, t: &str| Atom::new("h", vec![c, Term::sym(v), Term::var(t)]);
        let loc = Term::app("loc", vec![Term::var("B")]);
        let r = Rule {
            head: Head::Choice(h(loc.clone(), "table", "t")),
            body: vec![
                BodyLit::Pos(Atom::new("block", vec![Term::var("B")])),
                BodyLit::NotNot(h(loc, "table", "t")),
                BodyLit::Cmp(CompareOp::Ne, Term::var("B"), Term::sym("b1")),
            ],
        };
        assert_eq!(
            r.to_string(),
            "{ h(loc(B),table,t) } :- block(B), not not h(loc(B),table,t), B!=b1."
        );
        assert_eq!(
            Rule {
                head: Head::None,
                body: vec![]
            }
            .to_string(),
            ":- #false."
        );
    }

    #[test]
    fn terms_round_trip_through_clingo_symbols() {
        let t = Term::app("believeobjloc", vec![Term::sym("pepsi1"), Term::Int(3)]);
        assert_eq!(Term::from_symbol(t.to_symbol().unwrap()), Some(t));
    }
}
