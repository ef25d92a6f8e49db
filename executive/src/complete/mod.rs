//! Completing a step: the result (and, for a question, the answer) grounded into facts,
//! the state progressed by what the action changes and closed under the static laws, and
//! compared with what the plan expected; and what percepts teach while an action runs,
//! with the rest of the plan checked in the background.
//!
//! Each part is a file of its own: the closure of facts under the laws (`closure`), the
//! step's completion (`progress`), what results say of people (`people`), and the
//! checks of the rest of the plan while an action runs (`checks`).

mod checks;
mod closure;
mod people;
mod progress;

pub(crate) use people::people_move;

#[cfg(test)]
mod tests {
    use super::super::testing::Still;
    use super::super::{ExecConfig, Executive, Note};
    use std::time::{Duration, Instant};
    use steward_core::home::Home;

    /// Guards against an order held for ever by a robot that takes a cancel and never
    /// answers it (a robot that hangs, or drops the message).
    #[test]
    fn a_cancel_the_robot_never_answers_does_not_hold_the_order() {
        let config = ExecConfig {
            validate: false,
            deadlines: super::super::Deadlines::all(Duration::from_millis(30)),
            cancel_grace: Duration::from_millis(30),
            ..ExecConfig::default()
        };
        let mut e =
            Executive::new(Home::paper(), Default::default(), Box::new(Still), config).unwrap();
        let goal = "goal(1) :- roboloc(kitchen1,maxstep).\n:- not goal(1).";
        e.order_text(goal, "alice", "go to the kitchen").unwrap();
        let mut notes = e.notes();
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(5)
            && notes
                .iter()
                .filter(|n| matches!(n, Note::Started { .. }))
                .count()
                < 2
        {
            notes.extend(e.poll(Duration::from_millis(10)));
        }
        let started: Vec<_> = notes
            .iter()
            .filter_map(|n| match n {
                Note::Started { id, .. } => Some(*id),
                _ => None,
            })
            .collect();
        assert_eq!(started.len(), 2, "{notes:#?}");
        assert_ne!(started[0], started[1]);
        assert!(
            notes.iter().any(|n| matches!(n, Note::Problem(p)
                if p.contains("did not answer the cancel of a1"))),
            "{notes:#?}"
        );
        assert!(e.busy());
    }

    /// The executive's state machine, as a caller sees it: idle, then acting on the
    /// order's first action and waiting for the person asked.
    #[test]
    fn the_phase_says_what_the_executive_does_and_waits_for() {
        use super::super::{Awaiting, Phase};
        let config = ExecConfig {
            validate: false,
            ..ExecConfig::default()
        };
        let mut e =
            Executive::new(Home::paper(), Default::default(), Box::new(Still), config).unwrap();
        assert_eq!(e.phase(), Phase::Idle);
        let goal = "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).";
        e.order_text(goal, "alice", "bring me a pepsi").unwrap();
        match e.phase() {
            Phase::Acting {
                order: 1,
                action,
                awaiting: Awaiting::Answer { person, thing },
            } => {
                assert_eq!(action.name, "askobjloc");
                assert_eq!((person.as_str(), thing.as_str()), ("alice", "pepsi1"));
            }
            other => panic!("{other:?}"),
        }
    }
}
