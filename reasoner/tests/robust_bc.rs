//! No BC text breaks the reasoner: the repository's domains and test descriptions
//! mutated, and soups of BC's tokens, are read, checked and translated, or refused with
//! an error at a `file:line:column` that is in the text, within a time limit and a
//! thread's stack. What checks translates into a program clingo reads. Goals and facts
//! in the parser's form, mutated, are read against the serve-drink domain or refused at
//! a line and column of theirs.

use proptest::prelude::*;
use steward_core::home::Home;
use steward_reasoner::bc::{self, BcError, Description};
use steward_reasoner::domain::{SERVE_DRINK, SERVE_DRINK_NAME, home_bc, serve_drink};
use steward_reasoner::goal::{Goal, GoalError, parse_facts, query_part};
use steward_reasoner::translate::{render_part, translate};
use steward_testkit::{CASE_LIMIT, config, mutated, seeds, token_soup, within};

/// Pieces of BC: directives, kinds of constant, law words, operators, names of the
/// serve-drink domain, numbers at the edge of an `i64`, what starts a comment or a
/// string, and characters whose bytes look like blanks (the last of 'Ѕ' is 0x85).
const TOKENS: &[&str] = &[
    ":-",
    "sorts",
    "objects",
    "constants",
    "variables",
    "macros",
    "query",
    "include",
    "initial",
    "focus",
    "::",
    ">>",
    "..",
    ";",
    ",",
    ".",
    "(",
    ")",
    "=",
    "~",
    "&",
    "if",
    "ifcons",
    "after",
    "causes",
    "where",
    "nonexecutable",
    "impossible",
    "default",
    "inertial",
    "exogenous",
    "noconcurrency",
    "constraint",
    "false",
    "true",
    "none",
    "inertialFluent",
    "sdFluent",
    "simpleFluent",
    "action",
    "exogenousAction",
    "rigid",
    "attribute",
    "boolean",
    "label",
    "maxstep",
    "B",
    "L",
    "X",
    "_",
    "block",
    "loc",
    "thing",
    "person",
    "roboloc",
    "objloc",
    "moveto",
    "0",
    "1",
    "2..7",
    "0..3",
    "9223372036854775807",
    "-9223372036854775808",
    "4294967296",
    "\\=",
    "<",
    ">=",
    "+",
    "-",
    "*",
    "/",
    "mod",
    "->",
    "+none",
    // Cplus2ASP's BC, and constructs of other languages it reads.
    "caused",
    "never",
    "not",
    "++",
    "->>",
    "<->",
    "[",
    "]",
    "\\/",
    "/\\",
    "|",
    "==",
    "=<",
    "<>",
    "//",
    "abs",
    "#1",
    "#",
    "infinity",
    "show",
    "hide",
    "all",
    "may cause",
    "unless",
    "always",
    "@",
    "#begin_lua",
    "#end_lua.",
    "/*",
    "*/",
    "%",
    "\n",
    "'",
    "\"",
    "é",
    "Ѕ",
    "\u{a0}",
    " ",
];

/// The larger of the ranges a mutation may write; what checks must still translate fast.
const SOUP: usize = 80;

/// Where an error says it is must be in the text it names: a file given, a line of it,
/// a column on that line or just past its end.
fn assert_located(e: &BcError, sources: &[(&str, &str)]) {
    let at = e.location();
    if let BcError::Io { .. } = e {
        // An include that cannot be read: at the include, in a file given.
        assert!(
            sources.iter().any(|(name, _)| *name == at.file),
            "{e}: not in a file given"
        );
    }
    let Some((_, text)) = sources.iter().find(|(name, _)| *name == at.file) else {
        panic!("{e}: {} is not one of the texts", at.file);
    };
    let lines: Vec<&str> = text.split('\n').collect();
    assert!(
        at.line >= 1 && at.line <= lines.len(),
        "{e}: line {} of {}",
        at.line,
        lines.len()
    );
    let width = lines[at.line - 1].chars().count();
    assert!(
        at.column >= 1 && at.column <= width + 1,
        "{e}: column {} of a line of {width}",
        at.column
    );
    assert!(!e.to_string().trim().is_empty());
}

/// The whole program a description makes: its translation and each query's part.
fn program(d: &Description) -> String {
    let mut text = translate(d).text();
    for q in &d.queries {
        render_part(&mut text, "#program check(t).", &query_part(d, q, "q"));
    }
    text
}

