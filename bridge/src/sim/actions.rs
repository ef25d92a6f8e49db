//! The actions of the serve-drink domain on the simulated robot: what each checks
//! before it starts (the physical preconditions, with the robot's reason when they do
//! not hold), how long it takes, how the base moves, and what it changes at its end.

use super::engine::{Finish, Mid, Running, Sim};
use super::geometry::{self, Body};
use super::schedule::Report;
use super::script::thing_kind;
use super::world::{Delivery, Location, Side};
use nalgebra::{Isometry2, Point2 as P2, Vector2};
use steward_reasoner::home::{Furniture, Point2};
use steward_reasoner::robot::{ActionRequest, Heard, Outcome, Percept};

/// What a started action does at its end.
pub(super) enum Deed {
    Arrive {
        place: String,
        side: Option<Side>,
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
    };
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
    let body = sim.body;
    match call.name.as_str() {
        "moveto" => plan_moveto(sim, r, &arg(0)),
        "askorder" => {
            let person = person_here(sim, &arg(0))?;
            let text = r
                .request
                .say
                .clone()
                .unwrap_or_else(|| format!("What can I do for you, {person}?"));
            sim.say(text, Some(arg(0)));
            r.duration = 3.0;
            r.finish = Finish::Done(Deed::Spoken);
            Ok(())
        }
        "askobjloc" => {
            let person = person_here(sim, &arg(1))?;
            let kind = thing_kind(&r.request, &arg(0), &sim.home).ok_or_else(|| {
                format!(
                    "which thing is '{}'? the request names no kind the robot knows",
                    arg(0)
                )
            })?;
            let kind_name = sim
                .home
                .kind(&kind)
                .map_or(kind.clone(), |k| k.names[0].clone());
            let question = r
                .request
                .say
                .clone()
                .unwrap_or_else(|| format!("{person}, where is the {kind_name}?"));
            r.duration = 2.0 + 0.05 * question.len() as f64;
            sim.say(question, Some(arg(1)));
            if let Some(text) = sim.answer(&kind, &arg(1)) {
                r.events.push((
                    r.duration,
                    Mid::Heard(Heard {
                        speaker: Some(arg(1)),
                        text,
                    }),
                ));
                r.duration += 2.0;
            }
            r.finish = Finish::Done(Deed::Spoken);
            Ok(())
        }
        "detplane" | "setlifterheight" => {
            let plane = arg(0);
            let (f, h) = sim
                .home
                .planes()
                .find(|(p, _, _)| *p == plane)
                .map(|(_, f, h)| (f.clone(), h))
                .ok_or_else(|| format!("there is no plane '{plane}' in this home"))?;
            if call.name == "detplane" {
                if sim.world.robot.place != f.id {
                    return Err(format!(
                        "the robot is not at the {}, where {plane} is",
                        f.names[0]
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
        "adjustpose" | "adjustgotopose" => {
            let f = at_furniture(sim)?;
            let i = find_target(sim, &r.request, &f)?;
            let Location::On { offset, .. } = sim.world.objects[i].location.clone() else {
                return Err("the thing is not on the furniture".into());
            };
            let here = sim
                .world
                .robot
                .side
                .unwrap_or_else(|| geometry::nearer_side(&f, &point2(&sim.base())));
            let side = if call.name == "adjustpose" {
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
        "stepback" => {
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
        "handover" => {
            arm_free(sim)?;
            person_here(sim, &arg(1))?;
            carried(sim, &arg(0))?;
            r.duration = 4.0;
            r.finish = Finish::Done(Deed::Handover {
                called: arg(0),
                person: arg(1),
                wanted: r.request.target.as_ref().map(|t| t.kind.clone()),
            });
            Ok(())
        }
        other => Err(format!("this robot cannot '{other}'")),
    }
}

fn plan_moveto(sim: &mut Sim, r: &mut Running, place: &str) -> Result<(), String> {
    let body = sim.body;
    if let Some(held) = &sim.world.robot.holding {
        return Err(format!(
            "the gripper holds the {}: put it in the basket before driving",
            kind_of(sim, held)
        ));
    }
    let from = sim.base();
    let (goal, side) = if let Some(f) = sim.home.furniture(place).cloned() {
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
    } else if let Some(p) = sim.home.person(place) {
        (geometry::facing_person(p, body.person_distance), None)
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
    });
    if sim.world.robot.place == place && sim.world.robot.side == side {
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
        let slips = match scheduled {
            Some(kind) => Some(kind),
            None if sim.chance_fault(sim.rates.slip) => Some(None),
            None => None,
        };
        if let Some(kind) = slips {
            r.events
                .push((r.drive_from + r.drive_time * 0.5, Mid::Slip(kind)));
        }
    }
    Ok(())
}

fn plan_fetch(sim: &mut Sim, r: &mut Running, f: &Furniture) -> Result<(), String> {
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
    let hit = match sim.armed.hit.take() {
        Some(h) => Some(h),
        None if sim.chance_fault(sim.rates.hit) => Some((None, sim.rates.hit_sticks)),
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
        None if sim.chance_fault(sim.rates.grasp_fail) => Some((Report::Failed, None)),
        None => None,
    };
    r.finish = Finish::Done(Deed::Fetch {
        object: object.id,
        grasp,
    });
    Ok(())
}

/// Applies a finished action's deed; the outcome, unless something changed meanwhile.
pub(super) fn finish(sim: &mut Sim, request: &ActionRequest, deed: Deed) -> Outcome {
    let robot = &mut sim.world.robot;
    match deed {
        Deed::Arrive { place, side } => {
            robot.place = place;
            robot.side = side;
            robot.arm_extended = false;
            robot.stepped_back = false;
            robot.lifted = false;
        }
        Deed::Plane | Deed::Spoken | Deed::Check => {}
        Deed::Lifter { plane } => robot.lifter = Some(plane),
        Deed::Adjust { object, side } => {
            robot.side = Some(side);
            robot.arm_extended = true;
            robot.stepped_back = false;
            let Some(i) = sim.object_index(&object) else {
                return Outcome::Failed {
                    reason: "the thing is gone".into(),
                };
            };
            let o = sim.world.objects[i].clone();
            let d = sim.object_point(&o).map_or(f64::INFINITY, |p| {
                geometry::planar(&p, &sim.gripper_point())
            });
            if d > sim.body.reach {
                let name = seen_name(sim, &o.kind);
                return Outcome::Failed {
                    reason: format!(
                        "the {name} is still {d:.2} m from the gripper: reach it from the other side"
                    ),
                };
            }
        }
        Deed::Fetch { object, grasp } => {
            let Some(i) = sim.object_index(&object) else {
                return Outcome::Failed {
                    reason: "the thing is gone".into(),
                };
            };
            let o = sim.world.objects[i].clone();
            let near = sim
                .object_point(&o)
                .map(|p| geometry::planar(&p, &sim.gripper_point()));
            if !matches!(o.location, Location::On { .. }) || near.is_none_or(|d| d > sim.body.reach)
            {
                sim.world.robot.gripper_closed = true;
                return Outcome::Failed {
                    reason: format!(
                        "the {} was no longer there; the gripper closed on nothing",
                        seen_name(sim, &o.kind)
                    ),
                };
            }
            match grasp {
                Some((Report::Failed, reason)) => {
                    sim.world.robot.gripper_closed = false;
                    return Outcome::Failed {
                        reason: reason.unwrap_or_else(|| "the gripper closed on nothing".into()),
                    };
                }
                // The controller believes it grasped; only the pressure says otherwise.
                Some((Report::Succeeded, _)) => sim.world.robot.gripper_closed = true,
                None => {
                    let called = request.call.args.first().cloned();
                    let o = &mut sim.world.objects[i];
                    o.location = Location::Gripper;
                    o.called = called;
                    sim.world.robot.holding = Some(object);
                    sim.world.robot.gripper_closed = true;
                }
            }
        }
        Deed::Lift => robot.lifted = true,
        Deed::StepBack => {
            robot.stepped_back = true;
            robot.arm_extended = false;
        }
        Deed::Basket { called } => {
            let Some(id) = robot.holding.take() else {
                return Outcome::Failed {
                    reason: "there is nothing in the gripper".into(),
                };
            };
            robot.basket.push(id.clone());
            robot.gripper_closed = false;
            robot.lifted = false;
            if let Some(i) = sim.object_index(&id) {
                sim.world.objects[i].location = Location::Basket;
                sim.world.objects[i].called = Some(called);
            }
        }
        Deed::PutDown { called } => {
            let Ok(i) = carried(sim, &called) else {
                return Outcome::Failed {
                    reason: format!("{called} is no longer in the basket"),
                };
            };
            let Some(f) = sim.at_furniture() else {
                return Outcome::Failed {
                    reason: "the robot is not at any furniture".into(),
                };
            };
            let id = sim.world.objects[i].id.clone();
            sim.world.robot.basket.retain(|b| *b != id);
            if sim.world.robot.holding.as_deref() == Some(id.as_str()) {
                sim.world.robot.holding = None;
                sim.world.robot.gripper_closed = false;
            }
            let g = sim.gripper_point();
            let local = geometry::in_furniture(&f, &P2::new(g.x, g.y));
            let (hx, hy) = (
                (f.size.x / 2.0 - 0.05).max(0.0),
                (f.size.y / 2.0 - 0.05).max(0.0),
            );
            let offset = Point2 {
                x: local.x.clamp(-hx, hx),
                y: local.y.clamp(-hy, hy),
            };
            sim.place_object(i, &f.id, Some(offset), None);
        }
        Deed::Handover {
            called,
            person,
            wanted,
        } => {
            let Ok(i) = carried(sim, &called) else {
                return Outcome::Failed {
                    reason: format!("{called} is no longer in the basket"),
                };
            };
            let id = sim.world.objects[i].id.clone();
            sim.world.robot.basket.retain(|b| *b != id);
            if sim.world.robot.holding.as_deref() == Some(id.as_str()) {
                sim.world.robot.holding = None;
                sim.world.robot.gripper_closed = false;
            }
            sim.world.objects[i].location = Location::Person {
                person: person.clone(),
            };
            let kind = sim.world.objects[i].kind.clone();
            sim.world.deliveries.push(Delivery {
                person,
                object: id,
                kind,
                called,
                wanted,
            });
        }
    }
    Outcome::Succeeded
}

/// The outcome in the light of the final percept: a checkdistance that does not see its
/// thing fails (its percept is the evidence).
pub(super) fn judge(
    sim: &Sim,
    request: &ActionRequest,
    outcome: Outcome,
    percept: &Percept,
) -> Outcome {
    if request.call.name != "checkdistance" || outcome != Outcome::Succeeded {
        return outcome;
    }
    let kind = thing_kind(
        request,
        request.call.args.first().map_or("", |s| s.as_str()),
        &sim.home,
    )
    .unwrap_or_default();
    if percept.objects.iter().any(|o| o.label == kind) {
        outcome
    } else {
        let name = sim
            .home
            .kind(&kind)
            .map_or(kind.clone(), |k| k.names[0].clone());
        Outcome::Failed {
            reason: format!("no {name} in view"),
        }
    }
}

/// The thing an action at furniture `f` is about: the one nearest the target's position
/// if the request gives one, else the nearest one that looks like the target's kind.
fn find_target(sim: &Sim, request: &ActionRequest, f: &Furniture) -> Result<usize, String> {
    let arg = request.call.args.first().map_or("", |s| s.as_str());
    let kind = thing_kind(request, arg, &sim.home)
        .ok_or_else(|| format!("which thing is '{arg}'? the request names no kind"))?;
    let on_here: Vec<usize> = (0..sim.world.objects.len())
        .filter(|&i| matches!(&sim.world.objects[i].location, Location::On { furniture, .. } if *furniture == f.id))
        .collect();
    let gripper = sim.gripper_point();
    let dist = |i: usize, to: &nalgebra::Point3<f64>| {
        sim.object_point(&sim.world.objects[i])
            .map_or(f64::INFINITY, |p| geometry::planar(&p, to))
    };
    let nearest = |candidates: Vec<usize>, to: &nalgebra::Point3<f64>| {
        candidates
            .into_iter()
            .min_by(|a, b| dist(*a, to).total_cmp(&dist(*b, to)))
    };
    if let Some(p) = request.target.as_ref().and_then(|t| t.position) {
        return nearest(on_here, &p)
            .filter(|&i| dist(i, &p) <= 0.2)
            .ok_or_else(|| {
                format!(
                    "there is nothing to grasp at ({:.2}, {:.2}) on the {}",
                    p.x, p.y, f.names[0]
                )
            });
    }
    let looks: Vec<usize> = on_here
        .into_iter()
        .filter(|&i| looks_like(sim, i, &kind, &f.id))
        .collect();
    nearest(looks, &gripper).ok_or_else(|| {
        format!(
            "there is no {} on the {}",
            seen_name(sim, &kind),
            f.names[0]
        )
    })
}

/// Whether thing `i` looks like `kind` to the robot, schedule misnames counted.
fn looks_like(sim: &Sim, i: usize, kind: &str, furniture: &str) -> bool {
    let o = &sim.world.objects[i];
    let label = sim
        .seeing_for(&o.kind, Some(furniture))
        .into_iter()
        .find_map(|s| match s {
            super::engine::SeeingWhat::Misname(k) => Some(k),
            _ => None,
        })
        .unwrap_or_else(|| o.kind.clone());
    label == kind
}

fn at_furniture(sim: &Sim) -> Result<Furniture, String> {
    sim.at_furniture().ok_or_else(|| {
        format!(
            "the robot is not at any furniture (it is at {})",
            sim.world.robot.place
        )
    })
}

fn lifter_on(sim: &Sim, f: &Furniture) -> Result<(), String> {
    let plane = sim.world.robot.lifter.as_deref().unwrap_or("");
    if sim
        .home
        .planes()
        .any(|(p, pf, _)| p == plane && pf.id == f.id)
    {
        Ok(())
    } else {
        Err(format!(
            "the lifter is not set to a plane of the {}: set its height first",
            f.names[0]
        ))
    }
}

fn arm_free(sim: &Sim) -> Result<(), String> {
    if sim.world.robot.arm_stuck {
        Err("the arm is stuck".into())
    } else {
        Ok(())
    }
}

/// The person `id` if the robot stands at them; their name for speech.
fn person_here(sim: &Sim, id: &str) -> Result<String, String> {
    let p = sim
        .home
        .person(id)
        .ok_or_else(|| format!("'{id}' is not a person of this home"))?;
    let near = (Vector2::new(p.pose.x, p.pose.y) - sim.base().translation.vector).norm() <= 1.5;
    if sim.world.robot.place == id && near {
        Ok(p.names[0].clone())
    } else {
        Err(format!("{} is not here", p.names[0]))
    }
}

/// The thing the reasoner calls `called`, in the basket or the gripper.
fn carried(sim: &Sim, called: &str) -> Result<usize, String> {
    let robot = &sim.world.robot;
    let found = sim.world.objects.iter().position(|o| {
        o.called.as_deref() == Some(called)
            && (robot.basket.contains(&o.id) || robot.holding.as_ref() == Some(&o.id))
    });
    match found {
        Some(i) => Ok(i),
        None if robot.basket.is_empty() && robot.holding.is_none() => {
            Err("the basket is empty".into())
        }
        None => Err(format!("{called} is not in the basket")),
    }
}

fn kind_of(sim: &Sim, id: &str) -> String {
    sim.world
        .objects
        .iter()
        .find(|o| o.id == id)
        .map_or("thing".into(), |o| seen_name(sim, &o.kind))
}

fn seen_name(sim: &Sim, kind: &str) -> String {
    sim.home
        .kind(kind)
        .map_or(kind.to_string(), |k| k.names[0].clone())
}

fn point2(i: &Isometry2<f64>) -> P2<f64> {
    P2::new(i.translation.x, i.translation.y)
}

/// The way round a piece of furniture to its other side, past the end nearer the thing.
fn around(
    f: &Furniture,
    from: &Isometry2<f64>,
    here: Side,
    goal: &Isometry2<f64>,
    offset: &Point2,
    body: &Body,
) -> Vec<Isometry2<f64>> {
    let end = if offset.x >= 0.0 { 1.0 } else { -1.0 } * (f.size.x / 2.0 + body.standoff);
    let y = |side: Side| match side {
        Side::Front => -(f.size.y / 2.0 + body.standoff),
        Side::Back => f.size.y / 2.0 + body.standoff,
    };
    let frame = geometry::iso(&f.pose);
    let corner =
        |side: Side, heading: f64| frame * Isometry2::new(Vector2::new(end, y(side)), heading);
    let a = corner(here, from.rotation.angle() - frame.rotation.angle());
    let b = corner(here.other(), goal.rotation.angle() - frame.rotation.angle());
    vec![*from, a, b, *goal]
}

impl Sim {
    /// What a person answers when asked where a thing of `kind` is; `None` with
    /// simulated answers off (a person at the keyboard answers instead).
    pub(super) fn answer(&mut self, kind: &str, person: &str) -> Option<String> {
        if !self.answers {
            return None;
        }
        let forced = self
            .armed
            .answers
            .iter()
            .position(|(p, _)| p.as_deref().is_none_or(|p| p == person))
            .map(|i| self.armed.answers.remove(i).1);
        Some(super::people::answer(self, kind, forced))
    }
}
