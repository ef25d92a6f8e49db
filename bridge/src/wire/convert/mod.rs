//! Translation between the wire messages and the reasoner's types, both ways: the link
//! encodes requests and decodes results, the simulated robot the other way round.
//! Values that cannot stand (a zero quaternion, a confidence above 1, a track without a
//! name) are refused here, so nothing past the edge has to doubt them. Requests,
//! results and speech are here; percepts, with their poses and people, in [`percept`].

mod percept;
mod state;

pub use percept::{percept_from_wire, percept_to_wire};
pub use state::{state_from_wire, state_to_wire};

use super::*;
use percept::point;
use steward_core::robot::{
    ActionCall, ActionId, ActionReport, ActionRequest, Heard, Met, Outcome, Target,
};

/// The reason a failed result without one is given.
pub const NO_REASON: &str = "the robot gave no reason";

pub fn request_to_wire(request: &ActionRequest) -> RequestMsg {
    RequestMsg {
        v: WIRE_VERSION,
        id: request.id.0,
        action: CallMsg {
            name: request.call.name.clone(),
            args: request.call.args.clone(),
        },
        say: request.say.clone(),
        target: request.target.as_ref().map(|t| TargetMsg {
            kind: t.kind.clone(),
            position: t.position.map(|p| [p.x, p.y, p.z]),
        }),
        tracks: request.tracks.clone(),
        report: request.report.clone(),
    }
}

pub fn request_from_wire(msg: RequestMsg) -> Result<ActionRequest, WireError> {
    if msg.action.name.trim().is_empty() {
        return Err(WireError::Invalid("the action has no name".into()));
    }
    let target = match msg.target {
        None => None,
        Some(t) => Some(Target {
            kind: t.kind,
            position: match t.position {
                None => None,
                Some(p) => Some(point(p, "target.position")?),
            },
        }),
    };
    // A track ties a person to what the robot sees: one without a name ties nothing.
    for (person, track) in &msg.tracks {
        if person.trim().is_empty() || track.trim().is_empty() {
            return Err(WireError::Invalid(format!(
                "tracks: the person {person:?} and the track {track:?} must both be named"
            )));
        }
    }
    Ok(ActionRequest {
        id: ActionId(msg.id),
        call: ActionCall {
            name: msg.action.name,
            args: msg.action.args,
        },
        say: msg.say,
        target,
        tracks: msg.tracks,
        report: msg.report.filter(|r| !r.trim().is_empty()),
    })
}

pub fn report_to_wire(report: &ActionReport) -> ResultMsg {
    let (outcome, reason) = match &report.outcome {
        Outcome::Succeeded => (Status::Succeeded, None),
        Outcome::Failed { reason } => (Status::Failed, Some(reason.clone())),
        Outcome::Cancelled => (Status::Cancelled, None),
    };
    ResultMsg {
        v: WIRE_VERSION,
        id: report.id.0,
        outcome,
        reason,
        place: report.place.clone(),
        percept: report.percept.as_ref().map(percept_to_wire),
        met: report.met.as_ref().map(|m| MetMsg {
            track: m.track.clone(),
            person: m.person.clone(),
        }),
    }
}

pub fn report_from_wire(msg: ResultMsg) -> Result<ActionReport, WireError> {
    let outcome = match msg.outcome {
        Status::Succeeded => Outcome::Succeeded,
        Status::Cancelled => Outcome::Cancelled,
        Status::Failed => Outcome::Failed {
            // Cut on receipt: a reason of megabytes is not kept whole.
            reason: match msg.reason {
                Some(r) if !r.trim().is_empty() => cut(r),
                _ => NO_REASON.to_string(),
            },
        },
    };
    Ok(ActionReport {
        id: ActionId(msg.id),
        outcome,
        place: msg.place.filter(|p| !p.trim().is_empty()),
        percept: match msg.percept {
            None => None,
            Some(body) => Some(percept_from_wire(body)?),
        },
        met: msg.met.map(met_from_wire).transpose()?,
    })
}

/// Whom a result says the robot met: a track and a person, both named.
fn met_from_wire(m: MetMsg) -> Result<Met, WireError> {
    if m.track.trim().is_empty() {
        return Err(WireError::Invalid("met.track is empty".into()));
    }
    if m.person.trim().is_empty() {
        return Err(WireError::Invalid("met.person is empty".into()));
    }
    Ok(Met {
        track: m.track,
        person: m.person,
    })
}

pub fn heard_to_wire(heard: &Heard) -> HeardMsg {
    HeardMsg {
        v: WIRE_VERSION,
        speaker: heard.speaker.clone(),
        text: heard.text.clone(),
    }
}

