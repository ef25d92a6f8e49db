//! Talking with people: `meet` (the robot calls a name at a site and the person of
//! that name answers), `askname` (the person in front gives their name, or will not),
//! the telling actions (`greet`, `say`, `tellinfo`, `tellcount`, `tellpeoplecount`,
//! `tellextreme`: the robot says the request's sentence to the person in front, and
//! the record keeps what it reported), and `answerquestion` (the person asks one of
//! the simulator's questions, `bridge/data/questions.json`, and waits for the robot to
//! say an answer to them, which the record judges by its keyword), and `askhelp` (the
//! person in front frees the robot's stuck arm).

use super::crowd::at_site;
use super::engine::{Finish, Running, Sim};
use super::faults::PeopleFault;
use super::gpsr::Deed;
use super::world::{Meeting as Met, Question, Told, Whereabouts};
use rand::Rng;
use serde::Deserialize;
use steward_core::robot::{ActionRequest, Heard, Outcome};

/// The simulator's questions, built in.
const QUESTIONS: &str = include_str!("../../data/questions.json");

/// When the person asks, from the action's start.
const ASK_AT: f64 = 2.0;
/// How long a person waits for an answer after asking (simulated seconds).
pub(super) const ANSWER_WAIT: f64 = 30.0;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Questions {
    pub version: u32,
    #[serde(default)]
    pub about: Vec<String>,
    pub questions: Vec<Asked>,
}

/// A question, and a word a right answer contains.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Asked {
    pub question: String,
    pub keyword: String,
}

/// The simulator's questions (`bridge/data/questions.json`, read in a test).
pub fn questions() -> Vec<Asked> {
    serde_json::from_str::<Questions>(QUESTIONS)
        .map(|q| q.questions)
        .unwrap_or_default()
}

/// A question being asked: by whom, and the answer the robot gave since.
pub(super) struct Asking {
    pub called: String,
    pub asked: Asked,
    /// When the question was heard: what the robot says before is not its answer.
    pub from: f64,
    pub answer: Option<String>,
}

/// Who answered to what, for the deed at the end.
pub(super) struct Meeting {
    person: usize,
    called: String,
    name: String,
}

pub(super) struct Telling {
    person: usize,
    sentence: String,
}

/// `meet(P)`: at a site, the robot calls P's name; P, if there, answers and the robot
/// goes up to them.
pub(super) fn meet(sim: &mut Sim, r: &mut Running, called: &str) -> Result<(), String> {
    let site = sim.world.robot.place.clone();
    if sim.home.room(&site).is_none() && sim.home.location(&site).is_none() {
        return Err(format!(
            "the robot is at {site}, not at a site to call a name"
        ));
    }
    let name = sim
        .home
        .person(called)
        .and_then(|p| p.names.first().cloned())
        .unwrap_or_else(|| called.to_string());
    let home = &sim.home;
    let there = sim.world.people.iter().position(|p| {
        (p.id == called
            || p.name
                .as_deref()
                .is_some_and(|n| n.eq_ignore_ascii_case(&name)))
            && at_site(home, &p.pose, &site)
    });
    sim.say(format!("{name}, are you here?"), None);
    let answers = there.filter(|_| !sim.people_fault(PeopleFault::NoAnswer));
    let Some(i) = answers else {
        r.duration = 4.0;
        r.finish = Finish::Fail(format!("nobody answered to {called} here"));
        return Ok(());
    };
    super::walk::go_to_person(sim, r, i, 2.0);
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Met(Meeting {
        person: i,
        called: called.to_string(),
        name: called.to_string(),
    })));
    Ok(())
}

