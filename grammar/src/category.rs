//! CCG categories: atoms with an optional feature (`S[imp]`, `NP`, `S[X]`) and functors
//! built with a forward or a backward slash, with the feature unification that the
//! combinators use.
//!
//! A category knows nothing of the meaning it carries: the combinators pair it with any
//! [`Semantics`](crate::Semantics).
//!
//! Features are single values written in brackets. A feature whose name starts with an
//! upper-case letter is a variable (`S[X]\S[X]` keeps whatever feature its argument
//! had); an atom without a feature is underspecified and matches any feature.

use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;

/// The category of a conjunction ("and", "then"), the middle of the coordination rule.
pub const CONJ: &str = "conj";

/// The feature of an atomic category.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Feature {
    /// A constant: `S[imp]`.
    Value(Arc<str>),
    /// A variable, bound by unification: `S[X]`.
    Var(Arc<str>),
}

impl Feature {
    /// A feature from its written name: upper-case initial for a variable.
    pub fn named(name: &str) -> Feature {
        if name.starts_with(|c: char| c.is_ascii_uppercase()) {
            Feature::Var(name.into())
        } else {
            Feature::Value(name.into())
        }
    }
}

/// The direction of a functor's argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Slash {
    /// `X/Y`: the argument `Y` is on the right.
    Forward,
    /// `X\Y`: the argument `Y` is on the left.
    Backward,
}

/// A CCG category.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Category {
    /// An atomic category with an optional feature: `NP`, `S[dcl]`.
    Atom {
        base: Arc<str>,
        feature: Option<Feature>,
    },
    /// A functor `result/arg` or `result\arg`.
    Functor {
        result: Arc<Category>,
        slash: Slash,
        arg: Arc<Category>,
    },
}

impl Category {
    /// An atom without a feature.
    pub fn atom(base: &str) -> Category {
        Category::Atom {
            base: base.into(),
            feature: None,
        }
    }

    /// An atom with a feature (a variable when the name is capitalised).
    pub fn with_feature(base: &str, feature: &str) -> Category {
        Category::Atom {
            base: base.into(),
            feature: Some(Feature::named(feature)),
        }
    }

    /// `result/arg`.
    pub fn forward(result: Category, arg: Category) -> Category {
        Category::Functor {
            result: Arc::new(result),
            slash: Slash::Forward,
            arg: Arc::new(arg),
        }
    }

    /// `result\arg`.
    pub fn backward(result: Category, arg: Category) -> Category {
        Category::Functor {
            result: Arc::new(result),
            slash: Slash::Backward,
            arg: Arc::new(arg),
        }
    }

    /// The number of arguments the category takes before it is atomic.
    pub fn arity(&self) -> usize {
        match self {
            Category::Atom { .. } => 0,
            Category::Functor { result, .. } => 1 + result.arity(),
        }
    }

    /// How deeply functors nest: 0 for an atom, one more than the deeper of its parts
    /// for a functor (`(S/NP)/NP` is 2).
    pub fn depth(&self) -> usize {
        match self {
            Category::Atom { .. } => 0,
            Category::Functor { result, arg, .. } => 1 + result.depth().max(arg.depth()),
        }
    }

    /// Whether this is the atomic conjunction category `conj`.
    pub fn is_conj(&self) -> bool {
        matches!(self, Category::Atom { base, .. } if &**base == CONJ)
    }

    /// The base name of an atom, `None` for a functor.
    pub fn base(&self) -> Option<&str> {
        match self {
            Category::Atom { base, .. } => Some(base),
            Category::Functor { .. } => None,
        }
    }

    /// The constant feature of an atom, if it has one.
    pub fn feature_value(&self) -> Option<&str> {
        match self {
            Category::Atom {
                feature: Some(Feature::Value(v)),
                ..
            } => Some(v),
            _ => None,
        }
    }

    /// The feature variables the category mentions.
    pub fn vars(&self) -> Vec<Arc<str>> {
        let mut out = Vec::new();
        self.collect_vars(&mut out);
        out
    }

    fn collect_vars(&self, out: &mut Vec<Arc<str>>) {
        match self {
            Category::Atom {
                feature: Some(Feature::Var(v)),
                ..
            } => {
                if !out.contains(v) {
                    out.push(v.clone());
                }
            }
            Category::Atom { .. } => {}
            Category::Functor { result, arg, .. } => {
                result.collect_vars(out);
                arg.collect_vars(out);
            }
        }
    }

