//! Symbol grounding: what the robot's sensors report, in numbers and frames, turned into
//! symbols. Objects and planes arrive in the camera frame; the camera's pose in the map
//! frame moves them onto the map, where they are matched to furniture and to the symbols
//! already made; an object's position in the gripper frame gives its distance class.

use super::roles::ObjectRole;
use super::symbols::{Look, Symbols, furniture_at};
use nalgebra::{Isometry3, Point3};
use steward_core::home::Home;
use steward_core::robot::Percept;

/// The intervals and thresholds of grounding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundConfig {
    /// Up to this planar distance from the gripper (metres) a thing can be grasped: a
    /// little short of the arm's reach (0.45 m), for the noise of the camera.
    pub prefetch_max: f64,
    /// Up to this distance the robot moves closer; beyond it, it goes to the other side.
    pub adjust_max: f64,
    /// Recognitions below this confidence are ignored.
    pub min_confidence: f64,
    /// How far outside a furniture's footprint a thing may be and still be on it.
    pub footprint_margin: f64,
    /// How unsure a recognised position is, in metres per metre of range from the
    /// camera, standing still.
    pub spread_per_metre: f64,
    /// How much less sure it is while the base drives.
    pub moving_spread: f64,
    /// A thing seen in passing becomes a thing of its own only when standing still and
    /// recognised at least this surely.
    pub new_thing_confidence: f64,
}

impl Default for GroundConfig {
    fn default() -> GroundConfig {
        GroundConfig {
            prefetch_max: 0.40,
            adjust_max: 0.9,
            min_confidence: 0.5,
            footprint_margin: 0.12,
            spread_per_metre: 0.04,
            moving_spread: 3.0,
            new_thing_confidence: 0.8,
        }
    }
}

/// How far a thing is from the gripper, as the paper's distance classes sort it: within
/// reach, near enough to move closer, or farther. The laws name each class with an
/// object (`ObjectRole`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reach {
    Within,
    Near,
    Far,
}

impl Reach {
    pub const ALL: [Reach; 3] = [Reach::Within, Reach::Near, Reach::Far];

    /// The role of the object that names this class in the laws.
    pub fn role(self) -> ObjectRole {
        match self {
            Reach::Within => ObjectRole::WithinReach,
            Reach::Near => ObjectRole::Near,
            Reach::Far => ObjectRole::Far,
        }
    }
}

/// The distance class of a thing at map point `at` seen from a gripper at `gripper`,
/// by its planar distance in the gripper frame.
pub fn distance_class(gripper: &Isometry3<f64>, at: &Point3<f64>, cfg: &GroundConfig) -> Reach {
    let local = gripper.inverse() * at;
    let d = (local.x * local.x + local.y * local.y).sqrt();
    if d <= cfg.prefetch_max {
        Reach::Within
    } else if d <= cfg.adjust_max {
        Reach::Near
    } else {
        Reach::Far
    }
}

/// A recognised object, grounded.
#[derive(Debug, Clone, PartialEq)]
pub struct Sighting {
    pub symbol: String,
    pub kind: String,
    /// The furniture it stands on, if it stands on one.
    pub furniture: Option<String>,
    pub position: Point3<f64>,
    pub distance: Reach,
}

/// The objects of a percept, on the map and matched to symbols. Labels that are not
/// kinds of the home, and recognitions too unsure, are left out. `held` names the
/// things the robot carries: what is seen on furniture is none of them. Two things seen
/// in one percept are two things (two spoons side by side in a rack), even where they
/// stand closer than a thing seen twice may move between looks.
pub fn sightings(
    p: &Percept,
    home: &Home,
    symbols: &mut Symbols,
    held: &[String],
    cfg: &GroundConfig,
    look: Look,
) -> Vec<Sighting> {
    let mut out: Vec<Sighting> = Vec::new();
    let mut taken: Vec<String> = held.to_vec();
    for o in &p.objects {
        if o.confidence < cfg.min_confidence
            || home.kind(&o.label).is_none()
            || !o.position.coords.iter().all(|c| c.is_finite())
        {
            continue;
        }
        let at = p.camera * o.position;
        let furniture = furniture_at(home, &at, cfg.footprint_margin).map(|f| f.id.clone());
        // A thing seen away from any furniture is not one the robot could fetch.
        if furniture.is_none() {
            continue;
        }
        let range = (o.position.x.powi(2) + o.position.y.powi(2)).sqrt();
        let spread = cfg.spread_per_metre * range * if p.moving { cfg.moving_spread } else { 1.0 };
        // An unsure glimpse may be of a thing known, but makes none.
        let look = if look == Look::Passing && (p.moving || o.confidence < cfg.new_thing_confidence)
        {
            Look::Glimpse
        } else {
            look
        };
        let Some(symbol) = symbols.sighting(&o.label, at, spread, &taken, look) else {
            continue;
        };
        taken.push(symbol.clone());
        out.push(Sighting {
            symbol,
            kind: o.label.clone(),
            furniture,
            position: at,
            distance: distance_class(&p.gripper, &at, cfg),
        });
    }
    out
}

