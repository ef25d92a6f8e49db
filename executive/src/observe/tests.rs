//! The observations of results and percepts, checked on small homes and laws.

use super::{Context, result};
use crate::ground::GroundConfig;
use crate::roles::{FluentRole, Roles};
use crate::symbols::Symbols;
use nalgebra::{Isometry2, Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use steward_core::home::Home;
use steward_core::robot::{
    ActionCall, ActionId, ActionReport, GripperState, Outcome, Percept, SeenObject,
};
use steward_reasoner::asp::Term;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::state::State;

/// After `fetch(pepsi1)` succeeds, a second pepsi that stood beside it, seen on the
/// table in the same percept, is not taken for the one in the hand (which pulled
/// the pepsi back onto the table, and the next grasp failed: the hand was full).
#[test]
fn a_thing_just_grasped_is_not_the_one_seen_where_it_stood() {
    let home = Home::paper();
    let d = serve_drink(&home, None).expect("the serve-drink laws");
    let roles = Roles::of(&d).expect("the roles");
    let cfg = GroundConfig::default();
    let mut symbols = Symbols::from_home(&home);
    // A camera south of the dining table, 1.2 m up, looking north: pepsi1 was seen
    // 1.3 m ahead (map (6.5, 2.3, 0.8)), on the table.
    let camera = south_of_the_dining_table();
    let at = Point3::new(6.5, 2.3, 0.8);
    let first = symbols.sighting("pepsi", at, 0.0, &[], crate::symbols::Look::Deliberate);
    assert_eq!(first.as_deref(), Some("pepsi1"));
    let mut state = State::initial(&d);
    let located = roles
        .term(FluentRole::Located, &["pepsi1"])
        .expect("objloc");
    state.set(located, Term::sym("diningtable1"));
    // Another pepsi, 4 cm from where pepsi1 stood.
    let report = pepsi_seen(camera, Point3::new(1.3, -0.04, -0.4), true);
    let call = ActionCall {
        name: "fetch".into(),
        args: vec!["pepsi1".into()],
    };
    let ctx = Context {
        home: &home,
        roles: &roles,
        cfg: &cfg,
    };
    let o = result(&call, &report, &state, None, &ctx, &mut symbols);
    let on_table = |thing: &str| {
        roles
            .term(FluentRole::BelievedAt, &[thing, "diningtable1"])
            .and_then(|c| o.facts.get(&c).cloned())
    };
    assert_eq!(
        on_table("pepsi1"),
        None,
        "pepsi1 is in the hand: {:?}",
        o.facts
    );
    assert_eq!(on_table("pepsi2"), Some(Term::sym("true")), "{:?}", o.facts);
}

/// A camera south of the dining table, 1.2 m up, looking north.
fn south_of_the_dining_table() -> Isometry3<f64> {
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
    Isometry3::from_parts(Translation3::new(6.5, 1.0, 1.2), yaw)
}

/// A successful action's report whose percept shows one pepsi at `position` in the
/// camera's frame, with the hand holding something or not.
fn pepsi_seen(camera: Isometry3<f64>, position: Point3<f64>, holding: bool) -> ActionReport {
    let percept = Percept {
        time: 1.0,
        moving: false,
        base: Isometry2::identity(),
        camera,
        gripper: camera,
        objects: vec![SeenObject {
            label: "pepsi".into(),
            position,
            confidence: 0.9,
        }],
        planes: vec![],
        people: vec![],
        hand: Some(GripperState {
            closed: holding,
            pressure: if holding { 0.8 } else { 0.0 },
            stuck: false,
        }),
        basket: None,
        place: None,
    };
    ActionReport {
        id: ActionId(1),
        outcome: Outcome::Succeeded,
        place: None,
        percept: Some(percept),
        met: None,
    }
}

/// A look for the pepsi at the end table sees it on the dining table: it is believed
/// there, and no longer at the end table. The look had been planned as finding it at
/// the end table, and that belief stayed beside the sighting: no plan starts from a
/// thing believed in two places ("look for a mayonaise in the living room", seen on
/// the coffee table from the TV table, ended "I could not find the mayonaise").
#[test]
fn a_thing_seen_elsewhere_is_not_believed_where_the_robot_looked() {
    let (home, roles, mut symbols, mut state) = at_the_end_table();
    let at_end_table = roles
        .term(FluentRole::BelievedAt, &["pepsi1", "endtable1"])
        .expect("believeobjloc");
    state.set(at_end_table.clone(), Term::sym("true"));
    // pepsi1 seen 1.3 m ahead of the camera: map (6.5, 2.3, 0.8), on the dining table.
    let report = pepsi_seen(
        south_of_the_dining_table(),
        Point3::new(1.3, 0.0, -0.4),
        false,
    );
    let o = look_for_the_pepsi_at_the_end_table(&report, &state, &home, &roles, &mut symbols);
    let on_table = roles
        .term(FluentRole::BelievedAt, &["pepsi1", "diningtable1"])
        .expect("believeobjloc");
    assert_eq!(
        o.facts.get(&on_table),
        Some(&Term::sym("true")),
        "{:?}",
        o.facts
    );
    assert_eq!(
        o.facts.get(&at_end_table),
        Some(&Term::sym("false")),
        "{:?}",
        o.facts
    );
}

/// A look for the pepsi at the end table that saw nothing there says that no other
/// thing is there either ("look for a fruit in the kitchen" checked seven fruits one by
/// one on each table, and gave up after 13 replans). A thing believed there stays
/// believed.
#[test]
fn a_look_that_saw_nothing_is_a_look_for_every_thing() {
    let (home, roles, mut symbols, mut state) = at_the_end_table();
    let believed = |thing: &str| {
        roles
            .term(FluentRole::BelievedAt, &[thing, "endtable1"])
            .expect("believeobjloc")
    };
    state.set(believed("coke2"), Term::sym("true"));
    let mut report = pepsi_seen(
        south_of_the_dining_table(),
        Point3::new(1.3, 0.0, -0.4),
        false,
    );
    if let Some(p) = report.percept.as_mut() {
        p.objects.clear();
    }
    report.outcome = Outcome::Failed {
        reason: "no pepsi in view".into(),
    };
    let o = look_for_the_pepsi_at_the_end_table(&report, &state, &home, &roles, &mut symbols);
    let located = |thing: &str| roles.term(FluentRole::Located, &[thing]).expect("objloc");
    let searched = |thing: &str| {
        roles
            .term(FluentRole::Searched, &[thing, "endtable1"])
            .expect("searched")
    };
    let excluded = |thing: &str| {
        o.facts
            .exclusions()
            .any(|(c, v)| *c == located(thing) && *v == Term::sym("endtable1"))
    };
    for thing in ["pepsi1", "coke1", "water1"] {
        assert!(
            excluded(thing),
            "{thing} may still be on the end table: {:?}",
            o.facts
        );
    }
    // Only the pepsi was searched for: a search for the others has not begun (the
    // serve-drink laws would search for them without asking first).
    assert_eq!(o.facts.get(&searched("pepsi1")), Some(&Term::sym("true")));
    assert_eq!(o.facts.get(&searched("coke1")), None);
    assert!(!excluded("coke2"), "{:?}", o.facts);
    assert_eq!(o.facts.get(&searched("coke2")), None);
}

/// What `checkdistance(pepsi1)` with this report shows, the robot at the end table.
fn look_for_the_pepsi_at_the_end_table(
    report: &ActionReport,
    state: &State,
    home: &Home,
    roles: &Roles,
    symbols: &mut Symbols,
) -> super::Observed {
    let call = ActionCall {
        name: "checkdistance".into(),
        args: vec!["pepsi1".into()],
    };
    let cfg = GroundConfig::default();
    let ctx = Context {
        home,
        roles,
        cfg: &cfg,
    };
    result(&call, report, state, Some("endtable1"), &ctx, symbols)
}

/// The paper's home and laws, the robot at the end table.
fn at_the_end_table() -> (Home, Roles, Symbols, State) {
    let home = Home::paper();
    let d = serve_drink(&home, None).expect("the serve-drink laws");
    let roles = Roles::of(&d).expect("the roles");
    let symbols = Symbols::from_home(&home);
    let mut state = State::initial(&d);
    state.set(roles.robot_at(), Term::sym("endtable1"));
    (home, roles, symbols, state)
}
