//! No input panics the bridge or the simulator: mutated and random messages through
//! every decoder, and long random runs of requests and cancels through the simulator's
//! core, whose world stays consistent and which answers every request exactly once.
//! The examples of `docs/protocol.md`, mutated as documents, go through every decoder
//! too: what decodes is of finite numbers and rotations, what does not says where.

mod common;

use common::*;
use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use steward_bridge::sim::world::Whereabouts;
use steward_bridge::sim::{FaultRates, Output, Sim, SimConfig};
use steward_bridge::wire::convert::{
    heard_from_wire, percept_from_wire, report_from_wire, request_from_wire,
};
use steward_bridge::wire::{self, CancelMsg, HeardMsg, PerceptMsg, RequestMsg, ResultMsg, SayMsg};
use steward_core::robot::{ActionId, Outcome, Percept};
use steward_testkit::{CASE_LIMIT, config, json_mutated, seeds, within};

const EXAMPLES: &[&str] = &[
    r#"{"v":1,"id":7,"action":{"name":"askobjloc","args":["pepsi1","alice"]},"say":"Alice, where is the pepsi?","target":{"kind":"pepsi","position":[8.35,3.5,0.61]}}"#,
    r#"{"v":1,"id":7}"#,
    r#"{"v":1,"text":"Here is your pepsi, Alice.","to":"alice"}"#,
    r#"{"v":1,"id":7,"outcome":"failed","reason":"stuck","place":"diningtable1","percept":{"time":1,"base":{"x":0,"y":0,"theta":0},"camera":{"position":[0,0,1],"orientation":[0,0,0,1]},"gripper":{"position":[0,0,1],"orientation":[0,0,0,1]}}}"#,
    r#"{"v":1,"time":12.3,"moving":false,"base":{"x":6.5,"y":2.9,"theta":-1.5708},"camera":{"position":[6.5,2.8,1.2],"orientation":[0.1749,0.1749,-0.6851,0.6851]},"gripper":{"position":[6.5,2.5,0.81],"orientation":[0.0,0.0,-0.7071,0.7071]},"objects":[{"label":"pepsi","position":[0.71,-0.02,-0.31],"confidence":0.93}],"planes":[{"centre":[0.8,0.0,-0.4],"height":0.751}],"hand":{"closed":true,"pressure":2.47},"basket":1}"#,
    r#"{"v":1,"speaker":"alice","text":"on the end table"}"#,
    // Version 2's fields.
    r#"{"v":2,"id":12,"action":{"name":"tellinfo","args":["sophie","gesture","guest1"]},"say":"They are waving.","tracks":{"guest1":"t4"},"report":"waving"}"#,
    r#"{"v":2,"id":9,"outcome":"succeeded","place":"sophie","met":{"track":"t2","person":"sophie"}}"#,
    r#"{"v":2,"time":1,"base":{"x":0,"y":0,"theta":0},"camera":{"position":[0,0,1],"orientation":[0,0,0,1]},"gripper":{"position":[0,0,1],"orientation":[0,0,0,1]},"people":[{"track":"t4","position":[2.1,0.4,-0.3],"gesture":"waving","posture":"sitting","clothes":[{"colour":"blue","garment":"tshirt"}],"confidence":0.9}]}"#,
];

/// Every decoder and translation on one payload; none may panic.
fn decode_all(payload: &[u8]) {
    let _ = wire::decode::<RequestMsg>(payload).and_then(request_from_wire);
    let _ = wire::decode::<CancelMsg>(payload);
    let _ = wire::decode::<SayMsg>(payload);
    let _ = wire::decode::<ResultMsg>(payload).and_then(report_from_wire);
    let _ = wire::decode::<PerceptMsg>(payload).and_then(|m| percept_from_wire(m.body));
    let _ = wire::decode::<HeardMsg>(payload).and_then(heard_from_wire);
    let _ = wire::salvage_id(payload);
}

