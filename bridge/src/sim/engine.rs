//! The simulator's core: a deterministic state machine with no clock and no network.
//! [`Sim::start`] takes an action, [`Sim::step`] advances simulated time by one tick and
//! returns what the robot would send (percepts, speech, results). The Zenoh node paces
//! it against the wall clock; tests drive it directly.
//!
//! Determinism: three random streams drawn from the seed (vision, faults, people), each
//! consumed in an order that depends only on the simulated state, and a clock that runs
//! only while an action runs, so the same seed and requests give the same run.

use super::SimConfig;
use super::faults::{FaultRates, PeopleFault};
use super::geometry::{self, Body};
use super::schedule::{AnswerStyle, At, Report, Until};
use super::script::Script;
use super::world::{Said, Side, World};
use nalgebra::Isometry2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use steward_core::DataError;
use steward_core::home::Home;
use steward_core::robot::{ActionId, ActionReport, ActionRequest, Heard, Met, Outcome, Percept};

/// What the simulated robot sends, in order.
#[derive(Debug, Clone, PartialEq)]
pub enum Output {
    Percept(Percept),
    Heard(Heard),
    /// The action with this id runs on and needs about this many simulated seconds more.
    Progress(ActionId, f64),
    Result(ActionReport),
}

/// Actions longer than this (simulated seconds) say how they progress ...
const PROGRESS_FROM: f64 = 8.0;
/// ... every this many simulated seconds.
const PROGRESS_EVERY: f64 = 4.0;

/// The simulated robot.
pub struct Sim {
    pub(super) home: Home,
    pub(super) body: Body,
    pub(super) rates: FaultRates,
    pub(super) answers: bool,
    pub(super) tick: f64,
    pub(super) world: World,
    pub(super) rng_vision: ChaCha8Rng,
    pub(super) rng_faults: ChaCha8Rng,
    pub(super) rng_people: ChaCha8Rng,
    /// The camera's view of people: a stream of its own, so that people in view do not
    /// change what it sees of things.
    pub(super) rng_crowd: ChaCha8Rng,
    /// How many occasions of each kind of people's fault there have been.
    people_occasions: BTreeMap<PeopleFault, u32>,
    /// How many fetches the robot began (for `first_hits`).
    pub(super) fetches: u32,
    /// How many drives the robot began with something in its basket (`first_slips`).
    pub(super) laden_drives: u32,
    /// The robot's track of each person it has seen or met, by the person's id.
    pub(super) tracks: BTreeMap<String, String>,
    /// Whom the action ending now met (`meet`, `askname`).
    pub(super) met: Option<Met>,
    /// What the look ending now took in (`lookforpeople`, `survey`).
    pub(super) looking: Option<super::gpsr::Looking>,
    /// The question a person is asking now (`answerquestion`).
    pub(super) asking: Option<super::talk::Asking>,
    pub(super) script: Script,
    pub(super) armed: Armed,
    pub(super) seeing: Vec<Seeing>,
    pub(super) running: Option<Running>,
    pub(super) out: Vec<Output>,
    notes: Vec<String>,
}

/// Scheduled effects waiting for the action they apply to.
#[derive(Debug, Default)]
pub(super) struct Armed {
    pub grasp: Option<(Report, Option<String>)>,
    pub hit: Option<(Option<String>, bool)>,
    pub slip: Option<Option<String>>,
    pub answers: Vec<(Option<String>, Forced)>,
    pub stand: Vec<(String, Side, bool)>,
    pub fail: Vec<(String, String)>,
    /// Actions that will never end, and whether each ignores a cancel too.
    pub silent: Vec<(String, bool)>,
}

/// A forced answer: its text, or its style (and for `wrong`, the furniture to name).
#[derive(Debug, Clone)]
pub(super) enum Forced {
    Text(String),
    Style(AnswerStyle, Option<String>),
}

/// A perception effect in force.
#[derive(Debug, Clone)]
pub(super) struct Seeing {
    pub kind: String,
    pub on: Option<String>,
    pub until: Until,
    pub what: SeeingWhat,
}

#[derive(Debug, Clone)]
pub(super) enum SeeingWhat {
    Misname(String),
    Miss,
    Hide(f64),
}

