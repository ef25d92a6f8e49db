//! Percepts across the wire: poses, the things, planes and people in view, the hand.
//! Every number must be finite, every confidence within 0..1, every quaternion a
//! rotation; a person seen must have a track, and their looks words that say something.

use crate::wire::*;
use nalgebra::{Isometry2, Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector2};
use steward_core::robot::{GripperState, Percept, SeenObject, SeenPerson, SeenPlane};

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
        people: p.people.iter().map(person_to_wire).collect(),
        hand: p.hand.as_ref().map(|h| HandMsg {
            closed: h.closed,
            pressure: h.pressure,
            stuck: h.stuck,
        }),
        basket: p.basket,
        place: p.place.clone(),
    }
}

fn person_to_wire(p: &SeenPerson) -> PersonMsg {
    PersonMsg {
        track: p.track.clone(),
        position: [p.position.x, p.position.y, p.position.z],
        gesture: p.gesture.clone(),
        posture: p.posture.clone(),
        clothes: p
            .clothes
            .iter()
            .map(|(colour, garment)| ClothesMsg {
                colour: colour.clone(),
                garment: garment.clone(),
            })
            .collect(),
        confidence: p.confidence,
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
    Ok(Percept {
        time: body.time,
        moving: body.moving,
        base,
        camera: pose3_from_wire(body.camera, "camera")?,
        gripper: pose3_from_wire(body.gripper, "gripper")?,
        objects: objects_from_wire(body.objects)?,
        planes: planes_from_wire(body.planes)?,
        people: people_from_wire(body.people)?,
        hand: body.hand.map(hand_from_wire).transpose()?,
        basket: body.basket,
        place: body.place.filter(|p| !p.trim().is_empty()),
    })
}

fn objects_from_wire(objects: Vec<ObjectMsg>) -> Result<Vec<SeenObject>, WireError> {
    let mut out = Vec::with_capacity(objects.len());
    for (i, o) in objects.into_iter().enumerate() {
        if o.label.trim().is_empty() {
            return Err(WireError::Invalid(format!("objects[{i}].label is empty")));
        }
        out.push(SeenObject {
            label: o.label,
            position: point(o.position, &format!("objects[{i}].position"))?,
            confidence: confidence(o.confidence, &format!("objects[{i}].confidence"))?,
        });
    }
    Ok(out)
}

fn planes_from_wire(planes: Vec<PlaneMsg>) -> Result<Vec<SeenPlane>, WireError> {
    let mut out = Vec::with_capacity(planes.len());
    for (i, pl) in planes.into_iter().enumerate() {
        out.push(SeenPlane {
            centre: point(pl.centre, &format!("planes[{i}].centre"))?,
            height: finite(pl.height, &format!("planes[{i}].height"))?,
        });
    }
    Ok(out)
}

/// The people in view. A look left empty (`"gesture": ""`) says nothing and is taken as
/// absent; a garment or colour left empty makes no sense of the other and is refused.
fn people_from_wire(people: Vec<PersonMsg>) -> Result<Vec<SeenPerson>, WireError> {
    let mut out = Vec::with_capacity(people.len());
    for (i, p) in people.into_iter().enumerate() {
        if p.track.trim().is_empty() {
            return Err(WireError::Invalid(format!("people[{i}].track is empty")));
        }
        let mut clothes = Vec::with_capacity(p.clothes.len());
        for (j, c) in p.clothes.into_iter().enumerate() {
            if c.colour.trim().is_empty() || c.garment.trim().is_empty() {
                return Err(WireError::Invalid(format!(
                    "people[{i}].clothes[{j}] needs both a colour and a garment"
                )));
            }
            clothes.push((c.colour, c.garment));
        }
        out.push(SeenPerson {
            track: p.track,
            position: point(p.position, &format!("people[{i}].position"))?,
            gesture: p.gesture.filter(|g| !g.trim().is_empty()),
            posture: p.posture.filter(|g| !g.trim().is_empty()),
            clothes,
            confidence: confidence(p.confidence, &format!("people[{i}].confidence"))?,
        });
    }
    Ok(out)
}

fn hand_from_wire(h: HandMsg) -> Result<GripperState, WireError> {
    let pressure = finite(h.pressure, "hand.pressure")?;
    if pressure < 0.0 {
        return Err(WireError::Invalid(format!(
            "hand.pressure is {pressure}, below 0"
        )));
    }
    Ok(GripperState {
        closed: h.closed,
        pressure,
        stuck: h.stuck,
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

pub(super) fn point(p: [f64; 3], what: &str) -> Result<Point3<f64>, WireError> {
    for c in p {
        finite(c, what)?;
    }
    Ok(Point3::new(p[0], p[1], p[2]))
}

fn confidence(x: f64, what: &str) -> Result<f64, WireError> {
    let c = finite(x, what)?;
    if !(0.0..=1.0).contains(&c) {
        return Err(WireError::Invalid(format!("{what} is {c}, outside 0..1")));
    }
    Ok(c)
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

    const POSES: &str = r#""time":0,"base":{"x":0,"y":0,"theta":0},
          "camera":{"position":[0,0,1],"orientation":[0,0,0,1]},
          "gripper":{"position":[0,0,1],"orientation":[0,0,0,1]}"#;

    fn percept(rest: &str) -> Result<Percept, WireError> {
        let text = format!(r#"{{"v":2,{POSES}{rest}}}"#);
        percept_from_wire(decode::<PerceptMsg>(text.as_bytes())?.body)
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
        let err = percept(r#","objects":[{"label":"pepsi","position":[1,0,0],"confidence":3}]"#)
            .unwrap_err();
        assert!(err.to_string().contains("outside 0..1"), "{err}");
        let err = percept(r#","people":[{"track":"t1","position":[1,0,0],"confidence":1.5}]"#)
            .unwrap_err();
        assert!(err.to_string().contains("people[0].confidence"), "{err}");
    }

    #[test]
    fn a_person_reads_with_their_looks_and_crosses_back_unchanged() {
        let p = percept(
            r#","people":[{"track":"t4","position":[2.1,0.3,-0.2],"gesture":"waving",
                "posture":"sitting","clothes":[{"colour":"blue","garment":"tshirt"}],"confidence":0.9},
                {"track":"t5","position":[3,0,0],"gesture":"","confidence":0.6}]"#,
        )
        .unwrap();
        assert_eq!(p.people.len(), 2);
        let sophie = &p.people[0];
        assert_eq!(sophie.track, "t4");
        assert_eq!(sophie.position, Point3::new(2.1, 0.3, -0.2));
        assert_eq!(sophie.gesture.as_deref(), Some("waving"));
        assert_eq!(sophie.posture.as_deref(), Some("sitting"));
        assert_eq!(sophie.clothes, [("blue".to_string(), "tshirt".to_string())]);
        assert_eq!(p.people[1].gesture, None);
        let back = percept_from_wire(percept_to_wire(&p)).unwrap();
        assert_eq!(back, p);
    }

    #[test]
    fn a_person_without_a_track_or_with_half_a_garment_is_refused() {
        let err =
            percept(r#","people":[{"track":"","position":[1,0,0],"confidence":1}]"#).unwrap_err();
        assert_eq!(err, WireError::Invalid("people[0].track is empty".into()));
        let err = percept(
            r#","people":[{"track":"t1","position":[1,0,0],"confidence":1,"clothes":[{"colour":"red","garment":""}]}]"#,
        )
        .unwrap_err();
        assert!(err.to_string().contains("people[0].clothes[0]"), "{err}");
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