/// Numbers and strings to put into a message: the edges of a float, of the integer
/// types the wire uses, and texts of no use.
const STRINGS: &[&str] = &[
    "",
    " ",
    "succeeded",
    "failed",
    "canceled",
    "pepsi",
    "\u{0}",
    "é",
];

/// What a decoded percept holds: finite numbers, rotations of unit length.
fn assert_percept_sound(p: &Percept) {
    let rotations = [p.camera.rotation, p.gripper.rotation];
    for r in rotations {
        assert!((r.norm() - 1.0).abs() < 1e-6, "not a rotation: {r:?}");
    }
    let numbers = [
        p.time,
        p.base.translation.x,
        p.base.translation.y,
        p.base.rotation.angle(),
        p.camera.translation.x,
        p.gripper.translation.z,
    ];
    assert!(numbers.iter().all(|x| x.is_finite()), "{p:?}");
    for o in &p.objects {
        assert!(o.position.iter().all(|x| x.is_finite()) && (0.0..=1.0).contains(&o.confidence));
    }
    for person in &p.people {
        assert!(!person.track.trim().is_empty(), "{person:?}");
        assert!(person.position.iter().all(|x| x.is_finite()), "{person:?}");
        assert!((0.0..=1.0).contains(&person.confidence), "{person:?}");
        assert!(
            person
                .clothes
                .iter()
                .all(|(c, g)| !c.trim().is_empty() && !g.trim().is_empty()),
            "{person:?}"
        );
    }
}

/// Every decoder on one payload, asserting what each gives.
fn decode_and_check(text: &str) {
    let syntax_in_text = |e: &wire::WireError| {
        if let wire::WireError::Syntax { line, column, .. } = e {
            steward_testkit::assert_in_text(text, *line, *column, e);
        }
    };
    let b = text.as_bytes();
    match wire::decode::<RequestMsg>(b).and_then(request_from_wire) {
        Ok(r) => {
            assert!(!r.call.name.is_empty());
            assert!(
                r.tracks
                    .iter()
                    .all(|(p, t)| !p.trim().is_empty() && !t.trim().is_empty()),
                "{r:?}"
            );
        }
        Err(e) => syntax_in_text(&e),
    }
    match wire::decode::<PerceptMsg>(b).and_then(|m| percept_from_wire(m.body)) {
        Ok(p) => assert_percept_sound(&p),
        Err(e) => syntax_in_text(&e),
    }
    match wire::decode::<ResultMsg>(b).and_then(report_from_wire) {
        Ok(r) => {
            if let Some(p) = &r.percept {
                assert_percept_sound(p);
            }
            if let Some(m) = &r.met {
                assert!(!m.track.trim().is_empty() && !m.person.trim().is_empty());
            }
        }
        Err(e) => syntax_in_text(&e),
    }
    match wire::decode::<HeardMsg>(b).and_then(heard_from_wire) {
        Ok(h) => assert!(!h.text.trim().is_empty()),
        Err(e) => syntax_in_text(&e),
    }
    if let Err(e) = wire::decode::<CancelMsg>(b) {
        syntax_in_text(&e);
    }
    if let Err(e) = wire::decode::<SayMsg>(b) {
        syntax_in_text(&e);
    }
    let _ = wire::salvage_id(b);
}

proptest::proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn mutated_protocol_examples_are_read_soundly_or_refused(
        text in json_mutated(seeds::protocol_examples(), STRINGS),
    ) {
        within(CASE_LIMIT, "decode", move || decode_and_check(&text));
    }
}