/// The action in progress.
pub(super) struct Running {
    pub request: ActionRequest,
    pub elapsed: f64,
    pub duration: f64,
    /// The base drives along this path from `drive_from` for `drive_time` seconds.
    pub path: Vec<Isometry2<f64>>,
    pub drive_from: f64,
    pub drive_time: f64,
    /// Things that happen partway, at an elapsed time, in order.
    pub events: Vec<(f64, Mid)>,
    pub finish: Finish,
    /// The camera sweeps the plane (checkdistance, detplane): a wider field of view.
    pub sweep: bool,
    pub cancelled: bool,
    /// A scheduled silence: the action never ends (and, if true, ignores a cancel).
    pub silent: Option<bool>,
}

pub(super) enum Mid {
    Slip(Option<String>),
    Heard(Heard),
    MoveRandom,
    /// Scheduled effects that fire halfway through the action.
    Effects(Vec<super::schedule::Effect>),
}

/// How the action ends unless cancelled.
pub(super) enum Finish {
    Fail(String),
    Hit { reason: String, stuck: bool },
    Done(super::actions::Deed),
}

impl Sim {
    pub fn new(config: &SimConfig) -> Result<Sim, DataError> {
        config.world.check(&config.home, "<world>")?;
        config
            .schedule
            .check("<schedule>", &config.home, &config.world)?;
        config.faults.check("<faults>")?;
        if !(config.tick > 0.0 && config.tick <= 1.0) {
            return Err(DataError::Invalid {
                file: "<simulator>".into(),
                at: "tick".into(),
                message: format!("{} s: a tick is above 0 and at most 1 s", config.tick),
            });
        }
        let home = config.home.clone();
        let stream = |n: u64| {
            let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
            rng.set_stream(n);
            rng
        };
        let world = super::first::first_world(&home, &config.world);
        Ok(Sim {
            script: Script::new(config.schedule.rules.clone()),
            home,
            body: Body::default(),
            rates: config.faults.clone(),
            answers: config.answers,
            tick: config.tick,
            world,
            rng_vision: stream(1),
            rng_faults: stream(2),
            rng_people: stream(3),
            rng_crowd: stream(4),
            people_occasions: BTreeMap::new(),
            fetches: 0,
            laden_drives: 0,
            tracks: BTreeMap::new(),
            met: None,
            looking: None,
            asking: None,
            armed: Armed::default(),
            seeing: Vec::new(),
            running: None,
            out: Vec::new(),
            notes: Vec::new(),
        })
    }

    /// The truth of the world now.
    pub fn world(&self) -> World {
        self.world.clone()
    }

    pub fn home(&self) -> &Home {
        &self.home
    }

    pub fn busy(&self) -> bool {
        self.running.is_some()
    }

    /// The id of the action running now.
    pub fn running(&self) -> Option<ActionId> {
        self.running.as_ref().map(|r| r.request.id)
    }

    /// The robot's account of itself, as a real robot knows itself: where it stands,
    /// its lifter, what it holds and carries under the reasoner's symbols, the
    /// handovers it made, the action it is doing. Not the world's truth of anything else.
    pub fn robot_state(&self) -> steward_core::robot::RobotState {
        let r = &self.world.robot;
        let called = |id: &String| {
            self.world
                .objects
                .iter()
                .find(|o| &o.id == id)
                .and_then(|o| o.called.clone())
        };
        let holding = r.holding.as_ref().and_then(called);
        let basket: Vec<String> = r.basket.iter().filter_map(called).collect();
        let carried = r.basket.len() + usize::from(r.holding.is_some());
        let named = basket.len() + usize::from(holding.is_some());
        steward_core::robot::RobotState {
            time: Some(self.world.time),
            place: Some(r.place.clone()),
            base: Some(Isometry2::new(
                nalgebra::Vector2::new(r.pose.x, r.pose.y),
                r.pose.theta,
            )),
            lifter: r.lifter.clone(),
            lifted: r.lifted,
            stepped_back: r.stepped_back,
            hand_full: r.holding.is_some(),
            holding,
            basket,
            unnamed: u32::try_from(carried - named).unwrap_or(u32::MAX),
            handed: self
                .world
                .deliveries
                .iter()
                .map(|d| (d.called.clone(), d.person.clone()))
                .collect(),
            running: self.running(),
        }
    }

    /// Simulated seconds since start.
    pub fn time(&self) -> f64 {
        self.world.time
    }

    /// Lines worth a log: cancels for nothing, effects that found nothing to act on.
    pub fn take_notes(&mut self) -> Vec<String> {
        std::mem::take(&mut self.notes)
    }

