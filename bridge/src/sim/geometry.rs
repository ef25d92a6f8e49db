//! The robot's body and the home's geometry: standing poses at furniture, the frames of
//! the camera and the gripper, and distances in the plane.
//!
//! The robot stands at one of a piece of furniture's two long sides, facing it. From
//! there its gripper rests a little short of the edge, so a thing near the edge is in
//! reach (`prefetch` to the reasoner), one further in needs the base moved up and the
//! arm reaching over (`distadjust`), and one at the far side of a big table is reached
//! only from the other side (`distgoto`).

use super::world::Side;
use nalgebra::{Isometry2, Isometry3, Point2 as P2, Point3, Translation3, UnitQuaternion, Vector2};
use steward_core::home::{Home, Location, Point2, Pose2};

/// The robot's dimensions and speeds, in metres, radians and seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// From the base centre to the furniture's edge when standing at it.
    pub standoff: f64,
    /// The same after `adjustpose` moved the base up to the edge.
    pub standoff_close: f64,
    /// From the base centre forward to the gripper's rest point.
    pub gripper_ahead: f64,
    /// The same with the arm reaching over the furniture.
    pub gripper_ahead_extended: f64,
    /// How far the gripper can grasp from its rest point, in the plane.
    pub reach: f64,
    /// From a person to where the robot stands facing them.
    pub person_distance: f64,
    pub drive_speed: f64,
    pub turn_speed: f64,
    pub lifter_speed: f64,
    pub step_back: f64,
    pub camera_ahead: f64,
    pub camera_height: f64,
    /// The camera's height above the plane the lifter is set to.
    pub camera_above_plane: f64,
    pub gripper_rest_height: f64,
    /// Half the height of a drink: its centre above the plane it stands on.
    pub object_half_height: f64,
}

impl Default for Body {
    fn default() -> Body {
        Body {
            standoff: 0.45,
            standoff_close: 0.25,
            gripper_ahead: 0.40,
            gripper_ahead_extended: 0.65,
            reach: 0.45,
            person_distance: 0.8,
            drive_speed: 0.5,
            turn_speed: 1.0,
            lifter_speed: 0.2,
            step_back: 0.25,
            camera_ahead: 0.1,
            camera_height: 1.1,
            camera_above_plane: 0.45,
            gripper_rest_height: 0.7,
            object_half_height: 0.06,
        }
    }
}

pub fn iso(p: &Pose2) -> Isometry2<f64> {
    Isometry2::new(Vector2::new(p.x, p.y), p.theta)
}

pub fn pose(i: &Isometry2<f64>) -> Pose2 {
    Pose2 {
        x: i.translation.x,
        y: i.translation.y,
        theta: i.rotation.angle(),
    }
}

/// A point of a furniture's frame (an offset from its centre) on the map.
pub fn on_map(f: &Location, offset: &Point2) -> P2<f64> {
    iso(&f.pose) * P2::new(offset.x, offset.y)
}

/// A map point in a furniture's frame.
pub fn in_furniture(f: &Location, p: &P2<f64>) -> P2<f64> {
    iso(&f.pose).inverse_transform_point(p)
}

/// Where the robot stands at `side` of `f`, `lateral` metres along the side from its
/// middle, `standoff` from the edge, facing the furniture.
pub fn standing_pose(f: &Location, side: Side, lateral: f64, standoff: f64) -> Isometry2<f64> {
    let half_depth = f.size.y / 2.0;
    let (y, heading) = match side {
        Side::Front => (-(half_depth + standoff), std::f64::consts::FRAC_PI_2),
        Side::Back => (half_depth + standoff, -std::f64::consts::FRAC_PI_2),
    };
    iso(&f.pose) * Isometry2::new(Vector2::new(lateral, y), heading)
}

/// The side of `f` nearer to `from`.
pub fn nearer_side(f: &Location, from: &P2<f64>) -> Side {
    if in_furniture(f, from).y < 0.0 {
        Side::Front
    } else {
        Side::Back
    }
}

/// The lateral place along a side that lines the gripper up with a thing at `offset`,
/// kept within the side's length.
pub fn lateral_for(f: &Location, offset: &Point2) -> f64 {
    let half = (f.size.x / 2.0).abs();
    offset.x.clamp(-half, half)
}

