//! The GPSR domain's actions on the simulated robot (`reasoner/domains/gpsr.bc`):
//! looking at people and surveying a placement ([`super::look`]), meeting, asking
//! names, telling and answering ([`super::talk`]), following and guiding
//! ([`super::walk`]). Each plans like a serve-drink action (checks, a duration, a path)
//! and ends with a [`Deed`] that changes the world and adds to its record.

use super::engine::{Running, Sim};
use steward_core::robot::{ActionRequest, Outcome};

/// The GPSR actions and their arities.
pub const ACTIONS: &[(&str, usize)] = &[
    ("lookforpeople", 1),
    ("survey", 1),
    ("meet", 1),
    ("askname", 1),
    ("greet", 1),
    ("say", 2),
    ("answerquestion", 1),
    ("tellinfo", 3),
    ("tellcount", 3),
    ("tellpeoplecount", 3),
    ("tellextreme", 4),
    ("follow", 2),
    ("guide", 2),
    ("askhelp", 1),
];

/// What a GPSR action does at its end.
pub(super) enum Deed {
    /// A look at the people of a site: the final percept shows them.
    Looked { site: String },
    /// A look at every thing on a placement: the final percept shows them.
    Surveyed { furniture: String },
    /// A person answered to a name or gave theirs.
    Met(super::talk::Meeting),
    /// Something said to the person in front of the robot.
    Told(super::talk::Telling),
    /// The question asked: answered or not by now.
    Answer { person: usize, called: String },
    /// A walk with a person, as it went.
    Walk(super::walk::Walking),
    /// A person asked to free the stuck arm (`askhelp`).
    Helped { person: usize },
}

/// Plans a GPSR action; `None` for an action of another domain.
pub(super) fn plan(sim: &mut Sim, r: &mut Running) -> Option<Result<(), String>> {
    let call = r.request.call.clone();
    let arity = ACTIONS.iter().find(|(n, _)| *n == call.name)?.1;
    if call.args.len() != arity {
        return Some(Err(format!(
            "{} takes {arity} argument(s), not {}",
            call.name,
            call.args.len()
        )));
    }
    let arg = |i: usize| call.args[i].clone();
    Some(match call.name.as_str() {
        "lookforpeople" => super::look::people(sim, r, &arg(0)),
        "survey" => super::look::survey(sim, r, &arg(0)),
        "meet" => super::talk::meet(sim, r, &arg(0)),
        "askname" => super::talk::askname(sim, r, &arg(0)),
        "answerquestion" => super::talk::question(sim, r, &arg(0)),
        "follow" => super::walk::follow(sim, r, &arg(0), &arg(1)),
        "guide" => super::walk::guide(sim, r, &arg(0), &arg(1)),
        "askhelp" => super::talk::help(sim, r, &arg(0)),
        _ => super::talk::tell(sim, r, &arg(0)),
    })
}

/// Applies a GPSR deed; the outcome.
pub(super) fn finish(sim: &mut Sim, request: &ActionRequest, deed: Deed) -> Outcome {
    match deed {
        Deed::Looked { site } => {
            sim.world.record.looked.push(site.clone());
            sim.looking = Some(Looking::People(site));
            Outcome::Succeeded
        }
        Deed::Surveyed { furniture } => {
            sim.world.record.looked.push(furniture.clone());
            sim.looking = Some(Looking::Things(furniture));
            Outcome::Succeeded
        }
        Deed::Met(m) => super::talk::met(sim, m),
        Deed::Told(t) => super::talk::told(sim, request, t),
        Deed::Answer { person, called } => super::talk::answered(sim, person, &called),
        Deed::Walk(w) => super::walk::walked(sim, w),
        Deed::Helped { person } => super::talk::helped(sim, person),
    }
}

/// What the final percept of a look shows, besides what the camera sees ahead.
pub(super) enum Looking {
    People(String),
    Things(String),
}

impl Sim {
    /// Puts what a look took in into the action's final percept.
    pub(super) fn looked_into(&mut self, percept: &mut steward_core::robot::Percept) {
        match self.looking.take() {
            Some(Looking::People(site)) => percept.people = self.people_at(&site, &percept.camera),
            Some(Looking::Things(f)) => {
                percept.objects = super::look::things_on(self, &f, &percept.camera)
            }
            None => {}
        }
    }
}
