//! The fault schedule: a JSON file of rules, each a trigger ("the 2nd time `fetch` of a
//! vitamin starts", "after the 3rd handover") and the effects it sets off ("vision takes
//! the pepsi for water until the robot drives on", "the grasp fails", "Alice moves the
//! pepsi to the dining table"). It scripts a scenario exactly, such as each of the seven
//! of the paper's section 6; `docs/protocol.md` documents every trigger and effect with
//! an example, and `bridge/data/schedule_example.json` uses each of them.

mod check;

use super::load;
use super::world::Side;
use serde::{Deserialize, Serialize};
use std::path::Path;
use steward_core::DataError;
use steward_core::World;
use steward_core::home::{Home, Point2, Pose2};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Schedule {
    pub version: u32,
    #[serde(default)]
    pub rules: Vec<Rule>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rule {
    pub when: Trigger,
    pub then: Vec<Effect>,
    /// What the rule is for, for the reader of the file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// When a rule fires: on the `nth` run of `action` whose arguments match `args`,
/// counted once `after_handovers` handovers are done, at its start or end; or, with
/// `handovers` instead of `action`, right after that many handovers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trigger {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub action: Option<String>,
    /// One pattern per argument, from the first; fewer match any further ones. A pattern
    /// matches the argument itself (`endtable1`), `*`, or for a thing the kind of the
    /// request's target (`pepsi` matches `pepsi1` targeting a pepsi).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub args: Vec<String>,
    #[serde(default = "first")]
    pub nth: u32,
    #[serde(default)]
    pub at: At,
    #[serde(default)]
    pub after_handovers: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub handovers: Option<u32>,
    /// Fire on the nth matching run and on every one after it.
    #[serde(default)]
    pub repeat: bool,
}

fn first() -> u32 {
    1
}

fn yes() -> bool {
    true
}

/// The moment of an action a trigger fires at. `middle` is halfway through it (a person
/// moves a thing while the robot drives to it); `end` is after the action's effect and
/// before its result is sent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum At {
    #[default]
    Start,
    Middle,
    End,
}

/// How long a perception effect lasts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Until {
    /// Until the robot next starts driving (`moveto`): one visit.
    #[default]
    Moveto,
    /// Until the next handover ends: one order.
    Handover,
    /// Until the robot has handed over this many things in all (`{"handovers": 3}`):
    /// a fault that lasts some orders of a scenario.
    Handovers(u32),
    Never,
}

/// What a failed grasp reports: the controller sees the failure, or believes it
/// succeeded and only the gripper's pressure (and the thing still on the table) tell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Report {
    #[default]
    Failed,
    Succeeded,
}

/// A forced kind of answer to "where is X?".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AnswerStyle {
    Precise,
    Vague,
    Wrong,
    Unknown,
    /// No answer at all: the person says nothing.
    Silent,
}

/// What a rule does. Effects on an action ("the grasp fails") apply to the triggering
/// action if it is of that kind, else to the next one that is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Effect {
    /// Vision labels things of `kind` (on `on` only, if given) as `as`.
    Misname {
        kind: String,
        #[serde(rename = "as")]
        as_kind: String,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        on: Option<String>,
        #[serde(default)]
        until: Until,
    },
    /// Vision does not see things of `kind`.
    Miss {
        kind: String,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        on: Option<String>,
        #[serde(default)]
        until: Until,
    },
    /// Vision sees things of `kind` only within `range` metres of the camera.
    Hide {
        kind: String,
        range: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        on: Option<String>,
        #[serde(default)]
        until: Until,
    },
    /// The next fetch closes on nothing.
    FailGrasp {
        #[serde(default)]
        report: Report,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        reason: Option<String>,
    },
    /// The next fetch hits the can; with `stuck`, the arm stays stuck until `unstick`.
    Hit {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        reason: Option<String>,
        #[serde(default)]
        stuck: bool,
    },
    /// On the next drive with something (of `kind`) in the basket, it slips out.
    Slip {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        kind: Option<String>,
    },
    /// A person moves a thing (by `object` id, or the first of `kind`, on `from` if
    /// given) to furniture `to`, at `offset` on its `plane` (the highest if not given).
    Move {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        object: Option<String>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        kind: Option<String>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from: Option<String>,
        to: String,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        offset: Option<Point2>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        plane: Option<usize>,
    },
    /// The next answer (of `person`, or anyone's) to "where is X?": this `text`, or an
    /// answer of this `style` (`wrong` naming `furniture` if given).
    Answer {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        person: Option<String>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        text: Option<String>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        style: Option<AnswerStyle>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        furniture: Option<String>,
    },
    /// The next moveto to furniture `at` (every one, with `once: false`) stands at `side`.
    Stand {
        at: String,
        side: Side,
        #[serde(default = "yes")]
        once: bool,
    },
    /// The next run of `action` (the triggering one if not given) fails with `reason`.
    Fail {
        reason: String,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        action: Option<String>,
    },
    /// The next run of `action` (the triggering one if not given) never ends: the robot
    /// stays alive, keeps sending percepts and sends no result and no progress. It
    /// answers a cancel (`"cancelled"`) unless `ignore_cancel`.
    Silent {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        action: Option<String>,
        #[serde(default)]
        ignore_cancel: bool,
    },
    /// A person says something now (it is heard on `speech/heard`).
    Say { person: String, text: String },
    /// The arm works again.
    Unstick {},
    /// A person walks to another place.
    MovePerson { person: String, pose: Pose2 },
}

