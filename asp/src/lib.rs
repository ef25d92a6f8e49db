//! Small typed ASP, shared by the parser and the reasoner: terms, atoms, literals, rules
//! and facts, printed in one place. The parser builds the goals and facts it hands on
//! from these, and the reasoner builds its translation from them, so that a symbol's
//! spelling is decided once and no crate glues ASP from strings.
//!
//! **It knows nothing of clingo, of BC or of English**: the reasoner converts terms to
//! and from clingo's symbols, and reads these rules against a BC description.

use std::fmt;

/// An arithmetic operation, as clingo computes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ArithOp {
    Add,
    Sub,
    Mul,
    Div,
    Mod,
}

impl ArithOp {
    pub fn asp(self) -> &'static str {
        match self {
            ArithOp::Add => "+",
            ArithOp::Sub => "-",
            ArithOp::Mul => "*",
            ArithOp::Div => "/",
            ArithOp::Mod => "\\",
        }
    }
}

/// A comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum CompareOp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl CompareOp {
    pub fn asp(self) -> &'static str {
        match self {
            CompareOp::Eq => "=",
            CompareOp::Ne => "!=",
            CompareOp::Lt => "<",
            CompareOp::Le => "<=",
            CompareOp::Gt => ">",
            CompareOp::Ge => ">=",
        }
    }

    /// As BC writes it.
    pub fn bc(self) -> &'static str {
        match self {
            CompareOp::Eq => "=",
            CompareOp::Ne => "\\=",
            CompareOp::Lt => "<",
            CompareOp::Le => "<=",
            CompareOp::Gt => ">",
            CompareOp::Ge => ">=",
        }
    }
}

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

/// A fact: an atom, classically negated (`-atom.`, believed false) or not.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Fact {
    pub atom: Atom,
    pub negated: bool,
}

impl fmt::Display for Fact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.negated {
            f.write_str("-")?;
        }
        write!(f, "{}.", self.atom)
    }
}

/// Whether `s` is a symbolic constant of ASP: a lower-case letter, then letters,
/// digits and underscores.
pub fn is_constant(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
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
}
