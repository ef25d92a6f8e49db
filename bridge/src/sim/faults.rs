//! Fault rates: how often, at random under the seed, the simulated robot's vision
//! misnames or misses a thing, a grasp fails, the gripper hits the can, a thing slips
//! from the basket, a person moves a thing, how people answer "where is X?", and how
//! people let a GPSR task down (missed or misread by the camera, not answering to
//! their name, lost on the way).
//!
//! A faults file is JSON; every field may be left out (the default is a robot without
//! faults whose people always answer precisely). `bridge/data/faults_paper.json` is an
//! example with the kinds of faults the paper's robot met; `bridge/data/faults_gpsr.json`
//! adds people's.

use super::load::{self, Checker};
use serde::{Deserialize, Serialize};
use std::path::Path;
use steward_core::DataError;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FaultRates {
    pub version: u32,
    pub vision: Vision,
    /// Per fetch: the gripper closes on nothing and the fetch fails.
    pub grasp_fail: f64,
    /// How many of the first fetches close on nothing for sure, before `grasp_fail`
    /// applies.
    pub first_grasps_fail: u32,
    /// Per fetch: the gripper hits the can and the fetch fails.
    pub hit: f64,
    /// Whether a hit leaves the arm stuck (every manipulation fails until a person frees
    /// it: `askhelp`).
    pub hit_sticks: bool,
    /// How many of the first fetches hit for sure, before `hit` applies: a fault that
    /// happens exactly when a test wants it.
    pub first_hits: u32,
    /// Per drive with something in the basket: it slips out on the way.
    pub slip: f64,
    /// How many of the first drives with something in the basket slip for sure, before
    /// `slip` applies.
    pub first_slips: u32,
    /// After each handover: a person moves a thing to another piece of furniture.
    pub move_between_orders: f64,
    /// Per action: a person moves a thing while the robot acts.
    pub move_during_order: f64,
    pub answers: AnswerOdds,
    pub people: PeopleFaults,
}

/// How people and the robot's view of them let a GPSR task down, each a chance per
/// occasion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PeopleFaults {
    /// Per person in view, per look: the camera misses them (a second look may not).
    pub miss: f64,
    /// Per person seen: their gesture (or, without one, their posture) is misread.
    pub misread: f64,
    /// Per `meet`: the person called does not answer.
    pub no_answer: f64,
    /// Per `askname`: the person will not say their name.
    pub refuse_name: f64,
    /// Per `askname`: the robot hears a wrong name.
    pub wrong_name: f64,
    /// Per `follow`: the robot loses the person on the way.
    pub lose: f64,
    /// Per `guide`: the person stops following the robot on the way.
    pub stop_following: f64,
    /// Of each kind, how many of its first occasions fail for sure, before its rate
    /// applies: a fault that happens exactly when a test wants it.
    pub first: PeopleFirst,
}

/// How many of the first occasions of each kind of people's fault fail for sure. For
/// `miss` and `misread` an occasion is a deliberate look at people (`lookforpeople`):
/// the first N looks miss everyone at the site, or misread everyone they see; for the
/// others, an action of its kind (`meet`, `askname`, `follow`, `guide`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PeopleFirst {
    pub miss: u32,
    pub misread: u32,
    pub no_answer: u32,
    pub refuse_name: u32,
    pub wrong_name: u32,
    pub lose: u32,
    pub stop_following: u32,
}

/// A kind of people's fault, as [`PeopleFaults`] and [`PeopleFirst`] name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum PeopleFault {
    Miss,
    Misread,
    NoAnswer,
    RefuseName,
    WrongName,
    Lose,
    StopFollowing,
}

impl PeopleFaults {
    /// The chance of a fault of this kind per occasion.
    pub fn rate(&self, kind: PeopleFault) -> f64 {
        match kind {
            PeopleFault::Miss => self.miss,
            PeopleFault::Misread => self.misread,
            PeopleFault::NoAnswer => self.no_answer,
            PeopleFault::RefuseName => self.refuse_name,
            PeopleFault::WrongName => self.wrong_name,
            PeopleFault::Lose => self.lose,
            PeopleFault::StopFollowing => self.stop_following,
        }
    }
}

