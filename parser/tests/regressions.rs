//! Regressions, each named after what broke, with what it guards.

use steward_parser::{Context, Parser, Unsupported, Utterance};

fn parse(text: &str) -> steward_parser::Interpretation {
    let parser = Parser::default_home().expect("parser");
    parser.parse(text, &Context::new().speaker("alice"))
}

/// "Fetch X and deliver it to Alice" once read as two verbs coordinated under a shared
/// "to Alice" (fetching to Alice, then delivering to Alice): coordination of functors
/// now costs their arity, so the two commands are coordinated.
#[test]
fn fetch_and_deliver_it_to_alice_is_two_commands() {
    let i = parse("Fetch a pepsi from the dining table and deliver it to Alice");
    assert_eq!(
        i.logical_form.as_deref(),
        Some("and(take(loc(a(pepsi), from(the(diningtable1)))), bring(it, alice))")
    );
}

/// "Hello" once read as the noun phrase of "say hello" (a topic), not as a greeting.
#[test]
fn hello_on_its_own_is_a_greeting() {
    assert_eq!(
        parse("hello").utterance,
        Utterance::Unsupported(Unsupported::Greeting)
    );
}

/// "Put the coke on the dining table" once gave `objloc(O,diningtable1,maxstep)` alone,
/// which the planner met with an empty plan by assuming the coke was there already.
#[test]
fn a_thing_put_somewhere_must_be_believed_there() {
    let i = parse("put the coke on the dining table");
    assert_eq!(
        i.asp[0],
        "goal(1) :- objloc(O,diningtable1,maxstep), believeobjloc(O,diningtable1,maxstep), coke(O)."
    );
}

/// "Bring me" once read as bringing the speaker to the speaker, which the robot would
/// have taken for guiding.
#[test]
fn bring_me_alone_asks_what() {
    let i = parse("bring me");
    assert!(
        matches!(&i.utterance, Utterance::Unsupported(Unsupported::Argument { problem, .. }) if problem.contains("what")),
        "{:?}",
        i.utterance
    );
}

/// "It is not in the kitchen but in the dining room" once failed as meaningless: the
/// conjunction of places under "is" was not read.
#[test]
fn places_conjoined_under_is_give_a_fact_each() {
    let parser = Parser::default_home().expect("parser");
    let ctx = Context::new().asked(steward_parser::Question::where_is("pepsi1"));
    let i = parser.parse("it is not in the kitchen but in the dining room", &ctx);
    assert_eq!(
        i.asp,
        [
            "-believeobjloc(pepsi1,kitchen1).",
            "believeobjloc(pepsi1,diningroom1)."
        ]
    );
}

/// "Robot, could you please take X and bring it to me" once coordinated "robot" and
/// "could you please" (two modifiers that mean nothing), which said the command twice.
#[test]
fn politeness_is_not_coordinated_into_a_second_command() {
    let i = parse(
        "Robot, could you please take the apple juice from the dining table and bring it to me?",
    );
    assert_eq!(
        i.asp[0],
        "goal(1) :- holding(O,T1), fetchedfrom(O,diningtable1,T1), obtained(O,alice,maxstep), applejuice(O)."
    );
}

/// "Take Bob from the kitchen to the dining room" once read as carrying a thing
/// (`bring`) and was refused: "take" of a person is guiding them, found first where
/// they are.
#[test]
fn take_a_person_from_a_to_b_is_guiding() {
    let i = parse("Take Bob from the kitchen to the dining room");
    assert_eq!(
        i.asp[0],
        "goal(1) :- roboloc(bob,T1), believepersonat(bob,kitchen1,T1), identified(bob,T1), \
         guided(bob,diningroom1,maxstep)."
    );
}

/// "Go to L then find X" once searched anywhere: the place of "go" is where the search
/// right after it looks.
#[test]
fn go_to_a_place_then_find_looks_there() {
    let i = parse("go to the kitchen then find a coke");
    assert_eq!(
        i.asp[0],
        "goal(1) :- roboloc(kitchen1,T1), found(O,maxstep), believeobjloc(O,kitchen1,maxstep), \
         coke(O)."
    );
    // Only the search right after it: a later one names its own place or none.
    let i = parse("go to the kitchen then take the coke and find a pepsi");
    assert!(
        !i.asp[0].contains("believeobjloc(O1,kitchen1"),
        "{}",
        i.asp[0]
    );
}

/// "The sitting person" was unknown: a posture was only said after the noun.
#[test]
fn a_posture_before_the_noun_describes_the_person() {
    let i = parse("follow the sitting person in the kitchen");
    assert!(
        i.asp[0].contains("believelooks(P,sitting,T1)"),
        "{}",
        i.asp[0]
    );
}
