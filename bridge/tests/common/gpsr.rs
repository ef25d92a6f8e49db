//! Helpers shared by the GPSR tests of the simulator's core: the Eindhoven arena, worlds
//! made for a command, and the first steps of finding a person.

use super::*;
use std::path::Path;
use steward_bridge::sim::{FaultRates, Sim, SimConfig};
use steward_core::World;
use steward_core::home::Home;
use steward_core::robot::{ActionReport, ActionRequest, SeenPerson};
use steward_core::world::{Look, Needs, PersonNeed};

/// The Eindhoven arena (RoboCup 2024).
pub fn arena() -> Home {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/arenas/eindhoven2024.json");
    Home::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A simulator on a world made for `needs` (seed 5), with `faults`.
pub fn made(needs: &Needs, faults: FaultRates) -> (Home, World, Sim) {
    let home = arena();
    let world = World::generate_for(&home, 5, needs).unwrap_or_else(|e| panic!("{e}"));
    let sim = Sim::new(&SimConfig {
        home: home.clone(),
        world: world.clone(),
        faults,
        ..SimConfig::default()
    })
    .unwrap_or_else(|e| panic!("{e}"));
    (home, world, sim)
}

pub fn waving() -> Look {
    Look::Gesture("waving".into())
}

/// The same request, about people the robot tracks.
pub fn tracked(mut r: ActionRequest, tracks: &[(&str, &str)]) -> ActionRequest {
    r.tracks = tracks
        .iter()
        .map(|(s, t)| (s.to_string(), t.to_string()))
        .collect();
    r
}

pub fn people(report: &ActionReport) -> Vec<SeenPerson> {
    report
        .percept
        .as_ref()
        .map(|p| p.people.clone())
        .unwrap_or_default()
}

/// Goes to `site` and looks at its people: the report.
pub fn look_around(sim: &mut Sim, site: &str) -> ActionReport {
    succeeded(sim, request("moveto", &[site]));
    succeeded(sim, request("lookforpeople", &[site])).0
}

/// One waving guest ("Alex") at the couch, nobody else there.
pub fn alex_at_the_couch() -> Needs {
    Needs {
        people: vec![PersonNeed::named("Alex", "couch1").with(waving())],
        bystanders: 0,
        operator: false,
        ..Needs::default()
    }
}

/// Looks at the couch and goes up to the one person there, as the executive would
/// (its symbol `guest1` for the track the look gave): the track.
pub fn up_to_the_guest(sim: &mut Sim) -> String {
    let seen = people(&look_around(sim, "couch1"));
    assert_eq!(seen.len(), 1, "{seen:?}");
    let track = seen[0].track.clone();
    let (report, _) = succeeded(
        sim,
        tracked(request("moveto", &["guest1"]), &[("guest1", &track)]),
    );
    assert_eq!(report.place.as_deref(), Some("guest1"));
    // In front of them, the camera sees them under the same track.
    assert!(
        people(&report).iter().any(|s| s.track == track),
        "{:?}",
        people(&report)
    );
    track
}