/// The planes of a percept: each with its furniture and its symbol.
pub fn planes(
    p: &Percept,
    home: &Home,
    symbols: &mut Symbols,
    cfg: &GroundConfig,
) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for pl in &p.planes {
        if !pl.height.is_finite() || !pl.centre.coords.iter().all(|c| c.is_finite()) {
            continue;
        }
        let mut at = p.camera * pl.centre;
        at.z = pl.height;
        let Some(f) = furniture_at(home, &at, cfg.footprint_margin) else {
            continue;
        };
        let symbol = symbols.plane(&f.id, pl.height);
        out.push((symbol, f.id.clone()));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry2, Translation3, UnitQuaternion, Vector3};
    use steward_core::robot::{SeenObject, SeenPlane};

    fn percept_at(camera: Isometry3<f64>, gripper: Isometry3<f64>) -> Percept {
        Percept {
            time: 0.0,
            moving: false,
            base: Isometry2::identity(),
            camera,
            gripper,
            objects: vec![],
            planes: vec![],
            people: vec![],
            hand: None,
            basket: None,
            place: None,
        }
    }

    /// A percept of nothing yet, from a camera south of the paper home's dining table,
    /// 1.2 m up, looking north (+y), the gripper 0.3 m ahead of it and lower.
    fn before_the_dining_table() -> Percept {
        let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let camera = Isometry3::from_parts(Translation3::new(6.5, 1.0, 1.2), yaw);
        let gripper = Isometry3::from_parts(Translation3::new(6.5, 1.3, 0.8), yaw);
        percept_at(camera, gripper)
    }

    #[test]
    fn an_object_in_the_camera_frame_lands_on_the_table_with_its_distance() {
        let home = Home::paper();
        let mut symbols = Symbols::from_home(&home);
        let mut p = before_the_dining_table();
        // 1.3 m ahead, 0.4 m down: map (6.5, 2.3, 0.8), on the table, 1.0 m from the gripper.
        p.objects.push(SeenObject {
            label: "pepsi".into(),
            position: Point3::new(1.3, 0.0, -0.4),
            confidence: 0.9,
        });
        p.objects.push(SeenObject {
            label: "pepsi".into(),
            position: Point3::new(0.5, 0.0, -0.4),
            confidence: 0.2,
        });
        p.objects.push(SeenObject {
            label: "teapot".into(),
            position: Point3::new(1.0, 0.0, -0.4),
            confidence: 0.9,
        });
        p.planes.push(SeenPlane {
            centre: Point3::new(1.0, 0.0, -0.45),
            height: 0.751,
        });
        let seen = sightings(
            &p,
            &home,
            &mut symbols,
            &[],
            &GroundConfig::default(),
            Look::Deliberate,
        );
        assert_eq!(
            seen.len(),
            1,
            "the unsure pepsi and the unknown teapot are left out"
        );
        assert_eq!(seen[0].symbol, "pepsi1");
        assert_eq!(seen[0].furniture.as_deref(), Some("diningtable1"));
        assert_eq!(seen[0].distance, Reach::Far);
        assert!((seen[0].position - Point3::new(6.5, 2.3, 0.8)).norm() < 1e-9);
        assert_eq!(
            planes(&p, &home, &mut symbols, &GroundConfig::default()),
            vec![(
                "diningtable1_plane1".to_string(),
                "diningtable1".to_string()
            )]
        );
    }

    #[test]
    fn two_things_of_a_kind_side_by_side_in_one_look_are_two() {
        let home = Home::paper();
        let mut symbols = Symbols::from_home(&home);
        let mut p = before_the_dining_table();
        // Two pepsis 6 cm apart on the dining table: closer than the tolerance within
        // which a thing seen again is taken for the same.
        for lateral in [0.0, 0.06] {
            p.objects.push(SeenObject {
                label: "pepsi".into(),
                position: Point3::new(1.3, lateral, -0.4),
                confidence: 0.9,
            });
        }
        let look = |symbols: &mut Symbols| {
            let seen = sightings(
                &p,
                &home,
                symbols,
                &[],
                &GroundConfig::default(),
                Look::Deliberate,
            );
            seen.into_iter().map(|s| s.symbol).collect::<Vec<_>>()
        };
        let first = look(&mut symbols);
        assert_eq!(first.len(), 2);
        assert_ne!(first[0], first[1], "two pepsis, two symbols: {first:?}");
        // Seen again as they were, they are the same two.
        let mut again = look(&mut symbols);
        again.sort();
        let mut first = first;
        first.sort();
        assert_eq!(again, first);
    }

    #[test]
    fn distance_classes_follow_the_intervals() {
        let cfg = GroundConfig::default();
        let g = Isometry3::translation(1.0, 1.0, 0.8);
        assert_eq!(
            distance_class(&g, &Point3::new(1.3, 1.2, 0.8), &cfg),
            Reach::Within
        );
        assert_eq!(
            distance_class(&g, &Point3::new(1.6, 1.3, 0.8), &cfg),
            Reach::Near
        );
        assert_eq!(
            distance_class(&g, &Point3::new(2.5, 1.0, 0.8), &cfg),
            Reach::Far
        );
    }
}
