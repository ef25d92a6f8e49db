//! The English of the executive's notes, made in one place: what the robot says when an
//! order ends, why it replanned (for `:why` and its progress), and one plain line for
//! each action it starts. The notes are data; nothing reads these sentences back.

use steward_core::robot::ActionCall;
use steward_executive::speech::{Names, duration, sentence};
use steward_executive::{
    Abandoned, ActionEnd, ActionRole, AfterSilence, Difference, Executive, FluentRole, Replan,
    Served,
};
use steward_reasoner::asp::Term;
use steward_reasoner::state::show;

/// The home's names and the laws' roles, with which sentences are made.
pub struct English<'a> {
    pub names: Names<'a>,
    exec: &'a Executive,
}

impl<'a> English<'a> {
    pub fn of(exec: &'a Executive) -> English<'a> {
        English {
            names: Names {
                home: exec.home(),
                roles: exec.roles(),
            },
            exec,
        }
    }

    /// What the robot says when an order is served: "Here is your coke, Alice."
    pub fn served(&self, served: &Served) -> String {
        match served {
            Served::Delivered { thing, person } => self.names.delivered(thing, person),
            Served::AlreadyDone => "That is done already.".into(),
            Served::Done { text } => {
                format!("Done: {}.", text.trim_end_matches(['.', '!', '?']))
            }
        }
    }

    /// What the robot says when it gives an order up, and why.
    pub fn abandoned(&self, why: &Abandoned) -> String {
        match why {
            Abandoned::NotFound {
                kind,
                searched,
                slipped: false,
            } => self.names.not_found(kind, searched),
            Abandoned::NotFound {
                kind,
                searched,
                slipped: true,
            } => {
                let what = self.names.kind(kind);
                let places: Vec<String> = searched.iter().map(|f| self.names.place(f)).collect();
                let looked = if places.is_empty() {
                    "nobody could tell me where another is".to_string()
                } else {
                    format!("I looked {}", on_list(&places))
                };
                format!(
                    "The {what} slipped out of my basket, and I could not find another {what}: {looked}."
                )
            }
            Abandoned::NoPlan { max_steps } => {
                format!("I know no way to do that: no plan of up to {max_steps} actions does it.")
            }
            Abandoned::Timeout { budget } => format!(
                "I could not work out how to do that in {}.",
                duration(*budget)
            ),
            Abandoned::Inconsistent => {
                "What I know contradicts the laws I reason with, so I cannot plan that.".into()
            }
            Abandoned::Unsound => "I worked out a plan that would not do it, which is a fault of mine, so I will not carry it out.".into(),
            Abandoned::Internal => "I could not plan that: something went wrong inside me.".into(),
            Abandoned::TooManyReplans { attempts, last } => sentence(&format!(
                "I gave up after {attempts} attempts. The last problem: {}.",
                self.replan(last)
            )),
            Abandoned::Failed { kind, reasons } => {
                let story: Vec<String> = reasons.iter().map(|r| self.failure(r)).collect();
                let story = story.join("; then ");
                match kind {
                    Some(k) => format!("I could not bring you the {}: {story}.", self.names.kind(k)),
                    None => format!("I could not do that: {story}."),
                }
            }
            Abandoned::Cancelled { by } => {
                format!("OK, {}, I stopped that order.", self.names.person(by))
            }
            _ => "I gave that order up.".into(),
        }
    }

    /// Why the robot planned again, in plain words: "Alice said the coke is on the side
    /// table, where I had not assumed it".
    pub fn replan(&self, why: &Replan) -> String {
        match why {
            Replan::Discrepancy {
                answer_of: Some(p),
                differs,
            } => format!(
                "{}'s answer is not what I had assumed: {}",
                self.names.person(p),
                self.differences(differs)
            ),
            Replan::Discrepancy { differs, .. } => {
                format!(
                    "things are not as I had assumed: {}",
                    self.differences(differs)
                )
            }
            Replan::Failed { action, reason } => {
                let reason = steward_core::text::shown(reason);
                format!("{} did not work: {reason}", self.doing(action))
            }
            Replan::FailedAgain(first) => format!("{}, again", self.replan(first)),
            Replan::PlanBroken { seen } if seen.is_empty() => {
                "what I saw means my plan cannot work".into()
            }
            Replan::PlanBroken { seen } => {
                format!("I saw that {}, so my plan cannot work now", seen.join("; "))
            }
            Replan::Shorter => "I saw a shorter way".into(),
            Replan::NoAnswer { action, waited } => format!(
                "the robot gave no answer to {} in {}",
                self.doing(action),
                duration(*waited)
            ),
            Replan::AnswerContradicts { person } => format!(
                "{}'s answer contradicts what I know",
                self.names.person(person)
            ),
            Replan::Stopped { by } => format!("{} told me to stop", self.names.person(by)),
            Replan::Unanswered { person } => {
                format!("{} did not answer my question", self.names.person(person))
            }
            Replan::RobotBack { percept: true } => {
                "the robot came back, and I plan again from where it is".into()
            }
            Replan::RobotBack { percept: false } => {
                "the robot came back, and I plan again from what I know".into()
            }
            _ => "something changed".into(),
        }
    }

    /// The differences, joined: "the coke is on the side table (I had assumed it is not)".
    fn differences(&self, differs: &[Difference]) -> String {
        let each: Vec<String> = differs
            .iter()
            .map(|d| {
                format!(
                    "{} (I had assumed {})",
                    self.fact(&d.fluent, &d.found),
                    self.fact(&d.fluent, &d.expected)
                )
            })
            .collect();
        each.join(", ")
    }

    /// A fluent's value in words, where its role is one people speak of; ASP otherwise.
    pub fn fact(&self, c: &Term, v: &Term) -> String {
        let roles = self.exec.roles();
        let args: Vec<String> = c.args().iter().map(ToString::to_string).collect();
        let yes = v.name() == Some("true");
        let not = if yes { "" } else { "not " };
        let role = FluentRole::ALL.into_iter().find(|r| roles.plays(c, *r));
        let n = &self.names;
        match (role, args.as_slice()) {
            (Some(FluentRole::BelievedAt), [o, l]) => {
                format!("the {} is {not}{}", n.kind(o), n.at(l))
            }
            (Some(FluentRole::Searched), [o, l]) => {
                format!("I have {not}looked for the {} {}", n.kind(o), n.at(l))
            }
            (Some(FluentRole::Located), [o]) => {
                format!("the {} is {}", n.kind(o), n.at(&v.to_string()))
            }
            (Some(FluentRole::NeedsSearch), [o]) => {
                format!("the {} must {not}be searched for", n.kind(o))
            }
            (Some(FluentRole::BelievedDistance), [o, d]) => {
                format!("the {} is {not}at distance {d}", n.kind(o))
            }
            (Some(FluentRole::RobotAt), []) => format!("I am at {}", n.place(&v.to_string())),
            _ => show(c, v),
        }
    }

    /// One plain line for an action the robot starts: "going to the end table".
    pub fn doing(&self, action: &ActionCall) -> String {
        let n = &self.names;
        let arg = |i: usize| action.args.get(i).map(String::as_str).unwrap_or_default();
        let thing = |i: usize| format!("the {}", n.kind(arg(i)));
        let role = self.exec.roles().role_of(&action.name);
        match role {
            Some(ActionRole::MoveTo) => format!("going to {}", n.place(arg(0))),
            Some(ActionRole::AskWhere) => {
                format!("asking {} where {} is", n.person(arg(1)), thing(0))
            }
            Some(ActionRole::AskOrder) => format!("asking {} what to do", n.person(arg(0))),
            Some(ActionRole::Look) => format!("looking for {}", thing(0)),
            Some(ActionRole::ApproachNear) => format!("moving closer to {}", thing(0)),
            Some(ActionRole::ApproachFar) => format!("moving round to reach {}", thing(0)),
            Some(ActionRole::FindPlanes) => "finding the shelves here".into(),
            Some(ActionRole::SetLifter) => "setting my lifter to the shelf's height".into(),
            Some(ActionRole::Grasp) => format!("picking up {}", thing(0)),
            Some(ActionRole::Lift) => "lifting it".into(),
            Some(ActionRole::StepBack) => "stepping back".into(),
            Some(ActionRole::Stow) => format!("putting {} in my basket", thing(0)),
            Some(ActionRole::PutDown) => format!("putting {} down", thing(0)),
            Some(ActionRole::HandOver) => {
                format!("handing {} to {}", thing(0), n.person(arg(1)))
            }
            Some(ActionRole::LookForPeople) => format!("looking for people at {}", n.place(arg(0))),
            Some(ActionRole::Survey) => format!("looking at everything {}", n.at(arg(0))),
            Some(ActionRole::Meet) => format!("looking for {}", n.person(arg(0))),
            Some(ActionRole::AskName) => "asking a name".into(),
            Some(ActionRole::Greet) => format!("greeting {}", n.person(arg(0))),
            Some(ActionRole::Follow) => format!("following {}", n.person(arg(0))),
            Some(ActionRole::Guide) => {
                format!("guiding {} to {}", n.person(arg(0)), n.place(arg(1)))
            }
            Some(ActionRole::AskHelp) => format!("asking {} for help", n.person(arg(0))),
            Some(
                ActionRole::Say
                | ActionRole::AnswerQuestion
                | ActionRole::TellInfo
                | ActionRole::TellCount
                | ActionRole::TellPeopleCount
                | ActionRole::TellExtreme,
            ) => format!("talking to {}", n.person(arg(0))),
            None => format!("doing {}", action.name),
        }
    }

    /// How an action ended, for the verbose console: "succeeded", "failed: why".
    pub fn ended(&self, outcome: &ActionEnd) -> String {
        match outcome {
            ActionEnd::Succeeded => "succeeded".into(),
            ActionEnd::Failed(why) => format!("failed: {}", self.failure(why)),
            ActionEnd::Cancelled(why) => format!("cancelled: {}", self.replan(why)),
        }
    }

    /// A failure's own reason: the robot's words when it gave them.
    fn failure(&self, why: &Replan) -> String {
        match why {
            Replan::Failed { reason, .. } => reason.clone(),
            other => self.replan(other),
        }
    }

    /// The robot's progress when a look found nothing and it tries elsewhere: "I could
    /// not find the coke on the side board; I will try the cabinet."
    pub fn trying_elsewhere(&self, kind: &str, not_at: &str, next: &str) -> String {
        format!(
            "I could not find the {} {}; I will try {}.",
            self.names.kind(kind),
            self.names.at(not_at),
            self.names.place(next)
        )
    }
}

impl English<'_> {
    /// What the robot says when nobody answered its question: "Alice did not answer; I
    /// will ask Bob." when it asks someone else next, "Alice did not answer; I will look
    /// for it myself." when it searches, "Alice did not answer." when it gives up.
    pub fn unanswered(&self, person: &str, then: &AfterSilence) -> String {
        let who = self.names.person(person);
        match then {
            AfterSilence::Ask(other) => {
                format!(
                    "{who} did not answer; I will ask {}.",
                    self.names.person(other)
                )
            }
            AfterSilence::Search => format!("{who} did not answer; I will look for it myself."),
            AfterSilence::GiveUp => format!("{who} did not answer."),
        }
    }
}

