//! Tests of the grammar: each form of declaration, law, formula and query, and where
//! a failure to parse is told.

use super::*;

fn items(text: &str) -> Vec<Item> {
    parse_file(text, 0).unwrap_or_else(|(o, m)| panic!("at {o}: {m}"))
}

fn error(text: &str) -> (usize, String) {
    parse_file(text, 0).expect_err("should not parse")
}

#[test]
fn declarations_parse() {
    let it = items(
        ":- sorts loc >> block; gripper.\n:- objects blk(1..4) :: block; table :: loc.\n\
         :- constants loc(block) :: inertialFluent(loc); pos(loc) :: sdFluent(table*);\n\
           size(loc) :: 0..3; move(block, loc) :: action.\n:- variables B, B1 :: block; I :: 1..N.",
    );
    assert_eq!(it.len(), 4);
    let Item::Sorts(chains) = &it[0] else {
        panic!()
    };
    assert_eq!(
        chains[0]
            .iter()
            .map(|n| n.text.as_str())
            .collect::<Vec<_>>(),
        ["loc", "block"]
    );
    let Item::Constants(groups) = &it[2] else {
        panic!()
    };
    assert_eq!(groups.len(), 4);
    assert!(matches!(
        &groups[1].kind,
        ConstantKind::Kind {
            value: Some(SortRef::WithNone(..)),
            ..
        }
    ));
    assert!(matches!(
        &groups[2].kind,
        ConstantKind::Sort(SortRef::Range { .. })
    ));
}

#[test]
fn laws_of_every_form_parse() {
    let it = items(
        "loc(B) = L if loc(B1) = L ifcons ~f after move(B, L).\n\
         move(B, L) causes loc(B) = L if f.\n\
         nonexecutable move(B, L) if loc(B1) = B.\n\
         impossible loc(B1) = B, loc(B2) = B where B1 \\= B2.\n\
         default ~in_tower(B).\n constraint f after g.\n inertial f, g.\n exogenous e.\n\
         noconcurrency.\n false after a & b.\n f if g after h.",
    );
    assert_eq!(it.len(), 11);
    let law = |i: usize| match &it[i] {
        Item::Law(l) => l.as_ref().clone(),
        other => panic!("not a law: {other:?}"),
    };
    let LawForm::Basic {
        if_, ifcons, after, ..
    } = law(0).form
    else {
        panic!()
    };
    assert!(if_.is_some() && ifcons.is_some() && after.is_some());
    let w = law(3).where_.expect("a where clause");
    assert!(matches!(
        w.literals[0],
        Literal::Compare {
            op: CompareOp::Ne,
            ..
        }
    ));
}

#[test]
fn a_missing_period_is_named() {
    let (at, msg) = error("f if g\n g if h.");
    assert_eq!(msg, "expected '.' after law");
    assert_eq!(at, 6);
}

#[test]
fn queries_parse() {
    let it = items(
        ":- query label :: stack; maxstep :: 2..7; 0: loc(B) = table; maxstep: loc(b2) = b1.",
    );
    let Item::Query(q) = &it[0] else { panic!() };
    assert_eq!(q.items.len(), 4);
}

/// The one literal of the body of the one law of `text`.
fn body(text: &str) -> Literal {
    let it = items(text);
    let Item::Law(law) = &it[0] else {
        panic!("not a law")
    };
    let LawForm::Impossible { body, .. } = &law.form else {
        panic!("not impossible")
    };
    assert_eq!(body.literals.len(), 1, "{body:?}");
    body.literals[0].clone()
}

#[test]
fn connectives_bind_as_in_cplus2asp() {
    // `<->` loosest, then `->>`, then `++`, then `&`.
    let Literal::Equiv(a, _, _) = body("impossible p ++ q & r ->> s <-> t.") else {
        panic!()
    };
    let [Literal::Implies(a, _, _)] = a.literals.as_slice() else {
        panic!("{a:?}")
    };
    let [Literal::Or(parts, _)] = a.literals.as_slice() else {
        panic!("{a:?}")
    };
    assert_eq!(parts[1].literals.len(), 2, "q & r");
    // Implication associates to the left.
    let Literal::Implies(a, _, _) = body("impossible p ->> q ->> r.") else {
        panic!()
    };
    assert!(matches!(a.literals[0], Literal::Implies(..)));
}

