//! The robot going away and coming back. While it is gone the order waits; when it
//! returns, what it was doing is cancelled and the executive waits (briefly) for a
//! percept that says where the robot stands and what it carries, then plans again from
//! that: a robot that was restarted, or carried elsewhere, is not assumed to be where it
//! was.

use super::{Executive, Note, Presence};
use std::time::{Duration, Instant};
use steward_core::robot::Percept;

/// How long the executive waits, after the robot came back, for it to say where it is.
const RESYNC_WAIT: Duration = Duration::from_secs(3);

impl Executive {
    pub(super) fn robot_lost(&mut self) {
        if self.presence != Presence::Away {
            self.presence = Presence::Away;
            self.notes.push(Note::RobotLost);
        }
    }

    pub(super) fn robot_arrived(&mut self) {
        if self.presence != Presence::Away {
            return;
        }
        self.presence = Presence::Here;
        self.notes.push(Note::RobotBack);
        // What ran when the robot went away has no result coming, or one nobody can
        // trust: stop it, if it still runs, and plan again once the robot said where it is.
        if let Some(r) = self.current.as_mut().and_then(|c| c.running.take()) {
            let _ = self.robot.cancel(r.id);
        }
        // Its own account of itself, if it can give one (else its first percept).
        self.take_robots_word(None, None);
        if self.presence == Presence::Here {
            self.resume(true);
        }
    }

    /// Holds planning until a percept says where the robot stands (or until a short
    /// wait runs out).
    pub(super) fn await_whereabouts(&mut self) {
        self.presence = Presence::Resyncing {
            until: Instant::now() + RESYNC_WAIT,
        };
    }

    /// A percept arrived while waiting for one: where the robot is, and on with the order.
    pub(super) fn resynced(&mut self, p: &Percept) {
        let obs = super::observe::whereabouts(p, &self.state, &self.home, &self.roles);
        if !obs.facts.is_empty() {
            self.learn(&obs.facts, obs.seen);
        }
        self.presence = Presence::Here;
        self.resume(true);
    }

    /// The robot said nothing of where it is in time: plan from where it was last known.
    pub(super) fn check_resync(&mut self) {
        if let Presence::Resyncing { until } = self.presence
            && Instant::now() >= until
        {
            self.presence = Presence::Here;
            self.notes.push(Note::Problem(
                "the robot sent no percept on its return; I take it to be where it was".into(),
            ));
            self.resume(false);
        }
    }

    /// Plans the order again now the robot is back (`percept`: it said where it is).
    fn resume(&mut self, percept: bool) {
        if self.current.is_some() {
            self.replan(super::Replan::RobotBack { percept });
        }
    }
}
