//! The executive knows its laws only by the roles they declare: laws that name every
//! action, fluent and object of the serve-drink domain otherwise (the butler,
//! `tests/data/laws/butler.bc`) run the paper's seven scenarios with the same outcomes;
//! and the simulated robot does exactly the actions that play a role.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;
use steward_bridge::sim::GPSR_ACTIONS;
use steward_bridge::sim::schedule::ACTIONS;
use steward_core::home::Home;
use steward_executive::{ActionRole, Roles};
use steward_reasoner::bc;
use steward_reasoner::domain::{Laws, described, serve_drink};

fn outcomes(laws: Option<&str>) -> Vec<String> {
    let mut args = vec!["eval", "--scenario", "7"];
    if let Some(l) = laws {
        args.extend(["--laws", l]);
    }
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(&args)
        .output()
        .expect("steward runs");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "{args:?}: {stdout}");
    // `-> served: alice got the water (1 question(s), 1 replan(s))`
    stdout
        .lines()
        .filter(|l| l.starts_with("-> "))
        .map(str::to_string)
        .collect()
}

#[test]
fn the_butler_serves_the_seven_scenarios_as_the_serve_drink_laws_do() {
    let butler = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/laws/butler.bc");
    let theirs = outcomes(Some(butler.to_str().unwrap()));
    let ours = outcomes(None);
    assert_eq!(theirs.len(), 7, "{theirs:?}");
    assert_eq!(theirs, ours);
}

#[test]
fn the_butler_shares_no_name_with_the_roles_it_plays() {
    let butler = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/laws/butler.bc");
    let d = serve_drink(&Home::paper(), Some(&butler)).unwrap();
    let roles = Roles::of(&d).unwrap();
    for role in ActionRole::ALL.into_iter().filter(|r| r.serve_drink()) {
        let name = roles.action(role).unwrap_or_else(|| panic!("{role:?}"));
        assert_ne!(name, role.verb());
    }
    assert_eq!(roles.rename("roboloc").as_deref(), Some("whereami"));
}

// The simulator's actions are the roles' verbs, each with the arity of its role, and
// every action of the serve-drink and the GPSR laws plays one.
#[test]
fn the_simulated_robot_does_the_actions_of_the_roles() {
    let sim: BTreeSet<(&str, usize)> = ACTIONS.iter().map(|(n, s)| (*n, s.len())).collect();
    let roles: BTreeSet<(&str, usize)> = ActionRole::ALL
        .iter()
        .map(|r| (r.verb(), r.arity()))
        .collect();
    let serve_drink: BTreeSet<(&str, usize)> = ActionRole::ALL
        .iter()
        .filter(|r| r.serve_drink())
        .map(|r| (r.verb(), r.arity()))
        .collect();
    assert!(sim.is_superset(&serve_drink), "{sim:?}");
    assert!(sim.is_subset(&roles), "{sim:?}");
    // With the GPSR actions, the simulated robot does every role.
    let all: BTreeSet<(&str, usize)> = sim
        .iter()
        .copied()
        .chain(GPSR_ACTIONS.iter().copied())
        .collect();
    assert_eq!(all, roles);
    for laws in [Laws::ServeDrink, Laws::Gpsr] {
        let d = described(&Home::paper(), &laws, &Default::default()).unwrap();
        let r = Roles::of(&d).unwrap();
        for c in d
            .constants
            .iter()
            .filter(|c| c.kind == bc::ConstKind::Action)
        {
            assert!(r.role_of(&c.name).is_some(), "{} plays no role", c.name);
        }
    }
}
