//! Taking the robot's word for the robot. A steward that starts again on a memory, or
//! sees the robot come back, asks the robot for its whole account of itself (where it
//! stands, its lifter, what it holds and carries, what it handed over) and takes it
//! over what it remembered: the robot may have finished the action the last steward
//! died in, or been restarted empty-handed. Where the two differ the person is told.
//! A robot that cannot be asked is waited for as before: its first percept says where
//! it is.

use super::observe::{in_holder, whereabouts_at};
use super::roles::{ActionRole, FluentRole, ObjectRole};
use super::{Executive, Note, Presence, Served};
use std::time::{Duration, Instant};
use steward_core::robot::{ActionId, RobotState};
use steward_reasoner::asp::Term;
use steward_reasoner::state::State;

/// How long to wait for the robot to end an action the last steward left running.
const SETTLE: Duration = Duration::from_secs(3);

impl Executive {
    /// Asks the robot for its state and takes it; `left` is the action the steward
    /// that saved the memory left running, `left_call` what it was. Returns the order
    /// the robot turns out to have served meanwhile (a handover it finished), which is
    /// then done. A robot that does not answer is waited for (`await_whereabouts`).
    pub(super) fn take_robots_word(
        &mut self,
        left: Option<ActionId>,
        left_call: Option<&str>,
    ) -> Option<u64> {
        // A robot that went away may come back with its clock started again.
        self.robots_word_at = None;
        let Some(robot) = self.ask_robot(left) else {
            self.await_whereabouts();
            return None;
        };
        let carried: Vec<String> = [ObjectRole::Gripper, ObjectRole::Basket]
            .into_iter()
            .flat_map(|h| in_holder(&self.state, &self.roles, h))
            .collect();
        let (facts, said) = self.robots_word(&robot, &carried);
        // Where it stands is also what it sees of itself, as a percept would say.
        let seen: Vec<String> = said
            .iter()
            .filter(|l| l.starts_with("I am at "))
            .cloned()
            .collect();
        if !said.is_empty() {
            self.notes.push(Note::RobotsWord(said));
        }
        if !facts.is_empty() {
            self.learn(&facts, seen);
        }
        self.presence = Presence::Here;
        self.robots_word_at = robot.time;
        self.served_meanwhile(&robot, left_call, &carried)
    }

    /// The robot's state once the action it is doing has ended (or after a short
    /// wait); `None` when the robot cannot be asked. Nothing this executive started
    /// runs yet, so an action running is one a steward before it left (perhaps one
    /// it started after its memory was last saved): it is cancelled, and its id is
    /// not given again.
    fn ask_robot(&mut self, left: Option<ActionId>) -> Option<RobotState> {
        let until = Instant::now() + SETTLE;
        let mut cancelled = left;
        loop {
            let state = self.robot.state();
            if let Ok(Some(id)) = state.as_ref().map(|s| s.as_ref().and_then(|s| s.running)) {
                self.next_action = self.next_action.max(id.0 + 1);
            }
            match state {
                Ok(Some(s)) if s.running.is_some() && Instant::now() < until => {
                    if let Some(id) = s.running
                        && cancelled != Some(id)
                    {
                        let _ = self.robot.cancel_left(id);
                        cancelled = Some(id);
                    }
                    std::thread::sleep(Duration::from_millis(50));
                }
                Ok(s) => return s,
                Err(e) => {
                    self.notes.push(Note::Problem(format!(
                        "the robot could not say what state it is in ({e}); I wait for a percept"
                    )));
                    return None;
                }
            }
        }
    }

