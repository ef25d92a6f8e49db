//! Properties of the lambda layer over random terms: substitution never captures a free
//! variable, renaming bound variables changes nothing, a beta step is a substitution,
//! and a normal form is normal.

use proptest::prelude::*;
use std::collections::BTreeSet;
use steward_grammar::{Name, Term};

/// Terms over a few names, so that clashes (and so captures) are frequent.
fn term() -> impl Strategy<Value = Term> {
    let leaf = prop_oneof![
        prop::sample::select(vec!["x", "y", "z", "w"]).prop_map(Term::var),
        prop::sample::select(vec!["a", "b", "f"]).prop_map(Term::constant),
    ];
    leaf.prop_recursive(5, 40, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(f, a)| Term::app(f, a)),
            (prop::sample::select(vec!["x", "y", "z"]), inner).prop_map(|(x, b)| Term::lam(x, b)),
        ]
    })
}

/// The term with every binder renamed to a new name, by substitution.
fn rename_binders(t: &Term, next: &mut usize) -> Term {
    match t {
        Term::Var(_) | Term::Const(_) => t.clone(),
        Term::App(f, a) => Term::app(rename_binders(f, next), rename_binders(a, next)),
        Term::Lam(x, b) => {
            *next += 1;
            let fresh = format!("r{next}");
            let body = b.substitute(x, &Term::var(&fresh));
            Term::lam(&fresh, rename_binders(&body, next))
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, .. ProptestConfig::default() })]

    /// The free variables after substitution are exactly the ones before, less `x`, plus
    /// those of the value where `x` occurred: none is captured, none appears from
    /// nowhere.
    #[test]
    fn substitution_captures_nothing(m in term(), n in term(), x in prop::sample::select(vec!["x", "y", "z"])) {
        let result = m.substitute(x, &n);
        let mut expected: BTreeSet<Name> = m.free_vars();
        let occurs = expected.remove(x);
        if occurs {
            expected.extend(n.free_vars());
        }
        prop_assert_eq!(result.free_vars(), expected, "{} [{} := {}] = {}", m, x, n, result);
    }

    #[test]
    fn renaming_bound_variables_keeps_the_alpha_key(m in term()) {
        let renamed = rename_binders(&m, &mut 0);
        prop_assert_eq!(m.alpha_key(), renamed.alpha_key(), "{} vs {}", m, renamed);
    }

    #[test]
    fn a_beta_step_is_a_substitution(body in term(), arg in term(), x in prop::sample::select(vec!["x", "y", "z"])) {
        let redex = Term::app(Term::lam(x, body.clone()), arg.clone());
        let by_beta = redex.normalize_with(300);
        let by_subst = body.substitute(x, &arg).normalize_with(300);
        if by_beta.complete && by_subst.complete {
            prop_assert_eq!(by_beta.term.alpha_key(), by_subst.term.alpha_key());
        }
    }

    #[test]
    fn a_normal_form_is_normal_and_stays_put(m in term()) {
        let r = m.normalize_with(300);
        if r.complete {
            prop_assert!(!r.term.has_redex());
            let again = r.term.normalize_with(300);
            prop_assert_eq!(again.term.alpha_key(), r.term.alpha_key());
        }
    }
}
