//! The simulated people as the robot meets them: the track its camera gives each (the
//! same for the whole run), what the camera sees of them (with people missed and
//! gestures misread at the fault profile's rates), which person a request's symbol is
//! (by its track, else by id), and who stands at a site.

use super::engine::Sim;
use super::faults::PeopleFault;
use super::world::PersonState;
use nalgebra::{Isometry2, Isometry3, Point2, Point3, Vector2};
use rand::Rng;
use steward_core::home::{Home, Pose2};
use steward_core::robot::{ActionRequest, SeenPerson};
use steward_core::world::{GESTURES, POSTURES};

pub(super) use steward_core::home::AT_MARGIN;

/// How far from a person the robot counts as in front of them.
const IN_FRONT: f64 = 1.5;

/// The height of the point the camera takes for a person.
const TORSO: f64 = 1.0;

/// Whether a pose is at a site: inside a room, or at a location (its footprint and a
/// margin).
pub(super) fn at_site(home: &Home, pose: &Pose2, site: &str) -> bool {
    if let Some(l) = home.location(site) {
        let frame = Isometry2::new(Vector2::new(l.pose.x, l.pose.y), l.pose.theta);
        let local = frame.inverse() * Point2::new(pose.x, pose.y);
        // A hair more than the margin: a generated world stands people exactly on it.
        let margin = AT_MARGIN + 1e-6;
        return local.x.abs() <= l.size.x.abs() / 2.0 + margin
            && local.y.abs() <= l.size.y.abs() / 2.0 + margin;
    }
    home.room(site).is_some_and(|r| {
        (r.min.x..=r.max.x).contains(&pose.x) && (r.min.y..=r.max.y).contains(&pose.y)
    })
}

impl Sim {
    /// The robot drives off: the people it met who have somewhere to go next go there
    /// (the referee's "then find them in the kitchen").
    pub(super) fn walk_off(&mut self) {
        let met: Vec<String> = self
            .world
            .record
            .met
            .iter()
            .map(|m| m.person.clone())
            .collect();
        for p in self.world.people.iter_mut().filter(|p| met.contains(&p.id)) {
            if let Some(to) = p.then.take() {
                p.pose = to;
            }
        }
    }

    /// The robot's track of a person, given the first time it is needed: `t1`, `t2`, ...
    pub(super) fn track_of(&mut self, id: &str) -> String {
        if let Some(t) = self.tracks.get(id) {
            return t.clone();
        }
        let t = format!("t{}", self.tracks.len() + 1);
        self.tracks.insert(id.to_string(), t.clone());
        t
    }

    /// Which person of the world a request's symbol is: the one its track names, else
    /// the person of that id.
    pub(super) fn resolve(&self, request: &ActionRequest, symbol: &str) -> Option<usize> {
        if let Some(track) = request.tracks.get(symbol) {
            let id = self
                .tracks
                .iter()
                .find(|(_, t)| *t == track)
                .map(|(id, _)| id);
            return id.and_then(|id| self.world.people.iter().position(|p| p.id == *id));
        }
        self.world.people.iter().position(|p| p.id == symbol)
    }

    /// The person a symbol names when the robot stands in front of them.
    pub(super) fn in_front(&self, request: &ActionRequest, symbol: &str) -> Result<usize, String> {
        let shown = self
            .home
            .person(symbol)
            .and_then(|p| p.names.first().cloned())
            .unwrap_or_else(|| symbol.to_string());
        let i = self
            .resolve(request, symbol)
            .ok_or_else(|| format!("{shown} is not here"))?;
        let p = &self.world.people[i];
        let robot = &self.world.robot;
        let facing = robot.facing.as_deref() == Some(p.id.as_str()) || robot.place == symbol;
        let near =
            (Vector2::new(p.pose.x, p.pose.y) - self.base().translation.vector).norm() <= IN_FRONT;
        if facing && near {
            Ok(i)
        } else {
            Err(format!("{shown} is not here"))
        }
    }

