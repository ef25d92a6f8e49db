//! No text breaks the text form: random and mutated lexicon files, categories and terms
//! parse, or fail with errors at a line and column that are in the text, within a time
//! limit and a thread's stack; and what parses prints as something that parses to the
//! same again.

use proptest::prelude::*;
use steward_grammar::{TextError, parse_category, parse_lexicon, parse_term};
use steward_testkit::{CASE_LIMIT, config, mutated, seeds, token_soup, within};

/// Pieces of the lexicon format, for insertions and soups.
const TOKENS: &[&str] = &[
    "(",
    ")",
    "[",
    "]",
    "/",
    "\\",
    ":=",
    ":",
    "|",
    "@",
    "#",
    "$",
    ".",
    ",",
    "<kind>",
    "<nothing>",
    "NP",
    "S[imp]",
    "N[sg]",
    "PP[to]",
    "\\x.",
    "\\x y.",
    "x",
    "f(",
    "bring",
    "me",
    "4294967296",
    " ",
    "\n",
    "é",
];

/// Where a syntax error says it is must be in the text: its line exists, and its
/// column is on that line or just past its end.
fn assert_in_text(e: &TextError, text: &str) {
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        e.line >= 1 && e.line <= lines.len().max(1),
        "line {} of {} lines: {e}",
        e.line,
        lines.len()
    );
    let width = lines.get(e.line - 1).map_or(0, |l| l.chars().count());
    assert!(
        e.column >= 1 && e.column <= width + 1,
        "column {} of a line of {width}: {e}",
        e.column
    );
}

fn check_lexicon(text: String) {
    let shown = text.clone();
    let result = within(CASE_LIMIT, "parse_lexicon", move || {
        parse_lexicon(&text).map(|entries| {
            entries
                .iter()
                .map(|e| (e.category.to_string(), e.semantics.to_string()))
                .collect::<Vec<_>>()
        })
    });
    match result {
        Ok(printed) => {
            for (category, term) in printed {
                let again = parse_category(&category)
                    .unwrap_or_else(|e| panic!("{category} does not parse again: {e}"));
                assert_eq!(again.to_string(), category);
                let again = parse_term(&term)
                    .unwrap_or_else(|e| panic!("{term} does not parse again: {e}"));
                assert_eq!(again.to_string(), term);
            }
        }
        Err(errors) => {
            assert!(!errors.0.is_empty());
            for e in &errors.0 {
                assert_in_text(e, &shown);
            }
        }
    }
}

fn check_one(text: String) {
    let t = text.clone();
    let (category, term) = within(CASE_LIMIT, "parse_category and parse_term", move || {
        (
            parse_category(&t).map(|c| c.to_string()),
            parse_term(&t).map(|m| m.to_string()),
        )
    });
    match category {
        Ok(c) => assert_eq!(parse_category(&c).map(|x| x.to_string()), Ok(c)),
        Err(e) => assert_in_text(&e, &text),
    }
    match term {
        Ok(m) => assert_eq!(parse_term(&m).map(|x| x.to_string()), Ok(m)),
        Err(e) => assert_in_text(&e, &text),
    }
}

proptest! {
    #![proptest_config(config(200))]

    #[test]
    fn mutated_lexicon_files_parse_or_say_where(text in mutated(seeds::texts(&seeds::lexicon()), TOKENS)) {
        check_lexicon(text);
    }

    #[test]
    fn mutated_entry_lines_parse_or_say_where(text in mutated(
        seeds::texts(&seeds::lexicon()).iter().flat_map(|t| t.lines().filter(|l| l.contains(":=")).map(str::to_string).collect::<Vec<_>>()).collect(),
        TOKENS,
    )) {
        check_lexicon(text.clone());
        if let Some((_, rest)) = text.split_once(":=") {
            let (category, term) = rest.split_once(':').unwrap_or((rest, rest));
            check_one(category.to_string());
            check_one(term.to_string());
        }
    }

    #[test]
    fn random_text_parses_or_says_where(text in "\\PC{0,120}") {
        check_lexicon(text.clone());
        check_one(text);
    }

    #[test]
    fn soups_of_the_format_parse_or_say_where(text in token_soup(TOKENS, 60)) {
        check_lexicon(text.clone());
        check_one(text);
    }
}

/// The deepest nestings, each refused at the place it goes too deep. They once overflowed
/// the stack: a thousand `(` in one category was enough on a thread's 2 MiB.
#[test]
fn nesting_past_the_limit_is_refused_where_it_goes_too_deep() {
    let deep = |open: &str, inner: &str, close: &str, n: usize| {
        format!("{}{inner}{}", open.repeat(n), close.repeat(n))
    };
    let cases: Vec<(&str, String, bool)> = vec![
        ("category parentheses", deep("(", "NP", ")", 100_000), true),
        ("category slashes", vec!["NP"; 100_000].join("/"), true),
        ("term parentheses", deep("(", "a", ")", 100_000), false),
        ("term applications", deep("f(", "a", ")", 100_000), false),
        (
            "term arguments",
            format!("f({})", vec!["a"; 100_000].join(",")),
            false,
        ),
        (
            "term argument lists",
            format!("f{}", "(a)".repeat(100_000)),
            false,
        ),
        (
            "abstraction variables",
            format!("\\{}. a", vec!["x"; 100_000].join(" ")),
            false,
        ),
        (
            "abstractions",
            format!("{}a", "\\x. ".repeat(100_000)),
            false,
        ),
    ];
    for (what, text, is_category) in cases {
        let err = within(CASE_LIMIT, what, move || {
            if is_category {
                parse_category(&text).map(|_| ()).unwrap_err()
            } else {
                parse_term(&text).map(|_| ()).unwrap_err()
            }
        });
        assert!(err.expected.contains("levels of nesting"), "{what}: {err}");
        assert_eq!(err.line, 1, "{what}: {err}");
    }
    // At the limit itself, a nesting still parses.
    let at_limit = format!("{}NP{}", "(".repeat(32), ")".repeat(32));
    assert!(parse_category(&at_limit).is_ok());
    let at_limit = format!("{}a{}", "f(".repeat(32), ")".repeat(32));
    assert_eq!(parse_term(&at_limit).map(|t| t.depth()), Ok(32));
}

/// A lexicon line that nests too deeply is an error of that line, as any other.
#[test]
fn a_lexicon_line_nested_too_deeply_is_an_error_of_its_line() {
    let text = format!(
        "bring := S[imp]/NP : \\x. bring(x, me)\nx := {}NP{} : x\n",
        "(".repeat(5000),
        ")".repeat(5000)
    );
    let errors = within(CASE_LIMIT, "lexicon", move || {
        parse_lexicon(&text).unwrap_err()
    });
    assert_eq!(errors.0.len(), 1);
    assert_eq!(errors.0[0].line, 2, "{errors}");
}