impl English<'_> {
    /// What the robot can do, by the actions its laws have: "I can bring things, find
    /// things, ...". Said for "what can you do?" and after what it cannot do.
    pub fn can_do(&self) -> String {
        let roles = self.exec.roles();
        let has = |r: ActionRole| roles.action(r).is_some();
        let can: Vec<&str> = [
            (has(ActionRole::HandOver), "bring things"),
            (has(ActionRole::Look), "find things"),
            (has(ActionRole::PutDown), "put things on furniture"),
            (
                has(ActionRole::MoveTo),
                "go to a room, a piece of furniture or a person",
            ),
            (has(ActionRole::LookForPeople), "find people"),
            (
                has(ActionRole::Follow) && has(ActionRole::Guide),
                "follow and guide people",
            ),
            (
                has(ActionRole::Meet) && has(ActionRole::Greet),
                "meet and greet people",
            ),
            (has(ActionRole::TellCount), "count things and people"),
            (has(ActionRole::TellInfo), "tell what I see"),
        ]
        .into_iter()
        .filter_map(|(has, what)| has.then_some(what))
        .collect();
        match can.as_slice() {
            [] => "I can do nothing with these laws.".into(),
            [one] => format!("I can {one}."),
            [init @ .., last] => format!("I can {}, and {last}.", init.join(", ")),
        }
    }
}

/// "on a", "on a and b", "on a, b and c".
fn on_list(places: &[String]) -> String {
    match places {
        [] => String::new(),
        [one] => format!("on {one}"),
        [init @ .., last] => format!("on {} and {last}", init.join(", ")),
    }
}
