//! What the robot says while the executive waits: an action's result, a percept that
//! streams in while it acts, a question heard from the person it invited to ask one.

use super::*;

impl Executive {
    /// One event from the robot, dispatched.
    pub(crate) fn event(&mut self, e: RobotEvent) {
        if let RobotEvent::Percept(p) = &e
            && self.robots_word_at.is_some_and(|t| p.time < t)
        {
            // Sensed before the robot gave its account of itself (the percept sent when
            // this executive began to listen, say), and received after: stale.
            self.notes.push(Note::Skipped(format!(
                "a percept of time {:.2}, before the robot's account of itself; skipped",
                p.time
            )));
            return;
        }
        match e {
            RobotEvent::Arrived => {
                // A robot that restarted starts its clock again.
                self.last_result_time = None;
                self.robot_arrived();
            }
            RobotEvent::Lost => self.robot_lost(),
            RobotEvent::Percept(p) if self.last_result_time.is_some_and(|t| p.time < t) => {
                // Older than the last action's end (a camera thread's picture that went
                // out after the result): the result's own percept is newer evidence.
            }
            RobotEvent::Result(report) => self.result(report),
            RobotEvent::Percept(p) if !self.config.observe => {
                // Without continuous observation a percept only says where the robot is
                // when it comes back.
                if self.presence.resyncing() {
                    self.resynced(&p);
                }
            }
            RobotEvent::Percept(p) => self.percept(&p),
            RobotEvent::Heard(h) => {
                if !self.answer_question(&h) {
                    self.notes.push(Note::Heard {
                        speaker: h.speaker,
                        text: h.text,
                    })
                }
            }
            RobotEvent::Progress { id, left } => {
                // Only the action running, still unanswered, can be moved.
                if let Some(r) = self
                    .current
                    .as_mut()
                    .and_then(|c| c.running.as_mut())
                    .filter(|r| r.id == id && r.report.is_none())
                {
                    r.deadline.extend(left);
                }
            }
            RobotEvent::Skipped(why) => self.notes.push(Note::Skipped(why)),
        }
    }

    /// An action's result: the end of the step it ran, unless it asked a question whose
    /// answer is still to come.
    fn result(&mut self, report: steward_core::robot::ActionReport) {
        let Some(r) = self
            .current
            .as_mut()
            .and_then(|c| c.running.as_mut())
            .filter(|r| r.id == report.id)
        else {
            // The bridge passes on a result for any action it sent and had no answer
            // to; one the executive stopped waiting for (cut off when the robot was lost
            // and came back) must not count as the current action's.
            self.notes.push(Note::Skipped(format!(
                "a result for action {}, which I no longer wait for (it was cut off and cancelled); skipped",
                report.id
            )));
            return;
        };
        if let Some(p) = &report.percept {
            self.last_result_time = Some(p.time);
        }
        let waits =
            r.asked.is_some() && r.answer.is_none() && report.outcome == ActOutcome::Succeeded;
        r.report = Some(report);
        if !waits {
            self.complete_step();
        }
    }

    /// A percept streamed while the robot acts (with continuous observation): what it
    /// shows that is news is learned at once.
    fn percept(&mut self, p: &steward_core::robot::Percept) {
        let running = self
            .current
            .as_ref()
            .and_then(|c| c.running.as_ref())
            .map(|r| r.call.clone());
        let ctx = crate::observe::Context {
            home: &self.home,
            roles: &self.roles,
            cfg: &self.config.ground,
        };
        let obs =
            crate::observe::percept(p, running.as_ref(), &self.state, &ctx, &mut self.symbols);
        if !obs.slipped.is_empty()
            && let Some(c) = self.current.as_mut()
        {
            c.order.slipped = true;
        }
        // A stream of percepts mostly says again what is known: only news is worth the
        // reasoning (and a stream at a kilohertz allows no more).
        let news = obs.facts.news(&self.state);
        if !news.is_empty() {
            self.learn(&news, obs.seen);
        }
        if self.presence.resyncing() {
            self.resynced(p);
        }
    }

    /// A question heard from the person the robot invited to ask one: answered from
    /// what it knows, to them. Whether it was that.
    fn answer_question(&mut self, h: &steward_core::robot::Heard) -> bool {
        let Some(r) = self.current.as_ref().and_then(|c| c.running.as_ref()) else {
            return false;
        };
        if !self.roles.is(&r.call.name, ActionRole::AnswerQuestion) {
            return false;
        }
        let asked = r.call.args.first().cloned().unwrap_or_default();
        // Names match as people say them: "Alice", "ALICE" and alice are one.
        let same = |a: Option<&str>, b: &str| a.is_some_and(|a| a.eq_ignore_ascii_case(b));
        let from_them = h.speaker.as_deref().is_none_or(|s| {
            same(Some(&asked), s)
                || same(self.people.track(&asked), s)
                || same(self.people.name(&asked), s)
        });
        if !from_them {
            return false;
        }
        let answer = self.knowledge.answer(&h.text).map_or_else(
            || "I am sorry, I do not know the answer to that.".to_string(),
            str::to_string,
        );
        // Not a Note::Heard: the conversation must not take the question as its own.
        let who = h.speaker.clone().unwrap_or_else(|| asked.clone());
        self.notes
            .push(Note::Told(vec![format!("{who} asked: {}", h.text)]));
        let _ = self.robot.say(&answer, Some(&asked));
        self.notes.push(Note::Said {
            to: Some(asked),
            text: answer,
        });
        true
    }
}