    /// The people in the camera's field of view, as the camera sees them.
    pub(super) fn people_in_view(
        &mut self,
        camera: &Isometry3<f64>,
        half_fov: f64,
        moving: bool,
    ) -> Vec<SeenPerson> {
        let v = self.rates.vision.clone();
        let mut out = Vec::new();
        for i in 0..self.world.people.len() {
            let q = camera.inverse_transform_point(&torso(&self.world.people[i].pose));
            let range = (q.x * q.x + q.y * q.y).sqrt();
            // People are large: the camera sees them a metre beyond its range for things.
            let far = v.max_range + 1.0;
            if q.x <= 0.05 || q.y.atan2(q.x).abs() > half_fov || range > far {
                continue;
            }
            let sure = if range <= v.sure_range + 1.0 {
                1.0
            } else {
                ((far - range) / (far - v.sure_range - 1.0)).clamp(0.0, 1.0)
            };
            let detect = sure * if moving { v.moving_detect } else { 1.0 };
            if let Some(seen) = self.sighting(i, camera, detect, false) {
                out.push(seen);
            }
        }
        out
    }

    /// The people at a site, as a deliberate look around it sees them (the robot turns
    /// to take in the whole room, or everyone near the location); one of the first
    /// looks the faults file says miss or misread (`people.first`) misses everyone, or
    /// misreads everyone it sees.
    pub(super) fn people_at(&mut self, site: &str, camera: &Isometry3<f64>) -> Vec<SeenPerson> {
        let missed = self.first_occasion(PeopleFault::Miss);
        let misread = self.first_occasion(PeopleFault::Misread);
        let mut out = Vec::new();
        for i in 0..self.world.people.len() {
            if !missed
                && at_site(&self.home, &self.world.people[i].pose, site)
                && let Some(seen) = self.sighting(i, camera, 1.0, misread)
            {
                out.push(seen);
            }
        }
        out
    }

    /// One sighting of person `i`, seen with chance `detect` before the profile's
    /// misses; their looks, perhaps misread (for sure with `misread`).
    fn sighting(
        &mut self,
        i: usize,
        camera: &Isometry3<f64>,
        detect: f64,
        misread: bool,
    ) -> Option<SeenPerson> {
        let faults = self.rates.people.clone();
        let rng = &mut self.rng_crowd;
        let roll: f64 = rng.random();
        if roll >= detect * (1.0 - faults.miss) {
            return None;
        }
        let p: PersonState = self.world.people[i].clone();
        let (mut gesture, mut posture) = (p.gesture.clone(), p.posture.clone());
        let misread = rng.random::<f64>() < faults.misread || misread;
        if misread {
            match &gesture {
                Some(g) => gesture = Some(other(rng, GESTURES, g)),
                None => posture = posture.map(|s| other(rng, POSTURES, &s)),
            }
        }
        let mut position = camera.inverse_transform_point(&torso(&p.pose));
        let sigma = self.rates.vision.noise * 2.0;
        position.x += super::perception::gauss(rng, sigma);
        position.y += super::perception::gauss(rng, sigma);
        let confidence = if misread { 0.7 } else { 0.9 };
        Some(SeenPerson {
            track: self.track_of(&p.id),
            position,
            gesture,
            posture,
            clothes: p.clothes.clone(),
            confidence,
        })
    }
}

/// A word of `words` other than `not`.
fn other(rng: &mut rand_chacha::ChaCha8Rng, words: &[&str], not: &str) -> String {
    let others: Vec<&str> = words.iter().copied().filter(|w| *w != not).collect();
    if others.is_empty() {
        return not.to_string();
    }
    others[rng.random_range(0..others.len())].to_string()
}

fn torso(pose: &Pose2) -> Point3<f64> {
    Point3::new(pose.x, pose.y, TORSO)
}
