//! The robot's account of itself across the wire (the `robot/state` query's reply): a
//! symbol must not be empty, and the base's pose must be finite.

use crate::wire::*;
use nalgebra::{Isometry2, Vector2};
use steward_core::robot::{ActionId, RobotState};

pub fn state_to_wire(s: &RobotState) -> StateMsg {
    let named = |t: &String| HeldMsg {
        thing: Some(t.clone()),
    };
    let mut basket: Vec<HeldMsg> = s.basket.iter().map(named).collect();
    let unnamed_held = u32::from(s.hand_full && s.holding.is_none());
    basket.extend((unnamed_held..s.unnamed).map(|_| HeldMsg { thing: None }));
    StateMsg {
        v: WIRE_VERSION,
        time: s.time,
        place: s.place.clone(),
        base: s.base.map(|b| Pose2Msg {
            x: b.translation.x,
            y: b.translation.y,
            theta: b.rotation.angle(),
        }),
        lifter: s.lifter.clone(),
        lifted: s.lifted,
        stepped_back: s.stepped_back,
        holding: s.hand_full.then(|| HeldMsg {
            thing: s.holding.clone(),
        }),
        basket,
        handed: s
            .handed
            .iter()
            .map(|(thing, person)| HandedMsg {
                thing: thing.clone(),
                person: person.clone(),
            })
            .collect(),
        running: s.running.map(|id| id.0),
    }
}

pub fn state_from_wire(msg: StateMsg) -> Result<RobotState, WireError> {
    let symbol = |s: Option<String>, at: &str| -> Result<Option<String>, WireError> {
        match s {
            Some(s) if s.trim().is_empty() => Err(WireError::Invalid(format!("{at} is empty"))),
            other => Ok(other),
        }
    };
    let base = match msg.base {
        Some(b) if [b.x, b.y, b.theta].iter().all(|x| x.is_finite()) => {
            Some(Isometry2::new(Vector2::new(b.x, b.y), b.theta))
        }
        Some(_) => {
            return Err(WireError::Invalid("base is not a finite pose".to_string()));
        }
        None => None,
    };
    if msg.time.is_some_and(|t| !t.is_finite()) {
        return Err(WireError::Invalid(
            "time is not a finite number".to_string(),
        ));
    }
    let mut unnamed = 0;
    let mut basket = Vec::new();
    for (i, h) in msg.basket.into_iter().enumerate() {
        match symbol(h.thing, &format!("basket[{i}].thing"))? {
            Some(t) => basket.push(t),
            None => unnamed += 1,
        }
    }
    let hand_full = msg.holding.is_some();
    let holding = match msg.holding {
        Some(h) => symbol(h.thing, "holding.thing")?,
        None => None,
    };
    unnamed += u32::from(hand_full && holding.is_none());
    let mut handed = Vec::new();
    for (i, h) in msg.handed.into_iter().enumerate() {
        let thing = symbol(Some(h.thing), &format!("handed[{i}].thing"))?.unwrap_or_default();
        let person = symbol(Some(h.person), &format!("handed[{i}].person"))?.unwrap_or_default();
        handed.push((thing, person));
    }
    Ok(RobotState {
        time: msg.time,
        place: symbol(msg.place, "place")?,
        base,
        lifter: symbol(msg.lifter, "lifter")?,
        lifted: msg.lifted,
        stepped_back: msg.stepped_back,
        holding,
        hand_full,
        basket,
        unnamed,
        handed,
        running: msg.running.map(ActionId),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_reads_as_it_was_written_and_an_empty_symbol_is_refused() {
        let text = r#"{"v":2,"place":"endtable1","lifter":"endtable1_plane1","lifted":true,
            "holding":{"thing":"pepsi1"},"basket":[{"thing":"coke1"},{}],
            "handed":[{"thing":"water1","person":"alice"}],"running":7}"#;
        let s = state_from_wire(decode(text.as_bytes()).unwrap()).unwrap();
        assert_eq!(s.holding.as_deref(), Some("pepsi1"));
        assert!(s.hand_full && s.lifted && !s.stepped_back);
        assert_eq!(s.basket, vec!["coke1".to_string()]);
        assert_eq!(s.unnamed, 1);
        assert_eq!(s.handed, vec![("water1".into(), "alice".into())]);
        assert_eq!(s.running, Some(ActionId(7)));
        let back = state_from_wire(decode(encode(&state_to_wire(&s)).as_bytes()).unwrap());
        assert_eq!(back.unwrap(), s);
        let empty = r#"{"v":2,"holding":{"thing":" "}}"#;
        let err = state_from_wire(decode(empty.as_bytes()).unwrap()).unwrap_err();
        assert!(err.to_string().contains("holding.thing"), "{err}");
        let idle: StateMsg = decode(br#"{"v":2}"#).unwrap();
        assert_eq!(state_from_wire(idle).unwrap(), RobotState::default());
    }
}
