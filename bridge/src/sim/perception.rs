//! What the simulated robot's sensors report: the things and planes in the camera's
//! view, in the camera frame, with noise that grows with range and while driving; a
//! recogniser that is sure near and standing still, less so far and moving, and that
//! the schedule or the fault rates can make misname or miss a thing.

use super::engine::{SeeingWhat, Sim};
use super::faults::Vision;
use super::geometry;
use super::world::Whereabouts;
use nalgebra::{Isometry2, Isometry3, Point3, Vector2};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use steward_core::robot::{GripperState, Percept, SeenObject, SeenPlane};

/// Half the field of view while the camera sweeps a plane (checkdistance, detplane).
const SWEEP_HALF_FOV: f64 = 1.3;
/// The pressure the gripper's sensor reads on a drink, before noise.
const GRIP_PRESSURE: f64 = 2.5;

impl Sim {
    /// One percept of the world as it is now.
    pub(super) fn perceive(&mut self, moving: bool, sweep: bool) -> Percept {
        let base = self.base();
        let camera = self.camera(&base);
        let half_fov = if sweep && !moving {
            SWEEP_HALF_FOV
        } else {
            self.rates.vision.half_fov
        };
        let objects = self.see_objects(&camera, half_fov, moving);
        let planes = self.see_planes(&camera, half_fov, moving);
        let holding = self.world.robot.holding.is_some();
        let pressure = if holding {
            (GRIP_PRESSURE + gauss(&mut self.rng_vision, 0.05)).max(0.0)
        } else {
            0.0
        };
        let gripper = geometry::gripper_pose(&base, &self.gripper_point());
        Percept {
            time: self.world.time,
            moving,
            base: Isometry2::new(
                Vector2::new(base.translation.x, base.translation.y),
                base.rotation.angle(),
            ),
            camera,
            gripper,
            objects,
            planes,
            people: self.people_in_view(&camera, half_fov, moving),
            hand: Some(GripperState {
                closed: self.world.robot.gripper_closed,
                pressure,
                stuck: self.world.robot.arm_stuck,
            }),
            basket: Some(self.world.robot.basket.len() as u32),
            place: (!moving).then(|| self.world.robot.place.clone()),
        }
    }

    /// The things the recogniser finds in the camera's view, in the world's order.
    fn see_objects(
        &mut self,
        camera: &Isometry3<f64>,
        half_fov: f64,
        moving: bool,
    ) -> Vec<SeenObject> {
        let vision = self.rates.vision.clone();
        let kinds: Vec<String> = self.home.kinds.iter().map(|k| k.id.clone()).collect();
        let mut objects = Vec::new();
        for i in 0..self.world.objects.len() {
            let o = &self.world.objects[i];
            let Some(p) = self.object_point(o) else {
                continue;
            };
            let on = match &o.location {
                Whereabouts::On { furniture, .. } => Some(furniture.clone()),
                _ => None,
            };
            let kind = o.kind.clone();
            let q = camera.inverse_transform_point(&p);
            let Some(range) = in_view(&q, half_fov, vision.max_range) else {
                continue;
            };
            let sighting = self.scheduled_sight(kind, on.as_deref(), q, range);
            if let Some(seen) = recognise(&mut self.rng_vision, &vision, &kinds, sighting, moving) {
                objects.push(seen);
            }
        }
        objects
    }

    /// A thing in view as the schedule's vision effects in force leave it: hidden, or
    /// misnamed by the first effect that names it otherwise.
    fn scheduled_sight(
        &self,
        kind: String,
        on: Option<&str>,
        q: Point3<f64>,
        range: f64,
    ) -> Sighting {
        let mut label = kind.clone();
        let mut forced_label = false;
        let mut hidden = false;
        for effect in self.seeing_for(&kind, on) {
            match effect {
                SeeingWhat::Miss => hidden = true,
                SeeingWhat::Hide(r) => hidden |= range > r,
                SeeingWhat::Misname(as_kind) => {
                    if !forced_label {
                        label = as_kind;
                        forced_label = true;
                    }
                }
            }
        }
        Sighting {
            kind,
            label,
            forced_label,
            hidden,
            q,
            range,
        }
    }

    /// The planes of the furniture in the camera's view; while driving, some are lost.
    fn see_planes(
        &mut self,
        camera: &Isometry3<f64>,
        half_fov: f64,
        moving: bool,
    ) -> Vec<SeenPlane> {
        let vision = &self.rates.vision;
        let mut planes = Vec::new();
        for f in self.home.placements() {
            for h in &f.planes {
                let q = camera.inverse_transform_point(&Point3::new(f.pose.x, f.pose.y, *h));
                let Some(range) = in_view(&q, half_fov, vision.max_range) else {
                    continue;
                };
                let rng = &mut self.rng_vision;
                let roll: f64 = rng.random();
                if moving && roll >= 0.8 {
                    continue;
                }
                let sigma = vision.noise * range.max(0.3);
                planes.push(SeenPlane {
                    centre: Point3::new(
                        q.x + gauss(rng, sigma),
                        q.y + gauss(rng, sigma),
                        q.z + gauss(rng, sigma * 0.3),
                    ),
                    height: h + gauss(rng, 0.003),
                });
            }
        }
        planes
    }

