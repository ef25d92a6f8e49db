//! Stopping, in the REPL: "never mind" while the robot waits for an answer stops the
//! order (its action cancelled on the robot); `:cancel N` takes a queued order out of
//! the queue before it starts.

mod script;

use script::converse;

#[test]
fn never_mind_stops_the_order_being_served() {
    let t = converse(
        &["--speed", "10", "-v"],
        "bring me a pepsi\nnever mind\n:plan\nbring me a water\non the end table\n",
    );
    // The question in flight was cancelled on the robot, and the order ended there.
    assert!(
        t.contains("askobjloc(pepsi1,alice): cancelled: Alice told me to stop"),
        "{t}"
    );
    assert!(t.contains("robot: OK, Alice, I stopped that order."), "{t}");
    assert!(t.contains("order 1 abandoned"), "{t}");
    assert!(t.contains("(no plan: the robot is idle)"), "{t}");
    assert!(!t.contains("Here is your pepsi"), "{t}");
    // And the next order is served as usual.
    assert!(t.contains("robot: Here is your water, Alice."), "{t}");
}

#[test]
fn cancel_with_a_number_takes_a_queued_order_out() {
    let t = converse(
        &["--speed", "10"],
        "bring me a pepsi\n:as bob\nbring me a coke\n:cancel 2\n:cancel 7\n:as alice\non the end table\n",
    );
    let stopped = t.find("robot: OK, Bob, I stopped that order.").expect(&t);
    let served = t.find("robot: Here is your pepsi, Alice.").expect(&t);
    assert!(stopped < served, "{t}");
    assert!(t.contains("order 2 abandoned"), "{t}");
    assert!(
        t.contains("steward: there is no order 7 being served or waiting"),
        "{t}"
    );
    // Bob's order never started.
    assert!(!t.contains("where is the coke?"), "{t}");
}