    /// The facts the robot's account sets where it differs from the belief state, and
    /// a phrase for each difference.
    fn robots_word(&self, robot: &RobotState, carried: &[String]) -> (State, Vec<String>) {
        let base = robot.base.map(|b| (b.translation.x, b.translation.y));
        let mut o = whereabouts_at(
            robot.place.as_deref(),
            base,
            &self.state,
            &self.home,
            &self.roles,
        );
        let mut w = Word {
            exec: self,
            facts: std::mem::take(&mut o.facts),
            said: o.seen,
        };
        let holders = [
            (
                ObjectRole::Gripper,
                robot.holding.iter().cloned().collect::<Vec<_>>(),
            ),
            (ObjectRole::Basket, robot.basket.clone()),
        ];
        for (holder, held) in &holders {
            w.holder(*holder, held);
        }
        for (thing, person) in &robot.handed {
            if carried.contains(thing) && self.home.person(person).is_some() {
                w.handed(thing, person);
            }
        }
        w.set_if(
            FluentRole::HandEmpty,
            t(bool_word(!robot.hand_full)),
            || {
                if robot.hand_full {
                    "my gripper holds something".into()
                } else {
                    "my gripper is empty".into()
                }
            },
        );
        let lifter = robot.lifter.clone().unwrap_or_else(|| NONE.to_string());
        let plane = |p: &str| p == NONE || self.symbols.planes.iter().any(|x| x.symbol == p);
        if plane(&lifter) {
            w.set_if(FluentRole::LifterAt, t(&lifter), || {
                if lifter == NONE {
                    "my lifter is down".into()
                } else {
                    format!("my lifter is set to {lifter}")
                }
            });
        }
        // A lifter set to a plane says the plane is there and found: the robot set it
        // to a plane it detected, perhaps while no steward listened.
        if lifter != NONE && plane(&lifter) {
            for role in [FluentRole::PlaneThere, FluentRole::PlaneBelieved] {
                w.set_on(role, &lifter, || format!("{lifter} is there"));
            }
        }
        w.set_if(FluentRole::Lifted, t(bool_word(robot.lifted)), String::new);
        w.set_if(
            FluentRole::SteppedBack,
            t(bool_word(robot.stepped_back)),
            String::new,
        );
        if robot.unnamed > 0 {
            w.said.push(format!(
                "I carry {} thing(s) I was not asked for",
                robot.unnamed
            ));
        }
        (w.facts, w.said)
    }

    /// The order being served when the last steward died, if the robot handed over,
    /// meanwhile, a thing that steward believed it carried: a carried thing is carried
    /// for the order being served (the first remembered), and handing it over was that
    /// order's last action. The handover the memory says was running (`left_call`), if
    /// it says one, must be that one.
    fn served_meanwhile(
        &mut self,
        robot: &RobotState,
        left_call: Option<&str>,
        carried: &[String],
    ) -> Option<u64> {
        let (thing, person) = robot
            .handed
            .iter()
            .find(|(t, p)| carried.contains(t) && self.home.person(p).is_some())?
            .clone();
        if let Some((name, args)) = left_call.and_then(|c| c.split_once('('))
            && self.roles.is(name, ActionRole::HandOver)
            && args.trim_end_matches(')') != format!("{thing},{person}")
        {
            return None;
        }
        // On the robot's return the order is the current one; at start, the first
        // taken back.
        let order = match self.current.take() {
            Some(c) => c.order,
            None => self.orders.pop_front()?,
        };
        self.served(&order, Served::Delivered { thing, person });
        Some(order.id)
    }
}

/// The value the BC language gives a fluent of `sort+none` when it has none.
const NONE: &str = "none";

fn t(s: &str) -> Term {
    Term::sym(s.to_string())
}

fn bool_word(b: bool) -> &'static str {
    if b { "true" } else { "false" }
}

/// The facts of the robot's word, being made, and what it said that differs.
struct Word<'a> {
    exec: &'a Executive,
    facts: State,
    said: Vec<String>,
}

