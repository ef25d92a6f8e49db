//! The syntax tree of a BC file, as written: names are not yet resolved, so `f(X) = v`
//! and `X = Y` look alike until the checker knows which names are constants.

use super::source::Span;
pub use steward_asp::{ArithOp, CompareOp};

/// A name as written, with where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Name {
    pub text: String,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// `:- sorts a >> b >> c; d.`: each chain lists sorts from the widest down.
    Sorts(Vec<Vec<Name>>),
    Objects(Vec<ObjectGroup>),
    Constants(Vec<ConstantGroup>),
    Variables(Vec<VariableGroup>),
    Query(Query),
    Include(Vec<Name>),
    Macros(Vec<MacroDef>),
    /// `:- initial F; G.` (a steward extension): literals that hold in the initial state.
    Initial(Vec<Formula>),
    /// `:- focus thing.` (a steward extension): sorts whose objects a plan may leave out
    /// when neither its goal nor its state mentions them.
    Focus(Vec<Name>),
    /// `:- roles goto :: moveto; whereami :: roboloc.` (a steward extension): which
    /// constant or object plays each role the executive knows (`executive::roles`).
    Roles(Vec<(Name, Name)>),
    /// `:- show c, d(X); e = v.`, `:- hide all.`: what a plan shows.
    Show {
        hide: bool,
        /// `None` for `all`.
        atoms: Option<Vec<Literal>>,
        span: Span,
    },
    Law(Box<Law>),
}

/// `N -> 4` or `max(#1, #2) -> ...`: a macro's name, its parameters and its body.
#[derive(Debug, Clone, PartialEq)]
pub struct MacroDef {
    pub name: Name,
    /// The parameters, `#1` or `#name`, with their `#`.
    pub params: Vec<Name>,
    pub body: Term,
}

/// `b1, b2 :: block` or `blk(1..N) :: block`.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectGroup {
    pub objects: Vec<Term>,
    pub sort: SortRef,
}

/// `loc(block), top(peg) :: inertialFluent(location)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantGroup {
    pub constants: Vec<Signature>,
    pub kind: ConstantKind,
}

/// A constant's name and the sorts of its arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct Signature {
    pub name: Name,
    pub args: Vec<SortRef>,
}

/// What follows `::` in a constant declaration: a kind with an optional value sort
/// (`inertialFluent(location)`), or a bare sort, which declares a rigid constant.
#[derive(Debug, Clone, PartialEq)]
pub enum ConstantKind {
    Kind { kind: Name, value: Option<SortRef> },
    Sort(SortRef),
}

#[derive(Debug, Clone, PartialEq)]
pub struct VariableGroup {
    pub variables: Vec<Name>,
    pub sort: SortRef,
}

/// A sort as used in a declaration: a name, an integer range, or a sort with `none`
/// added (`plane+none`, or Cplus2ASP's `plane*`).
#[derive(Debug, Clone, PartialEq)]
pub enum SortRef {
    Named(Name),
    Range { low: Term, high: Term, span: Span },
    WithNone(Box<SortRef>, Span),
}

