//! ASP as small typed terms, printed in one place: the goal rules and belief facts the
//! parser hands to the reasoner are built from these, never glued from strings.

use std::fmt;

/// An argument of an atom.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    /// A symbolic constant: `alice`, `pepsi1`, `maxstep`, or a number.
    Const(String),
    /// A variable: `O`, `T1`.
    Var(String),
}

/// `predicate(arg, ...)`, or a bare `predicate` with no arguments.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Atom {
    pub predicate: String,
    pub args: Vec<Term>,
}

impl Atom {
    pub fn new(predicate: &str, args: Vec<Term>) -> Atom {
        Atom {
            predicate: predicate.to_string(),
            args,
        }
    }
}

/// One element of a rule body.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Literal {
    Pos(Atom),
    /// Default negation: `not atom`.
    Not(Atom),
    /// A comparison `left < right`.
    Less(Term, Term),
}

/// `head :- body.`; a constraint (`:- body.`) has no head.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Rule {
    pub head: Option<Atom>,
    pub body: Vec<Literal>,
}

/// A fact, classically negated (`-atom.`, believed false) or not.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Fact {
    pub atom: Atom,
    pub negated: bool,
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Term::Const(c) | Term::Var(c) => f.write_str(c),
        }
    }
}

impl fmt::Display for Atom {
    /// `obtained(O,alice,maxstep)`: no blanks, as the reasoner's examples write it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.predicate)?;
        if !self.args.is_empty() {
            f.write_str("(")?;
            for (i, a) in self.args.iter().enumerate() {
                if i > 0 {
                    f.write_str(",")?;
                }
                write!(f, "{a}")?;
            }
            f.write_str(")")?;
        }
        Ok(())
    }
}

impl fmt::Display for Literal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Literal::Pos(a) => write!(f, "{a}"),
            Literal::Not(a) => write!(f, "not {a}"),
            Literal::Less(l, r) => write!(f, "{l} < {r}"),
        }
    }
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(h) = &self.head {
            write!(f, "{h}")?;
            if self.body.is_empty() {
                return f.write_str(".");
            }
            f.write_str(" ")?;
        }
        f.write_str(":- ")?;
        for (i, l) in self.body.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{l}")?;
        }
        f.write_str(".")
    }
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

    fn c(s: &str) -> Term {
        Term::Const(s.into())
    }
    fn v(s: &str) -> Term {
        Term::Var(s.into())
    }

    #[test]
    fn rules_and_facts_print_in_the_reasoners_form() {
        let goal = Rule {
            head: Some(Atom::new("goal", vec![c("1")])),
            body: vec![
                Literal::Pos(Atom::new(
                    "obtained",
                    vec![v("O"), c("alice"), c("maxstep")],
                )),
                Literal::Less(v("T1"), v("T2")),
                Literal::Not(Atom::new("coke", vec![v("O")])),
                Literal::Pos(Atom::new("pepsi", vec![v("O")])),
            ],
        };
        assert_eq!(
            goal.to_string(),
            "goal(1) :- obtained(O,alice,maxstep), T1 < T2, not coke(O), pepsi(O)."
        );
        let constraint = Rule {
            head: None,
            body: vec![Literal::Not(Atom::new("goal", vec![c("1")]))],
        };
        assert_eq!(constraint.to_string(), ":- not goal(1).");
        let fact = Fact {
            atom: Atom::new("believeobjloc", vec![c("pepsi1"), c("cabinet1")]),
            negated: true,
        };
        assert_eq!(fact.to_string(), "-believeobjloc(pepsi1,cabinet1).");
    }

    #[test]
    fn constants_are_lower_case_identifiers() {
        for ok in ["alice", "pepsi1", "dining_table", "x"] {
            assert!(is_constant(ok), "{ok}");
        }
        for bad in ["", "Alice", "1pepsi", "dining table", "coke-1", "_x"] {
            assert!(!is_constant(bad), "{bad}");
        }
    }
}