/// Reads, checks and translates texts as one description, on a thread of its own
/// within the time limit; what checks must be a program clingo reads.
fn check_sources(sources: Vec<(String, String)>) {
    let owned = sources.clone();
    let result = within(CASE_LIMIT, "read, check and translate", move || {
        let refs: Vec<(&str, &str)> = owned
            .iter()
            .map(|(n, t)| (n.as_str(), t.as_str()))
            .collect();
        bc::parse_sources(&refs).map(|d| program(&d))
    });
    let refs: Vec<(&str, &str)> = sources
        .iter()
        .map(|(n, t)| (n.as_str(), t.as_str()))
        .collect();
    match result {
        Ok(text) => {
            // clingo makes symbols one thread at a time (`planner::clingo_lock`).
            let _lock = steward_reasoner::planner::clingo_lock();
            let mut ctl = clingo::control(vec!["--warn=none".into()]).expect("a clingo control");
            ctl.add("base", &[], &text)
                .unwrap_or_else(|e| panic!("clingo does not read the translation: {e}\n{text}"));
        }
        Err(e) => assert_located(&e, &refs),
    }
}

fn check_text(text: String) {
    check_sources(vec![("mutated.bc".into(), text)]);
}

/// The serve-drink laws as given, with the paper's home declared after them.
fn with_the_home(laws: String) -> Vec<(String, String)> {
    vec![
        (SERVE_DRINK_NAME.into(), laws),
        ("<home declarations>".into(), home_bc(&Home::paper())),
    ]
}

fn domain() -> &'static Description {
    static D: std::sync::OnceLock<Description> = std::sync::OnceLock::new();
    D.get_or_init(|| serve_drink(&Home::paper(), None).expect("the serve-drink domain"))
}

/// A goal or facts error must point into the text.
fn assert_goal_error_in(e: &GoalError, text: &str) {
    let lines: Vec<&str> = text.split('\n').collect();
    assert!(
        e.line >= 1 && e.line <= lines.len(),
        "{e}: line {} of {}",
        e.line,
        lines.len()
    );
    let width = lines[e.line - 1].chars().count();
    assert!(
        e.column >= 1 && e.column <= width + 1,
        "{e}: column {} of a line of {width}",
        e.column
    );
}

/// Pieces of goals and facts.
const GOAL_TOKENS: &[&str] = &[
    "goal(1)",
    ":-",
    "not",
    ",",
    ".",
    "(",
    ")",
    "O",
    "T1",
    "T2",
    "<",
    "maxstep",
    "0",
    "9223372036854775807",
    "obtained",
    "pepsi",
    "alice",
    "believeobjloc",
    "-",
    "=",
    "~",
    ":~",
    "[1@1]",
    "\n",
    "_",
    "roboloc",
    "kitchen1",
];

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn mutated_bc_files_check_or_say_where(text in mutated(seeds::texts(&seeds::bc()), TOKENS)) {
        check_text(text);
    }

    #[test]
    fn soups_of_bc_tokens_check_or_say_where(text in token_soup(TOKENS, SOUP)) {
        check_text(text);
    }
}

proptest! {
    #![proptest_config(config(24))]

    /// The serve-drink laws mutated, with a home: the description the robot plans with.
    #[test]
    fn the_mutated_serve_drink_domain_checks_with_the_home_or_says_where(
        laws in mutated(vec![SERVE_DRINK.to_string()], TOKENS),
    ) {
        check_sources(with_the_home(laws));
    }
}

proptest! {
    #![proptest_config(config(128))]

    #[test]
    fn mutated_goals_read_or_say_where(text in mutated(seeds::goals(), GOAL_TOKENS)) {
        let t = text.clone();
        let result = within(CASE_LIMIT, "goal", move || {
            Goal::parse(&t, domain()).map(|g| g.check_part(domain(), "g").len())
        });
        match result {
            Ok(blocks) => prop_assert!(blocks > 0),
            Err(e) => assert_goal_error_in(&e, &text),
        }
    }

    #[test]
    fn mutated_facts_read_or_say_where(text in mutated(seeds::facts(), GOAL_TOKENS)) {
        let t = text.clone();
        let result = within(CASE_LIMIT, "facts", move || parse_facts(&t, domain()).map(|f| f.len()));
        if let Err(e) = result {
            assert_goal_error_in(&e, &text);
        }
    }
}

/// Checks a text on a thread of its own and returns its error, which must be located.
fn refused(what: &str, text: String) -> BcError {
    let shown = text.clone();
    let result = within(CASE_LIMIT, what, move || {
        bc::parse_str(&text, "deep.bc").map(|d| program(&d).len())
    });
    match result {
        Ok(n) => panic!("{what}: checked, with a program of {n} bytes"),
        Err(e) => {
            assert_located(&e, &[("deep.bc", &shown)]);
            e
        }
    }
}