    pub(super) fn note(&mut self, text: String) {
        self.notes.push(text);
    }

    /// Starts an action. A robot does one thing at a time: a request while another runs
    /// is answered at once with a failed result.
    pub fn start(&mut self, request: ActionRequest) -> Vec<Output> {
        if let Some(r) = &self.running {
            let reason = format!("busy with {} {}", r.request.id, r.request.call);
            return vec![Output::Result(ActionReport {
                id: request.id,
                outcome: Outcome::Failed { reason },
                place: Some(self.world.robot.place.clone()),
                percept: None,
                met: None,
            })];
        }
        self.world.running = Some(format!("{} {}", request.id, request.call));
        if request.call.name == "moveto" {
            self.seeing.retain(|s| s.until != Until::Moveto);
        }
        let effects = self
            .script
            .on_action(At::Start, &request, self.handovers(), &self.home);
        for effect in effects {
            self.apply(effect, Some(&request.call.name));
        }
        let mut running = super::actions::plan(self, request);
        if self.rates.move_during_order > 0.0 && self.chance_fault(self.rates.move_during_order) {
            running
                .events
                .push((running.duration * 0.5, Mid::MoveRandom));
        }
        let middle =
            self.script
                .on_action(At::Middle, &running.request, self.handovers(), &self.home);
        if !middle.is_empty() {
            running
                .events
                .push((running.duration * 0.5, Mid::Effects(middle)));
        }
        running.events.sort_by(|a, b| a.0.total_cmp(&b.0));
        self.running = Some(running);
        std::mem::take(&mut self.out)
    }

    /// Asks the running action to stop; it ends with the next step.
    pub fn cancel(&mut self, id: ActionId) {
        match &mut self.running {
            Some(r) if r.request.id == id && r.silent == Some(true) => {
                let note = format!("a cancel for {id}, which is silent, was ignored");
                self.note(note);
            }
            Some(r) if r.request.id == id => r.cancelled = true,
            _ => self.note(format!(
                "a cancel for {id}, which is not running, was ignored"
            )),
        }
    }

    /// Something the executive asked the robot to say.
    pub fn say(&mut self, text: String, to: Option<String>) {
        self.heard_by_asker(&text, to.as_deref());
        self.world.said.push(Said { to, text });
        if self.world.said.len() > 50 {
            self.world.said.remove(0);
        }
    }

    /// Advances simulated time by one tick.
    pub fn step(&mut self) -> Vec<Output> {
        let Some(mut r) = self.running.take() else {
            return Vec::new();
        };
        if r.cancelled {
            self.end(r, None);
            return std::mem::take(&mut self.out);
        }
        let before = r.elapsed;
        r.elapsed += self.tick;
        self.world.time += self.tick;
        let (every, left) = (PROGRESS_EVERY, r.duration - r.elapsed);
        if r.silent.is_none()
            && r.duration > PROGRESS_FROM
            && left > 0.0
            && (before / every).floor() < (r.elapsed / every).floor()
        {
            self.out.push(Output::Progress(r.request.id, left));
        }
        let moving = self.drive(&r);
        while r
            .events
            .first()
            .is_some_and(|(t, _)| *t <= r.elapsed + 1e-9)
        {
            let (_, mid) = r.events.remove(0);
            self.happen(mid, &r.request.call.name);
        }
        self.answer_came(&mut r);
        if r.elapsed + 1e-9 >= r.duration {
            let finish = std::mem::replace(&mut r.finish, Finish::Fail(String::new()));
            self.end(r, Some(finish));
        } else {
            let p = self.perceive(moving, r.sweep);
            self.out.push(Output::Percept(p));
            self.running = Some(r);
        }
        std::mem::take(&mut self.out)
    }

    /// Steps until the running action ends, at most `max_steps` ticks.
    pub fn run_to_end(&mut self, max_steps: usize) -> Vec<Output> {
        let mut all = Vec::new();
        for _ in 0..max_steps {
            if !self.busy() {
                break;
            }
            all.extend(self.step());
        }
        all
    }

    /// Moves the base along the running action's path; whether it is driving now.
    fn drive(&mut self, r: &Running) -> bool {
        if r.path.len() < 2 || r.elapsed < r.drive_from {
            return false;
        }
        let t = if r.drive_time > 0.0 {
            (r.elapsed - r.drive_from) / r.drive_time
        } else {
            1.0
        };
        let base = geometry::along(&self.body, &r.path, t.min(1.0));
        self.world.robot.pose = geometry::pose(&base);
        t < 1.0
    }

