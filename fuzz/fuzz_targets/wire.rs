//! A message from the wire, through every decoder and translation of the bridge: each
//! reads it or refuses it; what a percept reads as has finite numbers and rotations.

#![no_main]

use libfuzzer_sys::fuzz_target;
use steward_bridge::wire::convert::{
    heard_from_wire, percept_from_wire, report_from_wire, request_from_wire,
};
use steward_bridge::wire::{self, CancelMsg, HeardMsg, PerceptMsg, RequestMsg, ResultMsg, SayMsg};
use steward_core::robot::Percept;

fn assert_sound(p: &Percept) {
    assert!((p.camera.rotation.norm() - 1.0).abs() < 1e-6);
    assert!((p.gripper.rotation.norm() - 1.0).abs() < 1e-6);
    assert!(p.time.is_finite() && p.base.translation.vector.iter().all(|x| x.is_finite()));
}

fuzz_target!(|data: &[u8]| {
    let _ = wire::decode::<RequestMsg>(data).and_then(request_from_wire);
    let _ = wire::decode::<CancelMsg>(data);
    let _ = wire::decode::<SayMsg>(data);
    if let Ok(r) = wire::decode::<ResultMsg>(data).and_then(report_from_wire)
        && let Some(p) = &r.percept
    {
        assert_sound(p);
    }
    if let Ok(p) = wire::decode::<PerceptMsg>(data).and_then(|m| percept_from_wire(m.body)) {
        assert_sound(&p);
    }
    let _ = wire::decode::<HeardMsg>(data).and_then(heard_from_wire);
    let _ = wire::salvage_id(data);
});
