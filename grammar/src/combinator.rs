//! The combinators of CCG, one type each, over signs (a category paired with a meaning
//! of any [`Semantics`]), and [`Rules`]: the one list of the combinators a grammar
//! enables.
//!
//! | rule | categories | meaning |
//! |---|---|---|
//! | forward application (`>`) | `X/Y  Y => X` | `f(a)` |
//! | backward application (`<`) | `Y  X\Y => X` | `f(a)` |
//! | forward composition (`>B`) | `X/Y  Y/Z => X/Z` | `\z. f(g(z))` |
//! | backward composition (`<B`) | `Y\Z  X\Y => X\Z` | `\z. f(g(z))` |
//! | coordination (`<&>`) | `X  conj  X => X` | `\z... c(l(z...), r(z...))` |
//! | forward type raising (`>T`) | `X => T/(T\X)` | `\f. f(a)` |
//! | backward type raising (`<T`) | `X => T\(T/X)` | `\f. f(a)` |
//! | type change (`*`) | `X => Y` | `m(a)`, the change's own meaning `m` |
//!
//! Features unify across the rule: in `S[X]/S[X]  S[imp]` the result is `S[imp]`.

use crate::category::{Category, Slash, Unifier};
use crate::term::Term;
use std::fmt;

/// What a meaning must support for the combinators to build it.
pub trait Semantics: Clone {
    /// The function applied to the argument: application.
    fn apply(function: &Self, argument: &Self) -> Self;
    /// `\z. outer(inner(z))`: composition.
    fn compose(outer: &Self, inner: &Self) -> Self;
    /// `\f. f(argument)`: type raising.
    fn raise(argument: &Self) -> Self;
    /// The conjunction applied to both conjuncts, under `arity` shared arguments:
    /// `\z1...zn. conj(left(z1...zn), right(z1...zn))`.
    fn coordinate(conjunction: &Self, left: &Self, right: &Self, arity: usize) -> Self;
}

/// Categories alone: a recogniser, with no meaning built.
impl Semantics for () {
    fn apply(_: &(), _: &()) {}
    fn compose(_: &(), _: &()) {}
    fn raise(_: &()) {}
    fn coordinate(_: &(), _: &(), _: &(), _: usize) {}
}

/// Lambda terms, beta-reduced after every combination.
impl Semantics for Term {
    fn apply(function: &Term, argument: &Term) -> Term {
        Term::app(function.clone(), argument.clone())
            .normalize()
            .term
    }

    fn compose(outer: &Term, inner: &Term) -> Term {
        let z = crate::reduce::fresh_apart("z", &[outer, inner]);
        let body = Term::app(
            outer.clone(),
            Term::app(inner.clone(), Term::Var(z.clone())),
        );
        Term::Lam(z, body.into()).normalize().term
    }

    fn raise(argument: &Term) -> Term {
        let f = crate::reduce::fresh_apart("f", &[argument]);
        Term::Lam(f.clone(), Term::app(Term::Var(f), argument.clone()).into())
            .normalize()
            .term
    }

    fn coordinate(conjunction: &Term, left: &Term, right: &Term, arity: usize) -> Term {
        if arity == 0 {
            // Complete conjuncts: nothing to abstract over, and nothing to name.
            return Term::apply_all(conjunction.clone(), [left.clone(), right.clone()])
                .normalize()
                .term;
        }
        let mut avoid = conjunction.names();
        avoid.extend(left.names());
        avoid.extend(right.names());
        let mut vars = Vec::with_capacity(arity);
        for _ in 0..arity {
            let v = crate::reduce::fresh_name("z", &avoid);
            avoid.insert(v.clone());
            vars.push(v);
        }
        let under =
            |t: &Term| Term::apply_all(t.clone(), vars.iter().map(|v| Term::Var(v.clone())));
        let mut body = Term::apply_all(conjunction.clone(), [under(left), under(right)]);
        for v in vars.iter().rev() {
            body = Term::Lam(v.clone(), body.into());
        }
        body.normalize().term
    }
}

/// A category paired with its meaning.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sign<S> {
    pub category: Category,
    pub semantics: S,
}

impl<S> Sign<S> {
    pub fn new(category: Category, semantics: S) -> Sign<S> {
        Sign {
            category,
            semantics,
        }
    }
}

impl<S: fmt::Display> fmt::Display for Sign<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} : {}", self.category, self.semantics)
    }
}

/// A rule that combines two adjacent signs.
pub trait Binary<S: Semantics>: Send + Sync {
    /// The rule's short name in derivations (`>`, `<B`).
    fn name(&self) -> &'static str;
    /// The combination of `left` and `right`, if the rule applies.
    fn combine(&self, left: &Sign<S>, right: &Sign<S>) -> Option<Sign<S>>;
}