const HEAD: &str = ":- sorts s. :- objects a :: s.\n\
    :- constants f :: inertialFluent; g(s) :: inertialFluent; n :: inertialFluent(0..3).\n";

/// Guards the nesting limit: each of these once overflowed the stack (the parser, the
/// checker and the drop of the syntax tree recurse once a level). Now each is refused
/// where it goes too deep.
#[test]
fn nesting_past_the_limit_is_refused_where_it_goes_too_deep() {
    let n = 5000;
    let cases = [
        (
            "parentheses",
            format!("{HEAD}n = {}1{}.", "(".repeat(n), ")".repeat(n)),
            3,
        ),
        ("negations", format!("{HEAD}f if {}f.", "~".repeat(n)), 3),
        ("minus signs", format!("{HEAD}n = {}1.", "-".repeat(n)), 3),
        (
            "arguments",
            format!("{HEAD}f if g({}a{}).", "h(".repeat(n), ")".repeat(n)),
            3,
        ),
        ("operators", format!("{HEAD}n = {}1.", "1 + ".repeat(n)), 3),
        (
            "objects",
            format!(
                ":- sorts s. :- objects {}a{} :: s.",
                "b(".repeat(n),
                ")".repeat(n)
            ),
            1,
        ),
    ];
    for (what, text, line) in cases {
        let e = refused(what, text);
        assert!(
            e.to_string().contains("at most 32 levels of nesting"),
            "{what}: {e}"
        );
        assert_eq!(e.location().line, line, "{what}: {e}");
    }
    // At the limit a term still reads.
    let at_limit = format!("{HEAD}n = {}1{}.", "(".repeat(32), ")".repeat(32));
    bc::parse_str(&at_limit, "deep.bc").unwrap_or_else(|e| panic!("{e}"));
}

/// Guards macro expansion: a macro defined in terms of itself once recursed until the
/// stack overflowed, and macros that each use the next twice would have taken 2^40
/// steps. Both are refused at a macro's name.
#[test]
fn a_macro_in_terms_of_itself_or_too_large_is_refused() {
    let e = refused(
        "a cycle",
        ":- macros n -> m + 1; m -> n.\n:- sorts s. :- objects a(1..n) :: s.".into(),
    );
    assert_eq!(
        e.to_string(),
        "deep.bc:1:11: macro n is defined in terms of itself: n -> m -> n"
    );
    let chain: Vec<String> = (0..40)
        .map(|k| format!("m{k} -> m{} + m{}", k + 1, k + 1))
        .collect();
    let e = refused(
        "a doubling chain",
        format!(
            ":- macros {}; m40 -> 1.\n:- sorts s. :- objects a(1..m0) :: s.",
            chain.join("; ")
        ),
    );
    assert!(
        e.to_string()
            .contains("macros may name macros at most 32 deep"),
        "{e}"
    );
    let chain: Vec<String> = (0..20)
        .map(|k| format!("m{k} -> m{} + m{}", k + 1, k + 1))
        .collect();
    let e = refused(
        "a short doubling chain",
        format!(
            ":- macros {}; m20 -> 1.\n:- sorts s. :- objects a(1..m0) :: s.",
            chain.join("; ")
        ),
    );
    assert!(
        e.to_string().contains("expands into more than 10000 terms"),
        "{e}"
    );
    // A macro with a parameter that doubles it, used inside itself 30 times, would
    // make 2^30 terms where it is used; it is refused there.
    let e = refused(
        "a doubling use",
        format!(
            ":- macros d(#1) -> #1 + #1.\n:- sorts s. :- objects a(1..{}1{}) :: s.",
            "d(".repeat(30),
            ")".repeat(30)
        ),
    );
    assert!(e.to_string().contains("more than 10000 terms"), "{e}");
    assert_eq!(e.location().line, 2, "{e}");
}

/// Guards the count of objects: `a(1..9000000000000)` once tried to allocate 432 TB
/// and aborted, and a range sort as large would have made a fact for each value.
#[test]
fn ranges_past_the_count_of_values_are_refused_before_they_are_made() {
    for (what, text) in [
        (
            "objects",
            ":- sorts s. :- objects a(1..9000000000000) :: s.".to_string(),
        ),
        (
            "objects of two ranges",
            ":- sorts s. :- objects a(1..1000, 1..1000) :: s.".into(),
        ),
        (
            "a value sort",
            ":- constants c :: inertialFluent(0..9223372036854775807).".into(),
        ),
        (
            "a variable's sort",
            ":- variables I :: -9223372036854775807..0.".into(),
        ),
    ] {
        let e = refused(what, text);
        assert!(e.to_string().contains("at most 100000"), "{what}: {e}");
    }
}