impl PeopleFirst {
    /// How many first occasions of this kind fail for sure.
    pub fn of(&self, kind: PeopleFault) -> u32 {
        match kind {
            PeopleFault::Miss => self.miss,
            PeopleFault::Misread => self.misread,
            PeopleFault::NoAnswer => self.no_answer,
            PeopleFault::RefuseName => self.refuse_name,
            PeopleFault::WrongName => self.wrong_name,
            PeopleFault::Lose => self.lose,
            PeopleFault::StopFollowing => self.stop_following,
        }
    }
}

impl Default for PeopleFaults {
    fn default() -> PeopleFaults {
        PeopleFaults {
            miss: 0.0,
            misread: 0.0,
            no_answer: 0.0,
            refuse_name: 0.0,
            wrong_name: 0.0,
            lose: 0.0,
            stop_following: 0.0,
            first: PeopleFirst::default(),
        }
    }
}

/// The recogniser: how reliably and how precisely it sees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Vision {
    /// Per sighting, the chance of a wrong label, scaled up with distance (it doubles
    /// at `sure_range` and keeps growing beyond).
    pub misname: f64,
    /// Per sighting, the chance of missing a thing in view.
    pub miss: f64,
    /// Within this range (metres) a thing in view is seen for sure while still.
    pub sure_range: f64,
    /// Beyond this range nothing is seen; between the two the chance falls linearly.
    pub max_range: f64,
    /// The chance of seeing a thing while the base drives, relative to standing still.
    pub moving_detect: f64,
    /// The position noise's standard deviation at 1 m (metres; it grows with range,
    /// and is three times larger while driving).
    pub noise: f64,
    /// Half the camera's horizontal field of view, in radians.
    pub half_fov: f64,
}

/// The odds of each kind of answer to "where is X?"; they need not sum to 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AnswerOdds {
    /// "on the end table": the furniture where it is.
    pub precise: f64,
    /// "in the dining room": the room where it is.
    pub vague: f64,
    /// "on the cabinet": another piece of furniture.
    pub wrong: f64,
    /// "I don't know".
    pub unknown: f64,
}

impl Default for FaultRates {
    fn default() -> FaultRates {
        FaultRates {
            version: load::FILE_VERSION,
            vision: Vision::default(),
            grasp_fail: 0.0,
            hit: 0.0,
            hit_sticks: false,
            first_hits: 0,
            first_grasps_fail: 0,
            first_slips: 0,
            slip: 0.0,
            move_between_orders: 0.0,
            move_during_order: 0.0,
            answers: AnswerOdds::default(),
            people: PeopleFaults::default(),
        }
    }
}

impl Default for Vision {
    fn default() -> Vision {
        Vision {
            misname: 0.0,
            miss: 0.0,
            sure_range: 1.5,
            max_range: 3.5,
            moving_detect: 0.6,
            noise: 0.01,
            half_fov: 0.6,
        }
    }
}

impl Default for AnswerOdds {
    fn default() -> AnswerOdds {
        AnswerOdds {
            precise: 1.0,
            vague: 0.0,
            wrong: 0.0,
            unknown: 0.0,
        }
    }
}

impl FaultRates {
    /// No faults at all: the default.
    pub fn none() -> FaultRates {
        FaultRates::default()
    }

    pub fn load(path: &Path) -> Result<FaultRates, DataError> {
        let (text, file) = load::read(path)?;
        FaultRates::parse(&text, &file)
    }

    pub fn parse(text: &str, file: &str) -> Result<FaultRates, DataError> {
        let rates: FaultRates = load::parse(text, file, "faults file")?;
        rates.check(file)?;
        Ok(rates)
    }