#[test]
fn mutated_messages_are_refused_or_read_but_never_panic() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let junk: &[&[u8]] = &[
        b"",
        b"null",
        b"[]",
        b"{}",
        b"\"v\"",
        b"1e999",
        b"{\"v\":1e400}",
        b"{\"v\":-1}",
        b"\xff\xfe",
    ];
    for j in junk {
        decode_all(j);
    }
    for example in EXAMPLES {
        decode_all(example.as_bytes());
        for _ in 0..400 {
            let mut bytes = example.as_bytes().to_vec();
            for _ in 0..rng.random_range(1..4) {
                let i = rng.random_range(0..bytes.len());
                match rng.random_range(0..3) {
                    0 => bytes[i] = rng.random(),
                    1 => {
                        bytes.remove(i);
                    }
                    _ => bytes.insert(i, b"{}[]\",:0-e.1nt"[rng.random_range(0..14)]),
                }
            }
            decode_all(&bytes);
        }
    }
}

/// Where each thing is must agree with what the robot says it holds and carries.
fn assert_consistent(sim: &Sim) {
    let world = sim.world();
    for o in &world.objects {
        let in_basket = world.robot.basket.contains(&o.id);
        let held = world.robot.holding.as_deref() == Some(o.id.as_str());
        assert_eq!(
            matches!(o.location, Whereabouts::Basket),
            in_basket,
            "{}",
            world.describe()
        );
        assert_eq!(
            matches!(o.location, Whereabouts::Gripper),
            held,
            "{}",
            world.describe()
        );
    }
    assert!(world.robot.pose.x.is_finite() && world.robot.pose.y.is_finite());
}

#[test]
fn long_random_runs_answer_every_request_once_and_keep_the_world_consistent() {
    let names = [
        "askorder",
        "askobjloc",
        "moveto",
        "detplane",
        "setlifterheight",
        "checkdistance",
        "adjustpose",
        "adjustgotopose",
        "fetch",
        "liftup",
        "stepback",
        "putinbasket",
        "putdown",
        "handover",
        "fly",
        "",
    ];
    let symbols = [
        "alice",
        "bob",
        "kitchen1",
        "diningroom1",
        "livingroom1",
        "diningtable1",
        "endtable1",
        "sidetable1",
        "sideboard1",
        "cabinet1",
        "diningtable1_plane1",
        "endtable1_plane1",
        "cabinet1_plane2",
        "pepsi1",
        "water1",
        "coke1",
        "vitamin1",
        "applejuice1",
        "nothing",
        "",
        "ünïcödé",
    ];
    let kinds = ["pepsi", "water", "coke", "vitamin", "applejuice", "unicorn"];
    let faults = FaultRates::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/faults_paper.json"),
    )
    .unwrap();
    for seed in 0..6 {
        let mut sim = Sim::new(&SimConfig {
            seed,
            faults: faults.clone(),
            ..SimConfig::default()
        })
        .unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(100 + seed);
        for _ in 0..250 {
            let name = names[rng.random_range(0..names.len())];
            let args: Vec<&str> = (0..rng.random_range(0..3))
                .map(|_| symbols[rng.random_range(0..symbols.len())])
                .collect();
            let mut r = request(name, &args);
            if rng.random_bool(0.7) {
                let position = rng.random_bool(0.5).then(|| {
                    Point3::new(
                        rng.random_range(-1.0..10.0),
                        rng.random_range(-1.0..9.0),
                        rng.random_range(0.0..1.5),
                    )
                });
                r = about(r, kinds[rng.random_range(0..kinds.len())], position);
            }
            let id = r.id;
            let mut outputs = sim.start(r);
            if rng.random_bool(0.1) {
                outputs.extend(sim.step());
                sim.cancel(if rng.random_bool(0.8) {
                    id
                } else {
                    ActionId(u64::MAX)
                });
            }
            outputs.extend(sim.run_to_end(100_000));
            let results: Vec<_> = outputs
                .iter()
                .filter_map(|o| match o {
                    Output::Result(r) => Some(r),
                    _ => None,
                })
                .collect();
            assert_eq!(results.len(), 1, "one result for {id}");
            assert_eq!(results[0].id, id);
            if let Outcome::Failed { reason } = &results[0].outcome {
                assert!(!reason.trim().is_empty());
            }
            assert!(!sim.busy());
            assert_consistent(&sim);
        }
    }
}