    fn happen(&mut self, mid: Mid, action: &str) {
        match mid {
            Mid::Heard(h) => self.out.push(Output::Heard(h)),
            Mid::Slip(kind) => self.slip(kind.as_deref()),
            Mid::MoveRandom => self.move_random(),
            Mid::Effects(effects) => {
                for effect in effects {
                    match effect {
                        // Halfway through a drive, a slip happens now.
                        super::schedule::Effect::Slip { kind } if action == "moveto" => {
                            self.slip(kind.as_deref())
                        }
                        other => self.apply(other, Some(action)),
                    }
                }
            }
        }
    }

    /// Ends an action: its deed (or none when cancelled), the end triggers, the final
    /// percept and the result.
    fn end(&mut self, r: Running, finish: Option<Finish>) {
        let request = r.request;
        let outcome = match finish {
            None => {
                if r.path.len() >= 2 && r.elapsed > r.drive_from {
                    self.settle_place();
                }
                Outcome::Cancelled
            }
            Some(Finish::Fail(reason)) => Outcome::Failed { reason },
            Some(Finish::Hit { reason, stuck }) => {
                self.world.robot.arm_stuck |= stuck;
                Outcome::Failed { reason }
            }
            Some(Finish::Done(deed)) => super::deeds::finish(self, &request, deed),
        };
        self.world.actions += 1;
        self.world.running = None;
        let handed = request.call.name == "handover" && outcome == Outcome::Succeeded;
        if handed {
            let done = self.handovers();
            self.seeing.retain(|s| {
                s.until != Until::Handover && !matches!(s.until, Until::Handovers(n) if done >= n)
            });
        }
        let effects = self
            .script
            .on_action(At::End, &request, self.handovers(), &self.home);
        for effect in effects {
            self.apply(effect, Some(&request.call.name));
        }
        if handed {
            let effects = self.script.on_handover(self.handovers());
            for effect in effects {
                self.apply(effect, None);
            }
            if self.rates.move_between_orders > 0.0
                && self.chance_fault(self.rates.move_between_orders)
            {
                self.move_random();
            }
        }
        let mut percept = self.perceive(false, r.sweep);
        self.looked_into(&mut percept);
        self.asking = None;
        let outcome = super::deeds::judge(self, &request, outcome, &percept);
        self.out.push(Output::Result(ActionReport {
            id: request.id,
            outcome,
            place: Some(self.world.robot.place.clone()),
            percept: Some(percept),
            met: self.met.take(),
        }));
    }

    /// After a drive cut short, the robot is in whatever room it stopped in.
    fn settle_place(&mut self) {
        let p = nalgebra::Point2::new(self.world.robot.pose.x, self.world.robot.pose.y);
        if let Some(room) = geometry::room_at(&self.home, &p) {
            self.world.robot.place = room.to_string();
        }
        self.world.robot.side = None;
        self.world.robot.arm_extended = false;
        self.world.robot.facing = None;
    }

    pub(super) fn handovers(&self) -> u32 {
        self.world.deliveries.len() as u32
    }

    pub(super) fn chance_fault(&mut self, p: f64) -> bool {
        use rand::Rng;
        p > 0.0 && self.rng_faults.random::<f64>() < p
    }

    /// Whether an occasion of a people's fault fails: by its rate, drawn as every fault
    /// is, or for sure as one of the first occasions the faults file says fail.
    pub(super) fn people_fault(&mut self, kind: PeopleFault) -> bool {
        let forced = self.first_occasion(kind);
        let drawn = self.chance_fault(self.rates.people.rate(kind));
        drawn || forced
    }

    /// Counts an occasion of a people's fault; whether it is one of the first that
    /// fail for sure (`people.first`).
    pub(super) fn first_occasion(&mut self, kind: PeopleFault) -> bool {
        let n = self.people_occasions.entry(kind).or_insert(0);
        *n += 1;
        *n <= self.rates.people.first.of(kind)
    }

    /// The vision effect in force on a thing of `kind` on `on`, first given first.
    pub(super) fn seeing_for(&self, kind: &str, on: Option<&str>) -> Vec<SeeingWhat> {
        self.seeing
            .iter()
            .filter(|s| s.kind == kind && (s.on.is_none() || s.on.as_deref() == on))
            .map(|s| s.what.clone())
            .collect()
    }
}