impl SortRef {
    pub fn span(&self) -> Span {
        match self {
            SortRef::Named(n) => n.span,
            SortRef::Range { span, .. } | SortRef::WithNone(_, span) => *span,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Query {
    pub items: Vec<QueryItem>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum QueryItem {
    Label(Name),
    /// `maxstep :: 5`, `maxstep :: 5..10` or `maxstep :: 5..infinity`.
    MaxStep {
        low: Term,
        high: StepBound,
        span: Span,
    },
    /// `0: F` or `maxstep: F`.
    Condition {
        step: QueryStep,
        formula: Formula,
    },
}

/// The upper end of `maxstep :: N..`.
#[derive(Debug, Clone, PartialEq)]
pub enum StepBound {
    /// `maxstep :: N`: exactly N.
    Exactly,
    To(Term),
    /// `N..infinity`: no bound of the query's own.
    Infinity,
}

#[derive(Debug, Clone, PartialEq)]
pub enum QueryStep {
    At(Term),
    MaxStep,
}

/// A conjunction of literals, joined by `&`, `&&` or `,`; a literal may itself be a
/// formula of Cplus2ASP's connectives (`++`, `->>`, `<->`, `-`, `not`, quantifiers).
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    pub literals: Vec<Literal>,
    pub span: Span,
}

/// `\/X` (for some X) or `/\X` (for every X), in `[\/X /\Y | F]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantifier {
    Exists,
    Forall,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Literal {
    /// `c` or `~c`: a Boolean constant true or false (checked later).
    Atom {
        term: Term,
        negated: bool,
        span: Span,
    },
    /// `a op b` with op one of `= \= < <= > >=`; `c = v` when `a` is a constant.
    Compare {
        op: CompareOp,
        lhs: Term,
        rhs: Term,
        span: Span,
    },
    True(Span),
    False(Span),
    /// `F ++ G ++ ...`: a disjunction.
    Or(Vec<Formula>, Span),
    /// `F ->> G` (or `F -> G`): an implication; its span is the connective's.
    Implies(Box<Formula>, Box<Formula>, Span),
    /// `F <-> G`; its span is the connective's.
    Equiv(Box<Formula>, Box<Formula>, Span),
    /// `-(F)`, `~(F)` or `not F`: the negation of a formula.
    Not(Box<Formula>, Span),
    /// `[\/X /\Y | F]`.
    Quantified {
        quantifiers: Vec<(Quantifier, Name)>,
        body: Box<Formula>,
        span: Span,
    },
}

impl Literal {
    pub fn span(&self) -> Span {
        match self {
            Literal::Atom { span, .. }
            | Literal::Compare { span, .. }
            | Literal::Quantified { span, .. } => *span,
            Literal::True(s)
            | Literal::False(s)
            | Literal::Or(_, s)
            | Literal::Implies(_, _, s)
            | Literal::Equiv(_, _, s)
            | Literal::Not(_, s) => *s,
        }
    }

    /// Whether this is a literal of BC's own, not a formula of connectives.
    pub fn is_simple(&self) -> bool {
        matches!(
            self,
            Literal::Atom { .. } | Literal::Compare { .. } | Literal::True(_) | Literal::False(_)
        )
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    pub kind: TermKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum TermKind {
    Var(String),
    Int(i64),
    /// A name with arguments, or without (`table`, `loc(b1)`).
    App(String, Vec<Term>),
    Binary(ArithOp, Box<Term>, Box<Term>),
    Minus(Box<Term>),
    /// `abs T`, written `abs(T)` too: the absolute value, clingo's `|T|`.
    Abs(Box<Term>),
    /// `#1` or `#name`: a parameter, in the definition of a macro with parameters.
    Param(String),
    /// `1..N` inside an object declaration.
    Range(Box<Term>, Box<Term>),
}

impl Term {
    /// How deeply the term nests: 0 for a variable, a number or a name alone, one more
    /// than its deepest part for an application, an operation or a negative.
    pub fn depth(&self) -> usize {
        match &self.kind {
            TermKind::Var(_) | TermKind::Int(_) | TermKind::Param(_) => 0,
            TermKind::App(_, args) => args.iter().map(|a| 1 + a.depth()).max().unwrap_or(0),
            TermKind::Binary(_, a, b) | TermKind::Range(a, b) => 1 + a.depth().max(b.depth()),
            TermKind::Minus(a) | TermKind::Abs(a) => 1 + a.depth(),
        }
    }
}

/// A law as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Law {
    pub form: LawForm,
    pub where_: Option<Formula>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum LawForm {
    /// `H [if G] [ifcons C] [after D]`: static without `after`, dynamic with it.
    Basic {
        head: Head,
        if_: Option<Formula>,
        ifcons: Option<Formula>,
        after: Option<Formula>,
    },
    /// `A causes H [if G] [ifcons C]`.
    Causes {
        action: Formula,
        heads: Formula,
        if_: Option<Formula>,
        ifcons: Option<Formula>,
    },
    /// `default H [if G] [after D]`.
    Default {
        head: Literal,
        if_: Option<Formula>,
        after: Option<Formula>,
    },
    /// `nonexecutable A [if G]`.
    Nonexecutable {
        action: Formula,
        if_: Option<Formula>,
    },
    /// `impossible G [after D]`.
    Impossible {
        body: Formula,
        after: Option<Formula>,
    },
    /// `constraint F [after D]`.
    Constraint {
        body: Formula,
        after: Option<Formula>,
    },
    /// `inertial c, d [if G] [after H]`, and the same of `exogenous`.
    Inertial(Choice),
    Exogenous(Choice),
    NoConcurrency,
}

/// The constants of `inertial` or `exogenous`, and when the law applies.
#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    pub constants: Vec<Term>,
    pub if_: Option<Formula>,
    pub after: Option<Formula>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Head {
    Literal(Literal),
    False(Span),
}
