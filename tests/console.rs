//! The console shows the conversation: who said what, one plain line for each action,
//! the robot's speech; the planner's reasoning (plans, assumptions, discrepancies in
//! ASP) only with `-v`. And a queued order for a drink someone else was just given.

mod script;

use script::converse;

/// A line that holds ASP: an atom with arguments (`askobjloc(pepsi1,alice)`), a rule.
fn asp_in(line: &str) -> bool {
    let atom = line
        .split(|c: char| !(c.is_ascii_alphanumeric() || "_(),".contains(c)))
        .any(|w| {
            let Some((name, rest)) = w.split_once('(') else {
                return false;
            };
            !name.is_empty()
                && name
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
                && rest.ends_with(')')
                && rest.len() > 1
                && rest[..rest.len() - 1]
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || "_,".contains(c))
        });
    atom || line.contains(":-")
}

const THREE_ORDERS: &str = "\
bring me a pepsi
on the end table
:why
:as bob
bring me a coke
I do not know
go to the kitchen
:why
";

#[test]
fn a_conversation_of_three_orders_prints_no_asp_without_verbose() {
    let t = converse(&["--speed", "10"], THREE_ORDERS);
    let asp: Vec<&str> = t.lines().filter(|l| asp_in(l)).collect();
    assert!(asp.is_empty(), "ASP on the console: {asp:#?}\n{t}");
    for line in [
        "alice> bring me a pepsi",
        "robot: Alice, where is the pepsi?",
        "robot: OK, I will look on the end table.",
        "(going to the end table)",
        "(looking for the pepsi)",
        "robot: Here is your pepsi, Alice.",
        "robot: Bob, where is the coke?",
        "robot: OK, I will search for it.",
        "robot: Here is your coke, Bob.",
        "(going to the kitchen)",
        "order 3 done",
    ] {
        assert!(t.contains(line), "no {line:?}:\n{t}");
    }
    // The coke is not where the search starts: the robot says how it goes on, and
    // `:why` says why it planned again in words.
    assert!(t.contains("robot: I could not find the coke on "), "{t}");
    assert!(t.contains("; I will try the "), "{t}");
    assert!(
        t.contains("I planned order 2 again because looking for the coke did not work"),
        "{t}"
    );
}

/// The same conversation with `-v` shows the planner's reasoning, in ASP: the check
/// above can see ASP where there is some.
#[test]
fn verbose_shows_the_planners_reasoning_in_asp() {
    let t = converse(
        &["--speed", "10", "-v"],
        "bring me a pepsi\non the end table\n",
    );
    assert!(t.contains("plan for order 1"), "{t}");
    assert!(t.lines().any(asp_in), "{t}");
    assert!(t.contains("told: believeobjloc(pepsi1,endtable1)"), "{t}");
}

/// Guards the bug "a queued order for the same drink is dropped": Bob's order for a
/// coke, queued while Alice's was served, was planned for the coke Alice had just been
/// given, found no plan, and was abandoned with "I know no way to do that". It must look
/// for another coke, and ask Bob where it is.
#[test]
fn a_queued_order_for_the_same_drink_is_not_dropped() {
    let t = converse(
        &["--home", "scenarios/experiment_home.json", "--speed", "10"],
        "\
bring me a coke
:as bob
bring me a coke
:as alice
on the side board
:as bob
on the dining table
:world
",
    );
    assert!(t.contains("order 2 queued, 1 before it"), "{t}");
    assert!(!t.contains("I know no way to do that"), "{t}");
    assert!(!t.contains("order 2 abandoned"), "{t}");
    assert!(t.contains("robot: Here is your coke, Alice."), "{t}");
    assert!(t.contains("robot: Bob, where is the coke?"), "{t}");
    assert!(t.contains("robot: Here is your coke, Bob."), "{t}");
    assert!(t.contains("bob got coke_"), "{t}");
}