pub fn heard_from_wire(msg: HeardMsg) -> Result<Heard, WireError> {
    if msg.text.trim().is_empty() {
        return Err(WireError::Invalid("the heard text is empty".into()));
    }
    // Cut on receipt: ten megabytes of "speech" are not kept, parsed or printed whole.
    Ok(Heard {
        speaker: msg
            .speaker
            .filter(|s| !s.trim().is_empty())
            .map(|s| cut(s).trim().to_string()),
        text: cut(msg.text),
    })
}

/// A text from the wire, cut to [`steward_core::text::MAX_TEXT`] bytes if longer.
fn cut(text: String) -> String {
    match steward_core::text::cut(&text) {
        std::borrow::Cow::Borrowed(_) => text,
        std::borrow::Cow::Owned(short) => short,
    }
}

/// What a robot says of an action still running: its id, and how much longer it
/// needs (a time that is not a finite number of seconds at least 0 cannot stand).
pub fn progress_from_wire(msg: ProgressMsg) -> Result<(ActionId, std::time::Duration), WireError> {
    if !(msg.left_s.is_finite() && msg.left_s >= 0.0) {
        return Err(WireError::Invalid(format!(
            "left_s is {}, not a number of seconds",
            msg.left_s
        )));
    }
    // A robot may not hold an action for longer than a day by one message.
    let left = msg.left_s.min(86_400.0);
    Ok((ActionId(msg.id), std::time::Duration::from_secs_f64(left)))
}

pub fn progress_to_wire(
    id: ActionId,
    left: std::time::Duration,
    doing: Option<&str>,
) -> ProgressMsg {
    ProgressMsg {
        v: WIRE_VERSION,
        id: id.0,
        left_s: left.as_secs_f64(),
        doing: doing.map(str::to_string),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_result_without_reason_gets_one() {
        let msg: ResultMsg = decode(br#"{"v":2,"id":3,"outcome":"failed"}"#).unwrap();
        let report = report_from_wire(msg).unwrap();
        assert_eq!(
            report.outcome,
            Outcome::Failed {
                reason: NO_REASON.into()
            }
        );
    }

    #[test]
    fn a_request_carries_its_tracks_and_its_report_across() {
        let text = r#"{"v":2,"id":5,"action":{"name":"tellinfo","args":["alice","name","guest1"]},
            "say":"Their name is Robin.","tracks":{"guest1":"t3"},"report":"Robin"}"#;
        let r = request_from_wire(decode(text.as_bytes()).unwrap()).unwrap();
        assert_eq!(r.tracks.get("guest1").map(String::as_str), Some("t3"));
        assert_eq!(r.report.as_deref(), Some("Robin"));
        let back =
            request_from_wire(decode(encode(&request_to_wire(&r)).as_bytes()).unwrap()).unwrap();
        assert_eq!(back, r);
    }

    #[test]
    fn a_track_without_a_name_is_refused_and_an_empty_report_is_none() {
        let text =
            r#"{"v":2,"id":5,"action":{"name":"greet","args":["guest1"]},"tracks":{"guest1":" "}}"#;
        let err = request_from_wire(decode(text.as_bytes()).unwrap()).unwrap_err();
        assert!(err.to_string().contains("tracks"), "{err}");
        let text = r#"{"v":2,"id":5,"action":{"name":"greet","args":["guest1"]},"report":""}"#;
        let r = request_from_wire(decode(text.as_bytes()).unwrap()).unwrap();
        assert_eq!(r.report, None);
    }

    #[test]
    fn a_met_reads_and_one_without_a_person_is_refused() {
        let text = r#"{"v":2,"id":6,"outcome":"succeeded","place":"sophie","met":{"track":"t2","person":"sophie"}}"#;
        let report = report_from_wire(decode(text.as_bytes()).unwrap()).unwrap();
        assert_eq!(
            report.met,
            Some(Met {
                track: "t2".into(),
                person: "sophie".into()
            })
        );
        let text = r#"{"v":2,"id":6,"outcome":"succeeded","met":{"track":"t2","person":""}}"#;
        let err = report_from_wire(decode(text.as_bytes()).unwrap()).unwrap_err();
        assert_eq!(err, WireError::Invalid("met.person is empty".into()));
        let text = r#"{"v":2,"id":6,"outcome":"succeeded","met":{"person":"sophie"}}"#;
        assert!(matches!(
            decode::<ResultMsg>(text.as_bytes()),
            Err(WireError::Syntax { .. })
        ));
    }
}