/// The functor's parts if it has the given slash.
fn functor(c: &Category, want: Slash) -> Option<(&Category, &Category)> {
    match c {
        Category::Functor { result, slash, arg } if *slash == want => Some((result, arg)),
        _ => None,
    }
}

/// `right` with its feature variables renamed apart from `left`'s, so that a variable
/// named `X` in each is not mistaken for one.
fn apart(left: &Category, right: &Category) -> Category {
    let taken = left.vars();
    if taken.is_empty() {
        // Nothing to rename apart from: most categories have no variables.
        return right.clone();
    }
    right.rename_apart(&taken)
}

/// `X/Y  Y => X`.
#[derive(Clone, Copy, Debug, Default)]
pub struct ForwardApplication;

impl<S: Semantics> Binary<S> for ForwardApplication {
    fn name(&self) -> &'static str {
        ">"
    }
    fn combine(&self, left: &Sign<S>, right: &Sign<S>) -> Option<Sign<S>> {
        let (x, y) = functor(&left.category, Slash::Forward)?;
        let arg = apart(&left.category, &right.category);
        let mut u = Unifier::new();
        u.unify(y, &arg)
            .then(|| Sign::new(u.apply(x), S::apply(&left.semantics, &right.semantics)))
    }
}

/// `Y  X\Y => X`.
#[derive(Clone, Copy, Debug, Default)]
pub struct BackwardApplication;

impl<S: Semantics> Binary<S> for BackwardApplication {
    fn name(&self) -> &'static str {
        "<"
    }
    fn combine(&self, left: &Sign<S>, right: &Sign<S>) -> Option<Sign<S>> {
        let (x, y) = functor(&right.category, Slash::Backward)?;
        let arg = apart(&right.category, &left.category);
        let mut u = Unifier::new();
        u.unify(y, &arg)
            .then(|| Sign::new(u.apply(x), S::apply(&right.semantics, &left.semantics)))
    }
}

/// `X/Y  Y/Z => X/Z`.
#[derive(Clone, Copy, Debug, Default)]
pub struct ForwardComposition;

impl<S: Semantics> Binary<S> for ForwardComposition {
    fn name(&self) -> &'static str {
        ">B"
    }
    fn combine(&self, left: &Sign<S>, right: &Sign<S>) -> Option<Sign<S>> {
        let (x, y) = functor(&left.category, Slash::Forward)?;
        let inner = apart(&left.category, &right.category);
        let (y2, z) = functor(&inner, Slash::Forward)?;
        let mut u = Unifier::new();
        u.unify(y, y2).then(|| {
            Sign::new(
                u.apply(&Category::forward(x.clone(), z.clone())),
                S::compose(&left.semantics, &right.semantics),
            )
        })
    }
}

/// `Y\Z  X\Y => X\Z`.
#[derive(Clone, Copy, Debug, Default)]
pub struct BackwardComposition;

impl<S: Semantics> Binary<S> for BackwardComposition {
    fn name(&self) -> &'static str {
        "<B"
    }
    fn combine(&self, left: &Sign<S>, right: &Sign<S>) -> Option<Sign<S>> {
        let (x, y) = functor(&right.category, Slash::Backward)?;
        let inner = apart(&right.category, &left.category);
        let (y2, z) = functor(&inner, Slash::Backward)?;
        let mut u = Unifier::new();
        u.unify(y, y2).then(|| {
            Sign::new(
                u.apply(&Category::backward(x.clone(), z.clone())),
                S::compose(&right.semantics, &left.semantics),
            )
        })
    }
}

/// `X  conj  X => X`: the middle sign must have the atomic category `conj`; the two
/// conjuncts must unify.
#[derive(Clone, Copy, Debug, Default)]
pub struct Coordination;

impl Coordination {
    pub fn name(&self) -> &'static str {
        "<&>"
    }

    pub fn combine<S: Semantics>(
        &self,
        left: &Sign<S>,
        conj: &Sign<S>,
        right: &Sign<S>,
    ) -> Option<Sign<S>> {
        if !conj.category.is_conj() {
            return None;
        }
        let r = apart(&left.category, &right.category);
        let mut u = Unifier::new();
        if !u.unify(&left.category, &r) {
            return None;
        }
        let category = u.apply(&left.category);
        let arity = category.arity();
        Some(Sign::new(
            category,
            S::coordinate(&conj.semantics, &left.semantics, &right.semantics, arity),
        ))
    }
}

/// Type raising of signs whose category unifies with `from` to `target/(target\from)`
/// (forward) or `target\(target/from)` (backward). A grammar lists the raisings it
/// enables, each with its target, so that raising never runs free.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TypeRaising {
    pub direction: Slash,
    pub from: Category,
    pub target: Category,
}

