//! The actions of the serve-drink domain on the simulated robot: what each checks
//! before it starts (the physical preconditions, with the robot's reason when they do
//! not hold), how long it takes and how the base moves. What each changes at its end is
//! in [`super::deeds`]; finding things and people in [`super::locate`].

use super::engine::{Finish, Mid, Running, Sim};
use super::geometry;
use super::locate::*;
use super::schedule::Report;
use super::script::thing_kind;
use super::world::{Side, Whereabouts};
use nalgebra::{Isometry2, Vector2};
use steward_core::home::Location;
use steward_core::robot::{ActionRequest, Heard};

/// What a started action does at its end.
pub(super) enum Deed {
    Arrive {
        place: String,
        side: Option<Side>,
        /// The person the robot drove up to (the simulator's id).
        facing: Option<String>,
    },
    Plane,
    Lifter {
        plane: String,
    },
    Check,
    Adjust {
        object: String,
        side: Side,
    },
    Fetch {
        object: String,
        grasp: Option<(Report, Option<String>)>,
    },
    Lift,
    StepBack,
    Basket {
        called: String,
    },
    PutDown {
        called: String,
    },
    Handover {
        called: String,
        person: String,
        wanted: Option<String>,
    },
    Spoken,
    /// The end of an action of the GPSR domain.
    Gpsr(super::gpsr::Deed),
}

/// How long an action takes when it fails before doing anything.
const REFUSE_TIME: f64 = 0.3;

/// Plans a started action: checks, duration, path, and what happens at its end.
pub(super) fn plan(sim: &mut Sim, request: ActionRequest) -> Running {
    let name = request.call.name.clone();
    let mut running = Running {
        request,
        elapsed: 0.0,
        duration: REFUSE_TIME,
        path: Vec::new(),
        drive_from: 0.0,
        drive_time: 0.0,
        events: Vec::new(),
        finish: Finish::Fail(String::new()),
        sweep: false,
        cancelled: false,
        silent: None,
    };
    if let Some(i) = sim.armed.silent.iter().position(|(a, _)| *a == name) {
        let (_, ignore_cancel) = sim.armed.silent.remove(i);
        running.duration = f64::INFINITY;
        running.silent = Some(ignore_cancel);
        return running;
    }
    if let Some(i) = sim.armed.fail.iter().position(|(a, _)| *a == name) {
        let (_, reason) = sim.armed.fail.remove(i);
        running.duration = 1.0;
        running.finish = Finish::Fail(reason);
        return running;
    }
    if let Err(reason) = plan_action(sim, &mut running) {
        running.duration = REFUSE_TIME;
        running.path.clear();
        running.events.clear();
        running.finish = Finish::Fail(reason);
    }
    running
}

fn plan_action(sim: &mut Sim, r: &mut Running) -> Result<(), String> {
    // A person the world did not hold, named by the brain, has come up to the robot.
    super::strangers::welcome(sim, &r.request);
    if let Some(planned) = super::gpsr::plan(sim, r) {
        return planned;
    }
    let call = r.request.call.clone();
    let arity = super::schedule::signature(&call.name)
        .ok_or_else(|| format!("this robot cannot '{}'", call.name))?
        .len();
    if call.args.len() != arity {
        return Err(format!(
            "{} takes {arity} argument(s), not {}",
            call.name,
            call.args.len()
        ));
    }
    let arg = |i: usize| call.args[i].clone();
    match call.name.as_str() {
        "moveto" => {
            sim.walk_off();
            let request = r.request.clone();
            plan_moveto(sim, r, &request, &arg(0))
        }
        "askorder" => plan_askorder(sim, r, &arg(0)),
        "askobjloc" => plan_askobjloc(sim, r, &arg(0), &arg(1)),
        "detplane" | "setlifterheight" => plan_plane(sim, r, &call.name, arg(0)),
        "checkdistance" => {
            let f = at_furniture(sim)?;
            lifter_on(sim, &f)?;
            thing_kind(&r.request, &arg(0), &sim.home)
                .ok_or_else(|| format!("which thing is '{}'? the request names no kind", arg(0)))?;
            r.duration = 2.0;
            r.sweep = true;
            r.finish = Finish::Done(Deed::Check);
            Ok(())
        }
        "adjustpose" | "adjustgotopose" => plan_adjust(sim, r, &call.name),
        "fetch" => {
            let f = at_furniture(sim)?;
            plan_fetch(sim, r, &f)
        }
        "liftup" => {
            if sim.world.robot.holding.is_none() {
                sim.world.robot.gripper_closed = false;
                return Err("there is nothing in the gripper to lift".into());
            }
            r.duration = 2.0;
            r.finish = Finish::Done(Deed::Lift);
            Ok(())
        }
        "stepback" => plan_stepback(sim, r),
        "putinbasket" => {
            arm_free(sim)?;
            if sim.world.robot.holding.is_none() {
                return Err("there is nothing in the gripper to put in the basket".into());
            }
            r.duration = 4.0;
            r.finish = Finish::Done(Deed::Basket { called: arg(0) });
            Ok(())
        }
        "putdown" => {
            arm_free(sim)?;
            at_furniture(sim)?;
            carried(sim, &arg(0))?;
            r.duration = 5.0;
            r.finish = Finish::Done(Deed::PutDown { called: arg(0) });
            Ok(())
        }
        "handover" => plan_handover(sim, r, arg(0), &arg(1)),
        other => Err(format!("this robot cannot '{other}'")),
    }
}