impl Word<'_> {
    /// Sets a fluent of a role to `value` where the belief state says otherwise; `say`
    /// is the phrase for it (none when empty).
    fn set_if(&mut self, role: FluentRole, value: Term, say: impl FnOnce() -> String) {
        let Some(c) = self.exec.roles.term(role, &[]) else {
            return;
        };
        if self.exec.state.get(&c) != Some(&value) && self.facts.get(&c).is_none() {
            let line = say();
            if !line.is_empty() {
                self.said.push(line);
            }
            self.facts.set(c, value);
        }
    }

    /// Sets a Boolean fluent of a role about `arg` true where the belief state does not
    /// say so; `say` is the phrase for it, said once.
    fn set_on(&mut self, role: FluentRole, arg: &str, say: impl FnOnce() -> String) {
        let Some(c) = self.exec.roles.term(role, &[arg]) else {
            return;
        };
        if self.exec.state.get(&c) != Some(&t("true")) && self.facts.get(&c).is_none() {
            let line = say();
            if !self.said.contains(&line) {
                self.said.push(line);
            }
            self.facts.set(c, t("true"));
        }
    }

    /// The things in a holder (the gripper or the basket) are `held`, no more.
    fn holder(&mut self, holder: ObjectRole, held: &[String]) {
        let Some(h) = self.exec.roles.object(holder).map(str::to_string) else {
            return;
        };
        let names = super::speech::Names {
            home: &self.exec.home,
            roles: &self.exec.roles,
        };
        let believed = in_holder(&self.exec.state, &self.exec.roles, holder);
        for thing in believed.iter().filter(|b| !held.contains(b)) {
            self.believe(thing, None);
            self.said.push(format!(
                "the {} ({thing}) is not in my {h}",
                names.kind(thing)
            ));
        }
        let known = |x: &String| self.exec.symbols.things.iter().any(|t| &t.symbol == x);
        for thing in held.iter().filter(|x| !believed.contains(x) && known(x)) {
            self.believe(thing, Some(&h));
            self.said
                .push(format!("the {} ({thing}) is in my {h}", names.kind(thing)));
        }
    }

    /// A thing the robot handed to a person while no steward listened.
    fn handed(&mut self, thing: &str, person: &str) {
        self.believe(thing, Some(person));
        if let Some(c) = self.exec.roles.term(FluentRole::Obtained, &[thing, person]) {
            self.facts.set(c, t("true"));
        }
        let names = super::speech::Names {
            home: &self.exec.home,
            roles: &self.exec.roles,
        };
        self.said.push(format!(
            "I handed the {} ({thing}) to {}",
            names.kind(thing),
            names.person(person)
        ));
    }

    /// The thing is at `at` and believed there, and believed nowhere else; `None`:
    /// where it is nobody knows, but not in a holder of the robot's.
    fn believe(&mut self, thing: &str, at: Option<&str>) {
        let roles = &self.exec.roles;
        for (c, v) in self.exec.state.values() {
            let about = c.args().first().is_some_and(|a| a.to_string() == thing);
            let elsewhere = c
                .args()
                .get(1)
                .is_some_and(|l| Some(l.to_string().as_str()) != at);
            if roles.plays(c, FluentRole::BelievedAt)
                && about
                && elsewhere
                && v.name() == Some("true")
            {
                self.facts.set(c.clone(), t("false"));
            }
        }
        let Some(located) = roles.term(FluentRole::Located, &[thing]) else {
            return;
        };
        match at {
            Some(at) => {
                self.facts.set(located, t(at));
                if let Some(c) = roles.term(FluentRole::BelievedAt, &[thing, at]) {
                    self.facts.set(c, t("true"));
                }
            }
            None => {
                for holder in [ObjectRole::Gripper, ObjectRole::Basket] {
                    if let Some(h) = roles.object(holder) {
                        self.facts.exclude(located.clone(), t(h));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ExecConfig;
    use steward_core::home::Home;
    use steward_core::robot::{ActionRequest, Robot, RobotError, RobotEvent};

    /// A robot that takes every request and, asked for its state, gives this one.
    struct Says(RobotState);

    impl Robot for Says {
        fn start(&mut self, _: &ActionRequest) -> Result<(), RobotError> {
            Ok(())
        }
        fn cancel(&mut self, _: ActionId) -> Result<(), RobotError> {
            Ok(())
        }
        fn say(&mut self, _: &str, _: Option<&str>) -> Result<(), RobotError> {
            Ok(())
        }
        fn state(&mut self) -> Result<Option<RobotState>, RobotError> {
            Ok(Some(self.0.clone()))
        }
        fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent> {
            std::thread::sleep(timeout.min(Duration::from_millis(5)));
            None
        }
    }

    fn executive(robot: RobotState) -> Executive {
        let config = ExecConfig {
            validate: false,
            ..ExecConfig::default()
        };
        Executive::new(
            Home::paper(),
            Default::default(),
            Box::new(Says(robot)),
            config,
        )
        .expect("the paper's domain")
    }

    /// A memory of an order for a pepsi believed on the end table.
    fn memory() -> crate::memory::Memory {
        let mut a = executive(RobotState::default());
        a.order_text(
            "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).",
            "alice",
            "bring me a pepsi",
        )
        .unwrap();
        a.tell_text("believeobjloc(pepsi1,endtable1).", "alice")
            .unwrap();
        a.memory()
    }

    fn said(notes: &[Note]) -> String {
        notes
            .iter()
            .filter_map(|n| match n {
                Note::RobotsWord(s) => Some(s.join("; ")),
                _ => None,
            })
            .collect()
    }

    /// Guards "killed during fetch: it plans fetch again, the gripper already holds
    /// something": the robot finished the grasp while no steward listened.
    #[test]
    fn a_thing_the_robot_grasped_meanwhile_is_believed_in_its_gripper() {
        let mut b = executive(RobotState {
            place: Some("endtable1".into()),
            lifter: Some("endtable1_plane1".into()),
            holding: Some("pepsi1".into()),
            hand_full: true,
            ..RobotState::default()
        });
        let r = b.restore(&memory()).unwrap();
        assert_eq!(r.orders.len(), 1);
        let s = b.state();
        assert_eq!(s.get(&Term::sym("roboloc")), Some(&t("endtable1")));
        assert_eq!(
            s.get(&Term::sym("lifterheight")),
            Some(&t("endtable1_plane1"))
        );
        assert_eq!(s.get(&Term::sym("gripperempty")), Some(&t("false")));
        let objloc = Term::app("objloc".to_string(), vec![t("pepsi1")]);
        assert_eq!(s.get(&objloc), Some(&t("gripper")));
        let notes = b.notes();
        let line = said(&notes);
        assert!(
            line.contains("the pepsi (pepsi1) is in my gripper"),
            "{notes:?}"
        );
        assert!(line.contains("I am at the end table"), "{notes:?}");
    }

    /// Guards "killed during handover: the pepsi was delivered, but what I know
    /// contradicts the laws": the handover the robot finished serves the order.
    #[test]
    fn a_handover_the_robot_finished_meanwhile_serves_the_order() {
        let mut m = memory();
        m.beliefs
            .retain(|b| !b.contains("(pepsi1,basket)") && b != "gripperempty.");
        m.beliefs.extend(
            [
                "objloc(pepsi1,basket).",
                "believeobjloc(pepsi1,basket).",
                "roboloc(alice).",
            ]
            .map(String::from),
        );
        m.running = Some(9);
        m.running_call = Some("handover(pepsi1,alice)".into());
        let mut b = executive(RobotState {
            place: Some("alice".into()),
            handed: vec![("pepsi1".into(), "alice".into())],
            ..RobotState::default()
        });
        let r = b.restore(&m).unwrap();
        assert_eq!(r.orders, vec![]);
        assert!(!b.busy());
        let notes = b.notes();
        assert!(
            notes.iter().any(|n| matches!(
                n,
                Note::Finished {
                    order: 1,
                    served: Served::Delivered { .. },
                    ..
                }
            )),
            "{notes:?}"
        );
        assert!(
            said(&notes).contains("I handed the pepsi (pepsi1) to Alice"),
            "{notes:?}"
        );
        let obtained = Term::app("obtained".to_string(), vec![t("pepsi1"), t("alice")]);
        assert_eq!(b.state().get(&obtained), Some(&t("true")));
    }

    /// Guards "the lifter height and at(plane) are not resynced": a lifter the robot set
    /// to a plane while no steward listened says the plane is there and detected, and
    /// the lifter's height is the robot's.
    #[test]
    fn a_lifter_set_meanwhile_resyncs_the_lifter_height_and_its_plane() {
        let mut b = executive(RobotState {
            place: Some("endtable1".into()),
            lifter: Some("endtable1_plane1".into()),
            ..RobotState::default()
        });
        b.restore(&memory()).unwrap();
        let s = b.state();
        assert_eq!(
            s.get(&Term::sym("lifterheight")),
            Some(&t("endtable1_plane1"))
        );
        for fluent in ["at", "believeplat"] {
            let c = Term::app(fluent.to_string(), vec![t("endtable1_plane1")]);
            assert_eq!(s.get(&c), Some(&t("true")), "{fluent}");
        }
        let line = said(&b.notes());
        assert!(
            line.contains("my lifter is set to endtable1_plane1"),
            "{line}"
        );
    }

    /// A robot restarted with its lifter down, where the memory has it at a plane: the
    /// lifter is down, said so.
    #[test]
    fn a_lifter_down_after_a_restart_is_down() {
        let mut m = memory();
        m.beliefs.retain(|b| {
            !(b.starts_with("lifterheight(")
                || b.starts_with("roboloc(")
                || b.contains("(endtable1_plane1)"))
        });
        m.beliefs.extend(
            [
                "lifterheight(endtable1_plane1).",
                "at(endtable1_plane1).",
                "believeplat(endtable1_plane1).",
                "roboloc(endtable1).",
            ]
            .map(String::from),
        );
        let mut b = executive(RobotState {
            place: Some("alice".into()),
            lifter: None,
            ..RobotState::default()
        });
        b.restore(&m).unwrap();
        assert_eq!(b.state().get(&Term::sym("lifterheight")), Some(&t("none")));
        assert!(
            said(&b.notes()).contains("my lifter is down"),
            "{:?}",
            b.notes()
        );
    }

    /// A robot that names a plane this home has not is not believed about its lifter.
    #[test]
    fn a_robot_that_names_no_plane_of_the_home_leaves_the_lifter_as_remembered() {
        let mut b = executive(RobotState {
            place: Some("alice".into()),
            lifter: Some("moon_plane1".into()),
            ..RobotState::default()
        });
        b.restore(&memory()).unwrap();
        assert_eq!(b.state().get(&Term::sym("lifterheight")), Some(&t("none")));
        assert!(!said(&b.notes()).contains("moon"));
    }
}
