//! How long the executive waits for an action's result: a deadline of the action's own
//! kind, which the robot may move by saying it is still at it (progress).
//!
//! A look takes seconds, a grasp under a minute, a drive across the arena a minute or
//! so; a robot silent past its action's deadline has given **no answer**: the action's
//! outcome is unknown, so the executive cancels it and plans again (which retries, or
//! asks), and takes nothing the robot did or did not see during it as evidence of
//! absence. One fixed limit for every action (five minutes, once) was both too long for
//! a look and no help with a drive.

use super::roles::ActionRole;
use std::time::{Duration, Instant};
use steward_core::home::Home;

/// The deadline of each kind of action. A drive's grows with the arena: `drive` plus
/// `per_metre` for every metre of the arena's diagonal, so a drive from corner to
/// corner fits. Every deadline is multiplied by `scale` (a slow robot, or a simulator
/// run slower than the wall clock, wants more).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadlines {
    /// Looking for a thing standing still, finding planes: seconds.
    pub look: Duration,
    /// The arm, the lifter, the basket, handing over.
    pub hands: Duration,
    /// Saying something to a person, asking them a question (their answer is awaited
    /// apart, without a deadline: a person may take their time).
    pub talk: Duration,
    /// Driving: the fixed part.
    pub drive: Duration,
    /// Driving: the part per metre of the arena's diagonal.
    pub per_metre: Duration,
    /// Actions with a person that last as long as the person does (following, guiding,
    /// looking around a room for people, waiting for their question).
    pub with_person: Duration,
    /// An action of a role not above.
    pub other: Duration,
    pub scale: f64,
}

impl Default for Deadlines {
    fn default() -> Deadlines {
        Deadlines {
            look: Duration::from_secs(20),
            hands: Duration::from_secs(60),
            talk: Duration::from_secs(30),
            drive: Duration::from_secs(30),
            per_metre: Duration::from_secs(4),
            with_person: Duration::from_secs(180),
            other: Duration::from_secs(120),
            scale: 1.0,
        }
    }
}

impl Deadlines {
    /// Every deadline the same (a test's short one, or the old single limit).
    pub fn all(limit: Duration) -> Deadlines {
        Deadlines {
            look: limit,
            hands: limit,
            talk: limit,
            drive: limit,
            per_metre: Duration::ZERO,
            with_person: limit,
            other: limit,
            scale: 1.0,
        }
    }

    /// How long an action of `role` may run in `home` without a word from the robot.
    pub fn of(&self, role: Option<ActionRole>, home: &Home) -> Duration {
        use ActionRole::*;
        let base = match role {
            Some(Look | FindPlanes | Survey) => self.look,
            Some(Grasp | SetLifter | Lift | StepBack | Stow | PutDown | HandOver) => self.hands,
            // A person frees the arm: as long as the arm's own work.
            Some(AskHelp) => self.hands,
            Some(AskWhere | AskOrder | AskName | Greet | Say | TellInfo | TellCount) => self.talk,
            Some(TellPeopleCount | TellExtreme) => self.talk,
            Some(MoveTo | ApproachNear | ApproachFar | Meet) => {
                self.drive + self.per_metre.mul_f64(diagonal(home))
            }
            Some(Follow | Guide | LookForPeople | AnswerQuestion) => {
                self.with_person + self.per_metre.mul_f64(diagonal(home))
            }
            None => self.other,
        };
        base.mul_f64(self.scale.clamp(0.001, 1000.0))
    }
}

/// The arena's diagonal in metres (its rooms' extent); 0 for a home without rooms.
fn diagonal(home: &Home) -> f64 {
    home.bounds().map_or(0.0, |b| {
        let (w, h) = (b.max.x - b.min.x, b.max.y - b.min.y);
        (w * w + h * h).sqrt()
    })
}

/// When an action's silence becomes no answer: its kind's deadline from its start,
/// moved later by each word of progress from the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadline {
    pub at: Instant,
    /// The deadline the action was given at its start.
    pub given: Duration,
    /// Whether the robot moved it.
    pub extended: bool,
}

impl Deadline {
    pub fn new(given: Duration) -> Deadline {
        Deadline {
            at: Instant::now() + given,
            given,
            extended: false,
        }
    }

    /// The robot says it needs `left` more: the deadline is at least that far off, with
    /// a margin for a short estimate (a quarter more, and five seconds), so that a robot
    /// that keeps saying so keeps the action and one that falls silent is given up on
    /// soon after.
    pub fn extend(&mut self, left: Duration) {
        let at = Instant::now() + left + left / 4 + Duration::from_secs(5);
        if at > self.at {
            self.at = at;
            self.extended = true;
        }
    }

    pub fn passed(&self) -> bool {
        Instant::now() >= self.at
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_look_is_seconds_and_a_drive_across_the_arena_about_a_minute() {
        let home = Home::paper();
        let d = Deadlines::default();
        let look = d.of(Some(ActionRole::Look), &home);
        let drive = d.of(Some(ActionRole::MoveTo), &home);
        assert!(look <= Duration::from_secs(30), "{look:?}");
        assert!(
            drive >= Duration::from_secs(40) && drive <= Duration::from_secs(150),
            "{drive:?}"
        );
    }

    #[test]
    fn progress_moves_the_deadline_later_never_earlier() {
        let mut d = Deadline::new(Duration::from_secs(20));
        let before = d.at;
        d.extend(Duration::from_secs(1));
        assert_eq!(d.at, before);
        d.extend(Duration::from_secs(60));
        assert!(d.at > before + Duration::from_secs(60) && d.extended);
    }
}
