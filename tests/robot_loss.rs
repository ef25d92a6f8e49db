//! The robot lost in the middle of an order: `steward sim` killed (SIGKILL) while it
//! drives to the pepsi, and started again on the same endpoint. The conversation says the
//! robot is gone, waits, takes the restarted robot's own account of where it stands (not
//! where it was), plans again, and still hands the pepsi over: no order is lost.

mod process;

use process::{Steward, free_endpoint};
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(60);

fn sim(ep: &str) -> Steward {
    let mut s = Steward::start(&["sim", "--listen", ep, "--no-answers", "--speed", "10"]);
    s.wait_for("ready under", WAIT);
    s
}

/// "Bring me a pepsi" (on the end table) with a robot killed once steward has printed
/// `line`, and another started in its place: the transcript, once the pepsi is served.
fn killed_after(line: &str) -> String {
    let ep = free_endpoint();
    let mut robot = sim(&ep);
    let mut chat = Steward::start(&["chat", "--connect", &ep, "--no-memory", "-v"]);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for(line, WAIT);
    robot.kill();
    chat.wait_for("the robot is gone: the order waits until it is back", WAIT);
    let _robot = sim(&ep);
    chat.wait_for("the robot is back", WAIT);
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.wait_exit(WAIT);
    chat.text()
}

#[test]
fn a_robot_killed_mid_order_and_restarted_still_serves_the_order() {
    // At the end table, working at the pepsi: the robot dies.
    let t = killed_after("moveto(endtable1): succeeded");
    let back = t.find("the robot is back").expect("seen above");
    let after = &t[back..];
    // The restarted robot stands where it starts, beside Alice, not at the end table,
    // and the executive plans from there: to the end table first, and nothing fails.
    assert!(after.contains("seen: I am at Alice"), "{t}");
    let plan = after
        .lines()
        .find(|l| l.contains("plan for order 1"))
        .expect("a plan after the robot came back");
    assert!(plan.contains(": moveto(endtable1), "), "{plan}");
    assert!(!after.contains(": failed"), "{t}");
    assert_eq!(
        after.matches("replanning:").count(),
        1,
        "one replan for the return, none for a stale check of the old plan:\n{t}"
    );
    // Alice was asked once: what she said survived the robot's loss.
    assert_eq!(t.matches("where is the pepsi?").count(), 1, "{t}");
}

/// Guards "the lifter height and at(plane) are not resynced after a robot's restart"
/// (issue 17): the robot dies with its lifter set to the end table's plane and comes
/// back with it down, beside Alice. Steward takes the robot's word for the lifter too
/// and plans to set it again before it looks for the pepsi, so nothing fails.
#[test]
fn a_robot_restarted_with_its_lifter_down_has_it_set_again() {
    let t = killed_after("setlifterheight(endtable1_plane1): succeeded");
    let back = t.find("the robot is back").expect("seen above");
    let after = &t[back..];
    assert!(after.contains("my lifter is down"), "{t}");
    let plan = after
        .lines()
        .find(|l| l.contains("plan for order 1"))
        .expect("a plan after the robot came back");
    let set = plan
        .find("setlifterheight(endtable1_plane1)")
        .unwrap_or_else(|| panic!("the lifter is set again: {plan}"));
    let look = plan.find("checkdistance(pepsi1)").expect("a look");
    assert!(set < look, "{plan}");
    assert!(!after.contains(": failed"), "{t}");
}
