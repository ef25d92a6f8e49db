//! Where things are now, on the map: the robot's base, lifter and gripper, the things,
//! the people a request names, the furniture the robot stands at.

use super::engine::Sim;
use super::geometry;
use super::world::{ObjectState, Whereabouts};
use nalgebra::{Isometry2, Point3};
use steward_core::home::{Location, Pose2};
use steward_core::robot::ActionRequest;

impl Sim {
    pub(super) fn base(&self) -> Isometry2<f64> {
        geometry::iso(&self.world.robot.pose)
    }

    /// Where the person a request's symbol names stands now (by its track, else by id).
    pub(super) fn person_pose(&self, request: &ActionRequest, symbol: &str) -> Option<Pose2> {
        self.resolve(request, symbol)
            .map(|i| self.world.people[i].pose)
    }

    /// The furniture the robot stands at.
    pub(super) fn at_furniture(&self) -> Option<Location> {
        self.home.furniture(&self.world.robot.place).cloned()
    }

    pub(super) fn object_index(&self, id: &str) -> Option<usize> {
        self.world.objects.iter().position(|o| o.id == id)
    }

    /// Where a thing is on the map, when it is on furniture or the floor.
    pub fn object_point(&self, o: &ObjectState) -> Option<Point3<f64>> {
        let h = self.body.object_half_height;
        match &o.location {
            Whereabouts::On {
                furniture,
                plane,
                offset,
            } => {
                let f = self.home.furniture(furniture)?;
                let p = geometry::on_map(f, offset);
                let z = f.planes.get(*plane).copied().unwrap_or(0.0);
                Some(Point3::new(p.x, p.y, z + h))
            }
            Whereabouts::Floor { x, y } => Some(Point3::new(*x, *y, h)),
            _ => None,
        }
    }

    /// The lifter's height, when set.
    pub(super) fn lifter_height(&self) -> Option<f64> {
        let plane = self.world.robot.lifter.as_deref()?;
        self.home
            .planes()
            .find(|(p, _, _)| p == plane)
            .map(|(_, _, h)| h)
    }

    /// The gripper's rest point on the map.
    pub(super) fn gripper_point(&self) -> Point3<f64> {
        let b = &self.body;
        let ahead = if self.world.robot.arm_extended {
            b.gripper_ahead_extended
        } else {
            b.gripper_ahead
        };
        let lift = if self.world.robot.lifted { 0.1 } else { 0.0 };
        let height = self
            .lifter_height()
            .map_or(b.gripper_rest_height, |h| h + b.object_half_height)
            + lift;
        geometry::gripper_point(&self.base(), ahead, height)
    }
}