/// `askname(P)`: in front of P, the robot asks their name.
pub(super) fn askname(sim: &mut Sim, r: &mut Running, called: &str) -> Result<(), String> {
    let i = sim.in_front(&r.request, called)?;
    let text = r
        .request
        .say
        .clone()
        .unwrap_or_else(|| "What is your name?".into());
    sim.say(text, Some(called.to_string()));
    r.duration = 3.0;
    if sim.people_fault(PeopleFault::RefuseName) {
        r.finish = Finish::Fail("they would not tell me their name".into());
        return Ok(());
    }
    let own = given_name(sim, i);
    let name = if sim.people_fault(PeopleFault::WrongName) {
        wrong_name(sim, &own)
    } else {
        own
    };
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Met(Meeting {
        person: i,
        called: called.to_string(),
        name,
    })));
    Ok(())
}

/// The name person `i` gives: a guest's own, or a person of the arena's first name.
fn given_name(sim: &Sim, i: usize) -> String {
    let p = &sim.world.people[i];
    p.name.clone().unwrap_or_else(|| p.id.clone())
}

/// A name the robot mishears: another person's of the arena or of the world.
fn wrong_name(sim: &mut Sim, own: &str) -> String {
    let mut names: Vec<String> = sim
        .home
        .people
        .iter()
        .filter_map(|p| p.names.first().cloned())
        .chain(sim.world.people.iter().filter_map(|p| p.name.clone()))
        .filter(|n| !n.eq_ignore_ascii_case(own))
        .collect();
    names.sort();
    names.dedup();
    if names.is_empty() {
        return own.to_string();
    }
    names[sim.rng_people.random_range(0..names.len())].clone()
}

/// A telling action: the request's sentence, said to the person in front.
pub(super) fn tell(sim: &mut Sim, r: &mut Running, called: &str) -> Result<(), String> {
    let i = sim.in_front(&r.request, called)?;
    let sentence = r
        .request
        .say
        .clone()
        .unwrap_or_else(|| match r.request.call.name.as_str() {
            "greet" => "Hello, I am steward.".to_string(),
            _ => r.request.report.clone().unwrap_or_default(),
        });
    sim.say(sentence.clone(), Some(called.to_string()));
    r.duration = 2.0 + 0.05 * sentence.len() as f64;
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Told(Telling {
        person: i,
        sentence,
    })));
    Ok(())
}

/// `answerquestion(P)`: P asks a question and waits for the robot's answer.
pub(super) fn question(sim: &mut Sim, r: &mut Running, called: &str) -> Result<(), String> {
    let i = sim.in_front(&r.request, called)?;
    if let Some(text) = r.request.say.clone() {
        sim.say(text, Some(called.to_string()));
    }
    let all = questions();
    if all.is_empty() {
        return Err("the simulator has no questions to ask".into());
    }
    let asked = all[sim.rng_people.random_range(0..all.len())].clone();
    r.events.push((
        ASK_AT,
        super::engine::Mid::Heard(Heard {
            speaker: Some(called.to_string()),
            text: asked.question.clone(),
        }),
    ));
    sim.asking = Some(Asking {
        called: called.to_string(),
        asked,
        from: sim.world.time + ASK_AT,
        answer: None,
    });
    r.duration = ASK_AT + ANSWER_WAIT;
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Answer {
        person: i,
        called: called.to_string(),
    }));
    Ok(())
}

impl Sim {
    /// Something the robot said: the answer to the question being asked, if it is said
    /// to the person who asked, after they asked.
    pub(super) fn heard_by_asker(&mut self, text: &str, to: Option<&str>) {
        let time = self.world.time;
        if let Some(a) = &mut self.asking
            && a.answer.is_none()
            && time + 1e-9 >= a.from
            && to.is_none_or(|t| t == a.called)
        {
            a.answer = Some(text.to_string());
        }
    }

    /// An answer given ends the wait at once.
    pub(super) fn answer_came(&self, r: &mut Running) {
        if r.request.call.name == "answerquestion"
            && self.asking.as_ref().is_some_and(|a| a.answer.is_some())
        {
            r.duration = r.duration.min(r.elapsed);
        }
    }
}