    /// What a camera faster than the simulator's own steps would see now: a percept
    /// between steps, with the same noise and recogniser, moving while the base drives.
    /// It draws from the vision's random numbers, so a seeded run that glimpses is not
    /// the run that does not.
    pub fn glimpse(&mut self) -> Percept {
        let moving = self.running.as_ref().is_some_and(|r| {
            r.path.len() >= 2
                && r.elapsed >= r.drive_from
                && r.elapsed < r.drive_from + r.drive_time
        });
        self.perceive(moving, false)
    }

    /// What the robot's body says of itself, with nothing seen: where it stands, its
    /// gripper and its basket. It draws no random number, so sending it does not change
    /// a seeded run; it tells a reasoner that has just (re)connected where the robot is.
    pub fn status(&self) -> Percept {
        let base = self.base();
        Percept {
            time: self.world.time,
            moving: self.busy(),
            base: Isometry2::new(
                Vector2::new(base.translation.x, base.translation.y),
                base.rotation.angle(),
            ),
            camera: self.camera(&base),
            gripper: geometry::gripper_pose(&base, &self.gripper_point()),
            objects: vec![],
            planes: vec![],
            people: vec![],
            hand: Some(GripperState {
                closed: self.world.robot.gripper_closed,
                pressure: if self.world.robot.holding.is_some() {
                    GRIP_PRESSURE
                } else {
                    0.0
                },
                stuck: self.world.robot.arm_stuck,
            }),
            basket: Some(self.world.robot.basket.len() as u32),
            place: (!self.busy()).then(|| self.world.robot.place.clone()),
        }
    }

    /// The camera's pose: above the plane the lifter is set to, looking down at it; or
    /// at its resting height, looking ahead and a little down.
    pub(super) fn camera(&self, base: &Isometry2<f64>) -> nalgebra::Isometry3<f64> {
        let b = &self.body;
        match self.lifter_height() {
            Some(h) => geometry::camera_pose(base, b.camera_ahead, h + b.camera_above_plane, 0.5),
            None => geometry::camera_pose(base, b.camera_ahead, b.camera_height, 0.35),
        }
    }
}

/// A thing in the camera's view (at `q` in the camera frame, `range` away), before the
/// recogniser: its kind, the label the schedule forces (else its kind), and whether the
/// schedule hides it.
struct Sighting {
    kind: String,
    label: String,
    forced_label: bool,
    hidden: bool,
    q: Point3<f64>,
    range: f64,
}

/// What the recogniser makes of a thing in view: nothing (missed), or a label (now and
/// then another kind's, unless the schedule forced one), a noisy position and a
/// confidence.
fn recognise(
    rng: &mut ChaCha8Rng,
    vision: &Vision,
    kinds: &[String],
    s: Sighting,
    moving: bool,
) -> Option<SeenObject> {
    let Sighting {
        kind,
        mut label,
        forced_label,
        hidden,
        q,
        range,
    } = s;
    let sure = range_factor(range, vision.sure_range, vision.max_range);
    let detect = sure * if moving { vision.moving_detect } else { 1.0 } * (1.0 - vision.miss);
    let roll: f64 = rng.random();
    if hidden || roll >= detect {
        return None;
    }
    let misname = vision.misname * (0.5 + range / vision.sure_range);
    let roll: f64 = rng.random();
    if !forced_label && roll < misname && kinds.len() > 1 {
        let others: Vec<&String> = kinds.iter().filter(|k| **k != kind).collect();
        label = others[rng.random_range(0..others.len())].clone();
    }
    let sigma = vision.noise * range.max(0.3) * if moving { 3.0 } else { 1.0 };
    let position = Point3::new(
        q.x + gauss(rng, sigma),
        q.y + gauss(rng, sigma),
        q.z + gauss(rng, sigma),
    );
    let mut confidence = 0.6 + 0.35 * sure;
    if moving {
        confidence *= 0.85;
    }
    if label != kind {
        confidence *= 0.8;
    }
    confidence = (confidence + rng.random_range(-0.04..=0.04)).clamp(0.05, 0.99);
    Some(SeenObject {
        label,
        position,
        confidence,
    })
}

/// The planar range of a point in the camera frame if it is in the field of view.
fn in_view(q: &Point3<f64>, half_fov: f64, max_range: f64) -> Option<f64> {
    let range = (q.x * q.x + q.y * q.y).sqrt();
    (q.x > 0.05 && q.y.atan2(q.x).abs() <= half_fov && range <= max_range).then_some(range)
}

/// 1 within the sure range, falling linearly to 0 at the maximum range.
fn range_factor(range: f64, sure: f64, max: f64) -> f64 {
    if range <= sure {
        1.0
    } else {
        ((max - range) / (max - sure)).clamp(0.0, 1.0)
    }
}

/// A normal deviate with standard deviation `sigma` (Box-Muller).
pub(super) fn gauss(rng: &mut ChaCha8Rng, sigma: f64) -> f64 {
    if sigma <= 0.0 {
        return 0.0;
    }
    let u1: f64 = rng.random::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.random();
    sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