    /// The category with its feature variables renamed so that none is in `taken`.
    pub fn rename_apart(&self, taken: &[Arc<str>]) -> Category {
        let mut map = BTreeMap::new();
        let own = self.vars();
        for v in own.iter().cloned() {
            if taken.contains(&v) {
                let mut i = 1;
                let fresh = loop {
                    let candidate: Arc<str> = format!("{v}{i}").into();
                    if !taken.contains(&candidate) && !own.contains(&candidate) {
                        break candidate;
                    }
                    i += 1;
                };
                map.insert(v, Some(Feature::Var(fresh)));
            }
        }
        if map.is_empty() {
            self.clone()
        } else {
            Unifier { bindings: map }.apply(self)
        }
    }
}

/// Feature bindings made while unifying categories.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Unifier {
    bindings: BTreeMap<Arc<str>, Option<Feature>>,
}

impl Unifier {
    /// No bindings yet.
    pub fn new() -> Unifier {
        Unifier::default()
    }

    /// Unifies two categories, extending the bindings; false when they do not match.
    /// A failed unification may leave partial bindings: discard the unifier then.
    pub fn unify(&mut self, a: &Category, b: &Category) -> bool {
        match (a, b) {
            (
                Category::Atom {
                    base: ba,
                    feature: fa,
                },
                Category::Atom {
                    base: bb,
                    feature: fb,
                },
            ) => ba == bb && self.unify_features(fa.as_ref(), fb.as_ref()),
            (
                Category::Functor {
                    result: ra,
                    slash: sa,
                    arg: aa,
                },
                Category::Functor {
                    result: rb,
                    slash: sb,
                    arg: ab,
                },
            ) => sa == sb && self.unify(ra, rb) && self.unify(aa, ab),
            _ => false,
        }
    }

    /// Follows variable bindings to a constant, an unbound variable or nothing.
    fn resolve(&self, f: Option<&Feature>) -> Option<Feature> {
        let mut current = f.cloned();
        // Bindings never form a cycle (a variable is bound only while unbound, to a
        // resolved feature that is not itself), but bound the walk anyway.
        for _ in 0..=self.bindings.len() {
            match &current {
                Some(Feature::Var(v)) => match self.bindings.get(v) {
                    Some(next) => current = next.clone(),
                    None => return current,
                },
                _ => return current,
            }
        }
        current
    }

    fn unify_features(&mut self, a: Option<&Feature>, b: Option<&Feature>) -> bool {
        let a = self.resolve(a);
        let b = self.resolve(b);
        match (a, b) {
            (None, _) | (_, None) => true,
            (Some(Feature::Value(x)), Some(Feature::Value(y))) => x == y,
            (Some(Feature::Var(x)), Some(Feature::Var(y))) if x == y => true,
            // Two variables: the second takes the first's name, so a result keeps the
            // names of the functor's category where it can.
            (Some(Feature::Var(x)), Some(Feature::Var(y))) => {
                self.bindings.insert(y, Some(Feature::Var(x)));
                true
            }
            (Some(Feature::Var(x)), other) | (other, Some(Feature::Var(x))) => {
                self.bindings.insert(x, other);
                true
            }
        }
    }

    /// The category with the bindings substituted; unbound variables stay.
    pub fn apply(&self, c: &Category) -> Category {
        match c {
            Category::Atom { base, feature } => Category::Atom {
                base: base.clone(),
                feature: self.resolve(feature.as_ref()),
            },
            Category::Functor { result, slash, arg } => Category::Functor {
                result: Arc::new(self.apply(result)),
                slash: *slash,
                arg: Arc::new(self.apply(arg)),
            },
        }
    }
}

impl fmt::Display for Feature {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Feature::Value(v) | Feature::Var(v) => f.write_str(v),
        }
    }
}

impl fmt::Display for Category {
    /// The text form: functors in arguments and results are parenthesised, the
    /// outermost is not: `(S[imp]/NP)/NP`, `S\(S/NP)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn part(c: &Category, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            match c {
                Category::Atom { .. } => write!(f, "{c}"),
                Category::Functor { .. } => write!(f, "({c})"),
            }
        }
        match self {
            Category::Atom {
                base,
                feature: None,
            } => f.write_str(base),
            Category::Atom {
                base,
                feature: Some(feat),
            } => write!(f, "{base}[{feat}]"),
            Category::Functor { result, slash, arg } => {
                part(result, f)?;
                f.write_str(match slash {
                    Slash::Forward => "/",
                    Slash::Backward => "\\",
                })?;
                part(arg, f)
            }
        }
    }
}
