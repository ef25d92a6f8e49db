//! The lexicon files as data: each loads, the whole builds over the paper's home and the
//! arenas (the test arena, Eindhoven's and the boathouse), no file names a home noun, every name of a home gets an entry, every
//! constant of a meaning is one the interpreter reads, and a broken entry is refused
//! with its file, line and column.

use steward_grammar::{Phrase, Term, parse_lexicon};
use steward_parser::lexicon::{CLASSES, FILES, Lexicon};
use steward_parser::{LexiconError, Parser, Vocabulary, lf};

const ARENAS: &[(&str, &str)] = &[
    (
        "the test arena",
        include_str!("../../tests/corpus/arena.json"),
    ),
    (
        "the Eindhoven arena",
        include_str!("../../scenarios/arenas/eindhoven2024.json"),
    ),
    (
        "the boathouse",
        include_str!("../../scenarios/arenas/boathouse.json"),
    ),
];

fn homes() -> Vec<(&'static str, Vocabulary)> {
    let mut out = vec![(
        "the paper's home",
        Vocabulary::default_home().expect("default home"),
    )];
    for (name, text) in ARENAS {
        let home = steward_core::Home::parse(text, name).unwrap_or_else(|e| panic!("{e}"));
        out.push((name, Vocabulary::from_home(&home).expect("its names")));
    }
    out
}

#[test]
fn every_lexicon_file_loads() {
    for (name, text) in FILES {
        let entries = parse_lexicon(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(!entries.is_empty(), "{name} has no entries");
    }
    for (home, vocab) in homes() {
        let lexicon = Lexicon::builtin(&vocab).unwrap_or_else(|e| panic!("{home}: {e}"));
        assert!(
            lexicon.entries().len() > 500,
            "{home}: {} entries",
            lexicon.entries().len()
        );
    }
}

/// The home is the one source of nouns and names: a lexicon file that spelled one out
/// would disagree with a home that renames it. Only nouns and noun phrases compete
/// with the home's names: a colour ("orange") may be a kind's name as well.
#[test]
fn no_lexicon_file_names_a_home_noun() {
    for (home, vocab) in homes() {
        let names: Vec<String> = vocab
            .symbols()
            .flat_map(|n| n.names.iter().chain(&n.plurals))
            .map(|n| n.to_lowercase())
            .collect();
        for (file, text) in FILES {
            for entry in parse_lexicon(text).expect("parses") {
                let noun = matches!(entry.category.base(), Some("N" | "NP"));
                if let Phrase::Words(words) = &entry.phrase
                    && noun
                {
                    let phrase = words.join(" ");
                    assert!(
                        !names.contains(&phrase),
                        "{file}:{}: '{phrase}' is a name in {home}: it belongs in the home file",
                        entry.line
                    );
                }
            }
        }
    }
}

#[test]
fn every_name_of_a_home_gets_an_entry() {
    for (home, vocab) in homes() {
        let lexicon = Lexicon::builtin(&vocab).expect("builds");
        for named in vocab.symbols() {
            for name in named.names.iter().chain(&named.plurals) {
                let words: Vec<String> = steward_parser::token::tokenize(name)
                    .words
                    .into_iter()
                    .map(|t| t.text)
                    .collect();
                let found = lexicon.entries().iter().any(|e| {
                    e.words == words && e.source.symbol.as_deref() == Some(named.id.as_str())
                });
                assert!(found, "{home}: no entry for '{name}' ({})", named.id);
            }
        }
    }
}

/// The constants of a meaning, and apart from them the data symbols (the laws' own,
/// in the argument positions `lf::data_args` names).
fn constants(t: &Term, out: &mut Vec<String>, data: &mut Vec<String>) {
    if let Some((head, args)) = t.as_predicate()
        && !lf::data_args(head).is_empty()
    {
        out.push(head.to_string());
        for (k, a) in args.iter().enumerate() {
            if lf::data_args(head).contains(&k) {
                constants(a, data, &mut Vec::new());
            } else {
                constants(a, out, data);
            }
        }
        return;
    }
    match t {
        Term::Const(c) => out.push(c.to_string()),
        Term::Var(_) => {}
        Term::App(f, a) => {
            constants(f, out, data);
            constants(a, out, data);
        }
        Term::Lam(_, b) => constants(b, out, data),
    }
}

/// Guards against a misspelt constant in a meaning ("brnig"), which would parse but
/// mean nothing the interpreter reads.
#[test]
fn every_constant_of_a_meaning_is_read_by_the_interpreter() {
    for (file, text) in FILES {
        for entry in parse_lexicon(text).expect("parses") {
            let mut found = Vec::new();
            let mut data = Vec::new();
            constants(&entry.semantics, &mut found, &mut data);
            for d in data {
                assert!(
                    steward_parser::asp::is_constant(&d),
                    "{file}:{}: the data symbol '{d}' is not an ASP constant",
                    entry.line
                );
            }
            for c in found {
                assert!(
                    lf::is_constant(&c) || c == steward_grammar::PLACEHOLDER,
                    "{file}:{}: '{c}' is not a constant of the logical form (parser/src/lf.rs)",
                    entry.line
                );
            }
        }
    }
}

#[test]
fn template_classes_are_the_documented_ones() {
    for (file, text) in FILES {
        for entry in parse_lexicon(text).expect("parses") {
            if let Phrase::Class(c) = &entry.phrase {
                assert!(
                    CLASSES.contains(&c.as_str()),
                    "{file}:{}: <{c}>",
                    entry.line
                );
            }
        }
    }
}

/// Each broken lexicon and the error it must give, with its place.
#[test]
fn a_broken_entry_is_refused_with_its_place() {
    let vocab = Vocabulary::default_home().expect("home");
    let cases: &[(&str, &str)] = &[
        (
            "bring := (S[imp]/NP : \\x. bring(x, me)\n",
            "broken.lex: 1:21: expected ')'",
        ),
        (
            "ok := NP : a\nfind := S[imp]/NP \\x. find(x)\n",
            "broken.lex: 2:",
        ),
        (
            "<drinks> := N : $\n",
            "broken.lex:1: no class of words '<drinks>'",
        ),
        (
            "don't := S[dcl] : dontknow\n",
            "broken.lex:1: the phrase 'don't' can never match",
        ),
    ];
    for (text, expected) in cases {
        let e = Parser::with_lexicon(vocab.clone(), &[("broken.lex", text)])
            .expect_err(text)
            .to_string();
        assert!(e.starts_with(expected), "{text:?}: {e}");
    }
    let mut bad_home = steward_core::Home::paper();
    bad_home.people[0].id = "it".into();
    let bad_home = Vocabulary::from_home(&bad_home);
    assert!(matches!(
        bad_home.map_err(LexiconError::from),
        Err(LexiconError::Vocabulary(_))
    ));
}
