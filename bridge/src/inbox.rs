//! Where what the robot sends waits for the executive: one queue in arrival order, in
//! which percepts may be dropped and nothing else is.
//!
//! A robot that floods (twenty thousand percepts a second) must not bury an action's
//! result behind a backlog the executive takes minutes to read, nor grow steward's
//! memory without bound. So at most [`MAX_PERCEPTS`] percepts wait: one more drops the
//! oldest waiting percept (a newer one says the same and more), while results, speech,
//! progress and the robot's arrival and loss always wait their turn, in the order they
//! came. What was dropped is said, at most once every [`SAY_DROPS_EVERY`], as a
//! [`RobotEvent::Skipped`].

use std::collections::VecDeque;
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};
use steward_core::robot::RobotEvent;

/// The most percepts that wait to be read.
pub const MAX_PERCEPTS: usize = 256;

/// How often the drops are said, at most.
pub const SAY_DROPS_EVERY: Duration = Duration::from_secs(10);

#[derive(Default)]
pub(crate) struct Inbox {
    queue: Mutex<Queue>,
    arrived: Condvar,
}

#[derive(Default)]
struct Queue {
    events: VecDeque<RobotEvent>,
    /// How many of `events` are percepts.
    percepts: usize,
    /// Percepts dropped and not yet said.
    dropped: u64,
    /// Percepts dropped in all.
    dropped_total: u64,
    said_drops: Option<Instant>,
}

impl Inbox {
    fn lock(&self) -> MutexGuard<'_, Queue> {
        self.queue.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Adds an event at the end; a percept beyond [`MAX_PERCEPTS`] drops the oldest.
    pub(crate) fn push(&self, event: RobotEvent) {
        let mut q = self.lock();
        if matches!(event, RobotEvent::Percept(_)) {
            if q.percepts >= MAX_PERCEPTS
                && let Some(at) = q
                    .events
                    .iter()
                    .position(|e| matches!(e, RobotEvent::Percept(_)))
            {
                q.events.remove(at);
                q.percepts -= 1;
                q.dropped += 1;
                q.dropped_total += 1;
            }
            q.percepts += 1;
        }
        q.events.push_back(event);
        drop(q);
        self.arrived.notify_one();
    }

    /// How many percepts were dropped unread, in all.
    pub(crate) fn dropped_in_all(&self) -> u64 {
        self.lock().dropped_total
    }

    /// The next event, waiting at most `timeout`.
    pub(crate) fn pop(&self, timeout: Duration) -> Option<RobotEvent> {
        let deadline = Instant::now() + timeout;
        let mut q = self.lock();
        loop {
            if let Some(said) = q.drops_to_say() {
                return Some(said);
            }
            if let Some(e) = q.events.pop_front() {
                if matches!(e, RobotEvent::Percept(_)) {
                    q.percepts -= 1;
                }
                return Some(e);
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return None;
            }
            q = match self.arrived.wait_timeout(q, left) {
                Ok((q, _)) => q,
                Err(e) => e.into_inner().0,
            };
        }
    }
}

impl Queue {
    fn drops_to_say(&mut self) -> Option<RobotEvent> {
        if self.dropped == 0
            || self
                .said_drops
                .is_some_and(|t| t.elapsed() < SAY_DROPS_EVERY)
        {
            return None;
        }
        let n = std::mem::take(&mut self.dropped);
        self.said_drops = Some(Instant::now());
        Some(RobotEvent::Skipped(format!(
            "{n} percept(s) dropped unread: the robot sends them faster than they can be read (results and speech are never dropped)"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry2, Isometry3};
    use steward_core::robot::{ActionId, ActionReport, Outcome, Percept};

    fn percept() -> Percept {
        Percept {
            time: 0.0,
            moving: false,
            base: Isometry2::identity(),
            camera: Isometry3::identity(),
            gripper: Isometry3::identity(),
            objects: vec![],
            planes: vec![],
            people: vec![],
            hand: None,
            basket: None,
            place: None,
        }
    }

    /// Guards the flood's lost result: under a stream of percepts, the result still
    /// comes, in its place, and the percepts waiting stay bounded.
    #[test]
    fn a_flood_of_percepts_keeps_results_and_stays_bounded() {
        let inbox = Inbox::default();
        for i in 0..10_000 {
            inbox.push(RobotEvent::Percept(percept()));
            if i == 5_000 {
                inbox.push(RobotEvent::Result(ActionReport {
                    id: ActionId(1),
                    outcome: Outcome::Succeeded,
                    place: None,
                    percept: None,
                    met: None,
                }));
            }
        }
        assert!(inbox.lock().events.len() <= MAX_PERCEPTS + 1);
        let mut events = Vec::new();
        while let Some(e) = inbox.pop(Duration::ZERO) {
            events.push(e);
        }
        assert!(matches!(&events[0], RobotEvent::Skipped(s) if s.contains("dropped")));
        assert_eq!(
            events
                .iter()
                .filter(|e| matches!(e, RobotEvent::Result(_)))
                .count(),
            1
        );
    }
}