/// `askorder`: the robot asks the person in front of it what it can do for them.
fn plan_askorder(sim: &mut Sim, r: &mut Running, person: &str) -> Result<(), String> {
    let name = person_here(sim, person)?;
    let text = r
        .request
        .say
        .clone()
        .unwrap_or_else(|| format!("What can I do for you, {name}?"));
    sim.say(text, Some(person.to_string()));
    r.duration = 3.0;
    r.finish = Finish::Done(Deed::Spoken);
    Ok(())
}

/// `askobjloc`: the robot asks a person where a thing is; a simulated person who
/// answers is heard at the end of the question.
fn plan_askobjloc(sim: &mut Sim, r: &mut Running, thing: &str, person: &str) -> Result<(), String> {
    let name = person_here(sim, person)?;
    let kind = thing_kind(&r.request, thing, &sim.home).ok_or_else(|| {
        format!("which thing is '{thing}'? the request names no kind the robot knows")
    })?;
    let kind_name = sim
        .home
        .kind(&kind)
        .map_or(kind.clone(), |k| first(&k.names, &k.id));
    let question = r
        .request
        .say
        .clone()
        .unwrap_or_else(|| format!("{name}, where is the {kind_name}?"));
    r.duration = 2.0 + 0.05 * question.len() as f64;
    sim.say(question, Some(person.to_string()));
    if let Some(text) = sim.answer(&kind, person) {
        r.events.push((
            r.duration,
            Mid::Heard(Heard {
                speaker: Some(person.to_string()),
                text,
            }),
        ));
        r.duration += 2.0;
    }
    r.finish = Finish::Done(Deed::Spoken);
    Ok(())
}

/// `detplane` (at the furniture the plane belongs to) and `setlifterheight` (as long
/// as the lifter takes to get there).
fn plan_plane(sim: &mut Sim, r: &mut Running, name: &str, plane: String) -> Result<(), String> {
    let body = sim.body;
    let (f, h) = sim
        .home
        .planes()
        .find(|(p, _, _)| *p == plane)
        .map(|(_, f, h)| (f.clone(), h))
        .ok_or_else(|| format!("there is no plane '{plane}' in this home"))?;
    if name == "detplane" {
        if sim.world.robot.place != f.id {
            return Err(format!(
                "the robot is not at the {}, where {plane} is",
                first(&f.names, &f.id)
            ));
        }
        r.duration = 2.0;
        r.sweep = true;
        r.finish = Finish::Done(Deed::Plane);
    } else {
        let now = sim.lifter_height().unwrap_or(body.gripper_rest_height);
        r.duration = 0.5 + (h - now).abs() / body.lifter_speed;
        r.finish = Finish::Done(Deed::Lifter { plane });
    }
    Ok(())
}

/// `adjustpose` (closer, on the side the robot is on) and `adjustgotopose` (closer,
/// on the other side, driving around the furniture).
fn plan_adjust(sim: &mut Sim, r: &mut Running, name: &str) -> Result<(), String> {
    let body = sim.body;
    let f = at_furniture(sim)?;
    let i = find_target(sim, &r.request, &f)?;
    let Whereabouts::On { offset, .. } = sim.world.objects[i].location.clone() else {
        return Err("the thing is not on the furniture".into());
    };
    let here = sim
        .world
        .robot
        .side
        .unwrap_or_else(|| geometry::nearer_side(&f, &point2(&sim.base())));
    let side = if name == "adjustpose" {
        here
    } else {
        here.other()
    };
    let goal = geometry::standing_pose(
        &f,
        side,
        geometry::lateral_for(&f, &offset),
        body.standoff_close,
    );
    r.path = if side == here {
        vec![sim.base(), goal]
    } else {
        around(&f, &sim.base(), here, &goal, &offset, &body)
    };
    r.drive_from = 0.5;
    r.drive_time = geometry::drive_time(&body, &r.path);
    r.duration = r.drive_time + 1.0;
    r.finish = Finish::Done(Deed::Adjust {
        object: sim.world.objects[i].id.clone(),
        side,
    });
    Ok(())
}

/// `stepback`: the base backs off, once what the gripper holds is off the plane.
fn plan_stepback(sim: &mut Sim, r: &mut Running) -> Result<(), String> {
    let body = sim.body;
    if let Some(held) = &sim.world.robot.holding
        && !sim.world.robot.lifted
    {
        return Err(format!(
            "the {} is still on the plane: lift it first",
            kind_of(sim, held)
        ));
    }
    let base = sim.base();
    let back = base * Isometry2::new(Vector2::new(-body.step_back, 0.0), 0.0);
    r.path = vec![base, back];
    r.drive_time = geometry::drive_time(&body, &r.path);
    r.duration = r.drive_time + 0.5;
    r.finish = Finish::Done(Deed::StepBack);
    Ok(())
}

