//! Larger homes made from the paper's, for measuring how planning grows: `k` copies of
//! its rooms, furniture, kinds of drink and people, laid out side by side.

use crate::home::{Furniture, Home, Kind, ObjectTruth, Person, Point2, Pose2, Room};

/// The paper's home scaled `k` times (k >= 1): each copy of its rooms sits `10 m` east
/// of the last, with its furniture and people; each copy of a kind of drink is a kind of
/// its own (`pepsi_2`, named "pepsi 2"), standing where the original stands in its copy.
pub fn scaled(base: &Home, k: usize) -> Home {
    let k = k.max(1);
    let mut home = base.clone();
    home.name = format!("{} (scaled {k} times)", base.name);
    home.rooms.clear();
    home.furniture.clear();
    home.people.clear();
    home.kinds.clear();
    home.objects.clear();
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
        for f in &base.furniture {
            home.furniture.push(Furniture {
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
                pose: Pose2 {
                    x: p.pose.x + dx,
                    ..p.pose
                },
            });
        }
        for kind in &base.kinds {
            home.kinds.push(Kind {
                id: suffix(&kind.id, i),
                names: kind.names.iter().map(|n| name(n, i)).collect(),
                plural: kind.plural.iter().map(|n| name(n, i)).collect(),
                ..kind.clone()
            });
        }
        for o in &base.objects {
            home.objects.push(ObjectTruth {
                id: suffix(&o.id, i),
                kind: suffix(&o.kind, i),
                on: suffix(&o.on, i),
                ..o.clone()
            });
        }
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
        let text = serde_json::to_string(&big).unwrap();
        let big = Home::parse(&text, "scaled.json").unwrap();
        assert_eq!(big.rooms.len(), 30);
        assert_eq!(big.furniture.len(), 50);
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
}
