//! The translated program's statements and blocks, and how they print as clingo reads
//! them.

use crate::asp::{Atom, BodyLit, Rule, Term};
use std::fmt::{self, Write};

/// One statement of the program.
#[derive(Debug, Clone, PartialEq)]
pub enum Stmt {
    Rule(Rule),
    /// `#external atom : cond.`
    External {
        atom: Atom,
        cond: Vec<BodyLit>,
    },
    /// `#show pred/arity.`
    Show {
        pred: &'static str,
        arity: usize,
    },
    /// `:~ body. [weight@priority, terms]`: a preference among answer sets.
    Weak {
        body: Vec<BodyLit>,
        weight: i64,
        priority: i64,
        terms: Vec<Term>,
    },
}

impl fmt::Display for Stmt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stmt::Rule(r) => write!(f, "{r}"),
            Stmt::External { atom, cond } if cond.is_empty() => write!(f, "#external {atom}."),
            Stmt::External { atom, cond } => {
                let cond: Vec<String> = cond.iter().map(ToString::to_string).collect();
                write!(f, "#external {atom} : {}.", cond.join(", "))
            }
            Stmt::Show { pred, arity } => write!(f, "#show {pred}/{arity}."),
            Stmt::Weak {
                body,
                weight,
                priority,
                terms,
            } => {
                let body: Vec<String> = body.iter().map(ToString::to_string).collect();
                let terms: String = terms.iter().map(|t| format!(",{t}")).collect();
                write!(f, ":~ {}. [{weight}@{priority}{terms}]", body.join(", "))
            }
        }
    }
}

/// Statements with a comment saying where they come from.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    pub comment: String,
    pub stmts: Vec<Stmt>,
}

/// The translated domain: the `base` and `step(t)` parts.
#[derive(Debug, Clone, PartialEq)]
pub struct Program {
    pub base: Vec<Block>,
    pub step: Vec<Block>,
}

impl Program {
    /// The program as clingo reads it, with its `#program` directives.
    pub fn text(&self) -> String {
        let mut out = String::new();
        render_part(&mut out, "#program base.", &self.base);
        render_part(&mut out, "#program step(t).", &self.step);
        out
    }
}

/// Blocks as text, without a `#program` header.
pub fn render_blocks(blocks: &[Block]) -> String {
    let mut out = String::new();
    render_part(&mut out, "", blocks);
    out.trim_start().to_string()
}

pub fn render_part(out: &mut String, header: &str, blocks: &[Block]) {
    if !header.is_empty() {
        let _ = writeln!(out, "{header}");
    }
    for b in blocks {
        if b.stmts.is_empty() {
            continue;
        }
        if !b.comment.is_empty() {
            for line in b.comment.lines() {
                let _ = writeln!(out, "% {line}");
            }
        }
        for s in &b.stmts {
            let _ = writeln!(out, "{s}");
        }
    }
    out.push('\n');
}