/// The actions of the serve-drink domain and the sorts of their arguments.
pub const ACTIONS: &[(&str, &[Sort])] = &[
    ("askorder", &[Sort::Person]),
    ("askobjloc", &[Sort::Thing, Sort::Person]),
    ("moveto", &[Sort::Place]),
    ("detplane", &[Sort::Plane]),
    ("setlifterheight", &[Sort::Plane]),
    ("checkdistance", &[Sort::Thing]),
    ("adjustpose", &[Sort::Thing]),
    ("adjustgotopose", &[Sort::Thing]),
    ("fetch", &[Sort::Thing]),
    ("liftup", &[]),
    ("stepback", &[]),
    ("putinbasket", &[Sort::Thing]),
    ("putdown", &[Sort::Thing]),
    ("handover", &[Sort::Thing, Sort::Person]),
];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sort {
    Thing,
    Person,
    Place,
    Plane,
}

/// The argument sorts of an action of the domain.
pub fn signature(action: &str) -> Option<&'static [Sort]> {
    ACTIONS.iter().find(|(n, _)| *n == action).map(|(_, s)| *s)
}

impl Default for Schedule {
    fn default() -> Schedule {
        Schedule {
            version: load::FILE_VERSION,
            rules: Vec::new(),
        }
    }
}

impl Schedule {
    /// Reads a schedule and checks every name in it against the home and its world.
    pub fn load(path: &Path, home: &Home, world: &World) -> Result<Schedule, DataError> {
        let (text, file) = load::read(path)?;
        Schedule::parse(&text, &file, home, world)
    }

    pub fn parse(
        text: &str,
        file: &str,
        home: &Home,
        world: &World,
    ) -> Result<Schedule, DataError> {
        let schedule: Schedule = load::parse(text, file, "schedule")?;
        schedule.check(file, home, world)?;
        Ok(schedule)
    }

    /// Checks the names and numbers of every rule against the home, and the things it
    /// names by their ids against the world's.
    pub fn check(&self, file: &str, home: &Home, world: &World) -> Result<(), DataError> {
        check::rules(&self.rules, file, home, world)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_example_schedule_loads_and_uses_every_effect() {
        let home = Home::paper();
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/schedule_example.json");
        let s = Schedule::load(&path, &home, &World::paper()).unwrap();
        let used: std::collections::BTreeSet<String> = s
            .rules
            .iter()
            .flat_map(|r| r.then.iter())
            .map(|e| {
                serde_json::to_value(e)
                    .ok()
                    .and_then(|v| v.as_object().and_then(|o| o.keys().next().cloned()))
                    .unwrap_or_default()
            })
            .collect();
        for effect in [
            "misname",
            "miss",
            "hide",
            "fail_grasp",
            "hit",
            "slip",
            "move",
            "answer",
            "stand",
            "fail",
            "silent",
            "say",
            "unstick",
            "move_person",
        ] {
            assert!(
                used.contains(effect),
                "the example does not show '{effect}'"
            );
        }
    }

    #[test]
    fn an_unknown_kind_is_named_by_its_path() {
        let text = r#"{"version": 1, "rules": [{"when": {"action": "fetch"},
            "then": [{"misname": {"kind": "pepsy", "as": "water"}}]}]}"#;
        let err = Schedule::parse(text, "s.json", &Home::paper(), &World::paper()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "s.json: rules[0].then[0].misname.kind: unknown kind 'pepsy'"
        );
    }

    #[test]
    fn an_unknown_effect_is_a_syntax_error_with_its_line() {
        let text = "{\"version\": 1, \"rules\": [{\"when\": {\"action\": \"fetch\"},\n \"then\": [{\"explode\": {}}]}]}";
        let err = Schedule::parse(text, "s.json", &Home::paper(), &World::paper()).unwrap_err();
        assert!(matches!(err, DataError::Syntax { line: 2, .. }), "{err}");
        assert!(
            err.to_string().contains("unknown variant `explode`"),
            "{err}"
        );
    }

    #[test]
    fn a_trigger_needs_an_action_or_a_handover_count() {
        let text = r#"{"version": 1, "rules": [{"when": {"nth": 2}, "then": [{"unstick": {}}]}]}"#;
        let err = Schedule::parse(text, "s.json", &Home::paper(), &World::paper()).unwrap_err();
        assert!(err.to_string().contains("rules[0].when"), "{err}");
    }

    #[test]
    fn a_move_off_the_furniture_is_refused() {
        let text = r#"{"version": 1, "rules": [{"when": {"handovers": 1},
            "then": [{"move": {"kind": "pepsi", "to": "endtable1", "offset": {"x": 2, "y": 0}}}]}]}"#;
        let err = Schedule::parse(text, "s.json", &Home::paper(), &World::paper()).unwrap_err();
        assert!(err.to_string().contains("is off the endtable1"), "{err}");
    }
}