    /// Checks every rate and range; `file` names the source in errors.
    pub fn check(&self, file: &str) -> Result<(), DataError> {
        let c = Checker { file };
        let v = &self.vision;
        c.rate("vision.misname", v.misname)?;
        c.rate("vision.miss", v.miss)?;
        c.rate("vision.moving_detect", v.moving_detect)?;
        c.length("vision.sure_range", v.sure_range)?;
        c.length("vision.max_range", v.max_range)?;
        if v.max_range <= v.sure_range {
            return Err(c.invalid("vision.max_range", "must be beyond vision.sure_range"));
        }
        if !(v.noise.is_finite() && v.noise >= 0.0) {
            return Err(c.invalid("vision.noise", "a standard deviation in metres, 0 or more"));
        }
        if !(v.half_fov > 0.0 && v.half_fov < std::f64::consts::FRAC_PI_2) {
            return Err(c.invalid("vision.half_fov", "an angle in radians between 0 and pi/2"));
        }
        c.rate("grasp_fail", self.grasp_fail)?;
        c.rate("hit", self.hit)?;
        c.rate("slip", self.slip)?;
        c.rate("move_between_orders", self.move_between_orders)?;
        c.rate("move_during_order", self.move_during_order)?;
        let p = &self.people;
        for (at, x) in [
            ("people.miss", p.miss),
            ("people.misread", p.misread),
            ("people.no_answer", p.no_answer),
            ("people.refuse_name", p.refuse_name),
            ("people.wrong_name", p.wrong_name),
            ("people.lose", p.lose),
            ("people.stop_following", p.stop_following),
        ] {
            c.rate(at, x)?;
        }
        let a = &self.answers;
        for (at, x) in [
            ("answers.precise", a.precise),
            ("answers.vague", a.vague),
            ("answers.wrong", a.wrong),
            ("answers.unknown", a.unknown),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(c.invalid(at, format!("{x}: odds are 0 or more")));
            }
        }
        if a.precise + a.vague + a.wrong + a.unknown <= 0.0 {
            return Err(c.invalid("answers", "at least one kind of answer needs odds above 0"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_file_is_a_robot_without_faults() {
        let rates = FaultRates::parse(r#"{"version": 1}"#, "f.json").unwrap();
        assert_eq!(rates, FaultRates::none());
    }

    #[test]
    fn a_rate_above_one_is_named_by_its_path() {
        let err = FaultRates::parse(r#"{"version": 1, "vision": {"misname": 1.5}}"#, "f.json")
            .unwrap_err();
        assert_eq!(
            err.to_string(),
            "f.json: vision.misname: 1.5 is not a probability between 0 and 1"
        );
    }

    #[test]
    fn a_misspelt_field_is_named_with_its_line() {
        let err =
            FaultRates::parse("{\"version\": 1,\n \"grasp_fial\": 0.1}", "f.json").unwrap_err();
        assert!(matches!(err, DataError::Syntax { line: 2, .. }), "{err}");
    }

    #[test]
    fn a_file_without_version_is_refused() {
        let err = FaultRates::parse(r#"{"slip": 0.1}"#, "f.json").unwrap_err();
        assert!(err.to_string().contains("\"version\": 1"), "{err}");
    }

    #[test]
    fn the_paper_faults_file_loads() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/faults_paper.json");
        let rates = FaultRates::load(&path).unwrap();
        assert!(rates.grasp_fail > 0.0 && rates.answers.vague > 0.0);
    }

    #[test]
    fn the_gpsr_faults_file_loads_with_peoples_faults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/faults_gpsr.json");
        let rates = FaultRates::load(&path).unwrap();
        assert!(rates.people.miss > 0.0 && rates.people.stop_following > 0.0);
    }

    #[test]
    fn the_first_occasions_of_a_kind_are_counted_and_a_misspelt_kind_is_refused() {
        let rates = FaultRates::parse(
            r#"{"version": 1, "people": {"first": {"refuse_name": 1}}}"#,
            "f.json",
        )
        .unwrap();
        assert_eq!(rates.people.first.of(PeopleFault::RefuseName), 1);
        assert_eq!(rates.people.first.of(PeopleFault::Lose), 0);
        let err = FaultRates::parse(
            r#"{"version": 1, "people": {"first": {"refuse": 1}}}"#,
            "f.json",
        )
        .unwrap_err();
        assert!(err.to_string().contains("refuse"), "{err}");
    }
}
