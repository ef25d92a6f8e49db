//! The text form of categories, terms and lexicon entries: what parses, how it prints,
//! and where an error is reported (line:column).

use steward_grammar::{Phrase, parse_category, parse_entry, parse_lexicon, parse_term};

#[test]
fn categories_print_as_they_parse() {
    for (text, printed) in [
        ("NP", "NP"),
        ("S[imp]", "S[imp]"),
        ("S[imp]/NP/NP", "(S[imp]/NP)/NP"),
        ("(S[imp]/PP[to])/NP", "(S[imp]/PP[to])/NP"),
        ("S\\(S/NP)", "S\\(S/NP)"),
        (" ( NP[X] \\ NP[X] ) / NP ", "(NP[X]\\NP[X])/NP"),
        ("((S))", "S"),
    ] {
        let c = parse_category(text).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert_eq!(c.to_string(), printed);
        assert_eq!(parse_category(printed).unwrap(), c);
    }
}

#[test]
fn terms_print_as_they_parse() {
    for (text, printed) in [
        (r"\x. find(x)", r"\x. find(x)"),
        (r"\r x. bring(x, r)", r"\r x. bring(x, r)"),
        (r"\r. \x. bring(x,r)", r"\r x. bring(x, r)"),
        ("a(pepsi)", "a(pepsi)"),
        ("f(a)(b)", "f(a, b)"),
        (r"(\x. x)(a)", r"(\x. x)(a)"),
        (r"\p. p(alice)", r"\p. p(alice)"),
        ("$", "$"),
    ] {
        let t = parse_term(text).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert_eq!(t.to_string(), printed);
        assert_eq!(parse_term(printed).unwrap(), t);
    }
}

#[test]
fn errors_say_where_and_what() {
    for (text, at) in [
        ("S/", "1:3: expected a category after the slash"),
        ("(S/NP", "1:6: expected ')' closing the category"),
        ("S[imp", "1:6: expected ']'"),
        ("S/NP)", "1:5: expected a category"),
        ("", "1:1: expected a category"),
    ] {
        let e = parse_category(text).expect_err(text).to_string();
        assert!(e.starts_with(at), "{text:?}: {e}");
    }
    for (text, at) in [
        (r"\x find(x)", "1:8: expected '.' after the variables"),
        ("f(a,", "1:5: expected an argument"),
        ("f(a b)", "1:5: expected ')' or ','"),
        (r"\. x", "1:2: expected a variable"),
    ] {
        let e = parse_term(text).expect_err(text).to_string();
        assert!(e.starts_with(at), "{text:?}: {e}");
    }
}

#[test]
fn lexicon_lines_give_one_entry_per_phrase() {
    let text = "# verbs\n\
                look for | search for := S[imp]/NP : \\x. find(x)  # two phrases\n\
                \n\
                <kind> := N[sg] : $ @ 2\n";
    let entries = parse_lexicon(text).expect("parses");
    assert_eq!(entries.len(), 3);
    assert_eq!(
        entries[0].phrase,
        Phrase::Words(vec!["look".into(), "for".into()])
    );
    assert_eq!(
        entries[1].phrase,
        Phrase::Words(vec!["search".into(), "for".into()])
    );
    assert_eq!(entries[0].line, 2);
    assert_eq!(entries[2].phrase, Phrase::Class("kind".into()));
    assert_eq!(entries[2].cost, 2);
    let pepsi = entries[2].instantiate(vec!["pepsi".into()], "pepsi");
    assert_eq!(pepsi.semantics.to_string(), "pepsi");
    assert_eq!(entries[0].semantics.to_string(), r"\x. find(x)");
}

#[test]
fn lexicon_errors_name_every_bad_line() {
    let text = "find := S[imp]/NP : \\x. find(x)\n\
                Find := S[imp]/NP : \\x. find(x)\n\
                take := S[imp]/ : \\x. take(x)\n\
                get := S[imp]/NP \\x. get(x)\n";
    let errors = parse_lexicon(text).expect_err("three bad lines").0;
    let shown: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
    assert_eq!(errors.len(), 3, "{shown:?}");
    assert!(shown[0].starts_with("2:1: expected"), "{}", shown[0]);
    assert!(
        shown[1].starts_with("3:17: expected a category after the slash"),
        "{}",
        shown[1]
    );
    assert!(
        shown[2].starts_with("4:20: expected ':' after the category"),
        "{}",
        shown[2]
    );
    assert!(parse_entry("x := NP : a @ lots").is_err());
}
