//! Translation between the wire messages and the reasoner's types, both ways: the link
//! encodes requests and decodes results, the simulated robot the other way round.
//! Values that cannot stand (a zero quaternion, a confidence above 1) are refused here,
//! so nothing past the edge has to doubt them.

use super::*;
use nalgebra::{Isometry2, Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector2};
use steward_core::robot::{
    ActionCall, ActionId, ActionReport, ActionRequest, GripperState, Heard, Outcome, Percept,
    SeenObject, SeenPlane, Target,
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
    Ok(ActionRequest {
        id: ActionId(msg.id),
        call: ActionCall {
            name: msg.action.name,
            args: msg.action.args,
        },
        say: msg.say,
        target,
        tracks: Default::default(),
        report: None,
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
    }
}

pub fn report_from_wire(msg: ResultMsg) -> Result<ActionReport, WireError> {
    let outcome = match msg.outcome {
        Status::Succeeded => Outcome::Succeeded,
        Status::Cancelled => Outcome::Cancelled,
        Status::Failed => Outcome::Failed {
            reason: match msg.reason {
                Some(r) if !r.trim().is_empty() => r,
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
        met: None,
    })
}

pub fn percept_to_wire(p: &Percept) -> PerceptBody {
    PerceptBody {
        time: p.time,
        moving: p.moving,
        base: Pose2Msg {
            x: p.base.translation.x,
            y: p.base.translation.y,
            theta: p.base.rotation.angle(),
        },
        camera: pose3_to_wire(&p.camera),
        gripper: pose3_to_wire(&p.gripper),
        objects: p
            .objects
            .iter()
            .map(|o| ObjectMsg {
                label: o.label.clone(),
                position: [o.position.x, o.position.y, o.position.z],
                confidence: o.confidence,
            })
            .collect(),
        planes: p
            .planes
            .iter()
            .map(|pl| PlaneMsg {
                centre: [pl.centre.x, pl.centre.y, pl.centre.z],
                height: pl.height,
            })
            .collect(),
        hand: p.hand.as_ref().map(|h| HandMsg {
            closed: h.closed,
            pressure: h.pressure,
        }),
        basket: p.basket,
        place: p.place.clone(),
    }
}

pub fn percept_from_wire(body: PerceptBody) -> Result<Percept, WireError> {
    finite(body.time, "time")?;
    let base = Isometry2::new(
        Vector2::new(
            finite(body.base.x, "base.x")?,
            finite(body.base.y, "base.y")?,
        ),
        finite(body.base.theta, "base.theta")?,
    );
    let mut objects = Vec::with_capacity(body.objects.len());
    for (i, o) in body.objects.into_iter().enumerate() {
        if o.label.trim().is_empty() {
            return Err(WireError::Invalid(format!("objects[{i}].label is empty")));
        }
        let confidence = finite(o.confidence, "confidence")?;
        if !(0.0..=1.0).contains(&confidence) {
            return Err(WireError::Invalid(format!(
                "objects[{i}].confidence is {confidence}, outside 0..1"
            )));
        }
        objects.push(SeenObject {
            label: o.label,
            position: point(o.position, &format!("objects[{i}].position"))?,
            confidence,
        });
    }
    let mut planes = Vec::with_capacity(body.planes.len());
    for (i, pl) in body.planes.into_iter().enumerate() {
        planes.push(SeenPlane {
            centre: point(pl.centre, &format!("planes[{i}].centre"))?,
            height: finite(pl.height, &format!("planes[{i}].height"))?,
        });
    }
    let hand = match body.hand {
        None => None,
        Some(h) => {
            let pressure = finite(h.pressure, "hand.pressure")?;
            if pressure < 0.0 {
                return Err(WireError::Invalid(format!(
                    "hand.pressure is {pressure}, below 0"
                )));
            }
            Some(GripperState {
                closed: h.closed,
                pressure,
            })
        }
    };
    Ok(Percept {
        time: body.time,
        moving: body.moving,
        base,
        camera: pose3_from_wire(body.camera, "camera")?,
        gripper: pose3_from_wire(body.gripper, "gripper")?,
        objects,
        planes,
        people: vec![],
        hand,
        basket: body.basket,
        place: body.place.filter(|p| !p.trim().is_empty()),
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
    Ok(Heard {
        speaker: msg.speaker.filter(|s| !s.trim().is_empty()),
        text: msg.text,
    })
}

fn pose3_to_wire(pose: &Isometry3<f64>) -> Pose3Msg {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion().coords; // (i, j, k, w)
    Pose3Msg {
        position: [t.x, t.y, t.z],
        orientation: [q.x, q.y, q.z, q.w],
    }
}

fn pose3_from_wire(msg: Pose3Msg, what: &str) -> Result<Isometry3<f64>, WireError> {
    let p = point(msg.position, &format!("{what}.position"))?;
    let [x, y, z, w] = msg.orientation;
    for c in msg.orientation {
        finite(c, &format!("{what}.orientation"))?;
    }
    let q = Quaternion::new(w, x, y, z);
    // The norm of components near f64::MAX overflows to infinity, and dividing by it
    // made a zero "rotation"; scaled by its largest component first, a quaternion
    // normalises to the rotation it stands for however large it is.
    let largest = msg.orientation.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    let scaled = if largest > 0.0 { q / largest } else { q };
    let norm = largest * scaled.norm();
    if norm < 1e-6 {
        return Err(WireError::Invalid(format!(
            "{what}.orientation is not a rotation: the quaternion is zero"
        )));
    }
    // A unit quaternion as sent is taken as it is, so that a pose crosses the wire and
    // comes back bit for bit; anything else is normalised.
    let rotation = if (norm - 1.0).abs() < 1e-9 {
        UnitQuaternion::new_unchecked(q)
    } else {
        UnitQuaternion::new_normalize(scaled)
    };
    Ok(Isometry3::from_parts(
        Translation3::new(p.x, p.y, p.z),
        rotation,
    ))
}

fn point(p: [f64; 3], what: &str) -> Result<Point3<f64>, WireError> {
    for c in p {
        finite(c, what)?;
    }
    Ok(Point3::new(p[0], p[1], p[2]))
}

fn finite(x: f64, what: &str) -> Result<f64, WireError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(WireError::Invalid(format!("{what} is not a finite number")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_result_without_reason_gets_one() {
        let msg: ResultMsg = decode(br#"{"v":1,"id":3,"outcome":"failed"}"#).unwrap();
        let report = report_from_wire(msg).unwrap();
        assert_eq!(
            report.outcome,
            Outcome::Failed {
                reason: NO_REASON.into()
            }
        );
    }

    #[test]
    fn a_zero_quaternion_is_refused() {
        let text = r#"{"v":1,"time":0,"base":{"x":0,"y":0,"theta":0},
          "camera":{"position":[0,0,1],"orientation":[0,0,0,0]},
          "gripper":{"position":[0,0,1],"orientation":[0,0,0,1]}}"#;
        let msg: PerceptMsg = decode(text.as_bytes()).unwrap();
        let err = percept_from_wire(msg.body).unwrap_err();
        assert!(err.to_string().contains("camera.orientation"), "{err}");
    }

    #[test]
    fn a_confidence_above_one_is_refused() {
        let text = r#"{"v":1,"time":0,"base":{"x":0,"y":0,"theta":0},
          "camera":{"position":[0,0,1],"orientation":[0,0,0,1]},
          "gripper":{"position":[0,0,1],"orientation":[0,0,0,1]},
          "objects":[{"label":"pepsi","position":[1,0,0],"confidence":3}]}"#;
        let msg: PerceptMsg = decode(text.as_bytes()).unwrap();
        let err = percept_from_wire(msg.body).unwrap_err();
        assert!(err.to_string().contains("outside 0..1"), "{err}");
    }

    /// Guards the normalisation of huge quaternions: `[0, 0, -0.7, -1e308]` once
    /// became the zero quaternion (its norm overflowed), a pose that rotates nothing
    /// into nothing. Found by the property test of mutated protocol examples.
    #[test]
    fn a_huge_quaternion_is_normalised_to_its_rotation() {
        let msg = Pose3Msg {
            position: [0.0, 0.0, 0.0],
            orientation: [0.0, 0.0, -0.7, -1e308],
        };
        let pose = pose3_from_wire(msg, "gripper").unwrap();
        assert!(
            (pose.rotation.norm() - 1.0).abs() < 1e-12,
            "{:?}",
            pose.rotation
        );
        assert!(
            (pose.rotation.w.abs() - 1.0).abs() < 1e-12,
            "{:?}",
            pose.rotation
        );
        let msg = Pose3Msg {
            position: [0.0, 0.0, 0.0],
            orientation: [1.7e308, 1.7e308, 1.7e308, 1.7e308],
        };
        let pose = pose3_from_wire(msg, "gripper").unwrap();
        assert!((pose.rotation.w - 0.5).abs() < 1e-12, "{:?}", pose.rotation);
    }

    #[test]
    fn a_non_unit_quaternion_is_normalised() {
        let pose = pose3_from_wire(
            Pose3Msg {
                position: [0.0; 3],
                orientation: [0.0, 0.0, 0.0, 2.0],
            },
            "camera",
        )
        .unwrap();
        assert!((pose.rotation.quaternion().norm() - 1.0).abs() < 1e-12);
    }
}