pub(super) fn met(sim: &mut Sim, m: Meeting) -> Outcome {
    let id = sim.world.people[m.person].id.clone();
    let track = sim.track_of(&id);
    let robot = &mut sim.world.robot;
    robot.place = m.called.clone();
    robot.facing = Some(id.clone());
    let record = &mut sim.world.record;
    record.faced.push(id.clone());
    record.met.push(Met {
        person: id,
        called: m.called,
        name: m.name.clone(),
    });
    sim.met = Some(steward_core::robot::Met {
        track,
        person: m.name,
    });
    Outcome::Succeeded
}

/// How long a person takes to free a stuck arm, in seconds.
const FREEING: f64 = 20.0;

/// How fast a person walks to fetch what fell out of the basket, in metres a second.
const FETCHING: f64 = 1.0;

/// `askhelp(P)`: the robot asks the person in front to free its stuck arm, or to put
/// back into the basket what fell out of it, and they do: freeing the arm takes a
/// while, fetching a fallen thing as long as walking there and back. With the arm free
/// and nothing fallen there is nothing to do, and the person says so.
pub(super) fn help(sim: &mut Sim, r: &mut Running, called: &str) -> Result<(), String> {
    let i = sim.in_front(&r.request, called)?;
    if let Some(text) = r.request.say.clone() {
        sim.say(text, Some(called.to_string()));
    }
    if !sim.world.robot.arm_stuck && sim.world.robot.fallen.is_empty() {
        return Err("the arm is not stuck and nothing fell out of the basket".into());
    }
    let here = super::locate::point2(&sim.base());
    let walk: f64 = sim
        .world
        .robot
        .fallen
        .iter()
        .filter_map(|id| sim.world.objects.iter().find(|o| &o.id == id))
        .filter_map(|o| sim.object_point(o))
        .map(|p| 2.0 * (nalgebra::Point2::new(p.x, p.y) - here).norm() / FETCHING)
        .sum();
    let freeing = if sim.world.robot.arm_stuck {
        FREEING
    } else {
        0.0
    };
    r.duration = (freeing + walk).max(2.0);
    r.finish = Finish::Done(super::actions::Deed::Gpsr(Deed::Helped { person: i }));
    Ok(())
}

/// The arm, freed, and what fell, back in the basket; the record keeps who helped (the
/// rules' human assistance), once for each time they did something.
pub(super) fn helped(sim: &mut Sim, person: usize) -> Outcome {
    let fallen = std::mem::take(&mut sim.world.robot.fallen);
    let helped = sim.world.robot.arm_stuck || !fallen.is_empty();
    sim.world.robot.arm_stuck = false;
    for id in fallen {
        if let Some(o) = sim.object_index(&id)
            && matches!(sim.world.objects[o].location, Whereabouts::Floor { .. })
        {
            sim.world.objects[o].location = Whereabouts::Basket;
            sim.world.robot.basket.push(id);
        }
    }
    if helped {
        sim.world
            .record
            .assists
            .push(sim.world.people[person].id.clone());
    }
    Outcome::Succeeded
}

pub(super) fn told(sim: &mut Sim, request: &ActionRequest, t: Telling) -> Outcome {
    let call = &request.call;
    sim.world.record.told.push(Told {
        person: sim.world.people[t.person].id.clone(),
        called: call.args.first().cloned().unwrap_or_default(),
        action: call.name.clone(),
        args: call.args.clone(),
        sentence: t.sentence,
        report: request.report.clone(),
    });
    Outcome::Succeeded
}

pub(super) fn answered(sim: &mut Sim, person: usize, called: &str) -> Outcome {
    let Some(a) = sim.asking.take() else {
        return Outcome::Failed {
            reason: format!("{called} asked nothing"),
        };
    };
    let right = a
        .answer
        .as_deref()
        .is_some_and(|t| t.to_lowercase().contains(&a.asked.keyword.to_lowercase()));
    let given = a.answer.is_some();
    sim.world.record.questions.push(Question {
        person: sim.world.people[person].id.clone(),
        question: a.asked.question,
        answer: a.answer,
        right,
    });
    if given {
        Outcome::Succeeded
    } else {
        Outcome::Failed {
            reason: format!("{called} got no answer"),
        }
    }
}
