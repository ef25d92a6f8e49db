//! Larger homes made from the paper's, for measuring how planning grows: `k` copies of
//! its rooms, locations, kinds of drink and people, laid out side by side; or its
//! placements with many planes each.

use crate::home::{Home, Kind, Location, Person, Point2, Pose2, Room, counted};

/// The paper's home scaled `k` times (k >= 1): each copy of its rooms sits `10 m` east
/// of the last, with its locations and people; each copy of a kind of drink is a kind of
/// its own (`pepsi_2`, named "pepsi 2"), with as many instances as the original. The
/// truth of where things are is not the home's, and is not copied.
pub fn scaled(base: &Home, k: usize) -> Home {
    let k = k.max(1);
    let mut home = base.clone();
    home.name = format!("{} (scaled {k} times)", base.name);
    home.rooms.clear();
    home.locations.clear();
    home.people.clear();
    home.kinds.clear();
    let suffix = |id: &str, i: usize| {
        if i == 0 {
            id.to_string()
        } else {
            format!("{id}_{}", i + 1)
        }
    };
    let name = |n: &str, i: usize| {
        if i == 0 {
            n.to_string()
        } else {
            format!("{n} {}", i + 1)
        }
    };
    for i in 0..k {
        let dx = 10.0 * i as f64;
        for r in &base.rooms {
            home.rooms.push(Room {
                id: suffix(&r.id, i),
                names: r.names.iter().map(|n| name(n, i)).collect(),
                min: Point2 {
                    x: r.min.x + dx,
                    y: r.min.y,
                },
                max: Point2 {
                    x: r.max.x + dx,
                    y: r.max.y,
                },
            });
        }
        for f in &base.locations {
            home.locations.push(Location {
                id: suffix(&f.id, i),
                names: f.names.iter().map(|n| name(n, i)).collect(),
                room: suffix(&f.room, i),
                pose: Pose2 {
                    x: f.pose.x + dx,
                    ..f.pose
                },
                ..f.clone()
            });
        }
        for p in &base.people {
            home.people.push(Person {
                id: suffix(&p.id, i),
                names: p.names.iter().map(|n| name(n, i)).collect(),
            });
        }
        for kind in &base.kinds {
            let id = suffix(&kind.id, i);
            home.kinds.push(Kind {
                instances: (1..=kind.instances.len())
                    .map(|j| counted(&id, j))
                    .collect(),
                names: kind.names.iter().map(|n| name(n, i)).collect(),
                plural: kind.plural.iter().map(|n| name(n, i)).collect(),
                id,
                ..kind.clone()
            });
        }
    }
    home
}

/// The home with `n` planes (n >= 1) on every placement, evenly from 0.3 m to 1.5 m:
/// a home that grounds slowly (every plane is an object of the laws), for measuring
/// and for bounding the grounding by the budget.
pub fn with_planes(base: &Home, n: usize) -> Home {
    let n = n.max(1);
    let mut home = base.clone();
    home.name = format!("{} ({n} planes a placement)", base.name);
    for l in home.locations.iter_mut().filter(|l| l.placement) {
        l.planes = (0..n)
            .map(|i| 0.3 + 1.2 * i as f64 / n.max(2).saturating_sub(1) as f64)
            .collect();
    }
    home
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scaled_home_is_a_valid_home_with_k_times_everything() {
        let base = Home::paper();
        let big = scaled(&base, 10);
        let big = Home::parse(&big.to_json(), "scaled.json").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(big.rooms.len(), 30);
        assert_eq!(big.placements().count(), 50);
        assert_eq!(big.kinds.len(), 50);
        assert_eq!(big.people.len(), 20);
        assert_eq!(
            scaled(&base, 1),
            Home {
                name: big.name.replace("10 times", "1 times"),
                ..base.clone()
            }
        );
    }

    #[test]
    fn a_home_of_many_planes_is_a_valid_home() {
        let many = with_planes(&Home::paper(), 299);
        let many = Home::parse(&many.to_json(), "planes.json").unwrap_or_else(|e| panic!("{e}"));
        assert!(many.placements().all(|f| f.planes.len() == 299));
        assert_eq!(
            many.planes().count(),
            299 * Home::paper().placements().count()
        );
    }
}
