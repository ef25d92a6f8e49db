//! The robot's deliberate looks: at the people of a site (`lookforpeople`: the robot
//! turns to take in a room, or looks at those near a location) and at every thing on
//! a placement (`survey`: every plane, with the recogniser's misses and misnames).

use super::crowd::at_site;
use super::engine::{Finish, Running, Sim};
use super::gpsr::Deed;
use super::locate::{at_furniture, first, lifter_on};
use super::perception::gauss;
use super::world::Whereabouts;
use nalgebra::Isometry3;
use rand::Rng;
use steward_core::robot::SeenObject;

/// How long a look around a room takes, and a look at the people at a location.
const ROOM_LOOK: f64 = 6.0;
const SPOT_LOOK: f64 = 3.0;
/// How long a survey of a placement takes.
const SURVEY: f64 = 4.0;

/// `lookforpeople(site)`: the robot stands at the site (it is its place, or it stands
/// inside it).
pub(super) fn people(sim: &mut Sim, r: &mut Running, site: &str) -> Result<(), String> {
    let home = &sim.home;
    let name = match (home.room(site), home.location(site)) {
        (Some(room), _) => first(&room.names, &room.id),
        (_, Some(l)) => first(&l.names, &l.id),
        _ => return Err(format!("there is no site '{site}' in this home")),
    };
    let here = sim.world.robot.place == site || at_site(home, &sim.world.robot.pose, site);
    if !here {
        return Err(format!("the robot is not at the {name}"));
    }
    r.duration = if home.room(site).is_some() {
        ROOM_LOOK
    } else {
        SPOT_LOOK
    };
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Looked {
        site: site.to_string(),
    }));
    Ok(())
}

/// `survey(furniture)`: at the placement, with the lifter at one of its planes.
pub(super) fn survey(sim: &mut Sim, r: &mut Running, furniture: &str) -> Result<(), String> {
    let f = sim
        .home
        .furniture(furniture)
        .cloned()
        .ok_or_else(|| format!("there is no placement '{furniture}' in this home"))?;
    let here = at_furniture(sim)?;
    if here.id != f.id {
        return Err(format!(
            "the robot is not at the {}",
            first(&f.names, &f.id)
        ));
    }
    lifter_on(sim, &f)?;
    r.duration = SURVEY;
    r.sweep = true;
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Surveyed {
        furniture: f.id.clone(),
    }));
    Ok(())
}

/// Every thing on every plane of a placement as a survey sees it, in the camera frame:
/// each missed or misnamed at the vision's rates.
pub(super) fn things_on(
    sim: &mut Sim,
    furniture: &str,
    camera: &Isometry3<f64>,
) -> Vec<SeenObject> {
    let vision = sim.rates.vision.clone();
    let kinds: Vec<String> = sim.home.kinds.iter().map(|k| k.id.clone()).collect();
    let mut out = Vec::new();
    for i in 0..sim.world.objects.len() {
        let o = sim.world.objects[i].clone();
        let on_it = matches!(&o.location, Whereabouts::On { furniture: f, .. } if f == furniture);
        let Some(point) = sim.object_point(&o).filter(|_| on_it) else {
            continue;
        };
        let rng = &mut sim.rng_vision;
        if rng.random::<f64>() < vision.miss {
            continue;
        }
        let mut label = o.kind.clone();
        if rng.random::<f64>() < vision.misname && kinds.len() > 1 {
            let others: Vec<&String> = kinds.iter().filter(|k| **k != o.kind).collect();
            label = others[rng.random_range(0..others.len())].clone();
        }
        let q = camera.inverse_transform_point(&point);
        let sigma = vision.noise;
        out.push(SeenObject {
            label: label.clone(),
            position: nalgebra::Point3::new(
                q.x + gauss(rng, sigma),
                q.y + gauss(rng, sigma),
                q.z + gauss(rng, sigma),
            ),
            confidence: if label == o.kind { 0.9 } else { 0.7 },
        });
    }
    out
}