impl TypeRaising {
    pub fn forward(from: Category, target: Category) -> TypeRaising {
        TypeRaising {
            direction: Slash::Forward,
            from,
            target,
        }
    }

    pub fn backward(from: Category, target: Category) -> TypeRaising {
        TypeRaising {
            direction: Slash::Backward,
            from,
            target,
        }
    }

    pub fn name(&self) -> &'static str {
        match self.direction {
            Slash::Forward => ">T",
            Slash::Backward => "<T",
        }
    }

    pub fn raise<S: Semantics>(&self, sign: &Sign<S>) -> Option<Sign<S>> {
        let mut u = Unifier::new();
        if !u.unify(&self.from, &sign.category) {
            return None;
        }
        let x = sign.category.clone();
        let t = self.target.clone();
        let category = match self.direction {
            Slash::Forward => Category::forward(t.clone(), Category::backward(t, x)),
            Slash::Backward => Category::backward(t.clone(), Category::forward(t, x)),
        };
        Some(Sign::new(category, S::raise(&sign.semantics)))
    }
}

/// A unary type change `X => Y` that applies its own meaning to the sign's: CCGbank's
/// bare noun phrase, `N => NP` with `\n. a(n)`, for an article a person did not say.
/// Variables of `from` and `to` are shared (`N[X] => NP[X]` keeps the number).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TypeChange<S> {
    pub from: Category,
    pub to: Category,
    pub meaning: S,
}

impl<S: Semantics> TypeChange<S> {
    pub fn name(&self) -> &'static str {
        "*"
    }

    /// The sign changed, if its category unifies with `from`.
    pub fn change(&self, sign: &Sign<S>) -> Option<Sign<S>> {
        let rule = Category::forward(self.to.clone(), self.from.clone());
        let x = apart(&rule, &sign.category);
        let mut u = Unifier::new();
        u.unify(&self.from, &x)
            .then(|| Sign::new(u.apply(&self.to), S::apply(&self.meaning, &sign.semantics)))
    }
}

/// The combinators a grammar enables: the one list the chart parser consults.
pub struct Rules<S: Semantics + 'static> {
    pub binary: Vec<&'static dyn Binary<S>>,
    /// Whether `X conj X => X` applies.
    pub coordination: Option<Coordination>,
    pub raising: Vec<TypeRaising>,
    pub changes: Vec<TypeChange<S>>,
}

impl<S: Semantics + 'static> Clone for Rules<S> {
    fn clone(&self) -> Rules<S> {
        Rules {
            binary: self.binary.clone(),
            coordination: self.coordination,
            raising: self.raising.clone(),
            changes: self.changes.clone(),
        }
    }
}

impl<S: Semantics + 'static> fmt::Debug for Rules<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = self.binary.iter().map(|r| r.name()).collect();
        f.debug_struct("Rules")
            .field("binary", &names)
            .field("coordination", &self.coordination.is_some())
            .field("raising", &self.raising)
            .field("changes", &self.changes.len())
            .finish()
    }
}

impl<S: Semantics + 'static> Rules<S> {
    /// Application only: the smallest useful grammar.
    pub fn application() -> Rules<S> {
        Rules {
            binary: vec![&ForwardApplication as &dyn Binary<S>, &BackwardApplication],
            coordination: None,
            raising: Vec::new(),
            changes: Vec::new(),
        }
    }

    /// Application, harmonic composition and coordination, and no type raising:
    /// add raisings with [`Rules::with_raising`].
    pub fn standard() -> Rules<S> {
        Rules {
            binary: vec![
                &ForwardApplication as &dyn Binary<S>,
                &BackwardApplication,
                &ForwardComposition,
                &BackwardComposition,
            ],
            coordination: Some(Coordination),
            raising: Vec::new(),
            changes: Vec::new(),
        }
    }

    pub fn with_raising(mut self, raising: TypeRaising) -> Rules<S> {
        self.raising.push(raising);
        self
    }

    pub fn with_change(mut self, change: TypeChange<S>) -> Rules<S> {
        self.changes.push(change);
        self
    }

    /// Every combination of two adjacent signs the binary rules allow, each with the
    /// name of its rule.
    pub fn combine(&self, left: &Sign<S>, right: &Sign<S>) -> Vec<(&'static str, Sign<S>)> {
        self.binary
            .iter()
            .filter_map(|rule| rule.combine(left, right).map(|s| (rule.name(), s)))
            .collect()
    }

    /// Every raising of a sign the grammar enables.
    pub fn raise(&self, sign: &Sign<S>) -> Vec<(&'static str, Sign<S>)> {
        self.raising
            .iter()
            .filter_map(|r| r.raise(sign).map(|s| (r.name(), s)))
            .collect()
    }
}
