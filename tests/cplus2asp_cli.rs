//! `steward plan` and `steward compile` on domains written in Cplus2ASP's BC: what a
//! plan prints follows the domain's `:- show` and `:- hide`.

use std::process::Command;

fn steward(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("steward runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code(), text)
}

#[test]
fn a_plan_prints_what_show_and_hide_let_it() {
    let domain = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/reasoner/tests/data/cplus2asp/show.bc"
    );
    let (code, text) = steward(&["plan", "--domain", domain, "--query", "tidy", "--states"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("A plan of 4 steps."), "{text}");
    let steps: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("   "))
        .map(str::trim)
        .collect();
    // Only the car's picking is shown among the actions, and of the changes only where
    // the toys end up.
    let actions: Vec<&&str> = steps.iter().filter(|l| !l.starts_with("->")).collect();
    assert_eq!(actions.len(), 1, "{text}");
    assert!(actions[0].ends_with("pick(car)"), "{text}");
    let changes: Vec<&&str> = steps.iter().filter(|l| l.starts_with("->")).collect();
    assert_eq!(changes.len(), 2, "{text}");
    assert!(changes.iter().all(|c| c.contains("=box")), "{text}");
    assert!(!text.contains("hand"), "{text}");
    // The translation is whole: it is what clingo plans with.
    let (code, text) = steward(&["compile", domain, "--query", "tidy"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("act(drop(X1))"), "{text}");
}

#[test]
fn a_query_without_a_label_is_numbered_from_zero() {
    let domain = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/reasoner/tests/data/cplus2asp/switches.bc"
    );
    let (code, text) = steward(&["plan", "--domain", domain, "--query", "0"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("A plan of 2 steps."), "{text}");
    assert!(
        !text.contains("_f"),
        "the checker's own fluents are not shown: {text}"
    );
}

/// `steward plan` with the built-in GPSR laws over the Eindhoven arena, for a cola
/// brought to the operator, with `extra` arguments.
fn gpsr_cola_plan(extra: &[&str]) -> (Option<i32>, String) {
    let mut args = vec![
        "plan",
        "--domain",
        "gpsr",
        "--home",
        "scenarios/arenas/eindhoven2024.json",
        "--goal",
        "obtained(O,operator), cola(O)",
    ];
    args.extend_from_slice(extra);
    steward(&args)
}

/// `--domain gpsr` plans with the built-in GPSR laws over an arena, for its operator.
#[test]
fn the_gpsr_laws_plan_for_the_operator_of_an_arena() {
    let (code, text) = gpsr_cola_plan(&[]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("fetch(cola1)"), "{text}");
}

/// A fact given with `--fact` is closed under the laws of the focused domain: the cola
/// said to be on the dinner table is fetched from there. (Closing it in the whole
/// arena's domain took minutes.)
#[test]
fn a_fact_steers_a_gpsr_plan() {
    let (code, text) = gpsr_cola_plan(&["--fact", "believeobjloc(cola1,dinnertable1)."]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("0  moveto(dinnertable1)"), "{text}");
}