#[test]
fn a_parenthesised_term_reads_on_as_a_term() {
    let Literal::Compare { op, lhs, .. } = body("impossible (X + 1) * 2 < 3.") else {
        panic!()
    };
    assert_eq!(op, CompareOp::Lt);
    assert!(matches!(lhs.kind, TermKind::Binary(ArithOp::Mul, ..)));
    let Literal::Compare { lhs, .. } = body("impossible -(X + 1) < 3.") else {
        panic!()
    };
    assert!(matches!(lhs.kind, TermKind::Minus(_)));
    // A negated formula, and a negated literal.
    assert!(matches!(body("impossible -(p & q)."), Literal::Not(..)));
    assert!(matches!(
        body("impossible -(c = v)."),
        Literal::Compare {
            op: CompareOp::Ne,
            ..
        }
    ));
    assert!(matches!(body("impossible not p."), Literal::Not(..)));
}

#[test]
fn cplus2asp_comparisons_read() {
    for (text, want) in [
        ("impossible c == 3.", CompareOp::Eq),
        ("impossible c =< 3.", CompareOp::Le),
        ("impossible X <> Y.", CompareOp::Ne),
        ("impossible X @< Y.", CompareOp::Lt),
        ("impossible X @>= Y.", CompareOp::Ge),
        ("impossible X eq Y.", CompareOp::Eq),
        ("impossible X neq Y.", CompareOp::Ne),
    ] {
        let Literal::Compare { op, .. } = body(text) else {
            panic!("{text}")
        };
        assert_eq!(op, want, "{text}");
    }
    let (_, msg) = error("impossible X = 1..3.");
    assert!(
        msg.starts_with("'..' makes a range only in declarations"),
        "{msg}"
    );
}

#[test]
fn quantifiers_read() {
    let Literal::Quantified {
        quantifiers,
        body: b,
        ..
    } = body("impossible [\\/X /\\Y | p(X) & ~q(Y)].")
    else {
        panic!()
    };
    assert_eq!(quantifiers.len(), 2);
    assert_eq!(quantifiers[0].0, Quantifier::Exists);
    assert_eq!(quantifiers[1].1.text, "Y");
    assert_eq!(b.literals.len(), 2);
}

#[test]
fn comments_are_skipped() {
    let it = items("% a comment\nf if g. % trailing\n% last");
    assert_eq!(it.len(), 1);
    let it = items("/* a comment\nof lines */ f if /* here too */ g.");
    assert_eq!(it.len(), 1);
}

/// The parser once kept the start of the file and its id on the thread (`BASE`), set by
/// whoever parsed last: a goal read between two parses of BC moved every later span.
/// The cursor carries them now, so spans name the file given and count from its start,
/// whatever was parsed before or alongside.
#[test]
fn spans_name_the_file_they_were_parsed_in_whatever_was_parsed_between() {
    let first = "f if g.";
    let second = "% a comment\nh if k.";
    let a = parse_file(first, 4).expect("parses");
    let b = parse_file(second, 7).expect("parses");
    let Item::Law(law) = &a[0] else { panic!() };
    assert_eq!((law.span.file, law.span.start, law.span.end), (4, 0, 7));
    let Item::Law(law) = &b[0] else { panic!() };
    assert_eq!((law.span.file, law.span.start, law.span.end), (7, 12, 19));
}

/// The depth of nesting was a counter on the thread that a guard brought down again;
/// the cursor carries it now. A text refused for nesting too deeply leaves nothing
/// behind: the next text, nested to the limit, still parses.
#[test]
fn a_text_refused_for_nesting_leaves_no_depth_behind() {
    let too_deep = format!(
        "f if {}g{}.",
        "(".repeat(MAX_DEPTH + 1),
        ")".repeat(MAX_DEPTH + 1)
    );
    let (_, msg) = error(&too_deep);
    assert_eq!(msg, TOO_DEEP);
    let at_limit = format!(
        "f if {}g{}.",
        "(".repeat(MAX_DEPTH - 1),
        ")".repeat(MAX_DEPTH - 1)
    );
    assert_eq!(items(&at_limit).len(), 1);
}