/// Guards the walks of the sort hierarchy: a chain of 20000 sorts once overflowed the
/// stack (the objects of a sort and the subsort test recursed once a level), and a
/// lattice of 40 levels of two sorts each has 2^40 paths, which the subsort test
/// followed one by one.
#[test]
fn deep_and_wide_sort_hierarchies_check_in_time() {
    let chain: Vec<String> = (0..20_000).map(|k| format!("s{k}")).collect();
    let text = format!(
        ":- sorts {}.\n:- objects a :: s19999.\n:- constants f(s0) :: inertialFluent.\n:- variables X :: s19999.\nf(X) if f(X).",
        chain.join(" >> ")
    );
    let d = within(CASE_LIMIT, "a chain", move || {
        bc::parse_str(&text, "deep.bc").map(|d| program(&d))
    });
    assert!(
        d.unwrap_or_else(|e| panic!("{e}"))
            .contains("s0(X) :- s1(X).")
    );
    let mut links = Vec::new();
    for level in 0..40 {
        for a in ["a", "b"] {
            for b in ["a", "b"] {
                links.push(format!("l{level}{a} >> l{}{b}", level + 1));
            }
        }
    }
    let text = format!(
        ":- sorts {}; other.\n:- objects x :: l40a; y :: other.\n:- constants f(l0a) :: inertialFluent; g(other) :: inertialFluent.\n:- variables X :: l40a.\nf(X) if f(X).",
        links.join("; ")
    );
    let d = within(CASE_LIMIT, "a lattice", move || {
        bc::parse_str(&text, "deep.bc").map(|d| program(&d))
    });
    assert!(
        d.unwrap_or_else(|e| panic!("{e}"))
            .contains("l0a(X) :- l1a(X).")
    );
    // A cycle is still found, at the link that closes it.
    let e = refused("a cycle", ":- sorts a >> b >> c; c >> a.".into());
    assert_eq!(
        e.to_string(),
        "deep.bc:1:28: sort 'a' would be a subsort of itself"
    );
}

/// Guards the steps of a query: `maxstep :: 0..4294967296` once wrapped to `0..0`
/// without a word, and step 4294967297 to step 1.
#[test]
fn query_steps_past_what_the_planner_counts_are_refused() {
    let e = refused(
        "maxstep",
        format!("{HEAD}:- query label :: q; maxstep :: 0..4294967296; maxstep: f."),
    );
    assert!(e.to_string().contains("up to 4294967295"), "{e}");
    let e = refused(
        "a step",
        format!("{HEAD}:- query label :: q; 4294967297: f."),
    );
    assert!(e.to_string().contains("up to 4294967295"), "{e}");
}

/// Guards the sort with `none` added: `none` is added once (`plane**` named a sort
/// of its own for every star).
#[test]
fn none_is_added_to_a_sort_once() {
    let e = refused(
        "stars",
        ":- sorts s. :- constants c :: inertialFluent(s**).".into(),
    );
    assert_eq!(
        e.to_string(),
        "deep.bc:1:48: 'none' is already added to this sort"
    );
}

/// Guards includes: `:- include '/dev/zero'.` once read until memory ran out.
#[cfg(unix)]
#[test]
fn an_include_of_what_is_not_a_file_is_refused() {
    for path in ["/dev/zero", "/dev/null", "."] {
        let e = refused(path, format!(":- include '{path}'."));
        assert!(matches!(e, BcError::Io { .. }), "{path}: {e}");
        assert!(e.to_string().contains("it is not a file"), "{path}: {e}");
    }
}

/// Guards bare file names of includes: `:- include aЅ.` once panicked, the name read
/// by bytes and cut inside 'Ѕ' (whose last byte, 0x85, passed for a line break). Found
/// by the `bc` fuzz target.
#[test]
fn a_bare_include_name_is_read_by_characters() {
    let e = refused("a name", ":- include aЅ.".into());
    let BcError::Io { path, .. } = &e else {
        panic!("{e}");
    };
    assert!(path.ends_with("aЅ") || path.ends_with("aЅ.bc"), "{e}");
    // The fuzzer's input itself.
    let e = refused(
        "the fuzzer's input",
        "%\0b (os\n:- include hi\0\0\0\0\0'.\u{14}\0.\u{10cf85}.\n\0\n:-\u{19}c \0..~".into(),
    );
    assert!(
        matches!(e, BcError::Syntax { .. } | BcError::Io { .. }),
        "{e}"
    );
}