/// `handover`: a thing carried, to the person in front of the robot.
fn plan_handover(
    sim: &mut Sim,
    r: &mut Running,
    called: String,
    person: &str,
) -> Result<(), String> {
    arm_free(sim)?;
    let i = sim.in_front(&r.request, person)?;
    carried(sim, &called)?;
    r.duration = 4.0;
    r.finish = Finish::Done(Deed::Handover {
        called,
        person: sim.world.people[i].id.clone(),
        wanted: r.request.target.as_ref().map(|t| t.kind.clone()),
    });
    Ok(())
}

fn plan_moveto(
    sim: &mut Sim,
    r: &mut Running,
    request: &ActionRequest,
    place: &str,
) -> Result<(), String> {
    let body = sim.body;
    if let Some(held) = &sim.world.robot.holding {
        return Err(format!(
            "the gripper holds the {}: put it in the basket before driving",
            kind_of(sim, held)
        ));
    }
    let from = sim.base();
    // A placement or a place to go: the robot stands at its nearer side.
    let facing = sim
        .resolve(request, place)
        .filter(|_| sim.home.location(place).is_none() && sim.home.room(place).is_none())
        .map(|i| sim.world.people[i].id.clone());
    let (goal, side) = if let Some(f) = sim.home.location(place).cloned() {
        let side = match sim.armed.stand.iter().position(|(at, _, _)| at == place) {
            Some(i) => {
                let (_, side, once) = sim.armed.stand[i].clone();
                if once {
                    sim.armed.stand.remove(i);
                }
                side
            }
            None => geometry::nearer_side(&f, &point2(&from)),
        };
        (
            geometry::standing_pose(&f, side, 0.0, body.standoff),
            Some(side),
        )
    } else if let Some(p) = sim.person_pose(request, place) {
        (geometry::facing_person(&p, body.person_distance), None)
    } else if let Some(room) = sim.home.room(place) {
        let centre = Vector2::new(
            (room.min.x + room.max.x) / 2.0,
            (room.min.y + room.max.y) / 2.0,
        );
        (Isometry2::new(centre, from.rotation.angle()), None)
    } else {
        return Err(format!("there is no place '{place}' in this home"));
    };
    r.finish = Finish::Done(Deed::Arrive {
        place: place.to_string(),
        side,
        facing: facing.clone(),
    });
    if sim.world.robot.place == place
        && sim.world.robot.side == side
        && sim.world.robot.facing == facing
    {
        r.duration = 0.5;
        return Ok(());
    }
    r.path = vec![from, goal];
    r.drive_from = 0.5;
    r.drive_time = geometry::drive_time(&body, &r.path);
    r.duration = r.drive_time + 1.0;
    let basket = !sim.world.robot.basket.is_empty();
    if basket {
        let scheduled = sim.armed.slip.take();
        sim.laden_drives += 1;
        let forced = sim.laden_drives <= sim.rates.first_slips;
        let slips = match scheduled {
            Some(kind) => Some(kind),
            None if sim.chance_fault(sim.rates.slip) || forced => Some(None),
            None => None,
        };
        if let Some(kind) = slips {
            r.events
                .push((r.drive_from + r.drive_time * 0.5, Mid::Slip(kind)));
        }
    }
    Ok(())
}

fn plan_fetch(sim: &mut Sim, r: &mut Running, f: &Location) -> Result<(), String> {
    arm_free(sim)?;
    if sim.world.robot.holding.is_some() {
        return Err("the gripper already holds something".into());
    }
    lifter_on(sim, f)?;
    let i = find_target(sim, &r.request, f)?;
    let object = sim.world.objects[i].clone();
    let kind = object.kind.clone();
    let d = sim.object_point(&object).map_or(f64::INFINITY, |p| {
        geometry::planar(&p, &sim.gripper_point())
    });
    if d > sim.body.reach {
        return Err(format!(
            "the {} is out of reach ({d:.2} m from the gripper)",
            seen_name(sim, &kind)
        ));
    }
    r.duration = 6.0;
    sim.fetches += 1;
    let forced = sim.fetches <= sim.rates.first_hits;
    let hit = match sim.armed.hit.take() {
        Some(h) => Some(h),
        None if sim.chance_fault(sim.rates.hit) || forced => Some((None, sim.rates.hit_sticks)),
        None => None,
    };
    if let Some((reason, stuck)) = hit {
        r.duration = 3.5;
        r.finish = Finish::Hit {
            reason: reason
                .unwrap_or_else(|| "the gripper hit the can and stuck in its trajectory".into()),
            stuck,
        };
        return Ok(());
    }
    let grasp = match sim.armed.grasp.take() {
        Some(g) => Some(g),
        None if sim.chance_fault(sim.rates.grasp_fail)
            || sim.fetches <= sim.rates.first_grasps_fail =>
        {
            Some((Report::Failed, None))
        }
        None => None,
    };
    r.finish = Finish::Done(Deed::Fetch {
        object: object.id,
        grasp,
    });
    Ok(())
}
