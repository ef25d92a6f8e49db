//! `steward parse` end to end: the real binary, its JSON and text output, stdin, the
//! context options, another home, and its exit statuses.

mod parser_support;

use std::process::Output;
use std::time::Duration;

/// Runs `steward parse ARGS` with `stdin`, failing the test if it takes over 60 s.
fn steward_parse(args: &[&str], stdin: &str) -> Output {
    let mut all = vec!["parse"];
    all.extend_from_slice(args);
    parser_support::steward(&all, stdin, Duration::from_secs(60))
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

fn json_lines(o: &Output) -> Vec<serde_json::Value> {
    stdout(o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{l}: {e}")))
        .collect()
}

#[test]
fn json_gives_the_five_fields_of_a_command() {
    let out = steward_parse(
        &["--json", "--speaker", "Alice", "bring", "me", "a", "pepsi"],
        "",
    );
    assert_eq!(out.status.code(), Some(0));
    let v = &json_lines(&out)[0];
    assert_eq!(
        *v,
        serde_json::json!({
            "text": "bring me a pepsi",
            "kind": "command",
            "logical_form": "bring(a(pepsi), me)",
            "asp": ["goal(1) :- obtained(O,alice,maxstep), pepsi(O).", ":- not goal(1)."],
            "unknown_words": [],
        })
    );
}

#[test]
fn each_line_of_stdin_is_an_answer_to_the_question_asked() {
    let out = steward_parse(
        &["--json", "--asked", "pepsi1"],
        "on the dining table\n\nin the dining room\nI don't know\nit is not on the cabinet\n",
    );
    let asp: Vec<serde_json::Value> = json_lines(&out).iter().map(|v| v["asp"].clone()).collect();
    assert_eq!(
        asp,
        [
            serde_json::json!(["believeobjloc(pepsi1,diningtable1)."]),
            serde_json::json!(["believeobjloc(pepsi1,diningroom1)."]),
            serde_json::json!(["needsearch(pepsi1)."]),
            serde_json::json!(["-believeobjloc(pepsi1,cabinet1)."]),
        ]
    );
}

#[test]
fn another_home_brings_its_own_names() {
    let out = steward_parse(
        &[
            "--json",
            "--home",
            "tests/corpus/arena.json",
            "--speaker",
            "alex",
        ],
        "bring me the chips from the sofa\n",
    );
    let v = &json_lines(&out)[0];
    assert_eq!(
        v["asp"][0],
        "goal(1) :- obtained(O,alex,maxstep), fetchedfrom(O,sofa1,maxstep), chips(O)."
    );
    // The paper's home has no sofa.
    let out = steward_parse(&["--json"], "bring me the chips from the sofa\n");
    assert_eq!(
        json_lines(&out)[0]["unknown_words"],
        serde_json::json!(["chips", "sofa"])
    );
}

#[test]
fn a_sentence_not_understood_exits_1_and_names_its_words() {
    let out = steward_parse(&["--json"], "bring me a banana\nyes\n");
    assert_eq!(out.status.code(), Some(1));
    let lines = json_lines(&out);
    assert_eq!(lines[0]["kind"], "unknown");
    assert_eq!(lines[0]["logical_form"], serde_json::Value::Null);
    assert_eq!(lines[0]["unknown_words"], serde_json::json!(["banana"]));
    assert_eq!(lines[1]["kind"], "affirm");
}

/// `--json` says why a sentence understood is not supported, as the robot would say
/// it, with no column in it.
#[test]
fn json_gives_the_reason_of_an_unsupported_sentence() {
    let out = steward_parse(
        &["--json", "--speaker", "alice"],
        "clean the dining table\nbring me the drinks\n",
    );
    assert_eq!(out.status.code(), Some(0));
    let lines = json_lines(&out);
    assert_eq!(lines[0]["kind"], "unsupported");
    assert_eq!(lines[0]["why"], "I cannot clean the dining table");
    assert_eq!(lines[1]["kind"], "unsupported");
    assert_eq!(
        lines[1]["why"],
        "say how many: I can bring two or more things (\"two cokes\"), not all there are"
    );
    let unknown = steward_parse(&["--json"], "bring me a peppsi\n");
    let v = &json_lines(&unknown)[0];
    assert_eq!(v["why"], "unknown words: 'peppsi'");
    assert_eq!(v["question"], "did you mean pepsi?");
}

#[test]
fn without_a_speaker_me_is_reported_not_guessed() {
    let out = steward_parse(&[], "bring me a pepsi\n");
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    assert!(text.contains("kind      unsupported"), "{text}");
    assert!(text.contains("I do not know who you are"), "{text}");
}

#[test]
fn the_text_output_shows_form_and_asp() {
    let out = steward_parse(
        &["--speaker", "bob", "--analyses"],
        "find a coke in the kitchen then grasp it and bring it to Bob\n",
    );
    let text = stdout(&out);
    assert!(text.contains("kind      command"), "{text}");
    assert!(
        text.contains(
            "form      then(find(loc(a(coke), in(the(kitchen1)))), and(take(it), bring(it, bob)))"
        ),
        "{text}"
    );
    assert!(
        text.contains("found(O,T1), believeobjloc(O,kitchen1,T1), holding(O,T2), obtained(O,bob,maxstep), T1<T2, coke(O)."),
        "{text}"
    );
    assert!(text.contains("  analysis  S[imp]"), "{text}");
}

#[test]
fn bad_options_are_errors_that_say_why() {
    for (args, needle) in [
        (
            vec!["--speaker", "carol", "hi"],
            "--speaker carol: no such person",
        ),
        (
            vec!["--asked", "table1", "hi"],
            "'table' is not a kind of the home",
        ),
        (vec!["--instance", "coke", "hi"], "write KIND=SYMBOL"),
        (
            vec!["--home", "tests/corpus/none.json", "hi"],
            "cannot read the home file",
        ),
    ] {
        let out = steward_parse(&args, "");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// The operator who gives GPSR commands is a speaker in any arena, as in `eval --gpsr`:
/// `--speaker operator` was refused as "no such person in the home".
#[test]
fn the_operator_speaks_in_an_arena() {
    let out = steward_parse(
        &[
            "--json",
            "--home",
            "scenarios/arenas/eindhoven2024.json",
            "--speaker",
            "operator",
            "bring me a cola from the dinner table",
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(0), "{}", stdout(&out));
    let v = &json_lines(&out)[0];
    assert!(
        v["asp"][0]
            .as_str()
            .is_some_and(|a| a.contains("obtained(O,operator,maxstep)")),
        "{v}"
    );
}
