//! A configuration: the first byte chooses the reader of the rest, the bridge's
//! configuration, the simulator's fault rates or a fault schedule over the paper's home
//! (and, when the schedule reads, a simulator that runs an order with it).

#![no_main]

use libfuzzer_sys::fuzz_target;
use steward_bridge::BridgeConfig;
use steward_bridge::sim::{FaultRates, Schedule, Sim, SimConfig};
use steward_core::World;
use steward_core::home::Home;
use steward_core::robot::{ActionCall, ActionId, ActionRequest};

fuzz_target!(|data: &[u8]| {
    let Some((&which, text)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    match which % 3 {
        0 => {
            if let Ok(c) = BridgeConfig::parse(text, "fuzz.json") {
                assert!(c.check().is_ok() && c.keys().is_ok());
            }
        }
        1 => {
            if let Ok(rates) = FaultRates::parse(text, "fuzz.json") {
                assert!(rates.check("fuzz.json").is_ok());
            }
        }
        _ => {
            let (home, world) = (Home::paper(), World::paper());
            let Ok(schedule) = Schedule::parse(text, "fuzz.json", &home, &world) else {
                return;
            };
            let Ok(mut sim) = Sim::new(&SimConfig {
                home,
                world,
                schedule,
                ..SimConfig::default()
            }) else {
                return;
            };
            for (k, (name, args)) in [
                ("askorder", vec!["alice"]),
                ("moveto", vec!["endtable1"]),
                ("detplane", vec!["endtable1"]),
                ("fetch", vec!["pepsi1"]),
                ("moveto", vec!["alice"]),
                ("handover", vec!["pepsi1", "alice"]),
            ]
            .into_iter()
            .enumerate()
            {
                let _ = sim.start(ActionRequest {
                    id: ActionId(k as u64 + 1),
                    call: ActionCall::new(name, args),
                    say: None,
                    target: None,
                    tracks: Default::default(),
                    report: None,
                });
                let _ = sim.run_to_end(20_000);
            }
        }
    }
});
