//! Helpers shared by the bridge's integration tests: driving the simulator's core, the
//! distance classes the reasoner uses, and loopback ports for Zenoh.

#![allow(dead_code)]

pub mod gpsr;

use nalgebra::Point3;
use std::sync::atomic::{AtomicU64, Ordering};
use steward_bridge::sim::{Output, Sim, SimConfig};
use steward_core::robot::{
    ActionCall, ActionId, ActionReport, ActionRequest, Outcome, Percept, Target,
};

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

/// A request with a fresh id.
pub fn request(name: &str, args: &[&str]) -> ActionRequest {
    ActionRequest {
        id: ActionId(NEXT_ID.fetch_add(1, Ordering::Relaxed)),
        call: ActionCall::new(name, args.iter().copied()),
        say: None,
        target: None,
        tracks: Default::default(),
        report: None,
    }
}

/// The same request about a thing of `kind`, last seen at `position` if given.
pub fn about(mut r: ActionRequest, kind: &str, position: Option<Point3<f64>>) -> ActionRequest {
    r.target = Some(Target {
        kind: kind.to_string(),
        position,
    });
    r
}

/// Runs one action on the core to its end: its report and everything sent meanwhile.
pub fn run(sim: &mut Sim, r: ActionRequest) -> (ActionReport, Vec<Output>) {
    let mut outputs = sim.start(r);
    outputs.extend(sim.run_to_end(10_000));
    let report = outputs
        .iter()
        .rev()
        .find_map(|o| match o {
            Output::Result(r) => Some(r.clone()),
            _ => None,
        })
        .expect("every action ends with a result");
    (report, outputs)
}

pub fn succeeded(sim: &mut Sim, r: ActionRequest) -> (ActionReport, Vec<Output>) {
    let call = r.call.clone();
    let (report, outputs) = run(sim, r);
    assert_eq!(report.outcome, Outcome::Succeeded, "{call}");
    (report, outputs)
}

pub fn failed(sim: &mut Sim, r: ActionRequest) -> String {
    let call = r.call.clone();
    match run(sim, r).0.outcome {
        Outcome::Failed { reason } => reason,
        other => panic!("{call} should fail, but: {other:?}"),
    }
}

/// A seen object of `label` in a percept: its map position and its planar distance to
/// the gripper, as the reasoner's grounding computes them.
pub fn sighting(p: &Percept, label: &str) -> Option<(Point3<f64>, f64)> {
    let o = p.objects.iter().find(|o| o.label == label)?;
    let map = p.camera * o.position;
    let g = p.gripper.translation.vector;
    let d = ((map.x - g.x).powi(2) + (map.y - g.y).powi(2)).sqrt();
    Some((map, d))
}

/// The reasoner's default distance classes.
pub fn class(d: f64) -> &'static str {
    if d <= 0.45 {
        "prefetch"
    } else if d <= 0.9 {
        "distadjust"
    } else {
        "distgoto"
    }
}

pub fn sim() -> Sim {
    Sim::new(&SimConfig::default()).expect("the default simulator starts")
}

/// Standing at `furniture` with the lifter at its first plane, looking for a `kind`:
/// the checkdistance report.
pub fn look(sim: &mut Sim, furniture: &str, kind: &str) -> ActionReport {
    let plane = format!("{furniture}_plane1");
    succeeded(sim, request("moveto", &[furniture]));
    succeeded(sim, request("detplane", &[&plane]));
    succeeded(sim, request("setlifterheight", &[&plane]));
    run(
        sim,
        about(request("checkdistance", &[&format!("{kind}1")]), kind, None),
    )
    .0
}

static NEXT_PORT: AtomicU64 = AtomicU64::new(0);

/// A loopback endpoint on a port free now.
pub fn endpoint() -> String {
    let _ = NEXT_PORT.fetch_add(1, Ordering::Relaxed);
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free loopback port");
    format!("tcp/127.0.0.1:{port}")
}