/// Where the robot stands facing a person standing at `p`.
pub fn facing_person(p: &Pose2, distance: f64) -> Isometry2<f64> {
    Isometry2::new(
        Vector2::new(
            p.x + distance * p.theta.cos(),
            p.y + distance * p.theta.sin(),
        ),
        p.theta + std::f64::consts::PI,
    )
}

/// The gripper's rest point on the map at a height, for a base pose.
pub fn gripper_point(base: &Isometry2<f64>, ahead: f64, height: f64) -> Point3<f64> {
    let p = base * P2::new(ahead, 0.0);
    Point3::new(p.x, p.y, height)
}

/// The camera's pose on the map: ahead of the base centre, at a height, turned with the
/// base and pitched down by `pitch` (x forward, y left, z up).
pub fn camera_pose(base: &Isometry2<f64>, ahead: f64, height: f64, pitch: f64) -> Isometry3<f64> {
    let p = base * P2::new(ahead, 0.0);
    Isometry3::from_parts(
        Translation3::new(p.x, p.y, height),
        UnitQuaternion::from_euler_angles(0.0, pitch, base.rotation.angle()),
    )
}

/// The gripper's pose on the map: at a point, turned with the base.
pub fn gripper_pose(base: &Isometry2<f64>, at: &Point3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(at.x, at.y, at.z),
        UnitQuaternion::from_euler_angles(0.0, 0.0, base.rotation.angle()),
    )
}

pub fn planar(a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt()
}

/// The room a map point lies in, if any.
pub fn room_at<'h>(home: &'h Home, p: &P2<f64>) -> Option<&'h str> {
    home.rooms
        .iter()
        .find(|r| p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y)
        .map(|r| r.id.as_str())
}

/// The angle from `a` to `b` wrapped into (-pi, pi].
pub fn angle_between(a: f64, b: f64) -> f64 {
    let mut d = (b - a) % std::f64::consts::TAU;
    if d > std::f64::consts::PI {
        d -= std::f64::consts::TAU;
    } else if d <= -std::f64::consts::PI {
        d += std::f64::consts::TAU;
    }
    d
}

/// A straight drive between poses: how long it takes, turning included.
pub fn drive_time(body: &Body, path: &[Isometry2<f64>]) -> f64 {
    path.windows(2)
        .map(|w| {
            let d = (w[1].translation.vector - w[0].translation.vector).norm();
            let turn = angle_between(w[0].rotation.angle(), w[1].rotation.angle()).abs();
            d / body.drive_speed + turn / body.turn_speed
        })
        .sum()
}

/// The pose a fraction `t` (0..1) of the way along a path, by time spent.
pub fn along(body: &Body, path: &[Isometry2<f64>], t: f64) -> Isometry2<f64> {
    let Some(first) = path.first() else {
        return Isometry2::identity();
    };
    let total = drive_time(body, path);
    if total <= 0.0 || t <= 0.0 {
        return *first;
    }
    let mut left = t.min(1.0) * total;
    for w in path.windows(2) {
        let leg = drive_time(body, w);
        if left <= leg && leg > 0.0 {
            let s = left / leg;
            let v = w[0].translation.vector.lerp(&w[1].translation.vector, s);
            let a = w[0].rotation.angle()
                + s * angle_between(w[0].rotation.angle(), w[1].rotation.angle());
            return Isometry2::new(v, a);
        }
        left -= leg;
    }
    *path.last().unwrap_or(first)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> Location {
        Home::paper()
            .furniture("diningtable1")
            .cloned()
            .expect("the paper's home has a dining table")
    }

    #[test]
    fn the_robot_faces_the_furniture_from_either_side() {
        let f = table();
        let front = standing_pose(&f, Side::Front, 0.0, 0.45);
        let ahead = front * P2::new(1.0, 0.0);
        assert!(
            (ahead.y - front.translation.y - 1.0).abs() < 1e-9,
            "front faces +y"
        );
        let back = standing_pose(&f, Side::Back, 0.0, 0.45);
        assert!((back.translation.y - (2.0 + 0.9)).abs() < 1e-9);
    }

    #[test]
    fn a_path_is_walked_by_time() {
        let body = Body::default();
        let a = Isometry2::new(Vector2::new(0.0, 0.0), 0.0);
        let b = Isometry2::new(Vector2::new(2.0, 0.0), 0.0);
        assert!((drive_time(&body, &[a, b]) - 4.0).abs() < 1e-9);
        let mid = along(&body, &[a, b], 0.5);
        assert!((mid.translation.x - 1.0).abs() < 1e-9);
    }
}
